//! Little-endian writer and reader over a caller's byte buffer, neither
//! of which can panic: writes past the end are dropped (the writer's
//! caller checked the length first), reads past it are
//! [`SnapshotError::Truncated`].

use super::{NAME_LEN, SnapshotError};
use crate::{Scalar, Vec2};

/// Copies `src` into `dst` as far as both reach (`copy_from_slice` would
/// keep a panic path for unequal lengths).
pub(super) fn copy(dst: &mut [u8], src: &[u8]) {
    for (d, s) in dst.iter_mut().zip(src) {
        *d = *s;
    }
}

/// Sequential writer into a buffer already known to be large enough
/// (writes past the end are dropped, never panic).
pub(super) struct Writer<'a> {
    pub(super) out: &'a mut [u8],
    pub(super) at: usize,
}

impl Writer<'_> {
    pub(super) fn bytes(&mut self, b: &[u8]) {
        let end = self.at.saturating_add(b.len());
        if let Some(dst) = self.out.get_mut(self.at..end) {
            copy(dst, b);
        }
        self.at = end;
    }
    pub(super) fn u8(&mut self, v: u8) {
        self.bytes(&[v]);
    }
    pub(super) fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    pub(super) fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    pub(super) fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    pub(super) fn scalar<S: Scalar>(&mut self, v: S) {
        self.u64(v.to_bits_u64());
    }
}

/// Sequential reader; every read past the end is [`SnapshotError::Truncated`].
pub(super) struct Reader<'a> {
    pub(super) bytes: &'a [u8],
    pub(super) at: usize,
}

impl Reader<'_> {
    pub(super) fn take<const K: usize>(&mut self) -> Result<[u8; K], SnapshotError> {
        let end = self.at.saturating_add(K);
        let mut a = [0u8; K];
        copy(
            &mut a,
            self.bytes
                .get(self.at..end)
                .ok_or(SnapshotError::Truncated)?,
        );
        self.at = end;
        Ok(a)
    }
    pub(super) fn u8(&mut self) -> Result<u8, SnapshotError> {
        Ok(self.take::<1>()?[0])
    }
    pub(super) fn u16(&mut self) -> Result<u16, SnapshotError> {
        Ok(u16::from_le_bytes(self.take()?))
    }
    pub(super) fn u32(&mut self) -> Result<u32, SnapshotError> {
        Ok(u32::from_le_bytes(self.take()?))
    }
    pub(super) fn u64(&mut self) -> Result<u64, SnapshotError> {
        Ok(u64::from_le_bytes(self.take()?))
    }
    pub(super) fn f64(&mut self) -> Result<f64, SnapshotError> {
        Ok(f64::from_bits(self.u64()?))
    }
    /// A scalar whose bit pattern round-trips.
    pub(super) fn bits<S: Scalar>(&mut self, field: &'static str) -> Result<S, SnapshotError> {
        let bits = self.u64()?;
        let v = S::from_bits_u64(bits);
        if v.to_bits_u64() == bits {
            Ok(v)
        } else {
            Err(SnapshotError::Invalid { field })
        }
    }
    /// A finite scalar whose bit pattern round-trips.
    pub(super) fn scalar<S: Scalar>(&mut self, field: &'static str) -> Result<S, SnapshotError> {
        let v: S = self.bits(field)?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(SnapshotError::Invalid { field })
        }
    }
    pub(super) fn vec2<S: Scalar>(
        &mut self,
        field: &'static str,
    ) -> Result<Vec2<S>, SnapshotError> {
        Ok(Vec2::new(self.scalar(field)?, self.scalar(field)?))
    }
}

/// [`Scalar::NAME`] zero-padded (or cut) to [`NAME_LEN`] bytes.
pub(super) fn scalar_name<S: Scalar>() -> [u8; NAME_LEN] {
    let mut name = [0u8; NAME_LEN];
    for (d, s) in name.iter_mut().zip(S::NAME.bytes()) {
        *d = s;
    }
    name
}

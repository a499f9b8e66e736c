//! A 2-vector over any number type with the arithmetic operators (in the
//! kernel, a [`Scalar`](crate::Scalar); its zero and finiteness test are in
//! `scalar`, which builds on this module).

use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

/// A 2D vector (position, velocity, force) in the kernel's scaled units.
///
/// ```
/// use swirl_kernel::Vec2;
/// let a = Vec2::new(3.0_f64, 4.0);
/// assert_eq!(a.norm2(), 25.0);
/// assert_eq!(a.dot(Vec2::new(1.0, 0.0)), 3.0);
/// assert_eq!(a.cross(Vec2::new(1.0, 0.0)), -4.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vec2<S> {
    /// x component.
    pub x: S,
    /// y component.
    pub y: S,
}

impl<S> Vec2<S> {
    /// A vector from its components.
    #[inline]
    pub const fn new(x: S, y: S) -> Self {
        Self { x, y }
    }
}

impl<S: Copy + Add<Output = S> + Sub<Output = S> + Mul<Output = S>> Vec2<S> {
    /// Scalar product.
    #[inline]
    pub fn dot(self, o: Self) -> S {
        self.x * o.x + self.y * o.y
    }
    /// z component of the cross product `self x o`.
    #[inline]
    pub fn cross(self, o: Self) -> S {
        self.x * o.y - self.y * o.x
    }
    /// Squared length.
    #[inline]
    pub fn norm2(self) -> S {
        self.dot(self)
    }
    /// Multiplies both components by `k`.
    #[inline]
    pub fn scale(self, k: S) -> Self {
        Self::new(self.x * k, self.y * k)
    }
}

impl<S: Add<Output = S>> Add for Vec2<S> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self::new(self.x + o.x, self.y + o.y)
    }
}
impl<S: Sub<Output = S>> Sub for Vec2<S> {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self::new(self.x - o.x, self.y - o.y)
    }
}
impl<S: Neg<Output = S>> Neg for Vec2<S> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self::new(-self.x, -self.y)
    }
}
impl<S: Copy + Add<Output = S> + Sub<Output = S> + Mul<Output = S>> Mul<S> for Vec2<S> {
    type Output = Self;
    #[inline]
    fn mul(self, k: S) -> Self {
        self.scale(k)
    }
}
impl<S: Copy + Add<Output = S>> AddAssign for Vec2<S> {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}
impl<S: Copy + Sub<Output = S>> SubAssign for Vec2<S> {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

//! The worlds the harness measures: a scalar type, with or without a
//! pair list.

use swirl_kernel::{Fixed, Scalar};

/// The kernel's scalar types the harness measures, in the order the
/// comparison runs them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, clap::ValueEnum)]
pub enum Precision {
    /// `f32`.
    F32,
    /// `f64`.
    F64,
    /// The kernel's default fixed-point scalar `Fixed` (`Fx<I16F48>`).
    Fixed,
    /// `f32` in a `PairListWorld` (room for 4 pairs per bead).
    F32Pairs,
    /// `f64` in a `PairListWorld`.
    F64Pairs,
    /// `Fixed` in a `PairListWorld`.
    FixedPairs,
}

impl Precision {
    /// Every scalar, in run order.
    pub const ALL: [Precision; 3] = [Precision::F32, Precision::F64, Precision::Fixed];

    /// The scalar's own name, [`Scalar::NAME`]: `"f32"`, `"f64"`,
    /// `"I16F48"`.
    pub fn name(self) -> &'static str {
        match self {
            Precision::F32 | Precision::F32Pairs => <f32 as Scalar>::NAME,
            Precision::F64 | Precision::F64Pairs => <f64 as Scalar>::NAME,
            Precision::Fixed | Precision::FixedPairs => <Fixed as Scalar>::NAME,
        }
    }

    /// Whether the world keeps a pair list.
    pub fn pair_list(self) -> bool {
        matches!(
            self,
            Precision::F32Pairs | Precision::F64Pairs | Precision::FixedPairs
        )
    }

    /// The same scalar without the pair list.
    pub fn plain(self) -> Precision {
        match self {
            Precision::F32 | Precision::F32Pairs => Precision::F32,
            Precision::F64 | Precision::F64Pairs => Precision::F64,
            Precision::Fixed | Precision::FixedPairs => Precision::Fixed,
        }
    }

    /// The command-line value (`--scalar`, `--scalars`) and table label:
    /// `"f32"`, `"f64"`, `"fixed"`, `"f32-pairs"`, ...
    pub fn label(self) -> &'static str {
        match self {
            Precision::F32 => "f32",
            Precision::F64 => "f64",
            Precision::Fixed => "fixed",
            Precision::F32Pairs => "f32-pairs",
            Precision::F64Pairs => "f64-pairs",
            Precision::FixedPairs => "fixed-pairs",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::ValueEnum;

    #[test]
    fn labels_are_the_command_line_values() {
        for p in Precision::ALL {
            assert_eq!(Precision::from_str(p.label(), false), Ok(p));
        }
        assert_eq!(Precision::Fixed.name(), <Fixed as Scalar>::NAME);
        assert!(Precision::ALL.windows(2).all(|w| w[0] < w[1]));
    }
}

//! The coarse-graining kernel: Lucy's polynomial in 2D, normalised over
//! the plane (Lucy 1977; the kernel of Weinhart et al., Granular Matter
//! 14, 289 (2012), and of MercuryDPM's coarse-graining).
//!
//! `W(r) = 5 / (pi c^2) (1 + 3 r/c) (1 - r/c)^3` for `r < c`, else 0, with
//! `c` the cutoff ("width"). `W`, `W'` and `W''` vanish at `r = c`, and
//! `int W dA = 1` exactly. Its second moment is `<r^2> = 5 c^2 / 28`, so
//! its standard deviation per coordinate is `sigma = c sqrt(5/56) = 0.299 c`
//! (a Gaussian of that `sigma` has the same spread).

use std::f64::consts::PI;

/// Lucy's 2D kernel of cutoff `c` (length): `W(r)` in 1/length².
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Lucy {
    /// The cutoff `c` (length, > 0).
    pub(crate) cutoff: f64,
    /// `5 / (pi c^2)`.
    norm: f64,
}

impl Lucy {
    /// The kernel of cutoff `c` (finite and positive; the caller checks).
    pub(crate) fn new(c: f64) -> Self {
        Self {
            cutoff: c,
            norm: 5.0 / (PI * c * c),
        }
    }

    /// `W` at squared distance `r2` (1/length²).
    pub(crate) fn at_squared(&self, r2: f64) -> f64 {
        let c2 = self.cutoff * self.cutoff;
        if r2 >= c2 {
            return 0.0;
        }
        let s = (r2 / c2).sqrt();
        let u = 1.0 - s;
        self.norm * (1.0 + 3.0 * s) * u * u * u
    }

    /// Its standard deviation per coordinate, `c sqrt(5/56)` (length).
    pub(crate) fn sigma(&self) -> f64 {
        self.cutoff * (5.0f64 / 56.0).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `int W dA` and `int r^2 W dA` by the midpoint rule in r (4000
    /// rings): the rule's error is O((c/4000)^2) relative, far below 1e-6.
    #[test]
    fn is_normalised_with_the_stated_spread() {
        let k = Lucy::new(1.3);
        let n = 4000;
        let dr = k.cutoff / f64::from(n);
        let (mut m0, mut m2) = (0.0, 0.0);
        for i in 0..n {
            let r = (f64::from(i) + 0.5) * dr;
            let w = k.at_squared(r * r) * 2.0 * PI * r * dr;
            m0 += w;
            m2 += w * r * r;
        }
        assert!((m0 - 1.0).abs() < 1e-6, "{m0}");
        assert!((m2 / 2.0 - k.sigma().powi(2)).abs() < 1e-6, "{m2}");
        assert_eq!(k.at_squared(1.7), 0.0);
        assert_eq!(k.at_squared(0.0), 5.0 / (PI * 1.69));
    }
}

//! Time means of sampled series, plain and circular (for angles).
//!
//! A sample at `t_i` stands for the interval `(t_{i-1}, t_i]` (a right
//! Riemann sum), clipped to start at `from`. For equally spaced samples of
//! a window of whole periods this is exact for any periodic signal that the
//! sampling resolves.

/// The weights of samples at increasing times, one at a time, for a mean
/// over `(from, last time]`: the part of `(t_{i-1}, t_i]` after `from`
/// (the first sample closes no interval: weight 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Weights {
    from: f64,
    prev: Option<f64>,
}

impl Weights {
    /// Weights of a mean over `(from, ...]`.
    pub(crate) fn new(from: f64) -> Self {
        Self { from, prev: None }
    }

    /// The weight of the sample at `t`.
    pub(crate) fn next(&mut self, t: f64) -> f64 {
        let prev = self.prev.unwrap_or(t);
        self.prev = Some(t);
        (t - prev.max(self.from)).max(0.0)
    }
}

fn weights(times: &[f64], from: f64) -> impl Iterator<Item = f64> + '_ {
    let mut w = Weights::new(from);
    times.iter().map(move |&t| w.next(t))
}

/// Time-weighted mean of `values` sampled at increasing `times`, over
/// `(from, last time]`. `None` if that window holds no time.
///
/// ```
/// use swirl_host::stats::mean::time_mean;
/// let t = [0.0, 1.0, 2.0, 3.0, 4.0];
/// let v = [9.0, 9.0, 1.0, 3.0, 5.0];
/// assert_eq!(time_mean(&t, &v, 1.0), Some(3.0));
/// assert_eq!(time_mean(&t, &v, 4.0), None);
/// ```
pub fn time_mean(times: &[f64], values: &[f64], from: f64) -> Option<f64> {
    let mut m = TimeMean::new(from);
    times.iter().zip(values).for_each(|(&t, &v)| m.add(t, v));
    m.mean()
}

/// [`time_mean`] accumulated one sample at a time (the same sums in the
/// same order, so the same bits).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct TimeMean {
    weights: Weights,
    sum: f64,
    total: f64,
}

impl TimeMean {
    /// A mean over `(from, ...]`.
    pub(crate) fn new(from: f64) -> Self {
        Self {
            weights: Weights::new(from),
            sum: 0.0,
            total: 0.0,
        }
    }

    /// Adds the sample `v` at time `t` (times increasing).
    pub(crate) fn add(&mut self, t: f64, v: f64) {
        let w = self.weights.next(t);
        self.sum += w * v;
        self.total += w;
    }

    /// The mean; `None` if the window holds no time yet.
    pub(crate) fn mean(&self) -> Option<f64> {
        (self.total > 0.0).then(|| self.sum / self.total)
    }
}

/// Time-weighted circular mean of angles in degrees over `(from, last
/// time]`: the direction of the mean of `e^{i theta}`, in (-180, 180], and
/// the length of that mean (1 when all angles agree, near 0 when they
/// spread round the circle). `None` if the window holds no time or the mean
/// vector vanishes.
pub fn circular_time_mean_deg(times: &[f64], angles_deg: &[f64], from: f64) -> Option<(f64, f64)> {
    circular(weights(times, from).zip(angles_deg.iter().copied()))
}

/// Unweighted circular mean of angles in degrees, in (-180, 180]; `None`
/// for no angles or a vanishing mean vector (170° and -170°: 180°).
pub(crate) fn circular_mean_deg(angles_deg: &[f64]) -> Option<f64> {
    circular(angles_deg.iter().map(|&a| (1.0, a))).map(|(m, _)| m)
}

/// Direction (degrees, (-180, 180]) and length of the weighted mean of
/// `e^{i theta}` over `(weight, theta_deg)` pairs.
fn circular(pairs: impl Iterator<Item = (f64, f64)>) -> Option<(f64, f64)> {
    let mut sum = CircularSum::default();
    for (w, a) in pairs {
        sum.add(w, a);
    }
    sum.mean()
}

/// The weighted sum of `e^{i theta}`, one angle at a time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct CircularSum {
    c: f64,
    s: f64,
    total: f64,
}

impl CircularSum {
    /// Adds angle `deg` (degrees) with weight `w`.
    pub(crate) fn add(&mut self, w: f64, deg: f64) {
        let r = deg.to_radians();
        self.c += w * r.cos();
        self.s += w * r.sin();
        self.total += w;
    }

    /// Direction (degrees, (-180, 180]) and length of the weighted mean;
    /// `None` without weight or for a vanishing mean vector.
    pub(crate) fn mean(&self) -> Option<(f64, f64)> {
        let (c, s, total) = (self.c, self.s, self.total);
        if total <= 0.0 || (c == 0.0 && s == 0.0) {
            return None;
        }
        let mut mean = s.atan2(c).to_degrees();
        if mean <= -180.0 {
            mean += 360.0;
        }
        Some((mean, (c * c + s * s).sqrt() / total))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_circular_mean_crosses_180() {
        let m = circular_mean_deg(&[170.0, -170.0]).unwrap();
        assert!((m - 180.0).abs() < 1e-9);
    }

    #[test]
    fn circular_mean_wraps_where_the_plain_mean_fails() {
        // Plain mean of 179 and -179 is 0, the wrong side of the circle.
        let m = circular_mean_deg(&[179.0, -179.0, 178.0, -178.0]).unwrap();
        assert!((m - 180.0).abs() < 1e-9, "{m}");
        let m = circular_mean_deg(&[10.0, 20.0, 30.0]).unwrap();
        assert!((m - 20.0).abs() < 1e-9, "{m}");
        let m = circular_mean_deg(&[-100.0, -80.0]).unwrap();
        assert!((m + 90.0).abs() < 1e-9, "{m}");
        assert_eq!(circular_mean_deg(&[]), None);
    }

    #[test]
    fn circular_resultant_measures_spread() {
        // The first sample closes no interval: weight 0.
        let t = [0.0, 1.0, 2.0, 3.0, 4.0];
        let (m, r) = circular_time_mean_deg(&t, &[99.0, 5.0, 5.0, 5.0, 5.0], 0.0).unwrap();
        assert!((m - 5.0).abs() < 1e-12 && (r - 1.0).abs() < 1e-12);
        let spread = [99.0, 0.0, 90.0, 180.0, 270.0];
        let (_, r) = circular_time_mean_deg(&t, &spread, 0.0).map_or((0.0, 0.0), |x| x);
        assert!(r < 1e-12);
    }

    #[test]
    fn window_clips_the_first_interval() {
        // Samples every 1; window (1.5, 3]: sample at 2 weighs 0.5, at 3 weighs 1.
        let t = [0.0, 1.0, 2.0, 3.0];
        let v = [0.0, 0.0, 3.0, 6.0];
        assert_eq!(time_mean(&t, &v, 1.5), Some((0.5 * 3.0 + 6.0) / 1.5));
        // A sine sampled over whole periods averages to zero.
        let n = 400;
        let t: Vec<f64> = (0..=n).map(|i| i as f64 * 0.05).collect();
        let v: Vec<f64> = t
            .iter()
            .map(|t| (std::f64::consts::TAU * t).sin() + 2.0)
            .collect();
        assert!((time_mean(&t, &v, 10.0).unwrap() - 2.0).abs() < 1e-12);
    }
}

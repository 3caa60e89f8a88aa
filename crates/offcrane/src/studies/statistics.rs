//! Statistics of lift attempts (issue 10): the sample moments and
//! percentiles of peaks over realisations, the Gumbel (type I extreme
//! value) fit of their maxima, and the most probable maximum of a long
//! Gaussian record.
//!
//! The Gumbel distribution of maxima, F(x) = exp(−exp(−(x − μ)/β)), has
//! mean μ + γ_E·β (γ_E = 0.5772…, Euler's constant) and standard deviation
//! π·β/√6. Two fits:
//!
//! * method of moments: β = s·√6/π, μ = x̄ − γ_E·β;
//! * maximum likelihood: β solves β = x̄ − Σxᵢe^{−xᵢ/β} / Σe^{−xᵢ/β}
//!   (the likelihood's stationarity in β after μ is eliminated), then
//!   μ = −β·ln((1/n)·Σe^{−xᵢ/β}); solved by Newton's method from the
//!   moments' β, the sums shifted by the largest sample for overflow.
//!
//! No maintained crate fits a Gumbel distribution by maximum likelihood
//! (statrs gives distributions, not estimators), so both are written here,
//! each a few lines, and tested against samples of a known distribution.

/// Euler's constant γ_E.
pub const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// Mean, standard deviation (n − 1 in the denominator), smallest and
/// largest of a sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Number of values.
    pub n: usize,
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (0 for one value).
    pub std_dev: f64,
    /// Smallest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
}

/// The moments of `x`, or `None` if it is empty.
pub fn moments(x: &[f64]) -> Option<Moments> {
    let n = x.len();
    if n == 0 {
        return None;
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let ss: f64 = x.iter().map(|v| (v - mean) * (v - mean)).sum();
    let std_dev = if n > 1 { (ss / (n - 1) as f64).sqrt() } else { 0.0 };
    let min = x.iter().copied().fold(f64::INFINITY, f64::min);
    let max = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    Some(Moments { n, mean, std_dev, min, max })
}

/// The `p`-th quantile (0 ≤ p ≤ 1) of `x` by linear interpolation between
/// order statistics (Hyndman and Fan's type 7, as numpy's default and R's):
/// h = (n − 1)·p, x₍⌊h⌋₎ + (h − ⌊h⌋)·(x₍⌊h⌋+1₎ − x₍⌊h⌋₎). `None` if `x` is
/// empty or `p` is outside [0, 1].
pub fn quantile(x: &[f64], p: f64) -> Option<f64> {
    if x.is_empty() || !(0.0..=1.0).contains(&p) {
        return None;
    }
    let mut s = x.to_vec();
    s.sort_by(f64::total_cmp);
    let h = (s.len() - 1) as f64 * p;
    let i = h.floor() as usize;
    let f = h - i as f64;
    Some(match s.get(i + 1) {
        Some(next) => s[i] + f * (next - s[i]),
        None => s[i],
    })
}

/// A Gumbel distribution of maxima: location μ and scale β (> 0), in the
/// unit of the data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gumbel {
    /// Location μ (the mode).
    pub location: f64,
    /// Scale β.
    pub scale: f64,
}

/// The plotting position of the `i`-th smallest (from 1) of `n` values,
/// i/(n + 1): the probability of non-exceedance a probability plot gives
/// it (Weibull's; its expected value under any continuous distribution).
pub fn plotting_position(i: usize, n: usize) -> f64 {
    i as f64 / (n as f64 + 1.0)
}

/// The Gumbel reduced variate of a probability of non-exceedance `p`
/// (0 < p < 1): y = −ln(−ln p), on which a Gumbel distribution's
/// quantiles x = μ + β·y lie on a straight line ([`Gumbel::quantile`]).
pub fn reduced_variate(p: f64) -> f64 {
    -(-p.ln()).ln()
}

impl Gumbel {
    /// F(x) = exp(−exp(−(x − μ)/β)).
    pub fn cdf(&self, x: f64) -> f64 {
        (-(-(x - self.location) / self.scale).exp()).exp()
    }

    /// The value not exceeded with probability `p` (0 < p < 1):
    /// μ − β·ln(−ln p).
    pub fn quantile(&self, p: f64) -> f64 {
        self.location - self.scale * (-p.ln()).ln()
    }

    /// Mean μ + γ_E·β.
    pub fn mean(&self) -> f64 {
        self.location + EULER_GAMMA * self.scale
    }

    /// Standard deviation π·β/√6.
    pub fn std_dev(&self) -> f64 {
        std::f64::consts::PI * self.scale / 6f64.sqrt()
    }

    /// The method-of-moments fit of `x` (at least two distinct values).
    pub fn fit_moments(x: &[f64]) -> Option<Gumbel> {
        let m = moments(x)?;
        (m.std_dev > 0.0).then(|| {
            let scale = m.std_dev * 6f64.sqrt() / std::f64::consts::PI;
            Gumbel { location: m.mean - EULER_GAMMA * scale, scale }
        })
    }

    /// The maximum-likelihood fit of `x` (at least two distinct values),
    /// by Newton's method on the scale's equation from the moments' fit;
    /// `None` if it does not converge to 1e-12 relative in 100 iterations.
    pub fn fit_max_likelihood(x: &[f64]) -> Option<Gumbel> {
        let start = Self::fit_moments(x)?;
        let n = x.len() as f64;
        let mean = x.iter().sum::<f64>() / n;
        let top = x.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        // g(β) = β − x̄ + Σxw/Σw, w = e^{−(x − top)/β}; g'(β) = 1 + (Σx²w·Σw − (Σxw)²)/(β²(Σw)²).
        let sums = |beta: f64| {
            x.iter().fold((0.0, 0.0, 0.0), |(s0, s1, s2), &v| {
                let w = (-(v - top) / beta).exp();
                (s0 + w, s1 + v * w, s2 + v * v * w)
            })
        };
        let mut beta = start.scale;
        for _ in 0..100 {
            let (s0, s1, s2) = sums(beta);
            let g = beta - mean + s1 / s0;
            let dg = 1.0 + (s2 * s0 - s1 * s1) / (beta * beta * s0 * s0);
            let next = beta - g / dg;
            let next = if next > 0.0 { next } else { 0.5 * beta };
            if (next - beta).abs() <= 1e-12 * beta {
                let (s0, _, _) = sums(next);
                let location = top - next * (s0 / n).ln();
                return Some(Gumbel { location, scale: next });
            }
            beta = next;
        }
        None
    }
}

/// The most probable maximum of a stationary Gaussian process of standard
/// deviation `sigma` about `mean` over `cycles` zero up-crossing periods
/// (n = T/Tz): μ + σ·√(2 ln n), the mode of the Rayleigh maxima's largest
/// for narrow-band response. `None` for fewer than two cycles.
pub fn most_probable_maximum(mean: f64, sigma: f64, cycles: f64) -> Option<f64> {
    (cycles > 1.0).then(|| mean + sigma * (2.0 * cycles.ln()).sqrt())
}

#[cfg(test)]
mod tests {

    #[test]
    fn plotting_positions_and_reduced_variates() {
        // The median of one value: F = 1/2, y = −ln(ln 2).
        assert_eq!(plotting_position(1, 1), 0.5);
        assert!((reduced_variate(plotting_position(1, 1)) + 2f64.ln().ln()).abs() < 1e-15);
        // Symmetric about the median: F(i) + F(n + 1 − i) = 1.
        for i in 1..=9 {
            assert!((plotting_position(i, 9) + plotting_position(10 - i, 9) - 1.0).abs() < 1e-15);
        }
        // The reduced variate of F(x) is (x − μ)/β on any Gumbel.
        let g = Gumbel { location: 3.0, scale: 0.5 };
        for x in [2.0, 3.0, 4.5] {
            assert!((reduced_variate(g.cdf(x)) - (x - 3.0) / 0.5).abs() < 1e-12);
        }
    }

    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// `n` values of a Gumbel(μ, β) by its inverse CDF.
    fn sample(g: &Gumbel, n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| g.quantile(rng.random::<f64>().clamp(1e-300, 1.0 - 1e-16))).collect()
    }

    #[test]
    fn moments_and_quantiles_of_a_small_sample() {
        let x = [3.0, 1.0, 4.0, 1.0, 5.0];
        let m = moments(&x).unwrap();
        assert_eq!((m.n, m.mean, m.min, m.max), (5, 2.8, 1.0, 5.0));
        // Σ(x − 2.8)² = 12.8, /4 (2.8 is not exact in binary: rounding).
        assert!((m.std_dev - 3.2f64.sqrt()).abs() < 1e-14);
        // Sorted 1 1 3 4 5: the median 3; p = 0.9 → h = 3.6 → 4 + 0.6.
        assert_eq!(quantile(&x, 0.5), Some(3.0));
        assert!((quantile(&x, 0.9).unwrap() - 4.6).abs() < 1e-12);
        assert_eq!(quantile(&x, 0.0), Some(1.0));
        assert_eq!(quantile(&x, 1.0), Some(5.0));
        assert_eq!(quantile(&[], 0.5), None);
        assert_eq!(quantile(&x, 1.5), None);
        assert_eq!(moments(&[]), None);
        assert_eq!(moments(&[2.0]).unwrap().std_dev, 0.0);
    }

    /// The distribution's own formulas: the CDF inverts the quantile, and
    /// the mean and standard deviation are those of a large sample.
    #[test]
    fn gumbel_functions_agree() {
        let g = Gumbel { location: 300e3, scale: 25e3 };
        for p in [0.01, 0.5, 0.9, 0.999] {
            assert!((g.cdf(g.quantile(p)) - p).abs() < 1e-12);
        }
        assert!((g.cdf(g.location) - (-1f64).exp()).abs() < 1e-15);
        let x = sample(&g, 200_000, 1);
        let m = moments(&x).unwrap();
        // Standard errors: σ/√n ≈ 72 N for the mean; the sd's is ~1.1 σ/√(2n).
        assert!((m.mean - g.mean()).abs() < 4.0 * g.std_dev() / (200_000f64).sqrt());
        assert!((m.std_dev / g.std_dev() - 1.0).abs() < 0.01);
    }

    /// Both fits find the parameters of samples of a known Gumbel within
    /// four standard errors (for maximum likelihood, ~0.78β/√n for μ and
    /// ~0.61β/√n for β; the moments' fit is a little less efficient, so
    /// it gets five); the likelihood's fit solves its own equation.
    #[test]
    fn fits_recover_a_known_distribution() {
        let g = Gumbel { location: 2.0, scale: 0.5 };
        for (n, seed) in [(500usize, 3u64), (5_000, 4), (50_000, 5)] {
            let x = sample(&g, n, seed);
            let se = g.scale / (n as f64).sqrt();
            let ml = Gumbel::fit_max_likelihood(&x).unwrap();
            assert!((ml.location - g.location).abs() < 4.0 * 0.78 * se, "n {n}: μ {}", ml.location);
            assert!((ml.scale - g.scale).abs() < 4.0 * 0.61 * se, "n {n}: β {}", ml.scale);
            let mm = Gumbel::fit_moments(&x).unwrap();
            assert!((mm.location - g.location).abs() < 5.0 * 0.78 * se, "n {n}: μ {}", mm.location);
            assert!((mm.scale - g.scale).abs() < 5.0 * 1.0 * se, "n {n}: β {}", mm.scale);
            // The stationarity conditions at the fit: β = x̄ − Σxw/Σw and
            // e^{−μ/β} = mean of e^{−x/β}.
            let w: Vec<f64> = x.iter().map(|v| (-(v - ml.location) / ml.scale).exp()).collect();
            let (s0, s1): (f64, f64) = (w.iter().sum(), x.iter().zip(&w).map(|(v, w)| v * w).sum());
            let mean = x.iter().sum::<f64>() / n as f64;
            assert!((ml.scale - (mean - s1 / s0)).abs() < 1e-9 * ml.scale);
            assert!((s0 / n as f64 - 1.0).abs() < 1e-9);
        }
        assert_eq!(Gumbel::fit_moments(&[1.0, 1.0]), None);
        assert_eq!(Gumbel::fit_max_likelihood(&[1.0]), None);
    }

    /// μ + σ√(2 ln n): 3 h of a 7 s zero-crossing period is 1 543 cycles,
    /// √(2 ln 1543) = 3.83 standard deviations.
    #[test]
    fn most_probable_maximum_of_a_long_record() {
        let n = 3.0 * 3600.0 / 7.0;
        let m = most_probable_maximum(100.0, 10.0, n).unwrap();
        assert!((m - (100.0 + 10.0 * (2.0 * n.ln()).sqrt())).abs() < 1e-12);
        assert!((m - 138.3).abs() < 0.1, "{m}");
        assert_eq!(most_probable_maximum(0.0, 1.0, 1.0), None);
    }
}

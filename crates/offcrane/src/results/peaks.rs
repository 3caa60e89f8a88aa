//! The summary's peaks, read from the integrator's continuous solution:
//! at every accepted step's end, at every located event (both sides of
//! it), and inside each step where a quantity has a maximum there.
//!
//! Inside a step [t₀, t₁] of size h each quantity v (a rope tension, the
//! hook load, the stroke, a reaction component or resultant, or a
//! component's negation for its minimum) is known at both ends together
//! with its time derivative there, v̇ = (v(t₁) − v(t₁ − ε))/ε with
//! ε = 10⁻⁵·h on the method's dense output (at the start the previous
//! end's, where the solution is smooth across it; after an event or a
//! corner of the inputs a forward difference). The cubic Hermite
//! polynomial p(θ) of these four values, θ = (t − t₀)/h,
//!
//! p(θ) = (2θ³ − 3θ² + 1)v₀ + (θ³ − 2θ² + θ)h v̇₀ + (3θ² − 2θ³)v₁ + (θ³ − θ²)h v̇₁,
//!
//! has its interior maxima where p′(θ) = aθ² + bθ + c = 0 with p″ < 0,
//! a = 6v₀ + 3hv̇₀ − 6v₁ + 3hv̇₁, b = −6v₀ − 4hv̇₀ + 6v₁ − 2hv̇₁, c = hv̇₀.
//! Where such a maximum exceeds both ends and the largest value so far, the
//! model is evaluated at it on the dense output (one evaluation gives every
//! quantity; candidates within 10⁻³ of the step of one already evaluated
//! share it), and that value of the continuous solution is the one kept.
//! Its error is that of the dense output plus ½|v̈|δt², δt the distance of
//! the Hermite polynomial's maximum to the true one (O(h³)). No output
//! sample enters: the summary is the same whatever the output interval,
//! and without any output.

use serde::Serialize;

use super::Sample;

/// The largest value of a quantity and when it occurred.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    /// The value (NaN when nothing was seen).
    pub value: f64,
    /// Its time, s (NaN when nothing was seen).
    pub t: f64,
}

impl Peak {
    const NONE: Peak = Peak { value: f64::NEG_INFINITY, t: f64::NAN };

    fn or_nan(self) -> Peak {
        if self.value == f64::NEG_INFINITY {
            Peak { value: f64::NAN, t: f64::NAN }
        } else {
            self
        }
    }
}

/// Extremes of one quantity over a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Extremes {
    /// Largest value.
    pub max: f64,
    /// Its time, s.
    pub max_t_s: f64,
    /// Smallest value.
    pub min: f64,
    /// Its time, s.
    pub min_t_s: f64,
}

/// Peaks of the loads at a connection: each component's extremes and the
/// resultants designers size for.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[allow(non_snake_case)]
pub struct ConnectionPeaks {
    /// Force along x of {2}, N.
    pub Fx_N: Extremes,
    /// Force along y of {2}, N.
    pub Fy_N: Extremes,
    /// Force along z of {2}, N.
    pub Fz_N: Extremes,
    /// Moment about x of {2}, N·m.
    pub Mx_N_m: Extremes,
    /// Moment about y of {2}, N·m.
    pub My_N_m: Extremes,
    /// Moment about z of {2}, N·m.
    pub Mz_N_m: Extremes,
    /// Largest √(Fx² + Fy²): radial force of a bearing, N.
    pub radial_force_max_N: f64,
    /// Largest |F|, N.
    pub force_max_N: f64,
    /// Largest √(Mx² + My²): overturning moment of a bearing, N·m.
    pub tilting_moment_max_N_m: f64,
}

/// Number of quantities whose maxima the summary tracks ([`signals`]).
pub const SIGNALS: usize = 34;

/// Index of the first of a connection's 15 quantities in [`signals`]:
/// its 6 components, their 6 negations, radial force, force, tilting moment.
const SLEW: usize = 4;
const PIN: usize = SLEW + 15;

/// The quantities whose maxima the summary tracks, at one state: hoist,
/// luffing rope tension, hook load, stroke, then for the slew bearing and
/// the foot pin each: [Fx, Fy, Fz, Mx, My, Mz], their negations (for the
/// minima), √(Fx² + Fy²), |F|, √(Mx² + My²).
pub fn signals(s: &Sample) -> [f64; SIGNALS] {
    let mut v = [0.0; SIGNALS];
    v[0] = s.hoist_tension;
    v[1] = s.luffing_tension;
    v[2] = s.hook_load;
    v[3] = s.sa_stroke;
    for (base, r) in [(SLEW, &s.slew_bearing), (PIN, &s.foot_pin)] {
        for i in 0..6 {
            v[base + i] = r[i];
            v[base + 6 + i] = -r[i];
        }
        v[base + 12] = r[0].hypot(r[1]);
        v[base + 13] = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
        v[base + 14] = r[3].hypot(r[4]);
    }
    v
}

/// The last point the peaks were read at: its time, the quantities and
/// (where known and valid for the next step) their time derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    t: f64,
    v: [f64; SIGNALS],
    rate: Option<[f64; SIGNALS]>,
}

/// The kind of each quantity of [`signals`], for its rounding: 0 a force
/// (N), 1 a moment (N·m), 2 the stroke (m).
const KIND: [u8; SIGNALS] = {
    let mut k = [0u8; SIGNALS];
    k[3] = 2;
    let mut i = 0;
    while i < 3 {
        // Mx, My, Mz, their negations and the tilting moment of each connection.
        k[SLEW + 3 + i] = 1;
        k[SLEW + 9 + i] = 1;
        k[PIN + 3 + i] = 1;
        k[PIN + 9 + i] = 1;
        i += 1;
    }
    k[SLEW + 14] = 1;
    k[PIN + 14] = 1;
    k
};

/// Relative rounding of a quantity against the largest magnitude of its
/// kind so far: a maximum that rises less above a step's ends is not
/// searched for (its value would change the summary by less).
const NOISE: f64 = 1e-9;

/// A bound, above 4/27 (by more than the rounding of the cubic's value),
/// on how far a cubic Hermite polynomial on [0, 1] rises above the larger
/// of its end values per unit of its end slopes' magnitudes: its basis
/// functions for the slopes, θ(1 − θ)² and −θ²(1 − θ), reach 4/27 at most,
/// and those for the values are non-negative and add up to 1.
const RISE: f64 = 0.15;

/// Fraction of a step by which the time derivatives are differenced.
const DIFFERENCE: f64 = 1e-5;
/// Candidates of one step nearer than this fraction share an evaluation.
const SHARED: f64 = 1e-3;

/// The peaks of a run's summary, built as the run goes (memory independent
/// of its length) from the continuous solution, as [the module](self)
/// says: hoist and luffing rope tension, hook load, shock absorber stroke,
/// the slew bearing and foot pin loads, and the last state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SummaryPeaks {
    best: [Peak; SIGNALS],
    /// The largest magnitude of each kind of quantity so far ([`KIND`]).
    scale: [f64; 3],
    previous: Option<Point>,
    /// The latest state read (a step's end, or an event's right-hand limit).
    pub last: Option<Sample>,
    /// Evaluations of the model made for the peaks inside steps (the time
    /// derivatives and the maxima), for the counts.
    pub evaluations: usize,
    /// The heave compensator's statistics.
    pub heave: HeaveStatistics,
}

impl Default for SummaryPeaks {
    fn default() -> Self {
        SummaryPeaks {
            best: [Peak::NONE; SIGNALS],
            scale: [0.0; 3],
            previous: None,
            last: None,
            evaluations: 0,
            heave: HeaveStatistics::default(),
        }
    }
}

/// The heave of the boom tip and the hook's residual heave over the time a
/// heave compensator works, for its efficiency: time averages by the
/// trapezoidal rule over the states read (every accepted step's end and
/// event), from `from` on and while the load is off the deck.
///
/// The hook's residual heave is its height less the hoist drive's
/// commanded travel, z_hook − s (the compensator's payout is what it
/// cancels the tip's heave with); each is measured about its first value
/// (so that the squares do not cancel), and its standard deviation is
/// √(⟨x²⟩ − ⟨x⟩²).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HeaveStatistics {
    /// Start of the window, s (`None`: no compensator to judge).
    pub from: Option<f64>,
    /// The first values (tip, hook), the last point (t, tip, hook).
    origin: Option<(f64, f64)>,
    last: Option<(f64, f64, f64)>,
    /// Time, ∫tip, ∫tip², ∫hook, ∫hook² (s, m·s, m²·s).
    sums: [f64; 5],
}

impl HeaveStatistics {
    /// Statistics from `from` (s) on.
    pub fn from(from: f64) -> Self {
        HeaveStatistics { from: Some(from), ..Default::default() }
    }

    fn take(&mut self, s: &Sample) {
        let Some(from) = self.from else { return };
        if s.t < from || s.load_state != 0 {
            self.last = None;
            return;
        }
        let (tip, hook) = (s.tip_z, s.load[2] - s.hoist_travel);
        let (tip0, hook0) = *self.origin.get_or_insert((tip, hook));
        let (x, y) = (tip - tip0, hook - hook0);
        if let Some((t0, x0, y0)) = self.last {
            let dt = s.t - t0;
            let half = 0.5 * dt;
            self.sums[0] += dt;
            self.sums[1] += half * (x0 + x);
            self.sums[2] += half * (x0 * x0 + x * x);
            self.sums[3] += half * (y0 + y);
            self.sums[4] += half * (y0 * y0 + y * y);
        }
        self.last = Some((s.t, x, y));
    }

    /// The standard deviations of the tip's heave and of the hook's
    /// residual heave, m (`None` before any time has passed in the window).
    pub fn deviations(&self) -> Option<(f64, f64)> {
        let [t, a, a2, b, b2] = self.sums;
        if self.from.is_none() || t <= 0.0 {
            return None;
        }
        let sd = |m: f64, m2: f64| (m2 / t - (m / t).powi(2)).max(0.0).sqrt();
        Some((sd(a, a2), sd(b, b2)))
    }
}

impl SummaryPeaks {
    /// No peaks yet, with the heave compensator's statistics `heave`.
    pub fn with_heave(heave: HeaveStatistics) -> Self {
        SummaryPeaks { heave, ..Self::default() }
    }

    /// Takes the values of the continuous solution at one instant.
    fn offer(&mut self, t: f64, v: &[f64; SIGNALS]) {
        for ((b, &x), &kind) in self.best.iter_mut().zip(v).zip(&KIND) {
            if x > b.value {
                *b = Peak { value: x, t };
            }
            let scale = &mut self.scale[kind as usize];
            *scale = scale.max(x.abs());
        }
    }

    /// Starts afresh at `s`: the initial state, or the state just after an
    /// event (the system in its new mode), which is read as a value of the
    /// solution; the next step's derivatives at its start are differenced
    /// anew.
    pub fn restart(&mut self, s: &Sample) {
        let v = signals(s);
        self.offer(s.t, &v);
        self.heave.take(s);
        self.previous = Some(Point { t: s.t, v, rate: None });
        self.last = Some(*s);
    }

    /// Takes an accepted step from the last point read to `end` (its end
    /// state, or an event's left-hand limit). `continued`: the solution is
    /// smooth across the step's start. `eval(t)` evaluates the model at time
    /// `t` of the step on its dense output (`None` if the values are not
    /// finite).
    pub fn step(&mut self, end: &Sample, continued: bool, eval: &mut dyn FnMut(f64) -> Option<Sample>) {
        let v1 = signals(end);
        self.offer(end.t, &v1);
        self.heave.take(end);
        let Some(start) = self.previous else {
            self.previous = Some(Point { t: end.t, v: v1, rate: None });
            self.last = Some(*end);
            return;
        };
        self.last = Some(*end);
        let (t0, t1) = (start.t, end.t);
        let h = t1 - t0;
        if h <= 0.0 {
            self.previous = Some(Point { t: t1, v: v1, rate: None });
            return;
        }
        let eps = DIFFERENCE * h;
        let mut rate_at = |this: &mut Self, t: f64, v: &[f64; SIGNALS], sign: f64| -> Option<[f64; SIGNALS]> {
            let s = eval(t + sign * eps)?;
            this.evaluations += 1;
            let w = signals(&s);
            this.offer(s.t, &w);
            Some(std::array::from_fn(|i| sign * (w[i] - v[i]) / eps))
        };
        let r0 = match (continued, start.rate) {
            (true, Some(r)) => Some(r),
            _ => rate_at(self, t0, &start.v, 1.0),
        };
        let r1 = rate_at(self, t1, &v1, -1.0);
        self.previous = Some(Point { t: t1, v: v1, rate: r1 });
        let (Some(r0), Some(r1)) = (r0, r1) else { return };
        // The interior maxima above the ends and the largest so far.
        let mut candidates = [(0.0, 0usize); SIGNALS];
        let mut count = 0;
        for i in 0..SIGNALS {
            let (p0, p1, m0, m1) = (start.v[i], v1[i], h * r0[i], h * r1[i]);
            // A rise above the ends below the rounding of the quantity's
            // kind (a moment that the joint does not carry, zero but for
            // rounding) is not a maximum.
            let (ends, noise) = (p0.max(p1), NOISE * self.scale[KIND[i] as usize]);
            // The cubic lies below its ends' larger value by no more than
            // 4/27 of each slope (the largest of its slope weights on
            // [0, 1]); one that cannot rise far enough is not solved for.
            let bound = ends + RISE * (m0.abs() + m1.abs());
            if bound <= ends + noise || bound <= self.best[i].value {
                continue;
            }
            if let Some((theta, p)) = hermite_maximum(p0, p1, m0, m1) {
                if p > ends + noise && p > self.best[i].value {
                    candidates[count] = (theta, i);
                    count += 1;
                }
            }
        }
        let candidates = &mut candidates[..count];
        candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut done = f64::NEG_INFINITY;
        for &(theta, _) in candidates.iter() {
            if theta - done < SHARED {
                continue;
            }
            done = theta;
            if let Some(s) = eval(t0 + theta * h) {
                self.evaluations += 1;
                self.offer(s.t, &signals(&s));
            }
        }
    }

    fn get(&self, i: usize) -> Peak {
        self.best[i].or_nan()
    }

    fn extremes(&self, i: usize) -> Extremes {
        let (hi, lo) = (self.get(i), self.get(i + 6));
        Extremes { max: hi.value, max_t_s: hi.t, min: -lo.value, min_t_s: lo.t }
    }

    fn connection(&self, base: usize) -> ConnectionPeaks {
        ConnectionPeaks {
            Fx_N: self.extremes(base),
            Fy_N: self.extremes(base + 1),
            Fz_N: self.extremes(base + 2),
            Mx_N_m: self.extremes(base + 3),
            My_N_m: self.extremes(base + 4),
            Mz_N_m: self.extremes(base + 5),
            radial_force_max_N: self.get(base + 12).value,
            force_max_N: self.get(base + 13).value,
            tilting_moment_max_N_m: self.get(base + 14).value,
        }
    }

    /// Peak tension of one hoist rope line, N.
    pub fn hoist_tension(&self) -> Peak {
        self.get(0)
    }

    /// Peak tension of one luffing rope line, N.
    pub fn luffing_tension(&self) -> Peak {
        self.get(1)
    }

    /// Peak hook load, N.
    pub fn hook_load(&self) -> Peak {
        self.get(2)
    }

    /// Peak shock absorber stroke, m.
    pub fn sa_stroke(&self) -> Peak {
        self.get(3)
    }

    /// The slew bearing's peaks.
    pub fn slew_bearing(&self) -> ConnectionPeaks {
        self.connection(SLEW)
    }

    /// The foot pin's peaks.
    pub fn foot_pin(&self) -> ConnectionPeaks {
        self.connection(PIN)
    }
}

/// The interior maximum (θ, p(θ)) with θ ∈ (0, 1) of the cubic Hermite
/// polynomial with values `p0`, `p1` and slopes `m0`, `m1` (per unit θ) at
/// θ = 0 and 1, if it has one (the largest, if two).
fn hermite_maximum(p0: f64, p1: f64, m0: f64, m1: f64) -> Option<(f64, f64)> {
    let a = 6.0 * p0 + 3.0 * m0 - 6.0 * p1 + 3.0 * m1;
    let b = -6.0 * p0 - 4.0 * m0 + 6.0 * p1 - 2.0 * m1;
    let c = m0;
    let value = |th: f64| {
        let (t2, t3) = (th * th, th * th * th);
        (2.0 * t3 - 3.0 * t2 + 1.0) * p0 + (t3 - 2.0 * t2 + th) * m0 + (3.0 * t2 - 2.0 * t3) * p1 + (t3 - t2) * m1
    };
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 || !scale.is_finite() {
        return None;
    }
    let mut roots = [f64::NAN; 2];
    if a.abs() <= 1e-12 * scale {
        roots[0] = -c / b;
    } else {
        let disc = b * b - 4.0 * a * c;
        if disc < 0.0 {
            return None;
        }
        let q = -0.5 * (b + b.signum() * disc.sqrt());
        roots = [q / a, if q != 0.0 { c / q } else { f64::NAN }];
    }
    roots
        .into_iter()
        .filter(|&th| th > 0.0 && th < 1.0 && 2.0 * a * th + b < 0.0)
        .map(|th| (th, value(th)))
        .max_by(|x, y| x.1.total_cmp(&y.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_hermite_maximum_of_a_cubic_is_its_own() {
        // v(θ) = sin(πθ): the Hermite polynomial of its ends has its
        // maximum at θ = ½ by symmetry, of value 1/2 + π/8.
        let pi = std::f64::consts::PI;
        let (th, p) = hermite_maximum(0.0, 0.0, pi, -pi).unwrap();
        assert!((th - 0.5).abs() < 1e-15);
        // h₁₀(½)·π − h₁₁(½)·π = π/8 + π/8.
        assert!((p - pi / 4.0).abs() < 1e-15, "{p}");
        // A cubic is reproduced: v = θ − θ³ has its maximum at 1/√3.
        let v = |t: f64| t - t * t * t;
        let (th, p) = hermite_maximum(v(0.0), v(1.0), 1.0, -2.0).unwrap();
        assert!((th - 1.0 / 3f64.sqrt()).abs() < 1e-14, "{th}");
        assert!((p - v(th)).abs() < 1e-15);
        // Monotonic or minimum only: none.
        assert!(hermite_maximum(0.0, 1.0, 1.0, 1.0).is_none());
        assert!(hermite_maximum(0.0, 0.0, -1.0, 1.0).is_none());
    }

    /// The bound that lets a quantity go unsolved holds for every cubic,
    /// and 4/27 is its least value: a slope alone at one end rises that far.
    #[test]
    fn a_cubic_rises_above_its_ends_by_at_most_four_27ths_of_its_slopes() {
        let mut next = crate::results::tests::xorshift(11);
        let mut unit = || (next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        let mut highest = 0.0f64;
        for _ in 0..200_000 {
            let (p0, p1, m0, m1) = (unit(), unit(), 4.0 * unit(), 4.0 * unit());
            if let Some((_, p)) = hermite_maximum(p0, p1, m0, m1) {
                let rise = (p - p0.max(p1)) / (m0.abs() + m1.abs());
                assert!(rise <= 4.0 / 27.0 + 1e-12, "{p0} {p1} {m0} {m1}: {rise}");
                highest = highest.max(rise);
            }
        }
        const { assert!(RISE > 4.0 / 27.0) };
        let (_, p) = hermite_maximum(0.0, 0.0, 1.0, 0.0).unwrap();
        assert!((p - 4.0 / 27.0).abs() < 1e-15, "{p}");
        assert!(highest > 0.9 * 4.0 / 27.0, "{highest}");
    }

    #[test]
    fn a_maximum_inside_a_step_is_found_on_the_dense_output() {
        // v(t) = 1 − (t − 0.37)² on one step [0, 1]: the ends read 0.8631
        // and 0.6031; the maximum, 1 at t = 0.37, lies between.
        let sample = |t: f64| Sample { t, hoist_tension: 1.0 - (t - 0.37) * (t - 0.37), ..Sample::default() };
        let mut p = SummaryPeaks::default();
        p.restart(&sample(0.0));
        p.step(&sample(1.0), false, &mut |t| Some(sample(t)));
        let peak = p.hoist_tension();
        // The parabola is a cubic: the Hermite maximum is exact but for the
        // derivatives' differencing (ε = 1e-5: slope error 1e-5).
        assert!((peak.t - 0.37).abs() < 1e-5, "{peak:?}");
        assert!((peak.value - 1.0).abs() < 1e-10, "{peak:?}");
        assert_eq!(p.evaluations, 3);
        // A minimum of a component is its negation's maximum.
        assert_eq!(p.slew_bearing().Fx_N.min, 0.0);
    }

    /// Steps of 0.1 s over v(t) = 5 cos(3(t − 0.7237)), each continuing the
    /// last, fed as an integrator's observer would.
    fn stepped(v: impl Fn(f64) -> f64, steps: usize, h: f64) -> SummaryPeaks {
        let sample = |t: f64| Sample { t, hoist_tension: v(t), ..Sample::default() };
        let mut p = SummaryPeaks::default();
        p.restart(&sample(0.0));
        for k in 1..=steps {
            p.step(&sample(k as f64 * h), k > 1, &mut |t| Some(sample(t)));
        }
        p
    }

    #[test]
    fn a_cosine_peak_between_step_ends_is_read_at_its_maximum() {
        let v = |t: f64| 5.0 * (3.0 * (t - 0.7237)).cos();
        let p = stepped(v, 20, 0.1);
        let peak = p.hoist_tension();
        // The Hermite maximum is off by O(h³) in time (here about 1e-4 s),
        // the value by ½|v̈|δt² = ½·45·1e-8 ≈ 2e-7; the step ends alone read
        // 5 cos(3·0.0237) = 4.987.
        assert!((peak.t - 0.7237).abs() < 2e-4, "{peak:?}");
        assert!((peak.value - 5.0).abs() < 1e-6, "{peak:?}");
        // One difference a step, and one evaluation at the maximum.
        assert_eq!(p.evaluations, 1 + 20 + 1);
    }

    #[test]
    fn a_peak_at_the_end_is_not_extrapolated() {
        let p = stepped(|t| t, 10, 1.0);
        assert_eq!(p.hoist_tension(), Peak { value: 10.0, t: 10.0 });
        // Only the differences: a straight line has no maximum inside.
        assert_eq!(p.evaluations, 1 + 10);
        // Nothing seen: NaN.
        assert!(SummaryPeaks::default().hoist_tension().value.is_nan());
    }
}

//! ROS34PW2, an adaptive Rosenbrock-W method for stiff problems: four
//! stages, order 3 with an embedded solution of order 2 for error control,
//! L-stable (R(∞) = 0; the embedded method is A-stable, R̂(∞) ≈ 0.48),
//! stiffly accurate (the solution is the last stage's value plus its own
//! increment, so very stiff components land on their quasi-static value)
//! and a W-method: its order conditions hold for ANY matrix in place of the
//! Jacobian, so a system may supply only the dominant, stiff part of ∂f/∂y
//! (the flexible crane's structural modes) or a stale one without losing
//! the order; the approximation changes the error constants and decides
//! the stability. Its authors designed it for partial differential
//! algebraic equations of index 1.
//!
//! Source of the coefficients: J. Rang and L. Angermann, *New Rosenbrock
//! W-methods of order 3 for partial differential algebraic equations of
//! index 1*, BIT Numer. Math. 45 (2005) 761–787, method ROS34PW2, as
//! tabulated (α, Γ, b, b̂ to 17 digits) in PETSc's `src/ts/impls/rosw/rosw.c`
//! (`TSROSWRA34PW2`) and identically in MATLODE's
//! `Coefficients_ROS34PW2.m`. The tests check the W-method order conditions
//! up to order 3 (order 2 for the embedded solution) on these digits, the
//! stability functions (L-stability, R̂(∞)), and the convergence orders of
//! both solutions with the exact Jacobian, a finite-difference one and
//! J = 0.
//!
//! # The scheme
//!
//! In the form of Hairer & Wanner (*Solving ODEs II*, §IV.7), with W ≈ ∂f/∂y
//! and f_t ≈ ∂f/∂t at (t₀, y₀),
//!
//! (I − γhW) kᵢ = h f(t₀ + αᵢh, y₀ + Σⱼ<ᵢ αᵢⱼkⱼ) + hW Σⱼ<ᵢ γᵢⱼkⱼ + γᵢh² f_t,
//! y₁ = y₀ + Σ bᵢkᵢ, ŷ₁ = y₀ + Σ b̂ᵢkᵢ (αᵢ = Σⱼ αᵢⱼ, γᵢ = Σⱼ≤ᵢ γᵢⱼ),
//!
//! which is computed in the variables uᵢ = Σⱼ≤ᵢ γᵢⱼkⱼ so that W appears only
//! in the one matrix I − γhW (no products W·v, which a system that only
//! solves with it could not form):
//!
//! (I − γhW) uᵢ = γh f(t₀ + αᵢh, y₀ + Σⱼ<ᵢ aᵢⱼuⱼ) + γ Σⱼ<ᵢ cᵢⱼuⱼ + γγᵢh² f_t,
//!
//! with a = αΓ⁻¹, c = −Γ⁻¹ off the diagonal, m = bᵀΓ⁻¹ (computed from the
//! published tableau at compile time).
//!
//! # The time derivative
//!
//! A non-autonomous problem is the autonomous one in (y, t), whose Jacobian
//! is [[∂f/∂y, ∂f/∂t], [0, 0]]; the γᵢh² f_t term is that matrix's last
//! column. As the method is a W-method, any approximation of that column
//! keeps the order, even none (the tests check order 3 without it), so
//! f_t is a matter of error constants and stability only. It is included by
//! default, approximated by a forward difference at the step start: one
//! extra evaluation per attempt, with an increment √(ε·max(10⁻⁵, |t|)) (as
//! in Hairer's RODAS), capped at h so that it never leaves the step (the
//! driver ends steps at the input corners). Its effect is small for this
//! method: the last stage, which gives the stiff components their value
//! (stiffly accurate), has γ₄ = Σⱼ γ₄ⱼ = 0 and so no f_t term. On the
//! Prothero–Robinson problem y' = λ(y − sin 3t) + 3 cos 3t over 10 s the
//! global errors with and without it agree to a few digits for fixed steps
//! and for λ from −1 to −10⁶; adaptively (rtol 10⁻⁶) they are up to 5× smaller
//! with it at λ ≈ −10³, the same elsewhere. Where right-hand sides are
//! expensive and the inputs smooth, [`Rosenbrock::time_derivative`] = false
//! saves a fifth of the evaluations.
//!
//! # The linear systems
//!
//! Each attempt asks the system [`OdeSystem::prepare_w`] with (t₀, y₀, γh).
//! A system that supplies its own approximation factors I − γhJ there and
//! solves with it in [`OdeSystem::solve_w`]; it is asked at every attempt
//! (step size and point change) and may cache what it likes. Otherwise the
//! stepper forms a dense J by forward differences (n evaluations, counted)
//! and factors I − γhJ by LU with partial pivoting, in place in storage
//! allocated by [`Stepper::init`] (no allocation per step). The difference
//! Jacobian is reused across steps and formed anew only
//! - before the first step,
//! - after a rejected step (unless it was formed at the very point the
//!   retry starts from). When a J from an earlier point was used, it is
//!   formed at once, within the rejected attempt; if I − γhJ has changed
//!   by more than 0.01 (row-sum norm of γh·ΔJ) and the error norm was at
//!   most 8, J is the likelier culprit and the same step size is retried
//!   (on van der Pol's oscillator this halves the rejections),
//! - after a restart: when the attempt does not continue the last accepted
//!   step (t, y or f differ from its end: an event, a reset, an input
//!   corner),
//! - when the step size differs from the one it was formed with by more
//!   than a factor [`Rosenbrock::JACOBIAN_STEP_RATIO`] (2) either way.
//!
//! I − γhJ is refactored whenever γh changes. A singular matrix (from the
//! system or the LU) or a non-finite stage rejects the step with a smaller
//! one.
//!
//! # Rosenbrock or DOPRI5
//!
//! Use this method when the problem is stiff: fast modes that are heavily
//! damped (or filtered out) and do not matter for the answer, e.g. the
//! crane's structural modes (real eigenvalues to −5000 1/s, oscillations to
//! 2000 rad/s) under motions of 1–100 rad/s. An explicit method must then
//! step at the fast time scale for stability alone; this one steps at the
//! scale of the motion that matters, at the price of a linear solve per
//! stage and third order. For non-stiff problems, or when the fast modes
//! themselves must be resolved, [`super::Dopri5`] (fifth order, no linear
//! algebra) is cheaper per unit of accuracy.
//!
//! Dense output is the cubic Hermite interpolant from y and f at both ends
//! of the step (third order, as the method), as for [`super::Rk4`].

use nalgebra::DMatrix;

use super::{OdeSystem, StepAttempt, Stepper};

const STAGES: usize = 4;

// The coefficients are kept with the digits they are published with.

/// γ, the diagonal of Γ.
#[allow(clippy::excessive_precision)]
pub(super) const GAMMA: f64 = 4.3586652150845900e-01;
/// αᵢⱼ (strictly lower triangular), Rang & Angermann (2005), ROS34PW2.
#[allow(clippy::excessive_precision)]
pub(super) const ALPHA: [[f64; STAGES]; STAGES] = [
    [0.0, 0.0, 0.0, 0.0],
    [8.7173304301691801e-01, 0.0, 0.0, 0.0],
    [8.4457060015369423e-01, -1.1299064236484185e-01, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
];
/// γᵢⱼ (lower triangular, γ on the diagonal).
#[allow(clippy::excessive_precision)]
pub(super) const GAMMA_IJ: [[f64; STAGES]; STAGES] = [
    [GAMMA, 0.0, 0.0, 0.0],
    [-8.7173304301691801e-01, GAMMA, 0.0, 0.0],
    [-9.0338057013044082e-01, 5.4180672388095326e-02, GAMMA, 0.0],
    [2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, GAMMA],
];
/// Weights of the third-order solution.
#[allow(clippy::excessive_precision)]
pub(super) const B: [f64; STAGES] =
    [2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00, 4.3586652150845900e-01];
/// Weights of the embedded second-order solution.
#[allow(clippy::excessive_precision)]
pub(super) const B_HAT: [f64; STAGES] =
    [3.7810903145819369e-01, -9.6042292212423178e-02, 5.0000000000000000e-01, 2.1793326075422950e-01];

/// A step rejected with a difference Jacobian formed at an earlier point is
/// retried with the same size and a fresh Jacobian if its error norm is at
/// most this and the iteration matrix has changed by more than
/// [`STALE_CHANGE`] (row-sum norm of γh·(J_new − J_old)).
const STALE_RETRY_ERROR: f64 = 8.0;
/// See [`STALE_RETRY_ERROR`].
const STALE_CHANGE: f64 = 1e-2;

/// The tableau in the variables uᵢ = Σⱼ≤ᵢ γᵢⱼkⱼ.
pub(super) struct Transformed {
    /// aᵢⱼ = (αΓ⁻¹)ᵢⱼ, strictly lower.
    pub a: [[f64; STAGES]; STAGES],
    /// γ·cᵢⱼ = −γ(Γ⁻¹)ᵢⱼ for j < i.
    pub gc: [[f64; STAGES]; STAGES],
    /// Stage times αᵢ = Σⱼ αᵢⱼ.
    pub alpha: [f64; STAGES],
    /// γ·γᵢ, γᵢ = Σⱼ≤ᵢ γᵢⱼ, the coefficients of h² f_t.
    pub ggi: [f64; STAGES],
    /// mᵢ = (bᵀΓ⁻¹)ᵢ: y₁ = y₀ + Σ mᵢuᵢ.
    pub m: [f64; STAGES],
    /// (bᵀ − b̂ᵀ)Γ⁻¹: y₁ − ŷ₁ = Σ eᵢuᵢ.
    pub e: [f64; STAGES],
}

const fn transform() -> Transformed {
    // Γ⁻¹ by forward substitution, column by column.
    let mut inv = [[0.0; STAGES]; STAGES];
    let mut col = 0;
    while col < STAGES {
        let mut i = 0;
        while i < STAGES {
            let mut acc = if i == col { 1.0 } else { 0.0 };
            let mut j = 0;
            while j < i {
                acc -= GAMMA_IJ[i][j] * inv[j][col];
                j += 1;
            }
            inv[i][col] = acc / GAMMA_IJ[i][i];
            i += 1;
        }
        col += 1;
    }
    let mut t = Transformed {
        a: [[0.0; STAGES]; STAGES],
        gc: [[0.0; STAGES]; STAGES],
        alpha: [0.0; STAGES],
        ggi: [0.0; STAGES],
        m: [0.0; STAGES],
        e: [0.0; STAGES],
    };
    let mut i = 0;
    while i < STAGES {
        let mut j = 0;
        while j < STAGES {
            let mut acc = 0.0;
            let mut k = 0;
            while k < STAGES {
                acc += ALPHA[i][k] * inv[k][j];
                k += 1;
            }
            t.a[i][j] = acc;
            if j < i {
                t.gc[i][j] = -GAMMA * inv[i][j];
            }
            t.alpha[i] += ALPHA[i][j];
            t.ggi[i] += GAMMA * GAMMA_IJ[i][j];
            t.m[i] += B[j] * inv[j][i];
            t.e[i] += (B[j] - B_HAT[j]) * inv[j][i];
            j += 1;
        }
        i += 1;
    }
    t
}

/// The transformed tableau.
pub(super) const T: Transformed = transform();

/// ROS34PW2 (Rang & Angermann, BIT 45 (2005) 761–787), an adaptive
/// Rosenbrock-W method of order 3 with an embedded order-2 error estimate:
/// L-stable, stiffly accurate, four stages, one linear solve with
/// I − γhJ per stage (γ ≈ 0.4359).
///
/// Use it for stiff problems, where fast modes are heavily damped and do
/// not matter for the answer (the flexible crane's structural modes under
/// the load's motion): it steps at the scale of the slow motion, where an
/// explicit method is held to the fast one by stability. For non-stiff
/// problems [`super::Dopri5`] is cheaper.
///
/// Being a W-method, it keeps its order with any approximation J of ∂f/∂y;
/// the approximation decides the stability (the stiff part must be in it)
/// and the error constants. A system supplies its own through
/// [`OdeSystem::prepare_w`] (called once per attempt with (t₀, y₀, γh))
/// and [`OdeSystem::solve_w`] (four calls per attempt). Otherwise the
/// stepper forms J by forward differences (`dim` evaluations) and factors
/// I − γhJ by LU in place; that J is kept across steps and formed anew
/// before the first step, after a rejection (when J was from an earlier
/// point and has changed notably, the same step size is retried with the
/// fresh one), after a restart (events, input corners), and when the step
/// size has changed by more than [`Rosenbrock::JACOBIAN_STEP_RATIO`] since.
///
/// Evaluations per attempt: three stages and, with
/// [`Rosenbrock::time_derivative`], one for ∂f/∂t by a forward difference;
/// on acceptance one more, f(t₁, y₁), which the driver reuses as the next
/// step's f₀ and which completes the cubic Hermite dense output; plus
/// `dim` per difference Jacobian. All are counted in
/// [`StepAttempt::evaluations`]. Error control as in [`super::Dopri5`]: RMS
/// norm of y₁ − ŷ₁ scaled by atol + rtol·max(|y₀|, |y₁|), step factor
/// 0.9·err^(−1/3) within [0.2, 5], no growth right after a rejection.
#[derive(Debug, Clone)]
pub struct Rosenbrock {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// First step tried, s.
    pub first_step: f64,
    /// Whether to include the ∂f/∂t term of non-autonomous problems (one
    /// evaluation per attempt; on by default). Off, the method keeps its
    /// order (a W-method may approximate the Jacobian of the problem in
    /// (y, t) by [[J, 0], [0, 0]]); in the tests the term changed errors
    /// little (at most 5×, on a stiff Prothero–Robinson problem), so it
    /// may be switched off where evaluations are expensive and the inputs
    /// smooth, saving a fifth of them.
    pub time_derivative: bool,
    /// A fixed step, s, with the error control switched off (for
    /// convergence tests of the method itself).
    pub(crate) fixed_step: Option<f64>,
    u: [Vec<f64>; STAGES],
    ft: Vec<f64>,
    ystage: Vec<f64>,
    fstage: Vec<f64>,
    ynew: Vec<f64>,
    err: Vec<f64>,
    y0: Vec<f64>,
    f0: Vec<f64>,
    y1: Vec<f64>,
    f1: Vec<f64>,
    last_h: f64,
    last_t1: f64,
    have_last: bool,
    rejected_last: bool,
    jac: DMatrix<f64>,
    jac_old: DMatrix<f64>,
    jac_valid: bool,
    jac_stale: bool,
    jac_t: f64,
    jac_y: Vec<f64>,
    jac_h: f64,
    lu: DMatrix<f64>,
    piv: Vec<usize>,
    lu_gamma_h: Option<f64>,
    jacobians: usize,
    decompositions: usize,
}

impl Rosenbrock {
    /// The difference Jacobian is formed anew when the step size differs
    /// from the one it was formed with by more than this factor (either
    /// way): a large change of step size means that the solution has
    /// changed character, and the step's stability then rests on a current
    /// J.
    pub const JACOBIAN_STEP_RATIO: f64 = 2.0;

    /// With relative and absolute tolerances.
    pub fn new(rtol: f64, atol: f64) -> Self {
        Rosenbrock {
            rtol,
            atol,
            first_step: 1e-4,
            time_derivative: true,
            fixed_step: None,
            u: Default::default(),
            ft: Vec::new(),
            ystage: Vec::new(),
            fstage: Vec::new(),
            ynew: Vec::new(),
            err: Vec::new(),
            y0: Vec::new(),
            f0: Vec::new(),
            y1: Vec::new(),
            f1: Vec::new(),
            last_h: 0.0,
            last_t1: f64::NAN,
            have_last: false,
            rejected_last: false,
            jac: DMatrix::zeros(0, 0),
            jac_old: DMatrix::zeros(0, 0),
            jac_valid: false,
            jac_stale: true,
            jac_t: f64::NAN,
            jac_y: Vec::new(),
            jac_h: f64::NAN,
            lu: DMatrix::zeros(0, 0),
            piv: Vec::new(),
            lu_gamma_h: None,
            jacobians: 0,
            decompositions: 0,
        }
    }

    /// Difference Jacobians formed since [`Stepper::init`] (each costs
    /// `dim` right-hand-side evaluations, included in the counts the
    /// driver reports); zero when the system supplies its own.
    pub fn jacobian_evaluations(&self) -> usize {
        self.jacobians
    }

    /// LU decompositions of I − γhJ done by the stepper since
    /// [`Stepper::init`] (none when the system supplies its own solves).
    pub fn decompositions(&self) -> usize {
        self.decompositions
    }

    /// The local error estimate y₁ − ŷ₁ of the last attempt.
    #[cfg(test)]
    pub(crate) fn error_estimate(&self) -> &[f64] {
        &self.err
    }

    /// Whether the difference Jacobian must be formed for an attempt of
    /// size `h` from (t, y) with derivative f0.
    fn needs_jacobian(&self, t: f64, y: &[f64], f0: &[f64], h: f64) -> bool {
        if !self.jac_valid {
            return true;
        }
        if t == self.jac_t && y == &self.jac_y[..] {
            // Formed at this very point (a retry after a rejection).
            return false;
        }
        let continuing = self.have_last && t == self.last_t1 && y == &self.y1[..] && f0 == &self.f1[..];
        let ratio = h / self.jac_h;
        self.jac_stale || !continuing || !(1.0 / Self::JACOBIAN_STEP_RATIO..=Self::JACOBIAN_STEP_RATIO).contains(&ratio)
    }

    /// Forms J ≈ ∂f/∂y at (t, y) by forward differences for steps of about
    /// `h`; returns the evaluations used.
    fn form_jacobian<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64], f0: &[f64], h: f64) -> usize {
        let n = y.len();
        self.ystage.copy_from_slice(y);
        for j in 0..n {
            let yj = y[j];
            // Increment as in Hairer's RODAS; made exactly representable.
            let delta = (f64::EPSILON * yj.abs().max(1e-5)).sqrt();
            self.ystage[j] = yj + delta;
            let delta = self.ystage[j] - yj;
            sys.rhs(t, &self.ystage, &mut self.fstage);
            for i in 0..n {
                self.jac[(i, j)] = (self.fstage[i] - f0[i]) / delta;
            }
            self.ystage[j] = yj;
        }
        self.jacobians += 1;
        self.jac_valid = true;
        self.jac_stale = false;
        self.jac_t = t;
        self.jac_y.copy_from_slice(y);
        self.jac_h = h;
        self.lu_gamma_h = None;
        n
    }

    fn reject(&mut self, h: f64, factor: f64, evaluations: usize) -> StepAttempt {
        self.rejected_last = true;
        self.jac_stale = true;
        StepAttempt { accepted: false, next_step: factor * h, evaluations }
    }
}

impl Stepper for Rosenbrock {
    fn name(&self) -> &'static str {
        "ros34pw2"
    }
    fn remedy(&self) -> &'static str {
        "the tolerance may be too tight (rtol, atol), or the equations blow up (look for extreme values: rope EA, \
         damping times, a light sheave or load)"
    }

    fn init(&mut self, dim: usize) {
        for v in self.u.iter_mut() {
            *v = vec![0.0; dim];
        }
        for v in [
            &mut self.ft,
            &mut self.ystage,
            &mut self.fstage,
            &mut self.ynew,
            &mut self.err,
            &mut self.y0,
            &mut self.f0,
            &mut self.y1,
            &mut self.f1,
            &mut self.jac_y,
        ] {
            *v = vec![0.0; dim];
        }
        self.jac = DMatrix::zeros(dim, dim);
        self.jac_old = DMatrix::zeros(dim, dim);
        self.lu = DMatrix::zeros(dim, dim);
        self.piv = vec![0; dim];
        self.last_h = 0.0;
        self.last_t1 = f64::NAN;
        self.have_last = false;
        self.rejected_last = false;
        self.jac_valid = false;
        self.jac_stale = true;
        self.lu_gamma_h = None;
        self.jacobians = 0;
        self.decompositions = 0;
    }

    fn initial_step(&self) -> f64 {
        self.fixed_step.unwrap_or(self.first_step)
    }

    fn attempt<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64], f0: &[f64], h: f64) -> StepAttempt {
        let n = y.len();
        let gh = GAMMA * h;
        let mut evaluations = 0;

        // The linear systems: the system's own, or a difference Jacobian.
        let own = match sys.prepare_w(t, y, gh) {
            Some(true) => true,
            Some(false) => return self.reject(h, 0.25, evaluations),
            None => false,
        };
        if !own {
            if self.needs_jacobian(t, y, f0, h) {
                evaluations += self.form_jacobian(sys, t, y, f0, h);
            }
            if self.lu_gamma_h != Some(gh) {
                self.lu.copy_from(&self.jac);
                self.lu.scale_mut(-gh);
                for i in 0..n {
                    self.lu[(i, i)] += 1.0;
                }
                self.decompositions += 1;
                if lu_factor(&mut self.lu, &mut self.piv) {
                    self.lu_gamma_h = Some(gh);
                } else {
                    self.lu_gamma_h = None;
                    return self.reject(h, 0.25, evaluations);
                }
            }
        }

        // f_t by a forward difference within the step.
        let dt = (f64::EPSILON * t.abs().max(1e-5)).sqrt().min(h);
        let dt = (t + dt) - t;
        if self.time_derivative && dt > 0.0 {
            sys.rhs(t + dt, y, &mut self.ft);
            evaluations += 1;
            for i in 0..n {
                self.ft[i] = (self.ft[i] - f0[i]) / dt;
            }
        } else {
            self.ft.fill(0.0);
        }

        // Stages.
        for s in 0..STAGES {
            let (done, rest) = self.u.split_at_mut(s);
            let us = &mut rest[0];
            let fs: &[f64] = if s == 0 {
                f0
            } else {
                for k in 0..n {
                    let mut acc = y[k];
                    for j in 0..s {
                        acc += T.a[s][j] * done[j][k];
                    }
                    self.ystage[k] = acc;
                }
                sys.rhs(t + T.alpha[s] * h, &self.ystage, &mut self.fstage);
                evaluations += 1;
                &self.fstage
            };
            let cft = T.ggi[s] * h * h;
            for k in 0..n {
                let mut acc = gh * fs[k] + cft * self.ft[k];
                for j in 0..s {
                    acc += T.gc[s][j] * done[j][k];
                }
                us[k] = acc;
            }
            if own {
                sys.solve_w(us);
            } else {
                lu_solve(&self.lu, &self.piv, us);
            }
            if us.iter().any(|v| !v.is_finite()) {
                return self.reject(h, 0.1, evaluations);
            }
        }

        // Solution and error estimate, RMS norm scaled by
        // atol + rtol·max(|y0|, |y1|).
        let mut sum = 0.0;
        for k in 0..n {
            let (mut y1, mut e) = (y[k], 0.0);
            for s in 0..STAGES {
                y1 += T.m[s] * self.u[s][k];
                e += T.e[s] * self.u[s][k];
            }
            self.ynew[k] = y1;
            self.err[k] = e;
            let sc = self.atol + self.rtol * y[k].abs().max(y1.abs());
            let r = e / sc;
            sum += r * r;
        }
        let err = (sum / n.max(1) as f64).sqrt();

        let next_step = match self.fixed_step {
            Some(fixed) => fixed,
            None => {
                if !err.is_finite() {
                    return self.reject(h, 0.1, evaluations);
                }
                // Exponent from the embedded order 2.
                let fac = (0.9 * err.powf(-1.0 / 3.0)).clamp(0.2, 5.0);
                if err > 1.0 {
                    let fresh = t == self.jac_t && y == &self.jac_y[..];
                    let mut factor = fac.min(1.0);
                    if !own && !fresh && err <= STALE_RETRY_ERROR {
                        // The difference Jacobian is from an earlier point:
                        // form it here (the retry will use it) and, if the
                        // iteration matrix has changed, blame it rather
                        // than the step size and retry the same step.
                        self.jac_old.copy_from(&self.jac);
                        evaluations += self.form_jacobian(sys, t, y, f0, h);
                        if iteration_matrix_change(&self.jac, &self.jac_old, gh) > STALE_CHANGE {
                            factor = 1.0;
                        }
                    }
                    return self.reject(h, factor, evaluations);
                }
                h * if self.rejected_last { fac.min(1.0) } else { fac }
            }
        };
        self.rejected_last = false;
        std::mem::swap(&mut self.y1, &mut self.ynew);
        sys.rhs(t + h, &self.y1, &mut self.f1);
        evaluations += 1;
        self.y0.copy_from_slice(y);
        self.f0.copy_from_slice(f0);
        self.last_h = h;
        self.last_t1 = t + h;
        self.have_last = true;
        StepAttempt { accepted: true, next_step, evaluations }
    }

    fn end(&self) -> (&[f64], &[f64]) {
        (&self.y1, &self.f1)
    }

    fn interpolate(&self, theta: f64, out: &mut [f64]) {
        super::hermite(theta, self.last_h, &self.y0, &self.f0, &self.y1, &self.f1, out);
    }
}

/// ‖γh·(a − b)‖∞ (largest row sum): how much I − γhJ changes between the
/// Jacobians a and b.
fn iteration_matrix_change(a: &DMatrix<f64>, b: &DMatrix<f64>, gamma_h: f64) -> f64 {
    let n = a.nrows();
    let mut worst: f64 = 0.0;
    for i in 0..n {
        let mut row = 0.0;
        for j in 0..n {
            row += (a[(i, j)] - b[(i, j)]).abs();
        }
        worst = worst.max(gamma_h.abs() * row);
    }
    worst
}

/// LU decomposition with partial pivoting of the square matrix `a` in place
/// (unit lower L below the diagonal, U on and above; row swaps in `piv`, as
/// LAPACK's getrf). Returns false when a pivot is zero or not finite.
pub(super) fn lu_factor(a: &mut DMatrix<f64>, piv: &mut [usize]) -> bool {
    let n = a.nrows();
    for k in 0..n {
        let mut p = k;
        let mut max = a[(k, k)].abs();
        for i in k + 1..n {
            let v = a[(i, k)].abs();
            if v > max {
                max = v;
                p = i;
            }
        }
        if !(max > 0.0 && max.is_finite()) {
            return false;
        }
        piv[k] = p;
        if p != k {
            a.swap_rows(k, p);
        }
        let d = a[(k, k)];
        for i in k + 1..n {
            a[(i, k)] /= d;
        }
        for j in k + 1..n {
            let ukj = a[(k, j)];
            if ukj != 0.0 {
                for i in k + 1..n {
                    a[(i, j)] -= a[(i, k)] * ukj;
                }
            }
        }
    }
    true
}

/// Solves A x = b in place from the decomposition by [`lu_factor`].
pub(super) fn lu_solve(lu: &DMatrix<f64>, piv: &[usize], b: &mut [f64]) {
    let n = b.len();
    for k in 0..n {
        b.swap(k, piv[k]);
    }
    for j in 0..n {
        let bj = b[j];
        if bj != 0.0 {
            for i in j + 1..n {
                b[i] -= lu[(i, j)] * bj;
            }
        }
    }
    for j in (0..n).rev() {
        b[j] /= lu[(j, j)];
        let bj = b[j];
        for i in 0..j {
            b[i] -= lu[(i, j)] * bj;
        }
    }
}

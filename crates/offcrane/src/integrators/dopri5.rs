//! Dormand–Prince 5(4) with error control and fourth-order dense output
//! (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.5 and the DOPRI5 code):
//! seven stages, the last at the new point (first same as last), the local
//! error estimated by the embedded fourth-order solution.

use super::{OdeSystem, StepAttempt, Stepper};

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A2: [f64; 1] = [1.0 / 5.0];
const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
const A5: [f64; 4] = [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0];
const A6: [f64; 5] = [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0];
/// Fifth-order weights (also the seventh stage's coefficients).
const B: [f64; 6] = [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0];
/// Difference between the fifth- and fourth-order weights.
const E: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];
/// Dense output coefficients.
const D: [f64; 7] = [
    -12715105075.0 / 11282082432.0,
    0.0,
    87487479700.0 / 32700410799.0,
    -10690763975.0 / 1880347072.0,
    701980252875.0 / 199316789632.0,
    -1453857185.0 / 822651844.0,
    69997945.0 / 29380423.0,
];

/// Dormand–Prince 5(4), adaptive.
#[derive(Debug, Clone)]
pub struct Dopri5 {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// First step tried, s.
    pub first_step: f64,
    k: [Vec<f64>; 7],
    y0: Vec<f64>,
    y1: Vec<f64>,
    tmp: Vec<f64>,
    cont: [Vec<f64>; 5],
    rejected_last: bool,
}

impl Dopri5 {
    /// With relative and absolute tolerances.
    pub fn new(rtol: f64, atol: f64) -> Self {
        Dopri5 {
            rtol,
            atol,
            first_step: 1e-4,
            k: Default::default(),
            y0: Vec::new(),
            y1: Vec::new(),
            tmp: Vec::new(),
            cont: Default::default(),
            rejected_last: false,
        }
    }

    fn stage<S: OdeSystem>(&mut self, sys: &mut S, t: f64, h: f64, y: &[f64], s: usize, a: &[f64]) {
        let n = y.len();
        for i in 0..n {
            let mut acc = 0.0;
            for (j, aj) in a.iter().enumerate() {
                acc += aj * self.k[j][i];
            }
            self.tmp[i] = y[i] + h * acc;
        }
        let (_, rest) = self.k.split_at_mut(s);
        sys.rhs(t + C[s] * h, &self.tmp, &mut rest[0]);
    }
}

impl Stepper for Dopri5 {
    fn name(&self) -> &'static str {
        "dopri5"
    }
    fn remedy(&self) -> &'static str {
        "the equations are too stiff for the explicit adaptive integrator: try integrator = \"stiff\" \
         (--integrator stiff), or look for extreme values (rope EA, damping times, a light sheave or load); \
         a tolerance far below 1e-10 also makes the steps tiny"
    }

    fn init(&mut self, dim: usize) {
        for v in self.k.iter_mut().chain(self.cont.iter_mut()) {
            *v = vec![0.0; dim];
        }
        self.y0 = vec![0.0; dim];
        self.y1 = vec![0.0; dim];
        self.tmp = vec![0.0; dim];
    }

    fn initial_step(&self) -> f64 {
        self.first_step
    }

    fn attempt<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64], f0: &[f64], h: f64) -> StepAttempt {
        let n = y.len();
        self.k[0].copy_from_slice(f0);
        self.stage(sys, t, h, y, 1, &A2);
        self.stage(sys, t, h, y, 2, &A3);
        self.stage(sys, t, h, y, 3, &A4);
        self.stage(sys, t, h, y, 4, &A5);
        self.stage(sys, t, h, y, 5, &A6);
        for i in 0..n {
            let mut acc = 0.0;
            for (j, bj) in B.iter().enumerate() {
                acc += bj * self.k[j][i];
            }
            self.y1[i] = y[i] + h * acc;
        }
        {
            let (_, rest) = self.k.split_at_mut(6);
            sys.rhs(t + h, &self.y1, &mut rest[0]);
        }
        // Error estimate, RMS norm scaled by atol + rtol·max(|y0|, |y1|).
        let mut sum = 0.0;
        for i in 0..n {
            let mut e = 0.0;
            for (j, ej) in E.iter().enumerate() {
                e += ej * self.k[j][i];
            }
            let sc = self.atol + self.rtol * y[i].abs().max(self.y1[i].abs());
            let r = h * e / sc;
            sum += r * r;
        }
        let err = (sum / n as f64).sqrt();
        let evaluations = 6;
        if !err.is_finite() {
            self.rejected_last = true;
            return StepAttempt { accepted: false, next_step: 0.1 * h, evaluations };
        }
        let fac = (0.9 * err.powf(-0.2)).clamp(0.2, 5.0);
        if err <= 1.0 {
            let grow = if self.rejected_last { fac.min(1.0) } else { fac };
            self.rejected_last = false;
            self.y0.copy_from_slice(y);
            // Dense output (Hairer's CONTD5).
            for i in 0..n {
                let ydiff = self.y1[i] - y[i];
                let bspl = h * self.k[0][i] - ydiff;
                self.cont[0][i] = y[i];
                self.cont[1][i] = ydiff;
                self.cont[2][i] = bspl;
                self.cont[3][i] = ydiff - h * self.k[6][i] - bspl;
                let mut d = 0.0;
                for (j, dj) in D.iter().enumerate() {
                    d += dj * self.k[j][i];
                }
                self.cont[4][i] = h * d;
            }
            StepAttempt { accepted: true, next_step: h * grow, evaluations }
        } else {
            self.rejected_last = true;
            StepAttempt { accepted: false, next_step: h * fac.min(1.0), evaluations }
        }
    }

    fn end(&self) -> (&[f64], &[f64]) {
        (&self.y1, &self.k[6])
    }

    fn interpolate(&self, theta: f64, out: &mut [f64]) {
        let t1 = 1.0 - theta;
        for (i, o) in out.iter_mut().enumerate() {
            *o = self.cont[0][i]
                + theta * (self.cont[1][i] + t1 * (self.cont[2][i] + theta * (self.cont[3][i] + t1 * self.cont[4][i])));
        }
    }
}

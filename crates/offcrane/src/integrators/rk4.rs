//! The classical fourth-order Runge–Kutta method with a fixed step, as the
//! paper integrates (3.38), with a cubic Hermite interpolant for dense
//! output (from y and f at both ends of the step: third order, as accurate
//! as event location and sampling need at the step sizes RK4 is run with).

use super::{OdeSystem, StepAttempt, Stepper};

/// Classical RK4 with fixed step size.
#[derive(Debug, Clone)]
pub struct Rk4 {
    h: f64,
    last_h: f64,
    y0: Vec<f64>,
    f0: Vec<f64>,
    y1: Vec<f64>,
    f1: Vec<f64>,
    k: [Vec<f64>; 3],
    tmp: Vec<f64>,
}

impl Rk4 {
    /// RK4 with step `h`, s.
    pub fn new(h: f64) -> Self {
        Rk4 {
            h,
            last_h: h,
            y0: Vec::new(),
            f0: Vec::new(),
            y1: Vec::new(),
            f1: Vec::new(),
            k: [Vec::new(), Vec::new(), Vec::new()],
            tmp: Vec::new(),
        }
    }
}

impl Stepper for Rk4 {
    fn name(&self) -> &'static str {
        "rk4"
    }
    fn remedy(&self) -> &'static str {
        "the fixed step is too small to advance the time: give a larger step_s (--step)"
    }

    fn init(&mut self, dim: usize) {
        for v in [&mut self.y0, &mut self.f0, &mut self.y1, &mut self.f1, &mut self.tmp] {
            *v = vec![0.0; dim];
        }
        for v in &mut self.k {
            *v = vec![0.0; dim];
        }
    }

    fn initial_step(&self) -> f64 {
        self.h
    }

    fn attempt<S: OdeSystem>(&mut self, sys: &mut S, t: f64, y: &[f64], f0: &[f64], h: f64) -> StepAttempt {
        let n = y.len();
        self.y0.copy_from_slice(y);
        self.f0.copy_from_slice(f0);
        let [k2, k3, k4] = &mut self.k;
        for i in 0..n {
            self.tmp[i] = y[i] + 0.5 * h * f0[i];
        }
        sys.rhs(t + 0.5 * h, &self.tmp, k2);
        for i in 0..n {
            self.tmp[i] = y[i] + 0.5 * h * k2[i];
        }
        sys.rhs(t + 0.5 * h, &self.tmp, k3);
        for i in 0..n {
            self.tmp[i] = y[i] + h * k3[i];
        }
        sys.rhs(t + h, &self.tmp, k4);
        for i in 0..n {
            self.y1[i] = y[i] + h / 6.0 * (f0[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        sys.rhs(t + h, &self.y1, &mut self.f1);
        self.last_h = h;
        StepAttempt { accepted: true, next_step: self.h, evaluations: 4 }
    }

    fn end(&self) -> (&[f64], &[f64]) {
        (&self.y1, &self.f1)
    }

    fn interpolate(&self, theta: f64, out: &mut [f64]) {
        super::hermite(theta, self.last_h, &self.y0, &self.f0, &self.y1, &self.f1, out);
    }
}

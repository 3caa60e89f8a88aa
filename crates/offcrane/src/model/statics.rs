//! Static equilibrium by Newton's method (§3.9).
//!
//! The equations of motion with q̇ = q̈ = 0 leave a nonlinear system
//! r(x) = 0 in the free coordinates x (the generalized forces that no
//! acceleration balances). It is solved by Newton's method with a
//! central-difference Jacobian and a backtracking line search on |r|.

use nalgebra::{DMatrix, DVector};

/// Settings of Newton's method.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewtonOptions {
    /// Iteration limit.
    pub max_iterations: usize,
    /// Converged when every |Δxᵢ| ≤ this × scaleᵢ.
    pub step_tolerance: f64,
    /// Relative finite-difference step (× scaleᵢ).
    pub difference_step: f64,
}

impl Default for NewtonOptions {
    /// 50 iterations, steps below 1e-10 of the scale, differences of 1e-6.
    fn default() -> Self {
        NewtonOptions { max_iterations: 50, step_tolerance: 1e-10, difference_step: 1e-6 }
    }
}

/// A converged solution.
#[derive(Debug, Clone, PartialEq)]
pub struct NewtonReport {
    /// The solution.
    pub x: Vec<f64>,
    /// Iterations used.
    pub iterations: usize,
    /// Largest |rᵢ| at the solution.
    pub residual: f64,
}

/// Why Newton's method failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StaticsError {
    /// No convergence within the iteration limit.
    #[error(
        "Newton's method did not converge in {iterations} iterations (largest residual {residual:.3e}); \
         last iterate: {}. Check that the load can hang or rest as described and the ropes can carry it",
        format_named(.names, .x)
    )]
    NotConverged {
        /// Iterations used.
        iterations: usize,
        /// Largest |rᵢ| at the last iterate.
        residual: f64,
        /// Names of the unknowns.
        names: Vec<String>,
        /// The last iterate.
        x: Vec<f64>,
    },
    /// The residual is NaN or infinite: the equations overflow.
    #[error(
        "the equilibrium equations are not finite (largest residual {residual:.3e}) at {}: some value of the \
         scenario is out of any sound range",
        format_named(.names, .x)
    )]
    NotFinite {
        /// Largest |rᵢ| (NaN or inf).
        residual: f64,
        /// Names of the unknowns.
        names: Vec<String>,
        /// The iterate.
        x: Vec<f64>,
    },
    /// The Jacobian is singular: the free coordinates are not held.
    #[error("the equilibrium equations are singular at {}: some coordinate is not held by any force", format_named(.names, .x))]
    Singular {
        /// Names of the unknowns.
        names: Vec<String>,
        /// The iterate.
        x: Vec<f64>,
    },
}

/// The unknowns by name; of many (a flexible crane's hundreds), only the
/// eight largest in magnitude, so that a message stays one readable line.
fn format_named(names: &[String], x: &[f64]) -> String {
    const SHOWN: usize = 8;
    let mut order: Vec<usize> = (0..x.len().min(names.len())).collect();
    let more = order.len().saturating_sub(SHOWN);
    if more > 0 {
        order.sort_by(|&a, &b| x[b].abs().total_cmp(&x[a].abs()));
        order.truncate(SHOWN);
        order.sort_unstable();
    }
    let list = order.iter().map(|&i| format!("{} = {:.6}", names[i], x[i])).collect::<Vec<_>>().join(", ");
    if more > 0 {
        format!("{list} (the {SHOWN} largest of {} unknowns)", x.len())
    } else {
        list
    }
}

/// Largest |vᵢ|; NaN if any vᵢ is NaN (`f64::max` would hide it).
fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| if x.is_nan() || m.is_nan() { f64::NAN } else { m.max(x.abs()) })
}

/// Solves r(x) = 0 from `x0`. `residual(x, r)` writes r(x); `scale` gives
/// each unknown's typical size (for the difference step and convergence);
/// `names` label the unknowns in messages.
pub fn newton(
    mut residual: impl FnMut(&[f64], &mut [f64]),
    x0: &[f64],
    scale: &[f64],
    options: &NewtonOptions,
    names: &[String],
) -> Result<NewtonReport, StaticsError> {
    let n = x0.len();
    let mut x = x0.to_vec();
    let mut r = vec![0.0; n];
    let mut rp = vec![0.0; n];
    let mut rm = vec![0.0; n];
    let mut trial = vec![0.0; n];
    residual(&x, &mut r);
    let not_finite =
        |r: &[f64], x: &[f64]| StaticsError::NotFinite { residual: max_abs(r), names: names.to_vec(), x: x.to_vec() };
    if !max_abs(&r).is_finite() || x.iter().any(|v| !v.is_finite()) {
        return Err(not_finite(&r, &x));
    }
    let mut jac = DMatrix::zeros(n, n);
    let mut difference_step = options.difference_step;
    for it in 1..=options.max_iterations {
        for j in 0..n {
            let h = difference_step * scale[j];
            let xj = x[j];
            x[j] = xj + h;
            residual(&x, &mut rp);
            x[j] = xj - h;
            residual(&x, &mut rm);
            x[j] = xj;
            for i in 0..n {
                jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * h);
            }
        }
        let Some(dx) = jac.clone().lu().solve(&DVector::from_iterator(n, r.iter().map(|v| -v))) else {
            return Err(StaticsError::Singular { names: names.to_vec(), x });
        };
        // Backtracking: accept the first fraction that does not increase |r|.
        let r_norm = max_abs(&r);
        let mut lambda = 1.0;
        loop {
            for i in 0..n {
                trial[i] = x[i] + lambda * dx[i];
            }
            residual(&trial, &mut rp);
            if max_abs(&rp) <= r_norm || lambda < 1e-3 {
                break;
            }
            lambda *= 0.5;
        }
        x.copy_from_slice(&trial);
        r.copy_from_slice(&rp);
        if !max_abs(&r).is_finite() || x.iter().any(|v| !v.is_finite()) {
            return Err(not_finite(&r, &x));
        }
        // Slow convergence: the differences straddle a kink (a very stiff
        // rope whose static stretch is shorter than the difference step goes
        // slack on one side). Narrow them.
        if max_abs(&r) > 0.5 * r_norm {
            difference_step = (0.1 * difference_step).max(1e-11);
        }
        let small = (0..n).all(|i| (lambda * dx[i]).abs() <= options.step_tolerance * scale[i]);
        if small {
            return Ok(NewtonReport { x, iterations: it, residual: max_abs(&r) });
        }
    }
    Err(StaticsError::NotConverged {
        iterations: options.max_iterations,
        residual: max_abs(&r),
        names: names.to_vec(),
        x,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_nonlinear_system_quadratically() {
        // x² + y² = 4, x·y = 1.
        let f = |x: &[f64], r: &mut [f64]| {
            r[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
            r[1] = x[0] * x[1] - 1.0;
        };
        let names = vec!["x".to_string(), "y".to_string()];
        let rep = newton(f, &[2.0, 0.3], &[1.0, 1.0], &NewtonOptions::default(), &names).unwrap();
        assert!(rep.iterations < 10);
        assert!((rep.x[0] * rep.x[1] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_nan_residual_is_reported_as_nan() {
        let f = |x: &[f64], r: &mut [f64]| r[0] = if x[0] > 0.7 { f64::NAN } else { x[0] - 1.0 };
        let err = newton(f, &[0.5], &[1.0], &NewtonOptions::default(), &["psi_rad".to_string()]).unwrap_err();
        let text = err.to_string();
        assert!(matches!(err, StaticsError::NotFinite { .. }), "{text}");
        assert!(text.contains("NaN") && !text.contains("0.000e0"), "{text}");
    }

    #[test]
    fn converges_across_a_kink_narrower_than_the_difference_step() {
        // A very stiff one-sided spring: r = k·max(0, x − 1) − w, root at
        // x = 1 + w/k = 1 + 1e-9, well inside the first difference step.
        let f = |x: &[f64], r: &mut [f64]| r[0] = 1e12 * (x[0] - 1.0).max(0.0) - 1e3;
        let rep = newton(f, &[1.0], &[1.0], &NewtonOptions::default(), &["x".to_string()]).unwrap();
        assert!((rep.x[0] - (1.0 + 1e-9)).abs() < 1e-15, "{}", rep.x[0]);
    }

    #[test]
    fn many_unknowns_are_summarised_by_the_largest() {
        let names: Vec<String> = (0..300).map(|i| format!("boom{i}_ry_rad")).collect();
        let x: Vec<f64> = (0..300).map(|i| if i == 123 { 7.0 } else { 1e-3 }).collect();
        let text = format_named(&names, &x);
        assert!(text.contains("boom123_ry_rad = 7.000000") && text.contains("8 largest of 300"), "{text}");
        assert!(text.len() < 400, "{}", text.len());
    }

    #[test]
    fn reports_failure_with_the_iterate() {
        // No real root: x² + 1 = 0.
        let f = |x: &[f64], r: &mut [f64]| r[0] = x[0] * x[0] + 1.0;
        let err = newton(f, &[0.5], &[1.0], &NewtonOptions::default(), &["psi_rad".to_string()]).unwrap_err();
        assert!(err.to_string().contains("psi_rad"), "{err}");
    }
}

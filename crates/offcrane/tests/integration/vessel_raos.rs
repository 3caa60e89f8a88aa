//! The synthetic RAOs of the shipped supply vessel (`BoxHull`, issue 10):
//! each against something independent of the module's algebra: the
//! issue's plausibility criteria, the wave's own slope and particle orbit
//! from its elevation and potential by finite differences, a closed-form
//! natural period, the Froude–Krylov loads by brute-force quadrature of the
//! pressure over the box's faces, the shipped CSV, and the symmetries.

use std::f64::consts::{PI, TAU};

use nalgebra::Complex;
use offcrane::excitation::{read_csv, BoxHull, HeadingConvention, PhaseConvention, Rao, RaoTable, SHIPPED_RAO_FILE};

type C = Complex<f64>;

const G: f64 = 9.81;

fn hull() -> BoxHull {
    BoxHull::supply_vessel_80m()
}

fn complex(r: Rao) -> C {
    C::from_polar(r.amplitude, r.phase)
}

/// The complex amplitude H of a signal |H| cos(ωt + ψ), by projection over
/// one period of `n` samples.
fn phasor(f: impl Fn(f64) -> f64, omega: f64) -> C {
    let n = 2000;
    let period = TAU / omega;
    (0..n)
        .map(|j| {
            let t = period * j as f64 / n as f64;
            f(t) * C::from_polar(2.0 / n as f64, -omega * t)
        })
        .sum()
}

/// The wave elevation of unit amplitude travelling towards `beta`, as the
/// brief writes it: η = cos(ωt − k(x cos β + y sin β)).
fn elevation(omega: f64, beta: f64, x: f64, y: f64, t: f64) -> f64 {
    let k = omega * omega / G;
    (omega * t - k * (x * beta.cos() + y * beta.sin())).cos()
}

/// The deep-water velocity potential of that wave,
/// φ = (g/ω) e^{kz} sin(k(x cos β + y sin β) − ωt), whose −(1/g)∂φ/∂t at
/// z = 0 is the elevation.
fn potential(omega: f64, beta: f64, x: f64, y: f64, z: f64, t: f64) -> f64 {
    let k = omega * omega / G;
    G / omega * (k * z).exp() * (k * (x * beta.cos() + y * beta.sin()) - omega * t).sin()
}

fn close(a: C, b: C, tol: f64, what: &str) {
    assert!((a - b).norm() <= tol * b.norm().max(1e-12), "{what}: {a} against {b} (|Δ| = {:.3e})", (a - b).norm());
}

fn deg_per_m(r: Rao) -> f64 {
    r.amplitude.to_degrees()
}

#[test]
fn plausible_for_an_80_m_supply_vessel() {
    let h = hull();
    let beam = 90f64.to_radians();
    // Heave ≈ 1 m/m in long beam waves.
    for t in [25.0, 26.0, 28.0, 30.0] {
        let heave = h.rao_at(TAU / t, beam).unwrap()[2].amplitude;
        assert!((heave - 1.0).abs() < 0.10, "heave {heave} m/m at {t} s");
    }
    // Roll peaks near 3°/m (2–4.5) at 8.5–11 s in beam seas.
    let (mut peak, mut at) = (0.0, 0.0);
    for n in 0..=3000 {
        let t = 4.0 + 0.005 * n as f64;
        let roll = deg_per_m(h.rao_at(TAU / t, beam).unwrap()[3]);
        if roll > peak {
            (peak, at) = (roll, t);
        }
    }
    assert!((2.0..=4.5).contains(&peak), "roll peak {peak} deg/m");
    assert!((8.5..=11.0).contains(&at), "roll peak at {at} s");
    // Pitch about 2°/m (1.5–3) in head seas at 8–10 s.
    for n in 0..=8 {
        let t = 8.0 + 0.25 * n as f64;
        let pitch = deg_per_m(h.rao_at(TAU / t, PI).unwrap()[4]);
        assert!((1.5..=3.0).contains(&pitch), "pitch {pitch} deg/m at {t} s");
    }
}

#[test]
fn long_waves_lift_tilt_and_carry_the_vessel_with_the_water() {
    let h = hull();
    let omega = TAU / 2000.0;
    let k = omega * omega / G;
    let d = 1e-3 / k; // a finite-difference step small against the wavelength
    for deg in [0.0, 30.0, 45.0, 90.0, 120.0, 180.0] {
        let beta = f64::to_radians(deg);
        let r = h.rao_at(omega, beta).unwrap().map(complex);
        // Heave: the elevation, in phase.
        close(r[2], C::new(1.0, 0.0), 5e-3, "heave");
        // A positive roll lifts the port side (z = y·φ), a positive pitch
        // puts the bow down (z = −x·θ): long waves tilt the vessel by
        // ∂η/∂y and −∂η/∂x.
        let slope_y =
            phasor(|t| (elevation(omega, beta, 0.0, d, t) - elevation(omega, beta, 0.0, -d, t)) / (2.0 * d), omega);
        let slope_x =
            phasor(|t| (elevation(omega, beta, d, 0.0, t) - elevation(omega, beta, -d, 0.0, t)) / (2.0 * d), omega);
        close(r[3], slope_y, 1e-2, &format!("roll at {deg}°"));
        close(r[4], -slope_x, 1e-2, &format!("pitch at {deg}°"));
        assert!((r[3].norm() - k * beta.sin().abs()).abs() <= 1e-2 * k, "roll → k|sin β|");
        assert!((r[4].norm() - k * beta.cos().abs()).abs() <= 1e-2 * k, "pitch → k|cos β|");
        // Surge and sway: the water particle's horizontal displacement at
        // the surface, ∫u dt with u = ∇φ by finite differences, integrated
        // in time by the trapezoidal rule (mean removed).
        let orbit = |dx: f64, dy: f64| {
            let n = 4000;
            let dt = TAU / omega / n as f64;
            let u = |t: f64| {
                (potential(omega, beta, dx * d, dy * d, 0.0, t) - potential(omega, beta, -dx * d, -dy * d, 0.0, t))
                    / (2.0 * d)
            };
            let mut disp = vec![0.0; n];
            for j in 1..n {
                disp[j] = disp[j - 1] + 0.5 * dt * (u((j - 1) as f64 * dt) + u(j as f64 * dt));
            }
            let mean = disp.iter().sum::<f64>() / n as f64;
            phasor(|t| disp[((t / dt).round() as usize).min(n - 1)] - mean, omega)
        };
        let (ox, oy) = (orbit(1.0, 0.0), orbit(0.0, 1.0));
        close(r[0], ox, 1e-2, &format!("surge at {deg}°"));
        close(r[1], oy, 1e-2, &format!("sway at {deg}°"));
    }
    // The particle's horizontal displacement lags the elevation by 90°: in
    // following seas surge is 1 m/m at −90°, in head seas at +90°.
    let follow = h.rao_at(omega, 0.0).unwrap()[0];
    let head = h.rao_at(omega, PI).unwrap()[0];
    assert!((follow.amplitude - 1.0).abs() < 1e-2 && (follow.phase + PI / 2.0).abs() < 1e-2);
    assert!((head.amplitude - 1.0).abs() < 1e-2 && (head.phase - PI / 2.0).abs() < 1e-2);
}

#[test]
fn heave_natural_period_is_the_closed_form() {
    let h = hull();
    // m = ρ C_B L B T, A₃₃ = 1.0·m, C₃₃ = ρ g C_W L B.
    let m = 1025.0 * 0.70 * 80.0 * 18.0 * 6.0;
    let c33 = 1025.0 * G * 0.85 * 80.0 * 18.0;
    let tn = TAU * ((m + 1.0 * m) / c33).sqrt();
    assert!((h.natural_periods_s()[0] - tn).abs() < 1e-9 * tn, "{:?} against {tn}", h.natural_periods_s());
    // At the natural frequency the response is 90° behind its (real,
    // positive) Froude–Krylov force in beam seas, and leads it just below.
    let heave = |t: f64| h.rao_at(TAU / t, PI / 2.0).unwrap()[2];
    assert!((heave(tn).phase + PI / 2.0).abs() < 1e-9, "{}", heave(tn).phase.to_degrees());
    assert!(heave(tn * 1.01).phase > -PI / 2.0 && heave(tn / 1.01).phase < -PI / 2.0);
    assert!((6.0..7.0).contains(&tn));
}

/// The Froude–Krylov loads of a unit wave on the equivalent box by
/// midpoint quadrature of the dynamic pressure over its five wetted faces,
/// force −∫p n dS and moment about G −∫p (r − r_G) × n dS, and the
/// uncoupled responses built from them as the module doc says.
fn quadrature_raos(h: &BoxHull, omega: f64, beta: f64) -> [C; 6] {
    let (l, b, d) = (h.box_length_m(), h.beam_m, h.box_depth_m());
    let rho_g = h.water_density_kg_m3 * h.gravity_m_s2;
    let k = omega * omega / h.gravity_m_s2;
    let (c, s) = (beta.cos(), beta.sin());
    let zg = b * b / (12.0 * d) - d / 2.0 - h.gm_t_m;
    let p = |x: f64, y: f64, z: f64| rho_g * (k * z).exp() * C::from_polar(1.0, -k * (x * c + y * s));
    let mut f = [C::new(0.0, 0.0); 3];
    let mut mg = [C::new(0.0, 0.0); 3];
    let mut face = |n: [f64; 3], point: &dyn Fn(f64, f64) -> [f64; 3], nu: usize, nv: usize, area: f64| {
        for i in 0..nu {
            for j in 0..nv {
                let r = point((i as f64 + 0.5) / nu as f64, (j as f64 + 0.5) / nv as f64);
                let w = -p(r[0], r[1], r[2]) * (area / (nu * nv) as f64);
                let rel = [r[0], r[1], r[2] - zg];
                let cross =
                    [rel[1] * n[2] - rel[2] * n[1], rel[2] * n[0] - rel[0] * n[2], rel[0] * n[1] - rel[1] * n[0]];
                for a in 0..3 {
                    f[a] += w * n[a];
                    mg[a] += w * cross[a];
                }
            }
        }
    };
    let (nx, ny, nz) = (800, 200, 100);
    face([0.0, 0.0, -1.0], &|u, v| [(u - 0.5) * l, (v - 0.5) * b, -d], nx, ny, l * b);
    face([1.0, 0.0, 0.0], &|u, v| [l / 2.0, (u - 0.5) * b, -v * d], ny, nz, b * d);
    face([-1.0, 0.0, 0.0], &|u, v| [-l / 2.0, (u - 0.5) * b, -v * d], ny, nz, b * d);
    face([0.0, 1.0, 0.0], &|u, v| [(u - 0.5) * l, b / 2.0, -v * d], nx, nz, l * d);
    face([0.0, -1.0, 0.0], &|u, v| [(u - 0.5) * l, -b / 2.0, -v * d], nx, nz, l * d);
    let m = h.water_density_kg_m3 * h.displacement_m3();
    let vol = h.displacement_m3();
    let gm_l = l * l / (12.0 * d) - d / 2.0 - zg;
    let one_dof = |force: C, inertia: f64, restoring: f64, zeta: f64| {
        force / C::new(restoring - omega * omega * inertia, omega * 2.0 * zeta * (inertia * restoring).sqrt())
    };
    let heave = one_dof(f[2], m * (1.0 + h.heave_added_mass), rho_g * l * b, h.heave_damping_ratio);
    let roll = one_dof(
        mg[0],
        m * h.roll_gyradius_m.powi(2) * (1.0 + h.roll_added_inertia),
        rho_g * vol * h.gm_t_m,
        h.roll_damping_ratio,
    );
    let pitch = one_dof(
        mg[1],
        m * h.pitch_gyradius_m.powi(2) * (1.0 + h.pitch_added_inertia),
        rho_g * vol * gm_l,
        h.pitch_damping_ratio,
    );
    let surge = f[0] / (-omega * omega * m) - zg * pitch;
    let sway = f[1] / (-omega * omega * m) + zg * roll;
    let yaw = mg[2] / (-omega * omega * m * h.yaw_gyradius_m.powi(2));
    [surge, sway, heave, roll, pitch, yaw]
}

#[test]
fn froude_krylov_loads_match_quadrature_of_the_pressure() {
    let h = hull();
    for (t, deg) in [(5.0, 30.0), (7.0, 135.0), (9.5, 90.0), (9.5, 60.0), (12.0, 180.0), (20.0, 150.0)] {
        let (omega, beta) = (TAU / t, f64::to_radians(deg));
        let model = h.rao_at(omega, beta).unwrap().map(complex);
        let quad = quadrature_raos(&h, omega, beta);
        for k in 0..6 {
            let scale = quad.iter().take(3).map(|z| z.norm()).fold(0.0, f64::max);
            let scale = if k < 3 { scale } else { quad[3..].iter().map(|z| z.norm()).fold(0.0, f64::max) };
            assert!(
                (model[k] - quad[k]).norm() <= 1e-3 * scale,
                "coordinate {k} at {t} s, {deg}°: model {} against quadrature {}",
                model[k],
                quad[k]
            );
        }
    }
}

fn shipped() -> RaoTable {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..").join(SHIPPED_RAO_FILE);
    let text = std::fs::read_to_string(&path).unwrap();
    read_csv(&text, PhaseConvention::Lead, HeadingConvention::GoingTo).unwrap()
}

#[test]
fn the_shipped_csv_is_the_model_to_8_digits() {
    let file = shipped();
    let model = hull().table().unwrap();
    assert_eq!(file.omegas().len(), 71);
    assert_eq!(file.headings().len(), 13);
    assert!(file.is_symmetric());
    let (lo, hi) = file.omega_range();
    assert!((TAU / hi - 2.0).abs() < 1e-12 && (TAU / lo - 30.0).abs() < 1e-12);
    for (i, &w) in model.omegas().iter().enumerate() {
        assert!((file.omegas()[i] - w).abs() < 1e-12 * w);
        for (j, &b) in model.headings().iter().enumerate() {
            assert!((file.headings()[j] - b).abs() < 1e-12);
            let (a, f) = (model.value(i, j), file.value(i, j));
            for k in 0..6 {
                let da = (a[k].amplitude - f[k].amplitude).abs();
                assert!(
                    da <= 6e-8 * a[k].amplitude,
                    "amplitude {k} at ({i}, {j}): {} against {}",
                    a[k].amplitude,
                    f[k].amplitude
                );
                let dp = (a[k].phase - f[k].phase + PI).rem_euclid(TAU) - PI;
                assert!(dp.abs() <= 6e-8 * a[k].phase.abs().max(1e-3), "phase {k} at ({i}, {j})");
            }
        }
    }
}

#[test]
fn beam_and_head_seas_excite_only_their_symmetric_motions() {
    let t = shipped();
    let j = |deg: f64| t.headings().iter().position(|h| (h.to_degrees() - deg).abs() < 1e-9).unwrap();
    for i in 0..t.omegas().len() {
        let beam = t.value(i, j(90.0));
        for k in [0, 4, 5] {
            assert_eq!(beam[k].amplitude, 0.0, "coordinate {k} in beam seas");
        }
        for deg in [0.0, 180.0] {
            let v = t.value(i, j(deg));
            for k in [1, 3, 5] {
                assert_eq!(v[k].amplitude, 0.0, "coordinate {k} at {deg}°");
            }
            assert!(v[2].amplitude > 0.0 && v[4].amplitude > 0.0);
        }
        assert!(beam[1].amplitude > 0.0 && beam[2].amplitude > 0.0 && beam[3].amplitude > 0.0);
    }
    // Waves from port (270°) roll the vessel the other way round.
    let (w, b) = (TAU / 9.5, 90f64.to_radians());
    let (s, p) = (t.at(w, b).unwrap()[3], t.at(w, TAU - b).unwrap()[3]);
    assert!((s.amplitude - p.amplitude).abs() < 1e-15);
    assert!(((s.phase - p.phase).rem_euclid(TAU) - PI).abs() < 1e-9);
}

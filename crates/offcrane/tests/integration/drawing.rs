//! The crane as drawn (`CraneModel::drawing`, issue 9): its points against
//! the crane description's geometry in closed form, the deformed members
//! against the model's own kinematics, the ropes' slack, the deck under the
//! hook, and drawings taken during a run that leave the run unchanged.

use std::ops::ControlFlow;
use std::path::Path;

use offcrane::description::{RigidMotion, Scenario};
use offcrane::model::{CraneModel, Drawing, Point};
use offcrane::results::Sample;
use offcrane::scenario::load_scenario;
use offcrane::simulate::{SampleSink, Simulation, Thinned};

fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{name}: {e}")).scenario
}

fn dist(a: &Point, b: &Point) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
}

fn sub(a: &Point, b: &Point) -> [f64; 3] {
    std::array::from_fn(|i| a[i] - b[i])
}

fn close(a: &Point, b: &Point, tol: f64, what: &str) {
    assert!(dist(a, b) <= tol, "{what}: {a:?} vs {b:?} (tolerance {tol} m)");
}

/// The model at its initial equilibrium.
fn at_start(sc: &Scenario) -> (CraneModel, Vec<f64>) {
    let mut m = CraneModel::new(sc).unwrap();
    let y = m.initial_state().unwrap().y;
    (m, y)
}

/// Rigid LC-2 on a base at rest: every point where the crane file puts it,
/// rotated by the luffing angle of the equilibrium (slewing angle 0).
#[test]
fn rigid_crane_is_where_the_description_puts_it() {
    let mut sc = example("lc2.toml");
    sc.case.base = RigidMotion::at_rest(sc.case.base.rest_position);
    let (mut model, y) = at_start(&sc);
    let lay = model.layout();
    let psi = y[lay.psi];
    let d = model.drawing(0.0, &y);
    let c = &sc.crane;
    let s = &d.structure;
    // Rounding of a few 4x4 products.
    let tol = 1e-9;
    let base = sc.case.base.rest_position;
    let foot: Point = [base.x, base.y, base.z];
    close(&s.pedestal[0], &foot, tol, "pedestal foot");
    let top = [foot[0], foot[1], foot[2] + c.pedestal.height];
    close(s.pedestal.last().unwrap(), &top, tol, "pedestal top");
    close(&s.king[0], &top, tol, "slew bearing");
    let on_king = |v: &nalgebra::Vector3<f64>| -> Point { [top[0] + v.x, top[1] + v.y, top[2] + v.z] };
    let pin = on_king(&c.boom.foot_pin);
    close(&s.king[1], &pin, tol, "boom foot pin");
    close(&s.boom[0], &pin, tol, "boom foot");
    let af_foot = on_king(&c.a_frame.foot);
    close(&s.a_frame[0], &af_foot, tol, "A-frame foot");
    let apex = [af_foot[0], af_foot[1], af_foot[2] + c.a_frame.height];
    close(s.a_frame.last().unwrap(), &apex, tol, "A-frame apex");
    // The boom rises at ψ in the x–z plane of the king.
    let end = s.boom.last().unwrap();
    let expected = [pin[0] + c.boom.length * psi.cos(), pin[1], pin[2] + c.boom.length * psi.sin()];
    close(end, &expected, tol, "boom end");
    // The tip sheave on the boom at its place in the boom's frame (x along, z up).
    let ts = c.hoist_rope.tip_sheave;
    let tip =
        [pin[0] + ts.x * psi.cos() - ts.z * psi.sin(), pin[1] + ts.y, pin[2] + ts.x * psi.sin() + ts.z * psi.cos()];
    close(&s.tip, &tip, tol, "tip sheave");
    // Rope paths: the luffing rope over the apex; the hoist rope from the
    // tip sheave to the hook, which is the state's load.
    assert_eq!(s.luffing_path.len(), 3);
    close(&s.luffing_path[1], &apex, tol, "luffing rope at the apex");
    assert_eq!(s.hoist_path.len(), 6);
    close(&s.hoist_path[4], &s.tip, tol, "hoist rope at the tip sheave");
    let load = [y[lay.load], y[lay.load + 1], y[lay.load + 2]];
    assert_eq!(d.hook, load);
    assert_eq!(*s.hoist_path.last().unwrap(), load);
    // A rigid crane has nothing to deform.
    assert_eq!(d.undeformed, d.structure);
    assert_eq!(d.structure_scaled(25.0), d.structure);
}

/// LC-2 starts with the load on the deck and 1 m of slack in the hoist
/// rope: drawn slack by exactly that, with no tension; the luffing rope is
/// taut with the model's tension; the load sits on the deck point.
#[test]
fn slack_rope_and_load_on_the_deck() {
    let sc = example("lc2.toml");
    let (mut model, y) = at_start(&sc);
    let e = *model.observe(0.0, &y);
    let d = model.drawing(0.0, &y);
    assert!(!d.hoist.is_taut());
    assert_eq!(d.hoist.tension, 0.0);
    // The initial state makes the unstretched length exceed the path by slack_m.
    let slack = match sc.case.load.start {
        offcrane::description::LoadStart::OnDeck { slack } => slack,
        ref other => panic!("LC-2 starts on the deck, not {other:?}"),
    };
    assert!((d.hoist.slack - slack).abs() <= 1e-9 * slack, "slack {} vs {slack}", d.hoist.slack);
    assert!(d.luffing.is_taut());
    assert_eq!(d.luffing.tension, e.luffing.tension);
    assert_eq!(d.luffing.slack, 0.0);
    close(&d.deck_point, &d.hook, 1e-9, "resting load on the deck point");
    // The deck patch is centred on the resting point, in the deck plane.
    let corners = d.deck_corners(10.0, 4.0);
    let centre: Point = std::array::from_fn(|i| corners.iter().map(|c| c[i]).sum::<f64>() / 4.0);
    close(&centre, &d.deck_point, 1e-9, "deck patch centre");
    close(&corners[0], &corners[1], 20.0 + 1e-9, "deck patch length");
    assert!((dist(&corners[0], &corners[1]) - 20.0).abs() < 1e-9);
    assert!((dist(&corners[1], &corners[2]) - 8.0).abs() < 1e-9);
}

/// The flexible crane: the rigid elements keep their lengths in the
/// deformed shape, the undeformed structure is the model's own kinematics
/// with the element rotations zero, and the drawing's linear deformation
/// scale agrees with the model at doubled rotations to second order.
#[test]
fn deformed_members_scale_as_the_kinematics() {
    let sc = example("lc2-hanging.toml");
    let mut sc_flex = sc.clone();
    sc_flex.case.structure = offcrane::description::Discretization { pedestal: 4, a_frame: 3, boom: 7 };
    let (mut model, y) = at_start(&sc_flex);
    let lay = model.layout();
    let d = model.drawing(0.0, &y);
    let s = &d.structure;
    let seg = |pts: &[Point]| pts.windows(2).map(|w| dist(&w[0], &w[1])).collect::<Vec<_>>();
    for (name, deformed, rest, length) in [
        ("pedestal", &s.pedestal, &d.undeformed.pedestal, sc.crane.pedestal.height),
        ("boom", &s.boom, &d.undeformed.boom, sc.crane.boom.length),
    ] {
        let (a, b) = (seg(deformed), seg(rest));
        assert_eq!(a.len(), b.len());
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-9 * length, "{name}: element length {x} deformed, {y} at rest");
        }
        assert!((b.iter().sum::<f64>() - length).abs() <= 1e-9 * length, "{name}: length");
    }
    // The model's tip at the state is the drawing's.
    let e = *model.observe(0.0, &y);
    close(&s.tip, &[e.tip.x, e.tip.y, e.tip.z], 1e-12, "tip sheave");
    // Undeformed: the model's own evaluation with the sde rotations zero.
    let mut rest = y.clone();
    for i in (0..lay.tree).filter(|&i| i != lay.psi && Some(i) != lay.stroke) {
        rest[i] = 0.0;
    }
    let r = *model.observe(0.0, &rest);
    close(&d.undeformed.tip, &[r.tip.x, r.tip.y, r.tip.z], 1e-12, "undeformed tip");
    // The static deflection of the boom tip under 18 t at the same luffing
    // angle: millimetres (a view needs the scale factor), tiny beside the boom.
    let deflection = sub(&s.tip, &d.undeformed.tip);
    let delta = deflection.iter().map(|v| v * v).sum::<f64>().sqrt();
    assert!(delta > 1e-3 && delta < 1e-3 * sc.crane.boom.length, "tip deflection {delta} m");
    // Doubling the rotations in the model moves the tip twice as far, to
    // second order in the rotations: a rotation φ moves a point r away by
    // φ×r + ½φ×(φ×r) + …, so r(2φ) − 2r(φ) ≤ |φ|²|r|; along the chain,
    // at most (Σ|φᵢ|)² times the tip's distance from the crane's foot.
    let sum_phi: f64 = (0..lay.tree).filter(|&i| i != lay.psi && Some(i) != lay.stroke).map(|i| y[i].abs()).sum();
    let reach = dist(&s.tip, &s.pedestal[0]);
    let mut doubled = y.clone();
    for i in (0..lay.tree).filter(|&i| i != lay.psi && Some(i) != lay.stroke) {
        doubled[i] *= 2.0;
    }
    let d2 = model.drawing(0.0, &doubled);
    let scaled = d.structure_scaled(2.0);
    let err = dist(&d2.structure.tip, &scaled.tip);
    let bound = sum_phi * sum_phi * reach;
    assert!(err <= bound, "scaled tip off the model's by {err} m (bound {bound} m)");
    assert!(err > 0.0, "the linear scale is an approximation");
    assert!(dist(&d2.structure.tip, &d.undeformed.tip) > 1.9 * delta);
    assert_eq!(d.structure_scaled(0.0).boom, d.undeformed.boom);
}

/// Keeps a drawing of every sample it is given with its sample.
#[derive(Default)]
struct Frames(Vec<(Sample, Drawing)>);

impl SampleSink for Frames {
    fn sample(&mut self, _: &Sample) -> ControlFlow<()> {
        panic!("the simulation offers a drawing with every sample");
    }
    fn sample_with_drawing(&mut self, s: &Sample, draw: &mut dyn FnMut() -> Drawing) -> ControlFlow<()> {
        self.0.push((*s, draw()));
        ControlFlow::Continue(())
    }
}

/// Drawings taken while LC-2 runs (thinned to 0.25 s) are of the sample
/// they come with (the hook is the sample's load, the deck point under it
/// at the sample's deck height), and drawing does not change the run: the
/// summary and every sample equal a run without drawings.
#[test]
fn drawings_during_a_run_leave_it_unchanged() {
    let mut sc = example("lc2.toml");
    sc.case.run.t_end = 4.0;
    let mut plain = Vec::new();
    let mut sim = Simulation::new(&sc).unwrap();
    while !sim.step(&mut plain).unwrap().is_done() {}
    let plain_summary = sim.finish().summary;

    let mut all = Vec::new();
    let mut frames = Thinned::new(0.25, Frames::default());
    let mut sim = Simulation::new(&sc).unwrap();
    {
        let mut both = (&mut all, &mut frames);
        while !sim.step(&mut both).unwrap().is_done() {}
    }
    let mut summary = sim.finish().summary;
    summary.solver_wall_s = plain_summary.solver_wall_s;
    assert_eq!(summary, plain_summary);
    assert_eq!(all, plain);
    let frames = frames.inner.0;
    assert_eq!(frames.len(), 17, "0, 0.25, …, 4 s");
    let mut lifted = false;
    for (s, d) in &frames {
        assert_eq!(d.t, s.t);
        assert_eq!(d.hook, s.load);
        assert!((d.deck_point[2] - s.deck_z).abs() <= 1e-9, "deck height at t = {}", s.t);
        assert_eq!(d.hoist.tension, s.hoist_tension);
        assert_eq!(d.stroke, s.sa_stroke);
        lifted |= s.load_state == 0;
    }
    assert!(lifted, "LC-2 lifts off within 4 s");
}

//! Conversion of the raw file structs into the validated description: each
//! value checked against its bound and rule (in the file's unit), defaults
//! filled in from [`crate::description`], degrees turned into radians.
//! [`Scenario::validate`](crate::description::Scenario::validate) runs the
//! same conversion on a description written back into raw structs, so every
//! rule exists once.

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::diagnostics::*;
use super::raw::*;
use super::Loaded;
use crate::description::{
    AFrame, Boom, BoomStart, Capacity, CompensationMode, CraneDescription, Discretization, Formulation, Harmonic,
    HeaveCompensation, HoistDrive, HoistRope, HydroShape, IntegratorChoice, KingFrame, Load, LoadCase, LoadHydro,
    LoadStart, LuffingRope, Pedestal, RaoFormat, RigidMotion, RopeRating, RunSettings, Scenario, Sea, SeaState,
    ShockAbsorber, SpectrumKind, SpeedProfile, TwoBlockAction, VesselRaos, WaveRecord, WinchMotor,
};
use crate::excitation::{
    default_gamma, tz_over_tp, Discretisation, ElevationRecord, HeadingConvention, PhaseConvention, RaoTable,
};
use crate::model::forces::shock_absorber::Characteristic;

/// Degrees of a file → radians, for `reference_angle_deg` and `rate_deg_s`
/// ([`super::write`] inverts it exactly).
pub(super) fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// A luffing angle given in degrees under `key`, in radians: within
/// [`REFERENCE_ANGLE`] (strictly between 0 and 90°) in degrees and still
/// so once in radians (`5e-324` degrees is 0 rad as a double, which the
/// crane's geometry would refuse under another name).
fn luffing_angle(ctx: &Ctx<'_>, key: &str, deg: f64) -> Res<f64> {
    let deg = ctx.in_range(key, deg, &REFERENCE_ANGLE)?;
    let rad = deg_to_rad(deg);
    if rad > 0.0 && rad < std::f64::consts::FRAC_PI_2 {
        Ok(rad)
    } else {
        Err(ctx.err(
            key,
            format!("{deg:e}° is {rad} rad as a double: it must lie strictly between 0 and 90° in radians too"),
        ))
    }
}

/// Degrees of a series amplitude (`amplitude_deg`) → radians.
pub(super) fn amplitude_deg_to_rad(deg: f64) -> f64 {
    deg * (PI / 180.0)
}

/// A series term's period → its circular frequency.
pub(super) fn period_to_omega(period: f64) -> f64 {
    2.0 * PI / period
}

/// Reads the data files a case file names.
pub(super) trait DataFiles {
    /// The RAO table of `[<prefix>.raos]` in its format: the table and the
    /// path to keep for its file.
    fn raos(&self, prefix: &str, r: &RawRaos, format: &RaoFormat) -> Res<(RaoTable, String)>;
    /// The wave elevation record named by `sea.record`: the record and the
    /// path to keep for its file.
    fn record(&self, file: &str) -> Res<(ElevationRecord, String)>;
}

/// The crane of a crane file (or of a case file's `[crane]`).
pub(super) fn convert_crane(raw: RawCrane, ctx: &Ctx<'_>) -> Res<CraneDescription> {
    let gravity =
        ctx.in_range("gravity_m_s2", raw.gravity_m_s2.unwrap_or(CraneDescription::DEFAULT_GRAVITY), &GRAVITY)?;
    let structural_damping_time =
        ctx.in_range("structural_damping_time_s", raw.structural_damping_time_s, &DAMPING_TIME)?;

    let p = &raw.pedestal;
    let pedestal = Pedestal {
        height: ctx.in_range("pedestal.height_m", p.height_m, &LENGTH)?,
        mass: ctx.in_range("pedestal.mass_kg", p.mass_kg, &MASS)?,
        radius: ctx.in_range("pedestal.radius_m", p.radius_m, &LENGTH)?,
        bending_stiffness: ctx.in_range("pedestal.bending_stiffness_N_m2", p.bending_stiffness, &SECTION_STIFFNESS)?,
        torsional_stiffness: ctx.in_range(
            "pedestal.torsional_stiffness_N_m2",
            p.torsional_stiffness,
            &SECTION_STIFFNESS,
        )?,
    };

    let k = &raw.king;
    let king = KingFrame {
        mass: ctx.in_range("king.mass_kg", k.mass_kg, &MASS)?,
        centre_of_mass: ctx.vec3_in("king.centre_of_mass_m", k.centre_of_mass_m, &COORDINATE)?,
        inertia: ctx.vec3_in("king.inertia_kg_m2", k.inertia_kg_m2, &INERTIA)?,
    };

    let a = &raw.a_frame;
    let a_frame = AFrame {
        foot: ctx.vec3_in("a_frame.foot_m", a.foot_m, &COORDINATE)?,
        height: ctx.in_range("a_frame.height_m", a.height_m, &LENGTH)?,
        mass: ctx.in_range("a_frame.mass_kg", a.mass_kg, &MASS)?,
        radius_of_gyration: ctx.in_range("a_frame.radius_of_gyration_m", a.radius_of_gyration_m, &LENGTH)?,
        bending_stiffness: ctx.in_range("a_frame.bending_stiffness_N_m2", a.bending_stiffness, &SECTION_STIFFNESS)?,
    };

    let b = &raw.boom;
    let boom = Boom {
        foot_pin: ctx.vec3_in("boom.foot_pin_m", b.foot_pin_m, &COORDINATE)?,
        length: ctx.in_range("boom.length_m", b.length_m, &LENGTH)?,
        mass: ctx.in_range("boom.mass_kg", b.mass_kg, &MASS)?,
        radius_of_gyration: ctx.in_range("boom.radius_of_gyration_m", b.radius_of_gyration_m, &LENGTH)?,
        bending_stiffness_luffing: ctx.in_range(
            "boom.bending_stiffness_luffing_N_m2",
            b.bending_stiffness_luffing,
            &SECTION_STIFFNESS,
        )?,
        bending_stiffness_slewing: ctx.in_range(
            "boom.bending_stiffness_slewing_N_m2",
            b.bending_stiffness_slewing,
            &SECTION_STIFFNESS,
        )?,
        torsional_stiffness: ctx.in_range(
            "boom.torsional_stiffness_N_m2",
            b.torsional_stiffness,
            &SECTION_STIFFNESS,
        )?,
    };

    let shock_absorber = convert_shock_absorber(&raw.shock_absorber, ctx)?;

    let h = &raw.hoist_rope;
    let hoist_rope = HoistRope {
        ea: ctx.in_range("hoist_rope.ea_N", h.ea, &ROPE_EA)?,
        damping_time: ctx.in_range("hoist_rope.damping_time_s", h.damping_time_s, &DAMPING_TIME)?,
        drum: ctx.vec3_in("hoist_rope.drum_m", h.drum_m, &COORDINATE)?,
        drum_radius: ctx.in_range("hoist_rope.drum_radius_m", h.drum_radius_m, &LENGTH)?,
        guide_sheave: ctx.vec3_in("hoist_rope.guide_sheave_m", h.guide_sheave_m, &COORDINATE)?,
        tip_sheave: ctx.vec3_in("hoist_rope.tip_sheave_m", h.tip_sheave_m, &COORDINATE)?,
        falls: ctx.falls("hoist_rope.falls", h.falls)?,
        two_block_distance: ctx.in_range(
            "hoist_rope.two_block_distance_m",
            h.two_block_distance_m.unwrap_or(HoistRope::DEFAULT_TWO_BLOCK_DISTANCE),
            &TWO_BLOCK_DISTANCE,
        )?,
        mass_per_length: ctx.in_range(
            "hoist_rope.mass_per_length_kg_m",
            h.mass_per_length_kg_m.unwrap_or(0.0),
            &ROPE_MASS_PER_LENGTH,
        )?,
    };

    let l = &raw.luffing_rope;
    let angle = luffing_angle(ctx, "luffing_rope.reference_angle_deg", l.reference_angle_deg)?;
    let luffing_rope = LuffingRope {
        ea: ctx.in_range("luffing_rope.ea_N", l.ea, &ROPE_EA)?,
        damping_time: ctx.in_range("luffing_rope.damping_time_s", l.damping_time_s, &DAMPING_TIME)?,
        drum: ctx.vec3_in("luffing_rope.drum_m", l.drum_m, &COORDINATE)?,
        bridle: ctx.vec3_in("luffing_rope.bridle_m", l.bridle_m, &COORDINATE)?,
        falls: ctx.falls("luffing_rope.falls", l.falls)?,
        reference_angle: angle,
    };

    let w = &raw.hoist_winch;
    let rated_speed = ctx.in_range("hoist_winch.rated_speed_rad_s", w.rated_speed_rad_s, &WINCH_SPEED)?;
    let no_load_speed = ctx.in_range("hoist_winch.no_load_speed_rad_s", w.no_load_speed_rad_s, &WINCH_SPEED)?;
    if no_load_speed <= rated_speed {
        return Err(ctx.err(
            "hoist_winch.no_load_speed_rad_s",
            format!(
                "must be greater than rated_speed_rad_s = {rated_speed} (the torque falls from the rated to the \
                 no-load speed), got {no_load_speed}"
            ),
        ));
    }
    let hoist_winch = WinchMotor {
        drum_inertia: ctx.in_range("hoist_winch.drum_inertia_kg_m2", w.drum_inertia_kg_m2, &DRUM_INERTIA)?,
        stall_torque: ctx.in_range("hoist_winch.stall_torque_N_m", w.stall_torque, &WINCH_TORQUE)?,
        rated_speed,
        no_load_speed,
    };

    let reeving =
        Reeving { boom: &boom, a_frame: &a_frame, sa: &shock_absorber, hoist: &hoist_rope, luffing: &luffing_rope };
    if let Some((key, message)) = reeving.fault(luffing_rope.reference_angle) {
        return Err(ctx.err(key, format!("{message} (at the reference angle, structure undeformed)")));
    }
    if let Some((key, message)) = reeving.sheave_fault() {
        return Err(ctx.err(key, message));
    }
    let capacity = raw.capacity.as_ref().map(|c| convert_capacity(c, ctx)).transpose()?;

    Ok(CraneDescription {
        name: raw.name,
        gravity,
        pedestal,
        king,
        a_frame,
        boom,
        structural_damping_time,
        shock_absorber,
        hoist_rope,
        luffing_rope,
        hoist_winch,
        capacity,
    })
}

/// `[capacity]`: the SWL table (radii strictly increasing, one positive
/// load per radius), the hoist rope's rating (both keys or neither) and the
/// structural limits, each within its bound.
fn convert_capacity(c: &RawCapacity, ctx: &Ctx<'_>) -> Res<Capacity> {
    const RADIUS: &str = "capacity.swl_radius_m";
    const SWL: &str = "capacity.swl_kg";
    let (lo, hi) = SWL_POINTS;
    let n = c.swl_radius_m.len();
    if !(lo..=hi).contains(&n) {
        return Err(
            ctx.err(RADIUS, format!("must hold {lo} to {hi} working radii (a table to interpolate in), got {n}"))
        );
    }
    ctx.each_in(RADIUS, &c.swl_radius_m, &LENGTH)?;
    for (i, pair) in c.swl_radius_m.windows(2).enumerate() {
        if pair[1] <= pair[0] {
            return Err(ctx.err(
                RADIUS,
                format!(
                    "must increase strictly: element {} ({} m) is not greater than element {} ({} m)",
                    i + 2,
                    shown(pair[1]),
                    i + 1,
                    shown(pair[0])
                ),
            ));
        }
    }
    if c.swl_kg.len() != n {
        return Err(ctx.err(
            SWL,
            format!(
                "must hold one safe working load per radius of swl_radius_m: it has {} values, swl_radius_m has {n}",
                c.swl_kg.len()
            ),
        ));
    }
    ctx.each_in(SWL, &c.swl_kg, &LOAD_MASS)?;
    let why = "(the allowed line tension is hoist_rope_mbl_N / hoist_rope_safety_factor)";
    let hoist_rope = match (c.hoist_rope_mbl, c.hoist_rope_safety_factor) {
        (None, None) => None,
        (mbl, sf) => {
            let mbl =
                ctx.required("capacity.hoist_rope_mbl_N", mbl, &format!("with hoist_rope_safety_factor {why}"))?;
            let sf = ctx.required("capacity.hoist_rope_safety_factor", sf, &format!("with hoist_rope_mbl_N {why}"))?;
            Some(RopeRating {
                minimum_breaking_load: ctx.in_range("capacity.hoist_rope_mbl_N", mbl, &ROPE_BREAKING_LOAD)?,
                safety_factor: ctx.in_range("capacity.hoist_rope_safety_factor", sf, &SAFETY_FACTOR)?,
            })
        }
    };
    let slew_bearing_tilting_moment = c
        .slew_bearing_tilting_moment
        .map(|m| ctx.in_range("capacity.slew_bearing_tilting_moment_N_m", m, &TILTING_MOMENT))
        .transpose()?;
    let foot_pin_force =
        c.foot_pin_force.map(|f| ctx.in_range("capacity.foot_pin_force_N", f, &STRUCTURAL_FORCE)).transpose()?;
    Ok(Capacity {
        swl_radius: c.swl_radius_m.clone(),
        swl: c.swl_kg.clone(),
        hoist_rope,
        slew_bearing_tilting_moment,
        foot_pin_force,
    })
}

/// Least distance between consecutive points of a rope's path, m. A rope
/// segment of (nearly) zero length has no direction: its force turns over as
/// the points pass each other, and the equations become singular or crawl.
const MIN_SEGMENT: f64 = 0.1;

/// The parts of a crane whose geometry the ropes' paths depend on.
struct Reeving<'a> {
    boom: &'a Boom,
    a_frame: &'a AFrame,
    sa: &'a ShockAbsorber,
    hoist: &'a HoistRope,
    luffing: &'a LuffingRope,
}

impl<'a> Reeving<'a> {
    fn of(c: &'a CraneDescription) -> Self {
        Reeving {
            boom: &c.boom,
            a_frame: &c.a_frame,
            sa: &c.shock_absorber,
            hoist: &c.hoist_rope,
            luffing: &c.luffing_rope,
        }
    }

    /// The first rope segment shorter than [`MIN_SEGMENT`] in the
    /// undeformed crane at luffing angle `psi` (rad): the key to blame and
    /// the message (without where it was checked).
    fn fault(&self, psi: f64) -> Option<(&'static str, String)> {
        let (boom, hoist, luffing) = (self.boom, self.hoist, self.luffing);
        let (s, c) = psi.sin_cos();
        // A point of {4} in {2}: the boom turned by Ry(−ψ) about its foot pin.
        let in_2 = |p: &Vector3<f64>| boom.foot_pin + Vector3::new(p.x * c - p.z * s, p.y, p.x * s + p.z * c);
        let apex = self.a_frame.foot + Vector3::new(0.0, 0.0, self.a_frame.height);
        let pairs = [
            ("hoist_rope.guide_sheave_m", "the hoist drum (hoist_rope.drum_m)", hoist.drum, in_2(&hoist.guide_sheave)),
            (
                "hoist_rope.tip_sheave_m",
                "the guide sheave (hoist_rope.guide_sheave_m)",
                hoist.guide_sheave,
                hoist.tip_sheave,
            ),
            ("luffing_rope.drum_m", "the A-frame apex", luffing.drum, apex),
            ("luffing_rope.bridle_m", "the A-frame apex", apex, in_2(&luffing.bridle)),
        ];
        for (key, other, a, b) in pairs {
            let d = (a - b).norm();
            if d.is_nan() || d < MIN_SEGMENT {
                return Some((
                    key,
                    format!("lies {d:.3} m from {other}; the rope between them must be at least {MIN_SEGMENT} m long"),
                ));
            }
        }
        None
    }

    /// The shock absorber sheave coming within [`MIN_SEGMENT`] of the guide
    /// sheave over every stroke the model admits (−Δmax … 2Δmax), both in
    /// {4}: the key to blame and the message.
    fn sheave_fault(&self) -> Option<(&'static str, String)> {
        // The sheave slides along −x of {4}: p(u) = rest − u·x̂, u in −Δmax … 2Δmax.
        let (g, sa) = (self.hoist.guide_sheave, self.sa);
        let from = sa.rest_position + Vector3::new(sa.max_stroke, 0.0, 0.0);
        let to = sa.rest_position - Vector3::new(2.0 * sa.max_stroke, 0.0, 0.0);
        let along = to - from;
        let f = ((g - from).dot(&along) / along.norm_squared()).clamp(0.0, 1.0);
        let d = (from + f * along - g).norm();
        if d.is_nan() || d < MIN_SEGMENT {
            return Some((
                "shock_absorber.rest_position_m",
                format!(
                    "puts the sheave within {d:.3} m of the guide sheave hoist_rope.guide_sheave_m somewhere in its \
                     stroke range −max_stroke_m … 2·max_stroke_m; the rope loop between them must stay at least \
                     {MIN_SEGMENT} m long"
                ),
            ));
        }
        None
    }
}

fn convert_shock_absorber(s: &RawShockAbsorber, ctx: &Ctx<'_>) -> Res<ShockAbsorber> {
    const P: &str = "shock_absorber";
    let sheave_mass = ctx.in_range("shock_absorber.sheave_mass_kg", s.sheave_mass_kg, &SHEAVE_MASS)?;
    let rest_position = ctx.vec3_in("shock_absorber.rest_position_m", s.rest_position_m, &COORDINATE)?;
    for (key, v, bound) in [
        ("s1_N", s.s1, &SA_FORCE),
        ("s2_N", s.s2, &SA_FORCE),
        ("delta1_m", s.delta1_m, &STROKE),
        ("delta2_m", s.delta2_m, &STROKE),
    ] {
        ctx.in_range(&join(P, key), v, bound)?;
    }
    // The order of S1, S2, Δ1, Δ2, a > 1 and a soft working range: the
    // characteristic's own rules; then the bound of a.
    let characteristic = Characteristic::new(s.s1, s.s2, s.delta1_m, s.delta2_m, s.a).map_err(|e| {
        let key = match e.field {
            "s1" => "s1_N",
            "s2" => "s2_N",
            "delta1" => "delta1_m",
            "delta2" => "delta2_m",
            "a" => "a",
            other => other,
        };
        ctx.err(&join(P, key), e.rule)
    })?;
    ctx.in_range("shock_absorber.a", s.a, &ROUNDING)?;
    let damping = ctx.in_range("shock_absorber.damping_N_s_m", s.damping, &SA_DAMPING)?;
    let max_stroke = ctx.in_range("shock_absorber.max_stroke_m", s.max_stroke_m, &STROKE)?;
    if max_stroke <= s.delta2_m {
        return Err(ctx.err(
            "shock_absorber.max_stroke_m",
            format!("must be greater than delta2_m = {} m, got {max_stroke} m", s.delta2_m),
        ));
    }
    let stop_stiffness = ctx.in_range("shock_absorber.stop_stiffness_N_m", s.stop_stiffness, &STOP_STIFFNESS)?;
    let safe_stroke = ctx.in_range(
        "shock_absorber.safe_stroke_m",
        s.safe_stroke_m.unwrap_or(ShockAbsorber::DEFAULT_SAFE_STROKE),
        &SAFE_STROKE,
    )?;
    Ok(ShockAbsorber { sheave_mass, rest_position, characteristic, damping, max_stroke, stop_stiffness, safe_stroke })
}

/// The load case of a case file, against its validated crane, with the
/// warnings about both.
pub(super) fn convert_case(raw: RawCase, ctx: &Ctx<'_>, crane: CraneDescription, files: &dyn DataFiles) -> Res<Loaded> {
    let trace = raw.run.formulation == Some(FormulationKind::Trace);
    let structure = convert_structure(raw.structure.as_ref(), ctx, trace)?;
    let run = convert_run(&raw.run, ctx, !structure.is_rigid())?;
    let base = match &raw.base {
        Some(m) => convert_motion(m, "base", false, ctx)?.0,
        None => RigidMotion::default(),
    };
    let (mut vessel, under_tip) = convert_motion(&raw.vessel, "vessel", true, ctx)?;
    let (boom, psi0) = convert_boom_start(raw.boom.as_ref(), &crane, ctx)?;
    let load = convert_load(&raw.load, ctx)?;
    if let Some(m) = &raw.base {
        ctx.not_allowed("base.deck_area_m", &m.deck_area_m, "for the crane base (only for [vessel])")?;
    }
    let deck_area = raw.vessel.deck_area_m.map(|a| convert_deck_area(a, &load, ctx)).transpose()?;
    let tip = base.rest_position + Vector3::new(0.0, 0.0, crane.pedestal.height) + crane.tip_in_slewing_frame(psi0);
    if under_tip {
        place_under_tip(&mut vessel, &load, &tip);
    }
    let mut warnings = Vec::new();
    if let Some(w) = off_lead(&vessel, &load, &tip, under_tip) {
        warnings.push(w);
    }
    let sea = convert_sea(&raw, &base, &vessel, ctx, (crane.gravity, run.t_end), files, &mut warnings)?;
    // The still waterline of a sea state: the supply vessel's RAO origin.
    let waterline = sea.as_ref().map(|s| vessel.rest_position.z + s.vessel.origin.z);
    let load = Load { hydro: raw.load.hydro.as_ref().map(|h| convert_hydro(h, waterline, ctx)).transpose()?, ..load };
    let hoist = convert_hoist(&raw.hoist, ctx)?;
    let heave_compensation =
        raw.hoist.compensation.as_ref().map(|c| convert_compensation(c, &hoist, &load, ctx)).transpose()?;
    let rope_nodes = convert_rope_nodes(raw.hoist.rope_nodes, &crane, &load, ctx)?;
    let two_block = match raw.hoist.two_block.unwrap_or(TwoBlockKind::StopHoist) {
        TwoBlockKind::StopHoist => TwoBlockAction::StopHoist,
        TwoBlockKind::EndRun => TwoBlockAction::EndRun,
    };
    let slew = match &raw.slew {
        Some(s) => {
            let speed =
                Speed { key: "rate_deg_s", si: deg_to_rad(s.rate_deg_s), file: s.rate_deg_s, bound: &SLEW_RATE };
            profile(ctx, "slew", speed, s.ramp_s, s.start_s, s.stop_s)?
        }
        None => SpeedProfile::STILL,
    };
    let luffing = match &raw.luffing {
        Some(l) => {
            let speed =
                Speed { key: "rope_speed_m_s", si: l.rope_speed_m_s, file: l.rope_speed_m_s, bound: &ROPE_SPEED };
            profile(ctx, "luffing", speed, l.ramp_s, l.start_s, l.stop_s)?
        }
        None => SpeedProfile::STILL,
    };
    let shock_absorber = raw.shock_absorber.unwrap_or(true);
    warnings.splice(0..0, crane_warnings(&crane, shock_absorber));
    let case = LoadCase {
        name: raw.name,
        description: raw.description.unwrap_or_default(),
        base,
        vessel,
        vessel_under_tip: under_tip,
        deck_area,
        sea,
        load,
        hoist,
        heave_compensation,
        rope_nodes,
        two_block,
        slew,
        luffing,
        shock_absorber,
        structure,
        boom,
        run,
    };
    Ok(Loaded { scenario: Scenario { crane, case }, warnings })
}

/// `[boom]` of a case: where the boom starts, and its angle ψ₀ (rad),
/// whose undeformed rope paths are checked as the crane's are at its
/// reference angle.
fn convert_boom_start(r: Option<&RawBoomStart>, crane: &CraneDescription, ctx: &Ctx<'_>) -> Res<(BoomStart, f64)> {
    let (start, key) = match r.map(|r| (r.angle_deg, r.radius_m)) {
        None | Some((None, None)) => return Ok((BoomStart::Reference, crane.luffing_rope.reference_angle)),
        Some((Some(_), Some(_))) => {
            return Err(ctx.err("boom", "give either angle_deg or radius_m, not both"));
        }
        Some((Some(a), None)) => (BoomStart::Angle(luffing_angle(ctx, "boom.angle_deg", a)?), "boom.angle_deg"),
        Some((None, Some(r))) => (BoomStart::Radius(ctx.in_range("boom.radius_m", r, &LENGTH)?), "boom.radius_m"),
    };
    let psi = crane.start_angle(start).map_err(|e| ctx.err(key, e.to_string()))?;
    if let Some((crane_key, message)) = Reeving::of(crane).fault(psi) {
        return Err(ctx.err(
            key,
            format!(
                "puts the boom at {:.2}°, where the crane's {crane_key} {message} (structure undeformed)",
                psi.to_degrees()
            ),
        ));
    }
    Ok((start, psi))
}

/// Moves the vessel's rest position in x and y so that the load's resting
/// point on its deck lies straight under `tip` (m, in {0}): the tip sheave
/// at the start, structure undeformed, the base and the vessel at rest (no
/// rotation) and the slew angle 0.
fn place_under_tip(vessel: &mut RigidMotion, load: &Load, tip: &Vector3<f64>) {
    vessel.rest_position.x = tip.x - load.resting_point.x;
    vessel.rest_position.y = tip.y - load.resting_point.y;
}

/// Angle of the hoist rope from the vertical beyond which a load on the deck
/// is said to be pulled off-lead at the start, rad (1°).
const OFF_LEAD_WARNING: f64 = std::f64::consts::PI / 180.0;

/// A warning when the load resting on (or fixed to) the deck does not lie
/// under the tip sheave at the start (base and vessel at rest): the hoist
/// rope would then pull it sideways as it lifts.
fn off_lead(vessel: &RigidMotion, load: &Load, tip: &Vector3<f64>, under_tip: bool) -> Option<String> {
    if matches!(load.start, LoadStart::InAir { .. }) || under_tip {
        return None;
    }
    let hook = vessel.rest_position + load.resting_point;
    let d = tip - hook;
    let angle = d.xy().norm().atan2(d.z);
    (angle > OFF_LEAD_WARNING).then(|| {
        format!(
            "the load's resting point lies {:.2} m across from under the tip sheave (the hoist rope {:.1}° off the \
             vertical at the start, structure undeformed): vessel.rest_position_m stays where it is given; give \
             vessel.rest_height_m instead to put the deck under the hook at the boom's radius",
            d.xy().norm(),
            angle.to_degrees()
        )
    })
}

/// Most segments a member may have with the recursive formulation. The
/// beam tests converge far below it; the stiff integrator's W-solve grows
/// about linearly with the 3·n coordinates a member brings (the structured
/// solve of `model/stiff.rs`), and 200 segments in every member (1 405
/// coordinates) run LC-2's 12 s in well under a minute (BENCHMARKS.md,
/// issue 24 point 4; `docs/model.md`'s convergence study).
pub const MAX_ELEMENTS: i64 = 200;
/// Most segments a member may have with the trace formulation, whose cost
/// grows much faster: 20 in every member run LC-2 in about 14 s.
pub const MAX_ELEMENTS_TRACE: i64 = 20;

fn convert_structure(r: Option<&RawStructure>, ctx: &Ctx<'_>, trace: bool) -> Res<Discretization> {
    let Some(r) = r else { return Ok(Discretization::RIGID) };
    let (max, why) = if trace { (MAX_ELEMENTS_TRACE, " with formulation = \"trace\"") } else { (MAX_ELEMENTS, "") };
    let count = |key: &str, v: Option<i64>| -> Res<usize> {
        let v = v.unwrap_or(0);
        if !(0..=max).contains(&v) {
            return Err(ctx.err(key, format!("must be a whole number from 0 (rigid) to {max}{why}, got {v}")));
        }
        Ok(v as usize)
    };
    Ok(Discretization {
        pedestal: count("structure.pedestal_elements", r.pedestal_elements)?,
        a_frame: count("structure.a_frame_elements", r.a_frame_elements)?,
        boom: count("structure.boom_elements", r.boom_elements)?,
    })
}

/// `flexible`: some member has elements, so the equations are stiff and the
/// stiff integrator is the default.
fn convert_run(r: &RawRun, ctx: &Ctx<'_>, flexible: bool) -> Res<RunSettings> {
    let kind = r.integrator.unwrap_or(if flexible { IntegratorKind::Stiff } else { IntegratorKind::Adaptive });
    let integrator = match kind {
        IntegratorKind::Adaptive | IntegratorKind::Stiff => {
            ctx.not_allowed("run.step_s", &r.step_s, "with an adaptive integrator (only with \"rk4\")")?;
            let default = if kind == IntegratorKind::Stiff {
                IntegratorChoice::DEFAULT_STIFF_RTOL
            } else {
                IntegratorChoice::DEFAULT_RTOL
            };
            let (rtol, atol) = (r.rtol.unwrap_or(default), r.atol.unwrap_or(IntegratorChoice::DEFAULT_ATOL));
            if kind == IntegratorKind::Stiff {
                IntegratorChoice::Stiff { rtol, atol }
            } else {
                IntegratorChoice::Adaptive { rtol, atol }
            }
        }
        IntegratorKind::Rk4 => {
            let why = "with integrator = \"rk4\" (only with \"adaptive\" or \"stiff\"; the rk4 step is step_s)";
            ctx.not_allowed("run.rtol", &r.rtol, why)?;
            ctx.not_allowed("run.atol", &r.atol, why)?;
            IntegratorChoice::Rk4 { step: r.step_s.unwrap_or(IntegratorChoice::DEFAULT_RK4_STEP) }
        }
    };
    // The default interval, for a run shorter than it, is the whole run.
    let output_interval = r.output_interval_s.unwrap_or_else(|| RunSettings::default_output_interval(r.t_end_s));
    let formulation = match r.formulation.unwrap_or(FormulationKind::Recursive) {
        FormulationKind::Recursive => Formulation::Recursive,
        FormulationKind::Trace => Formulation::Trace,
    };
    let run = RunSettings { t_end: r.t_end_s, integrator, output_interval, formulation };
    // The bounds of a run's work; the number of rows of its time series is
    // a bound of keeping it, checked where it is kept (`check_run`).
    check_work(&run).map_err(|e| {
        // With the default interval, an interval the run cannot have is the
        // run length's doing: name the key the file gives.
        let key = if e.key == "run.output_interval_s" && r.output_interval_s.is_none() { "run.t_end_s" } else { e.key };
        ctx.err(key, e.message)
    })?;
    Ok(run)
}

/// One series term as written in the file, amplitude in file units.
struct TermIn {
    amplitude: f64,
    period: Option<f64>,
    omega: Option<f64>,
    phase: Option<f64>,
}

/// One series term; `amp_key` names the amplitude key, `amp_bound` bounds
/// it in the file's unit, `to_si` converts it (the identity for m,
/// [`amplitude_deg_to_rad`] for degrees).
fn harmonic(
    ctx: &Ctx<'_>,
    term: &str,
    amp_key: &str,
    amp_bound: &Bound,
    to_si: fn(f64) -> f64,
    t: TermIn,
) -> Res<Harmonic> {
    let amplitude = to_si(ctx.in_range(&join(term, amp_key), t.amplitude, amp_bound)?);
    let (period, omega, phase) = (t.period, t.omega, t.phase);
    let omega = match (period, omega) {
        (Some(p), None) => period_to_omega(ctx.in_range(&join(term, "period_s"), p, &PERIOD)?),
        (None, Some(w)) => ctx.in_range(&join(term, "omega_rad_s"), w, &OMEGA)?,
        (Some(_), Some(_)) => {
            return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s, not both"));
        }
        (None, None) => return Err(ctx.err(term, "give exactly one of period_s and omega_rad_s; neither is given")),
    };
    let phase = ctx.in_range(&join(term, "phase_rad"), phase.unwrap_or(0.0), &PHASE)?;
    Ok(Harmonic { amplitude, omega, phase })
}

/// The rigid motion of `[<prefix>]` and whether its rest position is to be
/// placed under the hook (`vessel.rest_height_m` given: only its z is set
/// here, [`place_under_tip`] sets x and y). `vessel`: the supply vessel,
/// which must say where it rests; the base rests at the origin of {0}
/// unless it says otherwise.
fn convert_motion(m: &RawMotion, prefix: &str, vessel: bool, ctx: &Ctx<'_>) -> Res<(RigidMotion, bool)> {
    let rest_key = join(prefix, "rest_position_m");
    let height_key = join(prefix, "rest_height_m");
    if !vessel {
        ctx.not_allowed(&height_key, &m.rest_height_m, "for the crane base (only for [vessel])")?;
    }
    let (rest_position, under_tip) = match (m.rest_position_m, m.rest_height_m) {
        (Some(_), Some(_)) => {
            return Err(ctx.err(
                &height_key,
                "give either rest_position_m (the deck stays there) or rest_height_m (the deck's landing spot \
                 follows the boom's radius), not both",
            ));
        }
        (Some(p), None) => (ctx.vec3_in(&rest_key, p, &COORDINATE)?, false),
        (None, Some(z)) => (Vector3::new(0.0, 0.0, ctx.in_range(&height_key, z, &COORDINATE)?), true),
        (None, None) if vessel => {
            return Err(ctx.err(
                &rest_key,
                format!(
                    "missing required key (the position of the origin of [{prefix}] in {{0}} at rest, e.g. [22.0, \
                     0.0, -20.0]; or give rest_height_m to put the deck under the hook)"
                ),
            ));
        }
        (None, None) => (Vector3::zeros(), false),
    };
    let velocity = match m.velocity_m_s {
        Some(v) => ctx.vec3_in(&join(prefix, "velocity_m_s"), v, &DRIFT_VELOCITY)?,
        None => Vector3::zeros(),
    };
    let mut series: [Vec<Harmonic>; 6] = Default::default();
    for (slot, (name, terms)) in series.iter_mut().zip([("surge", &m.surge), ("sway", &m.sway), ("heave", &m.heave)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_m, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_m", &AMPLITUDE, |a| a, t)?);
        }
    }
    for (slot, (name, terms)) in series[3..].iter_mut().zip([("roll", &m.roll), ("pitch", &m.pitch), ("yaw", &m.yaw)]) {
        for (i, t) in terms.iter().enumerate() {
            let term = format!("{prefix}.{name}[{i}]");
            let t = TermIn { amplitude: t.amplitude_deg, period: t.period_s, omega: t.omega_rad_s, phase: t.phase_rad };
            slot.push(harmonic(ctx, &term, "amplitude_deg", &ANGULAR_AMPLITUDE, amplitude_deg_to_rad, t)?);
        }
    }
    Ok((RigidMotion { rest_position, velocity, series }, under_tip))
}

/// The RAOs of `[<prefix>.raos]`, the table read by `read`, which also
/// gives the path to keep for the file (absolute, so that the scenario
/// written back reads from anywhere).
fn convert_raos(r: &RawRaos, prefix: &str, ctx: &Ctx<'_>, files: &dyn DataFiles) -> Res<VesselRaos> {
    let p = format!("{prefix}.raos");
    let format = match r.format.unwrap_or(RaoFormatName::Csv) {
        RaoFormatName::Csv => {
            ctx.not_allowed(&join(&p, "ulen_m"), &r.ulen_m, "with format = \"csv\" (only with \"wamit\")")?;
            RaoFormat::Csv {
                phase: match r.phase.unwrap_or(PhaseName::Lead) {
                    PhaseName::Lead => PhaseConvention::Lead,
                    PhaseName::Lag => PhaseConvention::Lag,
                },
                heading: match r.heading.unwrap_or(HeadingName::GoingTo) {
                    HeadingName::GoingTo => HeadingConvention::GoingTo,
                    HeadingName::ComingFrom => HeadingConvention::ComingFrom,
                },
            }
        }
        RaoFormatName::Wamit => {
            let why =
                "with format = \"wamit\" (WAMIT's phases lead and its headings are the direction the waves go to)";
            ctx.not_allowed(&join(&p, "phase"), &r.phase, why)?;
            ctx.not_allowed(&join(&p, "heading"), &r.heading, why)?;
            let ulen = ctx.required(
                &join(&p, "ulen_m"),
                r.ulen_m,
                "with format = \"wamit\" (the length ULEN of the WAMIT run, which divides its rotation RAOs)",
            )?;
            RaoFormat::Wamit { ulen: ctx.in_range(&join(&p, "ulen_m"), ulen, &ULEN)? }
        }
    };
    let origin = ctx.vec3_in(&join(&p, "origin_m"), r.origin_m.unwrap_or([0.0; 3]), &COORDINATE)?;
    let (table, file) = files.raos(prefix, r, &format)?;
    Ok(VesselRaos { file, format, origin, table })
}

/// The sea state of `[sea]` and the RAOs of `[vessel.raos]` and
/// `[base.raos]`, checked against each other and against the series of
/// `base` and `vessel`.
fn convert_sea(
    raw: &RawCase,
    base: &RigidMotion,
    vessel: &RigidMotion,
    ctx: &Ctx<'_>,
    (gravity, t_end): (f64, f64),
    files: &dyn DataFiles,
    warnings: &mut Vec<String>,
) -> Res<Option<Sea>> {
    let vessel_raos = raw.vessel.raos.as_ref();
    let base_raos = raw.base.as_ref().and_then(|b| b.raos.as_ref());
    let Some(sea) = &raw.sea else {
        let why = "without a [sea] table (the RAOs turn its waves into motion)";
        ctx.not_allowed("vessel.raos", &vessel_raos, why)?;
        ctx.not_allowed("base.raos", &base_raos, why)?;
        return Ok(None);
    };
    let vessel_raos = ctx.required(
        "vessel.raos",
        vessel_raos,
        "with a [sea] table (the supply vessel's RAOs: [vessel.raos] with file = \"…\")",
    )?;
    for (prefix, m, raos) in [("vessel", vessel, true), ("base", base, base_raos.is_some())] {
        if !raos {
            continue;
        }
        if let Some(k) = m.series.iter().position(|s| !s.is_empty()) {
            return Err(ctx.err(
                &format!("{prefix}.{}", crate::excitation::COORDINATES[k]),
                format!("not allowed with [{prefix}.raos]: the sea state moves the {prefix} through its RAOs"),
            ));
        }
        if m.velocity != Vector3::zeros() {
            return Err(ctx.err(
                &join(prefix, "velocity_m_s"),
                format!(
                    "must be zero with [{prefix}.raos]: RAOs of a vessel under way need encounter frequencies, \
                     which offcrane does not compute"
                ),
            ));
        }
    }
    let heading = deg_to_rad(ctx.in_range("sea.heading_deg", sea.heading_deg, &HEADING)?);
    let source = match &sea.record {
        Some(file) => {
            let why = "with record = \"…\" (the record gives the sea)";
            ctx.not_allowed("sea.spectrum", &sea.spectrum, why)?;
            ctx.not_allowed("sea.hs_m", &sea.hs_m, why)?;
            ctx.not_allowed("sea.tp_s", &sea.tp_s, why)?;
            ctx.not_allowed("sea.tz_s", &sea.tz_s, why)?;
            ctx.not_allowed("sea.gamma", &sea.gamma, why)?;
            ctx.not_allowed("sea.components", &sea.components, why)?;
            ctx.not_allowed("sea.discretisation", &sea.discretisation, why)?;
            ctx.not_allowed("sea.seed", &sea.seed, "with record = \"…\" (a record is one realisation)")?;
            ctx.not_allowed(
                "sea.spreading_s",
                &sea.spreading_s,
                "with record = \"…\" (a record at one point is long-crested)",
            )?;
            let (samples, kept) = files.record(file)?;
            let start = ctx.in_range("sea.record_start_s", sea.record_start_s.unwrap_or(0.0), &DRIVE_TIME)?;
            if start >= samples.duration() {
                return Err(ctx.err(
                    "sea.record_start_s",
                    format!("must be within the record's {} s, got {start} s", samples.duration()),
                ));
            }
            let point = match sea.record_point_m {
                Some(p) => {
                    for (i, v) in p.iter().enumerate() {
                        ctx.in_range(&format!("sea.record_point_m[{i}]"), *v, &COORDINATE)?;
                    }
                    Some(p)
                }
                None => None,
            };
            let hs = samples.significant_height();
            if !HS.contains(hs) {
                return Err(ctx.err(
                    "sea.record",
                    format!(
                        "the record {kept} has Hs = 4·σ = {hs:.4} m; a sea state's Hs must be {} (a record of \
                         elevations in m about still water is needed)",
                        HS.rule()
                    ),
                ));
            }
            let tp = samples.peak_period();
            if start + t_end > samples.duration() {
                warnings.push(format!(
                    "sea.record: the run's {t_end} s from record_start_s = {start} s outlast the record's {} s; \
                     the record's components repeat it from its start",
                    samples.duration()
                ));
            }
            SeaSource::Record { samples, file: kept, start, point, hs, tp }
        }
        None => {
            let why = "without record = \"…\"";
            ctx.not_allowed("sea.record_start_s", &sea.record_start_s, why)?;
            ctx.not_allowed("sea.record_point_m", &sea.record_point_m, why)?;
            let spectrum = ctx.required(
                "sea.spectrum",
                sea.spectrum,
                "without record = \"…\" (\"jonswap\" or \"pierson-moskowitz\")",
            )?;
            let hs = ctx.required("sea.hs_m", sea.hs_m, "without record = \"…\" (the significant wave height, m)")?;
            spectral(sea, spectrum, hs, ctx)?
        }
    };
    let vessel_raos = convert_raos(vessel_raos, "vessel", ctx, files)?;
    let base_raos = base_raos.map(|r| convert_raos(r, "base", ctx, files)).transpose()?;
    // The frequency range: as given, or the default multiples of ωp within
    // every table's range.
    let tables: Vec<(&str, &RaoTable)> =
        std::iter::once(("vessel", &vessel_raos.table)).chain(base_raos.as_ref().map(|b| ("base", &b.table))).collect();
    // A spectrum's default range is a band about its peak, a record's all of
    // its components (below the Nyquist frequency).
    let (mut lo, mut hi) = match &source {
        SeaSource::Spectrum { tp, .. } => {
            let wp = std::f64::consts::TAU / tp;
            (SeaState::DEFAULT_OMEGA_MIN_FACTOR * wp, SeaState::DEFAULT_OMEGA_MAX_FACTOR * wp)
        }
        SeaSource::Record { samples, .. } => (samples.frequency_spacing(), samples.nyquist() * (1.0 - 1e-9)),
    };
    for (_, t) in &tables {
        let (a, b) = t.omega_range();
        lo = lo.max(a);
        hi = hi.min(b);
    }
    let omega_min = match sea.omega_min_rad_s {
        Some(w) => ctx.in_range("sea.omega_min_rad_s", w, &SEA_OMEGA)?,
        None => lo,
    };
    let omega_max = match sea.omega_max_rad_s {
        Some(w) => ctx.in_range("sea.omega_max_rad_s", w, &SEA_OMEGA)?,
        None => hi,
    };
    if omega_max <= omega_min {
        let key = if sea.omega_max_rad_s.is_some() { "sea.omega_max_rad_s" } else { "sea.omega_min_rad_s" };
        let default = match &source {
            SeaSource::Spectrum { .. } => {
                format!("{}·ωp … {}·ωp", SeaState::DEFAULT_OMEGA_MIN_FACTOR, SeaState::DEFAULT_OMEGA_MAX_FACTOR)
            }
            SeaSource::Record { samples, .. } => format!(
                "the record's components, {:.4} rad/s up to its Nyquist frequency {:.4} rad/s,",
                samples.frequency_spacing(),
                samples.nyquist()
            ),
        };
        return Err(ctx.err(
            key,
            format!(
                "the frequency range {omega_min:.4} … {omega_max:.4} rad/s is empty (omega_max_rad_s must exceed \
                 omega_min_rad_s; without them the range is {default} within the RAO tables' frequencies)"
            ),
        ));
    }
    for (prefix, t) in &tables {
        let (a, b) = t.omega_range();
        let file = if *prefix == "vessel" { &vessel_raos.file } else { &base_raos.as_ref().expect("listed").file };
        for (key, w, given) in [
            ("sea.omega_min_rad_s", omega_min, sea.omega_min_rad_s),
            ("sea.omega_max_rad_s", omega_max, sea.omega_max_rad_s),
        ] {
            if w < a * (1.0 - 1e-12) || w > b * (1.0 + 1e-12) {
                let how = if given.is_some() { "" } else { " (the default)" };
                return Err(ctx.err(
                    key,
                    format!(
                        "{w:.4} rad/s{how} is outside the frequencies of the RAO table {file} of [{prefix}.raos], \
                         {a:.4} … {b:.4} rad/s (periods {:.3} … {:.3} s)",
                        std::f64::consts::TAU / b,
                        std::f64::consts::TAU / a
                    ),
                ));
            }
        }
        if let Err(e) = t.at(omega_min, heading) {
            return Err(ctx.err("sea.heading_deg", format!("{e} of {file} ([{prefix}.raos])")));
        }
        // Spread components travel in every direction.
        if matches!(source, SeaSource::Spectrum { spreading: Some(_), .. }) {
            if let Some(e) = (0..72).find_map(|k| t.at(omega_min, (5.0 * k as f64).to_radians()).err()) {
                return Err(ctx.err(
                    "sea.spreading_s",
                    format!(
                        "spread waves come from every direction, and the RAO table {file} of [{prefix}.raos] has no \
                         values for some: {e} (a table of 0°–180°, taken as symmetric, or of the whole circle is needed)"
                    ),
                ));
            }
        }
    }
    let rest = |m: &RigidMotion, r: &VesselRaos| m.rest_position + r.origin;
    let omega_given = [sea.omega_min_rad_s.is_some(), sea.omega_max_rad_s.is_some()];
    let mut state = match source {
        SeaSource::Spectrum { spectrum, hs, tp, gamma, components, seed, discretisation, spreading } => SeaState {
            spectrum,
            hs,
            tp,
            gamma,
            heading,
            components,
            omega_min,
            omega_max,
            omega_given,
            discretisation,
            seed,
            spreading,
            record: None,
        },
        SeaSource::Record { samples, file, start, point, hs, tp } => {
            let at = rest(vessel, &vessel_raos);
            let point = point.unwrap_or([at.x, at.y]);
            SeaState {
                spectrum: SpectrumKind::PiersonMoskowitz,
                hs,
                tp,
                gamma: 1.0,
                heading,
                components: 0,
                omega_min,
                omega_max,
                omega_given,
                discretisation: Discretisation::EqualWidth,
                seed: 0,
                spreading: None,
                record: Some(WaveRecord { file, samples, start, point }),
            }
        }
    };
    let (hs, tp) = (state.hs, state.tp);
    let steepness = std::f64::consts::TAU * hs / (gravity * tp * tp);
    if steepness > MAX_STEEPNESS {
        warnings.push(format!(
            "sea: Hs = {hs} m with Tp = {tp:.3} s is steeper (2π·Hs/(g·Tp²) = 1/{:.1}) than the 1/15 of DNV-RP-C205 \
             §3.5.5.5 beyond which waves break",
            1.0 / steepness
        ));
    }
    match &state.record {
        None => {
            let captured = state.spectrum().variance(omega_min, omega_max, 4000) / (hs * hs / 16.0);
            if captured < 0.98 {
                warnings.push(format!(
                    "sea: the frequency range {omega_min:.3} … {omega_max:.3} rad/s holds {:.1} % of the spectrum's \
                     variance; the realisation's Hs is {:.3} m, not {hs} m",
                    100.0 * captured,
                    hs * captured.sqrt()
                ));
            }
        }
        Some(r) => {
            let count = state.component_count();
            let (lo_n, hi_n) = COMPONENTS;
            if !(lo_n as usize..=hi_n as usize).contains(&count) {
                return Err(ctx.err(
                    "sea.record",
                    format!(
                        "the record {} has {count} components (spaced 2π/{} s = {:.5} rad/s) in the frequency range \
                         {omega_min:.4} … {omega_max:.4} rad/s; {lo_n} to {hi_n} are allowed (a shorter record or a \
                         narrower range has fewer)",
                        r.file,
                        r.samples.duration(),
                        r.samples.frequency_spacing()
                    ),
                ));
            }
            state.components = count;
            let kept: f64 = state.waves(gravity).iter().map(|w| w.amplitude * w.amplitude / 2.0).sum();
            let captured = kept / r.samples.variance();
            if captured < 0.98 {
                warnings.push(format!(
                    "sea: the frequency range {omega_min:.3} … {omega_max:.3} rad/s holds {:.1} % of the record's \
                     variance; its Hs is {:.3} m there, not the record's {hs:.3} m",
                    100.0 * captured,
                    hs * captured.sqrt()
                ));
            }
        }
    }
    Ok(Some(Sea { state, vessel: vessel_raos, base: base_raos }))
}

/// Where a sea state's components come from: a spectrum's realisation or a
/// record's transform.
enum SeaSource {
    Spectrum {
        spectrum: SpectrumKind,
        hs: f64,
        tp: f64,
        gamma: f64,
        components: usize,
        seed: u64,
        discretisation: Discretisation,
        spreading: Option<f64>,
    },
    Record {
        samples: ElevationRecord,
        file: String,
        start: f64,
        /// `None`: the vessel's RAO origin at rest.
        point: Option<[f64; 2]>,
        hs: f64,
        tp: f64,
    },
}

/// The spectrum's settings of `[sea]`, its significant height `hs` given.
fn spectral(sea: &RawSea, spectrum: SpectrumName, hs: f64, ctx: &Ctx<'_>) -> Res<SeaSource> {
    let hs = ctx.in_range("sea.hs_m", hs, &HS)?;
    let (spectrum, gamma_given) = match spectrum {
        SpectrumName::Jonswap => {
            (SpectrumKind::Jonswap, sea.gamma.map(|g| ctx.in_range("sea.gamma", g, &GAMMA)).transpose()?)
        }
        SpectrumName::PiersonMoskowitz => {
            ctx.not_allowed(
                "sea.gamma",
                &sea.gamma,
                "with spectrum = \"pierson-moskowitz\" (its γ is 1; use \"jonswap\" for another)",
            )?;
            (SpectrumKind::PiersonMoskowitz, Some(1.0))
        }
    };
    let gamma_of = |tp: f64| gamma_given.unwrap_or_else(|| default_gamma(hs, tp));
    let tp = match (sea.tp_s, sea.tz_s) {
        (Some(tp), None) => ctx.in_range("sea.tp_s", tp, &SEA_PERIOD)?,
        (None, Some(tz)) => {
            let tz = ctx.in_range("sea.tz_s", tz, &SEA_PERIOD)?;
            // Tp = Tz / r(γ(Tp)): a fixed point, γ's dependence on Tp being weak.
            let mut tp = tz / tz_over_tp(gamma_of(tz / 0.75));
            for _ in 0..100 {
                tp = tz / tz_over_tp(gamma_of(tp));
            }
            if !SEA_PERIOD.contains(tp) {
                return Err(ctx.err(
                    "sea.tz_s",
                    format!(
                        "gives the peak period Tp = Tz/{:.4} = {tp:.3} s, outside the 1 … 40 s of tp_s",
                        tz_over_tp(gamma_of(tp))
                    ),
                ));
            }
            tp
        }
        (Some(_), Some(_)) => return Err(ctx.err("sea", "give exactly one of tp_s and tz_s, not both")),
        (None, None) => return Err(ctx.err("sea", "give exactly one of tp_s and tz_s; neither is given")),
    };
    let gamma = gamma_of(tp);
    let components = sea.components.unwrap_or(SeaState::DEFAULT_COMPONENTS as i64);
    let (lo_n, hi_n) = COMPONENTS;
    if !(lo_n..=hi_n).contains(&components) {
        return Err(
            ctx.err("sea.components", format!("must be a whole number from {lo_n} to {hi_n}, got {components}"))
        );
    }
    let seed = sea.seed.unwrap_or(0);
    if seed < 0 {
        return Err(ctx.err("sea.seed", format!("must be a whole number, at least 0, got {seed}")));
    }
    let discretisation = match sea.discretisation.unwrap_or(DiscretisationName::EqualEnergy) {
        DiscretisationName::EqualEnergy => Discretisation::EqualEnergy,
        DiscretisationName::EqualWidth => Discretisation::EqualWidth,
    };
    let spreading = sea.spreading_s.map(|s| ctx.in_range("sea.spreading_s", s, &SPREADING)).transpose()?;
    Ok(SeaSource::Spectrum {
        spectrum,
        hs,
        tp,
        gamma,
        components: components as usize,
        seed: seed as u64,
        discretisation,
        spreading,
    })
}

fn convert_load(l: &RawLoad, ctx: &Ctx<'_>) -> Res<Load> {
    let mass = ctx.in_range("load.mass_kg", l.mass_kg, &LOAD_MASS)?;
    let resting_point = ctx.vec3_in(
        "load.resting_point_m",
        l.resting_point_m.unwrap_or(Load::DEFAULT_RESTING_POINT.into()),
        &COORDINATE,
    )?;
    let start = match l.start {
        StartKind::InAir => {
            let why = "with start = \"in_air\" (only with \"on_deck\" or \"fixed_to_deck\")";
            ctx.not_allowed("load.slack_m", &l.slack_m, why)?;
            let below = ctx.required(
                "load.below_tip_m",
                l.below_tip_m,
                "with start = \"in_air\" (the hook's distance below the tip sheave, m)",
            )?;
            let below_tip = ctx.in_range("load.below_tip_m", below, &LENGTH)?;
            let offset = ctx.vec3_in("load.offset_m", l.offset_m.unwrap_or([0.0; 3]), &COORDINATE)?;
            LoadStart::InAir { below_tip, offset }
        }
        kind @ (StartKind::OnDeck | StartKind::FixedToDeck) => {
            let name = if kind == StartKind::OnDeck { "on_deck" } else { "fixed_to_deck" };
            let why = format!("with start = \"{name}\" (only with \"in_air\")");
            ctx.not_allowed("load.below_tip_m", &l.below_tip_m, &why)?;
            ctx.not_allowed("load.offset_m", &l.offset_m, &why)?;
            let slack = ctx.in_range("load.slack_m", l.slack_m.unwrap_or(LoadStart::DEFAULT_SLACK), &SLACK)?;
            if kind == StartKind::OnDeck {
                LoadStart::OnDeck { slack }
            } else {
                LoadStart::FixedToDeck { slack }
            }
        }
    };
    Ok(Load { mass, resting_point, start, hydro: None })
}

/// `[load.hydro]`, with the still waterline `waterline` of the case's sea
/// state (m, z in {0}; `None` without one) as the default water level.
fn convert_hydro(h: &RawHydro, waterline: Option<f64>, ctx: &Ctx<'_>) -> Res<LoadHydro> {
    let dimension = |key: &str, v: Option<f64>, why: &str| -> Res<f64> {
        let full = format!("load.hydro.{key}");
        let v = ctx.required(&full, v, why)?;
        ctx.in_range(&full, v, &LENGTH)
    };
    let shape = match h.shape {
        ShapeKind::Box => {
            let why = "with shape = \"box\" (only with \"cylinder\" or \"sphere\")";
            ctx.not_allowed("load.hydro.diameter_m", &h.diameter_m, why)?;
            let need = "with shape = \"box\" (its length, width and height, m)";
            HydroShape::Box {
                length: dimension("length_m", h.length_m, need)?,
                width: dimension("width_m", h.width_m, need)?,
                height: dimension("height_m", h.height_m, need)?,
            }
        }
        ShapeKind::Cylinder => {
            let why = "with shape = \"cylinder\" (only with \"box\"; a cylinder has a diameter_m and a height_m)";
            ctx.not_allowed("load.hydro.length_m", &h.length_m, why)?;
            ctx.not_allowed("load.hydro.width_m", &h.width_m, why)?;
            let need = "with shape = \"cylinder\" (its diameter and height, m; its axis is vertical)";
            HydroShape::Cylinder {
                diameter: dimension("diameter_m", h.diameter_m, need)?,
                height: dimension("height_m", h.height_m, need)?,
            }
        }
        ShapeKind::Sphere => {
            let why = "with shape = \"sphere\" (a sphere has a diameter_m alone)";
            for (key, v) in [("length_m", &h.length_m), ("width_m", &h.width_m), ("height_m", &h.height_m)] {
                ctx.not_allowed(&format!("load.hydro.{key}"), v, why)?;
            }
            HydroShape::Sphere {
                diameter: dimension("diameter_m", h.diameter_m, "with shape = \"sphere\" (its diameter, m)")?,
            }
        }
    };
    let defaults = LoadHydro::of_shape(shape);
    let coefficient = |key: &str, v: Option<f64>, default: f64, bound: &Bound| -> Res<f64> {
        ctx.in_range(&format!("load.hydro.{key}"), v.unwrap_or(default), bound)
    };
    let displaced_volume = match h.displaced_volume_m3 {
        Some(v) => {
            let key = "load.hydro.displaced_volume_m3";
            if !(v.is_finite() && v > 0.0 && v <= shape.volume()) {
                return Err(ctx.err(
                    key,
                    format!(
                        "must be positive and at most the {}'s volume, {} m³ (the water the load displaces fits in \
                         its body), got {v}",
                        shape.name(),
                        crate::message::number(shape.volume())
                    ),
                ));
            }
            Some(v)
        }
        None => None,
    };
    let water_level = match (h.water_level_m, waterline) {
        (Some(z), _) => ctx.in_range("load.hydro.water_level_m", z, &COORDINATE)?,
        (None, Some(z)) => z,
        (None, None) => {
            return Err(ctx.err(
                "load.hydro.water_level_m",
                "is needed without a [sea] table (the height of still water in {0}, m; with a sea state it is the \
                 supply vessel's RAO origin, its still waterline)",
            ))
        }
    };
    Ok(LoadHydro {
        shape,
        displaced_volume,
        added_mass_coefficient: coefficient(
            "added_mass_coefficient",
            h.added_mass_coefficient,
            defaults.added_mass_coefficient,
            &ADDED_MASS_COEFFICIENT,
        )?,
        horizontal_added_mass_coefficient: coefficient(
            "horizontal_added_mass_coefficient",
            h.horizontal_added_mass_coefficient,
            defaults.horizontal_added_mass_coefficient,
            &ADDED_MASS_COEFFICIENT,
        )?,
        drag_coefficient: coefficient(
            "drag_coefficient",
            h.drag_coefficient,
            defaults.drag_coefficient,
            &FORCE_COEFFICIENT,
        )?,
        horizontal_drag_coefficient: coefficient(
            "horizontal_drag_coefficient",
            h.horizontal_drag_coefficient,
            defaults.horizontal_drag_coefficient,
            &FORCE_COEFFICIENT,
        )?,
        slamming_coefficient: coefficient(
            "slamming_coefficient",
            h.slamming_coefficient,
            defaults.slamming_coefficient,
            &FORCE_COEFFICIENT,
        )?,
        density: coefficient(
            "water_density_kg_m3",
            h.water_density_kg_m3,
            LoadHydro::SEA_WATER_DENSITY,
            &WATER_DENSITY,
        )?,
        water_level,
        water_depth: h.water_depth_m.map(|d| ctx.in_range("load.hydro.water_depth_m", d, &LENGTH)).transpose()?,
    })
}

/// `vessel.deck_area_m`: a rectangle `[x_min, y_min, x_max, y_max]` in
/// {D}, each corner a coordinate, the minima below the maxima, holding a
/// resting point the load starts on.
fn convert_deck_area(a: [f64; 4], load: &Load, ctx: &Ctx<'_>) -> Res<[f64; 4]> {
    let key = "vessel.deck_area_m";
    for v in a {
        ctx.in_range(key, v, &COORDINATE)?;
    }
    if !(a[0] < a[2] && a[1] < a[3]) {
        return Err(ctx.err(
            key,
            format!("must be [x_min, y_min, x_max, y_max] with x_min < x_max and y_min < y_max, got {a:?}"),
        ));
    }
    let p = load.resting_point;
    let on_deck = !matches!(load.start, LoadStart::InAir { .. });
    if on_deck && !(a[0] <= p.x && p.x <= a[2] && a[1] <= p.y && p.y <= a[3]) {
        return Err(ctx.err(
            key,
            format!(
                "must hold the load's resting point ({}, {}) in {{D}}, where the load starts on the deck",
                crate::message::number(p.x),
                crate::message::number(p.y)
            ),
        ));
    }
    Ok(a)
}

/// `hoist.rope_nodes`: the lumped hoist rope's nodes, for a rope with mass
/// and a load that starts in the air.
fn convert_rope_nodes(n: Option<i64>, crane: &CraneDescription, load: &Load, ctx: &Ctx<'_>) -> Res<usize> {
    let key = "hoist.rope_nodes";
    let n = n.unwrap_or(0);
    let (lo, hi) = ROPE_NODES;
    if !(lo..=hi).contains(&n) {
        return Err(ctx.err(key, format!("must be a whole number from {lo} to {hi}, got {n}")));
    }
    if n > 0 && crane.hoist_rope.mass_per_length == 0.0 {
        return Err(ctx.err(
            key,
            format!(
                "needs the crane's hoist_rope.mass_per_length_kg_m (a massless rope has no nodes to lump; {n} asked)"
            ),
        ));
    }
    if n > 0 && !matches!(load.start, LoadStart::InAir { .. }) {
        return Err(ctx.err(
            key,
            "needs load.start = \"in_air\" (the lumped rope hangs taut from the tip at the start; a slack rope's \
             nodes would have nothing to hang on)",
        ));
    }
    Ok(n as usize)
}

/// `[hoist.compensation]` of a kinematic hoist.
fn convert_compensation(c: &RawCompensation, hoist: &HoistDrive, load: &Load, ctx: &Ctx<'_>) -> Res<HeaveCompensation> {
    if matches!(hoist, HoistDrive::Force) {
        return Err(ctx.err(
            "hoist.compensation",
            "needs hoist.drive = \"kinematic\" (the compensator moves the winch on top of the hook speed's profile; \
             the force-driven hoist follows its motor)",
        ));
    }
    let key = |k: &str| format!("hoist.compensation.{k}");
    let limit = |k: &str, v: Option<f64>, bound: &Bound| v.map(|v| ctx.in_range(&key(k), v, bound)).transpose();
    let mode = match c.mode {
        CompensationKind::BoomTip => {
            ctx.not_allowed(
                &key("crest_height_m"),
                &c.crest_height_m,
                "with mode = \"boom_tip\" (only with \"deck_following\", whose lift starts at a crest)",
            )?;
            CompensationMode::BoomTip
        }
        CompensationKind::DeckFollowing => {
            if !matches!(load.start, LoadStart::OnDeck { .. }) {
                return Err(ctx.err(
                    &key("mode"),
                    "\"deck_following\" needs load.start = \"on_deck\" (the hook follows the deck under a load \
                     resting on it until the lift)",
                ));
            }
            CompensationMode::DeckFollowing {
                crest_height: ctx.in_range(&key("crest_height_m"), c.crest_height_m.unwrap_or(0.0), &COORDINATE)?,
            }
        }
    };
    Ok(HeaveCompensation {
        mode,
        start: ctx.in_range(&key("start_s"), c.start_s.unwrap_or(0.0), &DRIVE_TIME)?,
        delay: ctx.in_range(&key("delay_s"), c.delay_s.unwrap_or(0.0), &SENSOR_DELAY)?,
        max_speed: limit("max_speed_m_s", c.max_speed_m_s, &COMPENSATION_SPEED)?,
        max_acceleration: limit("max_acceleration_m_s2", c.max_acceleration_m_s2, &COMPENSATION_ACCELERATION)?,
        max_power: limit("max_power_W", c.max_power_w, &COMPENSATION_POWER)?,
        bandwidth: ctx.in_range(
            &key("bandwidth_Hz"),
            c.bandwidth_hz.unwrap_or(HeaveCompensation::DEFAULT_BANDWIDTH),
            &COMPENSATION_BANDWIDTH,
        )?,
    })
}

fn convert_hoist(h: &RawHoist, ctx: &Ctx<'_>) -> Res<HoistDrive> {
    match h.drive {
        DriveKind::Force => {
            let why = "with drive = \"force\" (only with \"kinematic\"; the force-driven hoist follows [hoist_winch] of the crane file)";
            ctx.not_allowed("hoist.hook_speed_m_s", &h.hook_speed_m_s, why)?;
            ctx.not_allowed("hoist.ramp_s", &h.ramp_s, why)?;
            ctx.not_allowed("hoist.start_s", &h.start_s, why)?;
            ctx.not_allowed("hoist.stop_s", &h.stop_s, why)?;
            Ok(HoistDrive::Force)
        }
        DriveKind::Kinematic => {
            let speed = ctx.required(
                "hoist.hook_speed_m_s",
                h.hook_speed_m_s,
                "with drive = \"kinematic\" (the hook speed, m/s)",
            )?;
            let speed = Speed { key: "hook_speed_m_s", si: speed, file: speed, bound: &ROPE_SPEED };
            let p = profile(ctx, "hoist", speed, h.ramp_s, h.start_s, h.stop_s)?;
            Ok(HoistDrive::Kinematic(p))
        }
    }
}

/// The cruise speed of a drive: its key, its value converted to SI, the
/// value as written (checked against `bound`, in the file's unit).
struct Speed<'b> {
    key: &'static str,
    si: f64,
    file: f64,
    bound: &'b Bound,
}

/// A trapezoidal speed profile.
fn profile(
    ctx: &Ctx<'_>,
    prefix: &str,
    speed: Speed<'_>,
    ramp: Option<f64>,
    start: Option<f64>,
    stop: Option<f64>,
) -> Res<SpeedProfile> {
    ctx.in_range(&join(prefix, speed.key), speed.file, speed.bound)?;
    let ramp = ctx.in_range(&join(prefix, "ramp_s"), ramp.unwrap_or(0.0), &DRIVE_TIME)?;
    let start = ctx.in_range(&join(prefix, "start_s"), start.unwrap_or(0.0), &DRIVE_TIME)?;
    let stop = match stop {
        Some(s) => {
            let key = join(prefix, "stop_s");
            let s = ctx.in_range(&key, s, &DRIVE_TIME)?;
            if s < start + ramp {
                return Err(ctx.err(
                    &key,
                    format!(
                        "must be at least start_s + ramp_s = {start} s + {ramp} s = {} s (the drive must reach its \
                         speed before it slows down), got {s} s",
                        start + ramp
                    ),
                ));
            }
            Some(s)
        }
        None => None,
    };
    Ok(SpeedProfile { speed: speed.si, ramp, start, stop })
}

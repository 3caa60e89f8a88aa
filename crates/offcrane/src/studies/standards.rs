//! The design standards' dynamic factors beside the simulation: the
//! design deck velocity, the minimum hoisting speed, the relative velocity
//! and the dynamic coefficient ψ of EN 13852-1 and API Spec 2C for a
//! scenario's crane and load, with the vertical hook stiffness K that
//! offcrane computes from its own model (`docs/standards.md`).
//!
//! Every coefficient of the standards is in one table, [`COEFFICIENTS`],
//! with its document, edition, clause, source and how far it could be
//! confirmed ([`Confirmation`]). Only what could be traced to a source is
//! computed; the rest is `None` in the report with a note saying why.
//!
//! * [`en13852_deck_velocity`], [`en13852_min_hoisting_speed`],
//!   [`en13852_relative_velocity`]: EN 13852-1:2013, lifts from or to a
//!   supply vessel;
//! * [`api2c_min_hoisting_speed`]: API Spec 2C, 7th edition, §5.4.5.2
//!   (its formula is in ft and ft/s; converted here exactly, 1 ft = 0.3048 m);
//! * [`dynamic_coefficient`]: ψ = 1 + V_R·√(K/(g·W)), W = m·g the load's
//!   weight in N, i.e. ψ = 1 + V_R·√(K/m)/g, the snatch load
//!   F = m g + V_R √(K m) over m g;
//! * [`hook_stiffness`]: K = 1/(K⁻¹)_zz of the model linearised at the
//!   static equilibrium with the load hanging (static condensation onto the
//!   load's vertical coordinate);
//! * [`simulated_dynamic_factor`]: a run's peak hook load over m·g;
//! * [`report`]: all of it for one scenario and one significant wave height.
//!
//! A crane on a fixed platform has the boom tip velocity V_C = 0; on a
//! floating installation moved by the sea through `[base.raos]`, V_C is
//! computed from those RAOs ([`floating_tip_velocity`]). A base moved by
//! its own series is refused with [`StandardsError::MovingBase`].

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::description::{HoistDrive, Scenario};
use crate::modes::{ModalAnalysis, ModalError};
use crate::results::{Quantity, Summary};

/// How far a coefficient of [`COEFFICIENTS`] could be checked.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Confirmation {
    /// Exact by definition (a unit conversion).
    Definition,
    /// Seen in a secondary source that cites the clause (a published
    /// calculation, a manufacturer's manual); the standard's own text was
    /// not available.
    SecondarySource,
    /// Not found in any source available to us: taken from the project
    /// brief and kept so that the result can be reproduced, to be checked
    /// against the standard.
    Unconfirmed,
}

/// One coefficient of a design standard's formula.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coefficient {
    /// Key, `standard.name`.
    pub key: &'static str,
    /// Document and edition.
    pub document: &'static str,
    /// Clause, table or equation of the document.
    pub clause: &'static str,
    /// The formula it enters, with its symbol.
    pub formula: &'static str,
    /// Value, in `unit`.
    pub value: f64,
    /// Unit of `value` ("–" for a pure number).
    pub unit: &'static str,
    /// Where the value was found.
    pub source: &'static str,
    /// How far the value could be confirmed.
    pub confirmation: Confirmation,
}

/// Indices into [`COEFFICIENTS`] (the unit test checks that each index
/// holds the key its name says).
mod ix {
    pub const EN_VD_A: usize = 0;
    pub const EN_VD_B: usize = 1;
    pub const EN_VC_FIXED: usize = 2;
    pub const EN_KH_SINGLE: usize = 3;
    pub const EN_KH_MULTI: usize = 4;
    pub const EN_VR_HOIST: usize = 5;
    pub const EN_PSI_STATIC: usize = 6;
    pub const API_SMALL_A: usize = 7;
    pub const API_SMALL_B: usize = 8;
    pub const API_BOUNDARY: usize = 9;
    pub const API_LARGE_A: usize = 10;
    pub const API_LARGE_B: usize = 11;
    pub const FOOT: usize = 12;
    pub const TIP_SIGNIFICANT: usize = 13;
}

const EN: &str = "EN 13852-1:2013 (Cranes – Offshore cranes – Part 1: General-purpose offshore cranes)";
const API: &str = "API Specification 2C, 7th edition, March 2012 (Offshore Pedestal-mounted Cranes)";
const CKUNTE: &str = "C. Kunte, \"Offshore crane\" (ckunte.net/2016/crane, Feb 2016) and its script \
                      crane.py (gist.github.com/ckunte/4ba581c85bcfd50976ef), which cite the clause";

/// Every coefficient of the standards' formulas, with its source. The
/// formulas below read their numbers from here and nowhere else.
pub const COEFFICIENTS: [Coefficient; 14] = [
    Coefficient {
        key: "en13852_1.deck_velocity_numerator",
        document: EN,
        clause: "Annex B, Table B.2, supply vessel",
        formula: "V_D = a·Hs/(Hs + b): a",
        value: 6.0,
        unit: "m/s",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "en13852_1.deck_velocity_denominator",
        document: EN,
        clause: "Annex B, Table B.2, supply vessel",
        formula: "V_D = a·Hs/(Hs + b): b",
        value: 8.0,
        unit: "m",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "en13852_1.tip_velocity_fixed",
        document: EN,
        clause: "Annex B, Table B.3, crane on a fixed installation",
        formula: "V_C",
        value: 0.0,
        unit: "m/s",
        source: "crane.py (above) lists Table B.3 as V_C = [0, 0.25·Hs, 0.5·Hs]; that the 0 is the fixed \
                 installation is our reading (a fixed platform does not move)",
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "en13852_1.hoisting_factor_single_fall",
        document: EN,
        clause: "Annex B, Table B.4 (velocity factor K_H)",
        formula: "V_H,min = K_H·√(V_D² + V_C²): K_H, single-fall reeving",
        value: 0.5,
        unit: "–",
        source: "value from the project brief; the table's existence and that multi-fall reeving lowers K_H \
                 are in the sources above, the values were not",
        confirmation: Confirmation::Unconfirmed,
    },
    Coefficient {
        key: "en13852_1.hoisting_factor_multi_fall",
        document: EN,
        clause: "Annex B, Table B.4 (velocity factor K_H)",
        formula: "V_H,min = K_H·√(V_D² + V_C²): K_H, multi-fall reeving",
        value: 0.28,
        unit: "–",
        source: "value from the project brief; not seen in a source",
        confirmation: Confirmation::Unconfirmed,
    },
    Coefficient {
        key: "en13852_1.relative_velocity_hoisting_factor",
        document: EN,
        clause: "Annex B (relative velocity)",
        formula: "V_R = f·V_H + √(V_D² + V_C²): f",
        value: 0.5,
        unit: "–",
        source: "Reflex Marine, FROG-XT6-P user manual UM-0203 rev 1.1, technical note citing BS EN \
                 13852-1:2013 (relative velocity = 0.5·hook velocity + √(deck velocity² + boom tip \
                 velocity²)); nodynamics.com, \"Crane load chart\" (v_r = ½v_L + √(v_c² + v_d²)). The \
                 project brief had f = 1",
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "en13852_1.dynamic_coefficient_static_part",
        document: EN,
        clause: "Annex B (dynamic coefficient)",
        formula: "ψ = s + V_R·√(K/(g·W)): s",
        value: 1.0,
        unit: "–",
        source: "nodynamics.com, \"Crane load chart\" (ψ = 1 + (v_r/g)·√(k/m)); the same form follows from the \
                 snatch load F = m g + v √(k m) (docs/standards.md)",
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "api_2c.hoisting_speed_small_waves_constant",
        document: API,
        clause: "§5.4.5.2, Hs ≤ 6 ft",
        formula: "V_hmin = a + b·Hs: a",
        value: 0.033,
        unit: "ft/s",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "api_2c.hoisting_speed_small_waves_slope",
        document: API,
        clause: "§5.4.5.2, Hs ≤ 6 ft",
        formula: "V_hmin = a + b·Hs: b",
        value: 0.098,
        unit: "1/s",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "api_2c.hoisting_speed_boundary",
        document: API,
        clause: "§5.4.5.2",
        formula: "first branch for Hs ≤ this",
        value: 6.0,
        unit: "ft",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "api_2c.hoisting_speed_large_waves_slope",
        document: API,
        clause: "§5.4.5.2, Hs > 6 ft",
        formula: "V_hmin = c·(Hs + d): c",
        value: 0.067,
        unit: "1/s",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "api_2c.hoisting_speed_large_waves_offset",
        document: API,
        clause: "§5.4.5.2, Hs > 6 ft",
        formula: "V_hmin = c·(Hs + d): d",
        value: 3.3,
        unit: "ft",
        source: CKUNTE,
        confirmation: Confirmation::SecondarySource,
    },
    Coefficient {
        key: "unit.foot",
        document: "International yard and pound agreement (1959)",
        clause: "1 yd = 0.9144 m",
        formula: "1 ft",
        value: 0.3048,
        unit: "m",
        source: "definition",
        confirmation: Confirmation::Definition,
    },
    Coefficient {
        key: "offcrane.tip_velocity_significant_multiple",
        document: "offcrane (docs/standards.md)",
        clause: "V_C of a crane on a floating installation moved by its RAOs",
        formula: "V_C = n·σ(ż_tip): n",
        value: 2.0,
        unit: "",
        source: "offcrane's own reading: the significant amplitude 2σ of a narrow-band Gaussian process, as a \
                 significant deck velocity is read; EN 13852-1's own V_C for floating installations (Table B.3) \
                 could not be confirmed",
        confirmation: Confirmation::Unconfirmed,
    },
];

const fn c(i: usize) -> f64 {
    COEFFICIENTS[i].value
}

/// The coefficient with key `key`, if any.
pub fn coefficient(key: &str) -> Option<&'static Coefficient> {
    COEFFICIENTS.iter().find(|c| c.key == key)
}

/// Why the standards' factors cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StandardsError {
    /// The significant wave height is not a number of metres in range.
    #[error("the significant wave height must be a number of metres from 0 to {max} m, got {0}", max = MAX_HS)]
    WaveHeight(f64),
    /// The crane base moves by its own series: only fixed platforms and
    /// bases floating on the sea state are handled.
    #[error(
        "the crane base {{A}} moves by its own series ([base] has motion): the boom tip velocity V_C is \
         computed for a crane on a fixed platform (V_C = 0) or on a base moved by the sea through [base.raos]"
    )]
    MovingBase,
    /// The floating base's RAOs do not cover the sea state's components.
    #[error("the floating base's RAOs: {0}")]
    Raos(String),
    /// The hanging equilibrium or its linearisation failed.
    #[error("hook stiffness (shock absorber {which}): {error}")]
    Modal {
        /// "working" or "locked".
        which: &'static str,
        /// What failed.
        error: ModalError,
    },
    /// The stiffness matrix cannot be inverted.
    #[error("hook stiffness (shock absorber {0}): the stiffness matrix is singular or the hook is not held")]
    Singular(&'static str),
}

/// Largest significant wave height accepted, m. The standards' tables are
/// meant for lifts in a few metres of sea; 30 m is beyond any sea state.
pub const MAX_HS: f64 = 30.0;

/// `hs` if it is a significant wave height, m (finite, 0 … [`MAX_HS`]).
pub fn check_wave_height(hs: f64) -> Result<f64, StandardsError> {
    if hs.is_finite() && (0.0..=MAX_HS).contains(&hs) {
        Ok(hs)
    } else {
        Err(StandardsError::WaveHeight(hs))
    }
}

/// EN 13852-1 design deck velocity of a supply vessel, m/s, for a
/// significant wave height `hs` in m: V_D = 6·Hs/(Hs + 8) (Table B.2).
pub fn en13852_deck_velocity(hs: f64) -> f64 {
    c(ix::EN_VD_A) * hs / (hs + c(ix::EN_VD_B))
}

/// EN 13852-1 velocity factor K_H of the reeving (–): single fall or multi-fall.
pub fn en13852_hoisting_factor(falls: u32) -> f64 {
    if falls <= 1 {
        c(ix::EN_KH_SINGLE)
    } else {
        c(ix::EN_KH_MULTI)
    }
}

/// EN 13852-1 minimum hoisting speed, m/s: V_H,min = K_H·√(V_D² + V_C²),
/// with the deck velocity `vd` and the boom tip velocity `vc` in m/s.
pub fn en13852_min_hoisting_speed(falls: u32, vd: f64, vc: f64) -> f64 {
    en13852_hoisting_factor(falls) * vd.hypot(vc)
}

/// EN 13852-1 relative velocity of hook and deck, m/s:
/// V_R = 0.5·V_H + √(V_D² + V_C²), with the crane's steady hoisting speed
/// `vh`, the deck velocity `vd` and the boom tip velocity `vc`, all m/s.
pub fn en13852_relative_velocity(vh: f64, vd: f64, vc: f64) -> f64 {
    c(ix::EN_VR_HOIST) * vh + vd.hypot(vc)
}

/// API Spec 2C (7th ed., §5.4.5.2) minimum steady hoisting speed, m/s, for a
/// significant wave height `hs` in m. The specification gives it in ft/s
/// for Hs in ft: 0.033 + 0.098·Hs for Hs ≤ 6 ft, 0.067·(Hs + 3.3) above.
pub fn api2c_min_hoisting_speed(hs: f64) -> f64 {
    let foot = c(ix::FOOT);
    let h = hs / foot;
    let v = if h <= c(ix::API_BOUNDARY) {
        c(ix::API_SMALL_A) + c(ix::API_SMALL_B) * h
    } else {
        c(ix::API_LARGE_A) * (h + c(ix::API_LARGE_B))
    };
    v * foot
}

/// The dynamic coefficient ψ = 1 + V_R·√(K/(g·W)) (–) of a load of mass
/// `mass` (kg; W = m·g its weight, N) on a hook of vertical stiffness
/// `stiffness` (N/m), hit at the relative velocity `vr` (m/s), with gravity
/// `g` (m/s²): ψ = 1 + V_R·√(K/m)/g.
pub fn dynamic_coefficient(vr: f64, stiffness: f64, mass: f64, g: f64) -> f64 {
    let weight = mass * g;
    c(ix::EN_PSI_STATIC) + vr * (stiffness / (g * weight)).sqrt()
}

/// The two tables of a standards' report's keys from one list: each key
/// as the report has it ([`REPORT_KEYS`]) and as `summary.json` holds it,
/// under `standards.` ([`SUMMARY_STANDARDS_KEYS`]).
macro_rules! report_keys {
    ($($name:literal, $unit:literal, $description:literal;)*) => {
        /// Every key of a [`StandardsReport`] as `offcrane standards --json`
        /// writes it (and `statistics.json` holds it under `standards`), in
        /// its order, with its unit and what it holds.
        pub const REPORT_KEYS: &[Quantity] =
            &[$(Quantity { name: $name, unit: $unit, description: $description }),*];
        /// [`REPORT_KEYS`] as `summary.json` holds them, under `standards.`.
        pub const SUMMARY_STANDARDS_KEYS: &[Quantity] =
            &[$(Quantity { name: concat!("standards.", $name), unit: $unit, description: $description }),*];
    };
}

report_keys! {
    "case", "", "the load case's name";
    "crane", "", "the crane's name";
    "hs_m", "m", "significant wave height Hs of the report";
    "load_mass_kg", "kg", "load mass m (hook block included)";
    "load_weight_N", "N", "its weight W = m·g";
    "falls", "", "falls of the hoist rope between tip and hook";
    "hoisting_speed_m_s", "m/s", "the case's steady hoisting speed V_H";
    "hoisting_speed_from", "", "how V_H was found";
    "case_shock_absorber", "", "whether the case itself uses the shock absorber";
    "hook_stiffness_N_m", "N/m", "vertical hook stiffness K, shock absorber working";
    "hook_stiffness_no_shock_absorber_N_m", "N/m", "vertical hook stiffness K, shock absorber locked";
    "below_tip_m", "m", "hook distance below the boom tip where K was computed";
    "bounce_frequency_hz", "Hz", "bounce mode frequency, shock absorber working";
    "bounce_frequency_no_shock_absorber_hz", "Hz", "bounce mode frequency, shock absorber locked";
    "en13852_1.document", "", "EN 13852-1: document and edition";
    "en13852_1.deck_velocity_m_s", "m/s", "EN 13852-1: design deck velocity V_D";
    "en13852_1.crane_tip_velocity_m_s", "m/s", "EN 13852-1: boom tip vertical velocity V_C";
    "en13852_1.min_hoisting_speed_m_s", "m/s", "EN 13852-1: minimum steady hoisting speed";
    "en13852_1.relative_velocity_m_s", "m/s", "EN 13852-1: relative velocity V_R of hook and deck at the case's steady hoisting speed";
    "en13852_1.dynamic_coefficient", "", "EN 13852-1: dynamic coefficient ψ, shock absorber working";
    "en13852_1.dynamic_coefficient_no_shock_absorber", "", "EN 13852-1: dynamic coefficient ψ, shock absorber locked";
    "en13852_1.notes", "", "EN 13852-1: what was and was not computed, and why";
    "api_2c.document", "", "API Spec 2C: document and edition";
    "api_2c.deck_velocity_m_s", "m/s", "API Spec 2C: design deck velocity V_D";
    "api_2c.crane_tip_velocity_m_s", "m/s", "API Spec 2C: boom tip vertical velocity V_C";
    "api_2c.min_hoisting_speed_m_s", "m/s", "API Spec 2C: minimum steady hoisting speed";
    "api_2c.relative_velocity_m_s", "m/s", "API Spec 2C: relative velocity V_R of hook and deck at the case's steady hoisting speed";
    "api_2c.dynamic_coefficient", "", "API Spec 2C: dynamic coefficient ψ, shock absorber working";
    "api_2c.dynamic_coefficient_no_shock_absorber", "", "API Spec 2C: dynamic coefficient ψ, shock absorber locked";
    "api_2c.notes", "", "API Spec 2C: what was and was not computed, and why";
    "simulated_dynamic_factor", "", "the simulated dynamic factor (peak hook load over m·g) of the case, if it was run";
    "warnings", "", "findings for the user (e.g. a hoisting speed below a minimum)";
}

/// A run's report as `summary.json` holds it: the run's [`Summary`] and,
/// for a case in a sea state, the standards' factors for the case beside
/// it under the key `standards` (left out when there are none). The
/// summary knows nothing of the standards; this puts the two side by side.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct RunReport<'a> {
    /// The run's summary, its keys at the top level.
    #[serde(flatten)]
    pub summary: &'a Summary,
    /// The standards' factors for the case.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub standards: Option<&'a StandardsReport>,
}

impl RunReport<'_> {
    /// Every key `summary.json` can hold, in its order: the summary's
    /// ([`crate::results::SUMMARY_KEYS`]) and the standards' report's
    /// ([`SUMMARY_STANDARDS_KEYS`]) under `standards.`, with their units and
    /// descriptions.
    pub fn keys() -> impl Iterator<Item = &'static Quantity> {
        crate::results::SUMMARY_KEYS.iter().chain(SUMMARY_STANDARDS_KEYS)
    }

    /// The report as pretty JSON, with a final newline (without standards,
    /// the bytes of [`crate::results::summary_json`]).
    pub fn json(&self) -> std::io::Result<String> {
        let text = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        Ok(text + "\n")
    }

    /// Writes the report to `path`, whole ([`crate::output`]: a temporary
    /// file, then a rename).
    pub fn write(&self, path: &std::path::Path) -> Result<(), crate::output::OutputError> {
        crate::output::write_with(path, |w| w.write_all(self.json()?.as_bytes()))
    }
}

/// The simulated dynamic factor of a run: its peak hook load over the
/// static one, `summary.hook_load_max_N / (mass·g)` (–), for a load of
/// `mass` kg under gravity `g` m/s².
pub fn simulated_dynamic_factor(summary: &Summary, mass: f64, g: f64) -> f64 {
    summary.hook_load_max_N / (mass * g)
}

/// The steady hoisting speed of the case's hoist, m/s, and how it was found.
///
/// A kinematic hoist: its cruise hook speed. A force-driven hoist: the
/// speed at which the motor torque M(ω) balances the static line pull of
/// the hanging load, S·r with S = m g / falls (rope tension uniform,
/// falls vertical): ω = ω₀ − (ω₀ − ω₁)·S r / M₀ on the falling part of the
/// characteristic, hook speed ω r / falls; 0 if S r exceeds the stall
/// torque M₀ (the motor cannot hold the load).
pub fn steady_hoisting_speed(scenario: &Scenario) -> (f64, String) {
    let crane = &scenario.crane;
    let falls = f64::from(crane.hoist_rope.falls.max(1));
    match scenario.case.hoist {
        HoistDrive::Kinematic(p) => (p.speed, "kinematic hoist, cruise hook speed".to_string()),
        HoistDrive::Force => {
            let w = &crane.hoist_winch;
            let r = crane.hoist_rope.drum_radius;
            let torque = scenario.case.load.mass * crane.gravity / falls * r;
            if torque > w.stall_torque {
                (
                    0.0,
                    format!(
                        "force-driven hoist: the static line pull needs {torque:.0} N·m, more than the stall torque"
                    ),
                )
            } else {
                let omega = w.no_load_speed - (w.no_load_speed - w.rated_speed) * torque / w.stall_torque;
                (omega * r / falls, format!("force-driven hoist, steady speed where M(ω) = S·r ({omega:.3} rad/s)"))
            }
        }
    }
}

/// The vertical stiffness of the hook, as the model has it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)] // units in field names
pub struct HookStiffness {
    /// K = 1/(K⁻¹)_zz, N/m: the vertical force on the hook per metre of
    /// vertical hook displacement, everything else free to find its
    /// equilibrium.
    pub stiffness_N_m: f64,
    /// Hook distance below the boom tip at the linearisation, m.
    pub below_tip_m: f64,
    /// Frequency of the load's bounce mode (the mode with the largest share
    /// of its kinetic energy in the load's vertical motion), Hz.
    pub bounce_frequency_hz: f64,
    /// That share, 0 … 1.
    pub bounce_vertical_share: f64,
    /// The hook's position at the hanging equilibrium in {0}, m.
    pub hook_position_m: [f64; 3],
}

/// The vertical hook stiffness of `scenario`'s crane with its own shock
/// absorber setting and structure, at the static equilibrium with the load
/// hanging where it just lifts off the deck
/// ([`ModalAnalysis::at_equilibrium`] with `None`): the model's
/// linearisation M δq̈ + C δq̇ + K δq = 0 (K with the geometric stiffness of
/// gravity and the ropes) condensed statically onto the load's vertical
/// coordinate, K_hook = 1/(K⁻¹)_zz.
pub fn hook_stiffness(scenario: &Scenario) -> Result<HookStiffness, StandardsError> {
    let which = if scenario.case.shock_absorber { "working" } else { "locked" };
    let modal = |error| StandardsError::Modal { which, error };
    let analysis = ModalAnalysis::at_equilibrium(scenario, None).map_err(modal)?;
    let mut model = analysis.model.clone();
    let lin = model.linearize(&analysis.y);
    let z = model.layout().load + 2;
    let slot = lin.coordinates.iter().position(|&i| i == z).ok_or(StandardsError::Singular(which))?;
    let k: DMatrix<f64> = (&lin.k + lin.k.transpose()) * 0.5;
    let mut unit = DVector::zeros(k.nrows());
    unit[slot] = 1.0;
    let compliance = k.lu().solve(&unit).map(|x| x[slot]).ok_or(StandardsError::Singular(which))?;
    if !(compliance.is_finite() && compliance > 0.0) {
        return Err(StandardsError::Singular(which));
    }
    let m_load = scenario.case.load.mass;
    let bounce = analysis
        .modes
        .iter()
        .map(|md| (md, m_load * md.shape[slot].powi(2)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .ok_or(StandardsError::Singular(which))?;
    let l = model.layout().load;
    Ok(HookStiffness {
        stiffness_N_m: 1.0 / compliance,
        below_tip_m: analysis.below_tip,
        bounce_frequency_hz: bounce.0.frequency_hz,
        bounce_vertical_share: bounce.1,
        hook_position_m: [analysis.y[l], analysis.y[l + 1], analysis.y[l + 2]],
    })
}

/// One standard's numbers; `None` where the standard does not define the
/// quantity or its formula could not be confirmed (see `notes`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StandardFactors {
    /// Document and edition.
    pub document: String,
    /// Design deck velocity V_D, m/s.
    pub deck_velocity_m_s: Option<f64>,
    /// Boom tip vertical velocity V_C, m/s.
    pub crane_tip_velocity_m_s: Option<f64>,
    /// Minimum steady hoisting speed, m/s.
    pub min_hoisting_speed_m_s: Option<f64>,
    /// Relative velocity V_R of hook and deck, m/s, at the case's steady
    /// hoisting speed.
    pub relative_velocity_m_s: Option<f64>,
    /// Dynamic coefficient ψ (–), shock absorber working.
    pub dynamic_coefficient: Option<f64>,
    /// Dynamic coefficient ψ (–), shock absorber locked.
    pub dynamic_coefficient_no_shock_absorber: Option<f64>,
    /// What was and was not computed, and why.
    pub notes: Vec<String>,
}

/// The standards' factors for one scenario and one sea state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[allow(non_snake_case)] // units in field names
pub struct StandardsReport {
    /// Load case name.
    pub case: String,
    /// Crane name.
    pub crane: String,
    /// Significant wave height Hs, m.
    pub hs_m: f64,
    /// Load mass m (hook block included), kg.
    pub load_mass_kg: f64,
    /// Its weight W = m·g, N.
    pub load_weight_N: f64,
    /// Falls of the hoist rope between tip and hook.
    pub falls: u32,
    /// The case's steady hoisting speed V_H, m/s.
    pub hoisting_speed_m_s: f64,
    /// How V_H was found.
    pub hoisting_speed_from: String,
    /// Whether the case itself uses the shock absorber.
    pub case_shock_absorber: bool,
    /// Vertical hook stiffness, shock absorber working, N/m.
    pub hook_stiffness_N_m: f64,
    /// Vertical hook stiffness, shock absorber locked, N/m.
    pub hook_stiffness_no_shock_absorber_N_m: f64,
    /// Hook distance below the boom tip where K was computed, m.
    pub below_tip_m: f64,
    /// Bounce mode frequency, shock absorber working, Hz.
    pub bounce_frequency_hz: f64,
    /// Bounce mode frequency, shock absorber locked, Hz.
    pub bounce_frequency_no_shock_absorber_hz: f64,
    /// EN 13852-1.
    pub en13852_1: StandardFactors,
    /// API Spec 2C.
    pub api_2c: StandardFactors,
    /// The simulated dynamic factor (peak hook load / m g) of the case, if
    /// the caller ran it ([`simulated_dynamic_factor`]).
    pub simulated_dynamic_factor: Option<f64>,
    /// Findings for the user (e.g. a hoisting speed below a minimum).
    pub warnings: Vec<String>,
}

/// The boom tip's vertical velocity V_C, m/s, of a crane whose base floats
/// (`[base.raos]`), for significant wave height `hs` (m): the case's sea
/// state scaled to `hs` (amplitudes × hs/Hs), each component through the
/// base's RAOs at its own frequency and heading, and the tip at `tip` (m,
/// in {0}, at rest) moved vertically by the linearised rigid motion of the
/// base, ż = ḣeave + ṙoll·r_y − ṗitch·r_x with r = tip − RAO origin. With
/// σ² = Σₖ (ωₖ·aₖ·|H_z,k|)²/2, V_C = n·σ
/// (`offcrane.tip_velocity_significant_multiple`). `None` without a
/// floating base.
pub fn floating_tip_velocity(
    scenario: &Scenario,
    hs: f64,
    tip: &nalgebra::Vector3<f64>,
) -> Result<Option<f64>, StandardsError> {
    let Some(sea) = scenario.case.sea.as_ref() else { return Ok(None) };
    let Some(raos) = sea.base.as_ref() else { return Ok(None) };
    let g = scenario.crane.gravity;
    let waves = sea.state.waves(g);
    let headings = sea.state.directions();
    let origin = scenario.case.base.rest_position + raos.origin;
    let components = crate::excitation::through_raos(&raos.table, &waves, &headings, &origin, g)
        .map_err(|e| StandardsError::Raos(e.to_string()))?;
    let r = tip - origin;
    let scale = hs / sea.state.hs;
    let variance: f64 = components
        .iter()
        .map(|(w, h)| {
            let c = |k: usize| nalgebra::Complex::from_polar(h[k].amplitude, h[k].phase);
            let hz = c(2) + c(3) * r.y - c(4) * r.x;
            let v = w.omega * w.amplitude * scale * hz.norm();
            v * v / 2.0
        })
        .sum();
    Ok(Some(c(ix::TIP_SIGNIFICANT) * variance.sqrt()))
}

/// The standards' factors for `scenario` at the significant wave height
/// `hs` (m), the hook stiffness from the model with the shock absorber
/// working and locked. The crane base must be fixed or float on the sea
/// (`[base.raos]`).
pub fn report(scenario: &Scenario, hs: f64) -> Result<StandardsReport, StandardsError> {
    let hs = check_wave_height(hs)?;
    let base = &scenario.case.base;
    if base.series.iter().any(|s| !s.is_empty()) || base.velocity.norm() != 0.0 {
        return Err(StandardsError::MovingBase);
    }
    let mut with = scenario.clone();
    with.case.shock_absorber = true;
    let mut without = scenario.clone();
    without.case.shock_absorber = false;
    let k_with = hook_stiffness(&with)?;
    let k_without = hook_stiffness(&without)?;

    let crane = &scenario.crane;
    let (m, g) = (scenario.case.load.mass, crane.gravity);
    let falls = crane.hoist_rope.falls;
    let (vh, vh_from) = steady_hoisting_speed(scenario);
    let mut warnings = Vec::new();

    let vd = en13852_deck_velocity(hs);
    let tip = nalgebra::Vector3::from(k_with.hook_position_m) + nalgebra::Vector3::z() * k_with.below_tip_m;
    let floating = floating_tip_velocity(scenario, hs, &tip)?;
    let (vc, vc_note) = match floating {
        None => (
            c(ix::EN_VC_FIXED),
            "V_D for a lift from/to a supply vessel (Table B.2); V_C = 0, crane on a fixed platform (Table B.3)"
                .to_string(),
        ),
        Some(v) => (
            v,
            format!(
                "V_D for a lift from/to a supply vessel (Table B.2); V_C = {v:.3} m/s = {}σ of the boom tip's \
                 vertical velocity from the floating base's RAOs in the case's sea scaled to Hs (offcrane's \
                 reading; Table B.3's V_C for floating installations unconfirmed)",
                c(ix::TIP_SIGNIFICANT)
            ),
        ),
    };
    let en_min = en13852_min_hoisting_speed(falls, vd, vc);
    let vr = en13852_relative_velocity(vh.max(0.0), vd, vc);
    let reeving = if falls <= 1 { "single-fall" } else { "multi-fall" };
    let en = StandardFactors {
        document: EN.to_string(),
        deck_velocity_m_s: Some(vd),
        crane_tip_velocity_m_s: Some(vc),
        min_hoisting_speed_m_s: Some(en_min),
        relative_velocity_m_s: Some(vr),
        dynamic_coefficient: Some(dynamic_coefficient(vr, k_with.stiffness_N_m, m, g)),
        dynamic_coefficient_no_shock_absorber: Some(dynamic_coefficient(vr, k_without.stiffness_N_m, m, g)),
        notes: vec![
            vc_note,
            format!("K_H = {} ({reeving} reeving, {falls} falls; value unconfirmed)", en13852_hoisting_factor(falls)),
            "V_R = 0.5·V_H + √(V_D² + V_C²) with V_H the case's steady hoisting speed (secondary sources)".to_string(),
            "limits on ψ not applied: none could be confirmed".to_string(),
        ],
    };
    let api_min = api2c_min_hoisting_speed(hs);
    let api = StandardFactors {
        document: API.to_string(),
        deck_velocity_m_s: None,
        crane_tip_velocity_m_s: None,
        min_hoisting_speed_m_s: Some(api_min),
        relative_velocity_m_s: None,
        dynamic_coefficient: None,
        dynamic_coefficient_no_shock_absorber: None,
        notes: vec![
            "V_hmin of §5.4.5.2, converted from ft and ft/s".to_string(),
            "deck velocity V_d, relative velocity V_r and vertical coefficient C_v not computed: their \
             formulas could not be confirmed from the sources available"
                .to_string(),
        ],
    };
    for (name, min) in [("EN 13852-1", en_min), ("API 2C", api_min)] {
        if vh < min {
            warnings.push(format!(
                "the case's hoisting speed {vh:.3} m/s is below the minimum of {name} for Hs = {hs} m, {min:.3} m/s"
            ));
        }
    }
    Ok(StandardsReport {
        case: scenario.case.name.clone(),
        crane: crane.name.clone(),
        hs_m: hs,
        load_mass_kg: m,
        load_weight_N: m * g,
        falls,
        hoisting_speed_m_s: vh,
        hoisting_speed_from: vh_from,
        case_shock_absorber: scenario.case.shock_absorber,
        hook_stiffness_N_m: k_with.stiffness_N_m,
        hook_stiffness_no_shock_absorber_N_m: k_without.stiffness_N_m,
        below_tip_m: k_with.below_tip_m,
        bounce_frequency_hz: k_with.bounce_frequency_hz,
        bounce_frequency_no_shock_absorber_hz: k_without.bounce_frequency_hz,
        en13852_1: en,
        api_2c: api,
        simulated_dynamic_factor: None,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_index_holds_its_coefficient() {
        let expect = [
            (ix::EN_VD_A, "en13852_1.deck_velocity_numerator"),
            (ix::EN_VD_B, "en13852_1.deck_velocity_denominator"),
            (ix::EN_VC_FIXED, "en13852_1.tip_velocity_fixed"),
            (ix::EN_KH_SINGLE, "en13852_1.hoisting_factor_single_fall"),
            (ix::EN_KH_MULTI, "en13852_1.hoisting_factor_multi_fall"),
            (ix::EN_VR_HOIST, "en13852_1.relative_velocity_hoisting_factor"),
            (ix::EN_PSI_STATIC, "en13852_1.dynamic_coefficient_static_part"),
            (ix::API_SMALL_A, "api_2c.hoisting_speed_small_waves_constant"),
            (ix::API_SMALL_B, "api_2c.hoisting_speed_small_waves_slope"),
            (ix::API_BOUNDARY, "api_2c.hoisting_speed_boundary"),
            (ix::API_LARGE_A, "api_2c.hoisting_speed_large_waves_slope"),
            (ix::API_LARGE_B, "api_2c.hoisting_speed_large_waves_offset"),
            (ix::FOOT, "unit.foot"),
            (ix::TIP_SIGNIFICANT, "offcrane.tip_velocity_significant_multiple"),
        ];
        assert_eq!(expect.len(), COEFFICIENTS.len());
        for (i, key) in expect {
            assert_eq!(COEFFICIENTS[i].key, key);
            assert_eq!(coefficient(key).map(|c| c.value), Some(COEFFICIENTS[i].value));
        }
        // Keys are unique and every row names its source.
        for (i, a) in COEFFICIENTS.iter().enumerate() {
            assert!(!a.source.is_empty() && !a.clause.is_empty() && !a.document.is_empty());
            assert!(COEFFICIENTS[i + 1..].iter().all(|b| b.key != a.key), "{}", a.key);
        }
    }

    #[test]
    fn wave_heights_out_of_range_are_refused() {
        for bad in [f64::NAN, f64::INFINITY, -0.1, MAX_HS + 1.0] {
            assert!(check_wave_height(bad).is_err(), "{bad}");
        }
        assert_eq!(check_wave_height(0.0), Ok(0.0));
        assert!(StandardsError::WaveHeight(-1.0).to_string().contains("got -1"));
    }

    #[test]
    fn reeving_factor_by_falls() {
        assert_eq!(en13852_hoisting_factor(1), 0.5);
        assert_eq!(en13852_hoisting_factor(2), 0.28);
        assert_eq!(en13852_hoisting_factor(4), 0.28);
    }
}

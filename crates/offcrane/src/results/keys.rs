//! What each result key is: a [`Quantity`] (its name, its SI unit and what
//! it holds), and the table of every key of a run's summary
//! ([`SUMMARY_KEYS`]). The other tables of result keys are of the same
//! type: the standards' report (`crate::studies::standards::REPORT_KEYS`),
//! a lift attempt's own keys, its peaks and its statistics
//! (`crate::studies::lifts::{ATTEMPT_KEYS, PEAKS, STATISTICS_KEYS}`), and
//! the sweep's columns take their units and descriptions from these
//! (`crate::studies::sweep::table::RESULT_COLUMNS`). How a front end shows
//! a key's value is [`Quantity::shown`], from its unit alone: no code reads
//! a unit off a key's name. A test holds each unit equal to the one the
//! name ends in ([`Quantity::named_by_unit`]), another each table equal to
//! the keys the serialised results have, and the docs' tables equal to
//! these ([`Quantity::markdown_row`]).

use super::Shown;

/// A result key: its name (as in the file that holds it; a dotted path
/// for a nested key, `list[].field` for a field of a list's items), its SI
/// unit and what it holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quantity {
    /// The key, e.g. `hook_load_max_N` or `slew_bearing.Fx_N.max`.
    pub name: &'static str,
    /// Its unit, SI (`N`, `N·m`, `N/m`, `m`, `m/s`, `s`, `kg`, `Hz`, `deg`,
    /// `rad/s`; empty for a name, a flag, a count or a ratio).
    pub unit: &'static str,
    /// What it holds.
    pub description: &'static str,
}

/// The unit suffixes of the keys' names, the longer before those they end
/// in, each with the units it stands for (`_N_m` is N·m for a moment and
/// N/m for a stiffness).
const SUFFIXES: [(&str, &[&str]); 9] = [
    ("_rad_s", &["rad/s"]),
    ("_N_m", &["N·m", "N/m"]),
    ("_m_s", &["m/s"]),
    ("_deg", &["deg"]),
    ("_kg", &["kg"]),
    ("_hz", &["Hz"]),
    ("_N", &["N"]),
    ("_m", &["m"]),
    ("_s", &["s"]),
];

impl Quantity {
    /// How a front end shows the value: [`Shown::for_unit`] of the unit.
    pub fn shown(&self) -> Shown {
        Shown::for_unit(self.unit)
    }

    /// The quantity's row in a docs table `| key | unit | what it holds |`:
    /// the name in backquotes, the unit (`–` for none), the description,
    /// with its newline.
    pub fn markdown_row(&self) -> String {
        let unit = if self.unit.is_empty() { "–" } else { self.unit };
        format!("| `{}` | {unit} | {} |\n", self.name, self.description)
    }

    /// Whether the name ends in its unit's suffix (`_N`, `_N_m`, `_m`,
    /// `_m_s`, `_s`, `_kg`, `_hz`, `_deg`, `_rad_s`), or in none for a key
    /// without a unit: the naming rule of every result key. The last part
    /// of a dotted name is the one read, but for `max` and `min` (the
    /// extremes of the part before, `Fx_N.max`) and `count` (a count, with
    /// no unit).
    pub fn named_by_unit(&self) -> bool {
        let mut parts = self.name.rsplit('.');
        let last = parts.next().unwrap_or_default();
        if last == "count" {
            return self.unit.is_empty();
        }
        let leaf = if matches!(last, "max" | "min") { parts.next().unwrap_or(last) } else { last };
        match SUFFIXES.iter().find(|(s, _)| leaf.ends_with(s)) {
            Some((_, units)) => units.contains(&self.unit),
            None => self.unit.is_empty(),
        }
    }
}

/// Whether two strings are equal, in a constant's evaluation.
const fn same(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// The quantity named `name` in `table`, if there is one (usable in a
/// constant, so that a table can be built from another's entries).
pub const fn find(table: &'static [Quantity], name: &str) -> Option<&'static Quantity> {
    let mut i = 0;
    while i < table.len() {
        if same(table[i].name, name) {
            return Some(&table[i]);
        }
        i += 1;
    }
    None
}

/// The quantity named `name` in `table`; a name not there panics (in a
/// constant: the build fails), so that a table built from another names
/// only keys that exist.
pub const fn get(table: &'static [Quantity], name: &str) -> &'static Quantity {
    match find(table, name) {
        Some(q) => q,
        None => panic!("not a key of the table"),
    }
}

/// The summary key `name` of [`SUMMARY_KEYS`] (panics if there is none;
/// in a constant, the build fails).
pub const fn summary_key(name: &str) -> &'static Quantity {
    get(SUMMARY_KEYS, name)
}

/// The key paths of a JSON value as the tables of [`Quantity`] name them:
/// an object's keys joined by dots, a list of objects as `list[].field`
/// (the fields of all its items, in first-seen order), a list of numbers
/// or strings, an empty list and a null value as their own key.
pub fn json_keys(v: &serde_json::Value) -> Vec<String> {
    use serde_json::Value;
    fn walk(v: &Value, at: &str, out: &mut Vec<String>) {
        let join = |k: &str| if at.is_empty() { k.to_owned() } else { format!("{at}.{k}") };
        match v {
            Value::Object(map) => {
                for (k, x) in map {
                    walk(x, &join(k), out);
                }
            }
            Value::Array(items) if items.iter().any(Value::is_object) => {
                for item in items {
                    walk(item, &format!("{at}[]"), out);
                }
            }
            _ => {
                if !out.iter().any(|k| k == at) {
                    out.push(at.to_owned());
                }
            }
        }
    }
    let mut out = Vec::new();
    walk(v, "", &mut out);
    out
}

/// Every key of a run's summary (`summary.json` of `offcrane run`,
/// [`super::Summary`]), in the file's order: the standards' report that
/// `summary.json` holds beside it for a case in a sea state is
/// `crate::studies::standards::RunReport::keys`.
pub const SUMMARY_KEYS: &[Quantity] = &[
    Quantity { name: "case", unit: "", description: "the load case's name" },
    Quantity { name: "crane", unit: "", description: "the crane's name" },
    Quantity {
        name: "shock_absorber",
        unit: "",
        description: "whether the shock absorber worked (true) or was locked (false)",
    },
    Quantity {
        name: "integrator",
        unit: "",
        description: "the integrator's method (rk4, dopri5 for adaptive, ros34pw2 for stiff)",
    },
    Quantity {
        name: "t_end_s",
        unit: "s",
        description: "end time reached: the case's end time, or an anti-two-block trip's",
    },
    Quantity { name: "hoist_tension_max_N", unit: "N", description: "peak tension of one hoist rope line" },
    Quantity { name: "hoist_tension_max_t_s", unit: "s", description: "its time" },
    Quantity { name: "luffing_tension_max_N", unit: "N", description: "peak tension of one luffing rope line" },
    Quantity { name: "luffing_tension_max_t_s", unit: "s", description: "its time" },
    Quantity { name: "hook_load_max_N", unit: "N", description: "peak hook load (force of the falls on the hook)" },
    Quantity { name: "static_hook_load_N", unit: "N", description: "static hook load m·g" },
    Quantity { name: "dynamic_factor", unit: "", description: "peak hook load over the static hook load" },
    Quantity { name: "first_taut_t_s", unit: "s", description: "first time the hoist rope went taut" },
    Quantity { name: "slack_t_s", unit: "s", description: "times the hoist rope went slack again" },
    Quantity {
        name: "lift_off_t_s",
        unit: "s",
        description: "first lift-off from the deck (none: it did not lift off)",
    },
    Quantity {
        name: "landings[].t_s",
        unit: "s",
        description: "time of a landing on the deck after lift-off (a re-hit)",
    },
    Quantity {
        name: "landings[].relative_speed_m_s",
        unit: "m/s",
        description: "speed of the load towards the deck at a landing, relative to the deck",
    },
    Quantity { name: "sa_stroke_max_m", unit: "m", description: "peak shock absorber stroke (none: locked)" },
    Quantity { name: "sa_stroke_max_t_s", unit: "s", description: "its time" },
    Quantity {
        name: "sa_stroke_margin_m",
        unit: "m",
        description: "margin of the peak stroke to Δmax − Δsafe (negative: the safety stroke was used)",
    },
    Quantity { name: "sa_bottoming_t_s", unit: "s", description: "times the shock absorber bottomed out on its stop" },
    Quantity {
        name: "events_not_listed",
        unit: "",
        description:
            "events beyond the first 10 000 of their kind (slack, lift-off, landing, bottoming), counted but not listed",
    },
    Quantity { name: "two_block.t_s", unit: "s", description: "time of the anti-two-block trip (none: no trip)" },
    Quantity { name: "two_block.distance_m", unit: "m", description: "hook-to-tip-sheave distance at the trip" },
    Quantity { name: "two_block.action", unit: "", description: "what the limit did (stop_hoist, end_run)" },
    Quantity {
        name: "water_entry_t_s",
        unit: "s",
        description: "first time the load's bottom entered the water (a load in water; absent: it did not)",
    },
    Quantity {
        name: "submerged_t_s",
        unit: "s",
        description: "first time the load was fully submerged (absent: it was not)",
    },
    Quantity {
        name: "seabed_landing.t_s",
        unit: "s",
        description: "time the load's bottom reached the seabed, which ended the run (absent: no seabed, or not \
                      reached)",
    },
    Quantity {
        name: "seabed_landing.relative_speed_m_s",
        unit: "m/s",
        description: "the load's downward speed as it reached the seabed",
    },
    Quantity {
        name: "compensation_tip_heave_std_m",
        unit: "m",
        description: "standard deviation of the boom tip's heave while the active heave compensator (boom_tip) works \
                      and the load is off the deck (absent: no such compensator)",
    },
    Quantity {
        name: "compensation_residual_heave_std_m",
        unit: "m",
        description: "standard deviation of the hook's residual heave (its height less the hoist's travel) over the \
                      same time",
    },
    Quantity {
        name: "compensation_efficiency",
        unit: "",
        description: "1 − residual/tip of the two standard deviations (1: the hook does not heave)",
    },
    Quantity {
        name: "lift_trigger_t_s",
        unit: "s",
        description: "a deck-following lift's trigger, at a crest of the deck's measured heave (absent: none)",
    },
    Quantity { name: "load_z_end_m", unit: "m", description: "load z in {0} at the end" },
    Quantity {
        name: "slew_bearing.Fx_N.max",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest force along x",
    },
    Quantity {
        name: "slew_bearing.Fx_N.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest force along x",
    },
    Quantity {
        name: "slew_bearing.Fx_N.min",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): least force along x",
    },
    Quantity {
        name: "slew_bearing.Fx_N.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least force along x",
    },
    Quantity {
        name: "slew_bearing.Fy_N.max",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest force along y",
    },
    Quantity {
        name: "slew_bearing.Fy_N.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest force along y",
    },
    Quantity {
        name: "slew_bearing.Fy_N.min",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): least force along y",
    },
    Quantity {
        name: "slew_bearing.Fy_N.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least force along y",
    },
    Quantity {
        name: "slew_bearing.Fz_N.max",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest force along z",
    },
    Quantity {
        name: "slew_bearing.Fz_N.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest force along z",
    },
    Quantity {
        name: "slew_bearing.Fz_N.min",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): least force along z",
    },
    Quantity {
        name: "slew_bearing.Fz_N.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least force along z",
    },
    Quantity {
        name: "slew_bearing.Mx_N_m.max",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest moment about x",
    },
    Quantity {
        name: "slew_bearing.Mx_N_m.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest moment about x",
    },
    Quantity {
        name: "slew_bearing.Mx_N_m.min",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): least moment about x",
    },
    Quantity {
        name: "slew_bearing.Mx_N_m.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least moment about x",
    },
    Quantity {
        name: "slew_bearing.My_N_m.max",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest moment about y",
    },
    Quantity {
        name: "slew_bearing.My_N_m.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest moment about y",
    },
    Quantity {
        name: "slew_bearing.My_N_m.min",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): least moment about y",
    },
    Quantity {
        name: "slew_bearing.My_N_m.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least moment about y",
    },
    Quantity {
        name: "slew_bearing.Mz_N_m.max",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest moment about z",
    },
    Quantity {
        name: "slew_bearing.Mz_N_m.max_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the largest moment about z",
    },
    Quantity {
        name: "slew_bearing.Mz_N_m.min",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): least moment about z",
    },
    Quantity {
        name: "slew_bearing.Mz_N_m.min_t_s",
        unit: "s",
        description: "slew bearing (pedestal on the slewing part, in {2}): time of the least moment about z",
    },
    Quantity {
        name: "slew_bearing.radial_force_max_N",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest radial force √(Fx² + Fy²)",
    },
    Quantity {
        name: "slew_bearing.force_max_N",
        unit: "N",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest force |F|",
    },
    Quantity {
        name: "slew_bearing.tilting_moment_max_N_m",
        unit: "N·m",
        description: "slew bearing (pedestal on the slewing part, in {2}): largest tilting moment √(Mx² + My²)",
    },
    Quantity {
        name: "foot_pin.Fx_N.max",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest force along x",
    },
    Quantity {
        name: "foot_pin.Fx_N.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest force along x",
    },
    Quantity {
        name: "foot_pin.Fx_N.min",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least force along x",
    },
    Quantity {
        name: "foot_pin.Fx_N.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least force along x",
    },
    Quantity {
        name: "foot_pin.Fy_N.max",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest force along y",
    },
    Quantity {
        name: "foot_pin.Fy_N.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest force along y",
    },
    Quantity {
        name: "foot_pin.Fy_N.min",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least force along y",
    },
    Quantity {
        name: "foot_pin.Fy_N.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least force along y",
    },
    Quantity {
        name: "foot_pin.Fz_N.max",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest force along z",
    },
    Quantity {
        name: "foot_pin.Fz_N.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest force along z",
    },
    Quantity {
        name: "foot_pin.Fz_N.min",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least force along z",
    },
    Quantity {
        name: "foot_pin.Fz_N.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least force along z",
    },
    Quantity {
        name: "foot_pin.Mx_N_m.max",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest moment about x",
    },
    Quantity {
        name: "foot_pin.Mx_N_m.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest moment about x",
    },
    Quantity {
        name: "foot_pin.Mx_N_m.min",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least moment about x",
    },
    Quantity {
        name: "foot_pin.Mx_N_m.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least moment about x",
    },
    Quantity {
        name: "foot_pin.My_N_m.max",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest moment about y",
    },
    Quantity {
        name: "foot_pin.My_N_m.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest moment about y",
    },
    Quantity {
        name: "foot_pin.My_N_m.min",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least moment about y",
    },
    Quantity {
        name: "foot_pin.My_N_m.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least moment about y",
    },
    Quantity {
        name: "foot_pin.Mz_N_m.max",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest moment about z",
    },
    Quantity {
        name: "foot_pin.Mz_N_m.max_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the largest moment about z",
    },
    Quantity {
        name: "foot_pin.Mz_N_m.min",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): least moment about z",
    },
    Quantity {
        name: "foot_pin.Mz_N_m.min_t_s",
        unit: "s",
        description: "boom foot pin (slewing part on the boom, in {2} axes): time of the least moment about z",
    },
    Quantity {
        name: "foot_pin.radial_force_max_N",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest radial force √(Fx² + Fy²)",
    },
    Quantity {
        name: "foot_pin.force_max_N",
        unit: "N",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest force |F|",
    },
    Quantity {
        name: "foot_pin.tilting_moment_max_N_m",
        unit: "N·m",
        description: "boom foot pin (slewing part on the boom, in {2} axes): largest tilting moment √(Mx² + My²)",
    },
    Quantity {
        name: "elements",
        unit: "",
        description: "segments of the pedestal, the A-frame and the boom (0: rigid)",
    },
    Quantity { name: "steps", unit: "", description: "accepted integration steps" },
    Quantity { name: "rejected_steps", unit: "", description: "rejected integration steps" },
    Quantity { name: "rhs_evaluations", unit: "", description: "right-hand-side evaluations" },
    Quantity { name: "events", unit: "", description: "events located" },
    Quantity { name: "newton_iterations", unit: "", description: "Newton iterations of the initial equilibrium" },
    Quantity {
        name: "solver_wall_s",
        unit: "s",
        description: "wall-clock time of the integration alone (differs between two runs of one case)",
    },
];

//! The rules of the `[sea]`, `[vessel.raos]` and `[base.raos]` keys that a
//! front end's forms follow, stated once here beside the reader that
//! enforces them: which keys apply to a case as it stands
//! ([`applies`]), the value the reader gives a key left out
//! ([`default_of`]), and the tables a case is given when a sea state is
//! added ([`lc5_sea`], [`lc5_vessel_raos`]: LC-5's, on the shipped supply
//! vessel's RAOs). The desktop application's sea tab draws its forms from
//! them.

use toml::{Table, Value};

use crate::description::SeaState;
use crate::excitation::Discretisation;
use crate::Scenario;

/// The shipped supply vessel's RAO table (in `examples/`), the one LC-5
/// moves its vessel by.
pub const SHIPPED_RAO_FILE: &str = "supply-vessel-80m.rao.csv";

/// LC-5's RAO origin in the supply vessel's frame {D}, m: midships on
/// the waterline, 20 m forward of and 2.5 m below the landing spot.
pub const LC5_RAO_ORIGIN_M: [f64; 3] = [20.0, 0.0, -2.5];

/// The `[sea]` table of LC-5 (`examples/lc5-sea.toml`): the sea state's
/// defaults ([`SeaState::default`]: JONSWAP Hs 2.5 m, Tp 8 s, γ 3.3, waves
/// 30° off the bow, 200 components of equal energy, seed 1) as the writer
/// writes them.
pub fn lc5_sea() -> Table {
    super::write::sea_table(&SeaState::default())
}

/// The `[vessel.raos]` table of LC-5, its RAO table named `file` (as the
/// case file's folder needs it): the shipped supply vessel's CSV with
/// leading phases and headings the waves go to, its origin at
/// [`LC5_RAO_ORIGIN_M`].
pub fn lc5_vessel_raos(file: &str) -> Table {
    let mut t = Table::new();
    t.insert("file".into(), Value::String(file.to_owned()));
    t.insert("format".into(), Value::String("csv".into()));
    t.insert("phase".into(), Value::String("lead".into()));
    t.insert("heading".into(), Value::String("going_to".into()));
    t.insert("origin_m".into(), Value::Array(LC5_RAO_ORIGIN_M.map(Value::Float).to_vec()));
    t
}

/// The value at the dotted path `path` (`sea.tp_s`) of the case table
/// `case`, if present.
fn at<'a>(case: &'a Table, path: &str) -> Option<&'a Value> {
    let mut parts = path.split('.');
    let mut v = case.get(parts.next()?)?;
    for p in parts {
        v = v.as_table()?.get(p)?;
    }
    Some(v)
}

/// Whether the key `key` of the table `table` (`sea`, `vessel.raos`,
/// `base.raos`) applies to the case table `case` as it stands, as the
/// reader takes it: a recorded elevation's keys (`record`,
/// `record_start_s`, `record_point_m`) with a record and the spectrum's
/// without; γ only with JONSWAP; Tz only when given (else Tp); the CSV
/// conventions (`phase`, `heading`) only with `format = "csv"`, ULEN only
/// with `"wamit"`; the heading and the band of frequencies always.
pub fn applies(case: &Table, table: &str, key: &str) -> bool {
    let str_at = |path: &str| at(case, path).and_then(Value::as_str);
    let wamit = str_at(&format!("{table}.format")) == Some("wamit");
    let recorded = at(case, "sea.record").is_some();
    if table == "sea" {
        match key {
            "record" | "record_start_s" | "record_point_m" => return recorded,
            "heading_deg" | "omega_min_rad_s" | "omega_max_rad_s" => return true,
            _ if recorded => return false,
            _ => {}
        }
    }
    match key {
        "gamma" => str_at("sea.spectrum") != Some("pierson-moskowitz"),
        "tp_s" => at(case, "sea.tz_s").is_none() || at(case, "sea.tp_s").is_some(),
        "tz_s" => at(case, "sea.tz_s").is_some(),
        "phase" | "heading" if table != "sea" => !wamit,
        "ulen_m" => wamit,
        _ => true,
    }
}

/// The value the reader gives the key `key` of `table` when it is left
/// out, for a form to put in: the RAO conventions' (`format = "csv"`,
/// `phase = "lead"`, `heading = "going_to"`, `origin_m` zero) and ULEN's
/// starting value 1 m (required with WAMIT, so offered rather than
/// defaulted), else the accepted `scenario`'s sea state's (Tp from Tz, γ
/// from Hs and Tp, the components, the band, the discretisation, the
/// seed, the record's start and point). `None` for a key without one.
pub fn default_of(scenario: Option<&Scenario>, table: &str, key: &str) -> Option<Value> {
    match (table, key) {
        (_, "format") => return Some(Value::String("csv".into())),
        (_, "phase") => return Some(Value::String("lead".into())),
        (_, "heading") => return Some(Value::String("going_to".into())),
        (_, "origin_m") => return Some(Value::Array(vec![Value::Float(0.0); 3])),
        (_, "ulen_m") => return Some(Value::Float(1.0)),
        _ => {}
    }
    let s = &scenario?.case.sea.as_ref()?.state;
    if let Some(r) = &s.record {
        match key {
            "record_start_s" => return Some(Value::Float(r.start)),
            "record_point_m" => return Some(Value::Array(r.point.iter().map(|&v| Value::Float(v)).collect())),
            _ => {}
        }
    }
    Some(match key {
        "tp_s" => Value::Float(s.tp),
        "gamma" => Value::Float(s.gamma),
        "components" => Value::Integer(i64::try_from(s.components).ok()?),
        "omega_min_rad_s" => Value::Float(s.omega_min),
        "omega_max_rad_s" => Value::Float(s.omega_max),
        "discretisation" => Value::String(
            match s.discretisation {
                Discretisation::EqualEnergy => "equal_energy",
                Discretisation::EqualWidth => "equal_width",
            }
            .into(),
        ),
        "seed" => Value::Integer(i64::try_from(s.seed).ok()?),
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::example;
    use std::path::{Path, PathBuf};

    fn file(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)
    }

    /// The presets are LC-5's tables as its file gives them, and the
    /// defaults offered are what the reader takes for a key left out.
    #[test]
    fn the_presets_are_lc5s_and_the_defaults_the_readers() {
        let text = std::fs::read_to_string(file("lc5-sea.toml")).unwrap();
        let case: Table = toml::from_str(&text).unwrap();
        let sea = case["sea"].as_table().unwrap();
        for (k, v) in lc5_sea() {
            let given = sea.get(&k).unwrap_or_else(|| panic!("lc5-sea.toml has no sea.{k}"));
            let same = match (given, &v) {
                (Value::Integer(a), Value::Float(b)) => *a as f64 == *b,
                (a, b) => a == b,
            };
            assert!(same, "sea.{k}: {given} in the file, {v} in the preset");
        }
        let raos = case["vessel"]["raos"].as_table().unwrap();
        assert_eq!(raos["origin_m"], lc5_vessel_raos(SHIPPED_RAO_FILE)["origin_m"]);
        assert_eq!(raos["file"].as_str(), Some(SHIPPED_RAO_FILE));

        // A case whose [vessel.raos] leaves the conventions out reads as
        // one that gives the defaults offered.
        let scenario = example("lc5-sea.toml");
        let mut bare = case.clone();
        let r = bare["vessel"]["raos"].as_table_mut().unwrap();
        for k in ["format", "phase", "heading"] {
            r.remove(k);
        }
        let mut full = bare.clone();
        let r = full["vessel"]["raos"].as_table_mut().unwrap();
        for k in ["format", "phase", "heading"] {
            r.insert(k.into(), default_of(Some(&scenario), "vessel.raos", k).unwrap());
        }
        let read = |t: &Table| {
            crate::scenario::parse_scenario(&toml::to_string(t).unwrap(), &file("lc5-sea.toml")).unwrap().scenario
        };
        assert_eq!(read(&bare), read(&full));
        assert_eq!(default_of(Some(&scenario), "sea", "seed"), Some(Value::Integer(1)));
        assert_eq!(default_of(None, "sea", "seed"), None, "no sea state accepted, no value");
    }

    #[test]
    fn which_keys_apply() {
        let case: Table = toml::from_str(
            "[sea]\nspectrum = \"pierson-moskowitz\"\ntz_s = 6.0\n[vessel.raos]\nfile = \"a.out\"\nformat = \"wamit\"\n",
        )
        .unwrap();
        assert!(!applies(&case, "sea", "gamma"), "no γ with Pierson–Moskowitz");
        assert!(applies(&case, "sea", "tz_s") && !applies(&case, "sea", "tp_s"), "Tz given, so not Tp");
        assert!(!applies(&case, "sea", "record_start_s"), "no record");
        assert!(applies(&case, "vessel.raos", "ulen_m") && !applies(&case, "vessel.raos", "phase"));
        assert!(!applies(&case, "base.raos", "ulen_m"), "the base's RAOs are CSV by default");
        let recorded: Table = toml::from_str("[sea]\nrecord = \"r.csv\"\n").unwrap();
        assert!(applies(&recorded, "sea", "record_point_m") && !applies(&recorded, "sea", "hs_m"));
        assert!(applies(&recorded, "sea", "heading_deg"));
    }
}

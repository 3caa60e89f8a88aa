//! Tooltips for the scenario keys, read from the key tables of
//! `docs/scenario.md` (compiled in): unit, default, rule and meaning of
//! every key, looked up by a dotted key path as the forms and the library's
//! errors name it (`crane.pedestal.height_m`, `vessel.heave[0].period_s`).

use std::collections::HashMap;

/// The scenario reference, as shipped.
pub const SCENARIO_MD: &str = include_str!("../../../docs/scenario.md");

/// Which file a key belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Section {
    /// The crane file (inline in a case file under `crane.`).
    Crane,
    /// The case file.
    Case,
}

/// One row of a key table.
#[derive(Debug, Clone, PartialEq)]
pub struct KeyDoc {
    /// Unit column ("–" for none).
    pub unit: String,
    /// Default column.
    pub default: String,
    /// Rule column.
    pub rule: String,
    /// Meaning column.
    pub meaning: String,
    /// Position of the row in the document (for ordering the forms).
    pub order: usize,
}

impl KeyDoc {
    /// The tooltip text.
    pub fn tooltip(&self) -> String {
        let clean = |s: &str| s.replace('`', "").replace("**", "");
        format!(
            "unit: {}\ndefault: {}\nrule: {}\n{}",
            clean(&self.unit),
            clean(&self.default),
            clean(&self.rule),
            clean(&self.meaning)
        )
    }
}

/// The key tables of the scenario reference.
#[derive(Debug, Clone, Default)]
pub struct KeyDocs {
    keys: HashMap<(Section, String, String), KeyDoc>,
    tables: HashMap<(Section, String), usize>,
}

/// The names in backticks in `text`.
fn backticked(text: &str) -> Vec<&str> {
    text.split('`').skip(1).step_by(2).collect()
}

impl KeyDocs {
    /// The tables of the shipped `docs/scenario.md`.
    pub fn shipped() -> Self {
        Self::parse(SCENARIO_MD)
    }

    /// Reads the key tables of a scenario reference in the layout of
    /// `docs/scenario.md`: `## Crane file` / `## Case file` sections,
    /// `### Top level` or ``### `[table]` `` headings, and rows
    /// `| key | unit | default | rule | meaning |`.
    pub fn parse(md: &str) -> Self {
        let mut docs = KeyDocs::default();
        let mut section = None;
        let mut tables: Vec<String> = Vec::new();
        for (n, line) in md.lines().enumerate() {
            if let Some(h) = line.strip_prefix("## ") {
                section = if h.contains("Crane file") {
                    Some(Section::Crane)
                } else if h.contains("Case file") {
                    Some(Section::Case)
                } else {
                    None
                };
                tables.clear();
                continue;
            }
            let Some(sec) = section else { continue };
            if let Some(h) = line.strip_prefix("### ") {
                tables = if h.contains("Top level") {
                    vec![String::new()]
                } else {
                    backticked(h)
                        .into_iter()
                        .filter_map(|t| t.strip_prefix('[').and_then(|t| t.strip_suffix(']')))
                        .map(str::to_owned)
                        .collect()
                };
                for t in &tables {
                    docs.tables.entry((sec, t.clone())).or_insert(n);
                }
                continue;
            }
            if !line.starts_with("| `") {
                continue;
            }
            let cells: Vec<&str> = line.trim().trim_matches('|').split('|').map(str::trim).collect();
            if cells.len() < 5 {
                continue;
            }
            let doc = KeyDoc {
                unit: cells[1].to_owned(),
                default: cells[2].to_owned(),
                rule: cells[3].to_owned(),
                meaning: cells[4..].join("|"),
                order: n,
            };
            for key in backticked(cells[0]) {
                for t in &tables {
                    docs.keys.entry((sec, t.clone(), key.to_owned())).or_insert_with(|| doc.clone());
                }
            }
        }
        docs
    }

    /// The section, table and key of a dotted key path (indices dropped).
    fn split(path: &str) -> (Section, String, String) {
        let segs: Vec<&str> = path.split('.').map(|s| s.split('[').next().unwrap_or(s)).collect();
        let (sec, rest) = if segs.len() > 1 && segs[0] == "crane" {
            (Section::Crane, &segs[1..])
        } else {
            (Section::Case, &segs[..])
        };
        let table = if rest.len() > 1 { rest[0].to_owned() } else { String::new() };
        (sec, table, rest.last().copied().unwrap_or("").to_owned())
    }

    /// The row documenting the key at `path`. A key of a nested table
    /// (`vessel.raos.file`) is looked up in that table first, then, as a
    /// term of a series (`vessel.heave[0].period_s`), in the outer one.
    pub fn lookup(&self, path: &str) -> Option<&KeyDoc> {
        let (sec, table, key) = Self::split(path);
        let segs: Vec<&str> = path.split('.').map(|s| s.split('[').next().unwrap_or(s)).collect();
        let rest = if sec == Section::Crane { &segs[1..] } else { &segs[..] };
        if rest.len() > 2 {
            let nested = rest[..rest.len() - 1].join(".");
            if let Some(d) = self.keys.get(&(sec, nested, key.clone())) {
                return Some(d);
            }
        }
        self.keys.get(&(sec, table, key))
    }

    /// Position of a table (`crane.pedestal`, `load`) in the document.
    pub fn table_order(&self, path: &str) -> Option<usize> {
        let segs: Vec<&str> = path.split('.').collect();
        match segs.as_slice() {
            ["crane"] => Some(usize::MAX - 1),
            ["crane", t] => self.tables.get(&(Section::Crane, (*t).to_owned())).copied(),
            [t] => self.tables.get(&(Section::Case, (*t).to_owned())).copied(),
            _ => None,
        }
    }

    /// Number of documented keys.
    pub fn len(&self) -> usize {
        self.keys.len()
    }

    /// Whether no key is documented.
    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_tables_give_unit_and_rule_by_dotted_path() {
        let docs = KeyDocs::shipped();
        let mass = docs.lookup("load.mass_kg").expect("load.mass_kg documented");
        assert_eq!(mass.unit, "kg");
        assert_eq!(mass.rule, "0.1 … 1e10");
        let height = docs.lookup("crane.pedestal.height_m").expect("pedestal height documented");
        assert_eq!(height.rule, "1e-3 … 1e4");
        assert!(docs.lookup("crane.pedestal.mass_kg").unwrap().rule.starts_with("1e-3"));
        let period = docs.lookup("vessel.heave[0].period_s").expect("term period documented");
        assert!(period.rule.contains("0.1 … 1e4"), "{period:?}");
        assert_eq!(docs.lookup("crane.gravity_m_s2").unwrap().unit, "m/s²");
        assert_eq!(docs.lookup("shock_absorber").unwrap().rule, "boolean");
        assert!(docs.lookup("load.no_such_key").is_none());
        assert_eq!(docs.lookup("vessel.raos.ulen_m").unwrap().unit, "m");
        assert!(docs.lookup("vessel.raos.file").unwrap().rule.contains("relative to the case file"));
        assert_eq!(docs.lookup("sea.hs_m").unwrap().rule, "1e-3 … 30; not with `record`");
        assert!(docs.lookup("sea.record").unwrap().rule.contains("t_s"));
        assert!(docs.table_order("crane.pedestal") < docs.table_order("crane.boom"));
        assert!(docs.table_order("run") < docs.table_order("load"));
    }

    /// Every key that `to_toml` writes for the shipped examples has its row.
    #[test]
    fn every_key_of_the_examples_is_documented() {
        fn leaves(prefix: &str, table: &toml::Table, out: &mut Vec<String>) {
            for (k, v) in table {
                let path = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
                match v {
                    toml::Value::Table(t) => leaves(&path, t, out),
                    toml::Value::Array(a) if a.iter().all(|e| e.is_table()) && !a.is_empty() => {
                        for (i, e) in a.iter().enumerate() {
                            leaves(&format!("{path}[{i}]"), e.as_table().unwrap(), out);
                        }
                    }
                    _ => out.push(path),
                }
            }
        }
        let docs = KeyDocs::shipped();
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples");
        for name in ["lc1", "lc2", "lc3", "lc4", "lc2-flexible", "lc2-hanging", "lc5-sea"] {
            let path = std::path::PathBuf::from(dir).join(format!("{name}.toml"));
            let scenario = offcrane::load_scenario(&path).unwrap().scenario;
            let table: toml::Table = toml::from_str(&offcrane::scenario::to_toml(&scenario)).unwrap();
            let mut keys = Vec::new();
            leaves("", &table, &mut keys);
            assert!(keys.len() > 40, "{name}: {keys:?}");
            for key in keys {
                assert!(docs.lookup(&key).is_some(), "{name}: {key} has no row in docs/scenario.md");
            }
        }
    }
}

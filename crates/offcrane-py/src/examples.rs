//! The shipped examples, built into the module.

use std::path::PathBuf;

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

/// The shipped examples, built into the module: (file name, bytes).
const EXAMPLES: [(&str, &[u8]); 15] = [
    ("reference-crane.toml", include_bytes!("../../../examples/reference-crane.toml")),
    ("lc1.toml", include_bytes!("../../../examples/lc1.toml")),
    ("lc2.toml", include_bytes!("../../../examples/lc2.toml")),
    ("lc2-flexible.toml", include_bytes!("../../../examples/lc2-flexible.toml")),
    ("lc2-hanging.toml", include_bytes!("../../../examples/lc2-hanging.toml")),
    ("lc3.toml", include_bytes!("../../../examples/lc3.toml")),
    ("lc4.toml", include_bytes!("../../../examples/lc4.toml")),
    ("lc5-sea.toml", include_bytes!("../../../examples/lc5-sea.toml")),
    ("lc6-splash-zone.toml", include_bytes!("../../../examples/lc6-splash-zone.toml")),
    ("lc6-splash-zone-compensated.toml", include_bytes!("../../../examples/lc6-splash-zone-compensated.toml")),
    ("crane-vessel-120m-boxhull.rao.csv", include_bytes!("../../../examples/crane-vessel-120m-boxhull.rao.csv")),
    ("lc7-deck-following.toml", include_bytes!("../../../examples/lc7-deck-following.toml")),
    ("loadchart.toml", include_bytes!("../../../examples/loadchart.toml")),
    ("supply-vessel-80m.rao.csv", include_bytes!("../../../examples/supply-vessel-80m.rao.csv")),
    ("supply-vessel-80m-boxhull.rao.csv", include_bytes!("../../../examples/supply-vessel-80m-boxhull.rao.csv")),
];

/// Writes the shipped examples into the folder `dir` (created if missing;
/// a file already there with the same bytes is left alone) and returns
/// the file names. The package puts them in a cache folder of the user's
/// and loads them from there (`offcrane.example`).
#[pyfunction]
pub(crate) fn write_examples(dir: PathBuf) -> PyResult<Vec<&'static str>> {
    std::fs::create_dir_all(&dir)
        .map_err(|e| PyRuntimeError::new_err(format!("{}: cannot create the folder: {e}", dir.display())))?;
    for (name, bytes) in EXAMPLES {
        let path = dir.join(name);
        if std::fs::read(&path).is_ok_and(|b| b == bytes) {
            continue;
        }
        offcrane::output::write_file(&path, bytes).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    }
    Ok(EXAMPLES.iter().map(|(n, _)| *n).collect())
}

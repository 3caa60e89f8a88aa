//! Helpers of the crate's own tests.

use std::path::Path;

use crate::description::Scenario;
use crate::scenario::load_scenario;

/// A shipped example under `examples/`, loaded.
pub(crate) fn example(name: &str) -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name);
    load_scenario(&path).unwrap_or_else(|e| panic!("{e}")).scenario
}

/// A small linear congruential generator, uniform in (−1, 1).
pub(crate) struct Lcg(pub(crate) u64);

impl Lcg {
    /// The next number.
    pub(crate) fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }
}

//! Ctrl-C: the first one asks a running simulation to stop within one
//! integration step (it then ends with exit code 130 and writes no result
//! files); a second one ends the process at once, also with 130.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Once;

static REQUESTED: AtomicBool = AtomicBool::new(false);

/// Installs the Ctrl-C handler (once per process) and returns the flag it
/// sets. Without a handler (it could not be installed), Ctrl-C keeps its
/// default effect of ending the process.
pub fn flag() -> &'static AtomicBool {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if REQUESTED.swap(true, Ordering::SeqCst) {
                std::process::exit(130);
            }
        });
    });
    &REQUESTED
}

//! Ctrl-C: the first one cancels the running simulation through its
//! [`CancelToken`] (it stops within one integration step; the command then
//! ends with exit code 130 and writes no result files); a second one ends
//! the process at once, also with 130.

use std::sync::OnceLock;

use offcrane::simulate::CancelToken;

/// Installs the Ctrl-C handler (once per process) and returns the token it
/// cancels. Without a handler (it could not be installed), Ctrl-C keeps its
/// default effect of ending the process.
pub fn token() -> &'static CancelToken {
    static TOKEN: OnceLock<CancelToken> = OnceLock::new();
    let token = TOKEN.get_or_init(CancelToken::new);
    static INSTALL: std::sync::Once = std::sync::Once::new();
    INSTALL.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            let token = TOKEN.get().expect("the token is made before the handler");
            if token.is_cancelled() {
                std::process::exit(130);
            }
            token.cancel();
        });
    });
    token
}

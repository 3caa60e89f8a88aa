//! Tells the snapshot tests (`tests/app/snapshots.rs`) whether this machine
//! has a Vulkan driver to render with: without one (on Linux, no ICD file
//! in the loader's folders and none named by `VK_ICD_FILENAMES` or
//! `VK_DRIVER_FILES`) the build sets `offcrane_no_vulkan`, and each
//! snapshot test is reported as ignored, with what to install, instead of
//! passing without checking anything. With a driver, a renderer that then
//! cannot be created fails the test.
//!
//! The folders are looked at when the crate is built: after installing a
//! driver, `cargo clean -p offcrane-gui` (or any change to this file) makes
//! the build look again, as does a change in an existing folder.

use std::path::Path;

/// The Vulkan loader's folders of installable client drivers (ICDs).
const ICD_DIRS: [&str; 4] =
    ["/usr/share/vulkan/icd.d", "/usr/local/share/vulkan/icd.d", "/etc/vulkan/icd.d", "/usr/lib/vulkan/icd.d"];

fn main() {
    println!("cargo::rustc-check-cfg=cfg(offcrane_no_vulkan)");
    println!("cargo::rerun-if-changed=build.rs");
    for var in ["VK_ICD_FILENAMES", "VK_DRIVER_FILES", "WGPU_BACKEND"] {
        println!("cargo::rerun-if-env-changed={var}");
    }
    // Only Linux's loader is looked for; elsewhere (Metal, DX12) the tests
    // find their adapter at run time.
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() != Ok("linux") {
        return;
    }
    let named = ["VK_ICD_FILENAMES", "VK_DRIVER_FILES"]
        .iter()
        .any(|v| std::env::var_os(v).is_some_and(|files| std::env::split_paths(&files).any(|f| f.is_file())));
    let mut installed = false;
    for dir in ICD_DIRS {
        let dir = Path::new(dir);
        if dir.is_dir() {
            println!("cargo::rerun-if-changed={}", dir.display());
            installed |= std::fs::read_dir(dir).is_ok_and(|mut entries| {
                entries.any(|e| e.is_ok_and(|e| e.path().extension().is_some_and(|x| x == "json")))
            });
        }
    }
    if !(named || installed) {
        println!("cargo::rustc-cfg=offcrane_no_vulkan");
    }
}

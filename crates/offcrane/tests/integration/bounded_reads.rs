//! Scenario files are read only when they are regular files of at most
//! `MAX_FILE_BYTES`: a device, a FIFO or a folder is refused before it is
//! opened, a larger file before it is read past the limit.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use offcrane::scenario::{file_kind, load_crane, load_scenario, MAX_FILE_BYTES};

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("offcrane-reads-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn example(name: &str) -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples").join(name)).unwrap()
}

#[cfg(unix)]
#[test]
fn a_device_named_as_crane_file_is_refused_without_reading_it() {
    let dir = temp_dir("device");
    let case = dir.join("case.toml");
    std::fs::write(&case, example("lc1.toml").replace("\"reference-crane.toml\"", "\"/dev/zero\"")).unwrap();
    let started = Instant::now();
    let e = load_scenario(&case).unwrap_err();
    assert!(started.elapsed() < Duration::from_secs(2), "took {:?}", started.elapsed());
    assert_eq!(e.file, Path::new("/dev/zero"));
    assert!(e.message.contains("a device, not a regular file"), "{e}");
    assert!(e.message.contains("named by key `crane`"), "{e}");
    assert!(load_crane(Path::new("/dev/zero")).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}

#[cfg(unix)]
#[test]
fn a_fifo_is_refused_without_opening_it() {
    let dir = temp_dir("fifo");
    let fifo = dir.join("case.toml");
    assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    // Opening a FIFO with no writer blocks; the metadata check comes first.
    let (tx, rx) = std::sync::mpsc::channel();
    let path = fifo.clone();
    std::thread::spawn(move || {
        let _ = tx.send((load_scenario(&path).map(|_| ()), file_kind(&path).map(|_| ())));
    });
    let (a, b) = rx.recv_timeout(Duration::from_secs(10)).expect("did not block");
    for e in [a.unwrap_err(), b.unwrap_err()] {
        assert!(e.message.contains("a named pipe (FIFO), not a regular file"), "{e}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_folder_is_refused() {
    let dir = temp_dir("folder");
    let e = load_crane(&dir).unwrap_err();
    assert!(e.message.contains("a folder, not a regular file"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_over_the_limit_is_refused_and_one_at_the_limit_is_read() {
    let dir = temp_dir("limit");
    let crane = example("reference-crane.toml");
    let pad = |total: u64| {
        let mut t = crane.clone();
        t.push('#');
        t.push_str(&"x".repeat(total as usize - t.len() - 1));
        t.push('\n');
        assert_eq!(t.len() as u64, total);
        t
    };
    let at = dir.join("at.toml");
    std::fs::write(&at, pad(MAX_FILE_BYTES)).unwrap();
    assert!(load_crane(&at).is_ok());
    let over = dir.join("over.toml");
    std::fs::write(&over, pad(MAX_FILE_BYTES + 1)).unwrap();
    let e = load_crane(&over).unwrap_err();
    assert!(e.message.contains("larger than the limit of 4 MiB (4194304 bytes)"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_file_that_is_not_utf8_is_refused() {
    let dir = temp_dir("utf8");
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, b"name = \"\xff\"\n").unwrap();
    let e = load_crane(&bad).unwrap_err();
    assert!(e.message.contains("not UTF-8 text (invalid byte at offset 8)"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

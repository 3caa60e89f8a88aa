//! Safe writing of result files.
//!
//! Every result file offcrane writes (the time series, the summary, the
//! figures, the tables) goes through this module, so that a reader of an
//! output folder never sees half a file, a mix of two runs, or a file
//! written somewhere else through a link:
//!
//! * **Whole files only.** A file is written complete to a temporary file in
//!   the same folder, named `.NAME.offcrane-tmp-PID-N` ([`temp_name`]),
//!   created with `create_new` so that it never follows or overwrites an
//!   existing file or symbolic link, and then renamed onto `NAME`. A rename
//!   replaces a symbolic link at `NAME` itself, never the file it points to,
//!   and a reader sees either the earlier file or the whole new one. On any
//!   error the temporary file is removed. Files are not fsynced: the
//!   guarantee is against interrupted and failed runs, not power loss.
//! * **No stale results.** Before a run starts, [`prepare_folder`] (or
//!   [`prepare_subfolder`]) removes the files of an earlier run that this run
//!   will rewrite or no longer writes, and the temporary files of ours left
//!   by a killed run, so that a run that fails or is interrupted leaves no
//!   complete-looking results behind. Only files of the given names are
//!   removed, and only when they are regular files or symbolic links (a link
//!   is removed itself, never followed); a folder or any other kind of file
//!   under such a name is refused before anything is removed. Every other
//!   file in the folder is left untouched.
//! * **No links out of the output folder.** The output folder itself may be
//!   a link (the user named it), but a folder *inside* it that is a
//!   symbolic link is refused by [`prepare_subfolder`], not followed.
//!
//! Writers write the file that marks a complete set last (a run's
//! `summary.json`).

use std::fs::{File, OpenOptions};
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

/// The marker in the name of every temporary file: `.NAME` + this + `PID-N`.
pub const TEMP_MARKER: &str = ".offcrane-tmp-";

/// The files of `offcrane run` (and of each run of `offcrane paper`) that
/// [`crate::simulate::write_outputs`] writes, in the order written:
/// `summary.json` last, marking a complete set.
pub const RUN_FILES: [&str; 2] = ["timeseries.csv", "summary.json"];

/// Why an output file or folder could not be prepared or written.
///
/// Displayed as `<path>: <reason>` on one line.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct OutputError {
    /// The file or folder concerned.
    pub path: PathBuf,
    /// What went wrong, e.g. `cannot write: Permission denied (os error 13)`.
    pub reason: String,
}

impl OutputError {
    fn io(path: &Path, action: &str, e: &io::Error) -> Self {
        OutputError { path: path.to_path_buf(), reason: format!("{action}: {e}") }
    }
}

/// The temporary name for writing `dest`: `.NAME.offcrane-tmp-PID-N` in
/// the same folder, where `NAME` is `dest`'s file name, PID this process's
/// id and N a counter within the process.
pub fn temp_name(dest: &Path, n: u64) -> Option<PathBuf> {
    let name = dest.file_name()?;
    let mut tmp = std::ffi::OsString::from(".");
    tmp.push(name);
    tmp.push(format!("{TEMP_MARKER}{}-{n}", std::process::id()));
    Some(dest.with_file_name(tmp))
}

/// Whether `file_name` is one of our temporary files for the file `name`.
fn is_temp_of(file_name: &str, name: &str) -> bool {
    file_name
        .strip_prefix('.')
        .and_then(|r| r.strip_prefix(name))
        .and_then(|r| r.strip_prefix(TEMP_MARKER))
        .is_some_and(|r| !r.is_empty() && r.chars().all(|c| c.is_ascii_digit() || c == '-'))
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// A file written completely under its temporary name, waiting to be
/// renamed onto its final name by [`Staged::commit`]. Dropped without a
/// commit, it removes its temporary file.
#[derive(Debug)]
pub struct Staged {
    temp: PathBuf,
    dest: PathBuf,
    committed: bool,
}

impl Staged {
    /// Writes the temporary file for `dest` through `write` (buffered) and
    /// closes it; `dest` itself is not touched yet.
    pub fn write(dest: &Path, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<Staged, OutputError> {
        let (file, temp) = create_temp(dest)?;
        // From here on, dropping `staged` removes the temporary file.
        let staged = Staged { temp, dest: dest.to_path_buf(), committed: false };
        let mut out = BufWriter::new(file);
        write(&mut out).and_then(|()| out.flush()).map_err(|e| OutputError::io(dest, "cannot write", &e))?;
        drop(out);
        Ok(staged)
    }

    /// Writes `contents` to the temporary file for `dest`.
    pub fn bytes(dest: &Path, contents: &[u8]) -> Result<Staged, OutputError> {
        Staged::write(dest, |w| w.write_all(contents))
    }

    /// The final name.
    pub fn dest(&self) -> &Path {
        &self.dest
    }

    /// Renames the temporary file onto the final name, replacing whatever
    /// file or symbolic link was there (never a link's target).
    pub fn commit(mut self) -> Result<(), OutputError> {
        std::fs::rename(&self.temp, &self.dest).map_err(|e| OutputError::io(&self.dest, "cannot write", &e))?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

fn create_temp(dest: &Path) -> Result<(File, PathBuf), OutputError> {
    let mut last = None;
    for _ in 0..100 {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let Some(temp) = temp_name(dest, n) else {
            return Err(OutputError { path: dest.to_path_buf(), reason: "cannot write: not a file name".into() });
        };
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(f) => return Ok((f, temp)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(OutputError::io(dest, "cannot write", &e)),
        }
    }
    let e = last.unwrap_or_else(|| io::Error::other("no free temporary name"));
    Err(OutputError::io(dest, "cannot write", &e))
}

/// Writes `dest` whole through `write`: temporary file, then rename.
pub fn write_with(dest: &Path, write: impl FnOnce(&mut dyn Write) -> io::Result<()>) -> Result<(), OutputError> {
    Staged::write(dest, write)?.commit()
}

/// Writes `contents` to `dest` whole: temporary file, then rename.
pub fn write_file(dest: &Path, contents: &[u8]) -> Result<(), OutputError> {
    Staged::bytes(dest, contents)?.commit()
}

/// Creates the output folder `dir` (and its parents) if missing, then
/// removes the result files `names` of an earlier run in it and our
/// temporary files for them. `dir` may itself be a symbolic link to a
/// folder. See the [module documentation](self) for what is removed.
pub fn prepare_folder(dir: &Path, names: &[&str]) -> Result<(), OutputError> {
    std::fs::create_dir_all(dir).map_err(|e| OutputError::io(dir, "cannot create folder", &e))?;
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => return Err(OutputError { path: dir.to_path_buf(), reason: "is not a folder".into() }),
        Err(e) => return Err(OutputError::io(dir, "cannot create folder", &e)),
    }
    clear(dir, names)
}

/// Creates the folder `name` inside the output folder `parent` if missing
/// and prepares it as [`prepare_folder`] does, returning its path. A
/// symbolic link (or any non-folder) named `name` is refused, not
/// followed and not removed.
pub fn prepare_subfolder(parent: &Path, name: &str, names: &[&str]) -> Result<PathBuf, OutputError> {
    let dir = parent.join(name);
    match std::fs::symlink_metadata(&dir) {
        Ok(m) if m.file_type().is_symlink() => {
            return Err(OutputError {
                path: dir,
                reason: "is a symbolic link; offcrane does not write through links inside the output folder: \
                         remove it or choose another --out"
                    .into(),
            })
        }
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(OutputError {
                path: dir,
                reason: "exists and is not a folder: remove it or choose another --out".into(),
            })
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            std::fs::create_dir(&dir).map_err(|e| OutputError::io(&dir, "cannot create folder", &e))?;
        }
        Err(e) => return Err(OutputError::io(&dir, "cannot read", &e)),
    }
    clear(&dir, names)?;
    Ok(dir)
}

/// Removes the files `names` in `dir` when they are regular files or
/// symbolic links, and our temporary files for them. Anything else under
/// one of the names is refused before anything is removed.
fn clear(dir: &Path, names: &[&str]) -> Result<(), OutputError> {
    let mut remove = Vec::new();
    for name in names {
        let path = dir.join(name);
        match std::fs::symlink_metadata(&path) {
            Ok(m) if m.file_type().is_symlink() || m.is_file() => remove.push(path),
            Ok(m) => {
                let what = if m.is_dir() { "a folder" } else { "not a regular file" };
                return Err(OutputError {
                    path,
                    reason: format!(
                        "is {what}, where offcrane writes a result file: remove it or choose another --out"
                    ),
                });
            }
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(OutputError::io(&path, "cannot read", &e)),
        }
    }
    let entries = std::fs::read_dir(dir).map_err(|e| OutputError::io(dir, "cannot read folder", &e))?;
    for entry in entries {
        let entry = entry.map_err(|e| OutputError::io(dir, "cannot read folder", &e))?;
        let file_name = entry.file_name();
        let Some(file_name) = file_name.to_str() else { continue };
        if names.iter().any(|n| is_temp_of(file_name, n)) {
            let kind = entry.file_type().map_err(|e| OutputError::io(&entry.path(), "cannot read", &e))?;
            if kind.is_file() || kind.is_symlink() {
                remove.push(entry.path());
            }
        }
    }
    for path in remove {
        match std::fs::remove_file(&path) {
            Ok(()) => {}
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(OutputError::io(&path, "cannot remove the earlier result", &e)),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("offcrane-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> =
            std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
        v.sort();
        v
    }

    #[test]
    fn temp_names_are_hidden_beside_the_file_and_recognised() {
        let t = temp_name(Path::new("out/run/summary.json"), 7).unwrap();
        let name = t.file_name().unwrap().to_str().unwrap().to_string();
        assert_eq!(t.parent(), Some(Path::new("out/run")));
        assert_eq!(name, format!(".summary.json.offcrane-tmp-{}-7", std::process::id()));
        assert!(is_temp_of(&name, "summary.json"));
        assert!(!is_temp_of(&name, "timeseries.csv"));
        assert!(!is_temp_of(".summary.json.offcrane-tmp-", "summary.json"));
        assert!(!is_temp_of(".summary.json.offcrane-tmp-12-x", "summary.json"));
        assert!(!is_temp_of("summary.json", "summary.json"));
    }

    #[test]
    fn a_written_file_is_whole_and_no_temporary_file_remains() {
        let d = scratch("whole");
        write_file(&d.join("a.txt"), b"first").unwrap();
        write_file(&d.join("a.txt"), b"second").unwrap();
        assert_eq!(std::fs::read(d.join("a.txt")).unwrap(), b"second");
        assert_eq!(listing(&d), ["a.txt"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[test]
    fn a_failed_write_leaves_the_earlier_file_and_no_temporary_file() {
        let d = scratch("failed");
        write_file(&d.join("a.txt"), b"earlier").unwrap();
        let e = write_with(&d.join("a.txt"), |w| {
            w.write_all(b"half")?;
            Err(io::Error::other("disk on fire"))
        })
        .unwrap_err();
        assert!(e.to_string().contains("a.txt: cannot write: disk on fire"), "{e}");
        assert_eq!(std::fs::read(d.join("a.txt")).unwrap(), b"earlier");
        assert_eq!(listing(&d), ["a.txt"]);
        // A staged file that is never committed leaves nothing.
        let staged = Staged::bytes(&d.join("b.txt"), b"never").unwrap();
        assert_eq!(listing(&d).len(), 2);
        drop(staged);
        assert_eq!(listing(&d), ["a.txt"]);
        let _ = std::fs::remove_dir_all(&d);
    }

    #[cfg(unix)]
    #[test]
    fn writing_onto_a_symlink_replaces_the_link_not_its_target() {
        let d = scratch("link");
        let outside = scratch("link-outside");
        let target = outside.join("precious.txt");
        std::fs::write(&target, b"precious").unwrap();
        std::os::unix::fs::symlink(&target, d.join("timeseries.csv")).unwrap();
        write_file(&d.join("timeseries.csv"), b"t_s\n").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"precious");
        let m = std::fs::symlink_metadata(d.join("timeseries.csv")).unwrap();
        assert!(m.is_file() && !m.file_type().is_symlink());
        // A symlink planted at the temporary name is not followed either.
        let n = COUNTER.load(Ordering::Relaxed);
        for k in n..n + 3 {
            std::os::unix::fs::symlink(&target, temp_name(&d.join("x.csv"), k).unwrap()).unwrap();
        }
        write_file(&d.join("x.csv"), b"x").unwrap();
        assert_eq!(std::fs::read(&target).unwrap(), b"precious");
        let _ = std::fs::remove_dir_all(&d);
        let _ = std::fs::remove_dir_all(&outside);
    }

    #[cfg(unix)]
    #[test]
    fn preparing_removes_only_the_named_results_links_and_our_temporaries() {
        let d = scratch("prepare");
        let outside = scratch("prepare-outside");
        std::fs::write(outside.join("target.txt"), b"keep").unwrap();
        for f in ["timeseries.csv", "notes.txt", ".summary.json.offcrane-tmp-99-3", ".notes.txt.offcrane-tmp-1-1"] {
            std::fs::write(d.join(f), b"old").unwrap();
        }
        std::os::unix::fs::symlink(outside.join("target.txt"), d.join("summary.json")).unwrap();
        prepare_folder(&d, &RUN_FILES).unwrap();
        assert_eq!(listing(&d), [".notes.txt.offcrane-tmp-1-1", "notes.txt"]);
        assert_eq!(std::fs::read(outside.join("target.txt")).unwrap(), b"keep");
        // A folder under a result's name is refused, and nothing is removed.
        std::fs::write(d.join("timeseries.csv"), b"old").unwrap();
        std::fs::create_dir(d.join("summary.json")).unwrap();
        let e = prepare_folder(&d, &RUN_FILES).unwrap_err();
        assert!(e.to_string().contains("summary.json: is a folder"), "{e}");
        assert!(d.join("timeseries.csv").exists());
        let _ = std::fs::remove_dir_all(&d);
        let _ = std::fs::remove_dir_all(&outside);
    }

    #[cfg(unix)]
    #[test]
    fn a_symlinked_subfolder_is_refused_not_followed() {
        let d = scratch("sub");
        let outside = scratch("sub-outside");
        std::fs::write(outside.join("summary.json"), b"keep").unwrap();
        std::os::unix::fs::symlink(&outside, d.join("lc1-sa")).unwrap();
        let e = prepare_subfolder(&d, "lc1-sa", &RUN_FILES).unwrap_err();
        assert!(e.to_string().contains("lc1-sa: is a symbolic link"), "{e}");
        assert_eq!(std::fs::read(outside.join("summary.json")).unwrap(), b"keep");
        let made = prepare_subfolder(&d, "lc2-sa", &RUN_FILES).unwrap();
        assert!(std::fs::symlink_metadata(made).unwrap().is_dir());
        let _ = std::fs::remove_dir_all(&d);
        let _ = std::fs::remove_dir_all(&outside);
    }
}

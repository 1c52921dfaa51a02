//! Writing outputs so that a reader never sees half a file or a mix of two runs: files are
//! written into a hidden staging folder beside the target, flushed to disk, and the staging
//! folder is renamed into place (rename is atomic on POSIX file systems within one folder).
//!
//! Temporaries carry wingrange's marker and the writer's process id (`.<name>.tmp-wingrange-
//! <pid>`), so the clean-up at start-up removes only wingrange's own leftovers, and only those
//! of processes that have ended.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Marker of a temporary being written, `.<name>.tmp-wingrange-<pid>`.
const TEMPORARY_MARKER: &str = ".tmp-wingrange-";
/// Marker of a replaced report folder being removed, `.<name>.old-wingrange-<pid>`.
const REPLACED_MARKER: &str = ".old-wingrange-";

/// A hidden sibling of `path` carrying `marker` and this process's id.
fn sibling(path: &Path, marker: &str) -> PathBuf {
    let dir = path.parent().unwrap_or(Path::new("."));
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "output".into());
    dir.join(format!(".{name}{marker}{}", std::process::id()))
}

/// The outputs written while a [`DurableBatch`] is open, made durable when it closes; `None`
/// when no batch is open (each file is then flushed as it is written).
static PENDING: Mutex<Option<Vec<PathBuf>>> = Mutex::new(None);

/// One flush to disk for all of a run's outputs instead of one per file: while the batch is
/// open, files are still written to a staging name and renamed into place (a reader never
/// sees half a file), but their flush to disk (`fsync`) is deferred to [`DurableBatch::finish`],
/// which flushes every file and folder written, back to back, once the run's writing is done.
/// The flushes after the first find little left to write, so a run pays about one disk
/// round trip instead of one per file. A crash before `finish` can leave that run's files
/// incomplete on disk; the next run replaces them.
#[derive(Debug)]
pub struct DurableBatch {
    open: bool,
}

/// Open a batch (see [`DurableBatch`]).
pub fn defer_durability() -> DurableBatch {
    *pending() = Some(Vec::new());
    DurableBatch { open: true }
}

fn pending() -> std::sync::MutexGuard<'static, Option<Vec<PathBuf>>> {
    PENDING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl DurableBatch {
    /// Flush every output written since the batch opened, and close it.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.open = false;
        flush_pending()
    }
}

impl Drop for DurableBatch {
    /// A batch dropped unfinished (an early return) still flushes what it wrote.
    fn drop(&mut self) {
        if self.open {
            let _ = flush_pending();
        }
    }
}

/// Flush the files and folders the open batch noted (each once), then their folders, and
/// close the batch.
fn flush_pending() -> std::io::Result<()> {
    let written: std::collections::BTreeSet<PathBuf> =
        pending().take().unwrap_or_default().into_iter().collect();
    let mut folders = std::collections::BTreeSet::new();
    for path in written {
        if path.is_dir() {
            for entry in fs::read_dir(&path)? {
                sync_file(&entry?.path())?;
            }
            folders.insert(path.clone());
        } else {
            sync_file(&path)?;
        }
        folders.insert(path.parent().unwrap_or(Path::new(".")).to_path_buf());
    }
    folders.iter().try_for_each(|f| sync_folder(f))
}

/// Flush one file; a file removed since it was written has nothing left to flush.
fn sync_file(path: &Path) -> std::io::Result<()> {
    match fs::File::open(path) {
        Ok(f) => f.sync_all(),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
    }
}

/// Flush a folder's entries (the names renamed into it). Where a folder cannot be opened as
/// a file (not on POSIX systems), there is nothing to flush.
fn sync_folder(folder: &Path) -> std::io::Result<()> {
    match fs::File::open(folder) {
        Ok(f) => f.sync_all().or(Ok(())),
        Err(_) => Ok(()),
    }
}

/// Flush `file` now, or note `target` (where it will be renamed to) for the open batch.
fn sync_or_defer(file: &fs::File, target: &Path) -> std::io::Result<()> {
    if let Some(list) = pending().as_mut() {
        list.push(target.to_path_buf());
        return Ok(());
    }
    file.sync_all()
}

fn write_synced(path: &Path, bytes: &[u8], target: &Path) -> std::io::Result<()> {
    let mut file = fs::File::create(path)?;
    file.write_all(bytes)?;
    sync_or_defer(&file, target)
}

/// Write `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    fs::create_dir_all(path.parent().unwrap_or(Path::new(".")))?;
    let temp = sibling(path, TEMPORARY_MARKER);
    let result = write_synced(&temp, bytes, path).and_then(|()| fs::rename(&temp, path));
    if result.is_err() {
        let _ = fs::remove_file(&temp);
    }
    result
}

/// Replace the folder `dir` whole by one holding exactly `files` (name, contents): a reader
/// sees the previous folder or the new one, never a mix (for an instant, between two renames,
/// neither).
pub fn replace_folder(dir: &Path, files: &[(&str, &[u8])]) -> std::io::Result<()> {
    replace_folder_with(dir, |staging| {
        for (name, bytes) in files {
            write_synced(&staging.join(name), bytes, dir)?;
        }
        Ok(())
    })
}

/// [`replace_folder`], the new folder's files written by `fill` into the staging folder it
/// is given (a study streams its rows there). Files `fill` writes must be synced by it.
pub fn replace_folder_with(
    dir: &Path,
    fill: impl FnOnce(&Path) -> std::io::Result<()>,
) -> std::io::Result<()> {
    fs::create_dir_all(dir.parent().unwrap_or(Path::new(".")))?;
    let staging = sibling(dir, TEMPORARY_MARKER);
    let result = (|| {
        remove_any(&staging)?;
        fs::create_dir(&staging)?;
        fill(&staging)?;
        if fs::symlink_metadata(dir).is_ok() {
            let replaced = sibling(dir, REPLACED_MARKER);
            remove_any(&replaced)?;
            fs::rename(dir, &replaced)?;
            fs::rename(&staging, dir)?;
            remove_any(&replaced)
        } else {
            fs::rename(&staging, dir)
        }
    })();
    if result.is_err() {
        let _ = remove_any(&staging);
    }
    result
}

/// Remove `path`, a file or a folder, if it exists.
fn remove_any(path: &Path) -> std::io::Result<()> {
    match fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => fs::remove_dir_all(path),
        Ok(_) => fs::remove_file(path),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(e),
    }
}

/// The process id in a wingrange temporary's name, `None` for any other name.
fn writer_of(name: &str) -> Option<u32> {
    let rest = name.strip_prefix('.')?;
    [TEMPORARY_MARKER, REPLACED_MARKER]
        .iter()
        .find_map(|marker| {
            let (_, pid) = rest.rsplit_once(marker)?;
            pid.parse()
                .ok()
                .filter(|_| pid.bytes().all(|b| b.is_ascii_digit()))
        })
}

/// Whether process `pid` is running. Where that cannot be known (no `/proc`), it is taken to
/// be running, so nothing is removed.
fn alive(pid: u32) -> bool {
    if pid == std::process::id() {
        return false; // this run has written nothing yet: a leftover of an earlier process
    }
    let proc = Path::new("/proc");
    !proc.join("self").exists() || proc.join(pid.to_string()).exists()
}

/// Remove wingrange's temporaries left under `reports` (in it and in its report folders) by
/// runs that were killed; files wingrange did not write, and temporaries of live runs, stay.
pub fn remove_stale_temporaries(reports: &Path) {
    let stale = |entry: &fs::DirEntry| {
        let name = entry.file_name().to_string_lossy().into_owned();
        writer_of(&name).is_some_and(|pid| !alive(pid))
    };
    let Ok(entries) = fs::read_dir(reports) else {
        return;
    };
    for entry in entries.flatten() {
        if stale(&entry) {
            let _ = remove_any(&entry.path());
            continue;
        }
        if !entry.file_type().is_ok_and(|t| t.is_dir()) {
            continue;
        }
        let Ok(files) = fs::read_dir(entry.path()) else {
            continue;
        };
        for file in files.flatten() {
            if stale(&file) {
                let _ = remove_any(&file.path());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("wingrange-{tag}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn replaces_the_file_and_leaves_no_temporary() {
        let dir = scratch("atomic");
        let target = dir.join("summary.json");
        write_atomic(&target, b"one").unwrap();
        write_atomic(&target, b"two").unwrap();
        assert_eq!(fs::read(&target).unwrap(), b"two");
        let leftovers = fs::read_dir(&dir).unwrap().count();
        assert_eq!(leftovers, 1);
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_batch_defers_the_flush_and_closes() {
        let dir = scratch("batch");
        let batch = defer_durability();
        write_atomic(&dir.join("a.json"), b"a").unwrap();
        replace_folder(&dir.join("scenario"), &[("summary.json", b"{}")]).unwrap();
        assert!(pending().as_ref().is_some_and(|p| !p.is_empty()));
        batch.finish().unwrap();
        assert!(pending().is_none(), "the batch is still open");
        assert_eq!(fs::read(dir.join("a.json")).unwrap(), b"a");
        assert_eq!(fs::read(dir.join("scenario/summary.json")).unwrap(), b"{}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn a_folder_is_replaced_whole() {
        let dir = scratch("folder");
        let report = dir.join("scenario");
        replace_folder(&report, &[("a.csv", b"1"), ("summary.json", b"{}")]).unwrap();
        replace_folder(&report, &[("summary.json", b"{\"failed\": true}")]).unwrap();
        let names: Vec<String> = fs::read_dir(&report)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        assert_eq!(names, ["summary.json"]);
        assert_eq!(
            fs::read_dir(&dir).unwrap().count(),
            1,
            "a temporary is left"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn only_wingrange_temporaries_of_ended_processes_are_removed() {
        let dir = scratch("stale");
        let folder = dir.join("scenario");
        fs::create_dir_all(&folder).unwrap();
        // No process has the id u32::MAX (Linux's pid_max is at most 2^22); 1 is always running.
        let names = [
            ".summary.json.tmp-wingrange-4294967295",
            ".summary.json.tmp-wingrange-1",
            ".notes.tmp-12",
            ".summary.json.tmp-wingrange-12x",
        ];
        for name in names {
            fs::write(folder.join(name), b"x").unwrap();
        }
        fs::create_dir_all(dir.join(".scenario.tmp-wingrange-4294967295")).unwrap();
        remove_stale_temporaries(&dir);
        let mut left: Vec<String> = fs::read_dir(&folder)
            .unwrap()
            .flatten()
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        if Path::new("/proc/self").exists() {
            assert_eq!(left, [names[2], names[1], names[3]]);
            assert!(!dir.join(".scenario.tmp-wingrange-4294967295").exists());
        }
        fs::remove_dir_all(&dir).unwrap();
    }
}

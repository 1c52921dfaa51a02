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
use std::sync::mpsc::{SyncSender, sync_channel};
use std::thread::JoinHandle;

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

/// How many written files may wait for the flusher thread before a writer waits for it (each
/// waiting file holds an open file descriptor).
const QUEUE: usize = 64;

/// The open batch, `None` when no batch is open (each file is then flushed as it is
/// written).
static PENDING: Mutex<Option<Batch>> = Mutex::new(None);

/// An open [`DurableBatch`]: the queue of written files to its flusher thread, and where each
/// file went (a file, or a report folder renamed into place), whose folders are flushed when
/// the batch closes.
struct Batch {
    queue: SyncSender<fs::File>,
    flusher: JoinHandle<std::io::Result<()>>,
    targets: Vec<PathBuf>,
}

/// One flush to disk per run instead of one wait per file: while the batch is open, files
/// are still written to a staging name and renamed into place (a reader never sees half a
/// file), but their flush to disk (`fsync`) is handed to a flusher thread, which flushes
/// each written file (by its open handle, so the rename does not matter) while the run goes
/// on computing the next report; the disk's writing overlaps the run's computing instead of
/// following it. [`DurableBatch::finish`] waits for the flusher, then flushes the folders the
/// files were renamed into. A crash before `finish` can leave that run's files incomplete on
/// disk; the next run replaces them.
#[derive(Debug)]
pub struct DurableBatch {
    open: bool,
}

/// Open a batch (see [`DurableBatch`]). Where no thread can be started, files are flushed as
/// they are written.
pub fn defer_durability() -> DurableBatch {
    let _ = flush_pending(); // a batch left open before is closed first
    let (queue, files) = sync_channel::<fs::File>(QUEUE);
    let flusher = std::thread::Builder::new()
        .name("wingrange-flush".into())
        .spawn(move || {
            let mut first = Ok(());
            for file in files {
                let flushed = file.sync_all();
                if first.is_ok() {
                    first = flushed;
                }
            }
            first
        });
    if let Ok(flusher) = flusher {
        *pending() = Some(Batch {
            queue,
            flusher,
            targets: Vec::new(),
        });
    }
    DurableBatch { open: true }
}

fn pending() -> std::sync::MutexGuard<'static, Option<Batch>> {
    PENDING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

impl DurableBatch {
    /// Wait for every output written since the batch opened to be flushed, flush their
    /// folders, and close the batch.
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

/// Close the open batch, if any: wait for its flusher, then flush the folders its files were
/// renamed into (a report folder itself and the folder holding it; a file's folder). Returns
/// the first error.
fn flush_pending() -> std::io::Result<()> {
    let Some(batch) = pending().take() else {
        return Ok(());
    };
    drop(batch.queue); // the flusher ends when the queue is empty
    let flushed = batch
        .flusher
        .join()
        .unwrap_or_else(|_| Err(std::io::Error::other("the flushing thread failed")));
    let mut folders = std::collections::BTreeSet::new();
    for path in batch.targets {
        if path.is_dir() {
            folders.insert(path.clone());
        }
        folders.insert(path.parent().unwrap_or(Path::new(".")).to_path_buf());
    }
    flushed?;
    folders.iter().try_for_each(|f| sync_folder(f))
}

/// Flush a folder's entries (the names renamed into it). Where a folder cannot be opened as
/// a file (not on POSIX systems), there is nothing to flush.
fn sync_folder(folder: &Path) -> std::io::Result<()> {
    match fs::File::open(folder) {
        Ok(f) => f.sync_all().or(Ok(())),
        Err(_) => Ok(()),
    }
}

/// Flush `file` now, or hand it to the open batch's flusher, noting `target` (where it will
/// be renamed to, or the folder it will be renamed with) for the batch's folder flush.
fn sync_or_defer(file: fs::File, target: &Path) -> std::io::Result<()> {
    let queue = pending().as_mut().map(|batch| {
        batch.targets.push(target.to_path_buf());
        batch.queue.clone()
    });
    match queue {
        // Waits while the queue is full; a flusher that has ended leaves the flush here.
        Some(queue) => queue.send(file).or_else(|unsent| unsent.0.sync_all()),
        None => file.sync_all(),
    }
}

fn write_synced(path: &Path, bytes: &[u8], target: &Path) -> std::io::Result<()> {
    let mut file = fs::File::create(path)?;
    file.write_all(bytes)?;
    sync_or_defer(file, target)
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
        assert!(pending().as_ref().is_some_and(|p| !p.targets.is_empty()));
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

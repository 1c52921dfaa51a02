//! A study's input files, each read from disk once and shared by all its members.
//!
//! Without it every member of a study read its scenario, vehicle and propulsion files from
//! disk again, and parsed each into the overrides' tree of nodes, before the overrides
//! edited the texts, and resolved each included file's path on disk: 0.29 ms of a 0.70 ms
//! member load in the Fig. 24 Monte Carlo (divan `monte_carlo_fig24_member_load`). Reading
//! once also gives every member the same texts, however the files change on disk while the
//! study runs.

use super::overrides::{Node, tree};
use super::{InputError, read_text};
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock};

/// One file as read: its text (or why it could not be read) and, parsed when first asked,
/// the tree of that text.
#[derive(Debug)]
pub struct Source {
    pub text: Result<String, InputError>,
    tree: OnceLock<Option<Node>>,
}

impl Source {
    /// `file` read from disk now.
    pub fn read(file: &Path) -> Source {
        Source {
            text: read_text(file),
            tree: OnceLock::new(),
        }
    }

    /// The tree of the text (`None` when it was not read or is not YAML).
    pub(super) fn tree(&self) -> Option<&Node> {
        let text = self.text.as_ref().ok()?;
        self.tree.get_or_init(|| tree(text)).as_ref()
    }
}

/// The files read so far, by the path the loader resolved, and where each named file
/// really is. Shared between threads: two threads asking for a file not yet read may both
/// read it, but the first copy stored is the one both use, and every later member.
#[derive(Default)]
pub struct ReadOnce {
    files: Mutex<BTreeMap<PathBuf, Arc<Source>>>,
    real_paths: Mutex<BTreeMap<PathBuf, Option<PathBuf>>>,
}

/// The value of `key` in `map`, computed by `compute` the first time.
fn memo<V: Clone>(map: &Mutex<BTreeMap<PathBuf, V>>, key: &Path, compute: impl FnOnce() -> V) -> V {
    let lock = || map.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
    if let Some(known) = lock().get(key) {
        return known.clone();
    }
    let computed = compute();
    lock().entry(key.to_path_buf()).or_insert(computed).clone()
}

impl ReadOnce {
    /// `file` as first read.
    pub fn source(&self, file: &Path) -> Arc<Source> {
        memo(&self.files, file, || Arc::new(Source::read(file)))
    }
}

/// Where the file `target` really is (its symbolic links resolved), or `None` when it is
/// not a file; from `files` when given (asked of the disk once), else from disk.
pub fn real_file(files: Option<&ReadOnce>, target: &Path) -> Option<PathBuf> {
    let ask = || {
        (target.is_file()).then(|| {
            target
                .canonicalize()
                .unwrap_or_else(|_| target.to_path_buf())
        })
    };
    match files {
        Some(files) => memo(&files.real_paths, target, ask),
        None => ask(),
    }
}

/// The text of `file`: from `files` when given, else from disk.
pub fn text_of(files: Option<&ReadOnce>, file: &Path) -> Result<String, InputError> {
    match files {
        Some(files) => files.source(file).text.clone(),
        None => read_text(file),
    }
}

impl fmt::Debug for ReadOnce {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let files = self.files.lock().unwrap_or_else(|p| p.into_inner());
        f.debug_struct("ReadOnce")
            .field("files", &files.keys().collect::<Vec<_>>())
            .finish()
    }
}

/// Two caches are equal when they are the same cache (so are two `LoadOptions`).
impl PartialEq for ReadOnce {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self, other)
    }
}

impl Eq for ReadOnce {}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::LoadOptions;
    use crate::scenario::overrides::{FieldPath, Override, load_with_overrides};

    fn overrides(sets: &[(&str, &str)]) -> Vec<Override> {
        (sets.iter())
            .map(|(p, v)| {
                let path = FieldPath::parse(p).expect("path");
                Override::new(path, v, format!("set {p}")).expect("override")
            })
            .collect()
    }

    /// Members loaded from the files read once are the members read from disk: the same
    /// scenario, or the same diagnostics, whether the overrides keep the texts' structure
    /// (the trees parsed once serve) or change it, rename an included file, or are refused.
    #[test]
    fn members_read_once_are_the_members_read_from_disk() {
        let file = Path::new("scenarios/thesis/study/monte-carlo-fig24.yaml");
        let disk = LoadOptions::default();
        let once = disk.reading_once();
        let members: [&[(&str, &str)]; 6] = [
            &[
                ("phases[1].turn_to", "60 deg"),
                ("phases[1].guidance.constant_flight_path_angle", "60 deg"),
                ("vehicle.mass.structure", "4100 lb"),
                ("propulsion.segments[0].burn_rate", "265 lb/s"),
            ],
            &[
                ("vehicle.mass.structure", "3900 lb"),
                ("vehicle.wing.area", "30 ft^2"),
            ],
            &[
                ("vehicle", "../../vehicles/config-b.yaml"),
                ("vehicle.mass.structure", "3777 lb"),
            ],
            &[
                (
                    "phases[2].guidance",
                    "{ max_lift_drag: { max_load_factor: 5 } }",
                ),
                ("vehicle.mass.structure", "4200 lb"),
            ],
            &[("vehicle.mass.structure", "12 s")],
            &[
                ("vehicle.wing.nothing", "1 ft"),
                ("phases[9].turn_to", "1 deg"),
            ],
        ];
        for (k, sets) in members.iter().enumerate() {
            let os = overrides(sets);
            let shown = |r: Result<crate::scenario::Scenario, InputError>| format!("{r:?}");
            let from_disk = shown(load_with_overrides(file, &disk, &os));
            let read_once = shown(load_with_overrides(file, &once, &os));
            assert_eq!(from_disk, read_once, "member {k}");
            assert_eq!(
                from_disk.starts_with("Ok"),
                k < 4,
                "member {k}: {from_disk}"
            );
        }
        // The renamed vehicle takes the override of its field, not the file it replaced.
        let renamed = load_with_overrides(file, &once, &overrides(members[2])).expect("loads");
        let vehicle = renamed.vehicle;
        assert!(vehicle.name.contains('B'), "{}", vehicle.name);
        assert!((vehicle.structure_kg - 3777.0 * 0.45359237).abs() < 1e-9);
    }

    #[test]
    fn a_file_is_read_once_and_its_real_path_asked_once() {
        let files = ReadOnce::default();
        let file = Path::new("scenarios/propulsion/case-i.yaml");
        assert!(Arc::ptr_eq(&files.source(file), &files.source(file)));
        assert!(files.source(file).tree().is_some());
        let missing = Path::new("scenarios/propulsion/no-such-file.yaml");
        assert!(files.source(missing).text.is_err());
        assert!(files.source(missing).tree().is_none());
        assert_eq!(real_file(Some(&files), missing), None);
        let real = real_file(Some(&files), file);
        assert_eq!(real, real_file(None, file));
        assert!(real.is_some_and(|r| r.is_absolute()));
    }
}

//! Shards: the k-th of n contiguous, deterministic slices of a study's members, run apart
//! (a cluster's job array) and merged into the files a single run writes.

use super::Study;
use serde_json::json;
use std::path::{Path, PathBuf};

/// Shard `k` of `n` (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

/// Most shards a study may be split into.
pub const MAX_SHARDS: usize = 1_000_000;

impl Shard {
    /// Parse `K/N` with 1 <= K <= N.
    pub fn parse(text: &str) -> Result<Self, String> {
        let bad = || {
            format!(
                "--shard '{}': write K/N with 1 <= K <= N <= {MAX_SHARDS}, e.g. --shard 2/4",
                crate::text::bounded(&crate::text::escape_controls(text), 40)
            )
        };
        let (k, n) = text.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if k == 0 || k > n || n > MAX_SHARDS {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    /// Members [first, last) of this shard among `members`.
    pub fn slice(&self, members: usize) -> (usize, usize) {
        let at = |j: usize| (j as u128 * members as u128 / self.n as u128) as usize;
        (at(self.k - 1), at(self.k))
    }

    /// The shard's report folder, beside the study's.
    pub fn folder(&self, study: &str) -> String {
        format!("{study}.shard-{}-of-{}", self.k, self.n)
    }
}

/// `shard.json`: which study, which slice.
pub fn description(study: &Study, sh: Shard, first: usize, last: usize) -> Vec<u8> {
    let v = json!({
        "study": study.name,
        "scenario": study.file.display().to_string(),
        "shard": sh.k,
        "of": sh.n,
        "members": study.members,
        "first_member": first,
        "end_member": last,
    });
    let mut text = serde_json::to_string_pretty(&v).unwrap_or_default();
    text.push('\n');
    text.into_bytes()
}

/// The shard folders of `study` under `reports`, in order; an error names a missing shard,
/// shards of different splits, or a shard of another version of the study.
pub fn find(study: &Study, reports: &Path) -> Result<Vec<PathBuf>, String> {
    let found = listed(study, reports)?;
    complete(study, reports, &found)?;
    for (s, path) in &found {
        current(study, *s, path)?;
    }
    Ok(found.into_iter().map(|(_, p)| p).collect())
}

/// The shard folders of `study` in `reports`, by split and index.
fn listed(study: &Study, reports: &Path) -> Result<Vec<(Shard, PathBuf)>, String> {
    let prefix = format!("{}.shard-", study.name);
    let entries = std::fs::read_dir(reports).map_err(|e| {
        format!(
            "{}: {}",
            reports.display(),
            crate::files::plain_io_error(&e)
        )
    })?;
    let mut found: Vec<(Shard, PathBuf)> = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = name.strip_prefix(&prefix) else {
            continue;
        };
        let Some((k, n)) = rest.split_once("-of-") else {
            continue;
        };
        if let (Ok(k), Ok(n)) = (k.parse(), n.parse()) {
            found.push((Shard { k, n }, entry.path()));
        }
    }
    if found.is_empty() {
        return Err(format!(
            "no shard of study {} in {} (run it with --shard K/N first)",
            study.name,
            reports.display()
        ));
    }
    found.sort_by_key(|(s, _)| (s.n, s.k));
    Ok(found)
}

/// Refuse shards of different splits, or a split with a shard missing.
fn complete(study: &Study, reports: &Path, found: &[(Shard, PathBuf)]) -> Result<(), String> {
    let splits: std::collections::BTreeSet<usize> = found.iter().map(|(s, _)| s.n).collect();
    if splits.len() > 1 {
        let shown: Vec<String> = found
            .iter()
            .map(|(s, p)| format!("{}/{} ({})", s.k, s.n, p.display()))
            .collect();
        return Err(format!(
            "study {}: shards of different splits: {}; remove the stale ones",
            study.name,
            shown.join(", ")
        ));
    }
    let n = found[0].0.n;
    let missing: Vec<String> = (1..=n)
        .filter(|k| !found.iter().any(|(s, _)| s.k == *k))
        .map(|k| {
            format!(
                "{k}/{n} ({})",
                reports.join(Shard { k, n }.folder(&study.name)).display()
            )
        })
        .collect();
    if !missing.is_empty() {
        return Err(format!(
            "study {}: shard {} {} missing",
            study.name,
            missing.join(", "),
            if missing.len() > 1 { "are" } else { "is" }
        ));
    }
    Ok(())
}

/// Refuse a shard whose `shard.json` was written by another version of `study`.
fn current(study: &Study, s: Shard, path: &Path) -> Result<(), String> {
    let text = std::fs::read_to_string(path.join("shard.json"))
        .map_err(|e| format!("{}: {}", path.display(), crate::files::plain_io_error(&e)))?;
    let v: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    let (first, last) = s.slice(study.members);
    let ok = v["members"] == json!(study.members)
        && v["first_member"] == json!(first)
        && v["end_member"] == json!(last)
        && v["study"] == json!(study.name);
    if !ok {
        return Err(format!(
            "{}: this shard was run from another version of study {} ({} members now)",
            path.display(),
            study.name,
            study.members
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slices_cover_the_members_once() {
        for members in [0, 1, 7, 36, 1000] {
            for n in 1..9 {
                let mut next = 0;
                for k in 1..=n {
                    let (a, b) = Shard { k, n }.slice(members);
                    assert_eq!(a, next);
                    next = b;
                }
                assert_eq!(next, members);
            }
        }
        assert!(Shard::parse("0/4").is_err());
        assert!(Shard::parse("5/4").is_err());
        assert!(Shard::parse("x").is_err());
        assert_eq!(Shard::parse("2/4"), Ok(Shard { k: 2, n: 4 }));
    }
}

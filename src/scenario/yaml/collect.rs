//! Reading a file on past its errors: each error is reported, an edit of the text gets past
//! it (`super::recover`) and the text is read again, until it reads, an error cannot be got
//! past, or a bound is reached. The diagnostics are placed in the file as written (columns
//! mapped back over the placeholders, list indices over the items set aside) and sorted in
//! the order of the file.

use super::recover::{self, Placeholder, Work};
use super::{Failure, parse_once, snippet};
use crate::scenario::diagnostic::{Diagnostic, Note};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Most errors reported from one file before the reading stops.
pub(super) const MAX_VALUE_ERRORS: usize = 50;

/// Largest file read again after an error, bytes (a hand-written scenario is a few
/// kilobytes); a larger file stops at its first error.
pub(super) const MAX_REREAD_BYTES: usize = 256 * 1024;

/// What one reading of a file found: the value, when the text (as edited past its errors)
/// reads, and every error, in the order of the file.
pub struct Collected<T> {
    pub value: Option<T>,
    pub diagnostics: Vec<Diagnostic>,
    /// Every edit set aside a key no file has (or there was none): the value is the file's
    /// as written, and its semantic problems are the file's own.
    pub meaning_kept: bool,
}

/// The edits made so far to read on, to map places back to the text as written.
#[derive(Default)]
struct Edits {
    placeholders: Vec<Placeholder>,
    removed_items: Vec<(String, usize)>,
    /// What the edits may have caused later (see `recover::Edit::caused`).
    caused: Vec<(String, Vec<String>)>,
}

impl Edits {
    /// The column in the original text of `column` on `line` of the edited text.
    fn original_column(&self, line: u64, column: u64) -> u64 {
        self.placeholders.iter().rev().fold(column, |c, e| {
            if e.line == line && c > e.column {
                c.saturating_add_signed(-e.delta)
            } else {
                c
            }
        })
    }

    /// `path` in the file as written: an index of a list after an item set aside counts it
    /// (`phases[1]` is `phases[2]` when `phases[0]` was set aside).
    fn original_path(&self, path: &str) -> String {
        self.removed_items
            .iter()
            .rev()
            .fold(path.to_string(), |p, (list, index)| {
                let Some(rest) = p.strip_prefix(&format!("{list}[")) else {
                    return p;
                };
                let Some((n, tail)) = rest.split_once(']') else {
                    return p;
                };
                match n.parse::<usize>() {
                    Ok(n) if n >= *index => format!("{list}[{}]{tail}", n + 1),
                    _ => p,
                }
            })
    }
}

/// Read `text` (the contents of `file`) as a `T`, reporting every error that can be read
/// past (up to [`MAX_VALUE_ERRORS`], in files up to [`MAX_REREAD_BYTES`]).
pub fn collect<T: DeserializeOwned>(file: &Path, text: &str) -> Collected<T> {
    let mut found: Vec<Diagnostic> = Vec::new();
    let mut current = text.to_string();
    let mut edits = Edits::default();
    let mut meaning_kept = true;
    let mut work = Work {
        left: recover::MAX_RECOVERY_WORK,
    };
    let value = loop {
        let failure = match parse_once::<T>(&current) {
            Ok(value) => break Some(value),
            Err(failure) => failure,
        };
        // A problem an earlier edit caused (the key it set aside is missing after all) is
        // not the file's: it is not reported, only read past (or the reading stops).
        if !edits.caused.iter().any(|c| recover::caused_by(&failure, c)) {
            found.push(diagnostic(file, text, &failure, &edits));
        }
        if found.len() >= MAX_VALUE_ERRORS || text.len() > MAX_REREAD_BYTES {
            break None;
        }
        match recover::recover::<T>(&current, &failure, &mut work) {
            Some(edit) => {
                current = edit.text;
                edits.placeholders.push(edit.placeholder);
                edits.removed_items.extend(edit.removed_item);
                meaning_kept &= edit.keeps_meaning;
                edits.caused.extend(edit.caused);
            }
            None => break None,
        }
    };
    if value.is_none() {
        note_on_last(&mut found, Note::ReadingStops);
    }
    found.sort_by_key(|d| (d.line == 0, d.line, d.column));
    if value.is_some() && !meaning_kept {
        note_on_last(&mut found, Note::ValuesLeft);
    }
    Collected {
        value,
        diagnostics: found,
        meaning_kept,
    }
}

/// Put `note` on the last of `found`.
fn note_on_last(found: &mut [Diagnostic], note: Note) {
    if let Some(last) = found.last_mut() {
        last.note = Some(note);
    }
}

/// The diagnostic of `failure` in the text as written.
fn diagnostic(file: &Path, text: &str, failure: &Failure, edits: &Edits) -> Diagnostic {
    let path = edits.original_path(&failure.path);
    let mut d = Diagnostic::new(file, failure.location, &path, failure.message.clone());
    d.column = edits.original_column(d.line, d.column);
    d.snippet = snippet(text, d.line, d.column);
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::raw::ScenarioFile;

    /// The field paths and places of every diagnostic of `text` read as a scenario.
    fn places(text: &str) -> Vec<(String, u64, u64)> {
        let found = collect::<ScenarioFile>(Path::new("t.yaml"), text).diagnostics;
        found
            .into_iter()
            .map(|d| (d.path, d.line, d.column))
            .collect()
    }

    #[test]
    fn an_item_set_aside_keeps_the_later_items_paths() {
        let text = "vehicle: v.yaml\nphases:\n  - name: a\n    until: [ apogee ]\n  - name: b\n    guidance: verticle\n    until: [ apogee ]\n";
        let want = vec![
            ("phases[0]".to_string(), 3, 5),
            ("phases[1].guidance".to_string(), 6, 15),
        ];
        assert_eq!(places(text), want);
    }

    #[test]
    fn a_placeholder_moves_no_later_column() {
        let text = "vehicle: v.yaml\nsolver: { max_step: 5 fortnight, rtol: tight }\n";
        let want = vec![
            ("solver.max_step".to_string(), 2, 21),
            ("solver.rtol".to_string(), 2, 40),
        ];
        assert_eq!(places(text), want);
    }

    #[test]
    fn a_required_key_set_aside_is_not_reported_missing_later() {
        // `quantity` (required) is set aside when the unknown `colr` after it is found first;
        // its absence, found when the check's map ends, is the edit's doing.
        let check = "at: apogee, reference: 1 km, tolerance: 1 %, source: s";
        let text = format!(
            "vehicle: v.yaml\nexpect:\n  - {{ id: b, quantity: [range], colr: 1, {check} }}\n  - {{ id: c, quantity: rnage, {check} }}\n"
        );
        let text = text.as_str();
        let found: Vec<String> = places(text).into_iter().map(|p| p.0).collect();
        assert_eq!(
            found,
            ["expect[0].quantity", "expect[0].colr", "expect[1].quantity"]
        );
    }

    #[test]
    fn a_stand_in_that_raises_a_problem_of_its_own_is_not_kept() {
        // The crossing has no `crosses`: no stand-in for the altitude reads, and setting the
        // only key of the condition aside would leave a condition with no name.
        let text = "vehicle: v.yaml\nphases:\n  - { name: a, guidance: vertical, until: [ { altitude: 3 km } ] }\nexpect: 3\n";
        let found = places(text);
        assert_eq!(found.len(), 1, "{found:?}");
    }
}

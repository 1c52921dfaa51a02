//! Reading one YAML file into its raw serde structure, with the error's place and field path.
//!
//! serde-saphyr parses (duplicate keys are errors; alias expansion is budgeted) and
//! serde_path_to_error tracks the field path to the failing value.

mod collect;
mod extent;
mod recover;

pub use collect::Collected;

use super::diagnostic::{Diagnostic, InputError, Note};
use crate::files::{self, ReadError};
use serde::de::DeserializeOwned;
use std::path::Path;

/// Largest scenario or vehicle file accepted, bytes.
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// Read `file` and deserialize it as a `T`.
pub fn read_file<T: DeserializeOwned>(file: &Path) -> Result<T, InputError> {
    let text = read_text(file)?;
    parse_str(file, &text)
}

/// Read `file` as UTF-8 text, bounded by `MAX_FILE_BYTES`, with located errors.
pub fn read_text(file: &Path) -> Result<String, InputError> {
    let bytes = files::read_bounded(file, MAX_FILE_BYTES).map_err(|e| {
        let message = match e {
            ReadError::NotReadable(why) => format!("the file {why}"),
            ReadError::TooLarge {
                size: Some(size),
                limit,
            } => format!("the file is {size} bytes; the limit is {limit}"),
            ReadError::TooLarge { size: None, limit } => {
                format!("the file is more than {limit} bytes; the limit is {limit}")
            }
        };
        Diagnostic::new(file, None, "", message)
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let offset = e.utf8_error().valid_up_to();
        let before = &e.as_bytes()[..offset];
        let line = 1 + before.iter().filter(|&&b| b == b'\n').count() as u64;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |k| k + 1);
        let column = 1 + String::from_utf8_lossy(&before[line_start..])
            .chars()
            .count() as u64;
        let mut d = Diagnostic::new(
            file,
            None,
            "",
            format!(
                "the file is not UTF-8 text (invalid byte 0x{:02x} at offset {offset})",
                e.as_bytes()[offset]
            ),
        );
        (d.line, d.column) = (line, column);
        d
    })?;
    Ok(text)
}

/// Deserialize YAML `text` (the contents of `file`) as a `T`. An error does not stop the
/// file when the reading can be got past it (`recover`: an unreadable quantity, an unknown
/// key or name, a value of the wrong type, a list item missing a field): every such error is
/// reported together, in the order of the file (up to 50, in files up to 256 KiB). A syntax
/// error, and an error nothing gets past, end the reading.
pub fn parse_str<T: DeserializeOwned>(file: &Path, text: &str) -> Result<T, InputError> {
    let collected = parse_collected(file, text)?;
    let mut diagnostics = collected.diagnostics;
    match collected.value {
        Some(value) if diagnostics.is_empty() => Ok(value),
        Some(_) => {
            // Read past every error: the caller checks no value of a file with errors.
            if let Some(last) = diagnostics.last_mut() {
                last.note = Some(Note::ValuesLeft);
            }
            Err(InputError { diagnostics })
        }
        None => Err(InputError { diagnostics }),
    }
}

/// [`parse_str`], keeping the value read past the errors (placeholders in place of what
/// could not be read, entries set aside) beside them: what a scenario's included files are
/// found from when the scenario has errors of its own. Only an empty file is an `Err`.
pub fn parse_collected<T: DeserializeOwned>(
    file: &Path,
    text: &str,
) -> Result<Collected<T>, InputError> {
    let only_comments = text
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'));
    if only_comments {
        return Err(Diagnostic::new(file, None, "", "the file is empty".to_string()).into());
    }
    Ok(collect::collect(file, text))
}

/// One failed reading: where, the field path, and the message.
struct Failure {
    location: Option<serde_saphyr::Location>,
    path: String,
    message: String,
}

/// One reading of `text` as a `T`.
fn parse_once<T: DeserializeOwned>(text: &str) -> Result<T, Failure> {
    let mut field_path = String::new();
    let parsed =
        serde_saphyr::with_deserializer_from_str_with_options(text, options(), |deserializer| {
            serde_path_to_error::deserialize(deserializer).map_err(|e| {
                field_path = without_span_wrappers(e.path());
                e.into_inner()
            })
        });
    parsed.map_err(|e| {
        let message = with_example(&field_path, message_of(&e));
        Failure {
            location: e.location(),
            path: field_path,
            message,
        }
    })
}

/// `message` with the form the field takes, where a map was expected and the field's name
/// alone does not say which: an end condition on a crossing (`until: [ { altitude: 40 km } ]`
/// reads naturally, but the condition is a map).
fn with_example(path: &str, message: String) -> String {
    let crossing = path.rsplit_once('.').and_then(|(head, key)| {
        let unit = match key {
            "altitude" => "40 km",
            "mach" => "2",
            "velocity" => "1500 m/s",
            _ => return None,
        };
        let in_until = head.ends_with(']') && head.rsplit('.').next()?.starts_with("until[");
        in_until.then(|| format!("{{ {key}: {{ crosses: {unit} }} }}"))
    });
    match crossing {
        Some(example) if message == MAP_EXPECTED => format!(
            "{message}: a crossing ends the phase, written `{example}` with an optional \
             `direction: rising | falling | either`"
        ),
        _ => message,
    }
}

/// The message for a value where a map was expected.
const MAP_EXPECTED: &str = "expected a map of `key: value` entries here";

/// Values (lists, maps, scalars) and parser events a file may hold: enough for the densest
/// file within [`MAX_FILE_BYTES`] (`[1,1,1,...]` is a value per two bytes), so the limits
/// that refuse a file are the size and the nesting depth, not a count a legitimate file
/// can reach.
const MAX_NODES: usize = (MAX_FILE_BYTES / 2) as usize;
const MAX_EVENTS: usize = 2 * MAX_NODES;

/// serde-saphyr's options: its defaults (duplicate keys refused, aliases and nesting
/// budgeted) with the value counts sized to the file limit.
fn options() -> serde_saphyr::Options {
    let mut budget = serde_saphyr::Budget::default();
    budget.max_nodes = MAX_NODES;
    budget.max_events = MAX_EVENTS;
    let mut options = serde_saphyr::Options::default();
    options.budget = Some(budget);
    options
}

/// The field path from serde_path_to_error's segments, without the `value` step that each
/// `Spanned` wrapper adds (no raw field is called `value`) and without unknown steps:
/// `phases.value[0].until.value[1]` -> `phases[0].until[1]`, while a key that merely starts
/// with `value` (`values`) is kept whole.
fn without_span_wrappers(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => out.push_str(&format!("[{index}]")),
            Segment::Map { key } if key == "value" => {}
            Segment::Map { key } | Segment::Enum { variant: key } => {
                if !out.is_empty() {
                    out.push('.');
                }
                out.push_str(key);
            }
            Segment::Unknown => {}
        }
    }
    out
}

/// The error's message without serde-saphyr's own " at line L, column C" suffix (the
/// diagnostic prints the place itself).
fn message_of(e: &serde_saphyr::Error) -> String {
    let full = e.without_snippet().to_string();
    let message = match full.rfind(" at line ") {
        Some(k) if full[k..].contains("column") => full[..k].to_string(),
        _ => full,
    };
    if let Some(rest) = message.strip_prefix("duplicate mapping key: ") {
        let key = rest.split(',').next().unwrap_or(rest);
        return format!("key '{key}' is given twice");
    }
    if let Some(hint) = did_you_mean(&message) {
        return format!("{message}; did you mean `{hint}`?");
    }
    if let Some(plain) = plain_message(&message) {
        return plain;
    }
    if message.starts_with("tabs disallowed") {
        return "a tab indents this line, and YAML indents with spaces only: indent with spaces"
            .into();
    }
    if message == "expected sequence start" {
        return "expected a list here, e.g. [ ... ] or lines starting with '- '".into();
    }
    if message == "expected mapping start" {
        return MAP_EXPECTED.into();
    }
    if message == "invalid floating point" {
        return "expected a number here".into();
    }
    if message == "expected string scalar" {
        return "expected a text here, not a list or a map".into();
    }
    if message == "externally tagged enum expected scalar or mapping" {
        return "expected a choice here: its name, or a map of its name to its settings".into();
    }
    if message == "expected string key for externally tagged enum" {
        return "expected a choice here: its name as the map's one key".into();
    }
    message
}

/// The parser's and serde's messages that speak of their own API (`use from_str_multiple`,
/// `set ... in Options`, `budget breached: Nodes { .. }`, `invalid u32`) in the scenario's terms.
fn plain_message(message: &str) -> Option<String> {
    if message.starts_with("multiple YAML documents") {
        return Some(
            "the file holds a second YAML document (after a '---' line); a scenario file is one document"
                .into(),
        );
    }
    if let Some(breach) = message.strip_prefix("budget breached: ") {
        let kind = breach.split([' ', '{', '(']).next().unwrap_or(breach);
        let what = match kind {
            "Nodes" | "Events" => format!(
                "more values (lists, maps, numbers and texts) than the {MAX_NODES} a file may hold"
            ),
            "Depth" => "values nested deeper than YAML's limit of 64 levels".into(),
            "Aliases"
            | "Anchors"
            | "AliasAnchorRatio"
            | "RecordedAnchorEvents"
            | "RecordedAnchorBytes" => {
                "too many aliases (`*name`) or anchors (`&name`): alias expansion is limited".into()
            }
            "Documents" => "more than one YAML document".into(),
            _ => "more YAML than wingrange reads in one file".into(),
        };
        return Some(format!("the file holds {what}"));
    }
    if message.contains("!!binary") && message.contains("Options") {
        return Some("a `!!binary` value cannot be text: remove the `!!binary` tag".into());
    }
    if message == "cannot deserialize tagged scalar into string" {
        return Some("a tagged value (`!!...`) cannot be text here: remove the tag".into());
    }
    if message == "simple key expected ':'" {
        return Some(
            "a key without its ':', or a key longer than the 1024 characters YAML allows".into(),
        );
    }
    let range = match message.strip_prefix("invalid ")? {
        "u8" => "0 to 255",
        "u16" => "0 to 65535",
        "u32" => "0 to 4294967295",
        "u64" | "usize" => "0 to 18446744073709551615",
        "i32" => "-2147483648 to 2147483647",
        "i64" | "isize" => "-9223372036854775808 to 9223372036854775807",
        _ => return None,
    };
    Some(format!("expected a whole number from {range} here"))
}

/// For serde's "unknown field `x`, expected one of `a`, `b`" (or variant): the expected name
/// closest to `x` by edit distance, if it is close enough to be a misspelling: at most a
/// third of `x`'s letters plus one, and beyond one edit only with the same first letter
/// (`aera` is `area`, `colour` is not `solver`).
fn did_you_mean(message: &str) -> Option<String> {
    let rest = message
        .strip_prefix("unknown field `")
        .or_else(|| message.strip_prefix("unknown variant `"))?;
    let (given, expected) = rest.split_once('`')?;
    if given.chars().count() > MAX_SUGGESTED_KEY_CHARS {
        return None; // no name is that long; and the distance would take a while
    }
    let candidates = expected.split('`').skip(1).step_by(2);
    if let Some(longer) = crate::text::with_words_left_out(given, candidates.clone()) {
        return Some(longer.to_string());
    }
    let (best, distance) = candidates
        .map(|c| (c, crate::text::edit_distance(given, c)))
        .min_by_key(|&(c, d)| (d, c.len()))?;
    let same_start = given.chars().next() == best.chars().next();
    let close = distance <= given.len().max(3) / 3 + 1 && (distance <= 1 || same_start);
    (distance > 0 && close).then(|| best.to_string())
}

/// Longest misspelt name a "did you mean" is looked for, characters.
const MAX_SUGGESTED_KEY_CHARS: usize = 100;

/// Widest part of a source line a snippet shows, characters.
const SNIPPET_WIDTH: usize = 100;

/// The line at `line` with a caret under `column` (1-based), and the line before it; long
/// lines are cut to a window around the column.
pub fn snippet(text: &str, line: u64, column: u64) -> Option<String> {
    if line == 0 {
        return None;
    }
    let lines: Vec<&str> = text.lines().collect();
    let index = usize::try_from(line).ok()? - 1;
    let target = lines.get(index)?;
    let caret = usize::try_from(column.saturating_sub(1)).unwrap_or(0);
    let start = caret.saturating_sub(SNIPPET_WIDTH / 2);
    let window = |l: &str| -> String {
        let cut: String = l.chars().skip(start).take(SNIPPET_WIDTH).collect();
        let more = l.chars().count() > start + SNIPPET_WIDTH;
        let lead = if start > 0 { "..." } else { "" };
        format!("{lead}{cut}{}", if more { "..." } else { "" })
    };
    let lead = if start > 0 { 3 } else { 0 };
    let width = line.to_string().len();
    let mut out = String::new();
    if index > 0 {
        out.push_str(&format!(
            "{:>width$} | {}\n",
            line - 1,
            window(lines[index - 1])
        ));
    }
    out.push_str(&format!("{line:>width$} | {}\n", window(target)));
    out.push_str(&format!(
        "{:>width$} | {}^",
        "",
        " ".repeat(caret - start + lead)
    ));
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_the_closest_expected_name() {
        let m = "unknown field `burn_rat`, expected one of `name`, `burn_rate`, `duration`";
        assert_eq!(did_you_mean(m).as_deref(), Some("burn_rate"));
        let m = "unknown variant `apogeee`, expected one of `apogee`, `impact`";
        assert_eq!(did_you_mean(m).as_deref(), Some("apogee"));
        let m = "unknown field `zzz`, expected one of `name`, `guidance`";
        assert_eq!(did_you_mean(m), None);
        let m = "unknown field `colour`, expected one of `name`, `solver`";
        assert_eq!(did_you_mean(m), None);
        let m = "unknown field `aera`, expected one of `area`, `span`";
        assert_eq!(did_you_mean(m).as_deref(), Some("area"));
        assert_eq!(crate::text::edit_distance("kitten", "sitting"), 3);
    }

    #[test]
    fn snippets_of_long_lines_are_cut_around_the_column() {
        let line = format!("name: {}x", "[".repeat(5000));
        let text = snippet(&line, 1, 5000).unwrap_or_default();
        assert!(
            text.lines().all(|l| l.chars().count() < 2 * SNIPPET_WIDTH),
            "{text}"
        );
        let caret = text.lines().last().unwrap_or("").find('^');
        let marked = text.lines().next().unwrap_or("");
        assert_eq!(marked.chars().nth(caret.unwrap_or(0)), Some('['));
    }
}

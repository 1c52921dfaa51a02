//! Text from scenario files on its way into outputs: names and ids must be printable, and
//! any text printed in a message is escaped and bounded, so a scenario cannot forge console
//! lines or flood a terminal.

/// Longest text of one message printed, characters; longer messages are cut in the middle.
pub const MAX_MESSAGE_CHARS: usize = 2_000;

/// `None` when `text` holds no control character (a name or id that is safe to print), else a
/// message naming the first one, for the caller to record at the field's place, e.g.
/// `if let Some(m) = text::control_character(&name, "a phase name") { c.error(at, path, m) }`.
pub fn control_character(text: &str, what: &str) -> Option<String> {
    let (k, bad) = text.chars().enumerate().find(|(_, c)| c.is_control())?;
    Some(format!(
        "{what} cannot hold control characters such as line breaks or tabs: '{}' has {} at character {}",
        bounded(&escape_controls(text), 80),
        bad.escape_unicode(),
        k + 1
    ))
}

/// `text` with every control character written as an escape (`\n`, `\t`, `\u{1b}`), so that it
/// prints on one line and cannot drive a terminal.
pub fn escape_controls(text: &str) -> String {
    if !text.chars().any(char::is_control) {
        return text.to_string();
    }
    text.chars()
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// `text` cut to at most about `max` characters: its start and end with the number of
/// characters left out between them.
pub fn bounded(text: &str, max: usize) -> String {
    let count = text.chars().count();
    if count <= max {
        return text.to_string();
    }
    let keep = max.saturating_sub(40) / 2;
    let head: String = text.chars().take(keep).collect();
    let tail: String = text.chars().skip(count - keep).collect();
    format!(
        "{head}... ({} characters left out) ...{tail}",
        count - 2 * keep
    )
}

/// A message safe to print: control characters other than line feeds and tabs escaped, and
/// at most [`MAX_MESSAGE_CHARS`] characters.
pub fn message(text: &str) -> String {
    let escaped: String = text
        .split(['\n', '\t'])
        .map(escape_controls)
        .zip(text.matches(['\n', '\t']).chain([""]))
        .flat_map(|(part, separator)| [part, separator.to_string()])
        .collect();
    bounded(&escaped, MAX_MESSAGE_CHARS)
}

/// `1 phase`, `2 phases`: `n` and the noun, plural unless `n` is 1.
pub fn counted(n: usize, noun: &str) -> String {
    if n == 1 {
        format!("1 {noun}")
    } else {
        format!("{n} {noun}s")
    }
}

/// The shortest of `candidates` that `given` is with whole words left out: every word of
/// `given` (split at `_`) appears in the candidate's words in the same order, and the
/// candidate has more of them (`nose_angle` is `nose_half_angle` without `half`). A better
/// "did you mean" than the edit distance for such a name, which would pick `nose_length`.
pub fn with_words_left_out<'c>(
    given: &str,
    candidates: impl Iterator<Item = &'c str>,
) -> Option<&'c str> {
    let words: Vec<&str> = given.split('_').filter(|w| !w.is_empty()).collect();
    candidates
        .filter(|c| {
            let mut theirs = c.split('_');
            let fewer = c.split('_').count() > words.len();
            fewer && words.iter().all(|w| theirs.any(|t| t == *w))
        })
        .min_by_key(|c| (c.len(), *c))
}

/// Levenshtein distance between `a` and `b` (by characters), for "did you mean" hints.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (row[j + 1] + 1)
                .min(row[j] + 1)
                .min(diagonal + usize::from(ca != *cb));
            diagonal = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// Whether `name` can name a report folder on every platform wingrange writes to: letters,
/// digits, '-', '_' and '.', not empty and not starting with '.' (no hidden folder, no `..`).
pub fn is_folder_name(name: &str) -> bool {
    !name.is_empty()
        && !name.starts_with('.')
        && name
            .chars()
            .all(|ch| ch.is_ascii_alphanumeric() || "-_.".contains(ch))
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_name_with_words_left_out_finds_the_longer_name() {
        let keys = ["nose_length", "nose_half_angle", "diameter", "length"];
        let pick = |given| with_words_left_out(given, keys.iter().copied());
        assert_eq!(pick("nose_angle"), Some("nose_half_angle"));
        assert_eq!(pick("half_angle"), Some("nose_half_angle"));
        assert_eq!(pick("angle_nose"), None); // words out of order
        assert_eq!(pick("nose_length"), None); // nothing longer holds it
        assert_eq!(pick("lenght"), None);
    }

    use super::*;

    #[test]
    fn control_characters_are_found_escaped_and_bounded() {
        assert_eq!(control_character("coast", "a phase name"), None);
        let m = control_character("a\nb", "a check id").unwrap_or_default();
        assert!(m.contains("'a\\nb' has \\u{a} at character 2"), "{m}");
        assert_eq!(escape_controls("x\u{1b}[2Jy\t"), "x\\u{1b}[2Jy\\t");
        let long = "k".repeat(1_000_000);
        let cut = bounded(&long, 100);
        assert!(
            cut.chars().count() < 200 && cut.contains("left out"),
            "{cut}"
        );
        assert_eq!(message("one\ntwo\u{7}\tx\r"), "one\ntwo\\u{7}\tx\\r");
    }
}

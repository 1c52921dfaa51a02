//! Overrides by field path: `vehicle.wing.area = 24 ft^2`, for `--set` on the command line
//! and for the members of a study.
//!
//! The design: an override edits the *text* of a file before the loader parses it. The file
//! is parsed into a small tree of nodes with byte spans (serde-saphyr's own YAML parser,
//! `granit_parser`); the path is walked down it; the value's text replaces the node's span, or,
//! when the file leaves the field out, is inserted into the mapping that would hold it
//! (`key: value` on a new line of a block mapping, `, key: value` before a flow mapping's
//! `}`; a missing parent becomes `parent: { key: value }`). A path that crosses a file name
//! (`vehicle: ../vehicles/config-a.yaml`, then `.wing.area`) edits that file. The edited text
//! then goes through the ordinary loader, so a value is validated exactly like the file: a
//! wrong dimension, a misspelt key (with its did-you-mean), a refused value. Each edit is
//! recorded, so the loader's diagnostics are mapped back to the original file's lines, and
//! a problem inside an edited value names the override that wrote it.

use crate::scenario::read_once::Source;
use crate::scenario::{Diagnostic, InputError, LoadOptions, read_text, snippet};
use serde_saphyr::granit_parser::{Event, Parser, Span, StructureStyle};
use std::collections::BTreeMap;
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One step of a field path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Step {
    Key(String),
    Index(usize),
}

/// A field path such as `phases[1].guidance.constant_flight_path_angle`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FieldPath {
    pub steps: Vec<Step>,
}

/// Keys a file includes another file by (top-level keys only).
pub const INCLUDE_KEYS: [&str; 2] = ["vehicle", "propulsion"];

/// Longest field path accepted, characters.
const MAX_PATH_CHARS: usize = 500;

impl FieldPath {
    /// Parse `a.b[2].c`: keys of letters, digits, `_` and `-`, each followed by any number of
    /// `[index]`, joined by `.`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let shown = crate::text::bounded(&crate::text::escape_controls(text), 80);
        let bad = |why: &str| format!("'{shown}' is not a field path: {why}");
        if text.is_empty() {
            return Err(bad("it is empty"));
        }
        if text.chars().count() > MAX_PATH_CHARS {
            return Err(bad("it is too long"));
        }
        let mut steps = Vec::new();
        for part in text.split('.') {
            let (key, mut rest) = match part.find('[') {
                Some(k) => (&part[..k], &part[k..]),
                None => (part, ""),
            };
            if key.is_empty() {
                return Err(bad("a key is empty (write `phases[1].turn_to`)"));
            }
            if !key
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            {
                return Err(bad("keys are letters, digits, `_` and `-`"));
            }
            steps.push(Step::Key(key.to_string()));
            while !rest.is_empty() {
                let Some(close) = rest.find(']') else {
                    return Err(bad("a `[` is not closed"));
                };
                let index = rest[1..close]
                    .parse::<usize>()
                    .map_err(|_| bad("an index is a whole number, `[0]`, `[1]`, ..."))?;
                steps.push(Step::Index(index));
                rest = &rest[close + 1..];
                if !rest.is_empty() && !rest.starts_with('[') {
                    return Err(bad("a `.` must follow `]`"));
                }
            }
        }
        Ok(FieldPath { steps })
    }

    fn shown(steps: &[Step]) -> String {
        let mut out = String::new();
        for s in steps {
            match s {
                Step::Key(k) => {
                    if !out.is_empty() {
                        out.push('.');
                    }
                    out.push_str(k);
                }
                Step::Index(i) => out.push_str(&format!("[{i}]")),
            }
        }
        out
    }
}

impl fmt::Display for FieldPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&FieldPath::shown(&self.steps))
    }
}

/// One override: a field and the YAML text of its new value.
#[derive(Debug, Clone, PartialEq)]
pub struct Override {
    pub path: FieldPath,
    /// YAML text, one line: `35 deg`, `"../vehicles/config-b.yaml"`, `{ max_load_factor: 4 }`.
    pub value: String,
    /// Who set it, for messages: ``--set phases[1].turn_to=35 deg``, `study member 12`.
    pub origin: String,
}

impl Override {
    /// `path=value`, as written after `--set`.
    pub fn parse_assignment(text: &str) -> Result<Self, String> {
        let Some((path, value)) = text.split_once('=') else {
            return Err(format!(
                "--set '{}': write path=value, e.g. --set vehicle.mass.structure=\"4200 lb\"",
                crate::text::bounded(&crate::text::escape_controls(text), 80)
            ));
        };
        let path = FieldPath::parse(path.trim()).map_err(|e| format!("--set: {e}"))?;
        Override::new(path, value.trim(), format!("`--set {text}`"))
    }

    /// An override of `path` with YAML text `value`, refused if the text is empty or is more
    /// than one line.
    pub fn new(path: FieldPath, value: &str, origin: String) -> Result<Self, String> {
        if value.trim().is_empty() {
            return Err(format!("{origin}: the value is empty"));
        }
        if value.contains(['\n', '\r']) {
            return Err(format!("{origin}: the value must be one line of YAML"));
        }
        Ok(Override {
            path,
            value: value.to_string(),
            origin,
        })
    }
}

/// A YAML node with its place in the text (byte offsets).
#[derive(Debug)]
pub(super) enum Node {
    Scalar {
        value: String,
        start: usize,
        end: usize,
    },
    Map {
        flow: bool,
        /// Key, key's start, value.
        entries: Vec<(String, usize, Node)>,
        start: usize,
        /// For a flow mapping, the start of its `}`.
        end: usize,
    },
    Seq {
        flow: bool,
        items: Vec<Node>,
        start: usize,
        end: usize,
    },
    Alias {
        start: usize,
        end: usize,
    },
}

impl Node {
    fn start(&self) -> usize {
        match self {
            Node::Scalar { start, .. }
            | Node::Map { start, .. }
            | Node::Seq { start, .. }
            | Node::Alias { start, .. } => *start,
        }
    }

    /// Where the node's text ends: a block collection ends with its last child.
    fn end(&self) -> usize {
        match self {
            Node::Scalar { end, .. } | Node::Alias { end, .. } => *end,
            Node::Map {
                flow: true, end, ..
            }
            | Node::Seq {
                flow: true, end, ..
            } => end + 1,
            Node::Map { entries, start, .. } => entries.last().map_or(*start, |(_, _, v)| v.end()),
            Node::Seq { items, start, .. } => items.last().map_or(*start, Node::end),
        }
    }

    fn kind(&self) -> &'static str {
        match self {
            Node::Scalar { .. } => "a single value",
            Node::Map { .. } => "a map",
            Node::Seq { .. } => "a list",
            Node::Alias { .. } => "an alias (`*name`)",
        }
    }
}

/// Byte offsets of character indices (the parser counts characters).
struct Offsets(Vec<usize>);

impl Offsets {
    fn new(text: &str) -> Self {
        let mut v: Vec<usize> = text.char_indices().map(|(b, _)| b).collect();
        v.push(text.len());
        Offsets(v)
    }
    fn byte(&self, span_marker: usize) -> usize {
        self.0
            .get(span_marker)
            .copied()
            .unwrap_or(*self.0.last().unwrap_or(&0))
    }
}

/// Parse `text` into a tree; `None` if it is not YAML (the loader then says why).
pub(super) fn tree(text: &str) -> Option<Node> {
    let offsets = Offsets::new(text);
    let mut events = Parser::new_from_str(text).filter_map(|e| e.ok());
    let mut done_header = false;
    while !done_header {
        match events.next()? {
            (Event::DocumentStart { .. }, _) => done_header = true,
            (Event::StreamEnd { .. }, _) => return None,
            _ => {}
        }
    }
    let (event, span) = events.next()?;
    node(&mut events, event, span, &offsets, 0)
}

/// Deepest nesting followed (the loader refuses deeper files anyway).
const MAX_DEPTH: usize = 80;

fn node<'a>(
    events: &mut impl Iterator<Item = (Event<'a>, Span)>,
    event: Event<'a>,
    span: Span,
    o: &Offsets,
    depth: usize,
) -> Option<Node> {
    if depth > MAX_DEPTH {
        return None;
    }
    let start = o.byte(span.start.index());
    let end = o.byte(span.end.index());
    match event {
        Event::Scalar { value, .. } => Some(Node::Scalar {
            value: value.into_owned(),
            start,
            end,
        }),
        Event::Alias { .. } => Some(Node::Alias { start, end }),
        Event::MappingStart { style, .. } => {
            let mut entries = Vec::new();
            loop {
                let (ev, sp) = events.next()?;
                if let Event::MappingEnd { .. } = ev {
                    return Some(Node::Map {
                        flow: style == StructureStyle::Flow,
                        entries,
                        start,
                        end: o.byte(sp.start.index()),
                    });
                }
                let key_start = o.byte(sp.start.index());
                let key = match node(events, ev, sp, o, depth + 1)? {
                    Node::Scalar { value, .. } => value,
                    _ => String::from("?"),
                };
                let (vev, vsp) = events.next()?;
                let value = node(events, vev, vsp, o, depth + 1)?;
                entries.push((key, key_start, value));
            }
        }
        Event::SequenceStart { style, .. } => {
            let mut items = Vec::new();
            loop {
                let (ev, sp) = events.next()?;
                if let Event::SequenceEnd { .. } = ev {
                    return Some(Node::Seq {
                        flow: style == StructureStyle::Flow,
                        items,
                        start,
                        end: o.byte(sp.start.index()),
                    });
                }
                items.push(node(events, ev, sp, o, depth + 1)?);
            }
        }
        _ => {
            // Anchor or comment metadata: skip to the node it belongs to.
            let (ev, sp) = events.next()?;
            node(events, ev, sp, o, depth)
        }
    }
}

/// What walking a path found.
enum Walk<'t> {
    /// The node is in the file: replace its text.
    Found(&'t Node),
    /// The file leaves out `missing` (the rest of the path) in this mapping: insert it.
    Missing { map: &'t Node, missing: Vec<Step> },
    /// The path continues into the file named here (`vehicle: ../vehicles/a.yaml`).
    Include { name: String, rest: FieldPath },
    /// The path cannot exist: the message, and the byte where to point.
    Refused { at: usize, message: String },
}

fn walk<'t>(root: &'t Node, path: &FieldPath, include_keys: bool) -> Walk<'t> {
    let mut here = root;
    for (k, step) in path.steps.iter().enumerate() {
        let so_far = FieldPath::shown(&path.steps[..k]);
        match (here, step) {
            (Node::Map { entries, .. }, Step::Key(key)) => {
                match entries.iter().find(|(name, _, _)| name == key) {
                    Some((_, _, value)) => here = value,
                    None => return missing_key(here, entries, key, path, k),
                }
            }
            (Node::Seq { items, .. }, Step::Index(i)) => match items.get(*i) {
                Some(item) => here = item,
                None => {
                    return Walk::Refused {
                        at: here.start(),
                        message: format!(
                            "`{so_far}` has {} entries ([0] to [{}]); there is no [{i}]",
                            items.len(),
                            items.len().saturating_sub(1)
                        ),
                    };
                }
            },
            (Node::Scalar { value, .. }, Step::Key(_))
                if include_keys && k == 1 && INCLUDE_KEYS.contains(&so_far.as_str()) =>
            {
                return Walk::Include {
                    name: value.clone(),
                    rest: FieldPath {
                        steps: path.steps[k..].to_vec(),
                    },
                };
            }
            (node, Step::Key(key)) => return not_a_map(node, &so_far, key),
            (node, Step::Index(i)) => {
                return Walk::Refused {
                    at: node.start(),
                    message: format!("`{so_far}` is {}, not a list: it has no [{i}]", node.kind()),
                };
            }
        }
    }
    Walk::Found(here)
}

/// The walk when mapping `map` (the node at `path.steps[..k]`) lacks `key`, `path.steps[k]`:
/// the field can be inserted, unless the path goes on into a list entry of it.
fn missing_key<'t>(
    map: &'t Node,
    entries: &[(String, usize, Node)],
    key: &str,
    path: &FieldPath,
    k: usize,
) -> Walk<'t> {
    if path.steps[k + 1..]
        .iter()
        .any(|s| matches!(s, Step::Index(_)))
    {
        let known: Vec<&str> = entries.iter().map(|(n, _, _)| n.as_str()).collect();
        let hint = closest(key, &known)
            .map(|c| format!("; did you mean `{c}`?"))
            .unwrap_or_default();
        return Walk::Refused {
            at: map.start(),
            message: format!(
                "`{}` is not in the file, so no list entry of it can be set{hint}",
                FieldPath::shown(&path.steps[..=k])
            ),
        };
    }
    Walk::Missing {
        map,
        missing: path.steps[k..].to_vec(),
    }
}

/// The refusal of field `key` under `so_far`, a node that is not a mapping.
fn not_a_map<'t>(node: &Node, so_far: &str, key: &str) -> Walk<'t> {
    let what = match node {
        Node::Scalar { value, .. } => format!(
            "{} (`{}`)",
            node.kind(),
            crate::text::bounded(&crate::text::escape_controls(value), 60)
        ),
        _ => node.kind().to_string(),
    };
    Walk::Refused {
        at: node.start(),
        message: format!(
            "`{so_far}` is {what}, not a map: it has no field `{key}`; set `{so_far}` itself"
        ),
    }
}

/// The candidate closest to `given` by edit distance, if close enough to be a misspelling.
pub fn closest<'c>(given: &str, candidates: &[&'c str]) -> Option<&'c str> {
    let (best, d) = candidates
        .iter()
        .map(|c| (*c, crate::text::edit_distance(given, c)))
        .min_by_key(|&(c, d)| (d, c.len()))?;
    (d > 0 && d <= given.len().max(3) / 3 + 1).then_some(best)
}

/// One edit of a text: `old_len` bytes at `start` became `new_len` bytes.
#[derive(Debug, Clone)]
struct EditRecord {
    start: usize,
    old_len: usize,
    new_len: usize,
    origin: String,
    /// The field's path in this file (`wing.area` in a vehicle file).
    path: String,
}

/// What applying one override to one file did: `Ok(None)` edited it, `Ok(Some((name,
/// rest)))` found the path crossing into the included file `name`, `Err` placed a
/// diagnostic.
type Outcome = Result<Option<(String, FieldPath)>, Diagnostic>;

/// A file's original text, its edited text and the edits between them.
#[derive(Debug, Clone)]
struct FileEdits {
    original: String,
    edited: String,
    edits: Vec<EditRecord>,
    /// The file as read, whose tree is the original text's (parsed once per study).
    source: Option<Arc<Source>>,
    /// An edit was applied on its own tree (it may have changed the text's structure).
    restructured: bool,
}

impl FileEdits {
    fn new(text: String) -> Self {
        FileEdits {
            edited: text.clone(),
            original: text,
            edits: Vec::new(),
            source: None,
            restructured: false,
        }
    }

    /// The edits of the file `source` read, its tree taken from it while unedited.
    fn of(source: Arc<Source>) -> Result<Self, InputError> {
        let text = source.text.clone()?;
        Ok(FileEdits {
            source: Some(source),
            ..FileEdits::new(text)
        })
    }

    /// The original text's tree, while the structure is still the original's: every edit
    /// so far replaced a scalar with a plain value ([`Self::apply_at_once`]), and none
    /// replaced the name of an included file (a path that crosses into one then still
    /// crosses into the same file).
    fn original_structure(&self) -> Option<&Node> {
        let kept = !self.restructured
            && (self.edits.iter()).all(|e| !INCLUDE_KEYS.contains(&e.path.as_str()));
        kept.then(|| self.source.as_deref()?.tree())?
    }

    /// Apply every override of `batch` in order (each with its path relative to this file),
    /// with one outcome each as [`Self::apply`] gives it: in one parse of the text when each
    /// replaces a one-line value with a plain one ([`Self::apply_at_once`], the same text as
    /// one by one; a study member's dispersions are such), else one by one.
    fn apply_all(
        &mut self,
        file: &Path,
        batch: &[(&Override, &FieldPath)],
        include_keys: bool,
    ) -> Vec<Outcome> {
        if let Some(outcomes) = self.apply_at_once(batch, include_keys) {
            return outcomes;
        }
        (batch.iter())
            .map(|(o, path)| self.apply(file, o, path, include_keys))
            .collect()
    }

    /// [`Self::apply_all`] from one tree of the text, when every override either crosses
    /// into an included file or replaces a one-line scalar with a plain one-line value, and
    /// no two replace overlapping text: such edits leave the text's structure as it was,
    /// so applying them from the back of the text to its front gives the text that applying
    /// them one by one (each on a fresh tree) gives. `None` (nothing applied) otherwise.
    fn apply_at_once(
        &mut self,
        batch: &[(&Override, &FieldPath)],
        include_keys: bool,
    ) -> Option<Vec<Outcome>> {
        let source = self.source.clone();
        let parsed;
        let root = match source.as_deref().and_then(Source::tree) {
            Some(root) if self.edits.is_empty() => root,
            _ => {
                parsed = tree(&self.edited)?;
                &parsed
            }
        };
        let mut outcomes = Vec::with_capacity(batch.len());
        let mut spans = Vec::new();
        for (o, path) in batch {
            match walk(root, path, include_keys) {
                Walk::Found(node @ Node::Scalar { .. })
                    if is_plain_value(&o.value)
                        && !self.edited[node.start()..node.end()].contains('\n') =>
                {
                    spans.push((node.start(), node.end(), *o, path));
                    outcomes.push(Ok(None));
                }
                Walk::Include { name, rest } => outcomes.push(Ok(Some((name, rest)))),
                _ => return None,
            }
        }
        spans.sort_by_key(|&(start, ..)| start);
        if spans.windows(2).any(|w| w[0].1 > w[1].0) {
            return None;
        }
        for &(start, end, o, path) in spans.iter().rev() {
            self.edited.replace_range(start..end, &o.value);
            self.edits.push(EditRecord {
                start,
                old_len: end - start,
                new_len: o.value.len(),
                origin: o.origin.clone(),
                path: path.to_string(),
            });
        }
        Some(outcomes)
    }

    /// Apply `o` (its path relative to this file). `Ok(Some(..))`: the path crosses into
    /// an included file. A text that is no longer YAML takes no further edits (the loader
    /// reports it, attributed to the override that broke it).
    fn apply(
        &mut self,
        file: &Path,
        o: &Override,
        path: &FieldPath,
        include_keys: bool,
    ) -> Outcome {
        let Some(root) = tree(&self.edited) else {
            return Ok(None);
        };
        let (start, end, text) = match walk(&root, path, include_keys) {
            Walk::Found(node) => (node.start(), node.end(), o.value.clone()),
            Walk::Missing { map, missing } => insertion(&self.edited, map, &missing, &o.value),
            Walk::Include { name, rest } => return Ok(Some((name, rest))),
            Walk::Refused { at, message } => {
                let at = self.original_offset(at).0;
                return Err(self.diagnostic_at(
                    file,
                    at,
                    &o.path.to_string(),
                    format!("{}: {message}", o.origin),
                ));
            }
        };
        self.edited.replace_range(start..end, &text);
        self.restructured = true;
        self.edits.push(EditRecord {
            start,
            old_len: end - start,
            new_len: text.len(),
            origin: o.origin.clone(),
            path: path.to_string(),
        });
        Ok(None)
    }

    /// The original byte of `p` in the edited text, and the override whose text holds it.
    fn original_offset(&self, mut p: usize) -> (usize, Option<&str>) {
        let mut inside = None;
        for e in self.edits.iter().rev() {
            if p >= e.start + e.new_len {
                p = p - e.new_len + e.old_len;
            } else if p >= e.start {
                p = e.start;
                inside = Some(e.origin.as_str());
            }
        }
        (p, inside)
    }

    fn diagnostic_at(&self, file: &Path, at: usize, path: &str, message: String) -> Diagnostic {
        let mut d = Diagnostic::new(file, None, path, message);
        let (line, column) = line_column(&self.original, at);
        (d.line, d.column) = (line, column);
        d.snippet = snippet(&self.original, line, column);
        d
    }

    /// The loader's diagnostic `d` on the edited text, placed in the original text.
    fn remap(&self, mut d: Diagnostic) -> Diagnostic {
        if d.line == 0 || self.edits.is_empty() {
            return d;
        }
        let p = byte_of(&self.edited, d.line, d.column);
        let (at, mut origin) = self.original_offset(p);
        if origin.is_none() {
            // A semantic problem is placed at the field's key: name the override by path.
            origin = self
                .edits
                .iter()
                .rev()
                .find(|e| {
                    d.path == e.path
                        || d.path.starts_with(&format!("{}.", e.path))
                        || d.path.starts_with(&format!("{}[", e.path))
                })
                .map(|e| e.origin.as_str());
        }
        (d.line, d.column) = line_column(&self.original, at);
        d.snippet = snippet(&self.original, d.line, d.column);
        if let Some(origin) = origin {
            d.message = format!("{origin}: {}", d.message);
        }
        d
    }
}

/// Whether `value` is one plain YAML scalar that cannot change the structure around it:
/// letters, digits, spaces and `.+-/^_%` only, not starting or ending with a space, not
/// starting with `%` (a YAML indicator) and not starting as a list entry (`- `).
fn is_plain_value(value: &str) -> bool {
    let allowed = |c: char| c.is_ascii_alphanumeric() || " .+-/^_%".contains(c);
    !value.is_empty()
        && value.trim() == value
        && value.chars().all(allowed)
        && !value.starts_with("- ")
        && !value.starts_with('%')
        && value != "-"
}

/// Where and what to insert so that the mapping `map` holds `missing` (keys) = `value`.
fn insertion(text: &str, map: &Node, missing: &[Step], value: &str) -> (usize, usize, String) {
    let mut entry = value.to_string();
    for step in missing.iter().skip(1).rev() {
        if let Step::Key(k) = step {
            entry = format!("{{ {k}: {entry} }}");
        }
    }
    let key = match missing.first() {
        Some(Step::Key(k)) => k.as_str(),
        _ => "?",
    };
    let entry = format!("{key}: {entry}");
    match map {
        Node::Map {
            flow: true,
            entries,
            end,
            ..
        } => {
            let text = if entries.is_empty() {
                format!(" {entry} ")
            } else {
                format!(", {entry} ")
            };
            (*end, *end, text)
        }
        Node::Map { entries, .. } => {
            let first = entries.first().map_or(0, |(_, s, _)| *s);
            let line_start = text[..first].rfind('\n').map_or(0, |k| k + 1);
            let indent = " ".repeat(text[line_start..first].chars().count());
            let mut p = map.end();
            if p == 0 || text[..p].ends_with('\n') {
                (p, p, format!("{indent}{entry}\n"))
            } else {
                p = text[p..].find('\n').map_or(text.len(), |k| p + k);
                (p, p, format!("\n{indent}{entry}"))
            }
        }
        _ => (map.end(), map.end(), String::new()),
    }
}

/// 1-based line and column (in characters) of byte `at` of `text`.
fn line_column(text: &str, at: usize) -> (u64, u64) {
    let at = at.min(text.len());
    let at = (0..=at)
        .rev()
        .find(|&k| text.is_char_boundary(k))
        .unwrap_or(0);
    let before = &text[..at];
    let line = 1 + before.matches('\n').count() as u64;
    let line_start = before.rfind('\n').map_or(0, |k| k + 1);
    let column = 1 + before[line_start..].chars().count() as u64;
    (line, column)
}

/// Byte of 1-based `line` and `column` (characters) in `text`.
fn byte_of(text: &str, line: u64, column: u64) -> usize {
    let mut start = 0;
    for _ in 1..line {
        match text[start..].find('\n') {
            Some(k) => start += k + 1,
            None => return text.len(),
        }
    }
    let rest = &text[start..];
    let skip = usize::try_from(column.saturating_sub(1)).unwrap_or(usize::MAX);
    start + rest.char_indices().nth(skip).map_or(rest.len(), |(b, _)| b)
}

/// The edited texts of a scenario and of the files it includes.
#[derive(Debug, Default)]
pub struct Edited {
    files: BTreeMap<PathBuf, FileEdits>,
}

impl Edited {
    /// Apply `overrides` to the scenario `file` and to the vehicle and propulsion files it
    /// names (the included file named after the overrides of the scenario's own text).
    pub fn prepare(
        file: &Path,
        overrides: &[Override],
        options: &LoadOptions,
    ) -> Result<Edited, InputError> {
        let mut edited = Edited::default();
        if overrides.is_empty() {
            return Ok(edited);
        }
        let mut own = FileEdits::of(options.source(file))?;
        let mut errors = Vec::new();
        let mut crossing = Vec::new();
        let own_batch: Vec<(&Override, &FieldPath)> =
            overrides.iter().map(|o| (o, &o.path)).collect();
        for (o, outcome) in overrides.iter().zip(own.apply_all(file, &own_batch, true)) {
            match outcome {
                Ok(Some(_)) => crossing.push(o),
                Ok(None) => {}
                Err(d) => errors.push(d),
            }
        }
        // The included files, named as the edited scenario names them; each file's
        // overrides in their order.
        let parsed;
        let root = match own.original_structure() {
            _ if crossing.is_empty() => None,
            Some(root) => Some(root),
            None => {
                parsed = tree(&own.edited);
                parsed.as_ref()
            }
        };
        let mut targets: Vec<(PathBuf, Vec<(&Override, FieldPath)>)> = Vec::new();
        for o in crossing {
            let Some(root) = root else {
                continue;
            };
            let Walk::Include { name, rest } = walk(root, &o.path, true) else {
                continue;
            };
            let target = file.parent().unwrap_or(Path::new(".")).join(&name);
            if !edited.files.contains_key(&target) {
                match FileEdits::of(options.source(&target)) {
                    Ok(fe) => {
                        edited.files.insert(target.clone(), fe);
                    }
                    // The loader names a missing include at its place.
                    Err(_) => continue,
                }
            }
            match targets.iter_mut().find(|(t, _)| *t == target) {
                Some((_, batch)) => batch.push((o, rest)),
                None => targets.push((target, vec![(o, rest)])),
            }
        }
        // Diagnostics in the order of the overrides, as applying them one by one gives.
        let mut placed = Vec::new();
        for (target, batch) in &targets {
            let Some(fe) = edited.files.get_mut(target) else {
                continue;
            };
            let batch: Vec<(&Override, &FieldPath)> = batch.iter().map(|(o, r)| (*o, r)).collect();
            for ((o, _), outcome) in batch.iter().zip(fe.apply_all(target, &batch, false)) {
                if let Err(d) = outcome {
                    let order = overrides.iter().position(|x| std::ptr::eq(x, *o));
                    placed.push((order, d));
                }
            }
        }
        placed.sort_by_key(|(order, _)| *order);
        errors.extend(placed.into_iter().map(|(_, d)| d));
        edited.files.insert(file.to_path_buf(), own);
        if errors.is_empty() {
            Ok(edited)
        } else {
            Err(InputError {
                diagnostics: errors,
            })
        }
    }

    /// The loader's edit hook: the edited text of `file`, or `text` unchanged.
    pub fn text_for(&self, file: &Path, text: String) -> Result<String, InputError> {
        Ok(match self.files.get(file) {
            Some(fe) => fe.edited.clone(),
            None => text,
        })
    }

    /// The loader's diagnostics placed in the original files.
    pub fn remap(&self, e: InputError) -> InputError {
        InputError {
            diagnostics: e
                .diagnostics
                .into_iter()
                .map(|d| match self.files.get(&d.file) {
                    Some(fe) => fe.remap(d),
                    None => d,
                })
                .collect(),
        }
    }
}

/// Where field `path` (`phases[0].guidance`) is written: the file (the scenario's, or the
/// included file the path crosses into), and the 1-based line and column of its value.
/// `None` when the file leaves the field out (a missing field has no place) or the path
/// cannot be walked.
pub fn place_of(file: &Path, path: &str) -> Option<(PathBuf, u64, u64)> {
    let path = FieldPath::parse(path).ok()?;
    let text = read_text(file).ok()?;
    let root = tree(&text)?;
    let (file, text, rest) = match walk(&root, &path, true) {
        Walk::Include { name, rest } => {
            let target = file.parent().unwrap_or(Path::new(".")).join(&name);
            let text = read_text(&target).ok()?;
            (target, text, rest)
        }
        _ => (file.to_path_buf(), text, path),
    };
    let root = tree(&text)?;
    let Walk::Found(node) = walk(&root, &rest, false) else {
        return None;
    };
    let (line, column) = line_column(&text, node.start());
    Some((file, line, column))
}

/// The text of the value at `path` in the scenario `file` (following `vehicle:` and
/// `propulsion:` into the files they name): what a sensitivity perturbs.
pub fn current_value(file: &Path, path: &FieldPath) -> Result<String, String> {
    let text = read_text(file).map_err(|e| e.to_string())?;
    let root = tree(&text).ok_or("the file is not YAML")?;
    let (root, rest, shown) = match walk(&root, path, true) {
        Walk::Include { name, rest } => {
            let target = file.parent().unwrap_or(Path::new(".")).join(&name);
            let t = read_text(&target).map_err(|e| e.to_string())?;
            let r = tree(&t).ok_or("the included file is not YAML")?;
            (r, rest, target.display().to_string())
        }
        _ => (root, path.clone(), file.display().to_string()),
    };
    match walk(&root, &rest, false) {
        Walk::Found(Node::Scalar { value, .. }) => Ok(value.clone()),
        Walk::Found(node) => Err(format!("`{path}` is {}, not a single value", node.kind())),
        Walk::Missing { .. } => Err(format!(
            "`{path}` is not written in {shown}: write its value there to perturb it"
        )),
        Walk::Include { .. } => Err(format!("`{path}` names a file")),
        Walk::Refused { message, .. } => Err(message),
    }
}

/// Load the scenario at `file` with `overrides` applied, validated like the file itself.
pub fn load_with_overrides(
    file: &Path,
    options: &LoadOptions,
    overrides: &[Override],
) -> Result<crate::scenario::Scenario, InputError> {
    let edited = Edited::prepare(file, overrides, options)?;
    let hook = |f: &Path, text: String| edited.text_for(f, text);
    crate::scenario::load_edited(file, options, &hook).map_err(|e| edited.remap(e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edit(text: &str, path: &str, value: &str) -> String {
        let mut fe = FileEdits::new(text.to_string());
        let o = Override::new(FieldPath::parse(path).expect("path"), value, "test".into())
            .expect("override");
        let r = fe.apply(Path::new("t.yaml"), &o, &o.path, true);
        assert!(matches!(r, Ok(None)), "{r:?}");
        fe.edited
    }

    #[test]
    fn paths_parse_and_print() {
        let p = FieldPath::parse("phases[1].guidance.constant_flight_path_angle").expect("ok");
        assert_eq!(p.steps.len(), 4);
        assert_eq!(
            p.to_string(),
            "phases[1].guidance.constant_flight_path_angle"
        );
        assert!(FieldPath::parse("a..b").is_err());
        assert!(FieldPath::parse("a[x]").is_err());
        assert!(FieldPath::parse("a[1").is_err());
        assert!(FieldPath::parse("").is_err());
    }

    /// Plain values applied at once give the text, and the map back to the original text,
    /// that applying them one by one gives; a value that could change the structure, a
    /// missing field or two overrides of one field take the one-by-one path.
    #[test]
    fn plain_values_at_once_match_one_by_one() {
        let t = "a: 1 ft   # c\nb:\n  - { x: 2 ft, y: 3 }\n  - z: 4\nc: { d: 5 s, e: [ 1, 2 ] }\nname: \"q\"\n";
        let overrides = |sets: &[(&str, &str)]| -> Vec<Override> {
            (sets.iter())
                .map(|(p, v)| {
                    Override::new(FieldPath::parse(p).expect("path"), v, format!("set {p}"))
                        .expect("override")
                })
                .collect()
        };
        let cases: [&[(&str, &str)]; 5] = [
            &[
                ("a", "12.5 m"),
                ("b[0].y", "-4"),
                ("c.e[1]", "7"),
                ("name", "r2"),
            ],
            &[("c.d", "3 min"), ("b[1].z", "0.25 %"), ("a", "1e-3 ft")],
            &[("a", "{ v: 1 }"), ("b[0].x", "2 in")],
            &[("a", "3 m"), ("a", "4 m")],
            &[("b[0].w", "9"), ("c.d", "1 s")],
        ];
        for (k, sets) in cases.iter().enumerate() {
            let os = overrides(sets);
            let batch: Vec<(&Override, &FieldPath)> = os.iter().map(|o| (o, &o.path)).collect();
            let mut at_once = FileEdits::new(t.to_string());
            let fast = at_once.apply_at_once(&batch, true).is_some();
            assert_eq!(fast, k < 2, "case {k}");
            let mut all = FileEdits::new(t.to_string());
            let outcomes = all.apply_all(Path::new("t.yaml"), &batch, true);
            assert!(
                outcomes.iter().all(|r| matches!(r, Ok(None))),
                "{outcomes:?}"
            );
            let mut one_by_one = FileEdits::new(t.to_string());
            for (o, p) in &batch {
                let r = one_by_one.apply(Path::new("t.yaml"), o, p, true);
                assert!(matches!(r, Ok(None)), "{r:?}");
            }
            assert_eq!(all.edited, one_by_one.edited, "case {k}");
            for p in 0..=all.edited.len() {
                let (a, b) = (all.original_offset(p), one_by_one.original_offset(p));
                assert_eq!(a, b, "case {k}, byte {p}");
            }
        }
    }

    #[test]
    fn replaces_block_and_flow_values() {
        let t = "a: 1 ft   # c\nb:\n  - { x: 2 ft, y: 3 }\n  - z: 4\n";
        assert_eq!(
            edit(t, "a", "5 m"),
            "a: 5 m   # c\nb:\n  - { x: 2 ft, y: 3 }\n  - z: 4\n"
        );
        assert_eq!(
            edit(t, "b[0].x", "7 in"),
            "a: 1 ft   # c\nb:\n  - { x: 7 in, y: 3 }\n  - z: 4\n"
        );
        assert_eq!(
            edit(t, "b[1].z", "9"),
            "a: 1 ft   # c\nb:\n  - { x: 2 ft, y: 3 }\n  - z: 9\n"
        );
    }

    #[test]
    fn inserts_missing_keys() {
        let t = "a: 1\nb:\n  c: 2 # note\nd: { e: 1 }\nf: {}\n";
        assert_eq!(
            edit(t, "b.g", "3"),
            "a: 1\nb:\n  c: 2 # note\n  g: 3\nd: { e: 1 }\nf: {}\n"
        );
        assert_eq!(
            edit(t, "d.h", "4"),
            "a: 1\nb:\n  c: 2 # note\nd: { e: 1 , h: 4 }\nf: {}\n"
        );
        assert_eq!(
            edit(t, "f.h", "4"),
            "a: 1\nb:\n  c: 2 # note\nd: { e: 1 }\nf: { h: 4 }\n"
        );
        assert_eq!(
            edit(t, "s.r.q", "5"),
            "a: 1\nb:\n  c: 2 # note\nd: { e: 1 }\nf: {}\ns: { r: { q: 5 } }\n"
        );
    }

    #[test]
    fn refuses_paths_that_cannot_exist() {
        let mut fe = FileEdits::new("phases:\n  - name: a\n    guidance: vertical\n".into());
        for (path, says) in [
            ("phases[3].name", "has 1 entries"),
            ("phases[0].guidance.x", "not a map"),
            ("phasse[0].name", "did you mean `phases`"),
            ("phases.x", "not a map"),
        ] {
            let o = Override::new(FieldPath::parse(path).expect("p"), "1", "t".into()).expect("o");
            match fe.apply(Path::new("t.yaml"), &o, &o.path, true) {
                Err(d) => assert!(d.message.contains(says), "{path}: {}", d.message),
                other => panic!("{path}: {other:?}"),
            }
        }
    }

    #[test]
    fn diagnostics_map_back_to_the_original_lines() {
        let mut fe = FileEdits::new("a:\n  b: 1\nc: 2\n".into());
        let o = Override::new(
            FieldPath::parse("a.x").expect("p"),
            "9",
            "`--set a.x=9`".into(),
        )
        .expect("o");
        assert!(matches!(
            fe.apply(Path::new("t"), &o, &o.path, true),
            Ok(None)
        ));
        assert_eq!(fe.edited, "a:\n  b: 1\n  x: 9\nc: 2\n");
        let mut d = Diagnostic::new(Path::new("t"), None, "c", "bad".into());
        (d.line, d.column) = (4, 4);
        let d = fe.remap(d);
        assert_eq!((d.line, d.column), (3, 4));
        let mut d = Diagnostic::new(Path::new("t"), None, "a.x", "unknown".into());
        (d.line, d.column) = (3, 3);
        let d = fe.remap(d);
        assert!(d.message.starts_with("`--set a.x=9`"), "{}", d.message);
        assert_eq!(d.line, 2);
    }
}

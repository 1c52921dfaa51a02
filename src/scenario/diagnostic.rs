//! Input errors that say where: file, line, column, the field's path and what was expected.

use crate::text;
use serde_saphyr::Location;
use std::fmt;
use std::path::{Path, PathBuf};

/// One problem in one input file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    pub file: PathBuf,
    /// 1-based line and column; 0 when the problem has no place in the file (it is missing).
    pub line: u64,
    pub column: u64,
    /// Field path in the file, e.g. `phases[1].until[0].altitude.crosses`.
    pub path: String,
    pub message: String,
    /// The offending lines of the file with a caret, when known.
    pub snippet: Option<String>,
    /// What the problem leaves unchecked (printed after the snippet as `note: ...`).
    pub note: Option<Note>,
}

/// What a file's reading problems leave unchecked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Note {
    /// The reading stopped at this problem (or at one that an earlier edit caused, which is
    /// not reported): the rest of the file is not read.
    ReadingStops,
    /// The reading got past every problem, but not with the file as written (a stand-in in
    /// place of a value, an entry set aside that means something): the file's values are
    /// checked on the file as written only.
    ValuesLeft,
}

impl Note {
    pub fn text(self) -> &'static str {
        match self {
            Note::ReadingStops => {
                "the reading of this file stops here: fix the errors above to have the rest read"
            }
            Note::ValuesLeft => {
                "the values of this file (sizes, names, events, checks) are checked once the \
                 errors above are fixed"
            }
        }
    }
}

impl Diagnostic {
    pub fn new(file: &Path, location: Option<Location>, path: &str, message: String) -> Self {
        let (line, column) = location.map_or((0, 0), |l| (l.line(), l.column()));
        Diagnostic {
            file: file.to_path_buf(),
            line,
            column,
            path: if path.is_empty() || path == "?" || path == "." {
                "(document)".to_string()
            } else {
                path.to_string()
            },
            message,
            snippet: None,
            note: None,
        }
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: {}: {}",
            text::message(&self.file.display().to_string()),
            self.line,
            self.column,
            text::bounded(&text::escape_controls(&self.path), MAX_PATH_CHARS),
            text::message(&self.message)
        )?;
        if let Some(snippet) = &self.snippet {
            write!(f, "\n{}", text::message(snippet))?;
        }
        if let Some(note) = self.note {
            write!(f, "\nnote: {}", note.text())?;
        }
        Ok(())
    }
}

/// Longest field path printed, characters (a key can be a megabyte long).
const MAX_PATH_CHARS: usize = 200;

/// Most diagnostics printed for one scenario; the rest are counted.
pub const MAX_DIAGNOSTICS_SHOWN: usize = 50;

/// Every problem found in a scenario and the files it includes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    pub diagnostics: Vec<Diagnostic>,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, d) in self
            .diagnostics
            .iter()
            .take(MAX_DIAGNOSTICS_SHOWN)
            .enumerate()
        {
            if k > 0 {
                writeln!(f)?;
            }
            write!(f, "error: {d}")?;
        }
        let more = self.diagnostics.len().saturating_sub(MAX_DIAGNOSTICS_SHOWN);
        if more > 0 {
            write!(f, "\nerror: ... and {more} more problems in the same files")?;
        }
        Ok(())
    }
}

impl std::error::Error for InputError {}

impl From<Diagnostic> for InputError {
    fn from(d: Diagnostic) -> Self {
        InputError {
            diagnostics: vec![d],
        }
    }
}

/// Collects diagnostics for one file while building the checked model.
pub struct Collector<'a> {
    pub file: &'a Path,
    /// Prepended to every field path (`vehicle.` for a vehicle written inline).
    pub prefix: String,
    /// The folder included files must stay in (see `LoadOptions`).
    pub tree: Option<std::path::PathBuf>,
    /// The files read once (see `LoadOptions`), or `None` to read the disk.
    pub read_once: Option<std::sync::Arc<super::read_once::ReadOnce>>,
    pub found: Vec<Diagnostic>,
}

impl<'a> Collector<'a> {
    pub fn new(file: &'a Path) -> Self {
        Collector {
            file,
            prefix: String::new(),
            tree: None,
            read_once: None,
            found: Vec::new(),
        }
    }

    /// The text of an included file, from the files read once or from disk.
    pub fn read_text(&self, file: &Path) -> Result<String, InputError> {
        super::read_once::text_of(self.read_once.as_deref(), file)
    }

    /// Record a problem at `location` (a `Spanned` field's place) for field `path`.
    pub fn error(&mut self, location: Option<Location>, path: &str, message: impl Into<String>) {
        let path = format!("{}{path}", self.prefix);
        self.found
            .push(Diagnostic::new(self.file, location, &path, message.into()));
    }

    /// `Ok(value)` when nothing was recorded, else every recorded diagnostic.
    pub fn finish<T>(self, value: T) -> Result<T, InputError> {
        if self.found.is_empty() {
            Ok(value)
        } else {
            Err(InputError {
                diagnostics: self.found,
            })
        }
    }
}

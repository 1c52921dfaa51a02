//! The console form of check results: one line per check, then the closing tally.

use crate::text::{bounded, escape_controls};
use crate::units::significant;
use crate::validate::{CheckResult, Verdict};
use std::io::Write;

/// `significant(v, 4)` with an explicit sign.
fn signed(v: f64) -> String {
    let text = significant(v, 4);
    if v >= 0.0 { format!("+{text}") } else { text }
}

/// One line: scenario, check, reference, computed, deviation, verdict.
pub fn check_line(scenario: &str, r: &CheckResult) -> String {
    let c = &r.check;
    let unit = if c.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", c.unit)
    };
    let reference = format!("{}{unit}", significant(c.reference_si / c.unit_factor, 12));
    let computed = match r.computed_si {
        Some(v) => format!("{}{unit}", significant(v / c.unit_factor, 12)),
        None => "n/a".into(),
    };
    let deviation = match (r.deviation(), r.relative_deviation()) {
        (Some(d), Some(rel)) => format!("{}{unit} ({} %)", signed(d), signed(rel * 100.0)),
        (Some(d), None) => format!("{}{unit}", signed(d)),
        _ => "n/a".into(),
    };
    let mut line = format!(
        "{:<10} {} / {}: reference {reference}, computed {computed}, deviation {deviation}, tolerance {}",
        r.verdict.label(),
        escape_controls(scenario),
        escape_controls(&c.id),
        r.tolerance_text()
    );
    if let Some(note) = &r.note {
        let note = bounded(&escape_controls(note.trim_end()), MAX_NOTE_CHARS);
        line.push_str(&format!(" [{note}]"));
    }
    line
}

/// Longest note printed on a check's line, characters (the summary keeps it whole).
const MAX_NOTE_CHARS: usize = 1_000;

/// Standard output that a closed reader (`wingrange run | head -1`) ends quietly: once a
/// write fails, later lines are dropped and the run goes on (its reports are still written).
pub struct Printer<W: Write> {
    out: W,
    closed: bool,
}

impl<W: Write> Printer<W> {
    pub fn new(out: W) -> Self {
        Printer { out, closed: false }
    }
    /// Print `line` and a line feed, unless the output has closed.
    pub fn line(&mut self, line: &str) {
        if !self.closed {
            self.closed = writeln!(self.out, "{line}").is_err();
        }
    }
    /// Print `text` as it is, unless the output has closed.
    pub fn text(&mut self, text: &str) {
        if !self.closed {
            self.closed = self.out.write_all(text.as_bytes()).is_err();
        }
    }
    /// Flush; true when everything printed reached the output.
    pub fn finish(mut self) -> bool {
        !self.closed && self.out.flush().is_ok()
    }
}

/// Counts of verdicts.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub struct Tally {
    pub passed: usize,
    pub failed: usize,
    pub errata: usize,
    /// Report folders that could not be written.
    pub unwritten: usize,
}

impl Tally {
    pub fn add(&mut self, verdict: Verdict) {
        match verdict {
            Verdict::Pass => self.passed += 1,
            Verdict::Erratum => self.errata += 1,
            Verdict::Fail | Verdict::UnexpectedAgreement => self.failed += 1,
        }
    }
    /// `N passed, N failed` with `, N errata` and `, N reports NOT WRITTEN` when there are any.
    pub fn closing_line(&self) -> String {
        let mut line = format!("{} passed, {} failed", self.passed, self.failed);
        if self.errata > 0 {
            line.push_str(&format!(", {} errata", self.errata));
        }
        if self.unwritten > 0 {
            line.push_str(&format!(", {} reports NOT WRITTEN", self.unwritten));
        }
        line
    }
}

/// The console line of a record: the quantity at its point, in its unit, or why it has none.
pub fn record_line(
    scenario: &str,
    record: &crate::scenario::Record,
    value: &Result<f64, String>,
) -> String {
    let what = format!(
        "{} at {}",
        record.quantity.name(),
        crate::text::escape_controls(record.at.label())
    );
    let shown = match value {
        Ok(v) => format!(
            "{} {}",
            crate::units::significant(v / record.unit_factor, 9),
            record.unit
        ),
        Err(e) => format!("none ({e})"),
    };
    format!(
        "{:<10} {} / {what}: {}",
        "record",
        crate::text::escape_controls(scenario),
        shown.trim_end()
    )
}

/// `v` with `decimals` decimals, without the sign of a value that rounds to zero (an impact's
/// altitude of -1e-12 m prints as 0.00).
fn fixed(v: f64, decimals: usize) -> String {
    let text = format!("{v:.decimals$}");
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
        _ => text,
    }
}

/// The events table of one run (`run --events`): a header, then one line per event with
/// its time, altitude, speed, Mach number and mass, SI, in the order they happened.
pub fn events_table(scenario: &str, traj: &crate::sim::Trajectory) -> Vec<String> {
    let mut lines = vec![format!(
        "events of {}:\n  {:<28} {:<12} {:>14} {:>14} {:>13} {:>9} {:>13}",
        escape_controls(scenario),
        "event",
        "phase",
        "time s",
        "altitude m",
        "velocity m/s",
        "Mach",
        "mass kg"
    )];
    for e in &traj.events {
        let s = &e.sample;
        let mach = if s.forces.mach.is_finite() {
            format!("{:.4}", s.forces.mach)
        } else {
            "-".into()
        };
        lines.push(format!(
            "  {:<28} {:<12} {:>14} {:>14} {:>13} {mach:>9} {:>13}",
            escape_controls(&e.name),
            escape_controls(&e.phase),
            fixed(s.time_s, 4),
            fixed(s.state.altitude_m, 2),
            fixed(s.state.velocity_m_s, 3),
            fixed(s.state.mass_kg, 3)
        ));
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closing_line_does_not_look_clean_when_a_report_is_missing() {
        let mut tally = Tally::default();
        tally.add(Verdict::Pass);
        assert_eq!(tally.closing_line(), "1 passed, 0 failed");
        tally.unwritten = 1;
        assert_eq!(
            tally.closing_line(),
            "1 passed, 0 failed, 1 reports NOT WRITTEN"
        );
    }

    #[test]
    fn a_closed_output_ends_printing_quietly() {
        struct Closed;
        impl Write for Closed {
            fn write(&mut self, _: &[u8]) -> std::io::Result<usize> {
                Err(std::io::ErrorKind::BrokenPipe.into())
            }
            fn flush(&mut self) -> std::io::Result<()> {
                Ok(())
            }
        }
        let mut out = Printer::new(Closed);
        out.line("one");
        out.line("two");
        assert!(!out.finish());
    }
}

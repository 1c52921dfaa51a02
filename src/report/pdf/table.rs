//! The validation table (failures and errata first) and the errata section.

use super::layout::{Pages, TableType, table_row};
use crate::report::console::check_line;
use crate::suite::Outcome;
use crate::units::significant;
use crate::validate::{CheckResult, Verdict};

const SIZE: f32 = 7.0;
const LINE: f32 = 8.6;

/// Column titles and widths (pt); they add up to the page width between the margins.
const COLUMNS: [(&str, f32); 6] = [
    ("verdict", 62.0),
    ("scenario / check", 170.0),
    ("source", 262.0),
    ("reference", 84.0),
    ("computed", 84.0),
    ("deviation", 100.0),
];

/// Sort key: failures, then errata, then passes.
fn rank(v: Verdict) -> u8 {
    match v {
        Verdict::Fail | Verdict::UnexpectedAgreement => 0,
        Verdict::Erratum => 1,
        Verdict::Pass => 2,
    }
}

fn with_unit(v: f64, unit: &str) -> String {
    with_digits(v, unit, 6)
}

fn with_digits(v: f64, unit: &str, digits: usize) -> String {
    if unit.is_empty() {
        significant(v, digits)
    } else {
        format!("{} {unit}", significant(v, digits))
    }
}

/// The cells of one row.
pub fn cells(scenario: &str, r: &CheckResult) -> [String; 6] {
    let c = &r.check;
    let deviation = match (r.deviation(), r.relative_deviation()) {
        (Some(d), Some(rel)) => format!(
            "{} ({} %)",
            with_digits(d, &c.unit, 4),
            significant(rel * 100.0, 3)
        ),
        (Some(d), None) => with_digits(d, &c.unit, 4),
        _ => "n/a".into(),
    };
    [
        r.verdict.label().to_string(),
        format!("{scenario} / {}", c.id),
        c.source.clone(),
        with_unit(c.reference_si / c.unit_factor, &c.unit),
        r.computed_si
            .map_or("n/a".into(), |v| with_unit(v / c.unit_factor, &c.unit)),
        deviation,
    ]
}

/// Every check of every outcome, failures first, then errata, then passes.
pub fn ordered(outcomes: &[Outcome]) -> Vec<(&str, &CheckResult)> {
    let mut rows: Vec<(&str, &CheckResult)> = outcomes
        .iter()
        .flat_map(|o| o.checks.iter().map(move |r| (o.scenario.name.as_str(), r)))
        .collect();
    rows.sort_by_key(|(_, r)| rank(r.verdict));
    rows
}

const TYPE: TableType = TableType {
    size: SIZE,
    line: LINE,
};

fn row(pages: &mut Pages<'_>, cells: &[String], shade: Option<u8>) {
    let widths: Vec<f32> = COLUMNS.iter().map(|(_, w)| *w).collect();
    table_row(pages, cells, &widths, (TYPE, 6.0), shade);
}

/// The table, then the tally line.
pub fn validation_table(pages: &mut Pages<'_>, outcomes: &[Outcome], tally: &str) {
    pages.heading("Validation: every check, failures and errata first", 16.0);
    pages.paragraph(
        "Reference: the thesis's number (or a number derived from it, as the source says); computed: \
         wingrange's value; deviation relative to the reference. An erratum is a place where the thesis \
         is known to be wrong; its derivation follows the table.",
        9.0,
    );
    let header: Vec<String> = COLUMNS.iter().map(|(t, _)| t.to_string()).collect();
    row(pages, &header, Some(215));
    for (k, (scenario, r)) in ordered(outcomes).into_iter().enumerate() {
        let shade = if k % 2 == 1 { Some(243) } else { None };
        row(pages, &cells(scenario, r), shade);
    }
    pages.y += 6.0;
    pages.paragraph(&format!("Tally: {tally}"), 11.0);
}

/// Each erratum with the scenario's explanation.
pub fn errata(pages: &mut Pages<'_>, outcomes: &[Outcome]) {
    pages.new_page();
    pages.heading("Errata: where the thesis is wrong, and why", 16.0);
    for (scenario, r) in ordered(outcomes) {
        let Some(erratum) = &r.check.erratum else {
            continue;
        };
        pages.ensure(40.0);
        pages.paragraph(&check_line(scenario, r), 8.0);
        pages.paragraph(&format!("Why: {erratum}"), 9.0);
    }
}

//! The studies' pages: for each study whose results are in the reports folder, its
//! description, the verdicts of its checks, its tables (a sweep's or an optimisation's rows,
//! a Monte Carlo's statistics, a sensitivity's ranked elasticities) and its figures.

use super::layout::{MARGIN, PAGE_W, Pages, TableType, table_row};
use crate::report::figures::Chart;
use crate::validate::CheckResult;

const SIZE: f32 = 6.5;
const LINE: f32 = 8.0;

/// A table as text: its title, column titles and rows.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Table {
    pub title: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

/// What the report shows of one study.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StudySection {
    pub name: String,
    /// Where the results come from and what the study varies.
    pub description: String,
    pub checks: Vec<CheckResult>,
    pub tables: Vec<Table>,
    pub charts: Vec<Chart>,
}

const TYPE: TableType = TableType {
    size: SIZE,
    line: LINE,
};

fn row(pages: &mut Pages<'_>, cells: &[String], width: f32, shade: Option<u8>) {
    let widths = vec![width; cells.len()];
    table_row(pages, cells, &widths, (TYPE, 4.0), shade);
}

fn table(pages: &mut Pages<'_>, t: &Table) {
    pages.ensure(40.0);
    pages.paragraph(&t.title, 9.0);
    let width = (PAGE_W - 2.0 * MARGIN) / t.header.len().max(1) as f32;
    row(pages, &t.header, width, Some(215));
    for (k, r) in t.rows.iter().enumerate() {
        row(pages, r, width, (k % 2 == 1).then_some(243));
    }
    pages.y += 6.0;
}

/// The studies' pages, each study from a new page; its figures follow as the thesis's do.
pub fn study_pages(pages: &mut Pages<'_>, studies: &[StudySection], notes: &[String]) {
    if studies.is_empty() && notes.is_empty() {
        return;
    }
    pages.new_page();
    pages.heading("Studies", 16.0);
    pages.paragraph(
        "The studies whose results are in the reports folder (written by `wingrange run \
         <study file>`), with the verdicts of their checks, their tables and figures.",
        9.0,
    );
    for n in notes {
        pages.paragraph(&format!("Not included: {n}"), 9.0);
    }
    for s in studies {
        pages.new_page();
        pages.heading(&format!("Study {}", s.name), 14.0);
        pages.paragraph(&s.description, 9.0);
        if !s.checks.is_empty() {
            let rows: Vec<Vec<String>> = s
                .checks
                .iter()
                .map(|r| super::table::cells(&s.name, r).to_vec())
                .collect();
            let header = [
                "verdict",
                "study / check",
                "source",
                "reference",
                "computed",
                "deviation",
            ];
            table(
                pages,
                &Table {
                    title: "Checks".into(),
                    header: header.map(String::from).to_vec(),
                    rows,
                },
            );
        }
        for t in &s.tables {
            table(pages, t);
        }
    }
}

/// Every study's charts, in order.
pub fn charts(studies: &[StudySection]) -> Vec<Chart> {
    studies
        .iter()
        .flat_map(|s| s.charts.iter().cloned())
        .collect()
}

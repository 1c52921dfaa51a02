//! `reports/report.pdf`: a title page, the validation table (failures and errata first), the
//! errata with their explanations, and every figure as vector graphics (the figures' SVG drawn
//! by krilla-svg, text in the embedded font). The document carries no clock time: its date is
//! the one the caller gives (SOURCE_DATE_EPOCH), so the same inputs give the same bytes.

mod figures;
mod layout;
mod studies;
mod table;
mod text;

pub use studies::{StudySection, Table};

use crate::report::figures::Chart;
use crate::suite::Outcome;
use krilla::Document;
use krilla::metadata::{DateTime, Metadata};

/// What the title page says.
#[derive(Debug, Clone, Default)]
pub struct ReportInfo {
    pub version: String,
    /// `YYYY-MM-DD`, or empty for an undated report.
    pub date: String,
    pub revision: Option<String>,
    /// The closing tally line.
    pub tally: String,
    /// Notes on figures that could not be drawn.
    pub notes: Vec<String>,
    /// The studies shown (those whose results are in the reports folder).
    pub studies: Vec<StudySection>,
    /// Notes on studies that are not shown (no results yet, or results of another version).
    pub study_notes: Vec<String>,
}

/// The PDF bytes.
pub fn render(
    info: &ReportInfo,
    outcomes: &[Outcome],
    charts: &[Chart],
) -> Result<Vec<u8>, String> {
    let fonts = text::Fonts::load()?;
    let mut doc = Document::new();
    let mut pages = layout::Pages::new(&mut doc, &fonts);
    layout::title_page(&mut pages, info, outcomes);
    table::validation_table(&mut pages, outcomes, &info.tally);
    table::errata(&mut pages, outcomes);
    studies::study_pages(&mut pages, &info.studies, &info.study_notes);
    let mut all = charts.to_vec();
    all.extend(studies::charts(&info.studies));
    figures::figure_pages(&mut pages, &all, &info.notes)?;
    pages.finish();
    doc.set_metadata(metadata(info));
    doc.finish()
        .map_err(|e| format!("the PDF could not be written: {e:?}"))
}

fn metadata(info: &ReportInfo) -> Metadata {
    let mut m = Metadata::new()
        .title("wingrange validation report".into())
        .creator(format!("wingrange {}", info.version))
        .document_id(format!("wingrange-report-{}-{}", info.version, info.date));
    if let Some(date) = parse_date(&info.date) {
        m = m.creation_date(date);
    }
    m
}

fn parse_date(text: &str) -> Option<DateTime> {
    let mut parts = text.split('-').map(|p| p.parse::<u16>().ok());
    let (year, month, day) = (parts.next()??, parts.next()??, parts.next()??);
    Some(
        DateTime::new(year)
            .month(u8::try_from(month).ok()?)
            .day(u8::try_from(day).ok()?),
    )
}

/// `YYYY-MM-DD` (UTC) of a Unix time in seconds (civil-from-days, H. Hinnant's algorithm).
pub fn date_from_unix(seconds: i64) -> String {
    let days = seconds.div_euclid(86_400);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02}")
}

#[cfg(test)]
mod tests {
    #[test]
    fn unix_dates() {
        assert_eq!(super::date_from_unix(0), "1970-01-01");
        assert_eq!(super::date_from_unix(951_782_400), "2000-02-29");
        assert_eq!(super::date_from_unix(1_765_756_800), "2025-12-15");
    }
}

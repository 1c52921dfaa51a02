//! Where the parts of a figure go: bands for title, plot, legend and caption, the legend's
//! entries wrapped into rows and the caption wrapped into lines, by the font's own widths.

use super::chart::{Chart, MarkKind};
use super::font::FAMILY;
use plotters::coord::Shift;
use plotters::prelude::*;

pub const TITLE_SIZE: f64 = 24.0;
pub const LEGEND_SIZE: f64 = 15.0;
pub const CAPTION_SIZE: f64 = 13.0;
pub const LABEL_SIZE: f64 = 15.0;
pub const TITLE_BAND: i32 = 48;
pub const LEGEND_ROW: i32 = 22;
pub const LEGEND_SAMPLE: i32 = 30;
pub const CAPTION_LINE: i32 = 17;
pub const SIDE_MARGIN: i32 = 20;

/// One legend entry: the series it shows and its place in the legend band.
pub struct LegendEntry {
    pub series: usize,
    pub x: i32,
    pub y: i32,
}

/// The figure's areas.
pub struct Bands<'a, DB: DrawingBackend> {
    pub title: DrawingArea<DB, Shift>,
    pub plot: DrawingArea<DB, Shift>,
    pub legend: DrawingArea<DB, Shift>,
    pub caption: DrawingArea<DB, Shift>,
    pub legend_entries: Vec<LegendEntry>,
    /// Keys for the marked-point symbols, when the chart has marks.
    pub mark_keys: Vec<(&'a str, MarkKind)>,
    pub mark_key_x: i32,
    pub mark_key_y: i32,
    pub caption_lines: Vec<String>,
}

fn text_width<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, text: &str, size: f64) -> i32 {
    let font = TextStyle::from((FAMILY, size).into_font());
    area.estimate_text_size(text, &font)
        .map_or(text.len() as i32 * (size as i32 / 2 + 1), |(w, _)| w as i32)
}

/// Split `root` into bands sized for this chart's legend and caption.
pub fn bands<'a, DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &'a Chart,
) -> Bands<'a, DB> {
    let (width, height) = root.dim_in_pixel();
    let usable = width as i32 - 2 * SIDE_MARGIN;
    let (entries, mut rows) = legend_rows(root, chart, usable);
    let mut mark_keys = vec![];
    let kinds = [
        (MarkKind::Reference, "thesis value"),
        (MarkKind::Computed, "wingrange value"),
        (MarkKind::GridBest, "best on the grid"),
        (MarkKind::Optimum, "optimiser's optimum"),
        (MarkKind::Event, "event"),
    ];
    for (kind, text) in kinds {
        if chart.marks.iter().any(|m| m.kind == kind) {
            mark_keys.push((text, kind));
        }
    }
    let mark_key_y = rows * LEGEND_ROW;
    if !mark_keys.is_empty() {
        rows += 1;
    }
    // ab_glyph's estimate runs a little short of the drawn width: keep a reserve.
    let caption_lines = wrap(root, &chart.caption, CAPTION_SIZE, usable - 40);
    let legend_h = rows * LEGEND_ROW + 6;
    let caption_h = caption_lines.len() as i32 * CAPTION_LINE + 8;
    let (title, rest) = root.split_vertically(TITLE_BAND);
    let plot_h = height as i32 - TITLE_BAND - legend_h - caption_h;
    let (plot, rest) = rest.split_vertically(plot_h.max(100));
    let (legend, caption) = rest.split_vertically(legend_h);
    Bands {
        title,
        plot,
        legend: legend.margin(0, 0, SIDE_MARGIN, SIDE_MARGIN),
        caption: caption.margin(4, 0, 0, 0),
        legend_entries: entries,
        mark_keys,
        mark_key_x: 0,
        mark_key_y,
        caption_lines,
    }
}

/// Legend entries (one per distinct label) laid out left to right, wrapping at `usable`.
fn legend_rows<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &Chart,
    usable: i32,
) -> (Vec<LegendEntry>, i32) {
    let mut entries: Vec<LegendEntry> = vec![];
    let mut seen: Vec<&str> = vec![];
    let (mut x, mut row) = (0, 0);
    for (i, s) in chart.series.iter().enumerate() {
        if s.label.is_empty() || seen.contains(&s.label.as_str()) {
            continue;
        }
        seen.push(&s.label);
        let extra = if chart.y2.is_some() && s.side == super::chart::Side::Right {
            " (right axis)"
        } else {
            ""
        };
        let w =
            LEGEND_SAMPLE + 6 + text_width(root, &format!("{}{extra}", s.label), LEGEND_SIZE) + 24;
        if x > 0 && x + w > usable {
            x = 0;
            row += 1;
        }
        entries.push(LegendEntry {
            series: i,
            x,
            y: row * LEGEND_ROW,
        });
        x += w;
    }
    let rows = if entries.is_empty() { 0 } else { row + 1 };
    (entries, rows)
}

/// `text` wrapped at spaces into lines no wider than `width` pixels (explicit newlines kept).
pub fn wrap<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    text: &str,
    size: f64,
    width: i32,
) -> Vec<String> {
    let mut lines = vec![];
    for paragraph in text.lines() {
        let mut line = String::new();
        for word in paragraph.split_whitespace() {
            let candidate = if line.is_empty() {
                word.to_string()
            } else {
                format!("{line} {word}")
            };
            if !line.is_empty() && text_width(area, &candidate, size) > width {
                lines.push(std::mem::replace(&mut line, word.to_string()));
            } else {
                line = candidate;
            }
        }
        if !line.is_empty() {
            lines.push(line);
        }
    }
    lines
}

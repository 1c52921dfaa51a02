//! Pages as lists of drawing operations, laid out top to bottom with a cursor and emitted at
//! the end (A4 landscape, points, y down).

use super::ReportInfo;
use super::text::Fonts;
use crate::report::figures::font::DEJAVU_SANS;
use crate::suite::Outcome;
use krilla::Document;
use krilla::color::rgb;
use krilla::geom::{PathBuilder, Rect, Size, Transform};
use krilla::page::PageSettings;
use krilla::paint::Fill;
use krilla_svg::{SurfaceExt, SvgSettings};

pub const PAGE_W: f32 = 842.0;
pub const PAGE_H: f32 = 595.0;
pub const MARGIN: f32 = 40.0;
pub const BOTTOM: f32 = PAGE_H - MARGIN;

/// One drawing operation.
pub enum Op {
    Text {
        x: f32,
        y: f32,
        size: f32,
        text: String,
    },
    /// A filled grey rectangle (table header, row shading).
    Shade {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        grey: u8,
    },
    /// An SVG document scaled into a box.
    Svg {
        x: f32,
        y: f32,
        w: f32,
        h: f32,
        svg: String,
    },
}

/// The document being laid out.
pub struct Pages<'a> {
    doc: &'a mut Document,
    pub fonts: &'a Fonts,
    pages: Vec<Vec<Op>>,
    /// Baseline of the next line.
    pub y: f32,
}

impl<'a> Pages<'a> {
    pub fn new(doc: &'a mut Document, fonts: &'a Fonts) -> Self {
        Pages {
            doc,
            fonts,
            pages: vec![vec![]],
            y: MARGIN,
        }
    }

    pub fn new_page(&mut self) {
        if self.pages.last().is_some_and(|p| !p.is_empty()) {
            self.pages.push(vec![]);
        }
        self.y = MARGIN;
    }

    /// Start a new page unless `height` pt still fit on this one.
    pub fn ensure(&mut self, height: f32) {
        if self.y + height > BOTTOM {
            self.new_page();
        }
    }

    pub fn push(&mut self, op: Op) {
        if let Some(page) = self.pages.last_mut() {
            page.push(op);
        }
    }

    pub fn text(&mut self, x: f32, y: f32, size: f32, text: &str) {
        self.push(Op::Text {
            x,
            y,
            size,
            text: text.to_string(),
        });
    }

    /// A heading on a fresh line, with space around it.
    pub fn heading(&mut self, text: &str, size: f32) {
        self.ensure(size * 3.0);
        self.y += size;
        self.text(MARGIN, self.y, size, text);
        self.y += size * 0.8;
    }

    /// A wrapped paragraph across the page width.
    pub fn paragraph(&mut self, text: &str, size: f32) {
        let lines = self.fonts.wrap(text, size, PAGE_W - 2.0 * MARGIN);
        for line in lines {
            self.ensure(size * 1.4);
            self.y += size * 1.35;
            self.text(MARGIN, self.y, size, &line);
        }
        self.y += size * 0.6;
    }

    /// Emit every page into the document, numbered in the footer.
    pub fn finish(self) {
        let total = self.pages.len();
        let fonts = self.fonts;
        for (k, ops) in self.pages.into_iter().enumerate() {
            let Some(settings) = PageSettings::from_wh(PAGE_W, PAGE_H) else {
                continue;
            };
            let mut page = self.doc.start_page_with(settings);
            let mut surface = page.surface();
            for op in &ops {
                emit(&mut surface, fonts, op);
            }
            let footer = format!("wingrange validation report, page {} of {total}", k + 1);
            fonts.draw(&mut surface, MARGIN, PAGE_H - 18.0, 8.0, &footer);
            surface.finish();
            page.finish();
        }
    }
}

fn emit(surface: &mut krilla::surface::Surface, fonts: &Fonts, op: &Op) {
    match op {
        Op::Text { x, y, size, text } => fonts.draw(surface, *x, *y, *size, text),
        Op::Shade { x, y, w, h, grey } => {
            let Some(rect) = Rect::from_xywh(*x, *y, *w, *h) else {
                return;
            };
            let mut path = PathBuilder::new();
            path.push_rect(rect);
            let Some(path) = path.finish() else { return };
            surface.set_fill(Some(Fill {
                paint: rgb::Color::new(*grey, *grey, *grey).into(),
                ..Fill::default()
            }));
            surface.draw_path(&path);
            surface.set_fill(Some(Fill::default()));
        }
        Op::Svg { x, y, w, h, svg } => draw_svg(surface, *x, *y, *w, *h, svg),
    }
}

/// Parse `svg` with only the embedded font known (no system fonts: text never falls back to
/// whatever the machine has, and is never dropped) and draw it into the box.
fn draw_svg(surface: &mut krilla::surface::Surface, x: f32, y: f32, w: f32, h: f32, svg: &str) {
    let mut options = usvg::Options::default();
    options.fontdb_mut().load_font_data(DEJAVU_SANS.to_vec());
    options.font_family = crate::report::figures::font::FAMILY.to_string();
    let Ok(tree) = usvg::Tree::from_str(svg, &options) else {
        return;
    };
    let Some(size) = Size::from_wh(w, h) else {
        return;
    };
    surface.push_transform(&Transform::from_translate(x, y));
    surface.draw_svg(&tree, size, SvgSettings::default());
    surface.pop();
}

/// The title page.
pub fn title_page(pages: &mut Pages<'_>, info: &ReportInfo, outcomes: &[Outcome]) {
    pages.y = 120.0;
    pages.heading("wingrange validation report", 28.0);
    pages.paragraph(
        "The 1949 Caltech thesis \"Winged Rocket Performance Analysis\", rebuilt as declarative \
         scenarios, flown by an adaptive ODE integrator and checked against the thesis's own numbers.",
        12.0,
    );
    let date = if info.date.is_empty() {
        "undated (SOURCE_DATE_EPOCH not set)"
    } else {
        &info.date
    };
    let mut lines = vec![
        format!("wingrange version {}", info.version),
        format!("date: {date}"),
        format!(
            "revision: {}",
            info.revision.as_deref().unwrap_or("not available")
        ),
        format!("checks: {}", info.tally),
        numerics(outcomes),
    ];
    lines.push(format!("scenarios run ({}):", outcomes.len()));
    for line in lines {
        pages.paragraph(&line, 12.0);
    }
    let names: Vec<&str> = outcomes.iter().map(|o| o.scenario.name.as_str()).collect();
    pages.paragraph(&names.join(", "), 10.0);
    pages.new_page();
}

/// The integration settings the flown scenarios (those with phases) ran with, each distinct
/// one with how many ran with it, in the order they first appear.
fn numerics(outcomes: &[Outcome]) -> String {
    use crate::scenario::{Location, Method};
    let mut seen: Vec<(String, usize)> = Vec::new();
    for o in outcomes.iter().filter(|o| !o.scenario.phases.is_empty()) {
        let s = &o.scenario.solver;
        let events = match (s.method, s.location) {
            (Method::Dop853, Location::Interpolant) => {
                "events located on its continuous extension of order 7"
            }
            _ => "events located on exact trial steps",
        };
        let text = format!(
            "{}, rtol {:e}, atol {:e}, {events}",
            s.method.name(),
            s.rtol,
            s.atol
        );
        match seen.iter_mut().find(|(t, _)| *t == text) {
            Some((_, n)) => *n += 1,
            None => seen.push((text, 1)),
        }
    }
    let parts: Vec<String> = (seen.iter())
        .map(|(t, n)| format!("{t} ({n} flown)"))
        .collect();
    format!("integration: {}", parts.join("; "))
}

/// The type size and line pitch of a table, pt.
#[derive(Debug, Clone, Copy)]
pub struct TableType {
    pub size: f32,
    pub line: f32,
}

/// One table row at the page's cursor: each cell wrapped to its column's width (less
/// `pad` pt), the row as tall as its tallest cell, shaded `grey` if given.
pub fn table_row(
    pages: &mut Pages<'_>,
    cells: &[String],
    widths: &[f32],
    (kind, pad): (TableType, f32),
    shade: Option<u8>,
) {
    let wrapped: Vec<Vec<String>> = cells
        .iter()
        .zip(widths)
        .map(|(text, w)| pages.fonts.wrap(text, kind.size, w - pad))
        .collect();
    let lines = wrapped.iter().map(Vec::len).max().unwrap_or(1) as f32;
    let height = lines * kind.line + pad / 2.0;
    pages.ensure(height);
    let top = pages.y;
    if let Some(grey) = shade {
        pages.push(Op::Shade {
            x: MARGIN,
            y: top,
            w: widths.iter().sum(),
            h: height,
            grey,
        });
    }
    let mut x = MARGIN + 2.0;
    for (cell, w) in wrapped.iter().zip(widths) {
        for (k, line) in cell.iter().enumerate() {
            pages.text(x, top + kind.line * (k as f32 + 1.0), kind.size, line);
        }
        x += w;
    }
    pages.y = top + height;
}

//! Drawing a [`Chart`] with plotters, on any backend: title band, plot with grid and axis
//! labels, legend band under the plot (so it never covers data), caption band at the bottom.

use super::chart::{COLOURS, Chart, HEIGHT, Line, MarkKind, Side, WIDTH};
use super::font::{self, FAMILY};
use super::layout::{self, Bands};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// Line colours, by series colour index (cycled).
const PALETTE: [RGBColor; COLOURS] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
];

pub fn color(index: usize) -> RGBColor {
    PALETTE[index % PALETTE.len()]
}

type DrawResult = Result<(), String>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Render `chart` as PNG bytes (RGB, 8 bit), deflated at zlib level 1 with every row
/// filtered `Up` (see `encode_png`).
pub fn png(chart: &Chart) -> Result<Vec<u8>, String> {
    let mut pixels = vec![0u8; (WIDTH * HEIGHT * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (WIDTH, HEIGHT)).into_drawing_area();
        draw(&root, chart)?;
        root.present().map_err(err)?;
    }
    encode_png(&pixels)
}

/// `pixels` (RGB, 8 bit, `WIDTH` x `HEIGHT`) as PNG bytes. The pixels are lossless whatever
/// the setting; the setting trades size for time. The png crate's default (zlib level 6,
/// adaptive row filters) spent about 80 % of a scenario report's time deflating (8.5 ms a
/// plot); level 1 with the `Up` filter (each row minus the row above: a plot's rows are
/// mostly alike) is 3.5-5x faster for files about 40 % larger (docs/performance.md, "End to
/// end: `wingrange run` with and without plots"). Same pixels, same settings, same bytes.
fn encode_png(pixels: &[u8]) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, WIDTH, HEIGHT);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    encoder.set_deflate_compression(png::DeflateCompression::Level(1));
    encoder.set_filter(png::Filter::Up);
    let mut writer = encoder.write_header().map_err(err)?;
    writer.write_image_data(pixels).map_err(err)?;
    writer.finish().map_err(err)?;
    Ok(out)
}

/// Render `chart` as SVG text.
pub fn svg(chart: &Chart) -> Result<String, String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, (WIDTH, HEIGHT)).into_drawing_area();
        draw(&root, chart)?;
        root.present().map_err(err)?;
    }
    // A browser without DejaVu Sans falls back to a generic sans-serif (metrics alike).
    let named = format!("font-family=\"{FAMILY}\"");
    let with_fallback = format!("font-family=\"{FAMILY}, sans-serif\"");
    Ok(text.replace(&named, &with_fallback))
}

/// Draw the whole figure on `root`.
pub fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, chart: &Chart) -> DrawResult {
    if !font::register() {
        return Err("the embedded font could not be read".into());
    }
    root.fill(&WHITE).map_err(err)?;
    let bands = layout::bands(root, chart);
    draw_title(&bands, chart)?;
    super::plot::draw_plot(&bands.plot, chart)?;
    draw_legend(&bands, chart)?;
    draw_caption(&bands)
}

fn draw_title<DB: DrawingBackend>(bands: &Bands<DB>, chart: &Chart) -> DrawResult {
    let style = (FAMILY, layout::TITLE_SIZE).into_font().color(&BLACK).pos(
        plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Center,
            plotters::style::text_anchor::VPos::Center,
        ),
    );
    let (w, h) = bands.title.dim_in_pixel();
    bands
        .title
        .draw_text(&chart.title, &style, (w as i32 / 2, h as i32 / 2))
        .map_err(err)
}

fn draw_legend<DB: DrawingBackend>(bands: &Bands<DB>, chart: &Chart) -> DrawResult {
    let style = (FAMILY, layout::LEGEND_SIZE).into_font().color(&BLACK);
    for entry in &bands.legend_entries {
        let s = &chart.series[entry.series];
        let y = entry.y + layout::LEGEND_ROW / 2;
        let sample = vec![(entry.x, y), (entry.x + layout::LEGEND_SAMPLE, y)];
        let stroke = color(s.color).stroke_width(2);
        match s.line {
            Line::Dashed => bands
                .legend
                .draw(&DashedPathElement::new(sample, 6, 4, stroke))
                .map_err(err)?,
            Line::Points => bands
                .legend
                .draw(&Circle::new(
                    (entry.x + layout::LEGEND_SAMPLE / 2, y),
                    4,
                    color(s.color).filled(),
                ))
                .map_err(err)?,
            Line::Filled => bands
                .legend
                .draw(&Rectangle::new(
                    [(entry.x, y - 6), (entry.x + layout::LEGEND_SAMPLE, y + 6)],
                    color(s.color).mix(0.55).filled(),
                ))
                .map_err(err)?,
            _ => bands
                .legend
                .draw(&PathElement::new(sample, stroke))
                .map_err(err)?,
        }
        let label = match (s.side, &chart.y2) {
            (Side::Right, Some(_)) => format!("{} (right axis)", s.label),
            _ => s.label.clone(),
        };
        bands
            .legend
            .draw_text(
                &label,
                &style,
                (entry.x + layout::LEGEND_SAMPLE + 6, entry.y + 3),
            )
            .map_err(err)?;
    }
    for (k, (text, kind)) in bands.mark_keys.iter().enumerate() {
        let x = bands.mark_key_x + 190 * k as i32;
        let y = bands.mark_key_y + layout::LEGEND_ROW / 2;
        draw_mark_symbol(&bands.legend, (x + 10, y), *kind)?;
        bands
            .legend
            .draw_text(text, &style, (x + 22, bands.mark_key_y + 3))
            .map_err(err)?;
    }
    Ok(())
}

/// The symbol of a marked point: open black circle (thesis), filled red dot (wingrange),
/// black diamond (an optimiser's optimum), black square (event).
pub fn draw_mark_symbol<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    at: (i32, i32),
    kind: MarkKind,
) -> DrawResult {
    match kind {
        MarkKind::Reference => area
            .draw(&Circle::new(at, 7, BLACK.stroke_width(2)))
            .map_err(err),
        MarkKind::Computed | MarkKind::GridBest => area
            .draw(&Circle::new(at, 5, RGBColor(200, 0, 0).filled()))
            .map_err(err),
        MarkKind::Optimum => area
            .draw(&Polygon::new(
                vec![
                    (at.0, at.1 - 7),
                    (at.0 + 7, at.1),
                    (at.0, at.1 + 7),
                    (at.0 - 7, at.1),
                ],
                BLACK.filled(),
            ))
            .map_err(err),
        MarkKind::Note => Ok(()),
        MarkKind::Event => area
            .draw(&Rectangle::new(
                [(at.0 - 4, at.1 - 4), (at.0 + 4, at.1 + 4)],
                BLACK.filled(),
            ))
            .map_err(err),
    }
}

fn draw_caption<DB: DrawingBackend>(bands: &Bands<DB>) -> DrawResult {
    let style = (FAMILY, layout::CAPTION_SIZE)
        .into_font()
        .color(&RGBColor(60, 60, 60));
    for (k, line) in bands.caption_lines.iter().enumerate() {
        bands
            .caption
            .draw_text(
                line,
                &style,
                (layout::SIDE_MARGIN, k as i32 * layout::CAPTION_LINE),
            )
            .map_err(err)?;
    }
    Ok(())
}

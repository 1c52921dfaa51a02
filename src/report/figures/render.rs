//! Drawing a [`Chart`] with plotters, on any backend: title band, plot with grid and axis
//! labels, legend band under the plot (so it never covers data), caption band at the bottom.

use super::chart::{COLOURS, Chart, HEIGHT, Line, MarkKind, Side, WIDTH};
use super::font::{self, FAMILY};
use super::glyph_cache::CachedText;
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
/// filtered `Up` (see `encode_png`). The pixel buffer is this thread's, kept from one plot to
/// the next: the drawing starts by filling it white, so a new buffer would be zeroed (2 MB,
/// as long as drawing a plot's lines) only to be overwritten.
pub fn png(chart: &Chart) -> Result<Vec<u8>, String> {
    thread_local! {
        static PIXELS: std::cell::RefCell<Vec<u8>> = const { std::cell::RefCell::new(Vec::new()) };
    }
    PIXELS.with_borrow_mut(|pixels| {
        pixels.resize((WIDTH * HEIGHT * 3) as usize, 0);
        {
            let bitmap = BitMapBackend::with_buffer(pixels, (WIDTH, HEIGHT));
            let root = CachedText::bitmap(bitmap).into_drawing_area();
            draw(&root, chart)?;
            root.present().map_err(err)?;
        }
        encode_png(pixels)
    })
}

/// `pixels` (RGB, 8 bit, `WIDTH` x `HEIGHT`) as PNG bytes. The pixels are lossless whatever
/// the setting; the setting trades size for time. The png crate's default (zlib level 6,
/// adaptive row filters) spent about 80 % of a scenario report's time deflating (8.5 ms a
/// plot); level 1 with the `Up` filter (each row minus the row above: a plot's rows are
/// mostly alike) is 3.5-5x faster for files about 40 % larger (docs/performance.md, "End to
/// end: `wingrange run` with and without plots"). The rows are filtered here and deflated
/// in one call ([`filtered_up`], [`zlib_deflated`]: miniz_oxide, the deflate the png crate
/// itself uses): the png crate hands flate2 each row as two writes, and flate2 1.1.11's
/// miniz backend zeroes its whole 32 kB output buffer on every write, which cost more than
/// the deflate itself (docs/performance.md, "Plots without the zeroed buffers and with
/// glyphs drawn once"). The png crate writes the header, the one `IDAT` chunk and the end.
/// Same pixels and settings as the png crate's own encoding, the same bytes every run.
fn encode_png(pixels: &[u8]) -> Result<Vec<u8>, String> {
    let zlib = zlib_deflated(&filtered_up(pixels))?;
    let mut out = Vec::with_capacity(zlib.len() + PNG_FRAME_BYTES);
    let mut encoder = png::Encoder::new(&mut out, WIDTH, HEIGHT);
    encoder.set_color(png::ColorType::Rgb);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(err)?;
    writer.write_chunk(png::chunk::IDAT, &zlib).map_err(err)?;
    writer.finish().map_err(err)?;
    Ok(out)
}

/// The zlib level of the plots' PNG data (1: fastest of zlib's levels).
const PNG_ZLIB_LEVEL: u8 = 1;

/// `data` as a zlib stream at [`PNG_ZLIB_LEVEL`] (miniz_oxide's `compress_to_vec_zlib`, whose
/// output buffer starts at half the input, zeroed: 1 MB for a plot that deflates to about
/// 100 kB; here it starts at 1/16 and doubles as needed).
fn zlib_deflated(mut data: &[u8]) -> Result<Vec<u8>, String> {
    use miniz_oxide::deflate::core::{
        CompressorOxide, TDEFLFlush, TDEFLStatus, compress, create_comp_flags_from_zip_params,
    };
    const ZLIB_WRAPPER: i32 = 1;
    let flags = create_comp_flags_from_zip_params(PNG_ZLIB_LEVEL.into(), ZLIB_WRAPPER, 0);
    let mut compressor = CompressorOxide::new(flags);
    let mut out = vec![0; (data.len() / 16).max(64)];
    let mut written = 0;
    loop {
        let (status, read, wrote) = compress(
            &mut compressor,
            data,
            &mut out[written..],
            TDEFLFlush::Finish,
        );
        written += wrote;
        match status {
            TDEFLStatus::Done => {
                out.truncate(written);
                return Ok(out);
            }
            TDEFLStatus::Okay => {
                data = &data[read.min(data.len())..];
                let grown = 2 * out.len();
                out.resize(grown, 0);
            }
            failed => return Err(format!("deflate failed ({failed:?})")),
        }
    }
}

/// Room for a PNG's signature, header, chunk frames and end, bytes.
const PNG_FRAME_BYTES: usize = 64;

/// The PNG image data of `pixels` (RGB, 8 bit, `WIDTH` wide) before deflate: each row
/// preceded by its filter type, 2 (`Up`), and stored as Filt(x) = Orig(x) - Orig(b) mod 256,
/// b the byte above x (0 above the first row): W3C, *Portable Network Graphics (PNG)
/// Specification*, Section 9, "Filtering".
fn filtered_up(pixels: &[u8]) -> Vec<u8> {
    const UP: u8 = 2;
    let row = 3 * WIDTH as usize;
    let mut out = Vec::with_capacity(pixels.len() + pixels.len() / row);
    let mut above: &[u8] = &[];
    for line in pixels.chunks(row) {
        out.push(UP);
        if above.is_empty() {
            out.extend_from_slice(line);
        } else {
            out.extend(line.iter().zip(above).map(|(x, b)| x.wrapping_sub(*b)));
        }
        above = line;
    }
    out
}

/// Render `chart` as SVG text.
pub fn svg(chart: &Chart) -> Result<String, String> {
    let mut text = String::new();
    {
        let backend = SVGBackend::with_string(&mut text, (WIDTH, HEIGHT));
        let root = CachedText::measuring(backend).into_drawing_area();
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A decoder reads back the pixels that were encoded: rows alike and unlike (the `Up`
    /// filter's differences wrap around 0 and 255), through the one deflate call.
    #[test]
    fn encoded_png_decodes_to_its_pixels() {
        let pixels: Vec<u8> = (0..WIDTH * HEIGHT * 3)
            .map(|i| {
                let (row, col) = (i / (3 * WIDTH), i % (3 * WIDTH));
                if row % 7 == 0 {
                    (col * 31 + row) as u8
                } else {
                    255 - (col % 5) as u8
                }
            })
            .collect();
        let bytes = encode_png(&pixels).expect("encoded");
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .expect("a PNG");
        let mut decoded = vec![0; reader.output_buffer_size().expect("a size")];
        let frame = reader.next_frame(&mut decoded).expect("a frame");
        assert_eq!((frame.width, frame.height), (WIDTH, HEIGHT));
        assert_eq!(frame.color_type, png::ColorType::Rgb);
        assert_eq!(&decoded[..frame.buffer_size()], &pixels[..]);
    }
}

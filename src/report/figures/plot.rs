//! The plot proper: axes with labels and units, grid, series, marked points and vertical
//! markers, with an optional right-hand axis.

use super::chart::{Chart, Line, Mark, Series, Side};
use super::font::FAMILY;
use super::layout::LABEL_SIZE;
use super::render::{color, draw_mark_symbol};
use super::ticks::{format_tick, padded};
use plotters::chart::DualCoordChartContext;
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

type Plot<'a, DB> = DualCoordChartContext<
    'a,
    DB,
    Cartesian2d<RangedCoordf64, RangedCoordf64>,
    Cartesian2d<RangedCoordf64, RangedCoordf64>,
>;

fn err<E: std::fmt::Display>(e: E) -> String {
    e.to_string()
}

/// Pixels of the y label area (left and, with a second axis, right).
const Y_LABEL_AREA: u32 = 95;
const X_LABEL_AREA: u32 = 55;

/// The three ranges (x, left y, right y) the chart is drawn on.
fn ranges(chart: &Chart, plot_px: (u32, u32)) -> [(f64, f64); 3] {
    let data = chart.data_ranges();
    let mut x = chart.x.range.unwrap_or_else(|| padded(data[0], false));
    let mut y = chart.y.range.unwrap_or_else(|| padded(data[1], true));
    let y2 = match &chart.y2 {
        Some(axis) => axis.range.unwrap_or_else(|| padded(data[2], true)),
        None => y,
    };
    if chart.equal_aspect {
        (x, y) = equal_aspect(x, y, plot_px);
    }
    let y2 = match &chart.y2 {
        Some(axis) if axis.range.is_none() => zero_aligned(y, y2),
        _ => y2,
    };
    [x, y, y2]
}

/// A right-hand range that starts at zero, extended below so that its zero is level with the
/// left axis's zero when the left range reaches below zero: the two curves' zeros (altitude
/// and velocity at launch) are then drawn at one height.
fn zero_aligned(left: (f64, f64), right: (f64, f64)) -> (f64, f64) {
    if right.0 == 0.0 && right.1 > 0.0 && left.0 < 0.0 && left.1 > 0.0 {
        (-right.1 * (-left.0) / left.1, right.1)
    } else {
        right
    }
}

/// Widen one range so that a unit is as long on x as on y.
fn equal_aspect(x: (f64, f64), y: (f64, f64), (w, h): (u32, u32)) -> ((f64, f64), (f64, f64)) {
    let (sx, sy) = ((x.1 - x.0) / w as f64, (y.1 - y.0) / h as f64);
    if sx > sy {
        let half = sx * h as f64 / 2.0;
        let mid = (y.0 + y.1) / 2.0;
        (x, (mid - half, mid + half))
    } else {
        let half = sy * w as f64 / 2.0;
        let mid = (x.0 + x.1) / 2.0;
        ((mid - half, mid + half), y)
    }
}

pub fn draw_plot<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), String> {
    let (w, h) = area.dim_in_pixel();
    let right = if chart.y2.is_some() { Y_LABEL_AREA } else { 30 };
    let left = y_label_area(area, chart);
    let plot_px = (
        w.saturating_sub(left + right + 20).max(1),
        h.saturating_sub(X_LABEL_AREA + 20).max(1),
    );
    let [x, y, y2] = ranges(chart, plot_px);
    let mut ctx = ChartBuilder::on(area)
        .margin(10)
        .x_label_area_size(X_LABEL_AREA)
        .y_label_area_size(left)
        .right_y_label_area_size(right)
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(err)?
        .set_secondary_coord(x.0..x.1, y2.0..y2.1);
    draw_axes(&mut ctx, chart)?;
    for m in &chart.markers {
        draw_marker(
            &mut ctx,
            m.x,
            &m.label,
            y,
            chart.markers.iter().position(|k| k == m),
        )?;
    }
    for s in &chart.series {
        draw_series(&mut ctx, s, x, if s.side == Side::Right { y2 } else { y })?;
    }
    let pixels: Vec<(i32, i32)> = chart.marks.iter().map(|m| mark_pixel(&ctx, m)).collect();
    for m in &chart.marks {
        draw_mark(&ctx, m, &pixels)?;
    }
    Ok(())
}

/// One series on its axis (`y_range` its vertical range): lines and dots cut at the frame, bars
/// filled.
fn draw_series<DB: DrawingBackend>(
    ctx: &mut Plot<'_, DB>,
    s: &Series,
    x: (f64, f64),
    y_range: (f64, f64),
) -> Result<(), String> {
    let closed = matches!(s.line, Line::Outline | Line::Filled);
    let runs = finite_runs(&s.points, closed);
    // Bars are filled shapes: plotters pins their corners to the frame, which is their
    // clipped shape. A line or a dot outside the axes is cut at the frame instead.
    let runs: Vec<Vec<(f64, f64)>> = match s.line {
        Line::Filled => runs,
        _ => runs
            .iter()
            .flat_map(|r| clipped(r, x, y_range, s.line == Line::Points))
            .collect(),
    };
    for run in runs {
        let style = color(s.color).stroke_width(2);
        if s.line == Line::Points {
            let dots = run
                .iter()
                .map(|&p| Circle::new(p, 3, color(s.color).mix(0.6).filled()));
            match s.side {
                Side::Left => ctx.draw_series(dots).map(|_| ()),
                Side::Right => ctx.draw_secondary_series(dots).map(|_| ()),
            }
            .map_err(err)?;
            continue;
        }
        if s.line == Line::Filled {
            let fill = color(s.color).mix(0.55).filled();
            let bar = std::iter::once(Polygon::new(run.clone(), fill));
            match s.side {
                Side::Left => ctx.draw_series(bar).map(|_| ()),
                Side::Right => ctx.draw_secondary_series(bar).map(|_| ()),
            }
            .map_err(err)?;
        }
        match (s.side, s.line) {
            (Side::Right, Line::Dashed) => ctx
                .draw_secondary_series(DashedLineSeries::new(run, 9, 6, style))
                .map(|_| ()),
            (Side::Right, _) => ctx
                .draw_secondary_series(LineSeries::new(run, style))
                .map(|_| ()),
            (Side::Left, Line::Dashed) => ctx
                .draw_series(DashedLineSeries::new(run, 9, 6, style))
                .map(|_| ()),
            (Side::Left, _) => ctx.draw_series(LineSeries::new(run, style)).map(|_| ()),
        }
        .map_err(err)?;
    }
    Ok(())
}

/// Pixels of the left label area: the default, or wide enough for the longest category.
fn y_label_area<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, chart: &Chart) -> u32 {
    let font = TextStyle::from((FAMILY, LABEL_SIZE).into_font());
    let widest = chart
        .y
        .categories
        .iter()
        .filter_map(|c| area.estimate_text_size(c, &font).ok())
        .map(|(w, _)| w + 24)
        .max()
        .unwrap_or(0);
    widest.clamp(Y_LABEL_AREA, 420)
}

/// The tick label of `v` on the vertical axis: its category at a whole position, else none;
/// a number on a numeric axis.
fn y_tick(chart: &Chart, v: f64) -> String {
    if chart.y.categories.is_empty() {
        return format_tick(v);
    }
    let k = v.round();
    if (v - k).abs() > 1e-6 || k < 1.0 {
        return String::new();
    }
    chart
        .y
        .categories
        .get(k as usize - 1)
        .cloned()
        .unwrap_or_default()
}

fn draw_axes<DB: DrawingBackend>(ctx: &mut Plot<'_, DB>, chart: &Chart) -> Result<(), String> {
    let label = (FAMILY, LABEL_SIZE).into_font();
    let desc = (FAMILY, LABEL_SIZE + 2.0).into_font();
    let y_labels = if chart.y.categories.is_empty() {
        10
    } else {
        chart.y.categories.len() + 1
    };
    ctx.configure_mesh()
        .x_desc(chart.x.label.as_str())
        .y_desc(chart.y.label.as_str())
        .label_style(label.clone())
        .axis_desc_style(desc.clone())
        .y_labels(y_labels)
        .x_label_formatter(&|v| format_tick(*v))
        .y_label_formatter(&|v| y_tick(chart, *v))
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(205, 205, 205))
        .draw()
        .map_err(err)?;
    if let Some(y2) = &chart.y2 {
        ctx.configure_secondary_axes()
            .y_desc(y2.label.as_str())
            .label_style(label)
            .axis_desc_style(desc)
            .y_label_formatter(&|v| format_tick(*v))
            .draw()
            .map_err(err)?;
    }
    Ok(())
}

/// A dashed grey vertical line with its label near the top, staggered by `index` so that
/// neighbouring labels do not overlap.
fn draw_marker<DB: DrawingBackend>(
    ctx: &mut Plot<'_, DB>,
    x: f64,
    label: &str,
    y: (f64, f64),
    index: Option<usize>,
) -> Result<(), String> {
    let grey = RGBColor(120, 120, 120);
    ctx.draw_series(DashedLineSeries::new(
        vec![(x, y.0), (x, y.1)],
        5,
        4,
        grey.stroke_width(1),
    ))
    .map_err(err)?;
    let row = index.unwrap_or(0) % 4;
    let at = y.1 - (y.1 - y.0) * (0.03 + 0.05 * row as f64);
    // Near the right edge the label goes to the left of its line.
    let near_right = ctx.x_range().end - x < 0.15 * (ctx.x_range().end - ctx.x_range().start);
    let (h, text, dx) = if near_right {
        (HPos::Right, format!("{label} "), -2)
    } else {
        (HPos::Left, format!(" {label}"), 2)
    };
    let style = (FAMILY, 13.0)
        .into_font()
        .color(&grey)
        .pos(Pos::new(h, VPos::Center));
    ctx.draw_series(std::iter::once(
        EmptyElement::at((x, at)) + Text::new(text, (dx, 0), style),
    ))
    .map_err(err)?;
    Ok(())
}

/// Pixel position of a mark (relative to the plotting area), on its own axis.
fn mark_pixel<DB: DrawingBackend>(ctx: &Plot<'_, DB>, m: &Mark) -> (i32, i32) {
    let at = if m.side == Side::Left {
        ctx.backend_coord(&(m.x, m.y))
    } else {
        ctx.borrow_secondary().backend_coord(&(m.x, m.y))
    };
    let origin = ctx.plotting_area().get_base_pixel();
    (at.0 - origin.0, at.1 - origin.1)
}

/// A marked point with its label on a white ground: to the right of the point (left of it
/// in the right 40 % of the plot), above it unless another mark sits just above it or the
/// point is at the top.
fn draw_mark<DB: DrawingBackend>(
    ctx: &Plot<'_, DB>,
    m: &Mark,
    others: &[(i32, i32)],
) -> Result<(), String> {
    if !(m.x.is_finite() && m.y.is_finite()) {
        return Ok(());
    }
    let area = ctx.plotting_area().strip_coord_spec();
    let (w, _) = area.dim_in_pixel();
    let p = mark_pixel(ctx, m);
    draw_mark_symbol(&area, p, m.kind)?;
    if m.label.is_empty() {
        return Ok(());
    }
    let font = TextStyle::from((FAMILY, 14.0).into_font()).color(&BLACK);
    let (tw, th) = area.estimate_text_size(&m.label, &font).map_err(err)?;
    let (tw, th) = (tw as i32, th as i32);
    let crowded_above = others
        .iter()
        .any(|o| *o != p && (o.0 - p.0).abs() < 60 && o.1 < p.1 && p.1 - o.1 < 3 * th);
    let below = crowded_above || p.1 < th + 14;
    let left = p.0 + tw + 14 > w as i32 || p.0 > (w as f64 * 0.6) as i32;
    let x = if left { p.0 - 10 - tw } else { p.0 + 10 };
    let y = if below { p.1 + 8 } else { p.1 - 8 - th };
    area.draw(&Rectangle::new(
        [(x - 2, y - 1), (x + tw + 2, y + th + 1)],
        WHITE.mix(0.85).filled(),
    ))
    .map_err(err)?;
    area.draw_text(&m.label, &font, (x, y)).map_err(err)
}

/// The parts of `run` inside the rectangle `x` by `y`: a line is cut where it crosses the
/// frame (the crossing point kept, so the curve ends on the frame); with `dots`, the points
/// inside.
fn clipped(run: &[(f64, f64)], x: (f64, f64), y: (f64, f64), dots: bool) -> Vec<Vec<(f64, f64)>> {
    let inside = |p: &(f64, f64)| p.0 >= x.0 && p.0 <= x.1 && p.1 >= y.0 && p.1 <= y.1;
    if dots || run.len() < 2 {
        let kept: Vec<(f64, f64)> = run.iter().copied().filter(inside).collect();
        return if kept.is_empty() { vec![] } else { vec![kept] };
    }
    let mut parts: Vec<Vec<(f64, f64)>> = vec![];
    let mut current: Vec<(f64, f64)> = vec![];
    for pair in run.windows(2) {
        match clip_segment(pair[0], pair[1], x, y) {
            Some((a, b)) => {
                if current.last() != Some(&a) {
                    if current.len() > 1 {
                        parts.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
            }
            None => {
                if current.len() > 1 {
                    parts.push(std::mem::take(&mut current));
                }
                current.clear();
            }
        }
    }
    if current.len() > 1 {
        parts.push(current);
    }
    parts
}

/// The segment `p`-`q` cut to the rectangle `x` by `y` (Liang and Barsky, "A new concept and
/// method for line clipping", ACM TOG 3, 1984); `None` when it lies outside.
fn clip_segment(
    p: (f64, f64),
    q: (f64, f64),
    x: (f64, f64),
    y: (f64, f64),
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (q.0 - p.0, q.1 - p.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (d, gap) in [
        (-dx, p.0 - x.0),
        (dx, x.1 - p.0),
        (-dy, p.1 - y.0),
        (dy, y.1 - p.1),
    ] {
        if d == 0.0 {
            if gap < 0.0 {
                return None;
            }
        } else {
            let t = gap / d;
            if d < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            p
        } else if t == 1.0 {
            q
        } else {
            (p.0 + t * dx, p.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// The runs of consecutive finite points (a closed outline repeats its first point).
fn finite_runs(points: &[(f64, f64)], closed: bool) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![];
    let mut current = vec![];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            current.push((x, y));
        } else if !current.is_empty() {
            runs.push(std::mem::take(&mut current));
        }
    }
    if closed && current.len() > 1 {
        current.push(current[0]);
    }
    if !current.is_empty() {
        runs.push(current);
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_line_leaving_the_frame_is_cut_on_it() {
        // Down through the bottom at x = 1.5, back up through it at x = 3.5.
        let run = [(0.0, 1.0), (1.0, 0.5), (2.0, -0.5), (3.0, -0.5), (4.0, 0.5)];
        let parts = clipped(&run, (0.0, 4.0), (0.0, 2.0), false);
        assert_eq!(
            parts,
            vec![
                vec![(0.0, 1.0), (1.0, 0.5), (1.5, 0.0)],
                vec![(3.5, 0.0), (4.0, 0.5)]
            ]
        );
        // Wholly outside: nothing; wholly inside: unchanged.
        assert!(clipped(&[(0.0, 5.0), (1.0, 6.0)], (0.0, 4.0), (0.0, 2.0), false).is_empty());
        let inside = [(0.5, 0.5), (1.0, 1.0), (2.0, 1.5)];
        assert_eq!(
            clipped(&inside, (0.0, 4.0), (0.0, 2.0), false),
            vec![inside.to_vec()]
        );
        // Dots: the ones inside.
        let dots = clipped(&[(1.0, 1.0), (1.0, 3.0)], (0.0, 4.0), (0.0, 2.0), true);
        assert_eq!(dots, vec![vec![(1.0, 1.0)]]);
    }

    #[test]
    fn the_right_axis_zero_is_level_with_the_left_one() {
        // Left -1..9: zero at 10 % of the height; right 0..900 becomes -100..900.
        assert_eq!(zero_aligned((-1.0, 9.0), (0.0, 900.0)), (-100.0, 900.0));
        // Left from zero, or a right axis that does not start at zero: unchanged.
        assert_eq!(zero_aligned((0.0, 9.0), (0.0, 900.0)), (0.0, 900.0));
        assert_eq!(zero_aligned((-1.0, 9.0), (50.0, 900.0)), (50.0, 900.0));
    }
}

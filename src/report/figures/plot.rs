//! The plot proper: axes with labels and units, grid, series, marked points and vertical
//! markers, with an optional right-hand axis.

use super::chart::{Chart, Line, Mark, Side};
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
    [x, y, y2]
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
        for run in finite_runs(&s.points, matches!(s.line, Line::Outline | Line::Filled)) {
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
    }
    let pixels: Vec<(i32, i32)> = chart.marks.iter().map(|m| mark_pixel(&ctx, m)).collect();
    for m in &chart.marks {
        draw_mark(&ctx, m, &pixels)?;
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

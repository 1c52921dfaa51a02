//! A figure as data: series, axes, marked points, vertical markers and a caption. One
//! description renders to PNG and to SVG ([`super::render`]); its numbers are what the tests
//! pin.

/// Pixel size of every figure.
pub const WIDTH: u32 = 1000;
pub const HEIGHT: u32 = 720;
/// Distinct line colours before they repeat (the renderer's palette).
pub const COLOURS: usize = 9;

/// An axis: its label (with unit) and, optionally, a fixed range.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub label: String,
    pub range: Option<(f64, f64)>,
    /// Names of the positions 1, 2, ... (a ranked bar chart's rows), printed instead of
    /// numbers; empty for a numeric axis. Only the vertical axis uses them.
    pub categories: Vec<String>,
}

impl Axis {
    pub fn new(label: impl Into<String>) -> Self {
        Axis {
            label: label.into(),
            range: None,
            categories: Vec::new(),
        }
    }
    /// Name the positions 1..=n (the first name at 1, drawn at the bottom).
    pub fn categories(mut self, names: Vec<String>) -> Self {
        self.categories = names;
        self
    }
    pub fn range(mut self, low: f64, high: f64) -> Self {
        self.range = Some((low, high));
        self
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Line {
    #[default]
    Solid,
    Dashed,
    /// Closed outline (a planform): the last point joins the first.
    Outline,
    /// Filled closed shapes (bars), one per run of finite points: a non-finite point
    /// separates two bars.
    Filled,
    /// Points only (a scatter), unjoined.
    Points,
}

/// Which vertical axis a series is read on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Side {
    #[default]
    Left,
    Right,
}

/// One curve. Points with a non-finite coordinate break the line.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub line: Line,
    pub side: Side,
    /// Index into the palette; series sharing a colour share a legend entry's colour.
    pub color: usize,
}

/// What a marked point is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MarkKind {
    /// A number the thesis states (open circle).
    Reference,
    /// wingrange's value for it (filled circle).
    Computed,
    /// A sweep line's best point on its grid (filled circle, as [`MarkKind::Computed`]).
    GridBest,
    /// The optimiser's best point (black diamond), off the grid a sweep's line is drawn on.
    Optimum,
    /// An event of a run (small black square).
    Event,
    /// A text label only (names a drawing).
    Note,
}

/// A labelled point.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    pub x: f64,
    pub y: f64,
    pub label: String,
    pub kind: MarkKind,
    pub side: Side,
}

/// A labelled vertical line (phase boundary, event).
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    pub x: f64,
    pub label: String,
}

/// A whole figure.
#[derive(Debug, Clone, PartialEq)]
pub struct Chart {
    /// File stem, e.g. `fig11-total-drag-a`.
    pub slug: String,
    pub title: String,
    pub x: Axis,
    pub y: Axis,
    /// A right-hand axis, for series with [`Side::Right`].
    pub y2: Option<Axis>,
    pub series: Vec<Series>,
    pub marks: Vec<Mark>,
    pub markers: Vec<Marker>,
    /// The models' sources, one line or more.
    pub caption: String,
    /// Same scale on both axes (drawings to scale).
    pub equal_aspect: bool,
}

impl Chart {
    pub fn new(slug: impl Into<String>, title: impl Into<String>, x: Axis, y: Axis) -> Self {
        Chart {
            slug: slug.into(),
            title: title.into(),
            x,
            y,
            y2: None,
            series: vec![],
            marks: vec![],
            markers: vec![],
            caption: String::new(),
            equal_aspect: false,
        }
    }

    /// Add a series in the next colour: solid through the palette's [`COLOURS`], then dashed
    /// through them again, and so on (a sweep of more lines than colours stays readable).
    pub fn line(mut self, label: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        let color = self.series.len();
        let line = if (color / COLOURS).is_multiple_of(2) {
            Line::Solid
        } else {
            Line::Dashed
        };
        self.series.push(Series {
            label: label.into(),
            points,
            line,
            side: Side::Left,
            color,
        });
        self
    }

    /// Add a series drawn as `line` in colour `color`.
    pub fn styled(
        mut self,
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        line: Line,
        color: usize,
    ) -> Self {
        self.series.push(Series {
            label: label.into(),
            points,
            line,
            side: Side::Left,
            color,
        });
        self
    }

    pub fn caption(mut self, text: impl Into<String>) -> Self {
        self.caption = text.into();
        self
    }

    pub fn mark(mut self, x: f64, y: f64, label: impl Into<String>, kind: MarkKind) -> Self {
        self.marks.push(Mark {
            x,
            y,
            label: label.into(),
            kind,
            side: Side::Left,
        });
        self
    }

    /// Put the last mark on the right-hand axis.
    pub fn on_right(mut self) -> Self {
        if let Some(m) = self.marks.last_mut() {
            m.side = Side::Right;
        }
        self
    }

    /// The data ranges of x and of each vertical axis, over finite points and marks.
    pub fn data_ranges(&self) -> [(f64, f64); 3] {
        let mut r = [(f64::INFINITY, f64::NEG_INFINITY); 3];
        let mut take = |k: usize, v: f64| {
            if v.is_finite() {
                r[k] = (r[k].0.min(v), r[k].1.max(v));
            }
        };
        for s in &self.series {
            let k = if s.side == Side::Left { 1 } else { 2 };
            for &(x, y) in &s.points {
                if x.is_finite() && y.is_finite() {
                    take(0, x);
                    take(k, y);
                }
            }
        }
        for m in &self.marks {
            take(0, m.x);
            take(if m.side == Side::Left { 1 } else { 2 }, m.y);
        }
        r
    }

    /// The numbers of the figure as text, for snapshots: every series thinned to at most
    /// `max_points` evenly spaced points, floats as `{:.6e}` (model figures, on fixed grids).
    pub fn data_text(&self, max_points: usize) -> String {
        self.text_with(|points| {
            thinned(points, max_points)
                .into_iter()
                .map(|&(x, y)| format!("  {} {}\n", number(x), number(y)))
                .collect()
        })
    }

    /// As [`Self::data_text`], but each series interpolated linearly at `n` evenly spaced x
    /// across its own span, 4 significant digits: independent of where an adaptive
    /// integrator happened to step (trajectories; x must not decrease).
    pub fn resampled_text(&self, n: usize) -> String {
        self.text_with(|points| {
            resampled(points, n)
                .into_iter()
                .map(|(x, y)| format!("  {:.3e} {:.3e}\n", floored(x), floored(y)))
                .collect()
        })
    }

    fn text_with(&self, series_text: impl Fn(&[(f64, f64)]) -> String) -> String {
        let mut out = format!(
            "{}\n{}\nx: {}\ny: {}\n",
            self.slug, self.title, self.x.label, self.y.label
        );
        if let Some(y2) = &self.y2 {
            out.push_str(&format!("y2: {}\n", y2.label));
        }
        if !self.y.categories.is_empty() {
            out.push_str(&format!(
                "y categories: {}\n",
                self.y.categories.join(" | ")
            ));
        }
        for s in &self.series {
            out.push_str(&format!("series {}\n", s.label));
            out.push_str(&series_text(&s.points));
        }
        for m in &self.marks {
            // `+ 0.0` turns -0 into 0.
            let line = format!(
                "mark {:?} {:.4e} {:.4e} {}",
                m.kind,
                m.x + 0.0,
                m.y + 0.0,
                m.label
            );
            out.push_str(line.trim_end());
            out.push('\n');
        }
        for m in &self.markers {
            out.push_str(&format!("marker {:.4e} {}\n", m.x, m.label));
        }
        out
    }
}

/// Round-off around a zero (altitude at impact) prints as 0.
fn floored(v: f64) -> f64 {
    if v.abs() < 1e-6 { 0.0 } else { v }
}

/// `points` interpolated at `n` evenly spaced x over their span (finite points only).
fn resampled(points: &[(f64, f64)], n: usize) -> Vec<(f64, f64)> {
    let finite: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|(x, y)| x.is_finite() && y.is_finite())
        .collect();
    let (Some(first), Some(last)) = (finite.first(), finite.last()) else {
        return vec![];
    };
    let (a, b) = (first.0, last.0);
    let mut k = 0;
    (0..n.max(2))
        .map(|i| {
            let x = a + (b - a) * i as f64 / (n.max(2) - 1) as f64;
            while k + 2 < finite.len() && finite[k + 1].0 < x {
                k += 1;
            }
            let (p, q) = (finite[k], finite[(k + 1).min(finite.len() - 1)]);
            let t = if q.0 > p.0 {
                ((x - p.0) / (q.0 - p.0)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (x, p.1 + t * (q.1 - p.1))
        })
        .collect()
}

/// `{:.6e}`, or `nan` / `inf` (not locale- or platform-dependent).
pub fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{:.6e}", v + 0.0)
    } else {
        format!("{v}")
    }
}

/// At most `n` points, evenly spaced by index, always including the last.
fn thinned(points: &[(f64, f64)], n: usize) -> Vec<&(f64, f64)> {
    if points.len() <= n || n < 2 {
        return points.iter().collect();
    }
    let last = points.len() - 1;
    (0..n).map(|i| &points[i * last / (n - 1)]).collect()
}

/// `v` rounded to an integer, thousands grouped: `1,384,000`.
pub fn grouped(v: f64) -> String {
    super::ticks::format_tick(v.round())
}

//! Figures: a small plotting layer over plotters ([`chart`] describes a figure, [`render`]
//! draws it as PNG or SVG with the embedded font), the thesis's figures redrawn from
//! wingrange's models and runs ([`thesis`]), and every scenario's own plots ([`scenario`]).

pub mod chart;
pub mod declared;
pub mod font;
mod glyph_cache;
mod layout;
mod plot;
pub mod render;
pub mod scenario;
pub mod thesis;
mod ticks;
pub mod verdicts;

pub use chart::{Axis, Chart, Line, MarkKind, Side};

use super::write_atomic;
use std::path::Path;

/// Write `chart` as `<dir>/<slug>.png` and `<slug>.svg`, each atomically.
pub fn write_chart(dir: &Path, chart: &Chart) -> std::io::Result<()> {
    for (name, bytes) in rendered(chart)? {
        write_atomic(&dir.join(name), &bytes)?;
    }
    Ok(())
}

/// Which plot files a scenario's report folder gets (`wingrange run --plots`). Only the
/// plots: the summary, the CSV and the console lines are the same for every choice.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum PlotFiles {
    /// PNG only.
    Png,
    /// SVG only.
    Svg,
    /// PNG and SVG.
    #[default]
    Both,
    /// No plots (batch work: the plots cost far more than the trajectory).
    None,
}

impl PlotFiles {
    /// Whether PNG files are written.
    pub fn png(self) -> bool {
        matches!(self, PlotFiles::Png | PlotFiles::Both)
    }

    /// Whether SVG files are written.
    pub fn svg(self) -> bool {
        matches!(self, PlotFiles::Svg | PlotFiles::Both)
    }
}

/// `chart` drawn as `<slug>.png` and `<slug>.svg`: (file name, bytes).
pub fn rendered(chart: &Chart) -> std::io::Result<Vec<(String, Vec<u8>)>> {
    rendered_as(chart, PlotFiles::Both)
}

/// `chart` drawn in the formats `files` asks for: (file name, bytes), PNG first.
pub fn rendered_as(chart: &Chart, files: PlotFiles) -> std::io::Result<Vec<(String, Vec<u8>)>> {
    let mut out = Vec::new();
    if files.png() {
        let png = render::png(chart).map_err(std::io::Error::other)?;
        out.push((format!("{}.png", chart.slug), png));
    }
    if files.svg() {
        let svg = render::svg(chart).map_err(std::io::Error::other)?;
        out.push((format!("{}.svg", chart.slug), svg.into_bytes()));
    }
    Ok(out)
}

/// Conversion factors to the thesis's display units (NIST SP 811, exact).
pub mod display {
    pub const FT: f64 = crate::units::FT_M;
    pub const FT2: f64 = FT * FT;
    pub const LBF: f64 = crate::units::LBF_N;
    pub const LB: f64 = crate::units::LB_KG;
    /// Degrees per radian.
    pub const DEG: f64 = 180.0 / std::f64::consts::PI;
}

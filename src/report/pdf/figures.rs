//! The figure pages: one figure per page, drawn from its SVG (vector, text in the embedded
//! font), after a page listing the figures and any that could not be drawn.

use super::layout::{MARGIN, Op, PAGE_H, PAGE_W, Pages};
use crate::report::figures::chart::{HEIGHT, WIDTH};
use crate::report::figures::{Chart, render};

pub fn figure_pages(
    pages: &mut Pages<'_>,
    charts: &[Chart],
    notes: &[String],
) -> Result<(), String> {
    pages.new_page();
    pages.heading("Figures", 16.0);
    pages.paragraph(
        "The thesis's figures redrawn from wingrange's models and runs (the thesis's curves did not \
         survive), then the studies' figures; open circles are the thesis's stated numbers, filled \
         dots wingrange's.",
        9.0,
    );
    for c in charts {
        pages.paragraph(&c.title, 9.0);
    }
    for n in notes {
        pages.paragraph(&format!("Not drawn: {n}"), 9.0);
    }
    let w = PAGE_W - 2.0 * MARGIN;
    let h = (w * HEIGHT as f32 / WIDTH as f32).min(PAGE_H - 2.0 * MARGIN - 10.0);
    let w = h * WIDTH as f32 / HEIGHT as f32;
    for c in charts {
        pages.new_page();
        let svg = render::svg(c)?;
        pages.push(Op::Svg {
            x: (PAGE_W - w) / 2.0,
            y: MARGIN,
            w,
            h,
            svg,
        });
    }
    Ok(())
}

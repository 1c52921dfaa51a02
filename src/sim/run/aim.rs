//! Legs aimed at the far end of their piece of the Mach or incidence range.
//!
//! A leg locked to one cell of a table (or one piece between the build-up's joins) ends where
//! the flight leaves the cell: the step that crosses the cell's end is searched for the
//! crossing on DOP853's continuous extension (three more evaluations and a search), and the
//! part of the step past it is dropped. On a fine table the cells are shorter than the steps
//! the tolerance allows, so nearly every leg ends so. A leg whose crossing can be foreseen is
//! instead integrated to a planned end just past it: the solver cuts its last step to reach
//! that time exactly, the step's end is an exact state inside the window past the join in
//! which a state will do ([`crate::sim::watch::MACH_JOIN_SETTLE_S`]), and the location takes it
//! as it is (`locate::settled_at_end`), with no search and no extra evaluation.
//!
//! The crossing is foreseen from the watched value g (the Mach number or the incidence minus
//! the join's) at the leg's start, its rate dg/dt along the derivative there, and the change
//! of that rate since the previous leg's start: the first root of
//! g + (dg/dt) tau + (d^2g/dt^2) tau^2 / 2. The leg's end is aimed at
//! [`AIM_PAST`] of the window past it. A foresight off by more than the window costs what
//! the unaimed leg cost (late: the crossing is searched as before) or one short leg more
//! (early: the leg ends before the join and the next is aimed again).

use crate::scenario::Direction;
use crate::sim::events::{crosses, departs_from_root};
use crate::sim::integrate::{EventFunction, StepPoint};
use crate::sim::watch::Watch;

/// Where in the window past the foreseen crossing the leg's end is aimed, as a fraction of
/// the window: an early foresight (the crossing comes later) costs a leg, a late one only the
/// search, so the aim leans past the crossing.
const AIM_PAST: f64 = 0.75;

/// A crossing is aimed at only when foreseen within this many of the leg's first trial
/// steps: farther on, the foresight is too rough to land in the window.
const AIM_HORIZON_STEPS: f64 = 1.0;

/// A crossing is aimed at only when the curvature's term moves its foresight by no more
/// than this many windows: the terms left out are then smaller than a window. (Measured on
/// the fine-table flights, `docs/performance.md`: the landed aims' curvature terms were
/// 7e-5 to 1.3e-2 s, median 3e-4 s; the missed ones' median 4e-3 s late and 1.4e-2 s early.)
const CURVATURE_WINDOWS: f64 = 10.0;

/// The time the leg that starts at `start` is aimed to end at (no aim when the derivative
/// there is not known), if one of its `watch`es is an
/// end of its piece whose crossing is foreseen within [`AIM_HORIZON_STEPS`] of `step_hint`;
/// `before` is the previous leg's start, for the change of the rate (no aim without it, nor
/// when the previous leg was longer than that horizon: aiming pays where the joins come
/// about every step, as a fine table's nodes do, and the build-up's joins, seconds apart,
/// are foreseen too roughly to land in the window).
pub(super) fn aimed_end(
    watch: &[Watch<'_>],
    start: &StepPoint,
    before: Option<&StepPoint>,
    step_hint: Option<f64>,
) -> Option<f64> {
    let horizon = AIM_HORIZON_STEPS * step_hint?;
    let f = start.f?;
    // Only where the joins come about every step: the last leg was no longer than a step.
    let before = before.filter(|p| p.t < start.t && start.t - p.t <= horizon)?;
    let f_before = before.f?;
    let aim = |w: &Watch<'_>| {
        let window = w.aim_window_s()?;
        let g = w.value(start.t, &start.y);
        if departs_from_root(g) || !foreseeable(g, w.direction()) {
            return None;
        }
        let rate = w.rate(start.t, &start.y, &f);
        // The curvature's term moves the linear foresight by a few windows at most (below).
        let linear = -g / rate;
        if !(linear > 0.0 && linear <= horizon + CURVATURE_WINDOWS * window) {
            return None;
        }
        let rate_before = w.rate(before.t, &before.y, &f_before);
        let curvature = (rate - rate_before) / (start.t - before.t);
        let tau = first_root(g, rate, curvature).filter(|&tau| tau <= horizon)?;
        // The curvature's share of the foresight bounds the error of the terms left out.
        ((tau - linear).abs() <= CURVATURE_WINDOWS * window)
            .then_some(start.t + tau + AIM_PAST * window)
    };
    watch.iter().filter_map(aim).min_by(f64::total_cmp)
}

/// The first positive root tau of g + r tau + c tau^2 / 2 (the quadratic's stable form;
/// the linear root when c is 0), if any.
fn first_root(g: f64, r: f64, c: f64) -> Option<f64> {
    let positive = |tau: f64| (tau.is_finite() && tau > 0.0).then_some(tau);
    if c == 0.0 {
        return positive(-g / r);
    }
    let discriminant = r * r - 2.0 * c * g;
    if discriminant < 0.0 {
        return None;
    }
    let q = -0.5 * (r + r.signum() * discriminant.sqrt());
    let roots = [positive(q / (0.5 * c)), positive(g / q)];
    roots.into_iter().flatten().min_by(f64::total_cmp)
}

/// Whether a watch in `direction` reports the crossing of a function that is `g` now.
fn foreseeable(g: f64, direction: Direction) -> bool {
    crosses(g, -g, direction)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_root_is_the_nearest_positive_one() {
        // g = -1 + tau: root 1.
        assert_eq!(first_root(-1.0, 1.0, 0.0), Some(1.0));
        // g = -1 + tau + tau^2 / 2 (c = 1): roots -1 +- sqrt(3); the positive one.
        let tau = first_root(-1.0, 1.0, 1.0).expect("a root");
        assert!((tau - (3f64.sqrt() - 1.0)).abs() < 1e-15);
        // Moving away from zero with a deceleration that never brings it back.
        assert_eq!(first_root(-1.0, -1.0, -0.1), None);
        // Moving away, then back: g = -1 - tau + tau^2 (c = 2), root (1 + sqrt 5) / 2.
        let tau = first_root(-1.0, -1.0, 2.0).expect("a root");
        assert!((tau - (1.0 + 5f64.sqrt()) / 2.0).abs() < 1e-15);
        // Moving away, linearly.
        assert_eq!(first_root(-1.0, -1.0, 0.0), None);
    }

    #[test]
    fn only_a_crossing_the_watch_reports_is_aimed_at() {
        assert!(foreseeable(-0.02, Direction::Rising));
        assert!(!foreseeable(-0.02, Direction::Falling));
        assert!(foreseeable(0.02, Direction::Either));
    }
}

//! DOP853's continuous extension of order 7 on one accepted step, built from the step's own
//! stages (Hairer, Norsett & Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
//! Section II.6, "Dense output"; Hairer's code DOP853, subroutine CONTD8, whose coefficients
//! are below).
//!
//! ode_solvers 0.6.2 builds this extension only for its own uniform output grid and keeps
//! the stages to itself. Its DOP853 evaluates a step as 11 stages (2 to 12) and, once the
//! step is accepted, the derivative at the step's end (stage 13, first-same-as-last), in
//! that order and nothing else between; so the last 12 right-hand-side evaluations a
//! system sees before its `solout` runs are exactly those stages. [`StageLog`] keeps them,
//! and [`DenseStep::new`] checks their times against the method's nodes before it trusts
//! them (a solver that evaluated anything else in between is refused, and the caller falls
//! back to exact trial steps). The extension then costs three more evaluations (stages 14
//! to 16), where an exact trial step to a crossing costs twelve.
//!
//! y(t_a + s h) = y_a + s (F0 + (1 - s) (F1 + s (F2 + (1 - s) (F3 + s (F4 + (1 - s) (F5 +
//! s F6)))))), with F0 = y_b - y_a, F1 = h f_a - F0, F2 = 2 F0 - h (f_a + f_b) and
//! F(3 + i) = h sum_j d_ij k_j.

// The coefficients are written as Hairer's code publishes them (30 digits), so they can be
// compared with it digit for digit; f64 keeps the nearest value.
#![allow(clippy::excessive_precision)]

use super::dynamics::StateVector;
use std::cell::RefCell;

/// Stages a step evaluates after its first (2 to 12) and the derivative at its end (13).
const LOGGED: usize = 12;

/// The nodes c_2 ... c_13 of DOP853 (c_13 = 1: the step's end).
const C: [f64; LOGGED] = [
    0.526001519587677318785587544488e-01,
    0.789002279381515978178381316732e-01,
    0.118350341907227396726757197510,
    0.281649658092772603273242802490,
    0.333333333333333333333333333333,
    0.25,
    0.307692307692307692307692307692,
    0.651282051282051282051282051282,
    0.6,
    0.857142857142857142857142857142,
    1.0,
    1.0,
];

/// Nodes of the three extra stages 14, 15, 16.
const C_EXTRA: [f64; 3] = [0.1, 0.2, 0.777777777777777777777777777778];

/// Coefficients a_{14..16, j}, j = 1 ... 15 (zeros where the stage does not enter).
const A_EXTRA: [[f64; 15]; 3] = [
    [
        5.61675022830479523392909219681e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.0,
        2.53500210216624811088794765333e-1,
        -2.46239037470802489917441475441e-1,
        -1.24191423263816360469010140626e-1,
        1.5329179827876569731206322685e-1,
        8.20105229563468988491666602057e-3,
        7.56789766054569976138603589584e-3,
        -8.298e-3,
        0.0,
        0.0,
    ],
    [
        3.18346481635021405060768473261e-2,
        0.0,
        0.0,
        0.0,
        0.0,
        2.83009096723667755288322961402e-2,
        5.35419883074385676223797384372e-2,
        -5.49237485713909884646569340306e-2,
        0.0,
        0.0,
        -1.08347328697249322858509316994e-4,
        3.82571090835658412954920192323e-4,
        -3.40465008687404560802977114492e-4,
        1.41312443674632500278074618366e-1,
        0.0,
    ],
    [
        -4.28896301583791923408573538692e-1,
        0.0,
        0.0,
        0.0,
        0.0,
        -4.69762141536116384314449447206,
        7.68342119606259904184240953878,
        4.06898981839711007970213554331,
        3.56727187455281109270669543021e-1,
        0.0,
        0.0,
        0.0,
        -1.39902416515901462129418009734e-3,
        2.9475147891527723389556272149,
        -9.15095847217987001081870187138,
    ],
];

/// Coefficients d_{4..7, j}, j = 1 ... 16, of the extension's last four terms.
const D: [[f64; 16]; 4] = [
    [
        -0.84289382761090128651353491142e1,
        0.0,
        0.0,
        0.0,
        0.0,
        0.56671495351937776962531783590,
        -0.30689499459498916912797304727e1,
        0.23846676565120698287728149680e1,
        0.21170345824450282767155149946e1,
        -0.87139158377797299206789907490,
        0.22404374302607882758541771650e1,
        0.63157877876946881815570249290,
        -0.88990336451333310820698117400e-1,
        0.18148505520854727256656404962e2,
        -0.91946323924783554000451984436e1,
        -0.44360363875948939664310572000e1,
    ],
    [
        0.10427508642579134603413151009e2,
        0.0,
        0.0,
        0.0,
        0.0,
        0.24228349177525818288430175319e3,
        0.16520045171727028198505394887e3,
        -0.37454675472269020279518312152e3,
        -0.22113666853125306036270938578e2,
        0.77334326684722638389603898808e1,
        -0.30674084731089398182061213626e2,
        -0.93321305264302278729567221706e1,
        0.15697238121770843886131091075e2,
        -0.31139403219565177677282850411e2,
        -0.93529243588444783865713862664e1,
        0.35816841486394083752465898540e2,
    ],
    [
        0.19985053242002433820987653617e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.38703730874935176555105901742e3,
        -0.18917813819516756882830838328e3,
        0.52780815920542364900561016686e3,
        -0.11573902539959630126141871134e2,
        0.68812326946963000169666922661e1,
        -0.10006050966910838403183860980e1,
        0.77771377980534432092869265740,
        -0.27782057523535084065932004339e1,
        -0.60196695231264120758267380846e2,
        0.84320405506677161018159903784e2,
        0.11992291136182789328035130030e2,
    ],
    [
        -0.25693933462703749003312586129e2,
        0.0,
        0.0,
        0.0,
        0.0,
        -0.15418974869023643374053993627e3,
        -0.23152937917604549567536039109e3,
        0.35763911791061412378285349910e3,
        0.93405324183624310003907691704e2,
        -0.37458323136451633156875139351e2,
        0.10409964950896230045147246184e3,
        0.29840293426660503123344363579e2,
        -0.43533456590011143754432175058e2,
        0.96324553959188282948394950600e2,
        -0.39177261675615439165231486172e2,
        -0.14972683625798562581422125276e3,
    ],
];

/// The last twelve right-hand-side evaluations a system made, as (time, derivative),
/// kept in a ring; and, once a step has been accepted and the caller asked for them, that
/// step's stages 2 to 13 in order.
#[derive(Debug, Default)]
pub struct StageLog {
    ring: RefCell<Ring>,
}

#[derive(Debug, Default, Clone, Copy)]
struct Ring {
    entries: [(f64, StateVector); LOGGED],
    next: usize,
    count: usize,
}

/// The stages 2 ... 13 of one accepted step, in order, with their times as the solver
/// gave them.
pub type Stages = [(f64, StateVector); LOGGED];

impl StageLog {
    /// Keep one evaluation f(t, y) = `dy`.
    pub fn record(&self, t: f64, dy: &StateVector) {
        let mut ring = self.ring.borrow_mut();
        let next = ring.next;
        ring.entries[next] = (t, *dy);
        ring.next = (next + 1) % LOGGED;
        ring.count = (ring.count + 1).min(LOGGED);
    }

    /// The last twelve evaluations, oldest first, if there were as many.
    pub fn last_stages(&self) -> Option<Stages> {
        let ring = self.ring.borrow();
        if ring.count < LOGGED {
            return None;
        }
        Some(std::array::from_fn(|i| {
            ring.entries[(ring.next + i) % LOGGED]
        }))
    }
}

/// DOP853's continuous extension of one accepted step from `t_a` over `h`.
#[derive(Debug, Clone, Copy)]
pub struct DenseStep {
    t_a: f64,
    h: f64,
    y_a: StateVector,
    f: [StateVector; 7],
}

/// sum_j k_j (w_j `scale`) over the nonzero weights `w` (zip: as many terms as the shorter).
#[inline(always)]
fn weighted_sum(k: &[StateVector], w: &[f64], scale: f64) -> StateVector {
    (k.iter().zip(w))
        .filter(|(_, wj)| **wj != 0.0)
        .fold(StateVector::zeros(), |sum, (kj, wj)| {
            sum + kj * (*wj * scale)
        })
}

impl DenseStep {
    /// Right-hand-side evaluations building the extension takes (stages 14 to 16).
    pub const EVALUATIONS: u64 = C_EXTRA.len() as u64;

    /// The extension of the step (`t_a`, `y_a`, `f_a`) -> (`t_b`, `y_b`) of the system
    /// `rhs` (f(t, y) into its third argument) from the step's logged `stages` (2 to 13;
    /// stage 13 is f at the step's end), or `None` when the stages' times are not those of
    /// this step: every logged stage but the twelfth must lie at t_a + c_i h (ode_solvers
    /// 0.6.2 gives the twelfth the step's start as its time, a fault an autonomous system
    /// never sees; see `integrate::Timed`).
    pub fn new(
        rhs: &dyn Fn(f64, &StateVector, &mut StateVector),
        (t_a, y_a, f_a): (f64, &StateVector, &StateVector),
        (t_b, y_b): (f64, &StateVector),
        stages: &Stages,
    ) -> Option<DenseStep> {
        let h = t_b - t_a;
        let slack = 1e-12 * t_a.abs().max(t_b.abs()).max(1.0);
        let on_nodes = (stages.iter().zip(C).enumerate())
            .filter(|(i, _)| *i != 10)
            .all(|(_, ((t, _), c))| (t - (t_a + c * h)).abs() <= slack);
        if !(h > 0.0 && on_nodes) {
            return None;
        }
        // k[j] is stage j + 1: k1 = f_a, k2 ... k13 logged, k14 ... k16 evaluated here.
        let mut k = [StateVector::zeros(); 16];
        k[0] = *f_a;
        for (slot, (_, dy)) in k[1..=LOGGED].iter_mut().zip(stages) {
            *slot = *dy;
        }
        for (s, (a, c)) in A_EXTRA.iter().zip(C_EXTRA).enumerate() {
            let stage = LOGGED + 1 + s;
            let dy = weighted_sum(&k[..stage], a, 1.0);
            rhs(t_a + c * h, &(y_a + dy * h), &mut k[stage]);
        }
        let f_b = k[LOGGED];
        let delta = y_b - y_a;
        let mut f = [StateVector::zeros(); 7];
        f[0] = delta;
        f[1] = f_a * h - delta;
        f[2] = delta * 2.0 - (f_a + f_b) * h;
        for (fi, d) in f[3..].iter_mut().zip(&D) {
            *fi = weighted_sum(&k, d, h);
        }
        Some(DenseStep {
            t_a,
            h,
            y_a: *y_a,
            f,
        })
    }

    /// The extension's state at `t` (meant for t inside the step) and its rate dy/dt there (the polynomial's derivative,
    /// no right-hand-side evaluation): each factor s or 1 - s of the nested form multiplies
    /// the value and adds +-1 times it to the derivative.
    pub fn with_rate(&self, t: f64) -> (StateVector, StateVector) {
        let s = (t - self.t_a) / self.h;
        let (mut y, mut dy) = (StateVector::zeros(), StateVector::zeros());
        for (i, fi) in self.f.iter().enumerate().rev() {
            y += fi;
            let (factor, slope) = if i % 2 == 0 {
                (s, 1.0)
            } else {
                (1.0 - s, -1.0)
            };
            dy = dy * factor + y * slope;
            y *= factor;
        }
        (self.y_a + y, dy / self.h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ode_solvers::{Dop853, OutputType, System};

    fn at(dense: &DenseStep, t: f64) -> StateVector {
        dense.with_rate(t).0
    }

    /// Two harmonic oscillators of different frequencies and a decay: y(t) is known.
    fn rhs(_t: f64, y: &StateVector, dy: &mut StateVector) {
        *dy = StateVector::from_column_slice(&[y[1], -y[0], 3.0 * y[3], -3.0 * y[2], -y[4], 0.5]);
    }

    fn exact(t: f64) -> StateVector {
        let (s, c) = t.sin_cos();
        let (s3, c3) = (3.0 * t).sin_cos();
        StateVector::from_column_slice(&[s, c, s3, c3, (-t).exp(), 0.5 * t])
    }

    struct Logged<'a> {
        log: StageLog,
        stages: &'a mut Option<Stages>,
        end: &'a mut Option<(f64, StateVector)>,
    }

    impl System<f64, StateVector> for Logged<'_> {
        fn system(&self, t: f64, y: &StateVector, dy: &mut StateVector) {
            rhs(t, y, dy);
            self.log.record(t, dy);
        }
        fn solout(&mut self, t: f64, y: &StateVector, _dy: &StateVector) -> bool {
            *self.stages = self.log.last_stages();
            *self.end = Some((t, *y));
            false
        }
    }

    /// One DOP853 step of `h` from t = 0.3, its continuous extension and its end state.
    fn one_step(h: f64) -> (DenseStep, Stages, StateVector) {
        let t_a = 0.3;
        let y_a = exact(t_a);
        let (mut stages, mut end) = (None, None);
        let system = Logged {
            log: StageLog::default(),
            stages: &mut stages,
            end: &mut end,
        };
        {
            let mut solver = Dop853::from_param(
                system,
                t_a,
                t_a + h,
                0.0,
                y_a,
                1.0,
                1.0,
                0.9,
                0.0,
                0.333,
                6.0,
                h,
                h,
                10,
                u32::MAX,
                OutputType::Sparse,
            );
            let stats = solver.integrate().expect("one step");
            assert_eq!(stats.accepted_steps, 1);
        }
        let stages = stages.expect("twelve evaluations");
        let (t_b, y_b) = end.expect("the step's end");
        let mut f_a = StateVector::zeros();
        rhs(t_a, &y_a, &mut f_a);
        let dense = DenseStep::new(&rhs, (t_a, &y_a, &f_a), (t_b, &y_b), &stages)
            .expect("the logged stages are this step's");
        (dense, stages, y_b)
    }

    /// The extension's largest error inside the step against the exact solution.
    fn worst_error(h: f64) -> f64 {
        let (dense, _, _) = one_step(h);
        (1..10)
            .map(|i| {
                let t = 0.3 + h * f64::from(i) / 10.0;
                (at(&dense, t) - exact(t)).amax()
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn the_extension_is_of_order_seven() {
        // Local error C h^8: halving the step divides it by 256 (measured: 346, 290, 272
        // and 264 from h = 0.8 down to 0.05, the oscillator of frequency 3 turning 2.4 to
        // 0.15 rad per step).
        let (e1, e2) = (worst_error(0.1), worst_error(0.05));
        assert!(e1 < 1e-9 && e2 > 0.0, "{e1:e} {e2:e}");
        let ratio = e1 / e2;
        assert!((200.0..300.0).contains(&ratio), "{e1:e} / {e2:e} = {ratio}");
    }

    #[test]
    fn the_extension_meets_the_step_ends() {
        let (dense, _, y_b) = one_step(0.5);
        assert_eq!(at(&dense, 0.3), exact(0.3));
        let end = at(&dense, 0.8);
        assert!((end - y_b).amax() < 1e-15, "{end} {y_b}");
    }

    #[test]
    fn the_rate_is_the_extension_s_derivative() {
        let (dense, _, _) = one_step(0.1);
        let (e, t) = (1e-6, 0.3 + 0.037);
        let (_, rate) = dense.with_rate(t);
        let difference = (at(&dense, t + e) - at(&dense, t - e)) / (2.0 * e);
        assert!((rate - difference).amax() < 1e-8, "{rate} {difference}");
        // The rate is one order below the extension (error C h^7): 2.3e-9 here against the
        // true derivative.
        let mut f = StateVector::zeros();
        rhs(t, &exact(t), &mut f);
        assert!((rate - f).amax() < 1e-8, "{rate} {f}");
    }

    #[test]
    fn stages_of_another_step_are_refused() {
        let (_, stages, _) = one_step(0.5);
        let y_a = exact(0.3);
        let mut f_a = StateVector::zeros();
        rhs(0.3, &y_a, &mut f_a);
        // The same stages claimed for a step of another length do not lie on its nodes.
        let y_b = exact(0.7);
        assert!(DenseStep::new(&rhs, (0.3, &y_a, &f_a), (0.7, &y_b), &stages).is_none());
    }
}

//! Base pressure of a body of revolution with a turbulent boundary layer, no jet (thesis Section IV,
//! Fig. 8).
//!
//! Every function returns the usual coefficient C_pb = (P_b - P_inf)/q_inf with
//! q_inf = rho V^2 / 2 (negative: suction). The base drag coefficient on the base area is -C_pb,
//! so the thesis's "Base drag = (P_B/q) q pi d^2/4" reads D_b = -C_pb q pi d^2/4. The thesis's
//! Fig. 8 plots instead C_p = (P_b - P_inf)/(rho V^2) = C_pb/2 ([`fig8_coefficient`]).
//!
//! Fig. 8's curves (Charters, Ref. 10; von Karman & Moore, Ref. 8; Alpher & Hill, Ref. 9) are
//! lost. In their place: three published supersonic correlations ([`BaseCorrelation`]), each
//! used from M 1.25 up (the thesis used Ref. 9 "from 1.25 to 4.0", extrapolated above), one
//! shared subsonic fit for M <= 1 (the thesis's data are lost too) and, between M 1
//! and 1.25, a straight line in M joining the two (an assumption, stated, not a source).
//! Every correlation is finite and continuous for 0 <= M <= 10 and, for M > 1, never below the
//! vacuum limit [`vacuum_limit`].

/// Ratio of specific heats of air.
pub const GAMMA_AIR: f64 = 1.4;

/// Below this Mach number the subsonic fit [`subsonic`] applies.
pub const SUBSONIC_END_MACH: f64 = 1.0;

/// From this Mach number on the supersonic correlation applies (thesis Section IV: Ref. 9 "in
/// the range of Mach numbers from 1.25 to 4.0").
pub const SUPERSONIC_START_MACH: f64 = 1.25;

/// The vacuum limit, P_b = 0: C_pb = -P_inf/q_inf = -2/(gamma M^2). A bound, not a
/// correlation: no base pressure can be lower. Infinite at M = 0.
pub fn vacuum_limit(mach: f64) -> f64 {
    -2.0 / (GAMMA_AIR * mach * mach)
}

/// C_pb from the base-to-free-stream pressure ratio: C_pb = (P_b/P_inf - 1) 2/(gamma M^2).
pub fn from_pressure_ratio(mach: f64, pb_over_pinf: f64) -> f64 {
    (pb_over_pinf - 1.0) * 2.0 / (GAMMA_AIR * mach * mach)
}

/// The thesis's Fig. 8 coefficient, C_p = (P_b - P_inf)/(rho V^2) = C_pb / 2.
pub fn fig8_coefficient(c_pb: f64) -> f64 {
    0.5 * c_pb
}

/// Subsonic base pressure, 0 <= M <= 1: C_pb = -(0.12 + 0.13 M^2).
///
/// Source: the base drag coefficient (on base area) C_D,base = 0.12 + 0.13 M^2 for M < 1 of
/// S. Niskanen, "Development of an Open Source model rocket simulation software" (M.Sc. thesis,
/// Helsinki University of Technology, 2009; the OpenRocket technical documentation), section
/// "Base drag", eq. (3.94), who takes it from E. L. Fleeman, *Tactical Missile Design* (AIAA,
/// 2001), p. 23. It stands in for the thesis's data; it gives -C_pb = 0.25 at M = 1.
pub fn subsonic(mach: f64) -> f64 {
    let m = mach.clamp(0.0, SUBSONIC_END_MACH);
    -(0.12 + 0.13 * m * m)
}

/// Love's supersonic correlation for bodies of revolution with turbulent boundary layers,
/// -C_pb against M: E. S. Love, "Base pressure at supersonic speeds on two-dimensional airfoils
/// and on bodies of revolution with and without fins having turbulent boundary layers", NACA
/// TN 3819 (1957), as plotted in L. H. Jorgensen, NASA TN D-6996 (1973), Fig. 8 ("analysis of
/// Love"). Neither report was available here: these are the points of a public third-party
/// digitisation of that figure (a Python table `LOVE_BASE`, found by code search, that names
/// this source; its repository was not recorded). An independent reading of the same
/// curve as replotted in MIL-HDBK-762 (1990), Fig. 5-139, p. 5-208, agrees within 4 % from
/// M 2.5 to 5 (see the tests).
pub const LOVE_1957: [(f64, f64); 14] = [
    (1.0, 0.188),
    (1.25, 0.183),
    (1.5, 0.175),
    (1.75, 0.160),
    (2.0, 0.145),
    (2.5, 0.115),
    (3.0, 0.093),
    (3.5, 0.080),
    (4.0, 0.066),
    (4.5, 0.055),
    (5.0, 0.046),
    (6.0, 0.032),
    (7.0, 0.024),
    (8.0, 0.018),
];

/// Love's curve ([`LOVE_1957`]) for M >= 1: the not-a-knot cubic spline through the points
/// ([`crate::aero::smooth::spline_curvatures`]: C2, so an integration step that crosses a
/// point sees no jump in the second derivative; it decreases like the table, which a test
/// checks on a fine grid). Above M 8, the table's end, the
/// base-to-free-stream pressure ratio is held at its M 8 value, P_b/P_inf = 0.1936 (an
/// assumption): C_pb = -0.8064 * 2/(gamma M^2), a fixed fraction of the vacuum limit.
pub fn love_supersonic(mach: f64) -> f64 {
    love_on(mach, mach)
}

/// [`love_supersonic`] at `mach` with the formula `branch` picks: the spline's cell that
/// holds `branch`, its cubic continued past the cell, or the held pressure ratio from M 8
/// (each point of the table is a join, [`BaseCorrelation::joins`]).
fn love_on(mach: f64, branch: f64) -> f64 {
    let (m_first, c_first) = LOVE_1957[0];
    let (m_last, c_last) = LOVE_1957[LOVE_1957.len() - 1];
    if branch <= m_first {
        return -c_first;
    }
    if branch >= m_last {
        let ratio_last = 1.0 - c_last * 0.5 * GAMMA_AIR * m_last * m_last;
        return from_pressure_ratio(mach, ratio_last);
    }
    static CURVATURES: std::sync::OnceLock<Vec<f64>> = std::sync::OnceLock::new();
    let c = CURVATURES.get_or_init(|| crate::aero::smooth::spline_curvatures(&LOVE_1957));
    let cell = LOVE_1957.partition_point(|p| p.0 <= branch) - 1;
    -crate::aero::smooth::spline_cell(&LOVE_1957, c, cell.min(LOVE_1957.len() - 2), mach)
}

/// McCoy's base pressure for M > 1 (BRL, like Charters' Ref. 10): R. L. McCoy, "MC DRAG - a
/// computer program for estimating the drag coefficients of projectiles", BRL Technical Report
/// ARBRL-TR-02293 (1981), base-drag lines of the program listing, as ported line by line in a
/// public Rust port (`MCDRAG::gen_unclamped`, "Line 110"-"Line 116"):
///
/// P_b/P_inf = [1 + 0.09 M^2 (1 - e^(L_N - L))] [1 + 0.25 M^2 (1 - d_b)] / (1 + 0.2477 M^2
/// + 0.0345 M^4), C_D,base = 1.4286 (1 - P_b/P_inf) d_b^2 / M^2,
///
/// with lengths in calibres (L_N nose, L overall) and d_b the base diameter. Here for a flat
/// base (d_b = 1) behind a long afterbody (e^(L_N - L) -> 0; the thesis body's cylinder is about
/// 10 calibres, e^-10 = 5e-5): P_b/P_inf = (1 + 0.09 M^2)/(1 + 0.2477 M^2 + 0.0345 M^4), and
/// C_pb = (P_b/P_inf - 1) 2/(gamma M^2). Semi-empirical; stated valid for M 0.5 to 5 (notes of
/// a public Haskell port citing the report), extrapolated above; bounded by the vacuum limit
/// because P_b/P_inf > 0. (1.4286 = 2/gamma.)
pub fn mccoy_supersonic(mach: f64) -> f64 {
    let m2 = mach * mach;
    let ratio = (1.0 + 0.09 * m2) / (1.0 + 0.2477 * m2 + 0.0345 * m2 * m2);
    from_pressure_ratio(mach, ratio)
}

/// Fleeman's supersonic base drag, C_D,base = 0.25/M for M > 1 (Niskanen 2009, eq. (3.94),
/// after Fleeman 2001, p. 23; see [`subsonic`]): C_pb = -0.25/M. Above M = 2/(0.25 gamma) =
/// 5.71 the formula asks for less than a vacuum, so it is capped at the vacuum limit there (a
/// bound, not data): C_pb = max(-0.25/M, -2/(gamma M^2)).
pub fn fleeman_supersonic(mach: f64) -> f64 {
    (-0.25 / mach).max(vacuum_limit(mach))
}

/// The subsonic fit below M 1, `supersonic` from M 1.25, and between them the cubic Hermite
/// join of the two (their values and slopes at M 1 and M 1.25; an assumption, C1), with
/// the formula `branch` picks ([`crate::aero::smooth::hermite_join`]).
/// Negative Mach numbers count as their magnitude.
/// `supersonic(mach, branch)` picks its own formula by `branch` from M 1.25 up, and by the
/// Mach number it is evaluated at when the branch lies below (the bridge's slope there).
fn joined((mach, branch): (f64, f64), supersonic: fn(f64, f64) -> f64) -> f64 {
    let b = branch.abs();
    crate::aero::smooth::hermite_join(
        mach.abs(),
        b,
        (SUBSONIC_END_MACH, SUPERSONIC_START_MACH),
        subsonic_unclamped,
        |m| supersonic(m, if b >= SUPERSONIC_START_MACH { b } else { m }),
    )
}

/// [`subsonic`]'s formula without its clamp at M 1, so the join can take its slope there.
fn subsonic_unclamped(mach: f64) -> f64 {
    -(0.12 + 0.13 * mach.max(0.0) * mach.max(0.0))
}

/// Love (1957) supersonic ([`love_supersonic`]), joined to the subsonic fit, for any M.
pub fn love_1957(mach: f64) -> f64 {
    joined((mach, mach), love_on)
}

/// McCoy (1981) supersonic ([`mccoy_supersonic`]), joined to the subsonic fit, for any M.
pub fn mccoy_1981(mach: f64) -> f64 {
    joined((mach, mach), |m, _| mccoy_supersonic(m))
}

/// Fleeman (2001) / Niskanen (2009) for any M: [`subsonic`] to M 1, [`fleeman_supersonic`]
/// above. The two halves meet at -C_pb = 0.25 at M 1, so no bridge is needed.
pub fn fleeman_2001(mach: f64) -> f64 {
    fleeman_on((mach, mach))
}

/// Where Fleeman's -0.25/M meets the vacuum limit -2/(gamma M^2).
const FLEEMAN_CAP_MACH: f64 = 2.0 / (0.25 * GAMMA_AIR);

/// [`fleeman_2001`] at `mach` with the formula `branch` picks: the subsonic fit up to M 1,
/// -0.25/M up to [`FLEEMAN_CAP_MACH`], the vacuum limit above (each formula continued as
/// itself past its range; [`crate::aero::MachPiece`]).
fn fleeman_on((mach, branch): (f64, f64)) -> f64 {
    let (m, b) = (mach.abs(), branch.abs());
    if b <= SUBSONIC_END_MACH {
        subsonic_unclamped(m)
    } else if b < FLEEMAN_CAP_MACH {
        -0.25 / m
    } else {
        vacuum_limit(m)
    }
}

/// The base pressure correlations available.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BaseCorrelation {
    /// Love, NACA TN 3819 (1957), tabulated ([`love_1957`]).
    #[default]
    Love1957,
    /// McCoy, BRL MC DRAG (1981) ([`mccoy_1981`]).
    McCoy1981,
    /// Fleeman (2001) via Niskanen (2009) ([`fleeman_2001`]).
    Fleeman2001,
}

impl BaseCorrelation {
    /// Every correlation, for reports and tests.
    pub const ALL: [BaseCorrelation; 3] = [Self::Love1957, Self::McCoy1981, Self::Fleeman2001];

    /// The correlation as a plain function of Mach number, C_pb(M).
    pub fn function(self) -> fn(f64) -> f64 {
        match self {
            Self::Love1957 => love_1957,
            Self::McCoy1981 => mccoy_1981,
            Self::Fleeman2001 => fleeman_2001,
        }
    }

    /// The Mach numbers at which the correlation is not smooth (C1 or C0 there): its joins,
    /// data points and caps, for [`crate::aero::buildup_table`]'s nodes.
    pub fn kinks(self) -> Vec<f64> {
        let mut kinks = vec![SUBSONIC_END_MACH];
        match self {
            Self::Love1957 => {
                kinks.push(SUPERSONIC_START_MACH);
                kinks.extend(LOVE_1957.iter().map(|p| p.0));
            }
            Self::McCoy1981 => kinks.push(SUPERSONIC_START_MACH),
            Self::Fleeman2001 => kinks.push(FLEEMAN_CAP_MACH),
        }
        kinks
    }

    /// The Mach numbers at which the correlation changes formula (C1 or C0 there), for
    /// [`crate::aero::MachPiece`]: the subsonic fit's end and the supersonic formula's
    /// start or cap; for Love, every point of its table (the knots of its spline, whose
    /// third derivative jumps there, and the table's end at M 8).
    pub fn joins(self) -> Vec<f64> {
        match self {
            Self::Love1957 => {
                let mut joins = vec![SUBSONIC_END_MACH];
                joins.extend(LOVE_1957.iter().skip(1).map(|p| p.0));
                joins
            }
            Self::McCoy1981 => vec![SUBSONIC_END_MACH, SUPERSONIC_START_MACH],
            Self::Fleeman2001 => vec![SUBSONIC_END_MACH, FLEEMAN_CAP_MACH],
        }
    }

    /// C_pb at `mach` with the formula `branch` picks (`mach` itself
    /// off a leg; [`crate::aero::MachPiece`]).
    pub fn coefficient_on(self, mach: f64, branch: f64) -> f64 {
        match self {
            Self::Love1957 => joined((mach, branch), love_on),
            Self::McCoy1981 => joined((mach, branch), |m, _| mccoy_supersonic(m)),
            Self::Fleeman2001 => fleeman_on((mach, branch)),
        }
    }

    /// Short name for reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::Love1957 => "Love (1957)",
            Self::McCoy1981 => "McCoy (1981)",
            Self::Fleeman2001 => "Fleeman (2001)",
        }
    }

    /// Source citation for reports (the subsonic part and the M 1-1.25 bridge are shared).
    pub fn source(self) -> &'static str {
        match self {
            Self::Love1957 => {
                "E. S. Love, NACA TN 3819 (1957), bodies of revolution, turbulent boundary layer, \
                 as plotted in L. H. Jorgensen, NASA TN D-6996 (1973) Fig. 8 (third-party \
                 digitisation), M 1-8, a cubic spline through the points; P_b/P_inf held above \
                 M 8; subsonic: Fleeman (2001) via Niskanen (2009) eq. 3.94; cubic Hermite join \
                 M 1-1.25"
            }
            Self::McCoy1981 => {
                "R. L. McCoy, MC DRAG, BRL ARBRL-TR-02293 (1981), base pressure of a flat base \
                 behind a long cylinder, M > 1.25; subsonic: Fleeman (2001) via Niskanen (2009) \
                 eq. 3.94; cubic Hermite join M 1-1.25"
            }
            Self::Fleeman2001 => {
                "E. L. Fleeman, Tactical Missile Design (AIAA 2001) p. 23, via S. Niskanen, \
                 OpenRocket technical documentation (2009) eq. 3.94: C_D,base = 0.12 + 0.13 M^2 \
                 (M < 1), 0.25/M (M > 1), capped at the vacuum limit above M 5.71"
            }
        }
    }
}

/// Base pressure coefficient (P_b - P_inf)/q_inf of `correlation` at Mach `mach` (negative).
pub fn base_pressure_coefficient(correlation: BaseCorrelation, mach: f64) -> f64 {
    (correlation.function())(mach)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(got: f64, want: f64, rel: f64) -> bool {
        (got - want).abs() <= rel * want.abs()
    }

    /// The spline through Love's points passes through them and decreases between them as
    /// the table does; against the monotone (Fritsch-Carlson) cubic through the same points
    /// it differs by less than 1.5 % of -C_pb (the two readings of one digitised curve).
    #[test]
    fn love_spline_decreases_and_stays_near_the_monotone_cubic() {
        for &(m, c) in &LOVE_1957 {
            assert!((love_supersonic(m) + c).abs() < 1e-15, "{m}");
        }
        let mut previous = -love_supersonic(1.0);
        let mut largest: f64 = 0.0;
        for k in 1..=7000 {
            let m = 1.0 + k as f64 * 1e-3;
            let v = -love_supersonic(m);
            assert!(v < previous, "not decreasing at M {m}");
            previous = v;
            let fc = crate::aero::smooth::monotone_cubic(&LOVE_1957, m);
            largest = largest.max((v - fc).abs() / fc);
        }
        assert!(largest < 0.015, "{largest}");
    }

    #[test]
    fn love_agrees_with_an_independent_reading_of_the_mil_hdbk_762_replot() {
        // MIL-HDBK-762 (1990) Fig. 5-139, p. 5-208, Love's solid line, read to +-0.001 by the
        // hpr project (nrdptel/fusionspace-eridanus, crates/hpr-aero/src/afterbody.rs,
        // LOVE_BASE_PRESSURE). The two digitisations differ by 0.6 % to 4.1 %.
        let mil_hdbk = [(2.5, 0.1195), (3.0, 0.097), (3.5, 0.0805), (4.0, 0.067)];
        let more = [(4.5, 0.0565), (5.0, 0.0475)];
        for (m, c) in mil_hdbk.into_iter().chain(more) {
            assert!(close(-love_1957(m), c, 0.045), "M {m}: {}", -love_1957(m));
        }
        // The table's own points are reproduced exactly from M 1.25 up.
        for (m, c) in LOVE_1957.into_iter().skip(1) {
            assert!((-love_1957(m) - c).abs() < 1e-12, "M {m}");
        }
    }

    #[test]
    fn fleeman_and_mccoy_reproduce_their_published_formulas() {
        // Niskanen (2009) eq. 3.94: 0.12 + 0.13 M^2 below M 1, 0.25/M above.
        for (m, cd) in [
            (0.0, 0.12),
            (0.5, 0.1525),
            (1.0, 0.25),
            (2.0, 0.125),
            (4.0, 0.0625),
        ] {
            assert!(close(-fleeman_2001(m), cd, 1e-12), "M {m}");
        }
        // McCoy (1981) at M 2: P_b/P_inf = 1.36/2.5428 = 0.534844; C_D,base = 1.4286 x 0.465156/4.
        let ratio: f64 = 1.36 / (1.0 + 0.2477 * 4.0 + 0.0345 * 16.0);
        assert!(close(-mccoy_1981(2.0), 1.4286 * (1.0 - ratio) / 4.0, 1e-4));
        assert!(close(-mccoy_1981(2.0), 0.166127, 1e-5));
    }

    #[test]
    fn no_correlation_goes_below_the_vacuum_limit() {
        for c in BaseCorrelation::ALL {
            for i in 1..=9000 {
                let m = 1.0 + i as f64 * 1e-3;
                let cpb = base_pressure_coefficient(c, m);
                assert!(
                    cpb >= vacuum_limit(m) && cpb < 0.0,
                    "{} M {m}: {cpb}",
                    c.name()
                );
            }
        }
        // The cap is active for Fleeman above 2/(0.25 gamma) = 5.714.
        assert_eq!(fleeman_2001(8.0), vacuum_limit(8.0));
        assert!(fleeman_2001(5.0) > vacuum_limit(5.0));
    }

    #[test]
    fn every_correlation_is_finite_and_continuous_from_mach_0_to_10() {
        for c in BaseCorrelation::ALL {
            let f = c.function();
            let mut prev = f(0.0);
            for i in 1..=100_000 {
                let m = i as f64 * 1e-4;
                let v = f(m);
                assert!(v.is_finite() && v < 0.0, "{} M {m}", c.name());
                // No jumps: the steepest slope anywhere (the C1 join's dip between M 1 and
                // 1.25) is under 0.6 per unit Mach.
                assert!((v - prev).abs() < 6e-5, "{} jump at M {m}", c.name());
                prev = v;
            }
            for joint in [SUBSONIC_END_MACH, SUPERSONIC_START_MACH, 8.0] {
                let (lo, hi) = (f(joint - 1e-9), f(joint + 1e-9));
                assert!((lo - hi).abs() < 1e-8, "{} at M {joint}", c.name());
            }
        }
    }

    #[test]
    fn conventions() {
        // Fig. 8 divides by rho V^2, not q: half the usual coefficient.
        assert_eq!(fig8_coefficient(-0.2), -0.1);
        assert!(close(vacuum_limit(2.0), -1.0 / 2.8, 1e-15));
        assert_eq!(from_pressure_ratio(3.0, 0.0), vacuum_limit(3.0));
        assert_eq!(
            base_pressure_coefficient(BaseCorrelation::default(), 2.0),
            -0.145
        );
        assert_eq!(love_1957(-2.0), love_1957(2.0));
    }
}

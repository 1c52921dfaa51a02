//! The thesis's drag and lift build-up (Sections IV and V), from the Table I geometry alone.
//!
//! All coefficients are referred to d^2 (Section VII: D = C_D q d^2), each component computed
//! on its own area and converted:
//!
//! C_D = C_D0B + C_D0T + C_D0W + C_DiW                                   (Section IV)
//! C_D0B = C_f S_wet,body/d^2 + C_DN (pi/4) + (-C_pb)(pi/4)          body: friction, nose, base
//! C_D0T = [C_f + (16/3)(t/c)^2 / beta] S_T/d^2                        tail: friction, wave
//! C_D0W = [C_f + (16/3)(t/c)^2 / beta] S_W/d^2                        wing: friction, wave
//! C_DiW = 4 alpha_w^2 / beta S_W/d^2   (alpha_w in rad; 0.00122 alpha^2 in deg, Section IV)
//! C_L = 4 alpha_w / beta S_W/d^2                                      (Section V)
//!
//! with beta = sqrt(M^2 - 1), C_DN the cone's wave drag on its base area and C_pb the base
//! pressure coefficient. Subsonic (M <= 0.8, Section IV): the wave drag is replaced by a form
//! drag of 0.001 on planform area, induced drag is zero, and there is no nose wave drag; the
//! subsonic wing lift slope (which the thesis never needed) is the Helmbold-Diederich formula
//! of USAF DATCOM Section 4.1.3.2. Linear theory is singular at M = 1, so every term that
//! changes form is bridged between M 0.8 and M 1.2 by the cubic Hermite polynomial matching
//! the subsonic and supersonic values and slopes at those two Mach numbers: C_D and C_L are
//! finite and continuously differentiable for 0 <= M <= 10: the tabulated components (the
//! base pressure's data points, the nose wave drag sampled every 0.01 in Mach) are
//! interpolated by C2 cubic splines ([`smooth`]). The Mach numbers where a formula changes
//! ([`BuildUp::joins`]) bound the pieces a leg is locked to ([`MachPiece`]). Friction is
//! C_f = 0.002 on wetted
//! area for the body and on planform area for wing and tail (Section IV's "based on wing
//! area"), or a Reynolds-number-dependent C_f when the vehicle asks for it.

use super::base_pressure::BaseCorrelation;
use super::buildup_table::{BuildUpTable, MachTerms};
use super::{IncidenceCurves, IncidencePiece, LinearInIncidence, MachPiece};
use super::{conical, friction, smooth};
use crate::atmosphere::Ambient;
use crate::geometry::{Geometry, Surface};
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_4, PI};
use std::sync::{Arc, Mutex, OnceLock};

/// Mach number below which the thesis's subsonic assumptions hold.
pub const SUBSONIC_LIMIT: f64 = 0.8;
/// Mach number above which linear supersonic theory is used.
pub const SUPERSONIC_LIMIT: f64 = 1.2;

/// (16/3) (t/c)^2: the thin circular-arc airfoil's wave drag factor (Section IV, Ref. 12).
pub fn wave_drag_factor(thickness_ratio: f64) -> f64 {
    16.0 / 3.0 * thickness_ratio * thickness_ratio
}

/// Subsonic form drag on planform area (Section IV: "arbitrarily set at .001").
pub const SUBSONIC_FORM_DRAG: f64 = 0.001;

/// Value of `sub` below `SUBSONIC_LIMIT`, of `sup` above `SUPERSONIC_LIMIT`, and between them the
/// cubic Hermite polynomial through both ends' values and slopes, so the result is
/// C1-continuous in Mach number ([`smooth::hermite_join`]); `branch` picks the formula
/// (`mach` itself off a leg). `join` holds what the bridge reads at its ends, made once of
/// the same `sub` and `sup` ([`bridge`]).
fn bridged(
    join: &smooth::Join,
    (mach, branch): (f64, f64),
    sub: impl Fn(f64) -> f64,
    sup: impl Fn(f64) -> f64,
) -> f64 {
    join.value(mach, branch, sub, sup)
}

/// The join [`bridged`] reads for the formulas `sub` and `sup`.
fn bridge(sub: impl Fn(f64) -> f64, sup: impl Fn(f64) -> f64) -> smooth::Join {
    smooth::Join::new((SUBSONIC_LIMIT, SUPERSONIC_LIMIT), sub, sup)
}

/// No drag or lift (a subsonic formula of the terms that have none).
fn none(_mach: f64) -> f64 {
    0.0
}

/// A surface's subsonic form drag on planform area ([`SUBSONIC_FORM_DRAG`]).
fn form_drag(_mach: f64) -> f64 {
    SUBSONIC_FORM_DRAG
}

/// Supersonic wave drag of a surface of wave-drag factor `factor` on planform area:
/// factor / beta (Section IV).
fn surface_wave(factor: f64) -> impl Fn(f64) -> f64 {
    move |m| factor / beta(m)
}

/// Supersonic induced drag on wing area per rad^2: k / beta (Section V).
fn induced(k: f64) -> impl Fn(f64) -> f64 {
    move |m| k / beta(m)
}

/// Supersonic wing lift slope on wing area, per rad: 4 / beta (Section V).
fn supersonic_lift_slope(mach: f64) -> f64 {
    4.0 / beta(mach)
}

/// Subsonic wing lift slope on wing area, per rad, of aspect ratio `aspect` and squared
/// half-chord sweep tangent `tan2`: Helmbold-Diederich, 2 pi A / (2 + sqrt(4 + A^2 (1 - M^2 +
/// tan^2 Lambda_c/2))) (USAF DATCOM 4.1.3.2, Eq. 4.1.3.2-a with kappa = 1).
fn subsonic_lift_slope(aspect: f64, tan2: f64) -> impl Fn(f64) -> f64 {
    move |m| {
        let root = (4.0 + aspect * aspect * (1.0 - m * m + tan2)).sqrt();
        2.0 * std::f64::consts::PI * aspect / (2.0 + root)
    }
}

/// The build-up's joins under base correlation `base`, increasing ([`BuildUp::joins`]).
fn mach_joins(base: BaseCorrelation) -> Vec<f64> {
    let mut joins = vec![SUBSONIC_LIMIT, SUPERSONIC_LIMIT];
    joins.extend(base.joins());
    joins.sort_by(f64::total_cmp);
    joins.dedup();
    joins
}

fn beta(mach: f64) -> f64 {
    (mach * mach - 1.0).max(0.0).sqrt()
}

pub use super::mach_series::MachSeries;

/// How skin friction is modelled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SkinFriction {
    /// A constant coefficient (the thesis: 0.002).
    Constant(f64),
    /// Turbulent flat plate by Van Driest II, at the flight's Mach and Reynolds numbers.
    VanDriestII,
}

/// The flight condition the coefficients are evaluated at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightCondition {
    pub mach: f64,
    /// Wing incidence, rad.
    pub alpha_rad: f64,
    /// Reynolds number per metre, rho V / mu.
    pub reynolds_per_m: f64,
    /// Ambient temperature, K.
    pub temperature_k: f64,
    /// The Mach number that picks each join's formula ([`smooth::hermite_join`]): `mach`
    /// itself, or on a leg locked to a [`MachPiece`], a Mach number inside the piece.
    pub branch_mach: f64,
    /// The piece of the incidence range whose cell formulas a declared table evaluates
    /// ([`IncidencePiece::WHOLE`] off a leg: the table as it is).
    pub incidence_piece: IncidencePiece,
}

impl FlightCondition {
    /// Flight at Mach `mach` and wing incidence `alpha_rad` in `ambient` air: Reynolds number
    /// per metre rho V / mu with V = M a and Sutherland's viscosity.
    pub fn in_air(mach: f64, alpha_rad: f64, ambient: &Ambient) -> Self {
        let speed = mach * ambient.speed_of_sound_m_s;
        FlightCondition {
            mach,
            alpha_rad,
            reynolds_per_m: ambient.density_kg_m3 * speed
                / friction::sutherland_viscosity(ambient.temperature_k),
            temperature_k: ambient.temperature_k,
            branch_mach: mach,
            incidence_piece: IncidencePiece::WHOLE,
        }
    }

    /// The flight's Mach number and the one that picks the joins' formulas.
    pub fn machs(&self) -> (f64, f64) {
        (self.mach, self.branch_mach)
    }

    /// The same condition evaluated with the formulas of `piece` ([`MachPiece::branch`]).
    pub fn in_piece(self, piece: MachPiece) -> Self {
        FlightCondition {
            branch_mach: piece.branch(self.mach),
            ..self
        }
    }

    /// The same condition evaluated with the cell formulas of the incidence piece `piece`.
    pub fn in_incidence_piece(self, piece: IncidencePiece) -> Self {
        FlightCondition {
            incidence_piece: piece,
            ..self
        }
    }

    /// The incidence and the one that picks a declared table's incidence cell, rad.
    pub fn incidences(&self) -> (f64, f64) {
        (self.alpha_rad, self.incidence_piece.branch(self.alpha_rad))
    }

    /// [`Self::in_air`] at sea level in the U.S. 1976 atmosphere (what `inspect` and the
    /// audits use: the coefficients do not depend on altitude unless friction does).
    pub fn sea_level(mach: f64, alpha_rad: f64) -> Self {
        Self::in_air(mach, alpha_rad, &crate::atmosphere::us1976(0.0))
    }
}

/// Drag coefficient components, all on d^2.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DragBreakdown {
    pub body_friction: f64,
    pub nose_wave: f64,
    pub base: f64,
    pub wing_friction: f64,
    /// Wave drag supersonic, form drag subsonic.
    pub wing_wave: f64,
    pub tail_friction: f64,
    pub tail_wave: f64,
    pub wing_induced: f64,
}

impl DragBreakdown {
    /// C_D0 = everything but the induced drag.
    pub fn zero_lift(&self) -> f64 {
        self.body_friction
            + self.nose_wave
            + self.base
            + self.wing_friction
            + self.wing_wave
            + self.tail_friction
            + self.tail_wave
    }
    pub fn total(&self) -> f64 {
        self.zero_lift() + self.wing_induced
    }
}

/// How the nose's wave drag is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NoseWave {
    /// The exact Taylor-Maccoll conical flow ([`super::conical::taylor_maccoll`]).
    #[default]
    TaylorMaccoll,
    /// Linear slender-cone theory ([`super::conical::slender_cone_pressure_coefficient`]).
    SlenderCone,
}

/// The choices a vehicle makes for its build-up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BuildUpOptions {
    pub friction: SkinFriction,
    pub base: BaseCorrelation,
    pub nose: NoseWave,
    /// See [`BuildUp::induced_factor`].
    pub induced_factor: f64,
    /// See [`BuildUp::evaluation`].
    pub evaluation: Evaluation,
}

/// How the right-hand side evaluates the build-up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Evaluation {
    /// Every component model at every call (the reference).
    #[default]
    Exact,
    /// From the vehicle's [`BuildUpTable`], built on first use (C1 in Mach, the incidence
    /// exact; its measured error is in docs/models.md).
    Tabulated,
}

/// A vehicle's table, built on first use and shared by every copy of the build-up (a cache,
/// so it takes no part in comparisons and prints as its state only).
#[derive(Clone, Default)]
pub struct LazyTable(OnceLock<Arc<BuildUpTable>>);

impl std::fmt::Debug for LazyTable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let state = if self.0.get().is_some() {
            "built"
        } else {
            "not built"
        };
        write!(f, "LazyTable({state})")
    }
}

impl PartialEq for LazyTable {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// k in C_Di = k alpha^2 / beta by linear theory (Ref. 12's 4 alpha^2 / m).
pub const LINEAR_THEORY_INDUCED_FACTOR: f64 = 4.0;
/// k that the thesis's printed 0.0122 per deg^2 amounts to: 0.0122 (180/pi)^2 = 40.05
/// (ten times linear theory; see docs/models.md).
pub const THESIS_PRINTED_INDUCED_FACTOR: f64 = 0.0122 * (180.0 / PI) * (180.0 / PI);

/// The table of `b`, from the process-wide cache or built now.
fn shared_table(b: &BuildUp) -> Arc<BuildUpTable> {
    type Cache = Mutex<BTreeMap<String, Arc<BuildUpTable>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    // Every parameter the build-up's values depend on (f64s print exactly: shortest
    // round-trip); the nose series follows from the geometry and the nose model.
    let key = format!(
        "{:?} {:?} {:?} {:?} {:?}",
        b.geometry, b.friction, b.base, b.nose, b.induced_factor
    );
    let cache = CACHE.get_or_init(|| Mutex::new(BTreeMap::new()));
    if let Some(found) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return found;
    }
    let table = Arc::new(BuildUpTable::new(b));
    if let Ok(mut c) = cache.lock() {
        c.insert(key, Arc::clone(&table));
    }
    table
}

/// Mach grid of the precomputed nose wave drag (the conical solution costs about 1 ms).
const NOSE_GRID_START: f64 = SUPERSONIC_LIMIT - 0.02;
const NOSE_GRID_END: f64 = 10.0;
const NOSE_GRID_STEP: f64 = 0.01;

/// The cone's wave drag on its base area against Mach, sampled once per (half angle, model):
/// the Taylor-Maccoll series of the bundled vehicles' half angles is read from the table
/// shipped in [`super::nose_table`] (the same bits: a test regenerates it), any other is
/// computed (about 0.5 s).
fn nose_series(half_angle_rad: f64, nose: NoseWave) -> Result<Arc<MachSeries>, String> {
    type Cache = Mutex<BTreeMap<(u64, bool), Arc<MachSeries>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = (half_angle_rad.to_bits(), nose == NoseWave::TaylorMaccoll);
    let cache = CACHE.get_or_init(|| Mutex::new(BTreeMap::new()));
    if let Some(found) = cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
        return Ok(found);
    }
    let series = match (nose, shipped_nose_series(half_angle_rad)) {
        (NoseWave::TaylorMaccoll, Some(shipped)) => shipped,
        _ => compute_nose_series(half_angle_rad, nose)?,
    };
    let series = Arc::new(series);
    if let Ok(mut c) = cache.lock() {
        c.insert(key, Arc::clone(&series));
    }
    Ok(series)
}

/// The shipped Taylor-Maccoll series for exactly this half angle (gamma 1.4, the nose grid),
/// if the table holds it.
fn shipped_nose_series(half_angle_rad: f64) -> Option<MachSeries> {
    use super::nose_table as t;
    let grid = [NOSE_GRID_START, NOSE_GRID_END, NOSE_GRID_STEP, NOSE_GAMMA].map(f64::to_bits);
    if grid != [t::GRID_START, t::GRID_END, t::GRID_STEP, t::GAMMA] {
        return None;
    }
    let (_, bits) = t::TAYLOR_MACCOLL
        .iter()
        .find(|(angle, _)| *angle == half_angle_rad.to_bits())?;
    Some(MachSeries::new(
        NOSE_GRID_START,
        NOSE_GRID_STEP,
        bits.iter().map(|b| f64::from_bits(*b)).collect(),
    ))
}

/// Ratio of specific heats of the nose's conical flow.
const NOSE_GAMMA: f64 = 1.4;

/// The cone's wave drag series computed from the model.
fn compute_nose_series(half_angle_rad: f64, nose: NoseWave) -> Result<MachSeries, String> {
    let mut failure = None;
    let series = MachSeries::sample(
        NOSE_GRID_START,
        NOSE_GRID_END,
        NOSE_GRID_STEP,
        |m| match nose {
            NoseWave::SlenderCone => conical::slender_cone_pressure_coefficient(m, half_angle_rad),
            NoseWave::TaylorMaccoll => {
                match conical::taylor_maccoll(m, half_angle_rad, NOSE_GAMMA) {
                    Ok(flow) => flow.wave_drag_coefficient_on_base_area,
                    Err(e) => {
                        failure.get_or_insert(e.to_string());
                        f64::NAN
                    }
                }
            }
        },
    );
    match failure {
        Some(e) => Err(format!("nose wave drag: {e}")),
        None => Ok(series),
    }
}

/// A configuration's build-up, ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
pub struct BuildUp {
    pub geometry: Geometry,
    pub friction: SkinFriction,
    /// Cone wave drag on its base area, against Mach (zero subsonic).
    pub nose_wave: Arc<MachSeries>,
    /// The base pressure correlation, (P_b - P_inf)/q against Mach.
    pub base: BaseCorrelation,
    /// Which nose wave drag model `nose_wave` holds.
    pub nose: NoseWave,
    /// Induced-drag factor k in C_Di = k alpha^2 / beta (on wing area, alpha in rad): 4 by
    /// linear theory; 40.05 reproduces the thesis's printed 0.0122 per deg^2.
    pub induced_factor: f64,
    /// Exact component models, or the vehicle's table ([`Self::coefficients`]).
    pub evaluation: Evaluation,
    /// The table, when [`Evaluation::Tabulated`] asked for it.
    pub table: LazyTable,
    /// The Mach numbers at which a formula changes with a jump in its second derivative,
    /// increasing ([`MachPiece`]): the transonic bridge's ends and the base correlation's
    /// joins.
    pub joins: Vec<f64>,
    /// What the component models read of the geometry, computed once from it.
    derived: Derived,
}

/// The quantities of a build-up's geometry its component models read at every evaluation,
/// computed once (each the expression it stands for, so the models' values are the same bit
/// for bit).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Derived {
    /// The reference area's d^2, m^2.
    d2: f64,
    /// The body's wetted area, m^2 ([`crate::geometry::Body::wetted_area_m2`]).
    body_wetted_m2: f64,
    tail: Option<SurfaceConstants>,
    wing: Option<SurfaceConstants>,
    /// Wing area on d^2 (0 without a wing).
    wing_on_d2: f64,
    /// The wing's aspect ratio (2 b/2)^2 / S (0 without a wing).
    aspect: f64,
    /// The square of the tangent of the wing's half-chord sweep, tan(Lambda_LE) - (c_r -
    /// c_t) / (2 b/2) (the subsonic lift slope's; 0 without a wing).
    tan2_half_chord_sweep: f64,
    /// The transonic bridges of the nose wave drag, the induced drag and the lift slope.
    nose_bridge: smooth::Join,
    induced_bridge: smooth::Join,
    lift_bridge: smooth::Join,
}

/// One surface's constants in the drag build-up.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SurfaceConstants {
    /// Mean chord (c_r + c_t) / 2, m: the length of its Reynolds number.
    mean_chord_m: f64,
    /// Planform area on d^2.
    on_d2: f64,
    /// Its wave-drag factor 16/3 (t/c)^2 ([`wave_drag_factor`]).
    wave_factor: f64,
    /// The transonic bridge of its wave drag.
    wave_bridge: smooth::Join,
}

impl Derived {
    fn of(geometry: &Geometry, nose_wave: &MachSeries, induced_factor: f64) -> Derived {
        let d2 = geometry.body.diameter_m.powi(2);
        let surface = |s: &Surface| {
            let wave_factor = wave_drag_factor(s.thickness_ratio);
            SurfaceConstants {
                mean_chord_m: 0.5 * (s.root_chord_m + s.tip_chord_m()),
                on_d2: s.area_m2 / d2,
                wave_factor,
                wave_bridge: bridge(form_drag, surface_wave(wave_factor)),
            }
        };
        let tan_half_chord_sweep = geometry.wing.map_or(0.0, |w| {
            w.leading_edge_sweep_rad.tan()
                - (w.root_chord_m - w.tip_chord_m()) / (2.0 * w.panel_span_m)
        });
        let aspect = geometry.wing.map_or(0.0, |w| {
            let span = 2.0 * w.panel_span_m;
            span * span / w.area_m2
        });
        let tan2_half_chord_sweep = tan_half_chord_sweep.powi(2);
        Derived {
            d2,
            body_wetted_m2: geometry.body.wetted_area_m2(),
            tail: geometry.tail.as_ref().map(surface),
            wing: geometry.wing.as_ref().map(surface),
            wing_on_d2: geometry.wing.map_or(0.0, |w| w.area_m2) / d2,
            aspect,
            tan2_half_chord_sweep,
            nose_bridge: bridge(none, |m| nose_wave.value(m)),
            induced_bridge: bridge(none, induced(induced_factor)),
            lift_bridge: bridge(
                subsonic_lift_slope(aspect, tan2_half_chord_sweep),
                supersonic_lift_slope,
            ),
        }
    }
}

impl BuildUp {
    /// The build-up of `geometry` with `options`; fails where the nose cone's shock detaches.
    pub fn new(geometry: Geometry, options: &BuildUpOptions) -> Result<Self, String> {
        let nose_wave = nose_series(geometry.body.nose_half_angle_rad(), options.nose)?;
        Ok(BuildUp {
            geometry,
            friction: options.friction,
            derived: Derived::of(&geometry, &nose_wave, options.induced_factor),
            nose_wave,
            base: options.base,
            nose: options.nose,
            induced_factor: options.induced_factor,
            evaluation: options.evaluation,
            table: LazyTable::default(),
            joins: mach_joins(options.base),
        })
    }

    /// (C_D, C_L) on d^2 at `c`, as [`Self::evaluation`] asks: the component models, or
    /// the table (the exact models above its Mach range).
    pub fn coefficients(&self, c: &FlightCondition) -> (f64, f64) {
        IncidenceCurves::Linear(self.incidence_terms(c)).coefficients(c.alpha_rad)
    }

    /// C_D0, K and Lambda at `c` (its incidence ignored), from the table when the build-up
    /// is evaluated from one and `c` is inside it, else from the component models.
    pub fn incidence_terms(&self, c: &FlightCondition) -> LinearInIncidence {
        self.tabulated()
            .and_then(|t| t.incidence_terms(self, c))
            .unwrap_or_else(|| self.exact_incidence_terms(c))
    }

    /// C_D0, K and Lambda at `c` from the component models (Sections IV-V), on d^2.
    ///
    /// Out of line: inlined into [`Self::incidence_terms`], the tabulated evaluation's
    /// fall-back above its table, it made every tabulated evaluation dearer (measured: 2 %
    /// more instructions in a tabulated A-III trajectory, 1 % fewer in an exact one
    /// out of line).
    #[inline(never)]
    fn exact_incidence_terms(&self, c: &FlightCondition) -> LinearInIncidence {
        let to_d2 = self.derived.wing_on_d2;
        LinearInIncidence {
            zero_lift: self.zero_lift_drag(c).zero_lift(),
            induced_per_alpha2: self.induced_per_alpha2(c) * to_d2,
            lift_per_alpha: self.wing_lift_slope_on(c.machs()) * to_d2,
        }
    }

    /// The vehicle's table if it is evaluated from one, built on first use (once per
    /// process for each distinct build-up: a process-wide cache keyed by the build-up's
    /// parameters, so that the members of a study share it).
    pub fn tabulated(&self) -> Option<&BuildUpTable> {
        if self.evaluation != Evaluation::Tabulated {
            return None;
        }
        Some(self.table.0.get_or_init(|| shared_table(self)))
    }

    /// C_D0, K and Lambda at `mach` from the component models ([`BuildUpTable`]'s
    /// functions); C_D0 without the skin friction when it depends on the Reynolds number.
    pub fn mach_terms(&self, mach: f64) -> MachTerms {
        let zero = self.drag(&FlightCondition::sea_level(mach, 0.0));
        let friction = zero.body_friction + zero.wing_friction + zero.tail_friction;
        let others = zero.nose_wave + zero.base + zero.wing_wave + zero.tail_wave;
        let unit = self.drag(&FlightCondition::sea_level(mach, 1.0));
        MachTerms {
            zero_lift: if self.friction_depends_on_reynolds() {
                others
            } else {
                others + friction
            },
            induced_per_alpha2: unit.wing_induced,
            lift_per_alpha: self.lift(mach, 1.0),
        }
    }

    /// True when the skin friction depends on the Reynolds number (and so on altitude).
    pub fn friction_depends_on_reynolds(&self) -> bool {
        matches!(self.friction, SkinFriction::VanDriestII)
    }

    /// The skin-friction drag of body, wing and tail at `c`, on d^2.
    pub fn friction_drag(&self, c: &FlightCondition) -> f64 {
        let d = &self.derived;
        let surface =
            |s: &Option<SurfaceConstants>| s.map_or(0.0, |s| self.surface_friction(&s, c));
        self.body_friction(c) + surface(&d.wing) + surface(&d.tail)
    }

    /// The Mach numbers at which the build-up is not smooth (C1 at most): the transonic
    /// bridge's ends, the base pressure correlation's, and the nose wave-drag series' grid.
    pub fn kinks(&self) -> Vec<f64> {
        let mut kinks = vec![SUBSONIC_LIMIT, SUPERSONIC_LIMIT];
        kinks.extend(self.base.kinks());
        let s = &self.nose_wave;
        kinks.extend((0..s.values.len()).map(|i| s.start + s.step * i as f64));
        kinks
    }

    /// Each component model with its source, for reports.
    pub fn sources(&self) -> Vec<(&'static str, String)> {
        let friction = match self.friction {
            SkinFriction::Constant(cf) => format!("C_f = {cf} on wetted (body) and planform (surfaces) area, thesis Section IV"),
            SkinFriction::VanDriestII => "Van Driest II turbulent flat plate (Hopkins & Inouye, NASA TN D-6353, 1971), adiabatic wall".into(),
        };
        vec![
            ("build-up", "thesis Sections IV-V, on d^2; subsonic assumptions below M 0.8, cubic Hermite bridge M 0.8-1.2".into()),
            ("skin friction", friction),
            ("nose wave drag", match self.nose {
                NoseWave::TaylorMaccoll => "exact conical flow, Taylor & Maccoll (Proc. R. Soc. A 139, 1933); checked against Sims, NASA SP-3004 (1964); sampled every 0.01 in Mach on a cubic spline".into(),
                NoseWave::SlenderCone => "linear slender-cone theory, C_p = delta^2 (2 ln(2/(beta delta)) - 1); sampled every 0.01 in Mach on a cubic spline".into(),
            }),
            ("base pressure", self.base.source().to_string()),
            ("wing and tail wave drag", "(16/3)(t/c)^2 / sqrt(M^2-1), thin circular-arc airfoil (thesis Ref. 12)".into()),
            ("induced drag", format!("{} alpha^2 / sqrt(M^2-1) on wing area (linear theory: 4)", self.induced_factor)),
            ("lift", "4 alpha / sqrt(M^2-1) (Ackeret) supersonic; Helmbold-Diederich (USAF DATCOM 4.1.3.2) subsonic".into()),
        ]
    }

    fn d2(&self) -> f64 {
        self.derived.d2
    }

    fn friction_coefficient(&self, c: &FlightCondition, length_m: f64) -> f64 {
        match self.friction {
            SkinFriction::Constant(cf) => cf,
            SkinFriction::VanDriestII => {
                friction::van_driest_ii(c.mach, c.reynolds_per_m * length_m, c.temperature_k)
            }
        }
    }

    /// The body's skin-friction drag on d^2 (C_f at its length, on its wetted area).
    fn body_friction(&self, c: &FlightCondition) -> f64 {
        let length_m = self.geometry.body.length_m;
        self.friction_coefficient(c, length_m) * self.derived.body_wetted_m2 / self.d2()
    }

    /// A surface's skin-friction drag on d^2 (C_f at its mean chord, on planform area).
    fn surface_friction(&self, s: &SurfaceConstants, c: &FlightCondition) -> f64 {
        self.friction_coefficient(c, s.mean_chord_m) * s.on_d2
    }

    /// Friction plus wave (supersonic) or form (subsonic) drag of a surface, on d^2.
    fn surface_terms(&self, s: &SurfaceConstants, c: &FlightCondition) -> (f64, f64) {
        let friction = self.surface_friction(s, c);
        let wave = bridged(
            &s.wave_bridge,
            c.machs(),
            form_drag,
            surface_wave(s.wave_factor),
        );
        let wave = wave * s.on_d2;
        (friction, wave)
    }

    /// Every drag component at `c`, on d^2 (Section IV).
    pub fn drag(&self, c: &FlightCondition) -> DragBreakdown {
        let mut out = self.zero_lift_drag(c);
        if let Some(w) = &self.geometry.wing {
            out.wing_induced =
                self.induced_per_alpha2(c) * c.alpha_rad * c.alpha_rad * w.area_m2 / self.d2();
        }
        out
    }

    /// Every drag component at `c` but the induced drag (none of them depends on the
    /// incidence), on d^2.
    fn zero_lift_drag(&self, c: &FlightCondition) -> DragBreakdown {
        let mut out = DragBreakdown {
            body_friction: self.body_friction(c),
            nose_wave: bridged(&self.derived.nose_bridge, c.machs(), none, |m| {
                self.nose_wave.value(m)
            }) * FRAC_PI_4,
            base: -self.base.coefficient_on(c.mach, c.branch_mach) * FRAC_PI_4,
            ..DragBreakdown::default()
        };
        if let Some(t) = &self.derived.tail {
            (out.tail_friction, out.tail_wave) = self.surface_terms(t, c);
        }
        if let Some(w) = &self.derived.wing {
            (out.wing_friction, out.wing_wave) = self.surface_terms(w, c);
        }
        out
    }

    /// The wing's induced drag on wing area per rad^2 of incidence, K / beta supersonic and
    /// none subsonic (Section V), bridged between.
    fn induced_per_alpha2(&self, c: &FlightCondition) -> f64 {
        let induced = induced(self.induced_factor);
        bridged(&self.derived.induced_bridge, c.machs(), none, induced)
    }

    /// Wing lift slope on wing area, per rad: 4/beta supersonic (Section V); Helmbold-Diederich
    /// subsonic, 2 pi A / (2 + sqrt(4 + A^2 (1 - M^2 + tan^2 Lambda_c/2))) (USAF DATCOM
    /// 4.1.3.2, Eq. 4.1.3.2-a with kappa = 1); bridged between.
    pub fn wing_lift_slope(&self, mach: f64) -> f64 {
        self.wing_lift_slope_on((mach, mach))
    }

    /// [`Self::wing_lift_slope`] at `mach` with the formula `branch` picks ([`bridged`]).
    fn wing_lift_slope_on(&self, machs: (f64, f64)) -> f64 {
        if self.geometry.wing.is_none() {
            return 0.0;
        }
        let d = &self.derived;
        let subsonic = subsonic_lift_slope(d.aspect, d.tan2_half_chord_sweep);
        bridged(&d.lift_bridge, machs, subsonic, supersonic_lift_slope)
    }

    /// C_L on d^2 at Mach `mach` and wing incidence `alpha_rad` (Section V).
    pub fn lift(&self, mach: f64, alpha_rad: f64) -> f64 {
        self.lift_on((mach, mach), alpha_rad)
    }

    /// C_L on d^2 at flight condition `c` (its Mach number, incidence and branch).
    pub fn lift_at(&self, c: &FlightCondition) -> f64 {
        self.lift_on(c.machs(), c.alpha_rad)
    }

    fn lift_on(&self, machs: (f64, f64), alpha_rad: f64) -> f64 {
        let area = self.geometry.wing.map_or(0.0, |w| w.area_m2);
        self.wing_lift_slope_on(machs) * alpha_rad * area / self.d2()
    }

    /// The wing incidence of maximum L/D: C_D0 = C_Di, i.e. alpha = sqrt(C_D0 / k') with
    /// C_Di = k' alpha^2 (Section V), held at the wing's alpha_max (Section II, assumption 4).
    /// `None` without a wing or where there is no induced drag (subsonic).
    pub fn alpha_for_max_lift_to_drag(&self, c: &FlightCondition) -> Option<f64> {
        let w = self.geometry.wing.as_ref()?;
        let alpha = self.alpha_for_max_lift_to_drag_unlimited(c)?;
        Some(w.alpha_max_rad.map_or(alpha, |max| alpha.min(max)))
    }

    /// [`Self::alpha_for_max_lift_to_drag`] without the alpha_max limit: sqrt(C_D0 / k').
    pub fn alpha_for_max_lift_to_drag_unlimited(&self, c: &FlightCondition) -> Option<f64> {
        IncidenceCurves::Linear(self.exact_incidence_terms(c))
            .alpha_for_max_lift_to_drag_unlimited()
    }

    /// Maximum L/D at `c` (the incidence of [`Self::alpha_for_max_lift_to_drag`]).
    pub fn max_lift_to_drag(&self, c: &FlightCondition) -> Option<f64> {
        let alpha = self.alpha_for_max_lift_to_drag(c)?;
        let at = FlightCondition {
            alpha_rad: alpha,
            ..*c
        };
        Some(self.lift_at(&at) / self.drag(&at).total())
    }
}

/// The source of `src/aero/nose_table.rs` for these nose half angles (as f64 bits),
/// every value computed: `tests/nose_table.rs` compares the shipped file with it and
/// rewrites it when `WINGRANGE_WRITE_NOSE_TABLE` is set.
#[doc(hidden)]
pub fn generated_nose_table(angles: &std::collections::BTreeSet<u64>) -> String {
    let mut out = String::from(
        "//! Generated: the Taylor-Maccoll nose wave drag on base area ([`super::buildup`]'s nose\n\
         //! grid, gamma 1.4) for the bundled vehicles' nose half angles, as f64 bits. Do not edit:\n\
         //! `WINGRANGE_WRITE_NOSE_TABLE=1 cargo test --test nose_table` rewrites it, and the test\n\
         //! without the variable recomputes every value and compares it bit for bit.\n\n",
    );
    let hex = |x: f64| format!("{:#018x}", x.to_bits());
    out += &format!(
        "pub const GRID_START: u64 = {};\npub const GRID_END: u64 = {};\n\
         pub const GRID_STEP: u64 = {};\npub const GAMMA: u64 = {};\n\n",
        hex(NOSE_GRID_START),
        hex(NOSE_GRID_END),
        hex(NOSE_GRID_STEP),
        hex(NOSE_GAMMA)
    );
    out += "/// (half angle in rad, values from the grid's start), as f64 bits.\n";
    out += "#[rustfmt::skip]\npub const TAYLOR_MACCOLL: &[(u64, &[u64])] = &[\n";
    for &a in angles {
        let deg = f64::from_bits(a).to_degrees();
        out += &format!("    // {deg:.6} deg\n    ({a:#018x}, &[\n");
        let s = compute_nose_series(f64::from_bits(a), NoseWave::TaylorMaccoll).unwrap();
        for row in s.values.chunks(4) {
            let row: Vec<String> = row.iter().map(|v| hex(*v)).collect();
            out += &format!("        {},\n", row.join(", "));
        }
        out += "    ]),\n";
    }
    out += "];\n";
    out
}

/// The nose half angles (as f64 bits) whose Taylor-Maccoll series is shipped.
#[doc(hidden)]
pub fn shipped_nose_half_angles() -> Vec<u64> {
    super::nose_table::TAYLOR_MACCOLL
        .iter()
        .map(|(a, _)| *a)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shipped_series_are_the_computed_ones_bit_for_bit() {
        for a in shipped_nose_half_angles() {
            let half = f64::from_bits(a);
            let from_table = shipped_nose_series(half).expect("shipped");
            let computed = compute_nose_series(half, NoseWave::TaylorMaccoll).unwrap();
            assert_eq!(from_table.start.to_bits(), computed.start.to_bits());
            assert_eq!(from_table.step.to_bits(), computed.step.to_bits());
            let bits = |s: &MachSeries| s.values.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&from_table), bits(&computed), "half angle {half} rad");
        }
    }
    #[test]
    fn other_half_angles_are_computed() {
        assert!(shipped_nose_series(0.1).is_none());
        let series = nose_series(0.1, NoseWave::TaylorMaccoll).unwrap();
        let direct = conical::taylor_maccoll(3.0, 0.1, NOSE_GAMMA).unwrap();
        let at = ((3.0 - NOSE_GRID_START) / NOSE_GRID_STEP).round() as usize;
        assert_eq!(series.values[at], direct.wave_drag_coefficient_on_base_area);
    }
}

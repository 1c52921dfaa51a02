//! The scenario file as written: serde structures that mirror the YAML one to one.
//!
//! Nothing here is checked beyond types and units; `super::build` turns these into the
//! checked model. Every struct denies unknown fields, so a misspelt key is an error.

pub mod audit;
pub mod study;

use crate::atmosphere::AtmosphereModel;
use crate::earth::{EarthShape, GravityModel};
use crate::units::{
    self, Acceleration, Angle, AngularRate, Area, Dimension, Force, GravitationalParameter, Kind,
    Length, Mass, MassFlowRate, Pressure, Quantity, Time, Velocity,
};
use audit::ModelQuantity;
use schemars::JsonSchema;
use serde::Deserialize;
use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde_saphyr::Spanned;
use std::fmt;
use std::marker::PhantomData;

/// A scenario file: one vehicle, one thrust program, the environment and the flight phases,
/// with the expectations the run is checked against.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Scenario name; defaults to the file's stem. Names the report folder.
    #[schemars(with = "Option<String>")]
    pub name: Option<Spanned<String>>,
    /// What this scenario reproduces and from where.
    pub description: Option<String>,
    /// The vehicle, inline or as a path (relative to this file) to a vehicle file.
    #[schemars(with = "IncludeOr<VehicleFile>")]
    pub vehicle: Spanned<IncludeOr<VehicleFile>>,
    /// The thrust program, inline or as a path to a propulsion file; absent: no engine.
    #[schemars(with = "Option<IncludeOr<PropulsionFile>>")]
    pub propulsion: Option<Spanned<IncludeOr<PropulsionFile>>>,
    /// Atmosphere model; default `us1976`.
    #[serde(default)]
    pub atmosphere: AtmosphereChoice,
    /// Earth shape and gravity; default flat Earth, constant standard gravity (the thesis's).
    #[schemars(with = "Option<EarthFile>")]
    pub earth: Option<Spanned<EarthFile>>,
    /// Integrator and tolerances.
    #[schemars(with = "Option<SolverFile>")]
    pub solver: Option<Spanned<SolverFile>>,
    /// State at launch; default at rest on the ground, pointing up.
    #[schemars(with = "Option<InitialFile>")]
    pub initial: Option<Spanned<InitialFile>>,
    /// Flight phases, flown in order; each ends at the first of its `until` conditions.
    /// May be absent in a scenario that only audits model quantities.
    #[schemars(with = "Option<Vec<PhaseFile>>")]
    pub phases: Option<Spanned<Vec<PhaseFile>>>,
    /// Checks of the run against reference values.
    #[serde(default)]
    pub expect: Vec<CheckFile>,
    /// Checks of model quantities (no trajectory needed) against the thesis's numbers.
    #[serde(default)]
    pub audit: Vec<AuditFile>,
    /// Numbers of the run to print and report, without a reference: what a what-if wants to
    /// see. A scenario with records and no checks is run and reported, and judges nothing.
    #[serde(default)]
    pub record: Vec<RecordFile>,
    /// Further plots of the run, written beside the standard ones as `<y>-<x>.png`/`.svg`.
    #[serde(default)]
    pub plots: Vec<PlotFile>,
    /// Runs of this scenario with fields varied by path (`wingrange run` runs the study;
    /// the scenario as written is its base). See `crate::study`.
    pub study: Option<study::StudyFile>,
    /// What `trajectory.csv` holds; default one row per accepted step and per event.
    #[schemars(with = "Option<OutputFile>")]
    pub output: Option<Spanned<OutputFile>>,
}

/// The rows of `trajectory.csv`.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OutputFile {
    /// One row every `interval` of time since launch (> 0), from the integrator (each row
    /// one Runge-Kutta step from the accepted step before it), with every event's row too.
    pub interval: Quantity<Time>,
}

/// A plot of the run: y quantities against an x quantity, each axis in a unit.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlotFile {
    /// The quantity on the x axis (`time`, `range`, `altitude`, `mach`, ...).
    pub x: QuantityName,
    /// Unit of the x axis (`s`, `km`, `mi`); omit for Mach.
    #[schemars(with = "Option<String>")]
    pub x_unit: Option<Spanned<String>>,
    /// One or more quantities of one dimension.
    #[schemars(with = "Vec<QuantityName>")]
    pub y: Spanned<Vec<QuantityName>>,
    /// Unit of the y axis (`ft`, `ft/s`, `lbf`); omit for Mach.
    #[schemars(with = "Option<String>")]
    pub y_unit: Option<Spanned<String>>,
}

/// A quantity of the run to print and report.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RecordFile {
    /// The quantity to record (as for checks: `range`, `velocity`, `mach`, ...).
    pub quantity: QuantityName,
    /// An event name (`apogee`, `burnout`, `glide.end`, ...) or `max`, `min`, `end`.
    #[schemars(with = "String")]
    pub at: Spanned<String>,
    /// Unit to print it in (`ft`, `km`, `ft/s`); default the SI unit.
    #[schemars(with = "Option<String>")]
    pub unit: Option<Spanned<String>>,
}

/// A model quantity held against a reference value.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AuditFile {
    /// A name for the audit, unique in the file.
    #[schemars(with = "String")]
    pub id: Spanned<String>,
    /// The model quantity to evaluate, with its arguments.
    #[schemars(with = "ModelQuantity")]
    pub model: Spanned<ModelQuantity>,
    /// The thesis's value, with a unit of the quantity's dimension (`0.0122`, `6.3 psi`).
    #[schemars(with = "TextOrNumber")]
    pub reference: Spanned<String>,
    /// How far the model may be from the reference: `1 %`, or a value with a unit.
    #[schemars(with = "TextOrNumber")]
    pub tolerance: Spanned<String>,
    /// Where the reference comes from (table, section, figure of the thesis).
    pub source: String,
    /// If the thesis's number is known to be wrong: why (the verdict is then `erratum`).
    pub erratum: Option<String>,
    /// What is known about a disagreement that is not a thesis error (printed with the verdict).
    pub note: Option<String>,
}

/// A value written as text or as a plain number (a reference or a tolerance): `766000 ft`,
/// `0.5 %`, `0.8`. Only for the JSON Schema; the loader reads it as text.
pub struct TextOrNumber;

impl JsonSchema for TextOrNumber {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "TextOrNumber".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "anyOf": [{"type": "string"}, {"type": "number"}],
            "description": "a value with its unit ('766000 ft'), a percentage ('0.5 %'), or a plain number for a dimensionless quantity"
        })
    }
}

/// Either a path to another YAML file holding a `T`, or a `T` written inline.
#[derive(Debug)]
pub enum IncludeOr<T> {
    File(String),
    Inline(T),
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for IncludeOr<T> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct IncludeVisitor<T>(PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for IncludeVisitor<T> {
            type Value = IncludeOr<T>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a path to a YAML file, or the definition written inline as a map")
            }
            fn visit_str<E: de::Error>(self, path: &str) -> Result<Self::Value, E> {
                Ok(IncludeOr::File(path.to_string()))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
                T::deserialize(de::value::MapAccessDeserializer::new(map)).map(IncludeOr::Inline)
            }
        }
        deserializer.deserialize_any(IncludeVisitor(PhantomData))
    }
}

impl<T: JsonSchema> JsonSchema for IncludeOr<T> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        format!("IncludeOr_{}", T::schema_name()).into()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let inline = generator.subschema_for::<T>();
        schemars::json_schema!({
            "anyOf": [
                {"type": "string", "description": "path to a YAML file, relative to the file that names it"},
                inline
            ]
        })
    }
}

/// A vehicle: Table I of the thesis for one configuration.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VehicleFile {
    /// The vehicle's name in reports.
    pub name: String,
    /// Where the numbers come from.
    pub source: Option<String>,
    /// Body of revolution: length, diameter, nose (Table I).
    pub body: BodyFile,
    /// Wing planform; absent for a wingless vehicle (configuration D).
    #[schemars(with = "Option<SurfaceFile>")]
    pub wing: Option<Spanned<SurfaceFile>>,
    /// Tail planform: Table I's area is the total of the four fins.
    #[schemars(with = "Option<SurfaceFile>")]
    pub tail: Option<Spanned<SurfaceFile>>,
    /// Weights of Table I: payload, structure, propellant.
    pub mass: MassFile,
    /// Centre of gravity, measured forward from the base.
    pub center_of_gravity: Option<Quantity<Length>>,
    /// Reference area and coefficient model (tables or the Section IV-V build-up).
    pub aerodynamics: AeroFile,
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BodyFile {
    /// Overall body length.
    pub length: Quantity<Length>,
    /// Body diameter (the reference length: the thesis's coefficients are on d^2).
    #[schemars(with = "Quantity<Length>")]
    pub diameter: Spanned<Quantity<Length>>,
    /// Length of the conical nose; give this or `nose_half_angle`.
    pub nose_length: Option<Quantity<Length>>,
    /// Half-angle of the conical nose; give this or `nose_length`.
    pub nose_half_angle: Option<Quantity<Angle>>,
}

/// A trapezoidal wing or tail planform (Table I).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SurfaceFile {
    /// Planform area (for a tail: the total of all fins).
    pub area: Quantity<Area>,
    /// Span (for a tail: of one fin, root to tip).
    pub span: Quantity<Length>,
    /// Chord at the root.
    pub root_chord: Quantity<Length>,
    /// Sweep of the leading edge.
    pub leading_edge_sweep: Quantity<Angle>,
    /// Thickness / chord, a plain ratio (0.06 for 6 percent).
    pub thickness_ratio: f64,
    /// Largest wing incidence allowed (Section II assumption 4).
    pub alpha_max: Option<Quantity<Angle>>,
    /// Number of identical panels the area is shared by; default 2 (wing), 4 (tail).
    pub panels: Option<u32>,
    /// Roll angle of the first panel from the wing plane; default 0 deg (wing), 45 deg
    /// (tail: "tails rotated 45 deg from plane of wing", Figs 11-13).
    pub roll: Option<Quantity<Angle>>,
}

/// Weights of Table I. The gross mass is their sum.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MassFile {
    /// Payload mass; default 0.
    #[schemars(with = "Option<Quantity<Mass>>")]
    pub payload: Option<Spanned<Quantity<Mass>>>,
    /// Structure (empty) mass.
    #[schemars(with = "Quantity<Mass>")]
    pub structure: Spanned<Quantity<Mass>>,
    /// Propellant mass at launch that the thrust program burns.
    #[schemars(with = "Quantity<Mass>")]
    pub propellant: Spanned<Quantity<Mass>>,
    /// Propellant carried but never burnt (trapped in tanks and lines); default 0. It is part
    /// of the launch mass and of the mass after burnout.
    #[schemars(with = "Option<Quantity<Mass>>")]
    pub residual_propellant: Option<Spanned<Quantity<Mass>>>,
}

/// The vehicle's aerodynamics: declared tables on a stated reference area, or the thesis's
/// build-up from the geometry (on d^2).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AeroFile {
    /// Reference area of C_D and C_L (the thesis uses d^2, Section VII). Required with
    /// tables; with `build_up` it is d^2 and may be omitted.
    #[schemars(with = "Option<Quantity<Area>>")]
    pub reference_area: Option<Spanned<Quantity<Area>>>,
    /// Compute C_D and C_L by the thesis's Section IV-V build-up from the geometry.
    #[schemars(with = "Option<BuildUpFile>")]
    pub build_up: Option<Spanned<BuildUpFile>>,
    /// Drag coefficient: a plain number (a constant, `drag: 0.15`) or a table; absent means
    /// no drag.
    #[schemars(with = "Option<DragFile>")]
    pub drag: Option<Spanned<DragFile>>,
    /// Lift coefficient table (Mach x wing incidence); absent means no lift.
    pub lift: Option<TableFile>,
}

/// Choices for the build-up; every field has the thesis's (or the best documented) default.
#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BuildUpFile {
    /// Skin-friction model; default `thesis` (the thesis's C_f = 0.002).
    #[serde(default)]
    pub skin_friction: FrictionChoice,
    /// Base-pressure correlation; default Love (NACA TN 3819).
    #[serde(default)]
    pub base_pressure: BaseChoice,
    /// Nose wave-drag model; default the exact conical flow (Taylor-Maccoll).
    #[serde(default)]
    pub nose_wave: NoseChoice,
    /// Induced-drag coefficient; default linear theory.
    #[serde(default)]
    pub induced_drag: InducedChoice,
    /// How a run evaluates the build-up: `exact` (default; every component model at every
    /// step) or `tabulated` (a C1 table in Mach built once per vehicle, the incidence exact;
    /// faster, within the error stated in docs/models.md).
    #[serde(default)]
    pub evaluation: EvaluationChoice,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum EvaluationChoice {
    /// Every component model at every call.
    #[default]
    Exact,
    /// A table in Mach number built once per vehicle (C1 cubic Hermite).
    Tabulated,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq)]
#[serde(rename_all = "snake_case")]
pub enum FrictionChoice {
    /// C_f = 0.002 (Section IV).
    #[default]
    Thesis,
    /// Turbulent flat plate, Van Driest II, at the flight's Mach and Reynolds numbers.
    #[serde(rename = "van_driest_ii")]
    VanDriestII,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum BaseChoice {
    /// Love, NACA TN 3819 (1957).
    #[default]
    Love1957,
    /// McCoy, BRL MC DRAG (1981).
    Mccoy1981,
    /// Fleeman (2001).
    Fleeman2001,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum NoseChoice {
    /// Exact conical flow (Taylor-Maccoll).
    #[default]
    TaylorMaccoll,
    /// Linear slender-cone theory.
    SlenderCone,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum InducedChoice {
    /// 4 alpha^2 / sqrt(M^2-1), i.e. 0.00122 alpha^2 per deg^2 (Section IV's formula).
    #[default]
    LinearTheory,
    /// The thesis's printed 0.0122 alpha^2 per deg^2 (ten times larger: an erratum).
    ThesisPrinted,
}

/// A drag coefficient: a constant written as a plain number (`drag: 0.15`, at every Mach
/// number and incidence), or a table.
#[derive(Debug)]
pub enum DragFile {
    Constant(f64),
    Table(Box<TableFile>),
}

impl<'de> Deserialize<'de> for DragFile {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct DragVisitor;
        impl<'de> Visitor<'de> for DragVisitor {
            type Value = DragFile;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(
                    "a constant drag coefficient (a plain number, e.g. 0.15) or a table (a map \
                     with `mach` and `values`, or `mach`, `alpha` and `grid`)",
                )
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                Ok(DragFile::Constant(v))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                Ok(DragFile::Constant(v as f64))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                Ok(DragFile::Constant(v as f64))
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
                TableFile::deserialize(de::value::MapAccessDeserializer::new(map))
                    .map(|t| DragFile::Table(Box::new(t)))
            }
        }
        deserializer.deserialize_any(DragVisitor)
    }
}

impl JsonSchema for DragFile {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "DragFile".into()
    }
    fn json_schema(generator: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let table = generator.subschema_for::<TableFile>();
        schemars::json_schema!({
            "anyOf": [
                {"type": "number", "description": "a constant drag coefficient, at every Mach number and incidence"},
                table
            ]
        })
    }
}

/// A coefficient tabulated against Mach number (`values`), or against Mach number and wing
/// incidence (`alpha` with a `grid` of one row per Mach number).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TableFile {
    /// Where the numbers come from.
    pub source: Option<String>,
    /// Mach numbers, strictly increasing.
    #[schemars(with = "Vec<f64>")]
    pub mach: Spanned<Vec<f64>>,
    /// Wing incidences of the grid's columns, strictly increasing (2-D tables only).
    pub alpha: Option<Vec<Quantity<Angle>>>,
    /// The coefficient at each Mach number (1-D tables).
    #[schemars(with = "Option<Vec<f64>>")]
    pub values: Option<Spanned<Vec<f64>>>,
    /// One row per Mach number, one value per incidence (2-D tables).
    #[schemars(with = "Option<Vec<Vec<f64>>>")]
    pub grid: Option<Spanned<Vec<Vec<f64>>>>,
}

/// A thrust program: segments burnt one after the other (Table II, Section VI).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PropulsionFile {
    /// The program's name in reports.
    pub name: Option<String>,
    /// Where the numbers come from.
    pub source: Option<String>,
    /// The segments, burnt in order.
    #[schemars(with = "Vec<SegmentFile>")]
    pub segments: Spanned<Vec<SegmentFile>>,
}

/// One segment: a burn rate, how much it burns, and its thrust law.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SegmentFile {
    /// Unique segment name (events `<name>.burnout`).
    #[schemars(with = "String")]
    pub name: Spanned<String>,
    /// Propellant mass flow (`262.5 lb/s`).
    #[schemars(with = "Quantity<MassFlowRate>")]
    pub burn_rate: Spanned<Quantity<MassFlowRate>>,
    /// Burn time of this segment. Give this or `propellant`; the last segment may give
    /// neither and burns what is left.
    #[schemars(with = "Option<Quantity<Time>>")]
    pub duration: Option<Spanned<Quantity<Time>>>,
    /// Propellant burnt in this segment.
    #[schemars(with = "Option<Quantity<Mass>>")]
    pub propellant: Option<Spanned<Quantity<Mass>>>,
    /// How thrust depends on ambient pressure (Table II's F = F_v + (P_e - P_0) f_e, or a constant, or a specific impulse).
    pub thrust: ThrustLawFile,
}

/// How thrust depends on the flight condition.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ThrustLawFile {
    /// F = F_v + (P_e - P_0) f_e (thesis Section VI). Give the velocity thrust F_v, or the
    /// sea-level thrust F_sl, from which F_v = F_sl - (P_e - 101325 Pa) f_e.
    Nozzle {
        velocity_thrust: Option<Quantity<Force>>,
        sea_level_thrust: Option<Quantity<Force>>,
        exit_pressure: Quantity<Pressure>,
        exit_area: Quantity<Area>,
    },
    /// F constant.
    Constant(Quantity<Force>),
    /// F = burn rate x effective exhaust velocity (thesis Section II).
    ExhaustVelocity(Quantity<Velocity>),
    /// F = burn rate x g0 x Isp (Isp in seconds; g0 = 9.80665 m/s^2).
    SpecificImpulse(Quantity<Time>),
}

#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EarthFile {
    /// `flat` (default, the thesis's) or `round`.
    #[serde(default)]
    pub shape: EarthShapeChoice,
    /// `constant` (default, the thesis's) or `inverse_square`.
    #[serde(default)]
    pub gravity: GravityChoice,
    /// Earth radius; default 6,371,008.8 m (IUGG mean radius).
    pub radius: Option<Quantity<Length>>,
    /// Surface gravity; default 9.80665 m/s^2 (standard gravity).
    pub g0: Option<Quantity<Acceleration>>,
    /// Gravitational parameter for the inverse-square law; default g0 R^2.
    pub gm: Option<Quantity<GravitationalParameter>>,
}

#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SolverFile {
    /// `dop853` (default) or `dopri5`.
    #[serde(default)]
    pub method: SolverMethod,
    /// `interpolant` (default): events located on DOP853's continuous extension;
    /// `exact_step`: on exact trial steps.
    #[serde(default)]
    pub location: SolverLocation,
    /// Relative tolerance; default 1e-10.
    pub rtol: Option<f64>,
    /// Absolute tolerance on the scaled state (km, km/s, rad, fraction of launch mass);
    /// default 1e-10.
    pub atol: Option<f64>,
    /// Largest step; default 5 s.
    pub max_step: Option<Quantity<Time>>,
    /// Step limit per integration call; default 100000.
    pub max_steps: Option<u32>,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SolverMethod {
    /// Dormand-Prince 8(5,3).
    #[default]
    Dop853,
    /// Dormand-Prince 5(4).
    Dopri5,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SolverLocation {
    /// On DOP853's 7th-order continuous extension of the step.
    #[default]
    Interpolant,
    /// On exact Runge-Kutta trial steps from the step's start.
    ExactStep,
}

#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InitialFile {
    /// Altitude at launch; default 0.
    pub altitude: Option<Quantity<Length>>,
    /// Horizontal range at launch; default 0.
    pub range: Option<Quantity<Length>>,
    /// Speed at launch; default 0 (on the pad).
    pub velocity: Option<Quantity<Velocity>>,
    /// Flight-path angle at launch; default 90 deg.
    pub flight_path_angle: Option<Quantity<Angle>>,
}

/// One flight phase.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PhaseFile {
    /// Unique phase name, no `.` (events `<phase>.<event>`).
    #[schemars(with = "String")]
    pub name: Spanned<String>,
    /// How the vehicle is steered in this phase.
    #[schemars(with = "GuidanceFile")]
    pub guidance: Spanned<GuidanceFile>,
    /// Flight-path angle set at the phase's start: an instantaneous turn that keeps the speed
    /// (thesis Section II, assumption 1: no energy loss in the turn).
    #[schemars(with = "Option<Quantity<Angle>>")]
    pub turn_to: Option<Spanned<Quantity<Angle>>>,
    /// A finite turn by wing lift at the phase's start, instead of `turn_to`'s instantaneous
    /// one: what assumption 1 costs.
    #[schemars(with = "Option<PitchOverFile>")]
    pub pitch_over: Option<Spanned<PitchOverFile>>,
    /// Staging at the phase's start: drop mass, and/or switch to another vehicle and thrust
    /// program (a later stage, or a delayed ignition after a coast).
    #[schemars(with = "Option<StageFile>")]
    pub stage: Option<Spanned<StageFile>>,
    /// The phase ends at the first of these.
    #[schemars(with = "Vec<UntilFile>")]
    pub until: Spanned<Vec<UntilFile>>,
    /// Guard on the phase's duration; default 20000 s. Reaching it is an error unless
    /// `time_limit` is listed in `until`.
    #[schemars(with = "Option<Quantity<Time>>")]
    pub time_limit: Option<Spanned<Quantity<Time>>>,
}

/// A staging event at a phase's start.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StageFile {
    /// The vehicle flown from here on (path or inline): its aerodynamics, geometry and wing
    /// limits replace the previous ones, and its gross mass becomes the mass; what the stack
    /// had beyond it is dropped. The stack must weigh more than it.
    #[schemars(with = "Option<IncludeOr<VehicleFile>>")]
    pub vehicle: Option<Spanned<IncludeOr<VehicleFile>>>,
    /// The thrust program from here on (path or inline), its time counted from this phase's
    /// start; an open-ended last segment burns the new vehicle's propellant.
    #[schemars(with = "Option<IncludeOr<PropulsionFile>>")]
    pub propulsion: Option<Spanned<IncludeOr<PropulsionFile>>>,
    /// Mass dropped without changing vehicle (a spent casing); not with `vehicle`.
    #[schemars(with = "Option<Quantity<Mass>>")]
    pub jettison: Option<Spanned<Quantity<Mass>>>,
}

/// How the vehicle is steered in a phase.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum GuidanceFile {
    /// theta held at +/-90 deg exactly: one-dimensional flight along the vertical.
    Vertical,
    /// Zero lift: the wing at zero incidence (a gravity turn).
    Ballistic,
    /// The wing held at a fixed incidence, lift from the vehicle's lift table.
    ConstantIncidence(Quantity<Angle>),
    /// Hold this flight-path angle: the wing incidence is solved each instant so that
    /// dtheta/dt = 0; beyond the wing's alpha_max the wing is held there and theta follows
    /// the equations of motion (events `lift_limited`, `lift_recovered`).
    ConstantFlightPathAngle(Quantity<Angle>),
    /// Glide with the wing at the incidence of maximum L/D for the current Mach number,
    /// limited by alpha_max and, if given, by a load factor.
    MaxLiftDrag(MaxLiftDragFile),
    /// Wing incidence read from a table against the time in the phase (`elapsed`) or the Mach
    /// number (`mach`), linear between points and held beyond the ends; thrust along the path.
    IncidenceSchedule(IncidenceScheduleFile),
    /// Attitude (thrust direction above the local horizontal) read from a table against the
    /// time in the phase: the thrust leaves the flight path, the angle of attack is
    /// attitude - theta, and lift and drag are the vehicle's at that angle.
    PitchProgram(PitchProgramFile),
    /// Walther's equilibrium glide (the thesis's Ref. 5): zero lift until the path has
    /// steepened to `angle`, then that glide angle held by the wing (lift = weight component),
    /// at alpha_max where the air is too thin (events `glide_entered`, `lift_limited`,
    /// `lift_recovered`).
    EquilibriumGlide(EquilibriumGlideFile),
}

/// Options of the equilibrium glide.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EquilibriumGlideFile {
    /// The glide angle, below the horizontal (negative, e.g. `-30 deg`); at maximum L/D it is
    /// -atan(1 / (L/D)max) (`inspect max-ld` gives (L/D)max).
    pub angle: Quantity<Angle>,
}

/// A wing-incidence schedule: `incidence` at each `elapsed` time or at each `mach` number
/// (exactly one of the two).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct IncidenceScheduleFile {
    /// Times since the phase began, strictly increasing.
    pub elapsed: Option<Vec<Quantity<Time>>>,
    /// Mach numbers, strictly increasing.
    pub mach: Option<Vec<f64>>,
    /// The wing incidence at each point, within +/- the wing's alpha_max.
    pub incidence: Vec<Quantity<Angle>>,
}

/// A pitch program: the `attitude` at each `elapsed` time since the phase began.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PitchProgramFile {
    /// Times since the phase began, strictly increasing.
    pub elapsed: Vec<Quantity<Time>>,
    /// The thrust direction above the local horizontal at each time (90 deg: straight up).
    pub attitude: Vec<Quantity<Angle>>,
}

/// A finite pitch-over at a phase's start: the path turned by wing lift to `to`, at a
/// given `rate` or `load_factor` (exactly one), then the phase's guidance takes over.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PitchOverFile {
    /// The flight-path angle at which the turn ends.
    pub to: Quantity<Angle>,
    /// The turn rate |dtheta/dt|, e.g. `2 deg/s`.
    pub rate: Option<Quantity<AngularRate>>,
    /// The lift over the surface weight during the turn, L / (m g0), e.g. `2`.
    pub load_factor: Option<f64>,
}

/// Options of the maximum-L/D glide.
#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MaxLiftDragFile {
    /// Largest lift over weight at sea-level gravity, L / (m g0), e.g. `4`. Where max L/D
    /// would pull more, the incidence is reduced to this load (events `load_limited`,
    /// `load_recovered`). Absent: no limit.
    pub max_load_factor: Option<f64>,
}

/// A condition that ends a phase.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum UntilFile {
    /// The vehicle's propellant is exhausted.
    Burnout,
    /// The current thrust segment's propellant is exhausted.
    SegmentBurnout,
    /// Vertical velocity crosses zero going down.
    Apogee,
    /// Altitude crosses zero going down.
    Impact,
    /// The phase's time guard, declared as a normal end.
    TimeLimit,
    /// Time since the phase began.
    Elapsed(Quantity<Time>),
    /// Time since launch.
    Time(Quantity<Time>),
    Altitude(CrossingFile<Quantity<Length>>),
    Mach(CrossingFile<f64>),
    Velocity(CrossingFile<Quantity<Velocity>>),
}

#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CrossingFile<Q> {
    /// The threshold.
    pub crosses: Q,
    /// `either` (default), `rising` or `falling`.
    #[serde(default)]
    pub direction: Direction,
}

#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    #[default]
    Either,
    Rising,
    Falling,
}

/// An expectation: a quantity of the run, a reference value and its source.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CheckFile {
    /// A name for the check, unique in the file.
    #[schemars(with = "String")]
    pub id: Spanned<String>,
    /// The quantity checked (`range`, `velocity`, `mach`, `altitude`, ...).
    pub quantity: QuantityName,
    /// An event name (`apogee`, `burnout`, `boost.end`, ...) or `max`, `min`, `end`.
    #[schemars(with = "String")]
    pub at: Spanned<String>,
    /// Reference value with its unit ("766000 ft"); a ratio for `relative_to` checks.
    #[schemars(with = "TextOrNumber")]
    pub reference: Spanned<String>,
    /// "0.5 %" (relative to the reference) or an absolute value in the quantity's unit.
    #[schemars(with = "TextOrNumber")]
    pub tolerance: Spanned<String>,
    /// Thesis section, table or figure the reference comes from.
    pub source: String,
    /// Set when the thesis is known to be wrong here: the reason.
    pub erratum: Option<String>,
    /// What is known about a disagreement that is not a thesis error (printed with the verdict).
    pub note: Option<String>,
    /// Compare with the same quantity of another scenario: computed = this / other - 1.
    #[schemars(with = "Option<String>")]
    pub relative_to: Option<Spanned<String>>,
}

/// Which atmosphere model (`us1976`, `naca1925`, `vacuum`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AtmosphereChoice {
    /// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562).
    #[default]
    #[serde(rename = "us1976")]
    Us1976,
    /// NACA standard atmosphere, NACA Report No. 218 (1925); not physical above about 30 km.
    #[serde(rename = "naca1925")]
    Naca1925,
    /// No atmosphere: zero pressure and density at every altitude.
    Vacuum,
}

impl AtmosphereChoice {
    pub fn model(self) -> AtmosphereModel {
        match self {
            AtmosphereChoice::Us1976 => AtmosphereModel::UsStandard1976,
            AtmosphereChoice::Naca1925 => AtmosphereModel::Naca1925,
            AtmosphereChoice::Vacuum => AtmosphereModel::Vacuum,
        }
    }
}

/// The shape of the ground the range is measured on.
#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum EarthShapeChoice {
    /// Flat Earth (the thesis's Section VII integrations).
    #[default]
    Flat,
    /// Spherical Earth: range along the surface, V cos(theta)/(R+y) in theta'.
    Round,
}

impl EarthShapeChoice {
    pub fn model(self) -> EarthShape {
        match self {
            EarthShapeChoice::Flat => EarthShape::Flat,
            EarthShapeChoice::Round => EarthShape::Round,
        }
    }
}

/// The gravity law.
#[derive(Debug, Default, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum GravityChoice {
    /// g = g0 everywhere (the thesis's integrations).
    #[default]
    Constant,
    /// g = GM / (R + y)^2, g0 (R/(R+y))^2 with the default GM (thesis Section VII).
    InverseSquare,
}

impl GravityChoice {
    pub fn model(self) -> GravityModel {
        match self {
            GravityChoice::Constant => GravityModel::Constant,
            GravityChoice::InverseSquare => GravityModel::InverseSquare,
        }
    }
}

/// Quantities a check can read off a run.
#[derive(Debug, Clone, Copy, Deserialize, JsonSchema, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum QuantityName {
    Time,
    Altitude,
    Range,
    Velocity,
    VerticalVelocity,
    FlightPathAngle,
    Mass,
    Mach,
    DynamicPressure,
    Thrust,
    Drag,
    Lift,
    TotalImpulse,
}

impl QuantityName {
    pub fn dimension(self) -> Dimension {
        use QuantityName::*;
        match self {
            Time => units::Time::DIMENSION,
            Altitude | Range => units::Length::DIMENSION,
            Velocity | VerticalVelocity => units::Velocity::DIMENSION,
            FlightPathAngle => units::Angle::DIMENSION,
            Mass => units::Mass::DIMENSION,
            Mach => units::Ratio::DIMENSION,
            DynamicPressure => units::Pressure::DIMENSION,
            Thrust | Drag | Lift => units::Force::DIMENSION,
            TotalImpulse => units::Impulse::DIMENSION,
        }
    }

    pub fn name(self) -> &'static str {
        use QuantityName::*;
        match self {
            Time => "time",
            Altitude => "altitude",
            Range => "range",
            Velocity => "velocity",
            VerticalVelocity => "vertical_velocity",
            FlightPathAngle => "flight_path_angle",
            Mass => "mass",
            Mach => "mach",
            DynamicPressure => "dynamic_pressure",
            Thrust => "thrust",
            Drag => "drag",
            Lift => "lift",
            TotalImpulse => "total_impulse",
        }
    }
}

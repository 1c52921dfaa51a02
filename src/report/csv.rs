//! `trajectory.csv`: one row per accepted step and per event, or with `output.interval` one
//! row per interval and per event; SI columns.

use crate::scenario::Scenario;
use crate::sim::{Sample, Trajectory};

/// Column names, units in the name.
pub const COLUMNS: [&str; 13] = [
    "t_s",
    "x_m",
    "altitude_m",
    "velocity_m_s",
    "flight_path_angle_deg",
    "mass_kg",
    "mach",
    "dynamic_pressure_pa",
    "thrust_n",
    "drag_n",
    "lift_n",
    "wing_incidence_deg",
    "phase",
];

/// The numeric columns of a sample, in [`COLUMNS`] order (without `phase`).
pub fn values(s: &Sample) -> [f64; 12] {
    [
        s.time_s,
        s.state.range_m,
        s.state.altitude_m,
        s.state.velocity_m_s,
        s.state.flight_path_angle_rad.to_degrees(),
        s.state.mass_kg,
        s.forces.mach,
        s.forces.dynamic_pressure_pa,
        s.forces.thrust_n,
        s.forces.drag_n,
        s.forces.lift_n,
        s.forces.wing_incidence_rad.to_degrees(),
    ]
}

/// The samples written: every step and event, or with `output.interval` the interval's rows
/// and every event's, in time order (a grid row at an event's instant is the event's row).
fn rows<'a>(sc: &Scenario, traj: &'a Trajectory) -> Vec<&'a Sample> {
    if sc.output_interval_s.is_none() {
        return traj.samples.iter().collect();
    }
    let events: Vec<&Sample> = traj.events.iter().map(|e| &e.sample).collect();
    let at_event = |s: &Sample| {
        events
            .iter()
            .any(|e| e.time_s == s.time_s && e.phase == s.phase)
    };
    let mut rows: Vec<&Sample> = traj.dense.iter().filter(|s| !at_event(s)).collect();
    rows.extend(events.iter().copied());
    // Stable: events at one instant keep the order they happened in.
    rows.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
    rows
}

/// A CSV writer into memory, rows ended by `\n` on every platform.
fn writer() -> csv::Writer<Vec<u8>> {
    csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new())
}

/// The CSV text. Numbers are written in Rust's shortest round-trip form, so the file is
/// exact and identical on every platform; an undefined value (Mach in vacuum) is empty. Text
/// (the phase name) is quoted where CSV needs it, so no name can add a field or a row.
pub fn trajectory_csv(sc: &Scenario, traj: &Trajectory) -> String {
    let mut out = writer();
    let mut row: Vec<String> = Vec::with_capacity(COLUMNS.len());
    let mut result = out.write_record(COLUMNS);
    for s in rows(sc, traj) {
        row.clear();
        row.extend(values(s).iter().map(|v| {
            if v.is_finite() {
                v.to_string()
            } else {
                String::new()
            }
        }));
        row.push(
            sc.phases
                .get(s.phase)
                .map_or_else(String::new, |p| p.name.clone()),
        );
        result = result.and_then(|()| out.write_record(&row));
    }
    // Writing into memory cannot fail; an error would only come from the writer itself.
    let bytes = result
        .map_err(|e| e.to_string())
        .and_then(|()| out.into_inner().map_err(|e| e.to_string()))
        .unwrap_or_else(|e| format!("error: {e}\n").into_bytes());
    String::from_utf8_lossy(&bytes).into_owned()
}

#[cfg(test)]
mod tests {
    #[test]
    fn text_is_quoted_so_rows_keep_their_fields() {
        let mut out = super::writer();
        let record = ["1", "", "coast,1\n2,\"x\""];
        assert!(out.write_record(record).is_ok());
        let bytes = out.into_inner().unwrap_or_default();
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(bytes.as_slice());
        let rows: Vec<csv::StringRecord> = reader.records().flatten().collect();
        assert_eq!(rows.len(), 1);
        assert_eq!(rows[0].iter().collect::<Vec<_>>(), record);
    }
}

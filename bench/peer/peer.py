#!/usr/bin/env python3
"""wingrange against the peer an engineer would write instead: scipy solve_ivp(DOP853).

Run by hand (not by CI), from the repository root, after `cargo build --release`:

    python3 bench/peer/peer.py [--repeats 21] [--copies 200] [--e2e-repeats 3] [--jobs 1,2]
                               [--tmpfs | --scratch DIR] [--no-end-to-end]

It makes its own virtual environment with pinned numpy and scipy (in bench/peer/.venv) and
re-runs itself there. Both sides integrate one right-hand side: wingrange's scaled state
[x/km, y/km, V/(km/s), theta, m/m0, I/(m0 km/s)] at wingrange's rtol and atol, so both error
norms are the same. Per case it prints both results, their relative difference (must be
<= 1e-7), both RHS counts, both times per trajectory (median of repeats, this run) and the
ratio. wingrange's compute time is the median of repeated simulations in one process
(examples/trajectory_time.rs); its end-to-end time is the wall time of `wingrange run` on a
folder of `--copies` copies of the scenario, per copy (process start, loading, integration,
reports and the final flush to disk), with plots (`--plots both`, the default) and without
(`--plots none`), at each `--jobs`: the median of `--e2e-repeats` runs. The copies and their
reports go under target/ (on disk) unless `--tmpfs` (/dev/shm) or `--scratch DIR` says
otherwise.

The cases: a dropped sphere (bench/peer/dropped-sphere.yaml); vertical D, Case III, with
the build-up's drag as a table (`wingrange inspect table`, written to bench/peer/generated/);
and Fig. 24 from tables, a tabulated analogue of the thesis's horizontal trajectory
(scenarios/thesis/horizontal-a-case-i.yaml), not that trajectory itself: configuration A's
mass and alpha_max, its build-up as the lift and drag tables `inspect table` prints
(Mach 0..10 by 0.02, incidence 0..16 deg by 1), Case I, a 10 s vertical boost, the turn to
61.11 deg, the climb at constant flight-path angle to burnout, then, as wingrange refuses
max_lift_drag on tables, a glide on a Mach schedule of `inspect max-ld`'s incidences
(alpha_max where they reach it or where there is no induced drag) to impact. Its peer flies
wingrange's legs: constant_flight_path_angle's mode switches and the ends of phases are
terminal events; the schedule's Mach nodes, the atmosphere's breakpoints and the `looped`
notice, where wingrange also ends a leg, are terminal events with restarts. wingrange
also ends a leg at every node of the tables (in Mach, and in incidence while the guidance
varies it), flying one cell at a time; the peer steps across those nodes, as scipy's user
would, and its answer carries the error that costs (docs/performance.md, "Legs in one cell
of a table"). It prints the range at impact, the burnout velocity and, for scale, the range
the build-up run flies.
"""
import bisect
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
VENV = HERE / ".venv"
PINNED = ["numpy==2.2.6", "scipy==1.15.3"]
WINGRANGE = ROOT / "target" / "release" / "wingrange"


def ensure_venv():
    if Path(sys.prefix).resolve() == VENV.resolve():
        return
    py = VENV / "bin" / "python"
    if not py.exists():
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
        subprocess.run([str(py), "-m", "pip", "install", "-q", *PINNED], check=True)
    os.execv(str(py), [str(py), __file__, *sys.argv[1:]])


ensure_venv()

import math  # noqa: E402

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

KM = 1000.0

# ---- US 1976 below 86 km, from its defining constants (as wingrange codes it) ----------
R_STAR, M0, G0, R0, GAMMA = 8314.32, 28.9644, 9.80665, 6356766.0, 1.40
LAYER_H = [0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0, 84852.0]
LAPSE = [-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002, 0.0]


def _layer_pressure(pb, tb, lapse, dh):
    if lapse == 0.0:
        return pb * math.exp(-G0 * M0 * dh / (R_STAR * tb))
    return pb * (tb / (tb + lapse * dh)) ** (G0 * M0 / (R_STAR * lapse))


BASES = [(288.15, 101325.0)]
for _b in range(1, 8):
    _tb, _pb = BASES[-1]
    _dh = LAYER_H[_b] - LAYER_H[_b - 1]
    BASES.append((_tb + LAPSE[_b - 1] * _dh, _layer_pressure(_pb, _tb, LAPSE[_b - 1], _dh)))


def us1976_lower(z):
    """(pressure Pa, density kg/m^3, speed of sound m/s) at geometric altitude z < 80 km."""
    h = R0 * z / (R0 + z)
    b = max(i for i in range(8) if LAYER_H[i] <= h) if h >= 0.0 else 0
    tb, pb = BASES[b]
    dh = h - LAYER_H[b]
    tm = tb + LAPSE[b] * dh
    p = _layer_pressure(pb, tb, LAPSE[b], dh)
    return p, p * M0 / (R_STAR * tm), math.sqrt(GAMMA * R_STAR * tm / M0)


# ---- the cases ----------------------------------------------------------------------------
MEAN_RADIUS_M = 6371008.8
GM = 9.80665 * MEAN_RADIUS_M * MEAN_RADIUS_M


def sphere_case():
    m0, s_ref, cd = 14.5939029, 0.0729659, 0.1
    calls = [0]

    def rhs(t, y):
        calls[0] += 1
        alt, v = y[1] * KM, y[2] * KM
        _, rho, _ = us1976_lower(alt)
        drag = 0.5 * rho * v * v * cd * s_ref
        r = MEAN_RADIUS_M + alt
        g = GM / (r * r)
        dv = -drag * (1.0 if v >= 0.0 else -1.0) / m0 - g
        return [0.0, v / KM, dv / KM, 0.0, 0.0, 0.0]

    y0 = [0.0, 9144.0 / KM, 0.0, math.pi / 2, 1.0, 0.0]

    def fly():
        calls[0] = 0
        sol = solve_ivp(rhs, (0.0, 30.0), y0, method="DOP853", rtol=1e-10, atol=1e-10)
        return sol.y[1, -1] * KM, calls[0]

    return {
        "name": "dropped sphere, altitude at 30 s (m)",
        "scenario": HERE / "dropped-sphere.yaml",
        "fly": fly,
        "wingrange_value": lambda s: s["records"][0]["value"],
    }


LB, LBF, IN = 0.45359237, 4.4482216152605, 0.0254
PSI = LBF / (IN * IN)


def wingrange_output(*args):
    """The standard output of `wingrange <args>`, run from the repository root."""
    return subprocess.run([str(WINGRANGE), *args], cwd=ROOT, check=True, capture_output=True,
                          text=True).stdout


def upper_atmosphere(scratch):
    """wingrange's own US 1976 above 86 km, on a 50 m grid (`inspect atmosphere --format csv`)."""
    out = wingrange_output("inspect", "atmosphere", "--altitude", "86000:600000:50",
                           "--format", "csv")
    rows = np.array([[float(x) for x in l.split(",")] for l in out.splitlines()[1:]])
    z, p, rho, a = rows[:, 0], np.log(rows[:, 2]), np.log(rows[:, 3]), rows[:, 4]
    return lambda alt: (math.exp(np.interp(alt, z, p)), math.exp(np.interp(alt, z, rho)),
                        float(np.interp(alt, z, a)))


def us1976(scratch):
    """(pressure Pa, density kg/m^3, speed of sound m/s) at any altitude: the layers below
    86 km, wingrange's table above."""
    upper = upper_atmosphere(scratch)
    return lambda alt: us1976_lower(alt) if alt < 86000.0 else upper(alt)


# ---- `wingrange inspect table` output, and the scenarios declared from it -----------------
def _numbers(field):
    """The numbers of a YAML flow list `name: [a, b unit, ...]` or `- [a, b]` (units dropped)."""
    return [float(x.split()[0]) for x in field.split("[", 1)[1].rstrip("]").split(",")]


def parse_coefficients(text, key):
    """The `key` table ("drag" or "lift") of `wingrange inspect table` output: its Mach
    numbers, incidences (rad) and grid rows (one per Mach number, one value per incidence)."""
    lines = [l.strip() for l in text.splitlines()]
    i = lines.index(f"{key}:")
    field = lambda name: next(l for l in lines[i:] if l.startswith(name + ":"))  # noqa: E731
    mach = _numbers(field("mach"))
    alpha = [math.radians(a) for a in _numbers(field("alpha"))]
    g = lines.index("grid:", i)
    return mach, alpha, [_numbers(lines[g + 1 + k]) for k in range(len(mach))]


def reference_area(text):
    """The reference area of `wingrange inspect table` output, m^2."""
    return float(next(l for l in text.splitlines() if "reference_area:" in l).split(":")[1].split()[0])


def inspect_table(vehicle, mach, alpha):
    """`wingrange inspect table` of `vehicle` on the `mach` (start:end:step) and `alpha`
    (comma-separated, deg) grids."""
    return wingrange_output("inspect", "table", "--vehicle", vehicle, "--mach", mach,
                            "--alpha", alpha)


def vehicle_aerodynamics(table):
    """The `aerodynamics:` block of a table, indented to sit in a `vehicle:` mapping."""
    return "\n".join("  " + l for l in table.splitlines() if not l.startswith("#"))


def write_generated(name, text):
    """Write a scenario into bench/peer/generated/ and return its path."""
    gen = HERE / "generated"
    gen.mkdir(exist_ok=True)
    path = gen / name
    path.write_text(text)
    return path


def nozzle_engine(burn_rate, velocity_thrust, exit_pressure, exit_area):
    """A burning segment's (thrust N, burn rate kg/s) at ambient pressure p (Section VI's
    F = F_v + (P_e - P_0) A_e); `burn_rate` 0 is no engine."""
    if burn_rate == 0.0:
        return lambda p: (0.0, 0.0)
    return lambda p: (velocity_thrust + (exit_pressure - p) * exit_area, burn_rate)


def vertical_rhs(air, drag_coefficient, engine, m0, s_ref, calls):
    """wingrange's vertical right-hand side: theta held at 90 deg, V signed,
    dV/dt = (F - D sign V)/m - g0, drag_coefficient(M) at zero incidence."""
    def rhs(t, y):
        calls[0] += 1
        alt, v, m = y[1] * KM, y[2] * KM, y[4] * m0
        p, rho, a = air(alt)
        f, mdot = engine(p)
        drag = 0.5 * rho * v * v * drag_coefficient(abs(v) / a) * s_ref
        dv = (f - drag * (1.0 if v >= 0.0 else -1.0)) / m - G0
        return [0.0, v / KM, dv / KM, 0.0, -mdot / m0, f / (m0 * KM)]
    return rhs


def vertical_d_iii_case(scratch):
    table = inspect_table("scenarios/vehicles/config-d.yaml", "0:10:0.02", "0")
    scenario = write_generated("vertical-d-case-iii-tables.yaml",
        "# Written by bench/peer/peer.py: vertical D, Case III to apogee, the build-up as tables.\n"
        "name: peer-vertical-d-case-iii-tables\n"
        "vehicle:\n  name: D from tables\n  body: { length: 35 ft, diameter: 2.5 ft }\n"
        "  mass: { payload: 500 lb, structure: 3800 lb, propellant: 10500 lb }\n"
        f"{vehicle_aerodynamics(table)}\n"
        f"propulsion: {ROOT / 'scenarios/propulsion/case-iii.yaml'}\n"
        "atmosphere: us1976\nearth: { shape: flat, gravity: constant }\n"
        "phases:\n  - { name: powered, guidance: vertical, until: [ burnout ] }\n"
        "  - { name: coast, guidance: vertical, until: [ apogee ] }\n"
        "record:\n  - { quantity: altitude, at: apogee, unit: m }\n")
    mach, _, rows = parse_coefficients(table, "drag")
    mach, cd, s_ref = np.array(mach), np.array([r[0] for r in rows]), reference_area(table)
    air = us1976(scratch)
    m0 = (500 + 3800 + 10500) * LB
    ae = 700 * IN * IN
    segments = [  # (end time s, burn rate kg/s, velocity thrust N, exit pressure Pa)
        (10.0, 262.5 * LB, 58000 * LBF, 6.3 * PSI),
        (10.0 + (10500 - 2625) / 100.0, 100.0 * LB, 26800 * LBF, 1.7 * PSI),
        (None, 0.0, 0.0, 0.0),
    ]
    calls = [0]

    def make_rhs(seg):
        _, mdot, fv, pe = seg
        return vertical_rhs(air, lambda m: float(np.interp(m, mach, cd)),
                            nozzle_engine(mdot, fv, pe, ae), m0, s_ref, calls)

    def apogee(t, y):
        return y[2]
    apogee.terminal, apogee.direction = True, -1

    def fly():
        calls[0] = 0
        y, t = [0.0, 0.0, 0.0, math.pi / 2, 1.0, 0.0], 0.0
        for seg in segments:
            end = seg[0] if seg[0] is not None else 2000.0
            sol = solve_ivp(make_rhs(seg), (t, end), y, method="DOP853", rtol=1e-10, atol=1e-10,
                            events=None if seg[0] is not None else apogee)
            y, t = sol.y[:, -1], sol.t[-1]
            if seg[0] is None:
                return sol.y_events[0][0][1] * KM, calls[0]

    return {
        "name": "vertical D, Case III, altitude at apogee (m)",
        "scenario": scenario,
        "fly": fly,
        "wingrange_value": lambda s: s["records"][0]["value"],
    }


def bracket(grid, x):
    """wingrange's numeric::bracket: the interval i of `grid` holding x and the weight of its
    right end, the ends held ((0, 0) at or below the first point, (n - 2, 1) at or above the last)."""
    if len(grid) < 2 or x <= grid[0] or x != x:
        return 0, 0.0
    if x >= grid[-1]:
        return len(grid) - 2, 1.0
    i = bisect.bisect_right(grid, x) - 1
    return i, (x - grid[i]) / (grid[i + 1] - grid[i])


def interpolate(grid, values, x):
    """wingrange's numeric::interpolate: piecewise linear, the end values held."""
    i, w = bracket(grid, x)
    return values[i] * (1.0 - w) + values[min(i + 1, len(values) - 1)] * w


class Table:
    """A C(M, alpha) table as src/aero/table.rs evaluates it: bilinear, the ends held."""

    def __init__(self, mach, alpha, rows):
        self.mach, self.alpha, self.rows = mach, alpha, rows

    def value(self, mach, alpha):
        i, wm = bracket(self.mach, mach)
        j, wa = bracket(self.alpha, alpha)
        i1, j1 = min(i + 1, len(self.mach) - 1), min(j + 1, len(self.alpha) - 1)
        lo, hi = self.rows[i], self.rows[i1]
        return (lo[j] * (1.0 - wa) + lo[j1] * wa) * (1.0 - wm) + (hi[j] * (1.0 - wa) + hi[j1] * wa) * wm

    def incidence_for(self, mach, c):
        """The incidence at which this (lift) table gives c >= C(M, first incidence): the
        root wingrange's incidence_for_lift finds in [0, 90 deg] (its Illinois search ends on
        the exact root of the linear piece); 90 deg (UNREACHABLE_INCIDENCE_RAD) when no
        incidence gives c (the table is held beyond its last incidence)."""
        i, wm = bracket(self.mach, mach)
        lo, hi = self.rows[i], self.rows[min(i + 1, len(self.mach) - 1)]
        prev = lo[0] * (1.0 - wm) + hi[0] * wm
        for j in range(1, len(self.alpha)):
            here = lo[j] * (1.0 - wm) + hi[j] * wm
            if here >= c:
                a0 = self.alpha[j - 1]
                return a0 + (c - prev) / (here - prev) * (self.alpha[j] - a0)
            prev = here
        return UNREACHABLE


UNREACHABLE = math.pi / 2
FIG24_THETA_DEG, FIG24_BOOST_S, FIG24_ALPHA_MAX_DEG = 61.11, 10.0, 14.0
FIG24_TABLE_MACH, FIG24_TABLE_ALPHA = "0:10:0.02", ",".join(str(a) for a in range(17))


def max_lift_drag_schedule(vehicle, alpha_max_deg):
    """The glide's incidence schedule (Mach, deg): `inspect max-ld` on a 0.05 grid, where no
    incidence is printed (no induced drag) alpha_max, as max_lift_drag.rs's law takes the
    smaller of the two; the runs of alpha_max at either end trimmed to one node (held beyond)."""
    out = wingrange_output("inspect", "max-ld", "--vehicle", vehicle, "--mach", "0:10:0.05",
                           "--format", "csv")
    rows = [l.split(",") for l in out.splitlines()[1:]]
    sched = [(float(r[0]), min(float(r[1]), alpha_max_deg) if r[1] else alpha_max_deg)
             for r in rows]
    inner = [k for k, (_, a) in enumerate(sched) if a < alpha_max_deg]
    return sched[max(inner[0] - 1, 0):inner[-1] + 2]


def fig24_scenario(table, schedule):
    """Write the tabulated analogue of Fig. 24 and return its path."""
    mach = ", ".join(repr(m) for m, _ in schedule)
    incidence = ", ".join(f"{a!r} deg" for _, a in schedule)
    theta = f"{FIG24_THETA_DEG} deg"
    return write_generated("horizontal-a-case-i-tables.yaml",
        "# Written by bench/peer/peer.py: Fig. 24 from tables. A tabulated analogue of\n"
        "# scenarios/thesis/horizontal-a-case-i.yaml, not that trajectory: configuration A's\n"
        "# build-up as lift and drag tables (`inspect table`), the maximum-L/D glide as a Mach\n"
        "# schedule of `inspect max-ld`'s incidences (limited by alpha_max).\n"
        "name: peer-horizontal-a-case-i-tables\n"
        "vehicle:\n  name: A from tables\n  body: { length: 35 ft, diameter: 2.5 ft }\n"
        "  wing: { area: 20 ft^2, span: 3.3 ft, root_chord: 5 ft, leading_edge_sweep: 60 deg,"
        f" thickness_ratio: 0.06, alpha_max: {FIG24_ALPHA_MAX_DEG} deg }}\n"
        "  mass: { payload: 500 lb, structure: 4000 lb, propellant: 10500 lb }\n"
        f"{vehicle_aerodynamics(table)}\n"
        f"propulsion: {ROOT / 'scenarios/propulsion/case-i.yaml'}\n"
        "atmosphere: us1976\nearth: { shape: flat, gravity: constant }\n"
        "phases:\n"
        f"  - {{ name: boost, guidance: vertical, until: [ {{ elapsed: {FIG24_BOOST_S} s }} ] }}\n"
        f"  - {{ name: climb, turn_to: {theta}, guidance: {{ constant_flight_path_angle: {theta} }},"
        " until: [ burnout ] }\n"
        "  - name: glide\n"
        f"    guidance: {{ incidence_schedule: {{ mach: [{mach}], incidence: [{incidence}] }} }}\n"
        "    until: [ impact ]\n"
        "record:\n  - { quantity: range, at: impact, unit: m }\n"
        "  - { quantity: velocity, at: burnout, unit: m/s }\n")


def winged_rhs(air, drag, lift, engine, law, m0, s_ref, calls):
    """wingrange's right-hand side off the vertical (flat Earth, constant gravity), the
    thrust along the path (every winged law; only a pitch program tilts it):
    dV/dt = (F - D)/m - g0 sin(theta), V dtheta/dt = L/m - g0 cos(theta). `law(M, q, m, theta)`
    gives the incidence and whether the path is held (dtheta/dt = 0, the lift the one that
    holds it) or the lift is the table's at that incidence."""
    def rhs(t, y):
        calls[0] += 1
        alt, v, theta, m = y[1] * KM, y[2] * KM, y[3], y[4] * m0
        p, rho, a = air(alt)
        mach, q = v / a, 0.5 * rho * v * v
        alpha, held = law(mach, q, m, theta)
        f, mdot = engine(p)
        sin, cos = math.sin(theta), math.cos(theta)
        d = drag.value(mach, alpha) * q * s_ref if q > 0.0 else 0.0
        if held:
            dtheta = 0.0
        else:
            lift_n = lift.value(mach, alpha) * q * s_ref if q > 0.0 else 0.0
            dtheta = (lift_n / m - G0 * cos) / v
        return [v * cos / KM, v * sin / KM, ((f - d) / m - G0 * sin) / KM, dtheta, -mdot / m0,
                f / (m0 * KM)]
    return rhs


def hold_path_law(lift, s_ref):
    """constant_flight_path_angle holding: the incidence whose lift is W cos(theta)."""
    def law(mach, q, m, theta):
        if q <= 0.0:
            return UNREACHABLE, True
        return lift.incidence_for(mach, m * G0 * math.cos(theta) / (q * s_ref)), True
    return law


def flight_of(air, m0):
    """(M, q, m, theta) at scaled state y, as the laws read them."""
    def flight(y):
        alt, v = y[1] * KM, y[2] * KM
        _, rho, a = air(alt)
        return v / a, 0.5 * rho * v * v, y[4] * m0, y[3]
    return flight


def event(fn, direction):
    """A terminal scipy event: a located mode switch or phase end, as wingrange's."""
    fn.terminal, fn.direction = True, direction
    return fn


# wingrange's atmosphere breakpoints (AtmosphereModel::breakpoints_read_m, for a flight that
# reads no kinetic temperature): the layer bases, geometric (the last, 84.852 km', stands for
# 86 km: wingrange keeps the first of two within 1 m), then 91, 110, 120 and 150 km.
US1976_BREAKPOINTS_M = [R0 * h / (R0 - h) for h in LAYER_H[1:]] + [91000.0, 110000.0, 120000.0,
                                                                   150000.0]


def _sign(x):
    return 1.0 if x > 0.0 else -1.0


def fly_watched(solve, rhs, t, y, t_end, stops, restarts):
    """Integrate `rhs` from (t, y) to `t_end` or the first of `stops` (event functions), in
    legs as wingrange flies a phase: a leg also ends at each located crossing of a `restarts`
    function (a breakpoint of the right-hand side, or a notice such as `looped`; its
    `direction` attribute, if any, as scipy's) and the next starts from that state, on the
    crossing's far side (the function reads that side's sign at the leg's start, so the
    crossing it starts on is not found again). Returns the last leg's solution and the index
    of the stop met, or None at t_end."""
    crossed = None  # (index in restarts, time, sign on the far side)

    def watched(k):
        g, direction = restarts[k], getattr(restarts[k], "direction", 0)
        if crossed is None or crossed[0] != k:
            return event(lambda tt, yy: g(tt, yy), direction)
        _, t0, side = crossed
        return event(lambda tt, yy: side if tt == t0 else g(tt, yy), direction)

    while True:
        funcs = [*stops, *(watched(k) for k in range(len(restarts)))]
        sol = solve(rhs, (t, t_end), y, events=funcs)
        hit = next((k for k, te in enumerate(sol.t_events) if len(te)), None)
        if hit is None or hit < len(stops):
            return sol, hit
        before = funcs[hit](sol.t[-2], sol.y[:, -2])
        t, y = sol.t_events[hit][0], sol.y_events[hit][0]
        crossed = (hit - len(stops), t, -_sign(before))


def fig24_case(scratch):
    """Fig. 24 from tables: the scenario written from wingrange's tables and schedule, and a
    peer flying the same right-hand side phase by phase (see the module's docstring)."""
    vehicle = "scenarios/vehicles/config-a.yaml"
    table = inspect_table(vehicle, FIG24_TABLE_MACH, FIG24_TABLE_ALPHA)
    schedule = max_lift_drag_schedule(vehicle, FIG24_ALPHA_MAX_DEG)
    scenario = fig24_scenario(table, schedule)
    drag, lift = (Table(*parse_coefficients(table, k)) for k in ("drag", "lift"))
    s_ref, air = reference_area(table), us1976(scratch)
    m0 = (500 + 4000 + 10500) * LB
    burn_rate = 262.5 * LB
    burnout_s = 10500 / 262.5
    engine = nozzle_engine(burn_rate, 58000 * LBF, 6.3 * PSI, 700 * IN * IN)
    theta_c, alpha_max = math.radians(FIG24_THETA_DEG), math.radians(FIG24_ALPHA_MAX_DEG)
    sched_mach = [m for m, _ in schedule]
    sched_alpha = [math.radians(a) for _, a in schedule]
    calls, burnout = [0], {}
    flight = flight_of(air, m0)
    hold = hold_path_law(lift, s_ref)
    limited = lambda mach, q, m, theta: (alpha_max, False)  # noqa: E731
    glide = lambda mach, q, m, theta: (interpolate(sched_mach, sched_alpha, mach), False)  # noqa: E731
    boost_rhs = vertical_rhs(air, lambda mach: drag.value(mach, 0.0), engine, m0, s_ref, calls)
    climb_rhs = {k: winged_rhs(air, drag, lift, engine, law, m0, s_ref, calls)
                 for k, law in (("hold", hold), ("limited", limited))}
    glide_rhs = winged_rhs(air, drag, lift, nozzle_engine(0.0, 0.0, 0.0, 0.0), glide, m0, s_ref,
                           calls)
    # Mode switches of constant_flight_path_angle.rs: holding until the incidence needed
    # reaches alpha_max (`lift_limited`); at alpha_max until theta is back (`lift_recovered`:
    # theta falls away from the angle when limited, so it comes back rising).
    switches = {
        "hold": ("limited", event(lambda t, y: hold(*flight(y))[0] - alpha_max, 1)),
        "limited": ("hold", event(lambda t, y: y[3] - theta_c, 1)),
    }
    impact = event(lambda t, y: y[1], -1)

    def solve(rhs, span, y, events=None):
        # wingrange's max_step (5 s) too: its solver settings, not only its tolerances.
        return solve_ivp(rhs, span, y, method="DOP853", rtol=1e-10, atol=1e-10, max_step=5.0,
                         events=events)

    altitude_kinks = [(lambda z: lambda t, y: y[1] * KM - z)(z) for z in US1976_BREAKPOINTS_M]
    mach_kinks = [(lambda mk: lambda t, y: flight(y)[0] - mk)(mk) for mk in sched_mach]
    looped = event(lambda t, y: abs(y[3]) - math.pi / 2, 1)  # wingrange's `looped` notice

    def climb(t, y):
        mode = "hold" if hold(*flight(y))[0] <= alpha_max else "limited"
        while True:
            to, switch = switches[mode]
            sol, stop = fly_watched(solve, climb_rhs[mode], t, y, burnout_s, [switch],
                                    [looped, *altitude_kinks])
            if stop is None:
                return sol.y[:, -1]
            t, y, mode = sol.t_events[0][0], sol.y_events[0][0], to

    def fly():
        calls[0] = 0
        y = solve(boost_rhs, (0.0, FIG24_BOOST_S), [0.0, 0.0, 0.0, math.pi / 2, 1.0, 0.0]).y[:, -1]
        y = climb(FIG24_BOOST_S, [*y[:3], theta_c, *y[4:]])  # turn_to: theta set, V kept
        burnout["velocity"] = y[2] * KM
        sol, _ = fly_watched(solve, glide_rhs, burnout_s, y, burnout_s + 20000.0, [impact],
                             [looped, *mach_kinks, *altitude_kinks])
        return sol.y_events[0][0][0] * KM, calls[0]

    def also(summary):
        w_burnout = summary["records"][1]["value"]
        build_up = trajectory_time("scenarios/thesis/horizontal-a-case-i.yaml", 1)
        return [
            f"  burnout velocity (m/s): wingrange {w_burnout:.10f}   scipy DOP853"
            f" {burnout['velocity']:.10f}   relative difference"
            f" {abs(w_burnout - burnout['velocity']) / burnout['velocity']:.1e}",
            "  a tabulated analogue of Fig. 24, not the build-up trajectory: for scale, the"
            " build-up run (scenarios/thesis/horizontal-a-case-i.yaml) flies"
            f" {build_up['end_range_m']:.1f} m",
        ]

    return {
        "name": "Fig. 24 from tables (configuration A, Case I, climb at 61.11 deg, glide on a"
                " maximum-L/D schedule), range at impact (m)",
        "scenario": scenario,
        "fly": fly,
        "wingrange_value": lambda s: s["records"][0]["value"],
        "also": also,
    }


def wingrange_rhs_count(summary):
    return sum(
        p["solver"]["rhs_evaluations"] + p["event_location"]["rhs_evaluations"]
        for p in summary["phases"]
    )


def trajectory_time(scenario, repeats):
    """The JSON line of examples/trajectory_time.rs: `repeats` simulations in one process."""
    subprocess.run(["cargo", "build", "-q", "--release", "--example", "trajectory_time"],
                   cwd=ROOT, check=True)
    out = subprocess.run([str(ROOT / "target/release/examples/trajectory_time"), str(scenario),
                          str(repeats)], cwd=ROOT, check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out.splitlines()[0])


def wingrange_compute_time(scenario, repeats):
    """Median of `repeats` simulations in one process (examples/trajectory_time.rs), s."""
    return trajectory_time(scenario, repeats)["median_s"]


def write_copies(scenario, copies, folder):
    """`copies` copies of `scenario` in `folder`, each with its own name (its report folder)."""
    folder.mkdir(parents=True)
    text = scenario.read_text()
    name = next(l.split(":", 1)[1].strip() for l in text.splitlines() if l.startswith("name:"))
    for i in range(copies):
        (folder / f"c{i:04}.yaml").write_text(text.replace(f"name: {name}", f"name: {name}-{i}"))


def time_wingrange(folder, copies, repeats, scratch, jobs, plots):
    """Median wall time per scenario of `wingrange run --jobs J --plots P` on the copies in
    `folder`, reports written under `scratch` (the final flush to disk included)."""
    per = []
    for _ in range(repeats):
        reports = scratch / "reports"
        shutil.rmtree(reports, ignore_errors=True)
        t0 = time.perf_counter()
        # The copies include the bundled propulsion file, outside their scratch folder.
        subprocess.run([str(WINGRANGE), "run", "--jobs", str(jobs), "--plots", plots,
                        "--allow-outside-tree", "--reports", str(reports), str(folder)],
                       cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
        per.append((time.perf_counter() - t0) / copies)
    shutil.rmtree(scratch / "reports", ignore_errors=True)
    return statistics.median(per)


def option(args, name, default):
    return args[args.index(name) + 1] if name in args else default


def scratch_parent(args):
    """Where the copies and their reports go: `--scratch DIR`, or `--tmpfs` (/dev/shm), or by
    default target/ in the repository (on disk, as a user's reports folder would be)."""
    if "--scratch" in args:
        return Path(option(args, "--scratch", ""))
    if "--tmpfs" in args and Path("/dev/shm").is_dir():
        return Path("/dev/shm")
    (ROOT / "target").mkdir(exist_ok=True)
    return ROOT / "target"


def end_to_end(case, p_time, args):
    """Print `wingrange run` per scenario, with and without plots, at each --jobs."""
    copies = int(option(args, "--copies", "200"))
    repeats = int(option(args, "--e2e-repeats", "3"))
    parent = scratch_parent(args)
    with tempfile.TemporaryDirectory(dir=parent, prefix="wingrange-peer-") as tmp:
        scratch = Path(tmp)
        write_copies(case["scenario"], copies, scratch / "copies")
        print(f"  end to end: `wingrange run` on {copies} copies, reports under {parent},"
              f" median of {repeats} runs:")
        for jobs in [int(j) for j in option(args, "--jobs", "1,2").split(",")]:
            for plots in ["both", "none"]:
                t = time_wingrange(scratch / "copies", copies, repeats, scratch, jobs, plots)
                print(f"    --jobs {jobs} --plots {plots:4}: {t * 1e3:8.3f} ms per scenario;"
                      f" scipy bare / that = {p_time / t:7.2f}")


def main():
    args = sys.argv[1:]
    repeats = int(option(args, "--repeats", "21"))
    if not WINGRANGE.exists():
        sys.exit("build wingrange first: cargo build --release")
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    print(f"repeats {repeats}; numpy {np.__version__}; load average"
          f" {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    for make in [lambda _: sphere_case(), vertical_d_iii_case, fig24_case]:
        case = make(None)
        with tempfile.TemporaryDirectory() as tmp:
            rep = Path(tmp) / "one"
            subprocess.run([str(WINGRANGE), "run", "--reports", str(rep), str(case["scenario"])],
                           cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
            summary = json.loads(next(rep.glob("*/summary.json")).read_text())
        w_value, w_calls = case["wingrange_value"](summary), wingrange_rhs_count(summary)
        p_value, p_calls = case["fly"]()
        peer_times = []
        for _ in range(repeats):
            t0 = time.perf_counter()
            case["fly"]()
            peer_times.append(time.perf_counter() - t0)
        p_time = statistics.median(peer_times)
        w_time = wingrange_compute_time(case["scenario"], max(repeats, 201))
        rel = abs(w_value - p_value) / abs(p_value)
        print(f"\n{case['name']}")
        print(f"  wingrange {w_value:.10f}   scipy DOP853 {p_value:.10f}   relative difference {rel:.1e}"
              f" ({'ok' if rel <= 1e-7 else 'ABOVE 1e-7'})")
        print(f"  RHS evaluations: wingrange {w_calls}, scipy {p_calls}")
        print(f"  per trajectory: wingrange {w_time * 1e3:.4f} ms (compute), scipy {p_time * 1e3:.3f} ms;"
              f" scipy / wingrange = {p_time / w_time:.0f}")
        for line in case.get("also", lambda _: [])(summary):
            print(line)
        if "--no-end-to-end" not in args:
            end_to_end(case, p_time, args)


if __name__ == "__main__":
    main()

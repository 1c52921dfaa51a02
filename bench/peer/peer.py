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
"""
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


def upper_atmosphere(scratch):
    """wingrange's own US 1976 above 86 km, on a 50 m grid (`inspect atmosphere --format csv`)."""
    out = subprocess.run([str(WINGRANGE), "inspect", "atmosphere", "--altitude", "86000:600000:50",
                          "--format", "csv"], cwd=ROOT, check=True, capture_output=True, text=True)
    rows = np.array([[float(x) for x in l.split(",")] for l in out.stdout.splitlines()[1:]])
    z, p, rho, a = rows[:, 0], np.log(rows[:, 2]), np.log(rows[:, 3]), rows[:, 4]
    return lambda alt: (math.exp(np.interp(alt, z, p)), math.exp(np.interp(alt, z, rho)),
                        float(np.interp(alt, z, a)))


def parse_table(text):
    """The C_D(M) column at alpha 0 of `wingrange inspect table` output."""
    lines = text.splitlines()
    i = next(k for k, l in enumerate(lines) if l.strip() == "drag:")
    mach = next(l for l in lines[i:] if l.strip().startswith("mach:"))
    mach = [float(x) for x in mach.split("[", 1)[1].rstrip("]").split(",")]
    g = next(k for k in range(i, len(lines)) if lines[k].strip() == "grid:")
    cd = [float(lines[g + 1 + k].strip().lstrip("- [").rstrip("]")) for k in range(len(mach))]
    ref = next(l for l in lines if "reference_area:" in l).split(":")[1].split()[0]
    return np.array(mach), np.array(cd), float(ref)


def vertical_d_iii_case(scratch):
    table = subprocess.run([str(WINGRANGE), "inspect", "table", "--vehicle",
                            "scenarios/vehicles/config-d.yaml", "--mach", "0:10:0.02", "--alpha", "0"],
                           cwd=ROOT, check=True, capture_output=True, text=True).stdout
    gen = HERE / "generated"
    gen.mkdir(exist_ok=True)
    aero = "\n".join("  " + l for l in table.splitlines() if not l.startswith("#"))
    scenario = gen / "vertical-d-case-iii-tables.yaml"
    scenario.write_text(
        "# Written by bench/peer/peer.py: vertical D, Case III to apogee, the build-up as tables.\n"
        "name: peer-vertical-d-case-iii-tables\n"
        "vehicle:\n  name: D from tables\n  body: { length: 35 ft, diameter: 2.5 ft }\n"
        "  mass: { payload: 500 lb, structure: 3800 lb, propellant: 10500 lb }\n"
        f"{aero}\n"
        f"propulsion: {ROOT / 'scenarios/propulsion/case-iii.yaml'}\n"
        "atmosphere: us1976\nearth: { shape: flat, gravity: constant }\n"
        "phases:\n  - { name: powered, guidance: vertical, until: [ burnout ] }\n"
        "  - { name: coast, guidance: vertical, until: [ apogee ] }\n"
        "record:\n  - { quantity: altitude, at: apogee, unit: m }\n")
    mach, cd, s_ref = parse_table(table)
    upper = upper_atmosphere(scratch)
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

        def rhs(t, y):
            calls[0] += 1
            alt, v, m = y[1] * KM, y[2] * KM, y[4] * m0
            p, rho, a = us1976_lower(alt) if alt < 86000.0 else upper(alt)
            f = fv + (pe - p) * ae if mdot > 0.0 else 0.0
            drag = 0.5 * rho * v * v * float(np.interp(abs(v) / a, mach, cd)) * s_ref
            dv = (f - drag * (1.0 if v >= 0.0 else -1.0)) / m - G0
            return [0.0, v / KM, dv / KM, 0.0, -mdot / m0, f / (m0 * KM)]
        return rhs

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


def wingrange_rhs_count(summary):
    return sum(
        p["solver"]["rhs_evaluations"] + p["event_location"]["rhs_evaluations"]
        for p in summary["phases"]
    )


def wingrange_compute_time(scenario, repeats):
    """Median of `repeats` simulations in one process (examples/trajectory_time.rs), s."""
    subprocess.run(["cargo", "build", "-q", "--release", "--example", "trajectory_time"],
                   cwd=ROOT, check=True)
    out = subprocess.run([str(ROOT / "target/release/examples/trajectory_time"), str(scenario),
                          str(repeats), *(["--allow-outside-tree"] if False else [])],
                         cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)["median_s"]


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
    for make in [lambda _: sphere_case(), vertical_d_iii_case]:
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
        if "--no-end-to-end" not in args:
            end_to_end(case, p_time, args)


if __name__ == "__main__":
    main()

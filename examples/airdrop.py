"""A drop the paper cannot do: a payload released from a drone at 120 m with 25 m/s horizontal
speed, its parachute deployed after a delay, simulated in Ecos with ParachuteForce.fmu pulling
on a 3-DoF point mass (tests/python/fmus/PointMass.py, built here by pythonfmu; z downwards,
x along the flight path; still air, so the air-relative velocity is the vehicle's).

    cargo xtask examples                     # installs examples/requirements.txt, runs every example
    python examples/airdrop.py [--h 0.001] [--delay 1.0] [--out target/airdrop]
                                             # with those packages (see the README's Examples)

Writes airdrop.csv (t, x, altitude, v_x, v_z, the canopy's air-relative velocity, F_x, F_z,
F_D, the drag over weight F_D/(m·g), phase) and airdrop.png (the trajectory, the force and
the drag over weight) and prints the landing point and speed.

A drone drop is slow: the lines stretch at about 26 m/s, below the 46 to 152 m/s Eq. 2 (the
filling time) is validated for. The FMU says so (a warning in logStatusWarning,
in_validity_range = false) and computes Eq. 2 extrapolated; the example prints it.
"""

import argparse
import ctypes
import csv
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]
ctypes.CDLL(os.path.join(sys.prefix, "lib", "libtbb.so.12"), mode=ctypes.RTLD_GLOBAL)
from ecospy import EcosSimulation, EcosSimulationStructure  # noqa: E402

# va: the air-relative velocity the canopy was given for its last step
COLUMNS = ["t", "x", "altitude", "v_x", "v_z", "va_x", "va_z", "F_x", "F_z", "F_D", "drag_over_weight",
           "phase", "in_validity_range"]


def point_mass():
    dest = pathlib.Path(tempfile.mkdtemp(prefix="pointmass"))
    subprocess.run([sys.executable, "-m", "pythonfmu", "build", "-f",
                    str(ROOT / "tests/python/fmus/PointMass.py"), "-d", str(dest)],
                   check=True, capture_output=True)
    return str(dest / "PointMass.fmu")


def drop(force_fmu, vehicle_fmu, h=1e-3, delay=1.0, altitude=120.0, speed=25.0, m=100.0,
         g=9.81, progress=None):
    """Rows of COLUMNS from the release (t = 0) to the ground."""
    ss = EcosSimulationStructure()
    ss.add_model("chute", force_fmu)
    ss.add_model("body", vehicle_fmu)
    for a in "xyz":
        ss.make_real_connection(f"body::v_{a}", f"chute::v_{a}")
        ss.make_real_connection(f"chute::F_{a}", f"body::F_{a}")
    ss.add_parameter_set("p", {"body::m": m, "chute::m": m, "body::g": g,
                               "body::v_x": speed, "body::v_z": 0.0})
    sim = EcosSimulation(structure=ss, step_size=h)
    sim.set_bool("chute::deploy", False)
    assert sim.init(parameter_set="p")
    rows, t = [], 0.0
    while True:
        if not sim.get_bool("chute::deploy") and t >= delay:
            sim.set_bool("chute::deploy", True)
        t = sim.step()
        get = lambda n: sim.get_real(n)  # noqa: E731
        F_D = get("chute::F_D")
        rows.append([t, get("body::x"), altitude - get("body::z"), get("body::v_x"),
                     get("body::v_z"), get("chute::v_x"), get("chute::v_z"), get("chute::F_x"),
                     get("chute::F_z"), F_D, F_D / (m * g), sim.get_integer("chute::phase"),
                     int(sim.get_bool("chute::in_validity_range"))])
        if progress and len(rows) % 2000 == 0:
            progress(t, rows[-1][2])
        if rows[-1][2] <= 0.0:
            break
    sim.terminate()
    # not sim.free(): freeing the pythonfmu vehicle's instance makes its binary finalize the
    # embedded Python interpreter (valgrind shows finalizePythonInterpreter), which inside
    # this Python process corrupts the heap ("free(): corrupted unsorted chunks" at exit).
    # The process's exit frees the simulation; the structure is freed here (measured: without
    # this too, the abort comes back).
    ss.free()
    return rows


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    col = {c: [r[i] for r in rows] for i, c in enumerate(COLUMNS)}
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    ax[0].plot(col["x"], col["altitude"])
    ax[0].set(xlabel="x [m]", ylabel="altitude [m]", title="trajectory")
    ax[0].set_aspect("equal", adjustable="datalim")
    ax[1].plot(col["t"], col["F_D"])
    ax[1].set(xlabel="t [s]", ylabel="F_D [N]", title="drag force")
    ax[2].plot(col["t"], col["drag_over_weight"])
    ax[2].set(xlabel="t [s]", ylabel="F_D/(m g) [1]", title="drag over weight")
    for a in ax:
        a.grid(True)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h", type=float, default=1e-3)
    ap.add_argument("--delay", type=float, default=1.0)
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/ParachuteForce.fmu"))
    ap.add_argument("--out", default=str(ROOT / "target/airdrop"))
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = drop(a.fmu, point_mass(), h=a.h, delay=a.delay,
                progress=lambda t, alt: print(f"\rt = {t:6.2f} s, altitude {alt:7.2f} m",
                                              end="", file=sys.stderr))
    print(file=sys.stderr)
    with open(out / "airdrop.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(rows)
    plot(rows, out / "airdrop.png")
    last = rows[-1]
    F_D = COLUMNS.index("F_D")
    print(f"landed at t = {last[0]:.2f} s, x = {last[1]:.1f} m, vertical speed {last[4]:.2f} m/s; "
          f"peak force {max(r[F_D] for r in rows):.0f} N; wrote {out}/airdrop.csv and airdrop.png")
    if not last[COLUMNS.index("in_validity_range")]:
        print("the line stretch was outside the 46 to 152 m/s Eq. 2 is validated for "
              "(in_validity_range = false): the filling time is Eq. 2 extrapolated")


if __name__ == "__main__":
    main()
    # Leave without the interpreter's teardown: the pythonfmu vehicle's binary finalizes the
    # embedded Python interpreter when Ecos frees it at exit, which inside this Python
    # process corrupts the heap ("free(): corrupted unsorted chunks", SIGABRT) after every
    # output is written. Everything is flushed and closed by now.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)

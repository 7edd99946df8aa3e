"""A recovery sequence: a drogue opened at line stretch and released when the main deploys at a
chosen altitude, the main opened in two reefed stages, on a 3-DoF point mass (z downwards, x
along the flight path) falling through the U.S. Standard Atmosphere 1976 (ParachuteDescent.fmu's,
read from its rho output). Each canopy is an instance of ParachuteForce.fmu (FMI 2.0
Co-Simulation, driven by fmpy); the vehicle takes the canopies' forces held over each step and
integrates that step exactly. The whole sequence is run again with the same main unreefed, to
show what reefing saves. The same design in ParachuteDescent.fmu, which locates every event
exactly, is what this explicit coupling converges to at first order in its step.

    cargo xtask examples                     # installs examples/requirements.txt, runs every example
    python examples/drogue_main.py [--h 0.002] [--main-at 1500] [--out target/drogue_main]

Writes drogue_main.csv (t, altitude, v_x, v_z, rho, each canopy's F_D, phase and stage, and the
unreefed run's main F_D at the same instant) and drogue_main.png (each canopy's force against
time beside the unreefed main), and prints each stage's peak load and the peak load reefing
saves.

The design: a 1000 kg capsule released at 4000 m with 150 m/s along track and 20 m/s down; a
conical-ribbon drogue of 5 m; a ringsail main sized by Eq. 8 for 7 m/s, deployed at 1500 m,
reefed to 6 % of its drag area for 4 s after its line stretch and to 20 % until 8 s, then
disreefed.
"""

import argparse
import csv
import ctypes
import math
import pathlib
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[1]

M, G = 1000.0, 9.81
DROGUE = {"canopy": 2, "use_D0": True, "D0_user": 5.0, "m": M}
MAIN = {"canopy": 5, "V_s": 7.0, "m": M}
REEFING = {"reef_stages": 2, "reef_ratio_1": 0.06, "reef_time_1": 4.0,
           "reef_ratio_2": 0.2, "reef_time_2": 8.0}
COLUMNS = ["t", "altitude", "v_x", "v_z", "rho", "drogue_F_D", "drogue_phase", "main_F_D",
           "main_phase", "main_stage", "unreefed_F_D"]


DESCENT_FMU = ROOT / "target/fmu/ParachuteDescent.fmu"


def descent_design(reefed=True, main_at=1500.0, altitude=4000.0, v=(150.0, 20.0)):
    """This sequence as ParachuteDescent's parameters (h up, v_z0 = -v_z; no wind, no
    over-inflation, the drogue's line stretch at release, the main's at its trigger)."""
    d = {"m": M, "g": G, "CDA_v": 0.0, "h0": altitude, "v_x0": v[0], "v_y0": 0.0,
         "v_z0": -v[1], "atmosphere": 1, "h_ground": 0.0, "dT": 0.0, "wind_levels": 0,
         "drogue_used": True, "drogue_t_deploy": 0.0, "drogue_release": True,
         "main_trigger": 1, "main_h_trigger": main_at, "main_lag": 0.0, "main_rho_s": 1.2,
         "drogue_Cx": 1.0, "drogue_t_x": 0.0, "main_Cx": 1.0, "main_t_x": 0.0,
         "main_reef_stages": 0}
    for prefix, canopy in (("drogue_", DROGUE), ("main_", MAIN)):
        d.update({prefix + k: v for k, v in canopy.items() if k != "m"})
    if reefed:
        d.update({"main_" + k: v for k, v in REEFING.items()})
    return d


class Atmosphere:
    """ParachuteDescent's standard atmosphere: its rho output in Model Exchange at the
    altitude set as its state (the US76 layer of the release holds: below 11 km)."""

    def __init__(self, fmu=DESCENT_FMU):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model
        md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(fmu, tempfile.mkdtemp()),
                             modelIdentifier=md.modelExchange.modelIdentifier,
                             instanceName="atmosphere")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()
        self.x = (ctypes.c_double * 6)(0.0, 0.0, 0.0, 0.0, 0.0, -1.0)

    def rho(self, altitude):
        assert altitude < 11000.0, "the troposphere's layer only"
        self.x[2] = altitude
        self.fmu.setContinuousStates(self.x, 6)
        return self.fmu.getReal([self.vr["rho"]])[0]


class Canopy:
    """One ParachuteForce instance in Co-Simulation, its parameters set by name."""

    def __init__(self, fmu, name, params):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave
        md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu, tempfile.mkdtemp()),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        for k, v in {**params, "deploy": False}.items():
            if isinstance(v, bool):
                self.fmu.setBoolean([self.vr[k]], [v])
            elif isinstance(v, int):
                self.fmu.setInteger([self.vr[k]], [v])
            else:
                self.fmu.setReal([self.vr[k]], [v])
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        self.fmu.setBoolean([self.vr[name]], [value])

    def step(self, t, h, v, rho):
        """The inputs of the step (v, rho held), the step, and (F_x, F_z, F_D)."""
        self.fmu.setReal([self.vr[n] for n in ("v_x", "v_y", "v_z", "rho")], [v[0], 0.0, v[1], rho])
        self.fmu.doStep(t, h)
        return self.fmu.getReal([self.vr[n] for n in ("F_x", "F_z", "F_D")])

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def integer(self, name):
        return self.fmu.getInteger([self.vr[name]])[0]


def sequence(force_fmu, reefed=True, h=2e-3, main_at=1500.0, altitude=4000.0, v=(150.0, 20.0),
             t_max=600.0, progress=None, atmosphere=None):
    """Rows of COLUMNS (but the last) from the release (t = 0, the drogue's line stretch) to
    the ground, and the canopies' peak outputs."""
    air = atmosphere or Atmosphere()
    drogue = Canopy(force_fmu, "drogue", DROGUE)
    main = Canopy(force_fmu, "main", {**MAIN, **(REEFING if reefed else {})})
    drogue.set("deploy", True)
    t, x, z = 0.0, 0.0, 0.0
    vx, vz = v
    rows = []
    while altitude - z > 0.0 and t < t_max:
        h_alt = altitude - z
        if h_alt <= main_at and not main.fmu.getBoolean([main.vr["deploy"]])[0]:
            # the main deploys and the drogue is cut away at the same instant
            main.set("deploy", True)
            drogue.set("release", True)
        rho = air.rho(h_alt)
        F = [0.0, 0.0]
        for c in (drogue, main):
            Fx, Fz, _ = c.step(t, h, (vx, vz), rho)
            F = [F[0] + Fx, F[1] + Fz]
        ax, az = F[0] / M, G + F[1] / M
        # exact for the force held over the step
        x += vx * h + 0.5 * ax * h * h
        z += vz * h + 0.5 * az * h * h
        vx += ax * h
        vz += az * h
        t += h
        rows.append([t, altitude - z, vx, vz, rho, drogue.real("F_D"), drogue.integer("phase"),
                     main.real("F_D"), main.integer("phase"), main.integer("stage")])
        if progress and len(rows) % 5000 == 0:
            progress(t, altitude - z)
    peaks = {
        "drogue": drogue.real("F_max"),
        "main": [main.real(f"F_max_{k}") for k in (1, 2, 3)],
        "main_t_O": [main.real(f"t_O_{k}") for k in (1, 2, 3)],
        "main_F_max": main.real("F_max"),
        "t_land": t,
    }
    for c in (drogue, main):
        c.fmu.terminate()
        c.fmu.freeInstance()
    return rows, peaks


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    col = {c: [r[i] for r in rows] for i, c in enumerate(COLUMNS)}
    opened = next(r[0] for r in rows if r[COLUMNS.index("main_phase")] != 0)
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.5))
    for a, (lo, hi) in zip(ax, [(0.0, col["t"][-1]), (opened - 1.0, opened + 14.0)]):
        keep = [i for i, t in enumerate(col["t"]) if lo <= t <= hi]
        t = [col["t"][i] for i in keep]
        for name, label in [("drogue_F_D", "drogue"), ("main_F_D", "main, reefed in 2 stages"),
                            ("unreefed_F_D", "main, unreefed")]:
            a.plot(t, [col[name][i] / 1e3 for i in keep], label=label)
        a.set(xlabel="t [s]", ylabel="F_D [kN]")
        a.grid(True)
    ax[0].set_title("the whole sequence")
    ax[1].set_title("the main's opening")
    ax[1].legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def exact(descent_fmu=DESCENT_FMU, reefed=True, **kw):
    """The same sequence in ParachuteDescent.fmu (Co-Simulation to touchdown): the peaks as
    :func:`sequence` gives them, and the touchdown instant."""
    from fmpy import simulate_fmu
    k = ("drogue_F_max", "main_F_max_1", "main_F_max_2", "main_F_max_3", "main_t_O_1",
         "main_t_O_2", "main_t_O_3", "main_F_max", "t_td")
    r = simulate_fmu(str(descent_fmu), start_values=descent_design(reefed, **kw), stop_time=1e3,
                     output_interval=10.0, output=list(k))[-1]
    return {"drogue": r["drogue_F_max"], "main": [r[f"main_F_max_{j}"] for j in (1, 2, 3)],
            "main_t_O": [r[f"main_t_O_{j}"] for j in (1, 2, 3)], "main_F_max": r["main_F_max"],
            "t_land": r["t_td"]}


def both(force_fmu, progress=None, **kw):
    """The reefed run's rows with the unreefed run's main F_D at the same steps appended, and
    each run's peaks."""
    air = Atmosphere(kw.pop("descent_fmu", DESCENT_FMU))
    rows, peaks = sequence(force_fmu, True, progress=progress, atmosphere=air, **kw)
    plain, plain_peaks = sequence(force_fmu, False, atmosphere=air, **kw)
    F = COLUMNS.index("main_F_D")
    # the two runs are the same until the main deploys, step for step; the shorter one is
    # padded with its last value (the landed main)
    for i, r in enumerate(rows):
        r.append(plain[min(i, len(plain) - 1)][F])
    return rows, peaks, plain_peaks


def report(rows, peaks, plain_peaks):
    """The summary lines: each canopy's and stage's peak load, and what reefing saves."""
    last = rows[-1]
    reefed, unreefed = max(peaks["main"]), plain_peaks["main_F_max"]
    lines = [f"drogue: peak {peaks['drogue'] / 1e3:.1f} kN"]
    for k, (F, t_O) in enumerate(zip(peaks["main"], peaks["main_t_O"]), start=1):
        lines.append(f"main stage {k}: peak {F / 1e3:.1f} kN at {t_O:.3f} s after line stretch")
    lines.append(f"main unreefed: peak {unreefed / 1e3:.1f} kN; reefing saves "
                 f"{100.0 * (1.0 - reefed / unreefed):.0f} % of the main's peak load")
    lines.append(f"landed at t = {last[0]:.1f} s at {last[3]:.2f} m/s")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--h", type=float, default=2e-3)
    ap.add_argument("--main-at", type=float, default=1500.0)
    ap.add_argument("--fmu", default=str(ROOT / "target/fmu/ParachuteForce.fmu"))
    ap.add_argument("--descent-fmu", default=str(DESCENT_FMU))
    ap.add_argument("--out", default=str(ROOT / "target/drogue_main"))
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    rows, peaks, plain_peaks = both(
        a.fmu, h=a.h, main_at=a.main_at, descent_fmu=a.descent_fmu,
        progress=lambda t, alt: print(f"\rt = {t:6.1f} s, altitude {alt:7.1f} m", end="",
                                      file=sys.stderr))
    print(file=sys.stderr)
    with open(out / "drogue_main.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        w.writerows(rows)
    plot(rows, out / "drogue_main.png")
    for line in report(rows, peaks, plain_peaks):
        print(line)
    ref = exact(a.descent_fmu, main_at=a.main_at)
    worst = max(abs(F / R - 1.0) for F, R in zip(peaks["main"], ref["main"]))
    print(f"ParachuteDescent.fmu (every event exact): main stage peaks "
          f"{', '.join(f'{F / 1e3:.2f}' for F in ref['main'])} kN, landed at "
          f"{ref['t_land']:.2f} s; this coupling at h = {a.h} s is {100 * worst:.2g} % off")
    print(f"wrote {out}/drogue_main.csv and drogue_main.png")


if __name__ == "__main__":
    main()

"""The reference descent of ParachuteDescent.fmu beside RocketPy's, the tool a recovery
engineer picks for a landing point: the same vehicle, release, atmosphere, wind and canopies in
RocketPy 1.13 (3 DOF), in ParachuteDescent.fmu with a near-instant fill (RocketPy's parachute
model: the drag area jumps at deployment), and in ParachuteDescent.fmu as designed (the paper's
filling law per reefed stage, over-inflation, the vehicle's own drag). The first two are the
same model and agree; the third is the point: the loads RocketPy cannot give.

    cargo xtask examples          # installs examples/requirements.txt, runs every example
    python examples/rocketpy_descent.py [--out target/rocketpy_descent]

Writes rocketpy_descent.csv (t and each run's altitude and total drag force), rocketpy_descent.png
(the three force histories around the openings, and the ground tracks) and rocketpy_descent.md,
the comparison (docs/rocketpy.md is this file)."""

import argparse
import csv
import math
import pathlib
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
DESCENT_FMU = ROOT / "target/fmu/ParachuteDescent.fmu"

G = 9.80665
M = 500.0
H0, V0 = 3000.0, (80.0, 0.0, -10.0)
LEVELS = [(0.0, 3.0, 0.0), (500.0, 8.0, 2.0), (1500.0, 12.0, 4.0), (3000.0, 15.0, 6.0)]
H_TRIGGER, LAG, DROGUE_AT = 1500.0, 1.0, 1.0
CUTS, RATIOS = (3.0, 6.0), (0.1, 0.3)
SAMPLING = 100.0  # Hz, RocketPy's trigger checks
OUT = ["time", "h", "x", "y", "rho", "drogue_F_D", "main_F_D", "drogue_F_max", "main_F_max_1",
       "main_F_max_2", "main_F_max_3", "t_td", "x_td", "y_td", "v_td", "drogue_CDA0", "main_CDA0"]


def fmu_run(instant, fmu=DESCENT_FMU):
    """ParachuteDescent from its start values (the reference descent); `instant`: RocketPy's
    model (n = 0.01, a fill of 1e-4 s; no over-inflation; no drag of the vehicle's own)."""
    from fmpy import simulate_fmu
    start = {}
    if instant:
        start = {"CDA_v": 0.0, "main_Cx": 1.0, "main_t_x": 0.0}
        for c in ("drogue_", "main_"):
            start.update({c + "use_n": True, c + "n_user": 0.01})
    return simulate_fmu(str(fmu), start_values=start, stop_time=400.0, output_interval=0.01,
                        output=OUT)


def after(seconds, armed=lambda h: True):
    """A RocketPy trigger that fires `seconds` after its condition first holds: RocketPy's
    triggers see no time, so the samples (SAMPLING a second) are counted."""
    state = {"n": None}

    def trigger(p, h, y):
        if state["n"] is None:
            state["n"] = 0 if armed(h) else None
            return False
        state["n"] += 1
        return state["n"] >= round(seconds * SAMPLING)
    return trigger


def rocketpy_run(drogue_CDA0, main_CDA0):
    """The same descent in RocketPy 1.13, 3 DOF: a point mass of M released at H0 with V0, the
    standard atmosphere, the same wind levels, and for each stage a parachute of the stage's
    full drag area (no added mass of the canopy, no Earth rotation: the FMU has neither)."""
    from rocketpy import Environment, Flight, Parachute, PointMassMotor, PointMassRocket
    env = Environment(gravity=G, elevation=0.0)
    top = LEVELS[-1]
    env.set_atmospheric_model(type="custom_atmosphere", pressure=None, temperature=None,
                              wind_u=[(h, e) for h, e, _ in LEVELS] + [(8e4, top[1])],
                              wind_v=[(h, n) for h, _, n in LEVELS] + [(8e4, top[2])])
    env.earth_rotation_vector = [0.0, 0.0, 0.0]
    motor = PointMassMotor(thrust_source=1e-9, dry_mass=0.0, propellant_initial_mass=1e-9,
                           burn_time=1e-3)
    rocket = PointMassRocket(radius=0.5, mass=M, center_of_mass_without_motor=0.0,
                             power_off_drag=0.0, power_on_drag=0.0)
    rocket.add_motor(motor, position=0.0)
    below = lambda h: h < H_TRIGGER
    stages = [("drogue", drogue_CDA0, after(DROGUE_AT))]
    ends = (0.0,) + CUTS
    for k, ratio in enumerate(RATIOS + (1.0,)):
        stages.append((f"main {k + 1}", ratio * main_CDA0, after(LAG + ends[k], below)))
    for name, cd_s, trigger in stages:
        rocket.add_parachute(name, cd_s=cd_s, trigger=trigger, sampling_rate=SAMPLING, lag=0.0,
                             radius=1.0, height=0.0)
    start = [0.0, 0.0, 0.0, H0, *V0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    t0 = time.perf_counter()
    f = Flight(rocket=rocket, environment=env, rail_length=1.0, initial_solution=start,
               simulation_mode="3 DOF", max_time=600, rtol=1e-9, atol=1e-9)
    seconds = time.perf_counter() - t0
    return f, stages, seconds


def rocketpy_peaks(f, stages):
    """Each stage's peak drag force: at its deployment (the drag area jumps, the speed is
    continuous), 0.5*rho*(CDA)*|v - w|^2 there."""
    events = {p.name: t for t, p in f.parachute_events}
    peaks = []
    for name, cd_s, _ in stages:
        t = events[name]
        z = f.z(t)
        u = (f.vx(t) - f.env.wind_velocity_x(z), f.vy(t) - f.env.wind_velocity_y(z), f.vz(t))
        peaks.append(0.5 * f.env.density(z) * cd_s * sum(c * c for c in u))
    return peaks, events


def table(rp, rp_peaks, instant, designed, seconds):
    """The comparison, as Markdown."""
    last = lambda r, k: float(r[k][-1])
    v = math.sqrt(rp.vx(rp.t_final) ** 2 + rp.vy(rp.t_final) ** 2 + rp.vz(rp.t_final) ** 2)
    rows = [
        ("touchdown t [s]", rp.t_final, "t_td"),
        ("touchdown x (east) [m]", rp.x(rp.t_final), "x_td"),
        ("touchdown y (north) [m]", rp.y(rp.t_final), "y_td"),
        ("touchdown speed [m/s]", v, "v_td"),
        ("drogue peak [kN]", rp_peaks[0] / 1e3, "drogue_F_max"),
        ("main stage 1 peak [kN]", rp_peaks[1] / 1e3, "main_F_max_1"),
        ("main stage 2 peak [kN]", rp_peaks[2] / 1e3, "main_F_max_2"),
        ("main stage 3 peak [kN]", rp_peaks[3] / 1e3, "main_F_max_3"),
    ]
    out = ["| quantity | RocketPy 1.13 | FMU, near-instant fill | difference | FMU as designed |",
           "|---|---:|---:|---:|---:|"]
    for name, r, key in rows:
        scale = 1e3 if "kN" in name else 1.0
        a, b = last(instant, key) / scale, last(designed, key) / scale
        out.append(f"| {name} | {r:.4g} | {a:.4g} | {100 * (a / r - 1):+.2f} % | {b:.4g} |")
    return "\n".join(out)


def plot(rp, instant, designed, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(13, 4.5))
    t_main = float(designed["time"][designed["main_F_D"] > 0][0])
    for r, label in [(instant, "FMU, near-instant fill (RocketPy's model)"),
                     (designed, "FMU as designed (filling law, over-inflation)")]:
        keep = (r["time"] > t_main - 2) & (r["time"] < t_main + 12)
        ax[0].plot(r["time"][keep], (r["drogue_F_D"] + r["main_F_D"])[keep] / 1e3, label=label)
        ax[1].plot(r["x"], r["y"], label=label)
    ax[1].plot([rp.x(t) for t in rp.time], [rp.y(t) for t in rp.time], "--", label="RocketPy 1.13")
    ax[0].set(xlabel="t [s]", ylabel="canopy drag force [kN]", title="the main's opening")
    ax[1].set(xlabel="x east [m]", ylabel="y north [m]", title="ground track")
    for a in ax:
        a.grid(True)
        a.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", default=str(DESCENT_FMU))
    ap.add_argument("--out", default=str(ROOT / "target/rocketpy_descent"))
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    instant, designed = fmu_run(True, a.fmu), fmu_run(False, a.fmu)
    rp, stages, seconds = rocketpy_run(float(instant["drogue_CDA0"][-1]),
                                       float(instant["main_CDA0"][-1]))
    peaks, events = rocketpy_peaks(rp, stages)
    keys = ["drogue_F_max", "main_F_max_1", "main_F_max_2", "main_F_max_3"]
    share = [float(designed[k][-1] / instant[k][-1]) for k in keys]
    moved = math.hypot(float(designed["x_td"][-1] - instant["x_td"][-1]),
                       float(designed["y_td"][-1] - instant["y_td"][-1]))
    travelled = math.hypot(float(instant["x_td"][-1]), float(instant["y_td"][-1]))
    md = (ROOT / "examples/rocketpy_descent.md").read_text().format(
        table=table(rp, peaks, instant, designed, seconds), t_main=events["main 1"],
        rho_rocketpy=float(rp.env.density(H0)), rho_fmu=float(instant["rho"][0]),
        share_lo=min(share), share_hi=max(share), share_main=max(share[1:]), moved=moved,
        moved_pct=100 * moved / travelled)
    (out / "rocketpy_descent.md").write_text(md)
    with open(out / "rocketpy_descent.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "h_instant", "F_instant", "h_designed", "F_designed"])
        n = min(len(instant), len(designed))
        for k in range(n):
            w.writerow([instant["time"][k], instant["h"][k],
                        instant["drogue_F_D"][k] + instant["main_F_D"][k], designed["h"][k],
                        designed["drogue_F_D"][k] + designed["main_F_D"][k]])
    plot(rp, instant, designed, out / "rocketpy_descent.png")
    print(table(rp, peaks, instant, designed, seconds))
    print(f"RocketPy's flight took {seconds:.2f} s; wrote {out}/rocketpy_descent.md, .csv, .png")


if __name__ == "__main__":
    main()

"""The summary as Markdown and JSON, and the PNGs: the landing footprint with its ellipses,
and each stage's peak-load exceedance curve."""

import json
import math

import numpy as np

from .summary import LEVELS


def write(out, study, s, cols):
    (out / "summary.json").write_text(json.dumps(s, indent=1) + "\n")
    (out / "summary.md").write_text(markdown(study, s))
    footprint_png(out / "footprint.png", study, s, cols)
    exceedance_png(out / "exceedance.png", study, s, cols)


def markdown(study, s):
    lines = [f"# Dispersion: {study.name}", "",
             f"{s['samples']} samples (seed {study.seed}) of {study.fmu.name}; "
             f"{s['ok']} reached the touchdown; "
             + ", ".join(f"{k}: {v}" for k, v in s["status"].items()) + ".", ""]
    heads = " | ".join(f"P{p:g}" for p in LEVELS)
    lines += ["## Peak load per canopy and stage [kN]", "",
              f"| canopy | stage | samples | left out | {heads} |",
              "|---|---:|---:|---:|" + "---:|" * len(LEVELS)]
    for c, per in s["stages"].items():
        for k, st in sorted(per.items()):
            vals = " | ".join(f"{v / 1e3:.3f}" for v in st["F_max"].values())
            lines.append(f"| {c} | {k} | {st['n']} | {st['left_out']} | {vals} |")
    if s.get("touchdown_speed"):
        lines += ["", "## Touchdown speed [m/s]", "", f"| {heads} |", "|" + "---:|" * len(LEVELS),
                  "| " + " | ".join(f"{v:.3f}" for v in s["touchdown_speed"].values()) + " |"]
    f = s.get("footprint")
    if f:
        (e, n), cov = f["mean"], f["cov"]
        lines += ["", "## Landing footprint (east x_td, north y_td from the release point)", "",
                  f"Mean ({e:.1f}, {n:.1f}) m; covariance (ddof 1) [[{cov[0][0]:.1f}, "
                  f"{cov[0][1]:.1f}], [{cov[1][0]:.1f}, {cov[1][1]:.1f}]] m2.", "",
                  "| ellipse | semi-major [m] | semi-minor [m] | major axis azimuth [deg from north, clockwise] | inside | bivariate normal |",
                  "|---|---:|---:|---:|---:|---:|"]
        for el in f["ellipses"]:
            lines.append(f"| {el['sigma']} sigma | {el['semi_major']:.1f} | {el['semi_minor']:.1f} | "
                         f"{el['azimuth_deg']:.1f} | {100 * el['inside']:.1f} % | "
                         f"{100 * el['normal_inside']:.1f} % |")
    if s["refusals"]:
        lines += ["", "## Samples not ok (grouped by message, the first of each)", "",
                  "| count | message |", "|---:|---|"]
        lines += [f"| {r['count']} | {r['message']} |" for r in s["refusals"]]
    return "\n".join(lines) + "\n"


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def footprint_png(path, study, s, cols):
    f = s.get("footprint")
    if not f:
        return
    plt = _plt()
    ok = np.asarray(cols["status"]) == "ok"
    x, y = np.asarray(cols["x_td"])[ok], np.asarray(cols["y_td"])[ok]
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.scatter(x, y, s=2, alpha=0.4, lw=0, label=f"touchdown ({ok.sum()} samples)")
    lam, vec = np.linalg.eigh(np.array(f["cov"]))
    t = np.linspace(0, 2 * math.pi, 200)
    for el in f["ellipses"]:
        k = el["sigma"]
        pts = vec @ np.vstack([k * math.sqrt(lam[0]) * np.cos(t), k * math.sqrt(lam[1]) * np.sin(t)])
        ax.plot(f["mean"][0] + pts[0], f["mean"][1] + pts[1], lw=1.2,
                label=f"{k} sigma: {100 * el['inside']:.1f} % inside (normal {100 * el['normal_inside']:.1f} %)")
    ax.plot(*f["mean"], "k+", ms=10, label="mean")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("east of the release point [m]")
    ax.set_ylabel("north of the release point [m]")
    ax.set_title(f"{study.name}: landing footprint", fontsize=10)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)


def exceedance_png(path, study, s, cols):
    plt = _plt()
    ok = np.asarray(cols["status"]) == "ok"
    fig, ax = plt.subplots(figsize=(8, 5))
    for c, per in s["stages"].items():
        for k, st in sorted(per.items()):
            reached = ok & (np.asarray(cols[f"{c}_stage"]) >= k if f"{c}_stage" in cols else True)
            F = np.sort(np.asarray(cols[f"{c}_F_max_{k}"])[reached]) / 1e3
            p = 1.0 - np.arange(len(F)) / len(F)
            ax.step(F, p, where="post", label=f"{c} stage {k} ({len(F)})")
    ax.set_yscale("log")
    ax.set_xlabel("peak load of the stage F_max [kN]")
    ax.set_ylabel("fraction of samples at or above")
    ax.axhline(1 - 0.99865, color="k", lw=0.6, ls=":", label="P99.865")
    ax.set_title(f"{study.name}: peak-load exceedance", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)

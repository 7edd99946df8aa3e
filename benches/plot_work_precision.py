"""Work-precision plot for docs/performance.md: relative error of F_max and x_steady against the
cost of a 10 s run, for the paper's fixed-step method and for the FMU.

usage: plot_work_precision.py CSV PNG
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = list(csv.DictReader(open(sys.argv[1])))
floor = 1e-16  # an error of exactly 0 is drawn at the bottom of the axis
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2), sharey=True)
for ax, key, title in zip(axes, ["err_F_max", "err_x_steady"], ["F_max", "x_steady"]):
    for method, style, label in [
        ("euler", "o-", "paper's method (Euler, dt = 1e-2 ... 1e-5 s)"),
        ("fmu", "s-", "FMU, h = 1e-3 s (tolerance 1e-4 ... 1e-12)"),
    ]:
        pts = [r for r in rows if r["method"] == method]
        cost = [float(r["cost_ns"]) * 1e-6 for r in pts]
        err = [max(float(r[key]), floor) for r in pts]
        ax.loglog(cost, err, style, label=label)
        for c, e, r in zip(cost, err, pts):
            ax.annotate(r["setting"], (c, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_title(f"relative error of {title}")
    ax.set_xlabel("time per 10 s run [ms]")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_ylabel("relative error against the RK4 reference")
axes[0].legend(fontsize=8, loc="center left")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110, metadata={"Software": None})
print(f"wrote {sys.argv[2]}")

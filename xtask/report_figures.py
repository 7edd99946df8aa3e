"""Figures of the validation report (called by `cargo xtask report`): Figures 2-7 of the seed
paper regenerated from the FMU's output, and the section IV validation runs.

usage: report_figures.py REPORT_DIR   (reads REPORT_DIR/data/*.csv, writes REPORT_DIR/*.png)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out = sys.argv[1]
CASES = {2: (100, 100), 4: (1500, 100), 5: (100, 50), 6: (100, 152), 7: (50, 100)}


def read(name):
    with open(os.path.join(out, "data", name)) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    cols = list(zip(*[[float(v) for v in r] for r in body]))
    return header[1:], cols[0], cols[1:]


def save(fig, name):
    fig.tight_layout()
    # no metadata: the PNG bytes depend only on the data and the pinned matplotlib
    fig.savefig(os.path.join(out, name), dpi=90, metadata={"Software": None})
    plt.close(fig)


def group_figure(fig_no, csv_name, ylabel, title):
    names, t, series = read(csv_name)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, beta, label in zip(axes, ["1", "2"], ["slotted and cross (beta = 1)", "solid textile (beta = 2)"]):
        for name, ys in zip(names, series):
            canopy, b = name.split("|")
            if b.rstrip(".0") == beta.rstrip(".0") or float(b) == float(beta):
                ax.plot(t, ys, lw=1.2, label=canopy)
        ax.set_title(f"{chr(ord('a') + int(beta) - 1)}) {label}")
        ax.set_xlabel("time since line stretch [s]")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    axes[0].set_ylabel(ylabel)
    fig.suptitle(title)
    save(fig, f"fig{fig_no}.png")


for fig_no, (m, V0) in CASES.items():
    group_figure(fig_no, f"fig{fig_no}.csv", "velocity V [m/s]",
                 f"Fig. {fig_no}: velocity against time, m = {m} kg, V0 = {V0} m/s (FMU)")
group_figure(3, "fig3.csv", "acceleration dV/dt [m/s2]",
             "Fig. 3: acceleration against time, m = 100 kg, V0 = 100 m/s (FMU)")

names, t, series = read("validation.csv")
fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for ax, keep, title in [
    (axes[0], lambda n: n.startswith("Garrard"), "Garrard: 11.5 m conical, 158 kg, from 61 m/s"),
    (axes[1], lambda n: n.startswith("Strickland"), "Strickland and Macha: 3 m ringslot, 13.6 kg, from 76.4 m/s"),
]:
    for name, ys in zip(names, series):
        if keep(name):
            ax.plot(t, ys, lw=1.4, label=name)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel("time since line stretch [s]")
    ax.set_ylabel("velocity V [m/s]")
    ax.set_xscale("log")
    ax.set_xlim(left=t[1])
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
save(fig, "validation.png")
print(f"wrote the figures in {out}")

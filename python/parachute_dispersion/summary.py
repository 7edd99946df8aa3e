"""The summary of a study's rows: per canopy and stage the peak-load percentiles, the
touchdown speed's, and the landing footprint with its 1, 2 and 3 sigma ellipses."""

import math
import re

import numpy as np

# P50, P90, P99 and P99.865 (the normal's 3 sigma, one-sided)
LEVELS = (50.0, 90.0, 99.0, 99.865)
SIGMAS = (1, 2, 3)
NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")
STAGE = re.compile(r"^(?P<canopy>\w+?)_F_max_(?P<stage>\d+)$")


def percentiles(x):
    """LEVELS of `x` by linear interpolation between order statistics (numpy's 'linear':
    order statistic (n - 1)·p/100, zero-based); None for no values."""
    x = np.asarray(x, dtype=float)
    if x.size == 0:
        return None
    return {f"P{p:g}": float(v) for p, v in zip(LEVELS, np.percentile(x, LEVELS, method="linear"))}


def normal_inside(k):
    """A bivariate normal's probability inside its k-sigma ellipse: 1 - exp(-k²/2)."""
    return 1.0 - math.exp(-0.5 * k * k)


def footprint(east, north):
    """Mean, covariance (ddof 1) and the k-sigma ellipses of points (east, north) [m]: each
    ellipse's semi-axes [m], its major axis's azimuth [deg clockwise from north, 0..180) and
    the fraction of the points inside it (Mahalanobis distance <= k)."""
    p = np.column_stack([east, north]).astype(float)
    mean = p.mean(axis=0)
    cov = np.cov(p, rowvar=False, ddof=1)
    lam, vec = np.linalg.eigh(cov)  # ascending
    major = vec[:, 1]
    azimuth = math.degrees(math.atan2(major[0], major[1])) % 180.0
    d = p - mean
    m2 = np.einsum("ij,jk,ik->i", d, np.linalg.inv(cov), d)
    ellipses = [{"sigma": k, "semi_major": k * math.sqrt(lam[1]), "semi_minor": k * math.sqrt(lam[0]),
                 "azimuth_deg": azimuth, "inside": float(np.mean(m2 <= k * k)),
                 "normal_inside": normal_inside(k)} for k in SIGMAS]
    return {"n": len(p), "mean": mean.tolist(), "cov": cov.tolist(), "ellipses": ellipses}


def stages(cols, ok):
    """{canopy: {stage: ...}}: the peak-load percentiles of the samples that reached the
    stage (its `<canopy>_stage` output at the end at least that stage), and how many were
    left out."""
    out = {}
    for name in cols:
        m = STAGE.match(name)
        if not m:
            continue
        c, k = m.group("canopy"), int(m.group("stage"))
        reached = ok & (np.asarray(cols[f"{c}_stage"]) >= k if f"{c}_stage" in cols
                        else np.asarray(cols[name]) > 0)
        if not reached.any():
            continue
        out.setdefault(c, {})[k] = {"n": int(reached.sum()), "left_out": int((~reached).sum()),
                                    "F_max": percentiles(np.asarray(cols[name])[reached])}
    return out


def summarize(cols):
    """The summary of the columns of every row (a dict of arrays)."""
    status = np.asarray(cols["status"])
    ok = status == "ok"
    s = {"samples": int(len(status)), "ok": int(ok.sum()),
         "status": {str(k): int(v) for k, v in zip(*np.unique(status, return_counts=True))},
         "refusals": _refusals(status, cols["message"]),
         "stages": stages(cols, ok)}
    if "v_td" in cols:
        s["touchdown_speed"] = percentiles(np.asarray(cols["v_td"])[ok])
    if "x_td" in cols and "y_td" in cols and ok.sum() >= 3:
        s["footprint"] = footprint(np.asarray(cols["x_td"])[ok], np.asarray(cols["y_td"])[ok])
    return s


def _refusals(status, message):
    """The samples not ok grouped by their message with its numbers blanked (the values a
    message quotes differ from sample to sample): the five largest groups, each with its
    count and its first sample's message."""
    groups = {}
    for i, (st, m) in enumerate(zip(status, message)):
        if st != "ok":
            g = groups.setdefault(NUMBER.sub("#", str(m)), {"message": str(m), "first": i, "count": 0})
            g["count"] += 1
    top = sorted(groups.values(), key=lambda g: (-g["count"], g["first"]))[:5]
    return [{"message": g["message"], "count": g["count"]} for g in top]

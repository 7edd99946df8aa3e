"""Both FMI 3.0 FMUs in OMSimulator, Co-Simulation and Model Exchange, against fmpy.

A local check, not a CI stage: OMSimulator does not install from a package registry (its PyPI
package downloads binaries). Build it from source (OpenModelica/OMSimulator, checked at 2940ef11,
whose FMI 3.0 Model Exchange needs SUNDIALS 7: build LLNL/sundials v7.2.1 with CMake and point
OMSimulator's 3rdParty cvode/kinsol targets at it), then:

    LD_LIBRARY_PATH=<sundials>/lib .venv/bin/python tests/local/omsimulator.py \
        <install>/lib/x86_64-linux-gnu/libOMSimulator.so target/fmu/3.0/*.fmu

Each FMU runs with its defaults and with two reefed stages (cuts at 1.234 s and 2.345 s), to 5 s
with outputs every 0.01 s:
- Co-Simulation (OMSimulator's weakly coupled system, a fixed step of 0.01 s; it passes its
  tolerance 1e-4, which the FMU does not use) must equal fmpy's Co-Simulation to the 12
  significant digits OMSimulator's result file prints (relative 1e-11 of each variable's
  largest magnitude).
- Model Exchange (OMSimulator's strongly coupled system with its CVODE, against fmpy's CVode,
  at relative tolerances 1e-6, 1e-8 and 1e-10): neither integrator bounds its global error by
  its tolerance, so what the check requires is that both converge to the same answer, the
  FMU's own Co-Simulation (closed forms and its 1e-12 integration): each host's largest
  deviation from it falls as the tolerance falls, and is below 1e-7 at 1e-10.
At an event instant the result files hold the values before and after; the values after are
compared.
"""

import ast
import csv
import ctypes
import os
import subprocess
import sys

import numpy as np
from fmpy import read_model_description, simulate_fmu

STOP, DT = 5.0, 0.01
REEFED = {"reef_stages": 2, "reef_time_1": 1.234, "reef_time_2": 2.345}
PRINTED = 1e-11
TOLERANCES = (1e-6, 1e-8, 1e-10)
CONVERGED = 1e-7


def oms_child(lib, fmu, kind, tol, out, params):
    """One OMSimulator run through its C API (in a process of its own)."""
    L = ctypes.CDLL(lib)
    b = str.encode
    for f in ("oms_setReal", "oms_setTolerance", "oms_setFixedStepSize", "oms_setStopTime",
              "oms_setLoggingInterval"):
        getattr(L, f).argtypes = [ctypes.c_char_p, ctypes.c_double]
    L.oms_setVariableStepSize.argtypes = [ctypes.c_char_p] + [ctypes.c_double] * 3
    L.oms_setInteger.argtypes = [ctypes.c_char_p, ctypes.c_int]
    L.oms_setResultFile.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_int]

    def ok(status, what):
        if status != 0:
            sys.exit(f"OMSimulator {what}: status {status}")

    ok(L.oms_setTempDirectory(b(os.path.dirname(out))), "setTempDirectory")
    ok(L.oms_newModel(b"model"), "newModel")
    ok(L.oms_addSystem(b"model.root", 1 if kind == "cs" else 2), "addSystem")  # wc, sc
    ok(L.oms_addSubModel(b"model.root.u", b(fmu)), "addSubModel")
    ok(L.oms_setResultFile(b"model", b(out), 1), "setResultFile")
    ok(L.oms_setStopTime(b"model", STOP), "setStopTime")
    if kind == "cs":
        ok(L.oms_setFixedStepSize(b"model.root", DT), "setFixedStepSize")
    else:
        ok(L.oms_setTolerance(b"model.root", tol), "setTolerance")
        ok(L.oms_setVariableStepSize(b"model.root", 1e-6, 1e-12, DT), "setVariableStepSize")
    ok(L.oms_setLoggingInterval(b"model", DT), "setLoggingInterval")
    ok(L.oms_instantiate(b"model"), "instantiate")
    for name, value in params.items():
        cref = b("model.root.u." + name)
        if isinstance(value, int):
            ok(L.oms_setInteger(cref, value), name)
        else:
            ok(L.oms_setReal(cref, value), name)
    for step in ("initialize", "simulate", "terminate", "delete"):
        ok(getattr(L, "oms_" + step)(b"model"), step)


def after_events(times, columns):
    """The last row at each time (after an event), by time rounded to 1e-9 s."""
    last = {round(float(t), 9): i for i, t in enumerate(times)}
    keys = sorted(last)
    return keys, {n: np.asarray(c, float)[[last[k] for k in keys]] for n, c in columns.items()}


def oms(lib, fmu, kind, tol, params, workdir):
    out = os.path.join(workdir, f"{os.path.basename(fmu)}-{kind}-{tol:g}-{len(params)}.csv")
    args = [sys.executable, __file__, "--child", lib, fmu, kind, repr(tol), out, repr(params)]
    subprocess.run(args, check=True, capture_output=True)
    with open(out) as f:
        rows = list(csv.DictReader(f))
    cols = {k.split(".")[-1]: [float(r[k]) for r in rows] for k in rows[0] if k != "time"}
    return after_events([float(r["time"]) for r in rows], cols)


def fmpy(fmu, kind, tol, names, params):
    kw = {"relative_tolerance": tol} if kind == "ModelExchange" else {}
    r = simulate_fmu(fmu, stop_time=STOP, output_interval=DT, fmi_type=kind, output=names,
                     start_values=params, **kw)
    return after_events(r["time"], {n: r[n] for n in names})


def deviation(a, b):
    """The largest difference of `a` from `b` at their common instants, relative to each
    variable's largest magnitude in `b`, and the variable."""
    (ta, va), (tb, vb) = a, b
    common = sorted(set(ta) & set(tb))
    ia = [ta.index(t) for t in common]
    ib = [tb.index(t) for t in common]
    worst = (0.0, "")
    for n in sorted(set(va) & set(vb)):
        scale = max(1e-300, float(np.abs(vb[n]).max()))
        worst = max(worst, (float(np.abs(va[n][ia] - vb[n][ib]).max()) / scale, n))
    return worst


def check(lib, fmu, params, workdir):
    md = read_model_description(fmu)
    names = [v.name for v in md.modelVariables
             if v.type in ("Float64", "Int32", "Int64", "Boolean")
             and v.causality != "independent" and not v.name.startswith("der(")]
    case = f"{md.modelName}, {'reefed' if params else 'defaults'}"
    reference = fmpy(fmu, "CoSimulation", None, names, params)
    cs, var = deviation(oms(lib, fmu, "cs", 0.0, params, workdir), reference)
    print(f"{case}: Co-Simulation, OMSimulator against fmpy: {cs:.1e} ({var})")
    assert cs <= PRINTED, case
    previous = {"OMSimulator": np.inf, "fmpy": np.inf}
    for tol in TOLERANCES:
        runs = {"OMSimulator": oms(lib, fmu, "me", tol, params, workdir),
                "fmpy": fmpy(fmu, "ModelExchange", tol, names, params)}
        between = deviation(runs["OMSimulator"], runs["fmpy"])
        line = f"{case}: Model Exchange at {tol:g}: between the hosts {between[0]:.1e}"
        for host, run in runs.items():
            d, var = deviation(run, reference)
            line += f"; {host} from Co-Simulation {d:.1e} ({var})"
            # converges: falls with the tolerance, unless already at the printed digits
            assert d < previous[host] or d <= PRINTED, (case, host, tol)
            previous[host] = d
        print(line)
    assert max(previous.values()) < CONVERGED, case


def main():
    if sys.argv[1] == "--child":
        lib, fmu, kind, tol, out, params = sys.argv[2:]
        return oms_child(lib, fmu, kind, float(tol), out, ast.literal_eval(params))
    lib, fmus = sys.argv[1], sys.argv[2:]
    workdir = os.path.abspath(os.path.join("target", "omsimulator"))
    os.makedirs(workdir, exist_ok=True)
    for fmu in fmus:
        for params in ({}, REEFED):
            check(lib, os.path.abspath(fmu), params, workdir)
    print("OMSimulator agrees with fmpy")


if __name__ == "__main__":
    main()

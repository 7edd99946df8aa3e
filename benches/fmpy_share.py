"""The end-to-end Python picture for docs/performance.md: fmpy's simulate_fmu on the FMU (10 s,
output every 1e-3 s, outputs V, x, F_D), and how much of its wall time is spent inside the FMU.

Two measures of "inside the FMU":
- through ctypes: every fmi2 function fmpy calls is wrapped with a perf_counter_ns timer (so the
  share includes ctypes' argument conversion, which is Python's cost, and the timer itself);
- native: the same call sequence driven from Rust (benches/perf.rs, `fmu_10s_ns` in summary.json).

usage: fmpy_share.py FMU SUMMARY_JSON OUT_MD [--quick]
"""
import json
import statistics
import sys
import time

from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

fmu, summary_path, out_path = sys.argv[1:4]
quick = "--quick" in sys.argv
runs = 3 if quick else 15
native_ns = json.load(open(summary_path))["fmu_10s_ns"]

unzipped = extract(fmu)
md = read_model_description(unzipped)
kwargs = dict(
    fmi_type="CoSimulation",
    model_description=md,
    validate=False,
    stop_time=10.0,
    output_interval=1e-3,
    output=["V", "x", "F_D"],
)


def plain():
    t = time.perf_counter()
    result = simulate_fmu(unzipped, **kwargs)
    return time.perf_counter() - t, len(result)


def instrumented():
    slave = FMU2Slave(
        guid=md.guid,
        unzipDirectory=unzipped,
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName="share",
    )
    inside = [0, 0]
    for name, f in list(slave._functions.items()):

        def timed(*args, f=f):
            t = time.perf_counter_ns()
            r = f(*args)
            inside[0] += time.perf_counter_ns() - t
            inside[1] += 1
            return r

        timed.restype, timed.argtypes = f.restype, f.argtypes
        timed.argnames = getattr(f, "argnames", None)
        slave._functions[name] = timed
    t = time.perf_counter()
    slave.instantiate()
    simulate_fmu(unzipped, fmu_instance=slave, **kwargs)
    slave.freeInstance()
    return time.perf_counter() - t, inside[0] * 1e-9, inside[1]


plain()  # warm-up
walls = sorted(plain()[0] for _ in range(runs))
n_rows = plain()[1]
inst = [instrumented() for _ in range(runs)]
wall = statistics.median(walls)
wall_i = statistics.median(i[0] for i in inst)
inside = statistics.median(i[1] for i in inst)
calls = inst[0][2]
native = native_ns * 1e-9

with open(out_path, "w") as out:
    out.write("### fmpy end to end\n\n")
    out.write(
        f"`simulate_fmu` on Parachute.fmu (Co-Simulation, 10 s, output interval 1e-3 s, "
        f"outputs V, x, F_D: {n_rows} rows), median of {runs} runs.\n\n"
    )
    out.write("| measure | time | share of fmpy's wall time |\n|---|---:|---:|\n")
    out.write(f"| fmpy simulate_fmu, wall time | {wall * 1e3:.1f} ms | 100 % |\n")
    out.write(
        f"| inside the FMU's {calls} C calls, timed through ctypes (incl. ctypes argument "
        f"conversion; of an instrumented run of {wall_i * 1e3:.1f} ms) | {inside * 1e3:.2f} ms "
        f"| {100 * inside / wall_i:.1f} % |\n"
    )
    out.write(
        f"| the same call sequence driven natively from Rust (the FMU's own cost) | "
        f"{native * 1e3:.2f} ms | {100 * native / wall:.1f} % |\n\n"
    )
    out.write(
        "So nearly all of an fmpy run is Python: the loop, the recorder and ctypes. A sweep "
        "that needs speed should drive the FMU from compiled code, or run many fmpy processes.\n\n"
    )
print(f"fmpy: {wall * 1e3:.1f} ms per run; FMU share {100 * native / wall:.1f} % (native), "
      f"{100 * inside / wall_i:.1f} % (through ctypes)")

"""Parachute.fmu in a system-level co-simulation engine: Ecos (ecospy), issue 6.

- One FMU: Ecos's results equal fmpy's at the same instants.
- Two FMUs: Parachute's F_D drives the input F of a payload load cell built here with
  pythonfmu (tests/python/fmus/LoadCell.py); every step's transferred value is checked.
- The canopy is picked from Ecos through the Integer parameter canopy_no (Ecos does not
  register Enumerations, so `canopy` itself is not settable there).
"""

import ctypes
import os
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

# ecospy's libecosc.so needs libtbb.so.12, which the `tbb` wheel puts in <venv>/lib: load it
# globally before ecospy loads its library.
ctypes.CDLL(os.path.join(sys.prefix, "lib", "libtbb.so.12"), mode=ctypes.RTLD_GLOBAL)
from ecospy import EcosSimulation, EcosSimulationStructure, SimulationListener  # noqa: E402

OUT = ["V", "x", "F_D", "F_max", "t_O", "t_steady", "x_steady"]


class Recorder(SimulationListener):
    """Reads the named variables after every Ecos step."""

    def __init__(self, sim, names, ints=()):
        self.sim, self.names, self.ints, self.rows = sim, names, ints, []

    def post(self, info):
        row = {"time": info.time}
        row.update({n: self.sim.get_real(n) for n in self.names})
        row.update({n: self.sim.get_integer(n) for n in self.ints})
        self.rows.append(row)


def ecos_run(structure, h, stop, names, ints=(), parameters=None):
    # a parameter set must be in the structure before the simulation is made from it
    if parameters:
        assert structure.add_parameter_set("p", parameters)
    sim = EcosSimulation(structure=structure, step_size=h)
    rec = Recorder(sim, names, ints)
    sim.add_listener("recorder", rec)
    assert sim.init(parameter_set="p" if parameters else None)
    steps = round(stop / h)
    for _ in range(steps):
        sim.step()
    sim.terminate()
    sim.free()
    return rec.rows


def fmpy_run(fmu_path, h, stop, **start):
    return simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=stop, output_interval=h,
                        step_size=h, output=OUT, start_values=start)


def ecos_single(fmu_path, h, stop, parameters):
    ss = EcosSimulationStructure()
    ss.add_model("chute", fmu_path)
    rows = ecos_run(ss, h, stop, [f"chute::{n}" for n in OUT], parameters=parameters)
    ss.free()
    return rows


@pytest.mark.parametrize("canopy", [3, 8, 13])
def test_ecos_equals_fmpy_at_the_same_instants(fmu_path, canopy):
    h, stop, m = 0.01, 10.0, 150.0
    # canopy_no picks the canopy in Ecos; fmpy sets the Enumeration `canopy` itself.
    ecos = ecos_single(fmu_path, h, stop, {"chute::canopy_no": canopy, "chute::m": m})
    ref = fmpy_run(fmu_path, h, stop, canopy=canopy, m=m)
    assert len(ecos) == round(stop / h) == len(ref) - 1
    for k, row in enumerate(ecos, start=1):
        # Ecos accumulates t += h, fmpy computes t = k*h: the instants agree to rounding
        assert row["time"] == pytest.approx(ref["time"][k], abs=1e-12)
        for n in OUT:
            # Same FMU, same instants up to the rounding of t: measured, 74 % of the values
            # are bit-identical and the worst differs by 1.2e-14 relative (t differs by an
            # ulp); 1e-12 leaves room for that and nothing else.
            assert row[f"chute::{n}"] == pytest.approx(ref[n][k], rel=1e-12, abs=1e-9), (k, n)
    # the run reached steady descent, so every output was exercised
    assert ecos[-1]["chute::t_steady"] > 0


def test_canopy_no_in_ecos_changes_the_canopy(fmu_path):
    default = ecos_single(fmu_path, 0.05, 3.0, {"chute::m": 150.0})
    ringslot = ecos_single(fmu_path, 0.05, 3.0, {"chute::canopy_no": 8, "chute::m": 150.0})
    ref = fmpy_run(fmu_path, 0.05, 3.0, canopy=8, m=150.0)
    assert ringslot[-1]["chute::F_max"] == pytest.approx(ref["F_max"][-1], rel=1e-12)
    assert default[-1]["chute::F_max"] != pytest.approx(ringslot[-1]["chute::F_max"], rel=1e-3)


def test_parachute_drives_a_load_cell_fmu(fmu_path, load_cell):
    """Two FMUs: chute::F_D -> cell::F. The load cell echoes the force it saw in its last
    doStep (F_seen, at t_seen) and computes the drag over weight n = F/(m*g)."""
    h, stop, m, g = 0.02, 8.0, 150.0, 9.81
    ss = EcosSimulationStructure()
    ss.add_model("chute", fmu_path)
    ss.add_model("cell", load_cell)
    ss.make_real_connection("chute::F_D", "cell::F")
    names = ["chute::F_D", "chute::F_max", "cell::F", "cell::F_seen", "cell::t_seen",
             "cell::n_load", "cell::F_peak"]
    rows = ecos_run(ss, h, stop, names, ints=["cell::steps"],
                    parameters={"chute::canopy_no": 5, "chute::m": m, "cell::m": m,
                                "cell::g": g})
    ss.free()
    ref = fmpy_run(fmu_path, h, stop, canopy=5, m=m)
    assert len(rows) == round(stop / h)
    for k, row in enumerate(rows):
        # after each step Ecos copies the output to the input: exactly, bit for bit
        assert row["cell::F"] == row["chute::F_D"], k
        assert row["chute::F_D"] == pytest.approx(ref["F_D"][k + 1], rel=1e-12, abs=1e-9)
        assert row["cell::steps"] == k + 1
        # the cell's doStep from t_k used the force of t_k, which is F_D at the end of step k-1
        # (0 before the first transfer)
        seen = rows[k - 1]["chute::F_D"] if k > 0 else 0.0
        assert row["cell::F_seen"] == seen, k
        assert row["cell::t_seen"] == pytest.approx(k * h, abs=1e-12)
        assert row["cell::n_load"] == pytest.approx(seen / (m * g), rel=1e-15), k
    # the cell's peak is the sampled maximum of the chute's force, which the chute's exact
    # running maximum F_max bounds from above
    sampled = max(r["chute::F_D"] for r in rows[:-1])
    assert rows[-1]["cell::F_peak"] == sampled
    assert sampled <= rows[-1]["chute::F_max"]
    assert sampled == pytest.approx(rows[-1]["chute::F_max"], rel=2e-2)
    assert np.isfinite([r["cell::n_load"] for r in rows]).all()


def test_ecos_runs_the_descent_to_touchdown_as_fmpy_does(descent_fmu):
    # ParachuteDescent ends Co-Simulation at the touchdown (fmi2Discard with fmi2Terminated);
    # Ecos, which does not ask, steps on and reads the outputs, which hold the touchdown
    h, stop = 1.0, 250.0
    names = ["h", "x", "y", "main_F_max_1", "main_F_max_3", "t_td", "x_td"]
    ss = EcosSimulationStructure()
    ss.add_model("d", descent_fmu)
    ecos = ecos_run(ss, h, stop, [f"d::{n}" for n in names])
    ss.free()
    ref = simulate_fmu(descent_fmu, fmi_type="CoSimulation", stop_time=stop, output_interval=h,
                       step_size=h, output=names)
    t_td = ref["t_td"][-1]
    assert ref["time"][-1] == t_td < stop  # fmpy stops there
    for row in ecos:
        k = min(round(row["time"] / h), len(ref) - 1)
        for n in names:
            # before the touchdown the same instants; from it on, the values at touchdown
            assert row[f"d::{n}"] == pytest.approx(ref[n][k], rel=1e-12, abs=1e-9), (row, n)
    assert ecos[-1]["d::t_td"] == t_td

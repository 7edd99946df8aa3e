"""ParachuteForce.fmu attached to a vehicle in co-simulation engines (issue 15).

The vehicle is tests/python/fmus/PointMass.py (pythonfmu), a 3-DoF point mass with z
downwards; its velocity drives the canopy's air-relative velocity (still air) and the
canopy's force drives it. A vertical drop with Table 2's first row (Ribbon, m = 100 kg,
V0 = 100 m/s) is then the paper's descent, which Parachute.fmu computes exactly: the loop
converges to it as the communication step h shrinks, at the order that explicit coupling
with held inputs has (1), and the error at h = 1e-4 follows from that order. Measured:
orders 1.00-1.02 for x_steady, t_steady and F_max; errors at h = 1e-4 of 1.9e-2 m, 9.7e-4 s
and 5.1 N.
"""

import ctypes
import math
import os
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu

ctypes.CDLL(os.path.join(sys.prefix, "lib", "libtbb.so.12"), mode=ctypes.RTLD_GLOBAL)
from ecospy import EcosSimulation, EcosSimulationStructure, SimulationListener  # noqa: E402

M, G, RHO, SF = 100.0, 9.81, 1.2, 1.01
STOP = 8.0  # past the steady instant (about 4.2 s)
AXES = ("x", "y", "z")


def loop_structure(force_fmu, point_mass):
    ss = EcosSimulationStructure()
    ss.add_model("chute", force_fmu)
    ss.add_model("body", point_mass)
    for a in AXES:
        ss.make_real_connection(f"body::v_{a}", f"chute::v_{a}")
        ss.make_real_connection(f"chute::F_{a}", f"body::F_{a}")
    return ss


class Trace(SimulationListener):
    """(t, v_z, z) of the vehicle after every Ecos step."""

    def __init__(self, sim):
        self.sim, self.rows = sim, []

    def post(self, info):
        self.rows.append((info.time, self.sim.get_real("body::v_z"), self.sim.get_real("body::z")))


def ecos_loop(force_fmu, point_mass, h, parameters=None):
    ss = loop_structure(force_fmu, point_mass)
    assert ss.add_parameter_set("p", {"body::m": M, "chute::m": M, **(parameters or {})})
    sim = EcosSimulation(structure=ss, step_size=h)
    trace = Trace(sim)
    sim.add_listener("trace", trace)
    assert sim.init(parameter_set="p")
    for _ in range(round(STOP / h)):
        sim.step()
    out = {n: sim.get_real(f"chute::{n}") for n in ("F_max", "t_O", "t_f", "CDA0")}
    sim.terminate()
    sim.free()
    ss.free()
    return np.array(trace.rows), out


def steady(rows, t_f, V_t):
    """The steady instant and distance from the sampled trajectory: the first sample at or
    after t_f inside the band, the crossing of V = SF·V_t interpolated linearly (an O(h²)
    error, below the loop's O(h))."""
    t, v, z = rows.T
    inside = (t >= t_f) & (np.abs(v / V_t - 1) <= SF - 1)
    k = int(np.argmax(inside))
    assert inside[k] and k > 0
    s = (v[k - 1] - SF * V_t) / (v[k - 1] - v[k])
    return t[k - 1] + s * (t[k] - t[k - 1]), z[k - 1] + s * (z[k] - z[k - 1])


@pytest.fixture(scope="module")
def exact(fmu_path):
    r = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=STOP, output_interval=0.5,
                     output=["F_max", "t_O", "t_steady", "x_steady"])
    return {n: r[n][-1] for n in ("F_max", "t_O", "t_steady", "x_steady")}


def test_the_loop_in_ecos_converges_to_parachute_at_order_one(force_fmu, point_mass, exact):
    hs = [1e-2, 1e-3, 1e-4]
    err = {n: [] for n in ("x_steady", "t_steady", "F_max", "t_O")}
    for h in hs:
        rows, out = ecos_loop(force_fmu, point_mass, h)
        V_t = math.sqrt(2 * M * G / (RHO * out["CDA0"]))
        t_s, x_s = steady(rows, out["t_f"], V_t)
        got = {"x_steady": x_s, "t_steady": t_s, "F_max": out["F_max"], "t_O": out["t_O"]}
        for n in err:
            err[n].append(abs(got[n] - exact[n]))
        print(f"h {h:g}: " + ", ".join(f"{n} {got[n]:.12g} (error {err[n][-1]:.3e})"
                                       for n in err))
    # t_O sits on the communication grid: with held inputs F_D grows within every step (the
    # drag area grows, the speed is frozen), so each step's peak is at its end, and the
    # loop's peak is the grid point next to the exact one: within one step, whatever the order
    for h, e in zip(hs, err.pop("t_O")):
        assert e <= h, ("t_O", h, e)
    for n, e in err.items():
        orders = [math.log10(e[i] / e[i + 1]) for i in range(len(hs) - 1)]
        print(f"{n}: observed orders {orders}")
        # explicit (Jacobi or Gauss-Seidel) coupling with held inputs is first order; the
        # observed order between successive tenfold refinements is 1 within 0.2
        for p in orders:
            assert 0.8 <= p <= 1.2, (n, orders, e)
        # at order 1 the error at 1e-4 is a tenth of the error at 1e-3, up to the change of
        # the leading constant that the order tolerance admits (10^0.2 = 1.6)
        assert e[2] <= e[1] / 10 * 10 ** 0.2, (n, e)


def cosim_loop(force_fmu, point_mass, h):
    """The same loop in libcosim (the Open Simulation Platform's engine): its fixed-step
    algorithm, connections output -> input, the vehicle's (t, v_z, z) after every step."""
    from fmpy import read_model_description
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    vr = {p: {v.name: v.valueReference for v in read_model_description(p).modelVariables}
          for p in (force_fmu, point_mass)}
    # libcosim turns every FMU log category on and prints it at trace level
    log_output_level(CosimLogLevel.WARNING)
    ns = round(h * 1e9)  # libcosim counts time in nanoseconds
    ex = CosimExecution.from_step_size(step_size=ns)
    chute = ex.add_local_slave(CosimLocalSlave(fmu_path=force_fmu, instance_name="chute"))
    body = ex.add_local_slave(CosimLocalSlave(fmu_path=point_mass, instance_name="body"))
    for a in AXES:
        # the C status: 0 for success
        assert ex.connect_real_variables(body, vr[point_mass][f"v_{a}"], chute,
                                         vr[force_fmu][f"v_{a}"]) == 0
        assert ex.connect_real_variables(chute, vr[force_fmu][f"F_{a}"], body,
                                         vr[point_mass][f"F_{a}"]) == 0
    assert ex.real_initial_value(body, vr[point_mass]["m"], M)
    assert ex.real_initial_value(chute, vr[force_fmu]["m"], M)
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    rows = []
    body_vrs = [vr[point_mass]["v_z"], vr[point_mass]["z"]]
    for k in range(1, round(STOP / h) + 1):
        assert ex.step()
        v_z, z = obs.last_real_values(body, body_vrs)
        rows.append((k * h, v_z, z))
    names = ("F_max", "t_O", "t_f", "CDA0")
    vals = obs.last_real_values(chute, [vr[force_fmu][n] for n in names])
    return np.array(rows), dict(zip(names, vals))


def test_libcosim_runs_the_same_loop_as_ecos(force_fmu, point_mass):
    h = 1e-3
    ecos_rows, ecos = ecos_loop(force_fmu, point_mass, h)
    osp_rows, osp = cosim_loop(force_fmu, point_mass, h)
    assert len(osp_rows) == len(ecos_rows)
    # the same coupling (outputs of t_k feed the steps from t_k) and the same FMUs: equal but
    # for the engines' time arithmetic (Ecos adds h, libcosim counts nanoseconds), which moves
    # the canopy's t by ulps; measured 1e-15 relative, bound 1e-12
    for n in ecos:
        assert osp[n] == pytest.approx(ecos[n], rel=1e-12), n
    np.testing.assert_allclose(osp_rows[:, 1:], ecos_rows[:, 1:], rtol=1e-12)


def write(force_fmu, point_mass, tmp_path_factory, name):
    from ssp import write_ssp

    path = tmp_path_factory.mktemp("ssp") / f"ChuteOnVehicle-{name}.ssp"
    return str(write_ssp(force_fmu, point_mass, path, name))


@pytest.fixture(scope="module")
def ssp(force_fmu, point_mass, tmp_path_factory):
    return write(force_fmu, point_mass, tmp_path_factory, "drop")


@pytest.fixture(scope="module")
def reefed_ssp(force_fmu, point_mass, tmp_path_factory):
    return write(force_fmu, point_mass, tmp_path_factory, "reefed")


def parameter_set(ssp):
    """The archive's parameter set as fmpy's SSP master takes it: both components' .ssv
    files, names qualified by the component."""
    from fmpy.ssp.ssd import read_ssv
    from ssp import qualified

    sets = [qualified(read_ssv(ssp, resource=f"resources/{c}.ssv"), c) for c in ("chute", "body")]
    sets[0].parameters += sets[1].parameters
    return sets[0]


@pytest.mark.parametrize("name", ["drop", "reefed"])
def test_the_ssp_archive_is_valid_ssp_1_0(name, request):
    from fmpy.ssp.ssd import read_ssd, read_ssv
    from ssp import PARAMETER_SETS

    ssp = request.getfixturevalue({"drop": "ssp", "reefed": "reefed_ssp"}[name])
    # fmpy validates against the SSP 1.0 schemas it bundles (SystemStructureDescription.xsd,
    # SystemStructureParameterValues.xsd) and raises on any violation
    ssd = read_ssd(ssp, validate=True)
    assert [c.name for c in ssd.system.elements] == ["chute", "body"]
    assert len(ssd.system.connections) == 6
    for c in ("chute", "body"):
        ps = read_ssv(ssp, resource=f"resources/{c}.ssv", validate=True)
        assert ps.name == name
    assert {p.name: (p.type, float(p.value)) for p in parameter_set(ssp).parameters} == {
        n: ("Integer" if isinstance(v, int) else "Real", v) for n, v in PARAMETER_SETS[name].items()}


def test_fmpy_and_ecos_simulate_the_ssp_and_converge_to_parachute(ssp, exact):
    """fmpy's SSP master sets every connection to 0 for the first step, so the canopy sees
    no airspeed then and stretches one step late (it waits for airflow): one more O(h)
    term. Both masters converge to Parachute's F_max at order 1 (Ecos as in the structure
    built by hand above)."""
    from fmpy.ssp.simulation import simulate_ssp

    ps = parameter_set(ssp)
    err = {"fmpy": [], "ecos": []}
    for h in (1e-3, 1e-4):
        r = simulate_ssp(ssp, stop_time=STOP, step_size=h, parameter_set=ps)
        err["fmpy"].append(abs(r["chute.F_max"][-1] - exact["F_max"]))
        sim = EcosSimulation(step_size=h, ssp_path=ssp)
        assert sim.init(parameter_set="drop")
        for _ in range(round(STOP / h)):
            sim.step()
        err["ecos"].append(abs(sim.get_real("chute::F_max") - exact["F_max"]))
        assert sim.get_real("body::v_z") == pytest.approx(10.0, rel=1e-5)
        sim.terminate()
        sim.free()
    for master, e in err.items():
        order = math.log10(e[0] / e[1])
        assert 0.8 <= order <= 1.2, (master, e, order)


def test_the_reefed_parameter_set_converges_to_parachute_stage_by_stage(reefed_ssp, fmu_path):
    """The SSP's second parameter set opens the canopy through two reefed stages; in fmpy's
    SSP master and in Ecos every stage's peak converges to Parachute.fmu's with the same
    stages, at order 1 as the unreefed loop does (the cut times count from line stretch, so
    fmpy's one-step-late stretch is again an O(h) term)."""
    from fmpy.ssp.simulation import simulate_ssp
    from ssp import part

    ssp, design = reefed_ssp, part("reefed", "chute")
    peaks = [f"F_max_{k}" for k in (1, 2, 3)]
    r = simulate_fmu(fmu_path, fmi_type="CoSimulation", stop_time=STOP, output_interval=0.5,
                     start_values=design, output=peaks)
    exact = {n: r[n][-1] for n in peaks}
    assert exact["F_max_1"] < exact["F_max_2"] and exact["F_max_3"] > 0
    ps = parameter_set(ssp)
    err = {"fmpy": [], "ecos": []}
    for h in (1e-3, 1e-4):
        r = simulate_ssp(ssp, stop_time=STOP, step_size=h, parameter_set=ps)
        err["fmpy"].append([abs(r[f"chute.{n}"][-1] - exact[n]) for n in peaks])
        sim = EcosSimulation(step_size=h, ssp_path=ssp)
        assert sim.init(parameter_set="reefed")
        for _ in range(round(STOP / h)):
            sim.step()
        err["ecos"].append([abs(sim.get_real(f"chute::{n}") - exact[n]) for n in peaks])
        assert sim.get_integer("chute::stage") == 3
        sim.terminate()
        sim.free()
    # the two-step estimate of an order-1 error c1·h + c2·h² is 1 + log10((1 + r)/(1 + r/10)),
    # r = c2·h/c1 at h = 1e-3: measured 1.00, 1.04 and 1.23 for the three stages in both
    # masters, so r is about 0.8 for the full canopy, whose stage starts 2.5 s after line
    # stretch; 1.3 allows r up to 1.3, a zeroth-order error (no convergence) gives 0
    for master, (e1, e2) in err.items():
        orders = [math.log10(a / b) for a, b in zip(e1, e2)]
        assert all(0.9 <= o <= 1.3 for o in orders), (master, e1, e2, orders)

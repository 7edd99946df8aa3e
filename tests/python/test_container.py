"""Parachute.fmu inside an fmpy FMU container (fmpy.container_fmu, the successor of
fmpy.fmucontainer in the pinned fmpy 0.3.32), issue 6: the container is built here, passes
fmpy's validation and, simulated by fmpy, gives the nested FMU's own results; a second
container connects Parachute's F_D to the pythonfmu load cell."""

import copy
import math
import pathlib

import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Configuration, Connection
from fmpy.model_description import (CoSimulation, DefaultExperiment, ModelDescription,
                                    ModelVariable, Unknown)
from fmpy.validation import validate_fmu

OUT = ["V", "x", "F_D", "F_max", "t_O", "x_steady"]
H = 0.01


def component(name, fmu_path):
    md = read_model_description(fmu_path)
    c = Component(name=name, filename=pathlib.Path(fmu_path), modelDescription=md)
    return c, {v.name: v for v in md.modelVariables}


def container_description(name, variables, outputs):
    return ModelDescription(
        fmiVersion="2.0",
        modelName=name,
        description=f"{name}: FMUs nested in an fmpy container FMU",
        instantiationToken="",
        defaultExperiment=DefaultExperiment(startTime="0", stopTime="8", stepSize=str(H)),
        coSimulation=CoSimulation(fixedInternalStepSize=H),
        modelVariables=variables,
        outputs=[Unknown(variable=v) for v in outputs],
        initialUnknowns=[Unknown(variable=v) for v in outputs],
    )


def time_variable():
    return ModelVariable(type="Real", variability="continuous", causality="independent",
                         name="time")


def build_container(fmu_path, work, filename):
    chute, inner = component("chute", fmu_path)
    variables = [time_variable()]
    mappings = {}

    def expose(name, **attrs):
        v = ModelVariable(type=inner[name].type if name != "canopy_no" else "Integer",
                          name=name, description=inner[name].description, **attrs)
        variables.append(v)
        mappings[v] = [(chute, inner[name])]
        return v

    # canopy_no: the container's variables are plain Integer/Real, like the tools it serves
    expose("canopy_no", causality="parameter", variability="fixed", start="8")
    expose("m", causality="parameter", variability="fixed", start="150.0")
    outputs = [expose(n, causality="output", variability=inner[n].variability,
                      initial="calculated") for n in OUT]
    container = container_description("ParachuteContainer", variables, outputs)
    config = Configuration(parallelDoStep=False, modelDescription=container, components=[chute],
                           connections=[], variableMappings=mappings)
    work.mkdir()
    create_container_fmu(config, work, filename)
    return filename


@pytest.fixture(scope="module")
def container(fmu_path, tmp_path_factory):
    d = tmp_path_factory.mktemp("container")
    return str(build_container(fmu_path, d / "work", d / "ParachuteContainer.fmu"))


def test_the_container_is_valid(container):
    assert validate_fmu(container) == []


@pytest.mark.parametrize("canopy", [8, 13])
def test_the_container_gives_the_nested_fmus_results(fmu_path, container, canopy):
    m = 150.0
    res = simulate_fmu(container, stop_time=8.0, output_interval=H,
                       start_values=dict(canopy_no=canopy, m=m))
    ref = simulate_fmu(fmu_path, stop_time=8.0, output_interval=H, output=OUT,
                       start_values=dict(canopy=canopy, m=m))
    assert len(res) == len(ref) == 801
    for n in OUT:
        for k in range(len(res)):
            assert res["time"][k] == pytest.approx(ref["time"][k], abs=1e-12)
            # the container steps its own clock (t += h): the instants agree to rounding,
            # and the values to 1e-12 relative (the same argument and measurement as in
            # test_ecospy.py)
            assert res[n][k] == pytest.approx(ref[n][k], rel=1e-12, abs=1e-9), (n, k)
    # the run reached steady descent, and the parameters arrived: a different canopy differs
    assert res["x_steady"][-1] > 0
    other = simulate_fmu(fmu_path, stop_time=8.0, output_interval=H, output=OUT,
                         start_values=dict(canopy=3, m=m))
    assert res["F_max"][-1] != pytest.approx(other["F_max"][-1], rel=1e-3)


def as_float64(v):
    """fmpy 0.3.32 writes a connection's type as the connector's own ("Real" for FMI 2), which
    its container binary rejects ("unknown variant `Real`"; variables are mapped to Float64,
    connections are not). The container's name for an FMI 2 Real is Float64."""
    v = copy.copy(v)
    v.type = "Float64"
    return v


def test_a_container_connects_parachute_to_a_load_cell(fmu_path, load_cell, tmp_path):
    chute, cv = component("chute", fmu_path)
    cell, lv = component("cell", load_cell)
    variables, mappings, outputs = [time_variable()], {}, []
    for name, comp, inner in [("F_D", chute, cv["F_D"]), ("F_seen", cell, lv["F_seen"]),
                              ("n_load", cell, lv["n_load"])]:
        v = ModelVariable(type="Real", variability="continuous", causality="output",
                          initial="calculated", name=name)
        variables.append(v)
        outputs.append(v)
        mappings[v] = [(comp, inner)]
    config = Configuration(
        parallelDoStep=False,
        modelDescription=container_description("ChuteAndLoadCell", variables, outputs),
        components=[chute, cell],
        connections=[Connection(chute, [as_float64(cv["F_D"])], cell, [as_float64(lv["F"])])],
        variableMappings=mappings)
    (tmp_path / "work").mkdir()
    fmu = tmp_path / "ChuteAndLoadCell.fmu"
    create_container_fmu(config, tmp_path / "work", fmu)
    assert validate_fmu(str(fmu)) == []
    res = simulate_fmu(str(fmu), stop_time=2.0, output_interval=H)
    ref = simulate_fmu(fmu_path, stop_time=2.0, output_interval=H, output=["F_D"])
    m, g = 100.0, 9.81  # both FMUs' defaults
    assert len(res) == len(ref) == 201
    for k in range(1, len(res)):
        assert res["F_D"][k] == pytest.approx(ref["F_D"][k], rel=1e-12, abs=1e-9)
        # the container passes F_D after each step; the cell's doStep from t_k saw F_D(t_k)
        assert res["F_seen"][k] == res["F_D"][k - 1], k
        assert res["n_load"][k] == pytest.approx(res["F_D"][k - 1] / (m * g), rel=1e-15), k


def loop_container(force_fmu, point_mass, h, path):
    """The loop of test_force.py inside one container FMU: body::v -> chute::v,
    chute::F -> body::F, with a fixed internal step h."""
    from test_force import AXES, M

    chute, cv = component("chute", force_fmu)
    body, bv = component("body", point_mass)
    variables, mappings, outputs = [time_variable()], {}, []
    for name, comp, inner in [("v_z", body, bv["v_z"]), ("z", body, bv["z"]),
                              ("F_max", chute, cv["F_max"]), ("t_O", chute, cv["t_O"])]:
        v = ModelVariable(type="Real", variability="continuous", causality="output",
                          initial="calculated", name=name)
        variables.append(v)
        outputs.append(v)
        mappings[v] = [(comp, inner)]
    for name, comp, inner in [("m_body", body, bv["m"]), ("m_chute", chute, cv["m"])]:
        v = ModelVariable(type="Real", variability="tunable" if comp is body else "fixed",
                          causality="parameter", start=str(M), name=name)
        variables.append(v)
        mappings[v] = [(comp, inner)]
    connections = []
    for a in AXES:
        connections.append(Connection(body, [as_float64(bv[f"v_{a}"])], chute,
                                      [as_float64(cv[f"v_{a}"])]))
        connections.append(Connection(chute, [as_float64(cv[f"F_{a}"])], body,
                                      [as_float64(bv[f"F_{a}"])]))
    md = container_description("ChuteOnVehicle", variables, outputs)
    md.coSimulation.fixedInternalStepSize = h
    config = Configuration(parallelDoStep=False, modelDescription=md,
                           components=[chute, body], connections=connections,
                           variableMappings=mappings)
    (path / "work").mkdir()
    fmu = path / "ChuteOnVehicle.fmu"
    create_container_fmu(config, path / "work", fmu)
    assert validate_fmu(str(fmu)) == []
    return str(fmu)


def test_a_container_closes_the_loop_of_parachute_force_and_a_vehicle(
        fmu_path, force_fmu, point_mass, tmp_path):
    """The container runs its components one after the other (the canopy sees the
    vehicle's current velocity), not as Ecos does (Jacobi): another first-order coupling.
    Its F_max converges to Parachute's at order 1 too (measured 1.00), and its error at
    h = 1e-3 is of the size of Ecos's (72 N against 51 N)."""
    exact = simulate_fmu(fmu_path, stop_time=8.0, output_interval=0.5,
                         output=["F_max"])["F_max"][-1]
    err = []
    for h in (1e-3, 1e-4):
        d = tmp_path / f"h{h:g}"
        d.mkdir()
        res = simulate_fmu(loop_container(force_fmu, point_mass, h, d), stop_time=8.0,
                           step_size=h, output_interval=0.5)
        err.append(abs(res["F_max"][-1] - exact))
        # the vehicle settles at the canopy's terminal velocity, 10 m/s by Eq. 8: at 8 s the
        # descent's own approach (e^(-2t/tau), tau = V_t/g) leaves 1e-6, the coupling less
        assert res["v_z"][-1] == pytest.approx(10.0, rel=1e-5)
    order = math.log10(err[0] / err[1])
    assert 0.8 <= order <= 1.2, (err, order)

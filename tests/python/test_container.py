"""Parachute.fmu inside an fmpy FMU container (fmpy.container_fmu, the successor of
fmpy.fmucontainer in the pinned fmpy 0.3.32), issue 6: the container is built here, passes
fmpy's validation and, simulated by fmpy, gives the nested FMU's own results; a second
container connects Parachute's F_D to the pythonfmu load cell."""

import copy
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

"""Parachute.fmu inside an fmpy FMU container (fmpy.container_fmu, the successor of
fmpy.fmucontainer in the pinned fmpy 0.3.32), issue 6: the container is built here, passes
fmpy's validation and, simulated by fmpy, gives the nested FMU's own results."""

import pathlib

import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.container_fmu.cli import create_container_fmu
from fmpy.container_fmu.config import Component, Configuration
from fmpy.model_description import (CoSimulation, DefaultExperiment, ModelDescription,
                                    ModelVariable, Unknown)
from fmpy.validation import validate_fmu

OUT = ["V", "x", "F_D", "F_max", "t_O", "x_steady"]
H = 0.01


def build_container(fmu_path, work, filename):
    md = read_model_description(fmu_path)
    inner = {v.name: v for v in md.modelVariables}
    chute = Component(name="chute", filename=pathlib.Path(fmu_path), modelDescription=md)
    variables = [ModelVariable(type="Real", variability="continuous", causality="independent",
                               name="time")]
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
    container = ModelDescription(
        fmiVersion="2.0",
        modelName="ParachuteContainer",
        description="Parachute.fmu nested in an fmpy container FMU",
        instantiationToken="",
        defaultExperiment=DefaultExperiment(startTime="0", stopTime="8", stepSize=str(H)),
        coSimulation=CoSimulation(fixedInternalStepSize=H),
        modelVariables=variables,
        outputs=[Unknown(variable=v) for v in outputs],
        initialUnknowns=[Unknown(variable=v) for v in outputs],
    )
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

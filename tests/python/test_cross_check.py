"""The FMI cross-check results (`cargo xtask cross-check`, issue 6), checked with fmpy's own
cross-check tools: the vendor-repository validator accepts them, and fmpy's cross-check
simulation marks the FMU passed for Co-Simulation and Model Exchange.

`cargo xtask test` writes target/cross-check before the Python tests run; PARACHUTE_CROSS_CHECK
points elsewhere."""

import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.cross_check.validate_vendor_repo import validate_repo
from fmpy.util import read_ref_opt_file, validate_result

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ["Parachute", "ParachuteForce", "ParachuteDescent"]
TOOL, VERSION = "parachute", "0.1.0"


@pytest.fixture(params=MODELS)
def MODEL(request):
    return request.param


@pytest.fixture(scope="module")
def repo(tmp_path_factory):
    """A copy of the cross-check tree (the tools write results into it)."""
    src = pathlib.Path(os.environ.get("PARACHUTE_CROSS_CHECK", ROOT / "target/cross-check"))
    assert (src / "fmus").is_dir(), f"{src}/fmus is missing: run `cargo xtask cross-check`"
    dst = tmp_path_factory.mktemp("xc") / "repo"
    shutil.copytree(src / "fmus", dst / "fmus")
    return dst


def model_dir(repo, MODEL, fmi_type, platform="linux64"):
    return repo / "fmus" / "2.0" / fmi_type / platform / TOOL / VERSION / MODEL


def test_the_layout_has_every_file(repo, MODEL):
    for fmi_type in ("cs", "me"):
        for platform in ("linux64", "win64"):
            d = model_dir(repo, MODEL, fmi_type, platform)
            names = sorted(p.name for p in d.iterdir())
            inputs = [f"{MODEL}_in.csv"] if MODEL == "ParachuteForce" else []
            assert names == sorted([f"{MODEL}.fmu", f"{MODEL}_ref.csv", f"{MODEL}_ref.opt",
                                    "ReadMe.md"] + inputs), d
            readme = (d / "ReadMe.md").read_text()
            assert ("Co-Simulation" if fmi_type == "cs" else "Model Exchange") in readme


def test_the_reference_lists_every_output_that_changes(repo, MODEL):
    """The reference lists the outputs, in the modelDescription's order, that change over the
    experiment; every other output is constant in it (a Co-Simulation run of the same
    experiment by fmpy says so), and fmpy's cross-check report, one row per signal, can
    draw them all (at most 17: plotly refuses 18 rows at its spacing)."""
    d = model_dir(repo, MODEL, "cs")
    md = read_model_description(str(d / f"{MODEL}.fmu"))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    ref = np.genfromtxt(d / f"{MODEL}_ref.csv", delimiter=",", names=True, deletechars="")
    listed = list(ref.dtype.names)[1:]
    assert listed == [o for o in outputs if o in listed]
    assert all(np.ptp(ref[n]) > 0 for n in listed)
    assert len(listed) <= 17
    opt = read_ref_opt_file(str(d / f"{MODEL}_ref.opt"))
    run = simulate_fmu(str(d / f"{MODEL}.fmu"), fmi_type="CoSimulation", stop_time=opt["StopTime"],
                       output_interval=opt["StepSize"], output=outputs)
    # what is left out is constant, or beyond the first 17 that change
    changing = [o for o in outputs if not np.all(run[o] == run[o][0])]
    assert listed == changing[:17]
    assert ref["time"][0] == opt["StartTime"] and ref["time"][-1] == pytest.approx(opt["StopTime"])
    assert len(ref) <= 1000  # the rules' limit
    # the experiment reaches steady descent (Parachute), a full canopy (ParachuteForce) or
    # the drogue's (ParachuteDescent's 10 s: the main opens below 1500 m, later), so every
    # output of what opened moves
    if MODEL == "Parachute":
        assert ref["steady"][-1] == 1 and ref["x_steady"][-1] > 0
    elif MODEL == "ParachuteDescent":
        assert ref["drogue_phase"][-1] == 2 and ref["drogue_F_max"][-1] > 0
    else:
        assert ref["phase"][-1] == 2 and ref["F_max"][-1] > 0


def test_the_vendor_validator_accepts_the_fmus(repo):
    fmus, results, problems = validate_repo(str(repo))
    assert problems == []
    assert (fmus, results) == (4 * len(MODELS), 0)


def test_fmpy_cross_check_simulation_passes(repo):
    """fmpy's cross-check run (`python -m fmpy.cross_check --simulate`), as an importing tool
    runs it, on the linux64 FMUs (fmpy runs on this platform; it would label a run of the
    win64 directory as a win64 result although it loads the Linux binary)."""
    results = repo / "results"
    subprocess.run([sys.executable, "-m", "fmpy.cross_check", "--fmus_dir", str(repo / "fmus"),
                    "--result_dir", str(results), "--report", str(repo / "report.html"),
                    "--simulate", "--include", "linux64"], check=True, cwd=repo)
    import fmpy
    for MODEL in MODELS:
        for fmi_type in ("cs", "me"):
            d = (results / "2.0" / fmi_type / "linux64" / "FMPy" / fmpy.__version__ / TOOL /
                 VERSION / MODEL)
            assert (d / "passed").is_file(), sorted(p.name for p in d.iterdir())
            assert not (d / "failed").exists()
            assert (d / f"{MODEL}_out.csv").is_file() and (d / "result.png").is_file()
    # and the validator accepts the results beside the FMUs
    fmus, n_results, problems = validate_repo(str(repo))
    assert problems == []
    assert (fmus, n_results) == (4 * len(MODELS), 2 * len(MODELS))


def test_model_exchange_against_the_reference(repo, MODEL):
    """fmpy's cross-check simulation does not pick the interface (it runs Co-Simulation when
    an FMU has both), so the me/ reference is also checked here with fmpy's Model Exchange
    solver (CVode at the .opt's RelTol) and fmpy's cross-check criterion."""
    d = model_dir(repo, MODEL, "me")
    opt = read_ref_opt_file(str(d / f"{MODEL}_ref.opt"))
    ref = np.genfromtxt(d / f"{MODEL}_ref.csv", delimiter=",", names=True, deletechars="")
    res = simulate_fmu(str(d / f"{MODEL}.fmu"), fmi_type="ModelExchange",
                       stop_time=opt["StopTime"], output_interval=opt["StepSize"],
                       relative_tolerance=opt["RelTol"], output=list(ref.dtype.names[1:]))
    # fmpy's criterion: the share of samples outside the reference's band (0 = all inside)
    assert validate_result(result=res, reference=ref) == 0

"""The FMI 3.0 FMUs (target/fmu/3.0/) through fmpy and fmi-sim: valid, and the same results as
the FMI 2.0 FMUs bit for bit wherever the maths is the same (the same communication points,
the same solver steps); the analytic directional and adjoint derivatives against each other
and against central differences; a serialized FMU state that continues a run exactly."""
import csv
import os
import pathlib
import shutil
import subprocess
import sys
import zipfile
from xml.etree import ElementTree

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi3 import FMU3Slave
from fmpy.validation import validate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmi3_path(name, env):
    p = pathlib.Path(os.environ.get(env, ROOT / f"target/fmu/3.0/{name}.fmu"))
    assert p.exists(), f"{p} is missing: run `cargo xtask fmu`"
    return str(p)


@pytest.fixture(scope="session")
def fmu3():
    return fmi3_path("Parachute", "PARACHUTE_FMU3")


@pytest.fixture(scope="session")
def force_fmu3():
    return fmi3_path("ParachuteForce", "PARACHUTE_FORCE_FMU3")


@pytest.fixture(scope="session")
def descent_fmu3():
    return fmi3_path("ParachuteDescent", "PARACHUTE_DESCENT_FMU3")


@pytest.fixture(scope="session", params=["Parachute", "ParachuteForce", "ParachuteDescent"])
def pair(request, fmu_path, force_fmu, descent_fmu, fmu3, force_fmu3, descent_fmu3):
    """(FMI 2.0 FMU, FMI 3.0 FMU) of each model."""
    return {"Parachute": (fmu_path, fmu3), "ParachuteForce": (force_fmu, force_fmu3),
            "ParachuteDescent": (descent_fmu, descent_fmu3)}[request.param]


def test_fmpy_validates_both_fmi3_fmus(pair):
    fmu2, fmu3 = pair
    assert validate_fmu(fmu3) == []
    r = subprocess.run([sys.executable, "-m", "fmpy", "validate", fmu3], capture_output=True, text=True)
    assert r.returncode == 0 and "No problems found" in r.stdout, r.stdout + r.stderr


def test_the_fmi3_description_is_the_fmi2_one_under_fmi3_names(pair):
    fmu2, fmu3 = pair
    md2, md3 = read_model_description(fmu2), read_model_description(fmu3)
    assert (md2.fmiVersion, md3.fmiVersion) == ("2.0", "3.0")
    assert md3.instantiationToken == md2.guid
    ty = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean", "Enumeration": "Enumeration"}
    v2 = [(v.name, v.valueReference, ty[v.type], v.causality, v.variability, v.unit, v.start)
          for v in md2.modelVariables]
    # FMI 3.0: the unit comes through the variable's declared Float64Type (see crates/fmi-layer/src/generate/fmi3.rs)
    unit3 = lambda v: v.unit or (v.declaredType.unit if v.declaredType is not None else None)
    # every variable a scalar, as in FMI 2.0: OMSimulator reads each Float64 as one value
    assert not any(v.dimensions for v in md3.modelVariables)
    v3 = [(v.name, v.valueReference, v.type, v.causality, v.variability,
           unit3(v) if v.type == "Float64" else v.unit, v.start) for v in md3.modelVariables]
    assert v2 == v3
    assert len(md3.eventIndicators) == md2.numberOfEventIndicators
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    # fmpy's reader keeps FMI 2.0's singular providesDirectionalDerivative: read the XML
    with zipfile.ZipFile(fmu3) as z:
        root = ElementTree.fromstring(z.read("modelDescription.xml"))
    for interface in ("CoSimulation", "ModelExchange"):
        e = root.find(interface)
        provides = str(getattr(md2, interface[0].lower() + interface[1:])
                       .providesDirectionalDerivative).lower()
        assert e.get("providesDirectionalDerivatives") == provides, interface
        assert e.get("providesAdjointDerivatives") == provides, interface
    assert root.find("CoSimulation").get("hasEventMode") == "true"
    assert root.find("CoSimulation").get("mightReturnEarlyFromDoStep") == "true"
    platforms = {"x86_64-linux"}
    if os.environ.get("PARACHUTE_REQUIRE_WIN64"):
        platforms.add("x86_64-windows")
    with zipfile.ZipFile(fmu3) as z:
        names = set(z.namelist())
    ident = md3.coSimulation.modelIdentifier
    binaries = {"x86_64-linux": f"binaries/x86_64-linux/{ident}.so",
                "x86_64-windows": f"binaries/x86_64-windows/{ident}.dll"}
    assert {binaries[p] for p in platforms} <= names
    assert "documentation/index.html" in names


def same_bits(a, b):
    assert a.dtype.names == b.dtype.names
    for n in a.dtype.names:
        assert np.array_equal(a[n], b[n]), n


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_fmpy_simulates_fmi3_bit_for_bit_as_fmi2(pair, fmi_type):
    fmu2, fmu3 = pair
    kw = dict(fmi_type=fmi_type, stop_time=10.0, output_interval=0.01)
    same_bits(simulate_fmu(fmu2, **kw), simulate_fmu(fmu3, **kw))


def test_fmpy_with_event_mode_and_early_return_records_the_events(fmu_path, fmu3):
    plain = simulate_fmu(fmu3, stop_time=10.0, output_interval=0.5)
    ev = simulate_fmu(fmu3, stop_time=10.0, output_interval=0.5, use_event_mode=True,
                      early_return_allowed=True)
    t_f = simulate_fmu(fmu_path, stop_time=0.1, output=["t_f"])["t_f"][0]
    t_O, t_steady = ev["t_O"][-1], ev["t_steady"][-1]
    extra = sorted(set(ev["time"]) - set(plain["time"]))
    assert np.allclose(extra, [t_O, t_f, t_steady], rtol=4e-16, atol=0.0), (extra, t_O, t_f, t_steady)
    # at the regular points the same bits as without events
    on_grid = np.isin(ev["time"], plain["time"])
    grid = ev[on_grid]
    _, first = np.unique(grid["time"], return_index=True)
    for name in ("V", "x", "F_D", "F_max"):
        assert np.array_equal(grid[name][first], plain[name]), name


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_start_values_reach_both_versions_alike(fmu_path, fmu3, fmi_type):
    # the Enumeration through fmi3SetInt64, a Real, a Boolean and the Integer canopy_no
    start = {"canopy": 8, "m": 50.0, "use_n": True, "n_user": 9.0}
    kw = dict(fmi_type=fmi_type, stop_time=6.0, output_interval=0.02, start_values=start)
    r2, r3 = simulate_fmu(fmu_path, **kw), simulate_fmu(fmu3, **kw)
    same_bits(r2, r3)
    ribbon = simulate_fmu(fmu3, fmi_type=fmi_type, stop_time=6.0, output_interval=0.02)
    assert not np.array_equal(r3["V"], ribbon["V"]), "the start values changed the run"
    r = simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=1.0, start_values={"canopy_no": 8, "m": 50.0,
                                                                                 "use_n": True, "n_user": 9.0})
    assert np.array_equal(r["V"], simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=1.0,
                                               start_values=start)["V"])


def test_the_force_element_holds_its_inputs_like_fmi2_without_derivatives(force_fmu, force_fmu3):
    # a deceleration as a table: fmpy holds (CS) or interpolates (ME) it between points in both
    t = np.linspace(0.0, 4.0, 401)
    signals = np.array(list(zip(t, 100.0 - 15.0 * t)), dtype=[("time", float), ("v_z", float)])
    for fmi_type in ["CoSimulation", "ModelExchange"]:
        kw = dict(fmi_type=fmi_type, stop_time=4.0, output_interval=0.01, input=signals)
        same_bits(simulate_fmu(force_fmu, **kw), simulate_fmu(force_fmu3, **kw))


def instantiated(fmu):
    md = read_model_description(fmu)
    d = extract(fmu)
    s = FMU3Slave(guid=md.instantiationToken, unzipDirectory=d,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="s")
    s.instantiate()
    s.enterInitializationMode(startTime=0.0)
    s.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, d


def jacobian(s, unknowns, knowns, adjoint):
    """J[i][j] = d unknown_i / d known_j, column by column (directional) or row by row (adjoint)."""
    n, m = len(unknowns), len(knowns)
    J = np.zeros((n, m))
    if adjoint:
        for i in range(n):
            J[i, :] = s.getAdjointDerivative(unknowns, knowns, [float(k == i) for k in range(n)], m)
    else:
        for j in range(m):
            J[:, j] = s.getDirectionalDerivative(unknowns, knowns, [float(k == j) for k in range(m)], n)
    return J


def test_directional_and_adjoint_derivatives_are_one_jacobian(force_fmu3):
    s, vr, d = instantiated(force_fmu3)
    try:
        knowns = [vr[k] for k in ("v_x", "v_y", "v_z", "rho")]
        unknowns = [vr[u] for u in ("F_x", "F_y", "F_z", "F_D")]
        s.setFloat64([vr["v_x"], vr["v_y"]], [4.0, -3.0])
        for k in range(60):  # through part of the filling
            s.doStep(k * 0.01, 0.01)
        Jd, Ja = jacobian(s, unknowns, knowns, False), jacobian(s, unknowns, knowns, True)
        # unit seeds: every entry is the one analytic partial, so the two are the same bits
        assert np.array_equal(Jd, Ja)
        # a seed that is not a unit vector: the adjoint is the transpose's product
        seed = [0.3, -1.2, 2.0, 0.7]
        lhs = s.getAdjointDerivative(unknowns, knowns, seed, 4)
        assert np.allclose(lhs, Jd.T @ seed, rtol=1e-14, atol=0.0)
        # central differences with h = 1e-5 of each known: truncation ~ h^2 * F''' ~ 1e-10
        # relative, rounding ~ eps * F / h ~ 1e-11 relative; 1e-7 leaves a wide margin and
        # would still catch a wrong factor or sign
        state = s.getFMUState()
        x0 = s.getFloat64(knowns)
        for j, kvr in enumerate(knowns):
            h = 1e-5 * max(1.0, abs(x0[j]))
            col = []
            for sign in (1.0, -1.0):
                s.setFMUState(state)
                s.setFloat64([kvr], [x0[j] + sign * h])
                col.append(np.array(s.getFloat64(unknowns)))
            fd = (col[0] - col[1]) / (2.0 * h)
            scale = np.max(np.abs(Jd)) + 1e-300
            assert np.allclose(Jd[:, j], fd, rtol=1e-7, atol=1e-7 * scale), (j, Jd[:, j], fd)
        s.setFMUState(state)
        s.freeFMUState(state)
    finally:
        s.terminate()
        s.freeInstance()
        shutil.rmtree(d, ignore_errors=True)


def test_a_serialized_state_continues_the_run_exactly(fmu3):
    s, vr, d = instantiated(fmu3)
    try:
        outs = [vr[n] for n in ("V", "x", "F_D", "F_max", "t_O")]
        for k in range(50):
            s.doStep(k * 0.01, 0.01)
        blob = s.serializeFMUState(s.getFMUState())
        straight = []
        for k in range(50, 300):
            s.doStep(k * 0.01, 0.01)
            straight.append(s.getFloat64(outs))
        # a second instance picks the run up from the bytes alone
        s2, _, d2 = instantiated(fmu3)
        s2.setFMUState(s2.deserializeFMUState(blob))
        resumed = []
        for k in range(50, 300):
            s2.doStep(k * 0.01, 0.01)
            resumed.append(s2.getFloat64(outs))
        assert np.array_equal(np.array(straight), np.array(resumed))
        # a corrupted byte is refused, not trusted
        bad = bytearray(blob)
        bad[len(bad) // 2] ^= 0x40
        with pytest.raises(Exception):
            s2.deserializeFMUState(bytes(bad))
        s2.freeInstance()
        shutil.rmtree(d2, ignore_errors=True)
    finally:
        s.freeInstance()
        shutil.rmtree(d, ignore_errors=True)


def fmi_sim():
    exe = os.environ.get("PARACHUTE_FMI_SIM")
    if not exe:
        pytest.skip("fmi-sim not given (cargo xtask test installs it and sets PARACHUTE_FMI_SIM)")
    return exe


def fmi_sim_run(fmu, mode, tmp_path, *extra):
    out = tmp_path / f"{pathlib.Path(fmu).stem}-{mode}.csv"
    r = subprocess.run([fmi_sim(), "--model", fmu, "-o", str(out), mode, *extra],
                       capture_output=True, text=True, env={**os.environ, "RUST_BACKTRACE": "0"})
    assert r.returncode == 0, r.stdout + r.stderr
    with open(out) as f:
        rows = list(csv.reader(f))
    header, data = rows[0], rows[1:]
    return {h: np.array([float(r[k]) if r[k] not in ("true", "false") else float(r[k] == "true")
                         for r in data]) for k, h in enumerate(header)}


def test_fmi_sim_co_simulation_equals_fmpys(pair, tmp_path):
    # the same communication points, so the same numbers; fmi-sim prints the shortest
    # representation of each double, which parses back to the same bits
    fmu2, fmu3 = pair
    got = fmi_sim_run(fmu3, "co-simulation", tmp_path, "--output-interval", "0.01", "-n", "0")
    ref = simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=10.0, output_interval=0.01)
    n = min(len(ref), len(got["time"]))
    assert n >= 1000
    for name in ref.dtype.names:
        want = ref[name][:n].astype(float)
        assert np.array_equal(got[name][:n], want), name


def test_fmi_sim_with_event_mode_ends_steps_where_fmpy_does(pair, tmp_path):
    # both hosts step to the FMU's events (early return) and record there; one row per
    # instant (each tool repeats a row at an event), the same bits
    fmu2, fmu3 = pair
    got = fmi_sim_run(fmu3, "co-simulation", tmp_path, "--output-interval", "0.5", "-n", "0",
                      "--event-mode-used", "--early-return-allowed")
    ref = simulate_fmu(fmu3, fmi_type="CoSimulation", stop_time=10.0, output_interval=0.5,
                       use_event_mode=True, early_return_allowed=True)
    t_got, k_got = np.unique(got["time"], return_index=True)
    t_ref, k_ref = np.unique(ref["time"], return_index=True)
    # fmi-sim runs to the DefaultExperiment's stopTime: its first 10 s are fmpy's
    within = t_got <= t_ref[-1]
    t_got, k_got = t_got[within], k_got[within]
    assert np.array_equal(t_got, t_ref)
    assert len(t_ref) > 21, "events between the regular points"
    for name in ref.dtype.names:
        if ref[name].ndim == 1:
            assert np.array_equal(got[name][k_got], ref[name][k_ref].astype(float)), name


def last_rows(times):
    """The distinct instants and, for each, the index of its last row (after its events)."""
    t, k = np.unique(times[::-1], return_index=True)
    return t, len(times) - 1 - k


def test_fmi_sim_model_exchange_of_the_force_element_equals_fmpys(force_fmu3, tmp_path):
    # ParachuteForce has no continuous states: both hosts only step time onto the time
    # event t_ls + t_f and the output points, so their outputs are the same bits
    got = fmi_sim_run(force_fmu3, "model-exchange", tmp_path, "--output-interval", "0.01", "-n", "0")
    ref = simulate_fmu(force_fmu3, fmi_type="ModelExchange", stop_time=10.0, output_interval=0.01)
    t_got, k_got = last_rows(got["time"])
    t_ref, k_ref = last_rows(ref["time"])
    assert np.array_equal(t_got, t_ref) and len(t_ref) > 1000
    for name in ref.dtype.names:
        assert np.array_equal(got[name][k_got], ref[name][k_ref].astype(float)), name


def test_fmi_sim_model_exchange_converges_to_fmpys_at_order_one(fmu3, tmp_path):
    # fmi-sim integrates Model Exchange by forward Euler with its output interval as the
    # step (stepping onto time events): its error at the output points against fmpy's CVode
    # (rtol 1e-10, far below Euler's error) must halve when its step halves (order 1),
    # which a wrong derivative, event or state handling would not do
    ref = simulate_fmu(fmu3, fmi_type="ModelExchange", stop_time=3.0, output_interval=0.04,
                       relative_tolerance=1e-10)
    def at(t, times, values):
        # the value after the instant's last event (both tools repeat a row at an event)
        k = np.nonzero(np.isclose(times, t, rtol=0.0, atol=1e-9))[0]
        assert len(k) > 0, t
        return values[k[-1]]

    checks = (0.4, 0.8, 1.2, 2.0, 3.0)  # in the filling, after t_f, near and after steady
    errors = []
    for h in (4e-3, 2e-3, 1e-3):
        got = fmi_sim_run(fmu3, "model-exchange", tmp_path, "-f", "3", "--output-interval", str(h),
                          "-n", "0")
        errors.append(max(abs(at(t, got["time"], got["V"]) - at(t, ref["time"], ref["V"]))
                          for t in checks))
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    print("fmi-sim Euler errors in V [m/s]:", errors, "ratios", ratios)
    assert all(1.8 < r < 2.2 for r in ratios), (errors, ratios)
    assert errors[-1] < 0.1, errors


def test_the_readmes_fmi3_examples_run(fmu3, force_fmu3, monkeypatch, capsys):
    # docs/importers.md's FMI 3.0 section, as a user would paste it (its paths from the root)
    text = (ROOT / "docs" / "importers.md").read_text()
    section = text.split("## FMI 3.0 (target/fmu/3.0/)")[1].split("\n## ")[0]
    blocks = section.split("```python\n")[1:]
    assert blocks, "the section shows how to use the FMI 3.0 FMUs from fmpy"
    monkeypatch.chdir(ROOT)
    for block in blocks:
        code = block.split("```")[0]
        code = code.replace("target/fmu/3.0/Parachute.fmu", fmu3)
        code = code.replace("target/fmu/3.0/ParachuteForce.fmu", force_fmu3)
        exec(compile(code, "README.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert not [line for line in printed if "Warning" in line], printed
    events = eval(printed[1])
    assert len(events) == 3 and all(0 < t < 10 for t in events), printed
    assert float(printed[0].split()[0]) > 0, "F_max of the first example"
    F_z, F_max = eval(printed[2])
    assert F_z < 0 < F_max and abs(F_z) <= F_max, printed


def test_the_fmi3_documentation_says_what_fmi3_changes(pair):
    fmu2, fmu3 = pair
    with zipfile.ZipFile(fmu3) as z:
        page = z.read("documentation/index.html").decode("utf-8")
    with zipfile.ZipFile(fmu2) as z:
        page2 = z.read("documentation/index.html").decode("utf-8")
    assert "This is the FMI 3.0 FMU" in page and "This is the FMI 3.0 FMU" not in page2
    for words in ("Int64", "eventModeUsed", "fmi3GetAdjointDerivative", "Terminated",
                  "Every variable is a scalar"):
        assert words in page, words

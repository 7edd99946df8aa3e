"""Bad input through the raw C ABI (ctypes) of each packaged FMU's Linux binary: every case
gets fmi2Error (or NULL from fmi2Instantiate) and a message through the logger, the logger
always gets "%s" as its format, and fmi2Reset makes the instance usable again."""
import ctypes as C
import math
import random
import zipfile

import pytest
from fmpy import read_model_description

OK, WARNING, ERROR = 0, 1, 3
LOGGER = C.CFUNCTYPE(None, C.c_void_p, C.c_char_p, C.c_int, C.c_char_p, C.c_char_p, C.c_char_p)


class Callbacks(C.Structure):
    _fields_ = [("logger", LOGGER), ("allocateMemory", C.c_void_p), ("freeMemory", C.c_void_p),
                ("stepFinished", C.c_void_p), ("componentEnvironment", C.c_void_p)]


@pytest.fixture(scope="module")
def fmu(every_fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    zipfile.ZipFile(every_fmu).extractall(d)
    md = read_model_description(every_fmu)
    lib = C.CDLL(str(d / f"binaries/linux64/{md.coSimulation.modelIdentifier}.so"))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    # a model with two canopies: the canopy's variables are the main's (main_canopy, ...)
    vr.update({n[len("main_"):]: r for n, r in list(vr.items())
               if n.startswith("main_") and n[len("main_"):] not in vr})
    for name in ("fmi2Instantiate",):
        getattr(lib, name).restype = C.c_void_p
    return lib, md.guid, vr, md.coSimulation.modelIdentifier


@pytest.fixture(scope="module")
def parameters(every_fmu):
    """The names of the FMU's parameters."""
    md = read_model_description(every_fmu)
    return {v.name for v in md.modelVariables if v.causality == "parameter"}


class Inst:
    def __init__(self, fmu, guid=None, fmu_type=1, callbacks=True):
        self.lib, g, self.vr, _ = fmu
        self.log = []

        def logger(env, name, status, category, fmt, arg):
            self.log.append((status, category.decode(), fmt, arg.decode() if arg else None))

        self._cb = LOGGER(logger)
        self.callbacks = Callbacks(self._cb, None, None, None, None)
        cb = C.byref(self.callbacks) if callbacks else None
        self.c = self.lib.fmi2Instantiate(b"t", fmu_type, (guid or g).encode(), b"", cb, 0, 0)

    def __getattr__(self, name):
        f = getattr(self.lib, "fmi2" + name)
        return lambda *a: f(C.c_void_p(self.c), *a)

    def set_real(self, name, value):
        return self.SetReal((C.c_uint * 1)(self.vr[name]), C.c_size_t(1), (C.c_double * 1)(value))

    def get_real(self, name):
        out = (C.c_double * 1)()
        s = self.GetReal((C.c_uint * 1)(self.vr[name]), C.c_size_t(1), out)
        return s, out[0]

    def init(self, stop=10.0):
        assert self.SetupExperiment(0, C.c_double(0), C.c_double(0), 1, C.c_double(stop)) == OK
        assert self.EnterInitializationMode() == OK
        # Warning: the design lies outside Eq. 2's validated range (computed all the same)
        assert self.ExitInitializationMode() in (OK, WARNING)

    def last(self):
        return self.log[-1][3]

    def formats_are_safe(self):
        return all(fmt == b"%s" for _, _, fmt, _ in self.log)


def test_wrong_guid_null_callbacks_and_unknown_fmu_types_are_refused(fmu):
    i = Inst(fmu, guid="{00000000-0000-0000-0000-000000000000}")
    assert i.c is None and "GUID" in i.last()
    assert Inst(fmu, callbacks=False).c is None
    lib = fmu[0]
    null_logger = Callbacks(LOGGER(), None, None, None, None)
    assert lib.fmi2Instantiate(b"t", 1, fmu[1].encode(), b"", C.byref(null_logger), 0, 0) is None
    i = Inst(fmu, fmu_type=7)
    assert i.c is None and "fmuType" in i.last()


def test_null_instance_is_an_error_not_a_crash(fmu):
    lib = fmu[0]
    assert lib.fmi2DoStep(None, C.c_double(0), C.c_double(0.1), 1) == ERROR
    assert lib.fmi2Reset(None) == ERROR
    lib.fmi2FreeInstance(None)


@pytest.mark.parametrize("name,value,words", [
    ("m", float("nan"), "m = NaN"), ("m", -1.0, "m = -1"), ("m", 0.0, "m = 0"),
    ("V0", float("inf"), "V0 = inf"), ("rho", -1.2, "rho"), ("g", 0.0, "g = 0"),
    ("SF", 1.0, "SF = 1"), ("V_s", float("-inf"), "V_s"), ("D0_user", 0.0, "D0_user"),
    ("CD0_user", float("nan"), "CD0_user"), ("n_user", -8.0, "n_user"),
    ("beta_user", 0.0, "beta_user"), ("CDA_i", -0.1, "CDA_i"),
])
def test_bad_parameter_values(fmu, parameters, name, value, words):
    i = Inst(fmu)
    if name not in parameters:
        pytest.skip(f"this model has no parameter {name}")
    assert i.set_real(name, value) == ERROR
    assert words in i.last() and i.log[-1][0] == ERROR
    # the instance is in the Error state now; Reset brings it back
    assert i.set_real("m", 50.0) == ERROR
    assert i.Reset() == OK
    assert i.set_real(name, 2.0 if name == "SF" else 1.5) == OK
    i.init()
    assert i.DoStep(C.c_double(0), C.c_double(0.5), 1) == OK
    assert i.formats_are_safe()
    i.FreeInstance()


def test_unknown_canopy_and_unknown_value_reference(fmu):
    i = Inst(fmu)
    assert i.SetInteger((C.c_uint * 1)(i.vr["canopy"]), C.c_size_t(1), (C.c_int * 1)(17)) == ERROR
    assert "canopy = 17" in i.last()
    assert i.Reset() == OK
    assert i.SetReal((C.c_uint * 1)(4242), C.c_size_t(1), (C.c_double * 1)(1.0)) == ERROR
    assert "unknown value reference 4242" in i.last()
    assert i.Reset() == OK
    # a Real value reference used as a Boolean
    assert i.SetBoolean((C.c_uint * 1)(i.vr["m"]), C.c_size_t(1), (C.c_int * 1)(1)) == ERROR
    assert i.Reset() == OK
    # NULL arrays with nvr > 0, and nvr = 0 with NULL arrays (allowed)
    assert i.SetReal(None, C.c_size_t(2), None) == ERROR and "NULL" in i.last()
    assert i.Reset() == OK
    assert i.SetReal(None, C.c_size_t(0), None) == OK
    i.FreeInstance()


def test_model_exchange_instance_refuses_co_simulation_functions(fmu):
    i = Inst(fmu, fmu_type=0)
    assert i.c is not None
    i.init()
    assert i.DoStep(C.c_double(0), C.c_double(0.1), 1) == ERROR
    assert "not a function of ModelExchange" in i.last()
    assert i.Reset() == OK
    i.FreeInstance()
    cs = Inst(fmu)
    cs.init()
    assert cs.SetTime(C.c_double(0.1)) == ERROR
    assert "not a function of CoSimulation" in cs.last()
    cs.FreeInstance()


def test_calls_in_the_wrong_state(fmu):
    i = Inst(fmu)
    assert i.DoStep(C.c_double(0), C.c_double(0.1), 1) == ERROR
    assert "illegal call sequence" in i.last()
    assert i.Reset() == OK
    assert i.get_real("F_D")[0] == ERROR  # no Get before initialization mode
    assert i.Reset() == OK
    i.init()
    assert i.SetupExperiment(0, C.c_double(0), C.c_double(0), 0, C.c_double(0)) == ERROR
    assert i.Reset() == OK
    i.init()
    assert i.Terminate() == OK
    assert i.DoStep(C.c_double(0), C.c_double(0.1), 1) == ERROR
    assert i.Reset() == OK
    i.init()
    assert i.DoStep(C.c_double(0), C.c_double(0.1), 1) == OK
    assert i.formats_are_safe()
    i.FreeInstance()


def test_bad_steps(fmu):
    i = Inst(fmu)
    for ccp, h, words in [(0.0, 0.0, "h > 0"), (0.0, -1.0, "h > 0"), (0.0, math.nan, "finite"),
                          (0.3, 0.1, "not the FMU's current time"), (0.0, 11.0, "stopTime")]:
        i.init()
        assert i.DoStep(C.c_double(ccp), C.c_double(h), 1) == ERROR
        assert words in i.last(), i.last()
        assert i.Reset() == OK
    i.FreeInstance()


def test_corrupt_serialized_states_are_rejected(fmu):
    i = Inst(fmu)
    i.init()
    assert i.DoStep(C.c_double(0), C.c_double(0.25), 1) == OK
    st = C.c_void_p()
    assert i.GetFMUstate(C.byref(st)) == OK
    size = C.c_size_t()
    assert i.SerializedFMUstateSize(st, C.byref(size)) == OK
    buf = (C.c_char * size.value)()
    assert i.SerializeFMUstate(st, buf, size) == OK
    good = bytes(buf)
    rng = random.Random(1)
    cases = [b"", b"\x00" * 7, bytes(rng.randrange(256) for _ in range(len(good))),
             good[:-1], good + b"\x00", good[:20]]
    for k in range(0, len(good), 7):
        flipped = bytearray(good)
        flipped[k] ^= 0x01
        cases.append(bytes(flipped))
    for bad in cases:
        new = C.c_void_p()
        assert i.DeSerializeFMUstate(bad, C.c_size_t(len(bad)), C.byref(new)) == ERROR
        assert new.value is None
        assert i.Reset() == OK
    # the good bytes still restore
    new = C.c_void_p()
    assert i.DeSerializeFMUstate(good, C.c_size_t(len(good)), C.byref(new)) == OK
    assert i.SetFMUstate(new) == OK
    assert i.get_real("time") == (OK, 0.25)
    # a state handle that is not this instance's
    assert i.SetFMUstate(C.c_void_p(12345)) == ERROR
    assert i.formats_are_safe()
    i.FreeInstance()


def test_user_text_is_never_a_format(fmu):
    i = Inst(fmu)
    cats = (C.c_char_p * 1)(b"%s%n%x")
    assert i.SetDebugLogging(1, C.c_size_t(1), cats) == ERROR
    assert "%s%n%x" in i.last() and i.formats_are_safe()
    i.FreeInstance()


def test_debug_logging_categories(fmu):
    i = Inst(fmu)
    cats = (C.c_char_p * 1)(b"logEvents")
    assert i.SetDebugLogging(1, C.c_size_t(1), cats) == OK
    i.init()
    assert i.DoStep(C.c_double(0), C.c_double(5.0), 1) == OK
    events = [m for _, c, _, m in i.log if c == "logEvents"]
    expected = {"Parachute": ["canopy filled", "steady descent", "drag force peak"],
                "ParachuteForce": ["line stretch", "canopy filled"],
                "ParachuteDescent": ["drogue's line stretch", "drogue's stage 1 peaks"]}
    for words in expected[fmu[3]]:
        assert any(words in m for m in events), (words, events)
    assert not [c for _, c, _, _ in i.log if c == "logCalls"]
    i.FreeInstance()

"""A batch of samples through one FMU instance: per sample one fmi2Reset, one set of every
value of each type, initialization, one doStep to the touchdown (the FMU ends the step there
with fmi2Discard; an FMU without a `touchdown` output ends it at the stop time) and one get
of the outputs of each type. The instance lives as long as its process (or Dask worker
thread) and is reused by every batch of the same FMU (by its bytes' SHA-256) it runs."""

import ctypes
import tempfile
import threading

import numpy as np

from .sampling import uniforms

OK, REFUSED, NO_TOUCHDOWN = "ok", "refused", "no touchdown"
_LOCAL = threading.local()
_DISCARD, _ERROR = 2, 3
_KINDS = ("Real", "Integer", "Boolean")
_DTYPE = {"Real": np.float64, "Integer": np.int32, "Boolean": np.int32}


def run_batch(spec, start, stop, fmu_bytes=None):
    """Samples start..stop-1 of the study `spec` (Study.spec()): a dict of columns."""
    cache = getattr(_LOCAL, "runners", None)
    if cache is None:
        cache = _LOCAL.runners = {}
    key = spec["fmu_sha256"]  # a worker outliving a rebuild of the FMU at the same path
    if key not in cache:
        cache[key] = Runner(spec, fmu_bytes)
    return cache[key].run(spec, start, stop)


def draws(spec, start, stop):
    """The drawn inputs of samples start..stop-1: {column: array}; each column's values
    depend only on (seed, column, sample)."""
    out = {}
    for name, d in spec["params"].items():
        out[name] = d.ppf(uniforms(spec["seed"], name, start, stop))
    for name, d in spec["wind"].items():
        out[f"wind.{name}"] = d.ppf(uniforms(spec["seed"], f"wind.{name}", start, stop)).astype(float)
    return out


def settings(spec, drawn, n):
    """Per type, the (n, variables) matrix of values each sample sets."""
    values = {}
    for kind in _KINDS:
        names = [name for name, _ in spec["sets"][kind]]
        m = np.empty((n, len(names)), dtype=_DTYPE[kind])
        for j, name in enumerate(names):
            m[:, j] = drawn[name] if name in drawn else spec["nominal"][name]
        values[kind] = m
    if spec["wind"]:
        _turn_wind(spec, drawn, values["Real"], [name for name, _ in spec["sets"]["Real"]], n)
    return values


def _turn_wind(spec, drawn, real, names, n):
    """Each level's wind scaled by wind.scale and turned clockwise by wind.rotate [deg]."""
    s = drawn.get("wind.scale", np.ones(n))
    a = np.radians(drawn.get("wind.rotate", np.zeros(n)))
    cos, sin = np.cos(a), np.sin(a)
    for e_name, n_name in spec["wind_levels"]:
        e, north = spec["nominal"][e_name], spec["nominal"][n_name]
        real[:, names.index(e_name)] = s * (e * cos + north * sin)
        real[:, names.index(n_name)] = s * (north * cos - e * sin)


class Runner:
    """One extracted FMU and one Co-Simulation instance, with a logger that keeps the
    messages of the sample in progress."""

    def __init__(self, spec, fmu_bytes=None):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE,
                               fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                               fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy
        path = spec["fmu"]
        if fmu_bytes is not None:  # a worker that does not share the client's files
            path = tempfile.NamedTemporaryFile(suffix=".fmu", delete=False).name
            with open(path, "wb") as f:
                f.write(fmu_bytes)
        md = read_model_description(path)
        unzipdir = extract(path, unzipdir=tempfile.mkdtemp(prefix="dispersion-"))
        self.messages = []
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(self._log)
        libc = ctypes.CDLL(None)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)
        addLoggerProxy(ctypes.byref(self.callbacks))
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                               modelIdentifier=md.coSimulation.modelIdentifier,
                               instanceName="dispersion")
        self.slave.instantiate(callbacks=self.callbacks)
        # the C functions again, typed to take addresses as integers: a call converts nothing
        self.fn = {name: _bind(self.slave.dll, name, args) for name, args in _SIGNATURES.items()}
        self.c = self.slave.component  # an address (fmpy keeps it as an int)

    def _log(self, env, instance, status, category, message):
        if status >= _ERROR or status == _DISCARD:
            self.messages.append(message.decode("utf-8", "replace"))

    def run(self, spec, start, stop):
        n = stop - start
        drawn = draws(spec, start, stop)
        sets = settings(spec, drawn, n)
        gets = {k: np.zeros((n, len(spec["gets"][k])), dtype=_DTYPE[k]) for k in _KINDS}
        calls = {part: [self._call(part, k, spec[part][k], (sets if part == "sets" else gets)[k])
                        for k in _KINDS if spec[part][k]] for part in ("sets", "gets")}
        status = np.empty(n, dtype=object)
        message = np.full(n, "", dtype=object)
        for i in range(n):
            status[i], message[i] = self.sample(spec["stop_time"], calls, i)
        late = status == NO_TOUCHDOWN
        if spec["touchdown"]:
            message[late] = f"no touchdown by t = {spec['stop_time']:g} s"
        else:  # an FMU without a touchdown: the step to the stop time is the run
            status[late] = OK
        bad = (status == OK) & ~np.isfinite(gets["Real"]).all(axis=1)
        status[bad], message[bad] = REFUSED, "a non-finite output"
        cols = {"sample": np.arange(start, stop, dtype=np.int64)}
        cols.update(drawn)
        for k in _KINDS:
            for j, (name, _) in enumerate(spec["gets"][k]):
                col = gets[k][:, j]
                cols[name] = col.astype(bool) if k == "Boolean" else col
        cols["status"], cols["message"] = status, message
        return cols

    def _call(self, part, kind, variables, m):
        """One array call of a batch: (function, name, its leading arguments, the address of
        the matrix `m`'s row 0 and its stride, the value references the arguments point to),
        each sample's row passed as an integer."""
        name = f"fmi2{'Set' if part == 'sets' else 'Get'}{kind}"
        vr = _vr_array([vr for _, vr in variables])
        args = (self.c, ctypes.addressof(vr), len(variables))
        return self.fn[name], name, args, m.ctypes.data, m.strides[0], vr

    def sample(self, stop_time, calls, i):
        """Sample i of the batch (its values in row i of the set matrices, its outputs into
        row i of the get matrices): its status and message."""
        f, c = self.fn, self.c
        self.messages.clear()
        if f["fmi2Reset"](c) > 1:
            return REFUSED, self._refusal("fmi2Reset")
        for fn, name, args, row0, stride, _ in calls["sets"]:
            if fn(*args, row0 + i * stride) > 1:
                return REFUSED, self._refusal(name)
        if (f["fmi2SetupExperiment"](c, 0, 0.0, 0.0, 0, 0.0) > 1
                or f["fmi2EnterInitializationMode"](c) > 1 or f["fmi2ExitInitializationMode"](c) > 1):
            return REFUSED, self._refusal("initialization")
        s = f["fmi2DoStep"](c, 0.0, stop_time, 1)
        if s > _DISCARD:
            return REFUSED, self._refusal("fmi2DoStep")
        for fn, name, args, row0, stride, _ in calls["gets"]:
            if fn(*args, row0 + i * stride) > 1:
                return REFUSED, self._refusal(name)
        return (OK, "") if s == _DISCARD else (NO_TOUCHDOWN, "")

    def _refusal(self, call):
        return " | ".join(self.messages) or f"{call} failed"


def _vr_array(vrs):
    return (ctypes.c_uint * max(1, len(vrs)))(*vrs)


_P, _I, _D, _N = ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_size_t
_SIGNATURES = {
    "fmi2Reset": [_P], "fmi2SetupExperiment": [_P, _I, _D, _D, _I, _D],
    "fmi2EnterInitializationMode": [_P], "fmi2ExitInitializationMode": [_P],
    "fmi2DoStep": [_P, _D, _D, _I],
    **{f"fmi2{d}{k}": [_P, _P, _N, _P] for d in ("Set", "Get") for k in _KINDS},
}


def _bind(dll, name, argtypes):
    """A fresh function object for `name` (indexing a CDLL makes a new one, leaving fmpy's
    typed object alone) that takes addresses as plain integers."""
    fn = dll[name]
    fn.argtypes, fn.restype = argtypes, ctypes.c_int
    return fn

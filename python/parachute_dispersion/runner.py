"""A batch of samples through one FMU instance: per sample one fmi2Reset, one set of every
value of each type, initialization, one doStep to the touchdown (the FMU ends the step there
with fmi2Discard; an FMU without a `touchdown` output ends it at the stop time) and one get
of the outputs of each type. The instance lives as long as its
process (or Dask worker thread) and is reused by every batch it runs."""

import ctypes
import tempfile
import threading

import numpy as np

from .sampling import uniforms

OK, REFUSED, NO_TOUCHDOWN = "ok", "refused", "no touchdown"
_LOCAL = threading.local()
_DISCARD, _ERROR = 2, 3
_KINDS = ("Real", "Integer", "Boolean")
_CTYPE = {"Real": ctypes.c_double, "Integer": ctypes.c_int, "Boolean": ctypes.c_int}
_DTYPE = {"Real": np.float64, "Integer": np.int32, "Boolean": np.int32}


def run_batch(spec, start, stop, fmu_bytes=None):
    """Samples start..stop-1 of the study `spec` (Study.spec()): a dict of columns."""
    cache = getattr(_LOCAL, "runners", None)
    if cache is None:
        cache = _LOCAL.runners = {}
    key = spec["fmu"]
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
        self.f = self.slave._functions  # the C functions, called without fmpy's checks
        self.c = self.slave.component

    def _log(self, env, instance, status, category, message):
        if status >= _ERROR or status == _DISCARD:
            self.messages.append(message.decode("utf-8", "replace"))

    def run(self, spec, start, stop):
        n = stop - start
        drawn = draws(spec, start, stop)
        sets = settings(spec, drawn, n)
        gets = {k: np.zeros((n, len(spec["gets"][k])), dtype=_DTYPE[k]) for k in _KINDS}
        status = np.empty(n, dtype=object)
        message = np.full(n, "", dtype=object)
        set_vr = {k: _vr_array([vr for _, vr in spec["sets"][k]]) for k in _KINDS}
        get_vr = {k: _vr_array([vr for _, vr in spec["gets"][k]]) for k in _KINDS}
        for i in range(n):
            status[i], message[i] = self.sample(spec, set_vr, get_vr, sets, gets, i)
        cols = {"sample": np.arange(start, stop, dtype=np.int64)}
        cols.update(drawn)
        for k in _KINDS:
            for j, (name, _) in enumerate(spec["gets"][k]):
                col = gets[k][:, j]
                cols[name] = col.astype(bool) if k == "Boolean" else col
        cols["status"], cols["message"] = status, message
        return cols

    def sample(self, spec, set_vr, get_vr, sets, gets, i):
        """Sample i of the batch: its status and message; its outputs into row i of `gets`."""
        f, c = self.f, self.c
        self.messages.clear()
        if f["fmi2Reset"](c) > 1:
            return REFUSED, self._refusal("fmi2Reset")
        for k in _KINDS:
            row = sets[k][i]
            if len(row) and f[f"fmi2Set{k}"](c, set_vr[k], len(row), _ptr(row, k)) > 1:
                return REFUSED, self._refusal(f"fmi2Set{k}")
        for name, args in (("fmi2SetupExperiment", (0, 0.0, 0.0, 0, 0.0)),
                           ("fmi2EnterInitializationMode", ()), ("fmi2ExitInitializationMode", ())):
            if f[name](c, *args) > 1:
                return REFUSED, self._refusal(name)
        s = f["fmi2DoStep"](c, 0.0, spec["stop_time"], 1)
        if s > _DISCARD:
            return REFUSED, self._refusal("fmi2DoStep")
        for k in _KINDS:
            row = gets[k][i]
            if len(row) and f[f"fmi2Get{k}"](c, get_vr[k], len(row), _ptr(row, k)) > 1:
                return REFUSED, self._refusal(f"fmi2Get{k}")
        if not np.isfinite(gets["Real"][i]).all():
            return REFUSED, "a non-finite output"
        if s == _DISCARD or not spec["touchdown"]:
            return OK, ""
        return NO_TOUCHDOWN, f"no touchdown by t = {spec['stop_time']:g} s"

    def _refusal(self, call):
        return " | ".join(self.messages) or f"{call} failed"


def _vr_array(vrs):
    return (ctypes.c_uint * max(1, len(vrs)))(*vrs)


def _ptr(row, kind):
    return row.ctypes.data_as(ctypes.POINTER(_CTYPE[kind]))


"""The study file (TOML), read and checked against the FMU's modelDescription before any
descent runs: every name a parameter of the FMU, every value and every distribution's
support inside the variable's declared range. Errors name the file and the line."""

import difflib
import hashlib
import json
import math
import pathlib
import re
import tomllib
from dataclasses import dataclass, field

from .sampling import Choice, Distribution

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEFAULT_FMU = ROOT / "target" / "fmu" / "ParachuteDescent.fmu"
DEFAULT_STUDY = ROOT / "examples" / "studies" / "descent.toml"
SECTIONS = {"study", "nominal", "parameters", "wind"}
# the one step each sample takes [s]: the descent FMU ends it at the touchdown
STOP_TIME = 1e4
STUDY_KEYS = {"name", "fmu", "samples", "seed", "stop_time", "outputs"}
WIND_KEYS = {"scale", "rotate"}


class StudyError(Exception):
    """A study that cannot run, with the file and line it comes from."""


@dataclass
class Var:
    """An FMU variable as a study uses it."""
    name: str
    vr: int
    type: str  # Real, Integer, Enumeration or Boolean
    causality: str
    low: float = -math.inf
    high: float = math.inf
    items: dict = field(default_factory=dict)  # Enumeration: item name -> value

    @property
    def kind(self):
        """The FMI 2.0 call that sets it: Real, Integer (Enumerations too) or Boolean."""
        return "Integer" if self.type == "Enumeration" else self.type


@dataclass
class Study:
    """A checked study: what the workers need (`spec`) and what the summary reads."""
    path: pathlib.Path
    name: str
    fmu: pathlib.Path
    samples: int
    seed: int
    stop_time: float
    nominal: dict  # name -> coded value
    params: dict  # name -> Distribution (coded values)
    wind: dict  # "scale"/"rotate" -> Distribution
    outputs: list  # names
    variables: dict  # name -> Var
    start: dict = field(default_factory=dict)  # name -> the FMU's start value

    def spec(self):
        """Everything a batch needs, picklable: the FMU, the variables set and read, the
        draws."""
        v = self.variables
        sets = {k: [n for n in self.setting() if v[n].kind == k] for k in ("Real", "Integer", "Boolean")}
        gets = {k: [n for n in self.outputs if v[n].kind == k] for k in ("Real", "Integer", "Boolean")}
        levels = int(self.value("wind_levels")) if self.wind else 0
        return {
            "fmu": str(self.fmu), "fmu_sha256": self.fmu_sha256(), "seed": self.seed,
            "stop_time": self.stop_time,
            "touchdown": "touchdown" in v,
            "sets": {k: [(n, v[n].vr) for n in names] for k, names in sets.items()},
            "gets": {k: [(n, v[n].vr) for n in names] for k, names in gets.items()},
            "nominal": {n: self.value(n) for n in self.setting()},
            "params": self.params,
            "wind": self.wind,
            "wind_levels": [(f"wind_e_{i}", f"wind_n_{i}") for i in range(1, levels + 1)],
        }

    def setting(self):
        """The variables each sample sets: the nominal design, the drawn ones and the wind."""
        names = list(self.nominal) + [n for n in self.params if n not in self.nominal]
        if self.wind:
            levels = int(self.value("wind_levels"))
            for i in range(1, levels + 1):
                names += [n for n in (f"wind_e_{i}", f"wind_n_{i}") if n not in names]
        return names

    def value(self, name):
        """The nominal value of `name`: the study's, or the FMU's start value."""
        return self.nominal[name] if name in self.nominal else self.start[name]

    def columns(self):
        """The drawn inputs' columns, in order."""
        return list(self.params) + [f"wind.{k}" for k in self.wind]

    def fmu_sha256(self):
        return hashlib.sha256(self.fmu.read_bytes()).hexdigest()

    def fingerprint(self):
        """What makes two runs the same study: the checked contents and the FMU's bytes (not
        the number of samples: a larger study reuses the rows of a smaller one)."""
        body = {"seed": self.seed, "stop_time": self.stop_time,
                "nominal": self.nominal, "outputs": self.outputs,
                "params": {n: vars(d) | {"dist": d.kind} for n, d in self.params.items()},
                "wind": {n: vars(d) | {"dist": d.kind} for n, d in self.wind.items()},
                "fmu_sha256": self.fmu_sha256()}
        return json.loads(json.dumps(body, default=_plain))


def _plain(x):
    if hasattr(x, "tolist"):
        return x.tolist()
    if hasattr(x, "__dict__"):
        return vars(x) | {"dist": getattr(x, "kind", type(x).__name__)}
    return str(x)


def line_of(text, section, key=None):
    """The 1-based line of `[section.key]`, of `key =` in [section] or of `[section]` itself
    (0 if none is found)."""
    header, found = None, 0
    for no, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        m = re.match(r"^\[\s*([^\]]+?)\s*\]", line)
        if m:
            header = m.group(1).replace('"', "").replace(" ", "")
            if key is None and header == section or key is not None and header == f"{section}.{key}":
                return no
            continue
        if header == section and key is not None and re.match(
                rf'^"?{re.escape(key)}"?\s*=', line):
            return no
    return found


def load(path, fmu=None, samples=None, seed=None):
    """The study at `path`, checked; `fmu`, `samples` and `seed` override the file's."""
    path = pathlib.Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise StudyError(f"{path}: {e.strerror}") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: malformed TOML: {e}") from None
    return _Checker(path, text, doc).study(fmu, samples, seed)


class _Checker:
    def __init__(self, path, text, doc):
        self.path, self.text, self.doc = path, text, doc

    def fail(self, msg, section, key=None):
        line = line_of(self.text, section, key)
        raise StudyError(f"{self.path}:{line}: {msg}" if line else f"{self.path}: {msg}")

    def table(self, name):
        t = self.doc.get(name, {})
        if not isinstance(t, dict):
            self.fail(f"[{name}] must be a table", name)
        return t

    def study(self, fmu, samples, seed):
        for k in self.doc:
            if k not in SECTIONS:
                self.fail(f"unknown section [{k}]: expected {', '.join(sorted(SECTIONS))}", k)
        s = self.table("study")
        for k in s:
            if k not in STUDY_KEYS:
                self.fail(f"unknown key {k!r} in [study]: expected {', '.join(sorted(STUDY_KEYS))}", "study", k)
        fmu = pathlib.Path(fmu) if fmu else (self.path.parent / s["fmu"] if "fmu" in s else DEFAULT_FMU)
        if not fmu.is_file():
            self.fail(f"the FMU {fmu} is missing (`cargo xtask fmu` builds the project's)", "study", "fmu")
        self.variables, self.start = _variables(fmu)
        self.fmu_label = fmu.name
        samples = samples if samples is not None else s.get("samples", 1000)
        seed = seed if seed is not None else s.get("seed", 0)
        if not (isinstance(samples, int) and not isinstance(samples, bool) and samples >= 1):
            self.fail(f"samples = {samples!r}: expected an integer >= 1", "study", "samples")
        if not (isinstance(seed, int) and not isinstance(seed, bool) and seed >= 0):
            self.fail(f"seed = {seed!r}: expected an integer >= 0", "study", "seed")
        stop = s.get("stop_time", STOP_TIME)
        try:
            stop = float(stop)
        except (TypeError, ValueError):
            stop = math.nan
        if not (math.isfinite(stop) and stop > 0):
            self.fail(f"stop_time = {s.get('stop_time')!r}: expected a number > 0", "study", "stop_time")
        nominal = {n: self.coded("nominal", n, v) for n, v in self.table("nominal").items()}
        params = {n: self.distribution("parameters", n, spec) for n, spec in self.table("parameters").items()}
        st = Study(self.path, s.get("name", self.path.stem), fmu, samples, seed, stop, nominal,
                   params, {}, self.outputs(s), self.variables, self.start)
        st.wind = self.wind(st)
        return st

    def var(self, section, name):
        v = self.variables.get(name)
        if v is None:
            close = difflib.get_close_matches(name, self.variables, n=3)
            hint = f"; did you mean {', '.join(close)}?" if close else ""
            self.fail(f"{name!r} is not a variable of {self.fmu_name()}{hint}", section, name)
        if v.causality != "parameter":
            self.fail(f"{name!r} is a {v.causality} of {self.fmu_name()}, not a parameter: a study "
                      f"sets parameters only", section, name)
        return v

    def fmu_name(self):
        return self.fmu_label

    def coded(self, section, name, value, v=None):
        """`value` as the FMU codes it (an Enumeration's item by name or value, a Boolean as
        true/false), checked against the variable's declared range."""
        v = v or self.var(section, name)
        ok = True
        if v.type == "Boolean":
            ok = isinstance(value, bool)
        elif v.type == "Enumeration":
            if isinstance(value, str):
                ok, value = value in v.items, v.items.get(value)
            else:
                ok = isinstance(value, int) and not isinstance(value, bool) and value in v.items.values()
        elif v.type == "Integer":
            ok = isinstance(value, int) and not isinstance(value, bool) and v.low <= value <= v.high
        else:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) \
                and math.isfinite(value) and v.low <= value <= v.high
            value = float(value) if ok else value
        if not ok:
            self.fail(f"{name} = {value!r} is not a value of the {v.type} {name} "
                      f"({_declared(v)})", section, name)
        return value

    def distribution(self, section, name, spec, v=None, check=True):
        v = v or self.var(section, name)
        if not isinstance(spec, dict):
            self.fail(f"{name} needs a table such as {{ dist = \"normal\", mean = 1, sd = 0.1 }}", section, name)
        if spec.get("dist") == "choice" and isinstance(spec.get("values"), list) and check:
            spec = dict(spec, values=[self.coded(section, name, x, v) for x in spec["values"]])
        try:
            d = Distribution.of(spec)
        except (ValueError, TypeError) as e:
            self.fail(f"{name}: {e}", section, name)
        if check and not isinstance(d, Choice):
            if v.type != "Real":
                self.fail(f"{name} is a {v.type}: only a choice can draw it", section, name)
            lo, hi = d.support
            if lo < v.low or hi > v.high:
                self.fail(f"{name}: the {d.kind} distribution's support [{lo:g}, {hi:g}] leaves "
                          f"its declared range [{v.low:g}, {v.high:g}]; truncate it to the range "
                          f"(low, high)", section, name)
        return d

    def outputs(self, s):
        names = s.get("outputs")
        if names is None:
            return [n for n, v in self.variables.items() if v.causality == "output"]
        if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
            self.fail("outputs must be a list of variable names", "study", "outputs")
        for n in names:
            if n not in self.variables:
                self.fail(f"output {n!r} is not a variable of the FMU", "study", "outputs")
        return names

    def wind(self, st):
        """The wind's draws: `scale` multiplies every level's velocity, `rotate` turns it
        [deg, clockwise seen from above]; both keep each level inside its declared range."""
        w = self.table("wind")
        for k in w:
            if k not in WIND_KEYS:
                self.fail(f"unknown key {k!r} in [wind]: expected scale, rotate", "wind", k)
        if not w:
            return {}
        if "wind_levels" not in self.variables:
            self.fail("[wind] needs an FMU with wind levels (wind_levels, wind_e_i, wind_n_i)", "wind")
        real = Var("wind", 0, "Real", "parameter")
        out = {k: self.distribution("wind", k, w[k], real, check=False) for k in ("scale", "rotate") if k in w}
        levels = int(st.value("wind_levels"))
        drawn = [n for i in range(1, levels + 1) for n in (f"wind_e_{i}", f"wind_n_{i}") if n in st.params]
        if drawn:
            self.fail(f"{drawn[0]} is drawn in [parameters] and turned by [wind]: use one", "wind")
        if "scale" in out:
            lo, hi = _support_interval(out["scale"])
            if lo < 0:
                self.fail(f"scale: the support [{lo:g}, {hi:g}] includes negative factors", "wind", "scale")
            for i in range(1, levels + 1):
                e, n = (f"wind_e_{i}", f"wind_n_{i}")
                speed = math.hypot(st.value(e), st.value(n)) * hi
                bound = min(-self.variables[e].low, self.variables[e].high,
                            -self.variables[n].low, self.variables[n].high)
                if speed > bound:
                    self.fail(f"scale: the support's top {hi:g} takes level {i}'s wind to "
                              f"{speed:g} m/s, beyond its declared range +-{bound:g}; truncate it "
                              f"(high)", "wind", "scale")
        return out


def _support_interval(d):
    if isinstance(d, Choice):
        vals = [float(x) for x in d.values]
        return min(vals), max(vals)
    return d.support


def _declared(v):
    if v.type == "Enumeration":
        return "one of " + ", ".join(f"{k} ({x})" for k, x in v.items.items())
    if v.type == "Boolean":
        return "true or false"
    return f"declared range [{v.low:g}, {v.high:g}]"


def _variables(fmu):
    """The FMU's variables by name and their start values."""
    from fmpy import read_model_description
    md = read_model_description(str(fmu))
    out, start = {}, {}
    for sv in md.modelVariables:
        t = sv.declaredType
        low = sv.min if sv.min is not None else (t.min if t is not None else None)
        high = sv.max if sv.max is not None else (t.max if t is not None else None)
        items = {i.name: int(i.value) for i in t.items} if sv.type == "Enumeration" and t else {}
        out[sv.name] = Var(sv.name, sv.valueReference, sv.type, sv.causality,
                           float(low) if low is not None else -math.inf,
                           float(high) if high is not None else math.inf, items)
        if sv.start is not None:
            start[sv.name] = _start(sv)
    return out, start


def _start(sv):
    if sv.type == "Real":
        return float(sv.start)
    if sv.type == "Boolean":
        return sv.start in (True, "true", "1")
    return int(sv.start)

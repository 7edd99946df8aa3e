"""Draws: one counter-based stream per (seed, parameter), so that sample i's value of
parameter p depends only on (seed, p, i).

Each stream is numpy's Philox4x64 keyed by the SHA-256 of the seed and the parameter's name;
block b of its counter gives four 64-bit words, so sample i is word i % 4 of block i // 4. A
batch [start, stop) sets the counter to its first block and draws the words it needs at once:
the values do not depend on the batch size, on the number of workers or on the other
parameters (adding one leaves the others' draws unchanged). A word becomes a uniform in (0, 1)
by its top 53 bits plus a half (never 0 or 1), and each distribution maps it by its inverse
CDF, so that one word gives one value whatever the distribution.
"""

import hashlib
import math

import numpy as np
from scipy.special import ndtr, ndtri


def key(seed, name):
    """The Philox key (two 64-bit words) of parameter `name`'s stream under `seed`."""
    digest = hashlib.sha256(f"{int(seed)}\0{name}".encode()).digest()
    return np.frombuffer(digest[:16], dtype=np.uint64).copy()


def uniforms(seed, name, start, stop):
    """Uniforms in (0, 1) of samples start..stop-1 of the stream (seed, name)."""
    if stop <= start:
        return np.empty(0)
    first = start // 4
    gen = np.random.Philox(key=key(seed, name), counter=first)
    words = gen.random_raw(stop - 4 * first)[start - 4 * first:]
    return ((words >> np.uint64(11)).astype(np.float64) + 0.5) * 2.0**-53


class Distribution:
    """A distribution by its inverse CDF; `support` is the closed interval its values lie in
    (or the set of values of a choice)."""

    kinds = {}

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        Distribution.kinds[cls.kind] = cls

    @classmethod
    def of(cls, spec):
        """The distribution of a study's table `spec` ({"dist": kind, ...}); ValueError
        names what is wrong."""
        spec = dict(spec)
        spec.pop("source", None)
        kind = spec.pop("dist", None)
        if kind not in cls.kinds:
            raise ValueError(f"dist = {kind!r}: expected one of {', '.join(sorted(cls.kinds))}")
        sub = cls.kinds[kind]
        missing = [k for k in sub.required if k not in spec]
        unknown = [k for k in spec if k not in sub.required + sub.optional]
        if missing or unknown:
            raise ValueError(f"{kind} takes {', '.join(sub.required)}"
                             f"{' (and ' + ', '.join(sub.optional) + ')' if sub.optional else ''}"
                             f"; {'missing ' + ', '.join(missing) if missing else 'unknown ' + ', '.join(unknown)}")
        return sub(**spec)

    def draw(self, seed, name, start, stop):
        return self.ppf(uniforms(seed, name, start, stop))


def _number(name, v):
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ValueError(f"{name} = {v!r}: expected a finite number")
    return float(v)


class Normal(Distribution):
    """Normal(mean, sd), truncated to [low, high] where given."""
    kind, required, optional = "normal", ["mean", "sd"], ["low", "high"]

    def __init__(self, mean, sd, low=-math.inf, high=math.inf):
        self.mean, self.sd = _number("mean", mean), _number("sd", sd)
        self.low = -math.inf if low == -math.inf else _number("low", low)
        self.high = math.inf if high == math.inf else _number("high", high)
        if not self.sd > 0 or not self.low < self.high:
            raise ValueError("normal needs sd > 0 and low < high")
        self.support = (self.low, self.high)
        self._a, self._b = ndtr((self.low - self.mean) / self.sd), ndtr((self.high - self.mean) / self.sd)
        if not self._b > self._a:
            raise ValueError("normal: [low, high] holds no probability at double precision")

    def ppf(self, u):
        x = self.mean + self.sd * ndtri(self._a + u * (self._b - self._a))
        return np.clip(x, self.low, self.high)


class LogNormal(Distribution):
    """exp(Normal(mu, sigma)), truncated to [low, high] (> 0) where given."""
    kind, required, optional = "lognormal", ["mu", "sigma"], ["low", "high"]

    def __init__(self, mu, sigma, low=0.0, high=math.inf):
        if not (isinstance(low, (int, float)) and low >= 0):
            raise ValueError("lognormal: low must be >= 0")
        self.normal = Normal(mu, sigma, math.log(low) if low > 0 else -math.inf,
                             math.log(_number("high", high)) if high != math.inf else math.inf)
        self.support = (float(low), float(high))

    def ppf(self, u):
        return np.clip(np.exp(self.normal.ppf(u)), *self.support)


class Uniform(Distribution):
    kind, required, optional = "uniform", ["low", "high"], []

    def __init__(self, low, high):
        self.support = (_number("low", low), _number("high", high))
        if not self.support[0] < self.support[1]:
            raise ValueError("uniform needs low < high")

    def ppf(self, u):
        lo, hi = self.support
        return lo + u * (hi - lo)


class Triangular(Distribution):
    kind, required, optional = "triangular", ["low", "mode", "high"], []

    def __init__(self, low, mode, high):
        self.low, self.mode, self.high = (_number(k, v) for k, v in
                                          (("low", low), ("mode", mode), ("high", high)))
        if not (self.low <= self.mode <= self.high and self.low < self.high):
            raise ValueError("triangular needs low <= mode <= high and low < high")
        self.support = (self.low, self.high)

    def ppf(self, u):
        a, c, b = self.low, self.mode, self.high
        f = (c - a) / (b - a)
        left = a + np.sqrt(u * (b - a) * (c - a))
        right = b - np.sqrt((1.0 - u) * (b - a) * (b - c))
        return np.where(u < f, left, right)


class Choice(Distribution):
    """One of `values`, with `weights` (equal where not given)."""
    kind, required, optional = "choice", ["values"], ["weights"]

    def __init__(self, values, weights=None):
        if not isinstance(values, list) or not values:
            raise ValueError("choice needs a non-empty list of values")
        w = [1.0] * len(values) if weights is None else weights
        if not isinstance(w, list) or len(w) != len(values):
            raise ValueError("choice: weights must be a list as long as values")
        w = np.array([_number("weight", x) for x in w])
        if (w < 0).any() or not w.sum() > 0:
            raise ValueError("choice: weights must be >= 0 and not all 0")
        self.values = list(values)
        self.weights = w / w.sum()
        self._cdf = np.cumsum(self.weights)
        self._cdf[-1] = 1.0
        self.support = self.values

    def index(self, u):
        """The index into `values` of each uniform."""
        return np.searchsorted(self._cdf, u, side="right")

    def ppf(self, u):
        return np.asarray(self.values)[self.index(u)]

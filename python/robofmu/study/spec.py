"""A study file (TOML): what to simulate, what to vary, what to keep; checked against the
model descriptions before any run starts, and expanded into the list of runs.

    name = "zoro1_pid_monte_carlo"
    system = "../packaging/systems/Zoro1_PID.ssp"   # or an FMU: "../dist/MobileFlex2.fmu";
                                                 # relative to this file, else to the cwd
    stop_time = 2.0
    step = 1e-3
    tolerance = 1e-8                             # optional, fmi2SetupExperiment's

    [fixed]                                      # set in every run
    "robot.payload.mass" = 0.5

    [random]                                     # only when a parameter has a distribution
    runs = 1000
    seed = 7

    [[vary]]
    name = "robot.link[2].mass"                  # a variable of the FMU ("component.variable"
    also = []                                    #   in a system); `also` gets the same value
    distribution = { kind = "uniform", low = 1.6, high = 2.4 }   # or normal(mean, std),
                                                 #   log-uniform(low, high)
    # values = [0.1, 0.2]                        # a list, or
    # grid = { from = 0.5, to = 2.0, num = 4, scale = "linear" }  # (scale "log" too)

    [[keep]]
    variable = "robot.tau[2]"
    stat = "max_abs"                             # final | max_abs | rms | series
    # every = 10                                 # series: keep every 10th sample

    [plot]
    quantity = "max_abs(robot.tau[2])"           # optional: the column the summary shows

Lists and grids of all parameters combine as a Cartesian product; random studies draw every
parameter independently, run i from numpy's generator seeded by SeedSequence(seed,
spawn_key=(i,)), so a run's values depend on the seed and its index only.
"""
import dataclasses
import hashlib
import itertools
import math
import os
import tempfile
import tomllib
import zipfile

import numpy as np

STATS = ("final", "max_abs", "rms", "series")
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"),
                 "log-uniform": ("low", "high")}
SETTABLE_TYPES = ("Real", "Integer", "Enumeration")


class StudyError(ValueError):
    """A study file that cannot run: the message names the entry."""


@dataclasses.dataclass(frozen=True)
class Variable:
    """What a study needs of one variable of one component."""
    component: str
    name: str
    type: str
    causality: str
    value_reference: int
    min: float | None
    max: float | None


@dataclasses.dataclass(frozen=True)
class Parameter:
    name: str
    targets: tuple
    values: tuple | None = None
    distribution: tuple | None = None  # (kind, a, b)

    def sample(self, rng):
        kind, a, b = self.distribution
        if kind == "uniform":
            return float(rng.uniform(a, b))
        if kind == "normal":
            return float(rng.normal(a, b))
        return float(math.exp(rng.uniform(math.log(a), math.log(b))))


@dataclasses.dataclass(frozen=True)
class Keep:
    variable: str
    stat: str
    every: int = 1

    @property
    def column(self):
        return f"{self.stat}({self.variable})"


@dataclasses.dataclass(frozen=True)
class Study:
    name: str
    system: str          # absolute path of the .fmu or .ssp
    stop_time: float
    step: float
    tolerance: float | None
    fixed: tuple         # ((target, value), ...)
    parameters: tuple
    keep: tuple
    runs: int | None     # random studies
    seed: int | None
    plot_quantity: str
    digest: str          # of the study file and the archive: resume refuses another study

    @property
    def steps(self):
        return int(round(self.stop_time / self.step))

    @property
    def random(self):
        return self.runs is not None

    def cases(self):
        """[(run index, {parameter name: value})] of every run, in index order."""
        if self.random:
            out = []
            for i in range(self.runs):
                rng = np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(i,)))
                out.append((i, {p.name: p.sample(rng) for p in self.parameters}))
            return out
        combos = itertools.product(*(p.values for p in self.parameters))
        return [(i, dict(zip((p.name for p in self.parameters), c))) for i, c in enumerate(combos)]

    def settings(self, values):
        """{target: value} of one run: the fixed settings, then the varied ones."""
        out = dict(self.fixed)
        for p in self.parameters:
            for t in p.targets:
                out[t] = values[p.name]
        return out


def _number(entry, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise StudyError(f"{entry}: {key} must be a finite number, not {value!r}")
    return float(value)


def _table(doc, key, entry):
    v = doc.get(key, {})
    if not isinstance(v, dict):
        raise StudyError(f"{entry}: [{key}] must be a table")
    return v


def variables(system):
    """{"component.variable" (or "variable" for an FMU): Variable} of the archive, and the
    connected inputs of a system (which a study must not set)."""
    import fmpy
    from fmpy.ssp.ssd import read_ssd

    def of(component, md):
        out = {}
        for v in md.modelVariables:
            lo = None if v.min is None else float(v.min)
            hi = None if v.max is None else float(v.max)
            key = f"{component}.{v.name}" if component else v.name
            out[key] = Variable(component, v.name, v.type, v.causality, v.valueReference, lo, hi)
        return out

    if system.endswith(".fmu"):
        return of("", fmpy.read_model_description(system)), set()
    ssd = read_ssd(system)
    out = {}
    with tempfile.TemporaryDirectory() as tmp, zipfile.ZipFile(system) as z:
        for c in ssd.system.elements:
            fmu = z.extract(c.source, tmp)
            out.update(of(c.name, fmpy.read_model_description(fmu)))
    connected = {f"{c.endElement}.{c.endConnector}" for c in ssd.system.connections}
    return out, connected


def _check_value(entry, var, value):
    if var.min is not None and value < var.min:
        raise StudyError(f"{entry}: value {value!r} is below the minimum {var.min!r} of {var.component + '.' if var.component else ''}{var.name}")
    if var.max is not None and value > var.max:
        raise StudyError(f"{entry}: value {value!r} is above the maximum {var.max!r} of {var.component + '.' if var.component else ''}{var.name}")
    if var.type in ("Integer", "Enumeration") and value != int(value):
        raise StudyError(f"{entry}: {var.name} is an {var.type}, {value!r} is not an integer")


def _settable(entry, name, known, connected):
    if name not in known:
        raise StudyError(f"{entry}: unknown parameter name {name!r}")
    var = known[name]
    if var.causality not in ("parameter", "input") or name in connected:
        raise StudyError(f"{entry}: {name!r} cannot be set by a study (causality {var.causality}"
                         f"{', connected in the system' if name in connected else ''})")
    if var.type not in SETTABLE_TYPES:
        raise StudyError(f"{entry}: {name!r} is a {var.type}; a study sets Real, Integer, Enumeration")
    return var


def _values(entry, p):
    given = [k for k in ("values", "grid", "distribution") if k in p]
    if len(given) != 1:
        raise StudyError(f"{entry}: give exactly one of values, grid, distribution (got {given or 'none'})")
    if "values" in p:
        vs = p["values"]
        if not isinstance(vs, list) or not vs:
            raise StudyError(f"{entry}: values must be a non-empty list")
        return tuple(_number(entry, "values", v) for v in vs), None
    if "grid" in p:
        g = p["grid"]
        if not isinstance(g, dict) or set(g) - {"from", "to", "num", "scale"} or not {"from", "to", "num"} <= set(g):
            raise StudyError(f"{entry}: grid must be {{ from, to, num, scale = \"linear\" | \"log\" }}, not {g!r}")
        lo, hi = _number(entry, "grid.from", g["from"]), _number(entry, "grid.to", g["to"])
        num, scale = g["num"], g.get("scale", "linear")
        if not isinstance(num, int) or isinstance(num, bool) or num < 1:
            raise StudyError(f"{entry}: grid.num must be a positive integer, not {num!r}")
        if scale == "linear":
            return tuple(float(v) for v in np.linspace(lo, hi, num)), None
        if scale == "log":
            if lo <= 0 or hi <= 0:
                raise StudyError(f"{entry}: a log grid needs from, to > 0")
            return tuple(float(v) for v in np.geomspace(lo, hi, num)), None
        raise StudyError(f"{entry}: grid.scale must be \"linear\" or \"log\", not {scale!r}")
    d = p["distribution"]
    kind = d.get("kind") if isinstance(d, dict) else None
    if kind not in DISTRIBUTIONS:
        raise StudyError(f"{entry}: distribution.kind must be one of {', '.join(DISTRIBUTIONS)}, not {kind!r}")
    a_key, b_key = DISTRIBUTIONS[kind]
    if set(d) != {"kind", a_key, b_key}:
        raise StudyError(f"{entry}: a {kind} distribution is {{ kind, {a_key}, {b_key} }}, not {sorted(d)}")
    a, b = _number(entry, a_key, d[a_key]), _number(entry, b_key, d[b_key])
    if kind == "normal" and b <= 0:
        raise StudyError(f"{entry}: normal std must be > 0, not {b!r}")
    if kind != "normal" and not a < b:
        raise StudyError(f"{entry}: {kind} needs low < high, not {a!r}, {b!r}")
    if kind == "log-uniform" and a <= 0:
        raise StudyError(f"{entry}: log-uniform needs low > 0, not {a!r}")
    return None, (kind, a, b)


def load(path):
    """The Study of a TOML file, refused (StudyError naming the entry) when anything in it
    cannot run: unknown names, values outside min/max, malformed lists, grids, distributions."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
        doc = tomllib.loads(raw.decode())
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as e:
        raise StudyError(f"{path}: {e}") from None
    base = os.path.dirname(os.path.abspath(path))
    allowed = {"name", "description", "system", "stop_time", "step", "tolerance", "fixed",
               "random", "vary", "keep", "plot"}
    if set(doc) - allowed:
        raise StudyError(f"{path}: unknown entries {sorted(set(doc) - allowed)}")
    for key in ("name", "system", "stop_time", "step"):
        if key not in doc:
            raise StudyError(f"{path}: `{key}` is missing")
    name = doc["name"]
    if not isinstance(name, str) or not name or not all(ch.isalnum() or ch in "_-." for ch in name):
        raise StudyError(f"{path}: name must be a file-name-safe string, not {name!r}")
    # The system path is relative to the study file (so a study runs from any folder), else
    # to the working directory.
    system = doc["system"]
    candidates = [os.path.join(base, system), os.path.abspath(system)]
    system = next((c for c in candidates if os.path.isfile(c)), None)
    if system is None or not system.endswith((".fmu", ".ssp")):
        raise StudyError(f"{path}: system {doc['system']!r} is not an existing .fmu or .ssp file")
    stop, step = _number("stop_time", "stop_time", doc["stop_time"]), _number("step", "step", doc["step"])
    if stop <= 0 or step <= 0 or abs(round(stop / step) * step - stop) > 1e-9 * stop:
        raise StudyError(f"{path}: stop_time {stop} must be a positive whole number of steps {step}")
    tol = doc.get("tolerance")
    if tol is not None and _number("tolerance", "tolerance", tol) <= 0:
        raise StudyError(f"{path}: tolerance must be > 0")
    try:
        known, connected = variables(system)
    except Exception as e:  # noqa: BLE001 - any unreadable archive is the study's error
        raise StudyError(f"{path}: cannot read {system}: {e}") from None

    fixed = []
    for target, value in _table(doc, "fixed", path).items():
        entry = f"fixed.{target!r}"
        var = _settable(entry, target, known, connected)
        value = _number(entry, "value", value)
        _check_value(entry, var, value)
        fixed.append((target, value))

    vary = doc.get("vary", [])
    if not isinstance(vary, list) or not vary or not all(isinstance(v, dict) for v in vary):
        raise StudyError(f"{path}: at least one [[vary]] table is needed")
    params, seen = [], set()
    for k, p in enumerate(vary):
        entry = f"vary[{k}] ({p.get('name', '?')!r})"
        if set(p) - {"name", "also", "values", "grid", "distribution"}:
            raise StudyError(f"{entry}: unknown keys {sorted(set(p) - {'name', 'also', 'values', 'grid', 'distribution'})}")
        also = p.get("also", [])
        if "name" not in p or not isinstance(also, list):
            raise StudyError(f"{entry}: needs a name (and `also` as a list)")
        targets = (p["name"], *also)
        for t in targets:
            if t in seen or t in dict(fixed):
                raise StudyError(f"{entry}: {t!r} is set twice")
            seen.add(t)
        values, dist = _values(entry, p)
        tvars = [_settable(entry, t, known, connected) for t in targets]
        for var in tvars:
            for v in values or ():
                _check_value(entry, var, v)
            if dist and dist[0] != "normal":
                _check_value(entry, var, dist[1])
                _check_value(entry, var, dist[2])
        params.append(Parameter(p["name"], targets, values, dist))

    random = [p for p in params if p.distribution]
    rnd = _table(doc, "random", path)
    runs = seed = None
    if random:
        if len(random) != len(params):
            raise StudyError(f"{path}: mix of distributions and values/grids: a study is either random or a grid")
        runs, seed = rnd.get("runs"), rnd.get("seed")
        if set(rnd) != {"runs", "seed"} or not all(isinstance(x, int) and not isinstance(x, bool) and x >= 0 for x in (runs, seed)) or runs < 1:
            raise StudyError(f"{path}: [random] needs runs (> 0) and seed (>= 0) as integers, not {rnd!r}")
    elif rnd:
        raise StudyError(f"{path}: [random] is given but no parameter has a distribution")

    keep = doc.get("keep", [])
    if not isinstance(keep, list) or not keep:
        raise StudyError(f"{path}: at least one [[keep]] table is needed")
    kept = []
    for k, q in enumerate(keep):
        entry = f"keep[{k}] ({q.get('variable', '?')!r})"
        if not isinstance(q, dict) or set(q) - {"variable", "stat", "every"} or "variable" not in q:
            raise StudyError(f"{entry}: a keep is {{ variable, stat, every }}")
        if q["variable"] not in known:
            raise StudyError(f"{entry}: unknown variable {q['variable']!r}")
        if known[q["variable"]].type != "Real":
            raise StudyError(f"{entry}: only Real variables are kept")
        stat, every = q.get("stat", "final"), q.get("every", 1)
        if stat not in STATS:
            raise StudyError(f"{entry}: stat must be one of {', '.join(STATS)}, not {stat!r}")
        if not isinstance(every, int) or isinstance(every, bool) or every < 1 or (stat != "series" and every != 1):
            raise StudyError(f"{entry}: every must be a positive integer, for a series only")
        kept.append(Keep(q["variable"], stat, every))
    columns = [q.column for q in kept]
    if len(set(columns)) != len(columns):
        raise StudyError(f"{path}: a quantity is kept twice")
    plot = _table(doc, "plot", path)
    scalar = [q.column for q in kept if q.stat != "series"]
    if not scalar:
        raise StudyError(f"{path}: keep at least one scalar (final, max_abs, rms) for the summary plot")
    quantity = plot.get("quantity", scalar[0])
    if set(plot) - {"quantity"} or quantity not in scalar:
        raise StudyError(f"{path}: plot.quantity must be one of the kept scalars {scalar}, not {quantity!r}")

    study = Study(name=name, system=system, stop_time=stop, step=step, tolerance=tol,
                  fixed=tuple(fixed), parameters=tuple(params), keep=tuple(kept), runs=runs,
                  seed=seed, plot_quantity=quantity, digest="")
    # Sampled values are checked too (a normal distribution can leave min/max), all of them
    # before the first run.
    for i, values in study.cases():
        for p in params:
            for t in p.targets:
                _check_value(f"vary ({p.name!r}), run {i}", known[t], values[p.name])
    h = hashlib.sha256(raw)
    with open(system, "rb") as f:
        h.update(f.read())
    return dataclasses.replace(study, digest=h.hexdigest())

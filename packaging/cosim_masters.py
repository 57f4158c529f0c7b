"""Run an SSP co-simulation system in three independent masters and return the same record.

- fmpy.ssp (fmpy.ssp.simulation.simulate_ssp): Jacobi. All connectors start at 0 (no
  propagation in initialisation mode); every FMU steps with the values collected after the
  previous step; fmpy accumulates the time as t += h in floating point. fmpy does not apply
  the SSD's inline ParameterBindings itself, so they are read here and passed as its
  parameter set.
- libcosim (libcosimpy.CosimExecution.from_ssp_file): Jacobi, fixed step; integer
  nanosecond clock; passes a NULL fmuResourceLocation; applies the first parameter set of
  every component; propagates connected values during initialisation.
- ecos (ecospy.EcosSimulation): fixed-step, models stepped in parallel (Jacobi); parameter
  set chosen by name ("initial"); like libcosim it passes connected values on during
  initialisation (its records equal libcosim's to 1e-14, tests/python/test_control_masters.py).
- OMSimulator (OpenModelica's master, the prebuilt command-line tool of
  shared/tools/fmi-checkers beside the repository, or of $ROBOFMU_CHECKERS), driven by a
  Lua script: imports the SSP (it needs its own `oms-ma` fixed-step annotation on the system,
  which packaging/systems.rs writes), applies the SSD's parameter bindings itself, solves the
  connections in initialisation (like libcosim), then steps its fixed-step master ("ma":
  every FMU steps from the values of the previous communication point, Jacobi) and records
  every signal at every communication point into a CSV result.

`run(master, ssp, names, stop, step, overrides)` returns {"time": t, "<component>.<variable>":
values} sampled after every communication step, t = (k + 1) h for k = 0 .. n - 1.
`overrides` {"<component>.<parameter>": value} are applied on top of the SSD's bindings
(fmpy and libcosim).

What is sampled differs in one respect: fmpy and libcosim read every output right after the
step, ecos after it has passed the values on along the connections, so an output that
depends directly on a connected input (a controller's torque) is already re-evaluated with
the new inputs there. Inputs (the torque a robot receives) are sampled alike everywhere.
"""
import os

import numpy as np

STEP = 1e-3


def ssp_parameters(ssp):
    """{component: {variable: value}} of the inline parameter bindings of the SSD: a float for
    ssv:Real, a bool for ssv:Boolean (xs:boolean, "true"/"1" or "false"/"0")."""
    from fmpy.ssp.ssd import read_ssd
    from robofmu.ssp_bindings import component_bindings

    return {c.name: component_bindings(c) for c in read_ssd(ssp).system.elements}


def _steps(stop, step):
    return int(round(stop / step))


def run_fmpy(ssp, names, stop, step=STEP, overrides=None):
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    pset = ParameterSet(name="initial")
    for comp, values in ssp_parameters(ssp).items():
        for var, value in values.items():
            # fmpy's set_value chooses the FMI call from the model description and sets a
            # Boolean to `value != 0.0`: a Python bool or a float, never the SSD's text.
            kind = "Boolean" if isinstance(value, bool) else "Real"
            pset.parameters.append(Parameter(name=f"{comp}.{var}", type=kind, value=value))
    for name, value in (overrides or {}).items():
        pset.parameters.append(Parameter(name=name, type="Real", value=value))
    # fmpy runs `while time < stop_time` with t accumulated by +h: stop half a step early to
    # get exactly n steps.
    n = _steps(stop, step)
    res = simulate_ssp(ssp, stop_time=(n - 0.5) * step, step_size=step, parameter_set=pset)
    out = {"time": res["time"] + step}
    for name in names:
        out[name] = np.asarray(res[name], dtype=float)
    return out


def run_libcosim(ssp, names, stop, step=STEP, overrides=None):
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_ssp_file(ssp_path=os.path.abspath(ssp), step_size=int(round(step * 1e9)))
    index = {s.name.decode(): s.index for s in ex.slave_infos()}

    def ref(name):
        comp, var = name.split(".", 1)
        vr = next(v.reference for v in ex.slave_variables(index[comp]) if v.name.decode() == var)
        return index[comp], vr

    for name, value in (overrides or {}).items():
        ex.real_initial_value(*ref(name), float(value))
    refs = {name: ref(name) for name in names}
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    n = _steps(stop, step)
    out = {name: np.empty(n) for name in names}
    for k in range(n):
        if not ex.step():
            raise RuntimeError(f"libcosim step {k} failed")
        for name, (slave, vr) in refs.items():
            out[name][k] = obs.last_real_values(slave, [vr])[0]
    out["time"] = (np.arange(n) + 1) * step
    return out


def run_ecos(ssp, names, stop, step=STEP, overrides=None):
    from ecospy.EcosSimulation import EcosSimulation

    if overrides:
        raise NotImplementedError("parameter overrides are not wired for ecos")
    sim = EcosSimulation(step_size=step, ssp_path=os.path.abspath(ssp))
    try:
        sim.init(parameter_set="initial")
        n = _steps(stop, step)
        out = {name: np.empty(n) for name in names}
        ident = {name: name.replace(".", "::", 1) for name in names}
        for k in range(n):
            sim.step(1)
            for name in names:
                out[name][k] = sim.get_real(ident[name])
        out["time"] = (np.arange(n) + 1) * step
        sim.terminate()
    finally:
        sim.free()
    return out


def checkers_dir():
    """The prebuilt FMI checkers and OMSimulator: $ROBOFMU_CHECKERS, else
    shared/tools/fmi-checkers beside the repository."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    return os.environ.get("ROBOFMU_CHECKERS",
                          os.path.join(os.path.dirname(root), "shared", "tools", "fmi-checkers"))


def omsimulator_command():
    exe = os.path.join(checkers_dir(), "omsimulator", "bin", "OMSimulator")
    if not os.path.exists(exe):
        raise FileNotFoundError(f"{exe}: no OMSimulator (ROBOFMU_CHECKERS names the folder of the checkers)")
    return exe


def _lua(text):
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def run_omsimulator(ssp, names, stop, step=STEP, overrides=None):
    import csv
    import subprocess
    import tempfile

    from fmpy.ssp.ssd import read_ssd

    system = read_ssd(ssp).system.name
    n = _steps(stop, step)
    with tempfile.TemporaryDirectory(prefix="robofmu-oms-") as tmp:
        result = os.path.join(tmp, "result.csv")
        lines = [f"model, status = oms_importFile({_lua(os.path.abspath(ssp))})",
                 "if status ~= 0 then os.exit(2) end",
                 f"oms_setTempDirectory({_lua(tmp)})",
                 f"oms_setResultFile(model, {_lua(result)}, 1)",
                 f"oms_setLoggingInterval(model, {step!r})",
                 f"oms_setFixedStepSize(model .. {_lua('.' + system)}, {step!r})",
                 "oms_setStartTime(model, 0.0)",
                 f"oms_setStopTime(model, {n * step!r})",
                 "if oms_instantiate(model) ~= 0 then os.exit(3) end"]
        for name, value in (overrides or {}).items():
            lines.append(f"if oms_setReal(model .. {_lua('.' + system + '.' + name)}, {float(value)!r}) ~= 0 "
                         "then os.exit(4) end")
        lines += ["if oms_initialize(model) ~= 0 then os.exit(5) end",
                  "if oms_simulate(model) ~= 0 then os.exit(6) end",
                  "oms_terminate(model)", "oms_delete(model)"]
        script = os.path.join(tmp, "run.lua")
        with open(script, "w") as f:
            f.write("\n".join(lines) + "\n")
        p = subprocess.run([omsimulator_command(), script], cwd=tmp, capture_output=True, text=True)
        log = (p.stdout + p.stderr).strip()
        if p.returncode != 0 or any(l.lstrip().startswith("error:") for l in log.splitlines()):
            raise RuntimeError(f"OMSimulator on {ssp}: exit {p.returncode}\n{log[-3000:]}")
        with open(result, newline="") as f:
            rows = [r for r in csv.reader(f) if r]
    header = rows[0]
    data = np.array([[float(v) for v in r] for r in rows[1:]])
    t = data[:, header.index("time")]
    # A row at t = 0 (after initialisation), then two per communication point: right after the
    # step, and after the values were passed on along the connections (inputs updated, the
    # outputs that depend on them re-evaluated). The second one is kept, as ecos samples.
    after = np.append(t[1:] != t[:-1], True) & (t > 0.5 * step)
    out = {"time": (np.arange(n) + 1) * step}
    if after.sum() != n or np.abs(t[after] - out["time"]).max() > 1e-9:
        raise RuntimeError(f"OMSimulator on {ssp}: {after.sum()} communication points after t = 0, {n} wanted")
    for name in names:
        # Signals are named <model>.<system>.<component>.<variable>.
        col = next((c for c in header if c.endswith(f".{system}.{name}")), None)
        if col is None:
            raise KeyError(f"OMSimulator on {ssp}: no signal {name} in its result")
        out[name] = data[after, header.index(col)]
    return out


MASTERS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos, "omsimulator": run_omsimulator}


def run(master, ssp, names, stop, step=STEP, overrides=None):
    return MASTERS[master](ssp, names, stop, step, overrides)


def joint_names(n, component, var):
    return [f"{component}.{var}[{i}]" for i in range(1, n + 1)]

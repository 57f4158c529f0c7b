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
    """{component: {variable: value}} of the inline parameter bindings of the SSD."""
    from fmpy.ssp.ssd import read_ssd

    out = {}
    for c in read_ssd(ssp).system.elements:
        values = {}
        for b in c.parameterBindings:
            for ps in b.parameterValues:
                for p in ps.parameters:
                    values[p.name] = float(p.value)
        out[c.name] = values
    return out


def _steps(stop, step):
    return int(round(stop / step))


def run_fmpy(ssp, names, stop, step=STEP, overrides=None):
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from fmpy.ssp.simulation import simulate_ssp

    pset = ParameterSet(name="initial")
    for comp, values in ssp_parameters(ssp).items():
        for var, value in values.items():
            pset.parameters.append(Parameter(name=f"{comp}.{var}", type="Real", value=value))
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


MASTERS = {"fmpy": run_fmpy, "libcosim": run_libcosim, "ecos": run_ecos}


def run(master, ssp, names, stop, step=STEP, overrides=None):
    return MASTERS[master](ssp, names, stop, step, overrides)


def joint_names(n, component, var):
    return [f"{component}.{var}[{i}]" for i in range(1, n + 1)]

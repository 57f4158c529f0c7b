"""One run of a study, in a Dask worker: an FMU alone, or an SSP system co-simulated with a
fixed-step Jacobi master (every FMU steps from t_k to t_k + h with the inputs its connections
carried at t_k), as libcosim and fmpy.ssp do.

The archive arrives as bytes (a Dask dependency, so that workers need no shared file system)
and is unzipped once per worker process: the FMU binaries stay loaded for the next runs, and
each run instantiates fresh FMU instances, so every run starts from the same state whatever
ran before it in that worker.
"""
import atexit
import ctypes
import os
import shutil
import tempfile
import time
import zipfile

import numpy as np
from fmpy import read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackAllocateMemoryTYPE,
                       fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE, free)
from fmpy.logging import addLoggerProxy

from robofmu.ssp_bindings import component_bindings

STATUS = {2: "discard", 3: "error", 4: "fatal"}

# Per worker process: archive digest -> _System (unzipped, binaries loaded).
_systems = {}
# Per worker process and study digest: archives unzipped and runs done (read by a test).
counts = {}


class _Component:
    """One FMU of a system: its binary loaded once, an instance per run."""

    def __init__(self, name, unzipped, parameters):
        self.name = name
        md = read_model_description(unzipped)
        self.vars = {v.name: v for v in md.modelVariables}
        self.parameters = parameters  # the system's bindings {variable: value}
        self.slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                               modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, settings):
        """{variable: value}, by type."""
        by_type = {}
        for n, v in settings.items():
            var = self.vars[n]
            by_type.setdefault(var.type, ([], []))
            by_type[var.type][0].append(var.valueReference)
            by_type[var.type][1].append(v)
        for t, (vrs, vals) in by_type.items():
            if t == "Real":
                self.slave.setReal(vrs, [float(v) for v in vals])
            elif t == "Boolean":
                self.slave.setBoolean(vrs, [bool(v) for v in vals])
            else:
                self.slave.setInteger(vrs, [int(v) for v in vals])


class _System:
    """The unzipped archive: components, connections (grouped per receiving component)."""

    def __init__(self, data, is_ssp):
        self.dir = tempfile.mkdtemp(prefix="robofmu-study-")
        atexit.register(shutil.rmtree, self.dir, True)
        archive = os.path.join(self.dir, "archive")
        with open(archive, "wb") as f:
            f.write(data)
        self.components = {}
        self.links = []  # (from component, [from vrs], to component, [to vrs])
        if not is_ssp:
            self.components[""] = _Component("fmu", _unzip(archive, os.path.join(self.dir, "fmu")), {})
            return
        from fmpy.ssp.ssd import read_ssd

        ssd = read_ssd(archive)
        with zipfile.ZipFile(archive) as z:
            for c in ssd.system.elements:
                fmu = z.extract(c.source, self.dir)
                self.components[c.name] = _Component(c.name, _unzip(fmu, fmu + ".d"),
                                                     component_bindings(c))
        grouped = {}
        for c in ssd.system.connections:
            grouped.setdefault((c.startElement, c.endElement), []).append((c.startConnector, c.endConnector))
        for (src, dst), pairs in grouped.items():
            self.links.append((self.components[src], self.components[src].vr([p[0] for p in pairs]),
                               self.components[dst], self.components[dst].vr([p[1] for p in pairs])))

    def split(self, name):
        """'component.variable' (or 'variable' of a lone FMU) -> (component, variable)."""
        if "" in self.components:
            return self.components[""], name
        comp, var = name.split(".", 1)
        return self.components[comp], var

    def propagate(self):
        """Jacobi: every connected output is read before any input is set, so a direct
        feedthrough (a PID's torque from its error) acts one step later, as in libcosim."""
        values = [src.slave.getReal(svr) for src, svr, _, _ in self.links]
        for (_, _, dst, dvr), v in zip(self.links, values):
            dst.slave.setReal(dvr, v)


def _unzip(path, into):
    with zipfile.ZipFile(path) as z:
        z.extractall(into)
    return into


def system(archive_data, digest, is_ssp):
    """The unzipped system of this worker process (unzipped on first use)."""
    c = counts.setdefault(digest, {"unzips": 0, "runs": 0})
    if digest not in _systems:
        _systems[digest] = _System(archive_data, is_ssp)
        c["unzips"] += 1
    c["runs"] += 1
    return _systems[digest]


def _stat(stat, samples):
    if stat == "final":
        return float(samples[-1])
    if stat == "max_abs":
        return float(np.max(np.abs(samples)))
    return float(np.sqrt(np.mean(samples * samples)))


def run(archive_data, study, index, values):
    """One row of the study: run `index` with parameter `values` {parameter name: value}.

    Kept quantities are sampled at t_k = k h, k = 0 .. n, after the master passed the values
    along the connections (so a robot's torque input is the one it integrates over the next
    step). A run that ends in fmi2Discard/Error/Fatal (or fails in Python) is a row too, with
    its status, the FMU's log messages and the time reached; its kept quantities are NaN."""
    start = time.perf_counter()
    sysm = system(archive_data, study.digest, study.system.endswith(".ssp"))
    logs = []

    def logger(env, name, status, category, message):
        if status >= 1:  # warnings and worse: what a user needs to see why a run failed
            logs.append(f"[{name.decode()}] {category.decode()}: {message.decode()}")

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    addLoggerProxy(ctypes.byref(cb))

    settings = {}
    for c in sysm.components.values():
        settings[c] = dict(c.parameters)
    for target, value in study.settings(values).items():
        comp, var = sysm.split(target)
        settings[comp][var] = value
    names = list(dict.fromkeys(q.variable for q in study.keep))
    reads = {}  # component -> ([vr], [column]): one fmi2GetReal per component and sample
    for j, name in enumerate(names):
        comp, var = sysm.split(name)
        reads.setdefault(comp, ([], []))
        reads[comp][0].append(comp.vr([var])[0])
        reads[comp][1].append(j)
    n = study.steps
    samples = np.full((n + 1, len(names)), np.nan)

    live, status, t, k = [], "ok", 0.0, 0
    try:
        for c in sysm.components.values():
            c.slave.instantiate(loggingOn=False, callbacks=cb)
            live.append(c)
        for c in live:
            c.slave.setupExperiment(tolerance=study.tolerance, startTime=0.0)
            c.slave.enterInitializationMode()
            c.set(settings[c])
        # Initial values flow along the connections in initialisation mode (as libcosim and
        # ecos do); two Jacobi passes carry them through one direct feedthrough (trajectory
        # and robot -> PID -> the robot's initial torque), which gives libcosim's record.
        for _ in range(2):
            sysm.propagate()
        for c in live:
            c.slave.exitInitializationMode()
        for k in range(n + 1):
            sysm.propagate()
            for comp, (vrs, cols) in reads.items():
                samples[k, cols] = comp.slave.getReal(vrs)
            if k == n:
                break
            t = k * study.step
            for c in live:
                c.slave.doStep(currentCommunicationPoint=t, communicationStepSize=study.step)
        t = study.stop_time
    except FMICallException as e:
        status = STATUS.get(e.status, "error")
        logs.insert(0, f"{e.function} returned {status} in the step from t = {t!r}")
        if e.status == 2:
            # fmi2LastSuccessfulTime: where the FMU's state stopped inside that step.
            try:
                t = min(c.slave.getRealStatus(2) for c in live)
            except FMICallException:
                pass
    except Exception as e:  # noqa: BLE001 - any failure of one run is recorded, not raised
        status = "error"
        logs.insert(0, f"{type(e).__name__}: {e}")
    finally:
        for c in live:
            try:
                c.slave.terminate()
            except FMICallException:
                pass
            # fmi2FreeInstance only: FMU2Slave.freeInstance would also unload the binary.
            c.slave.fmi2FreeInstance(c.slave.component)
    row = {"run": index, **values}
    for q in study.keep:
        col = samples[:, names.index(q.variable)]
        if q.stat == "series":
            row[q.column] = col[::q.every].tolist() if status == "ok" else None
        else:
            row[q.column] = _stat(q.stat, col) if status == "ok" else float("nan")
    row.update(status=status, message="\n".join(logs), time_reached=t,
               wall_time=time.perf_counter() - start)
    return row

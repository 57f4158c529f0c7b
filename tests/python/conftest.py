"""Shared fixtures for the Python tests: where the FMUs are, and a thin low-level driver."""
import os
import pathlib

import fmpy
import pytest
from fmpy.fmi2 import (FMU2Slave, calloc, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFunctions,
                       fmi2CallbackLoggerTYPE, free)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = pathlib.Path(os.environ.get("ROBOFMU_DIST", ROOT / "dist"))


def fmu_path(model_identifier):
    p = DIST / f"{model_identifier}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `cargo run --release --bin packaging -- build`")
    return str(p)


class Slave:
    """An FMU instance driven step by step, with variables addressed by name."""

    def __init__(self, model_identifier, instance_name="inst", logs=None):
        self.path = fmu_path(model_identifier)
        self.md = fmpy.read_model_description(self.path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.unzipped = fmpy.extract(self.path)
        self.logs = logs if logs is not None else []

        def logger(env, name, status, category, message):
            self.logs.append((status, category.decode(), message.decode()))

        # fmpy's C proxy formats the printf-like message (vsnprintf) before it reaches Python,
        # exactly as a C importer would.
        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(fmpy.fmi2.byref(cb))
        self._callbacks = cb
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=instance_name)
        self.fmu.instantiate(loggingOn=False, callbacks=cb)

    def init(self, params=None, tolerance=1e-8, start=0.0):
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start)
        self.fmu.enterInitializationMode()
        if params:
            self.set(params)
        self.fmu.exitInitializationMode()
        self.t = start
        return self

    def set(self, values):
        """Real values, and Booleans given as Python bools."""
        flags = [n for n in values if isinstance(values[n], bool)]
        if flags:
            self.fmu.setBoolean([self.vr[n] for n in flags], [values[n] for n in flags])
        names = [n for n in values if n not in flags]
        self.fmu.setReal([self.vr[n] for n in names], [float(values[n]) for n in names])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def step(self, h):
        self.fmu.doStep(currentCommunicationPoint=self.t, communicationStepSize=h)
        self.t += h

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()

"""A fixed-step master on fmpy with OMSimulator's ordering, the reference its runs are compared
with (measured in tests/python/test_omsimulator.py): every FMU steps from the values of the
previous communication point (Jacobi), and at every communication point, as in initialisation,
the values are passed on along the connections again and again until none changes, so that an
output that depends directly on a connected input (a controller's torque) reaches the next FMU
in the same exchange. libcosim, ecos and fmpy.ssp pass each value once per step instead: a
chain trajectory -> controller -> robot then takes two steps, and every feedback loop has one
step of delay more.

`run(ssp, names, stop, step)` returns the record of packaging/cosim_masters.py: values after the
exchange of each communication point t = (k + 1) h, k = 0 .. n - 1.
"""
import os
import re
import tempfile
import zipfile

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd

from control_systems import cosim_masters


def relative_tolerance(ssp):
    """The relative tolerance of the SSD's OMSimulator annotation (what OMSimulator passes to
    fmi2SetupExperiment)."""
    with zipfile.ZipFile(ssp) as z:
        text = z.read("SystemStructure.ssd").decode()
    m = re.search(r'<oms:FixedStepMaster [^>]*relativeTolerance="([^"]+)"', text)
    if m is None:
        raise ValueError(f"{ssp}: no OMSimulator master annotation with a relative tolerance")
    return float(m.group(1))


def run(ssp, names, stop, step):
    ssd = read_ssd(ssp)
    params = cosim_masters.ssp_parameters(ssp)
    tol = relative_tolerance(ssp)
    n = int(round(stop / step))
    with tempfile.TemporaryDirectory(prefix="robofmu-prop-") as tmp:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(tmp)
        units = {}
        for c in ssd.system.elements:
            path = os.path.join(tmp, c.source)
            md = read_model_description(path)
            fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path, os.path.join(tmp, c.name)),
                            modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.name)
            fmu.instantiate()
            units[c.name] = (fmu, {v.name: v.valueReference for v in md.modelVariables})
        links = [(units[x.startElement], x.startConnector, units[x.endElement], x.endConnector)
                 for x in ssd.system.connections]

        def exchange():
            # Until nothing changes: a chain of direct feedthrough settles in as many passes as
            # it has links (these systems have no algebraic loop).
            for _ in range(len(units) + 1):
                changed = False
                for (src, svr), sname, (dst, dvr), dname in links:
                    v = src.getReal([svr[sname]])[0]
                    if dst.getReal([dvr[dname]])[0] != v:
                        dst.setReal([dvr[dname]], [v])
                        changed = True
                if not changed:
                    return
            raise RuntimeError(f"{ssp}: the exchange does not settle")

        def read(name):
            comp, var = name.split(".", 1)
            fmu, vr = units[comp]
            return fmu.getReal([vr[var]])[0]

        try:
            for comp, (fmu, vr) in units.items():
                fmu.setupExperiment(tolerance=tol, startTime=0.0)
                fmu.enterInitializationMode()
                for p, v in params.get(comp, {}).items():
                    if isinstance(v, bool):
                        fmu.setBoolean([vr[p]], [v])
                    else:
                        fmu.setReal([vr[p]], [v])
            exchange()
            for fmu, _ in units.values():
                fmu.exitInitializationMode()
            exchange()
            out = {name: np.empty(n) for name in names}
            for k in range(n):
                for fmu, _ in units.values():
                    fmu.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
                exchange()
                for name in names:
                    out[name][k] = read(name)
        finally:
            for fmu, _ in units.values():
                fmu.terminate()
                fmu.freeInstance()
    out["time"] = (np.arange(n) + 1) * step
    return out

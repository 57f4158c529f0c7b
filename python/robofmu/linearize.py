"""Linearisation of an FMU at an operating point through its own exact directional
derivatives (`fmi2GetDirectionalDerivative`), for control design.

    python -m robofmu.linearize X.fmu --at 'q0[2]=0.5,tau[2]=-3.1' -o lin.json

instantiates the FMU for Model Exchange, sets the given parameters and inputs, initialises it,
and builds

    dx/dt ≈ A (x - x0) + B (u - u0),    y ≈ y0 + C (x - x0) + D (u - u0)

column by column: column j of [A; C] is the directional derivative of (der(x), y) along state j,
column j of [B; D] along input j. No finite differences: the FMU evaluates its equations in
dual numbers. The JSON file holds the names of the states, inputs and outputs (in the order of
the rows and columns), the operating point x0, u0, y0, dx0 = f(x0, u0) and A, B, C, D (lists of
rows). From Python: `linearize("X.fmu", {"q0[2]": 0.5})` returns the same as a dict of numpy
arrays, and `ModelExchange` evaluates Jacobians at any state.

Bad input (a missing file, an FMU without providesDirectionalDerivative, an unknown variable,
a variable that is neither a parameter nor an input, a value that is not a number) gets a
message naming it and exit status 2, and no output file is written.
"""
import argparse
import json
import os
import pathlib
import shutil
import sys
import tempfile

import numpy as np


class LinearizeError(Exception):
    """Bad input: the message names the file, variable or value."""


class ModelExchange:
    """One Model Exchange instance of an FMU, initialised with `values` (parameter and input
    names → numbers) and in Continuous-Time Mode. `jacobian` evaluates exact Jacobian blocks
    at the current state and inputs, which `set_states` and `set_inputs` change."""

    def __init__(self, fmu, values=None):
        import fmpy
        from fmpy.fmi2 import FMU2Model

        path = pathlib.Path(fmu)
        if not path.is_file():
            raise LinearizeError(f"{fmu}: no such file")
        try:
            md = fmpy.read_model_description(str(path))
        except Exception as e:  # noqa: BLE001 - not a zip, no or a broken modelDescription.xml
            raise LinearizeError(f"{fmu}: not an FMU ({e})") from e
        if md.modelExchange is None:
            raise LinearizeError(f"{fmu}: the FMU has no Model Exchange interface")
        if not md.modelExchange.providesDirectionalDerivative:
            raise LinearizeError(f"{fmu}: {md.modelExchange.modelIdentifier} does not provide "
                                 "directional derivatives (providesDirectionalDerivative=false)")
        self.md = md
        self.vars = {v.name: v for v in md.modelVariables}
        values = dict(values or {})
        for name, value in values.items():
            v = self.vars.get(name)
            if v is None:
                raise LinearizeError(f"{fmu}: no variable '{name}'")
            if v.causality not in ("parameter", "input") or v.type != "Real":
                raise LinearizeError(f"{fmu}: '{name}' has causality {v.causality} and type "
                                     f"{v.type}; only Real parameters and inputs can be set")
        # State order = the order of <Derivatives> (FMI 2.0 §2.2.8).
        self.derivatives = [d.variable for d in md.derivatives]
        self.states = [d.derivative for d in self.derivatives]
        self.inputs = [v for v in md.modelVariables if v.causality == "input" and v.type == "Real"]
        self.outputs = [v for v in md.modelVariables
                        if v.causality == "output" and v.type == "Real"]
        self.nx = len(self.states)
        self.dir = fmpy.extract(str(path))
        self.fmu = FMU2Model(guid=md.guid, unzipDirectory=self.dir,
                             modelIdentifier=md.modelExchange.modelIdentifier,
                             instanceName="linearize")
        try:
            self.fmu.instantiate()
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
            for name, value in values.items():
                self.fmu.setReal([self.vars[name].valueReference], [float(value)])
            self.fmu.exitInitializationMode()
            self.fmu.newDiscreteStates()
            self.fmu.enterContinuousTimeMode()
        except Exception as e:  # noqa: BLE001 - the FMU refused a value (its log says why)
            self.close()
            raise LinearizeError(f"{fmu}: initialisation failed: {e}") from e

    def state(self):
        from fmpy.fmi2 import fmi2Real
        x = (fmi2Real * self.nx)()
        self.fmu.getContinuousStates(x, self.nx)
        return np.array(x)

    def state_derivative(self):
        from fmpy.fmi2 import fmi2Real
        dx = (fmi2Real * self.nx)()
        self.fmu.getDerivatives(dx, self.nx)
        return np.array(dx)

    def set_states(self, x):
        from fmpy.fmi2 import fmi2Real
        self.fmu.setContinuousStates((fmi2Real * self.nx)(*map(float, x)), self.nx)

    def set_inputs(self, u):
        self.fmu.setReal([v.valueReference for v in self.inputs], [float(a) for a in u])

    def get(self, variables):
        return np.array(self.fmu.getReal([v.valueReference for v in variables]))

    def jacobian(self, unknowns, knowns):
        """∂unknowns/∂knowns (variables: state derivatives or outputs / states or inputs),
        one exact directional derivative per known."""
        vu = [v.valueReference for v in unknowns]
        cols = [self.fmu.getDirectionalDerivative(vu, [k.valueReference], [1.0]) for k in knowns]
        return np.array(cols, dtype=float).reshape(len(knowns), len(unknowns)).T

    def close(self):
        try:
            self.fmu.terminate()
        except Exception:  # noqa: BLE001 - not initialised, nothing to terminate
            pass
        self.fmu.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


def linearize(fmu, at=None):
    """A, B, C, D and the operating point of `fmu` at the parameter and input values `at`."""
    me = ModelExchange(fmu, at)
    try:
        return {
            "fmu": os.path.basename(str(fmu)),
            "model": me.md.modelExchange.modelIdentifier,
            "at": dict(at or {}),
            "states": [v.name for v in me.states],
            "inputs": [v.name for v in me.inputs],
            "outputs": [v.name for v in me.outputs],
            "x0": me.state(),
            "u0": me.get(me.inputs),
            "y0": me.get(me.outputs),
            "dx0": me.state_derivative(),
            "A": me.jacobian(me.derivatives, me.states),
            "B": me.jacobian(me.derivatives, me.inputs),
            "C": me.jacobian(me.outputs, me.states),
            "D": me.jacobian(me.outputs, me.inputs),
        }
    finally:
        me.close()


def parse_at(text):
    """'q0[2]=0.5,tau[1]=-3' → {"q0[2]": 0.5, "tau[1]": -3.0}; a malformed entry is refused."""
    values = {}
    for entry in filter(None, (e.strip() for e in (text or "").split(","))):
        name, eq, value = entry.partition("=")
        if not eq or not name.strip():
            raise LinearizeError(f"--at entry '{entry}' is not NAME=VALUE")
        try:
            number = float(value)
        except ValueError:
            raise LinearizeError(f"--at {name.strip()}: '{value}' is not a number") from None
        if not np.isfinite(number):
            raise LinearizeError(f"--at {name.strip()}: {value} is not finite")
        values[name.strip()] = number
    return values


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog="python -m robofmu.linearize",
        description="Linearise an FMU at an operating point by its exact directional "
                    "derivatives: A, B, C, D of dx = A x + B u, y = C x + D u (deviations).",
        epilog="Exit status: 0 written, 2 bad arguments (nothing written).")
    ap.add_argument("fmu", help="the FMU (providesDirectionalDerivative=true)")
    ap.add_argument("--at", default="", metavar="NAME=VALUE,...",
                    help="parameter and input values of the operating point, e.g. "
                         "'q0[2]=0.5,tau[2]=-3.1' (others keep their start values)")
    ap.add_argument("-o", "--out", required=True, metavar="LIN.json", help="the JSON file to write")
    a = ap.parse_args(argv)
    try:
        lin = linearize(a.fmu, parse_at(a.at))
    except LinearizeError as e:
        print(f"robofmu.linearize: error: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(a.out)
    if not out.parent.is_dir():
        print(f"robofmu.linearize: error: {out.parent}: no such directory", file=sys.stderr)
        return 2
    doc = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in lin.items()}
    # Written beside the target and renamed: never a half-written file.
    fd, tmp = tempfile.mkstemp(dir=out.parent, prefix=out.name, suffix=".part")
    with os.fdopen(fd, "w") as f:
        json.dump(doc, f, indent=1)
    os.replace(tmp, out)
    nx, nu, ny = len(lin["states"]), len(lin["inputs"]), len(lin["outputs"])
    print(f"{out}: A {nx}x{nx}, B {nx}x{nu}, C {ny}x{nx}, D {ny}x{nu}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

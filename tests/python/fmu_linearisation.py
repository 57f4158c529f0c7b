"""The linearisation of an FMU's mechanical model at its initial state, through FMI Model
Exchange only (fmi2SetContinuousStates / fmi2GetDerivatives, central differences), for a
model whose states are configuration coordinates `theta[k]` and their rates `u[k]`."""
import fmpy
import numpy as np
from fmpy.fmi2 import FMU2Model


class Linearisation:
    """`stiffness` = -d(u')/d(theta), `compliance` = d(u')/d(input) at the initial state:
    for M(theta) u' = Q - K theta + ... at rest, they are M^-1 K and M^-1 B."""

    def __init__(self, path, start, inputs, step=1e-6):
        md = fmpy.read_model_description(path)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        fmu = FMU2Model(guid=md.guid, unzipDirectory=fmpy.extract(path),
                        modelIdentifier=md.modelExchange.modelIdentifier, instanceName="lin")
        fmu.instantiate()
        try:
            fmu.setupExperiment(startTime=0.0)
            fmu.enterInitializationMode()
            fmu.setReal([vr[k] for k in start], [float(v) for v in start.values()])
            fmu.exitInitializationMode()
            fmu.newDiscreteStates()
            fmu.enterContinuousTimeMode()
            states = [d.variable.derivative.name for d in md.derivatives]
            theta = [i for i, s in enumerate(states) if s.startswith("state.theta[")]
            rates = [i for i, s in enumerate(states) if s.startswith("state.u[")][:len(theta)]
            nx = len(states)
            x0 = np.zeros(nx)
            fmu.getContinuousStates(x0.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)

            def rates_dot(x, tau):
                fmu.setReal([vr[k] for k in inputs], list(tau))
                fmu.setContinuousStates(x.ctypes.data_as(
                    fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
                dx = np.zeros(nx)
                fmu.getDerivatives(dx.ctypes.data_as(fmpy.fmi2.POINTER(fmpy.fmi2.fmi2Real)), nx)
                return dx[rates]

            zero = np.zeros(len(inputs))
            self.stiffness = np.zeros((len(theta), len(theta)))
            for c, i in enumerate(theta):
                e = np.zeros(nx)
                e[i] = step
                self.stiffness[:, c] = -(rates_dot(x0 + e, zero) - rates_dot(x0 - e, zero)) / (2 * step)
            self.compliance = np.zeros((len(theta), len(inputs)))
            for c in range(len(inputs)):
                e = np.zeros(len(inputs))
                e[c] = 1.0
                self.compliance[:, c] = (rates_dot(x0, e) - rates_dot(x0, -e)) / 2
        finally:
            fmu.terminate()
            fmu.freeInstance()

    @staticmethod
    def _frequencies(matrix, rigid, count):
        w2 = np.sort(np.linalg.eigvals(matrix).real)
        if rigid and abs(w2[rigid - 1]) > 1e-6 * abs(w2[-1]):
            raise AssertionError(f"rigid-body eigenvalues {w2[:rigid]} are not zero")
        return np.sqrt(w2[rigid:rigid + count]) / (2 * np.pi)

    def frequencies(self, joints, count):
        """The `count` lowest natural frequencies (Hz) above the rigid motions of the joints
        `joints` (indices into theta, each a joint angle without stiffness)."""
        return self._frequencies(self.stiffness, len(joints), count)

    def locked_frequencies(self, joints, count):
        """The same with the joints `joints` locked, inputs 0.. acting on them: for
        P = M^-1, the locked system is (M_mm)^-1 K_mm = (P K)_mm - P_mj P_jj^-1 (P K)_jm."""
        m = [i for i in range(self.stiffness.shape[0]) if i not in joints]
        pk, p = self.stiffness, self.compliance
        locked = pk[np.ix_(m, m)] - p[m, :] @ np.linalg.solve(p[joints, :], pk[np.ix_(joints, m)])
        return self._frequencies(locked, 0, count)

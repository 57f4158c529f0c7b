"""Planar flexible arms in Exudyn (a third-party flexible-multibody code), built from the link
properties an FMU declares: the oracle of tests/python/test_flex_exudyn.py.

Every link is a chain of `ObjectBeamGeometricallyExact2D` elements (Simo-Reissner beam:
bending EI, shear k·G·A, axial EA, cross-section inertia rho·I, geometrically exact), so it
is the Timoshenko beam the FMU's assumed modes approximate, without a modal truncation.
A link starts at a ground clamp, a ground pin (a joint turning freely on a fixed base), a
rigid connection to the previous link's tip (a joint that does not turn in this plane) or a
pin to that tip (a joint that turns in this plane). The last link carries the tip point mass.
"""
from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as ei
import numpy as np
from exudyn.solver import ComputeODE2Eigenvalues


@dataclass
class Beam:
    """A uniform solid-circle Timoshenko link (SI units)."""
    length: float
    youngs_modulus: float
    poisson_ratio: float
    density: float
    radius: float
    kelvin_voigt: float = 0.0

    @staticmethod
    def from_start_values(start, i):
        """Link i's properties from the FMU's `link[i].*` start values (solid circle only)."""
        if int(start[f"link[{i}].section"]) != 1:
            raise ValueError(f"link[{i}].section is not solid_circle")
        return Beam(start[f"link[{i}].length"], start[f"link[{i}].E"], start[f"link[{i}].nu"],
                    start[f"link[{i}].rho"], start[f"link[{i}].radius"], start[f"link[{i}].kv"])

    def template(self, elements):
        a = np.pi * self.radius**2
        i = np.pi * self.radius**4 / 4
        g = self.youngs_modulus / (2 * (1 + self.poisson_ratio))
        # Cowper's shear coefficient of a solid circle, as the FMU's section uses:
        # Cowper, "The shear coefficient in Timoshenko's beam theory" (1966).
        k = 6 * (1 + self.poisson_ratio) / (7 + 6 * self.poisson_ratio)
        return ei.ObjectBeamGeometricallyExact2D(
            length=self.length / elements, massPerLength=self.density * a,
            crossSectionInertia=self.density * i, bendingStiffness=self.youngs_modulus * i,
            axialStiffness=self.youngs_modulus * a, shearStiffness=k * g * a,
            # Kelvin-Voigt on the curvature, sigma = E eps + K_v eps' (Korayem & Shafei's
            # material law, the FMU's link[i].kv): bending moment EI kappa + K_v I kappa'.
            bendingDamping=self.kelvin_voigt * i)


CLAMP, PIN, RIGID, JOINT, PLATFORM = "clamp", "pin", "rigid", "joint", "platform"


@dataclass
class Platform:
    """The differential-drive platform linearised at rest in the plane of its yaw: the axle
    centre A slides along the heading (no lateral slip: the wheels' constraint, holonomic at
    first order about rest) and the platform yaws about A; the arm's base O1 is `offset`
    ahead of A. `mass` is the forward inertia m + 2 J_w / r^2, `yaw_inertia` the yaw inertia
    about A, m d^2 + I_G + 2 J_w b^2 / r^2 (the FMU's platform parameters)."""
    mass: float
    yaw_inertia: float
    offset: float

    @staticmethod
    def from_start_values(start):
        m, d = start["platform.mass"], start["platform.com_offset"]
        jw, r, b = (start[f"platform.{k}"]
                    for k in ("wheel_inertia", "wheel_radius", "half_track"))
        return Platform(m + 2 * jw / r**2, m * d**2 + start["platform.yaw_inertia"]
                        + 2 * jw * b**2 / r**2, d)


class PlanarArm:
    """Links along +X (Y is the plane's other axis), each with its root condition
    (`CLAMP`/`PIN` to the ground for the first link, `RIGID`/`JOINT` to the previous tip),
    `elements` beam elements per link and `tip_mass` at the last tip. `torque(t)` (N·m), if
    given, acts on the joint of the link `driven` (0-based): on that link's root rotation and,
    for a joint between links, opposite on the previous tip (on the platform for a
    `PLATFORM` root). `hub_inertia` (kg m^2) is a
    rotary inertia on the first link's root (a motor's rotor on a ground pin). A first root
    `PLATFORM` pins link 1 to `platform` (a `Platform`) instead of the ground."""

    def __init__(self, links, roots, elements, tip_mass, torque=None, driven=0,
                 hub_inertia=0.0, platform=None):
        self.sc = exu.SystemContainer()
        mbs = self.sc.AddSystem()
        self.mbs = mbs
        ground = mbs.AddNode(ei.NodePointGround())
        m_ground = mbs.AddMarker(ei.MarkerNodeCoordinate(nodeNumber=ground, coordinate=0))

        def fix(node, coordinate, other=None):
            m = mbs.AddMarker(ei.MarkerNodeCoordinate(nodeNumber=node, coordinate=coordinate))
            m0 = m_ground if other is None else mbs.AddMarker(
                ei.MarkerNodeCoordinate(nodeNumber=other, coordinate=coordinate))
            mbs.AddObject(ei.ObjectConnectorCoordinate(markerNumbers=[m0, m]))

        x0 = 0.0
        self.roots, self.tips = [], []
        self.platform_node = None
        prev_tip = None
        for beam, root in zip(links, roots):
            template = beam.template(elements)
            h = beam.length / elements
            if root == RIGID:
                first = prev_tip
            else:
                first = mbs.AddNode(ei.NodeRigidBody2D(referenceCoordinates=[x0, 0, 0]))
                if root in (CLAMP, PIN):
                    fix(first, 0)
                    fix(first, 1)
                    if root == CLAMP:
                        fix(first, 2)
                elif root == PLATFORM:
                    pf = platform
                    a = mbs.AddNode(ei.NodeRigidBody2D(
                        referenceCoordinates=[x0 - pf.offset, 0, 0]))
                    body = mbs.AddObject(ei.ObjectRigidBody2D(
                        mass=pf.mass, inertia=pf.yaw_inertia, nodeNumber=a))
                    self.platform_node = a
                    fix(a, 1)
                    mbs.AddObject(ei.ObjectJointRevolute2D(markerNumbers=[
                        mbs.AddMarker(ei.MarkerBodyPosition(bodyNumber=body,
                                                            localPosition=[pf.offset, 0, 0])),
                        mbs.AddMarker(ei.MarkerNodePosition(nodeNumber=first))]))
                elif root == JOINT:
                    fix(first, 0, prev_tip)
                    fix(first, 1, prev_tip)
                else:
                    raise ValueError(root)
            node = first
            for e in range(elements):
                nxt = mbs.AddNode(ei.NodeRigidBody2D(referenceCoordinates=[x0 + (e + 1) * h, 0, 0]))
                template.nodeNumbers = [node, nxt]
                mbs.AddObject(template)
                node = nxt
            self.roots.append(first)
            self.tips.append(node)
            prev_tip = node
            x0 += beam.length
        if tip_mass > 0:
            mbs.AddObject(ei.ObjectRigidBody2D(mass=tip_mass, inertia=0.0, nodeNumber=prev_tip))
        if hub_inertia > 0:
            mbs.AddObject(ei.ObjectRigidBody2D(mass=0.0, inertia=hub_inertia,
                                               nodeNumber=self.roots[0]))
        self.loads = []
        if torque is not None:
            pairs = [(self.roots[driven], 1.0)]
            if roots[driven] == JOINT:
                pairs.append((self.tips[driven - 1], -1.0))
            elif roots[driven] == PLATFORM:
                # The motor's reaction yaws the platform.
                pairs.append((self.platform_node, -1.0))
            for node, sign in pairs:
                m = mbs.AddMarker(ei.MarkerNodeCoordinate(nodeNumber=node, coordinate=2))
                self.loads.append((mbs.AddLoad(ei.LoadCoordinate(markerNumber=m, load=0.0)), sign))

            # Set once per step at its mid-point (a load user function would be called back
            # into Python at every Newton iteration).
            def pre_step(mbs_, t):
                for load, sign in self.loads:
                    mbs_.SetLoadParameter(load, "load", sign * torque(t + self.step / 2))
                return True
            mbs.SetPreStepUserFunction(pre_step)
        self.links = links
        self.root_kinds = roots
        mbs.Assemble()

    def frequencies(self, count):
        """The `count` lowest non-zero natural frequencies (Hz) of the linearised,
        constrained system (Exudyn's SVD projection onto the constraints' null space)."""
        values, _ = ComputeODE2Eigenvalues(self.mbs, useAbsoluteValues=True)
        f = np.sqrt(np.sort(np.abs(values))) / (2 * np.pi)
        # One rigid-body mode per freely turning joint, zero up to rounding; the platform
        # adds its forward slide and its yaw about A.
        free = sum({PIN: 1, JOINT: 1, PLATFORM: 3}.get(kind, 0) for kind in self.root_kinds)
        if free and f[free - 1] > 1e-3 * f[free]:
            raise AssertionError(f"rigid-body modes {f[:free]} Hz are not zero")
        return f[free:free + count]

    def tip_deflection(self, stop, step, sample):
        """Time (s) and the transverse (Y) tip deflection from the arm's rigid counterpart
        at the same joint angles (the relative cross-section rotations at the joints, as an
        encoder reads them), sampled every `sample` s over [0, stop]; trapezoidal rule
        (generalised-alpha with spectral radius 1: no numerical damping, period error
        (omega h)^2 / 12). On a platform the rigid arm starts at the moving pin, link 1 along
        its root's rotation (the platform's yaw plus the joint angle)."""
        mbs = self.mbs
        nodes = self.roots + self.tips
        sensors = [mbs.AddSensor(ei.SensorNode(
            nodeNumber=n, storeInternal=True, outputVariableType=exu.OutputVariableType.Coordinates))
            for n in nodes]
        mbs.Assemble()
        self.step = step
        s = exu.SimulationSettings()
        s.timeIntegration.numberOfSteps = int(round(stop / step))
        s.timeIntegration.endTime = stop
        s.timeIntegration.verboseMode = 0
        s.timeIntegration.generalizedAlpha.spectralRadius = 1.0
        # Newton's residual stalls at the rounding of the axial forces (EA = 2e7 N times
        # 1e-16), above its default tolerances: it would halve the step endlessly. 1e-7 N
        # per coordinate is 1e-7 of the tip's elastic force in these runs.
        s.timeIntegration.newton.relativeTolerance = 1e-5
        s.timeIntegration.newton.absoluteTolerance = 1e-7
        s.solution.file.write = False
        # Every step is recorded and interpolated onto the sample times: the solver's
        # adaptive steps (where Newton stalls) move the recorded times off the grid.
        s.solution.sensors.writePeriod = step
        mbs.SolveDynamic(s)
        data = [mbs.GetSensorStoredData(k) for k in sensors]
        n = len(self.roots)
        t = data[0][:, 0]
        ref = [mbs.GetNodeParameter(k, "referenceCoordinates") for k in nodes]
        pos = [np.stack([d[:, 1] + r[0], d[:, 2] + r[1]], axis=1) for d, r in zip(data, ref)]
        rot = [d[:, 3] for d in data]
        # The rigid counterpart: every link straight, each joint turned by the recorded
        # relative rotation, a rigid connection by none.
        angle = np.zeros_like(t)
        point = pos[0].copy()
        for k in range(n):
            kind = self.root_kinds[k]
            if kind in (PIN, PLATFORM):
                angle = rot[k]
            elif kind == JOINT:
                angle = angle + rot[k] - rot[n + k - 1]
            point = point + self.links[k].length * np.stack([np.cos(angle), np.sin(angle)], axis=1)
        grid = np.arange(int(round(stop / sample)) + 1) * sample
        return grid, np.interp(grid, t, pos[2 * n - 1][:, 1] - point[:, 1])

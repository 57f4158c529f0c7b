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

    @staticmethod
    def from_start_values(start, i):
        """Link i's properties from the FMU's `link[i].*` start values (solid circle only)."""
        if int(start[f"link[{i}].section"]) != 1:
            raise ValueError(f"link[{i}].section is not solid_circle")
        return Beam(start[f"link[{i}].length"], start[f"link[{i}].E"], start[f"link[{i}].nu"],
                    start[f"link[{i}].rho"], start[f"link[{i}].radius"])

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
            axialStiffness=self.youngs_modulus * a, shearStiffness=k * g * a)


CLAMP, PIN, RIGID, JOINT = "clamp", "pin", "rigid", "joint"


class PlanarArm:
    """Links along +X (Y is the plane's other axis), each with its root condition
    (`CLAMP`/`PIN` to the ground for the first link, `RIGID`/`JOINT` to the previous tip),
    `elements` beam elements per link and `tip_mass` at the last tip."""

    def __init__(self, links, roots, elements, tip_mass):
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
        self.links = links
        self.root_kinds = roots
        mbs.Assemble()

    def frequencies(self, count):
        """The `count` lowest non-zero natural frequencies (Hz) of the linearised,
        constrained system (Exudyn's SVD projection onto the constraints' null space)."""
        values, _ = ComputeODE2Eigenvalues(self.mbs, useAbsoluteValues=True)
        f = np.sqrt(np.sort(np.abs(values))) / (2 * np.pi)
        # One rigid-body mode per freely turning joint, zero up to rounding.
        free = sum(kind in (PIN, JOINT) for kind in self.root_kinds)
        if free and f[free - 1] > 1e-3 * f[free]:
            raise AssertionError(f"rigid-body modes {f[:free]} Hz are not zero")
        return f[free:free + count]

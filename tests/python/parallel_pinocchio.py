"""The GoughStewart and Quattro FMUs rebuilt in Pinocchio as closed-loop multibody systems:
open kinematic trees whose loops are closed by `RigidConstraintModel` point constraints, solved
by `pin.constraintDynamics` (the constrained forward dynamics of the KKT system). Every number
comes from the FMU: its parameters' start values (the modelDescription of `dist/<Id>.fmu`) and,
for a state, the leg kinematics the FMU outputs, which the Pinocchio model checks by closing its
loops to rounding (`closure_residual`).

The simplifications of the FMUs' models are reproduced, not added:
- Gough-Stewart legs (Kane's legs of "On the adequation of dynamic modelling and control of
  parallel kinematic manipulators"): a universal joint at the base (two revolutes), a prismatic
  actuator, the lower body on the cylinder and the upper body on the rod, each with a
  transverse inertia and no spin inertia; the rod tip is tied to the platform point B_i by a 3D
  point constraint (the spherical joint). The platform's centre of mass is its frame origin.
- Quattro: each arm a revolute at its pivot (mass at l/2, inertia about the actuator axis, rotor
  armature); each parallelogram one slender forearm body (mass at L/2, transverse inertia, no
  spin), on a universal joint at the arm tip. The articulated nacelle is two translating plates
  (the legs of each side meet one plate at B_i = plate - c_i) and a central bar that translates
  and turns about z, tied to the plates by 3D point constraints at -+h/2 x_e: Pinocchio sees a
  real closed chain. The FMU lumps the nacelle into M = nacelle.mass + payload.mass at t_e and
  I_n about z; giving each plate a mass m_pl and the bar M - 2 m_pl and I_n - 2 m_pl (h/2)^2 has
  exactly that kinetic and potential energy (the cross terms of the two plates cancel), so the
  split is the same model, not a change of it. Plates and bar stay horizontal by their joints
  (the parallel-manipulator paper's eq. 37), as in the FMU.
"""
import numpy as np
import pinocchio as pin

# Pinocchio's proximal KKT solver: stop at a 1e-14 residual; mu = 1e-10 regularises the
# (full-rank) constraint block; a handful of iterations reach the tolerance.
PROX = dict(accuracy=1e-14, mu=1e-10, max_iter=50)


def start_values(md):
    """{name: float start} of every Real variable with a start value. Actuator friction is not
    modelled here: its defaults must be zero."""
    P = {v.name: float(v.start) for v in md.modelVariables
         if v.type == "Real" and v.start is not None}
    friction = {n: x for n, x in P.items()
                if (n.endswith(".viscous") or n.endswith(".coulomb")) and x != 0.0}
    assert not friction, f"the Pinocchio models are frictionless: {friction}"
    return P


def frame_z_along(u):
    """A rotation whose third column is the unit vector along u."""
    z = u / np.linalg.norm(u)
    helper = np.array([0.0, 0.0, 1.0]) if abs(z[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    x = np.cross(helper, z)
    x /= np.linalg.norm(x)
    return np.column_stack([x, np.cross(z, x), z])


def universal_angles(u_local, ud_local):
    """Angles and rates (a, b) of revolutes x then y that turn e_z onto u_local:
    u = Rx(a) Ry(b) e_z = (sin b, -sin a cos b, cos a cos b)."""
    b = np.arcsin(u_local[0])
    a = np.arctan2(-u_local[1], u_local[2])
    ca, sa, cb, sb = np.cos(a), np.sin(a), np.cos(b), np.sin(b)
    jac = np.column_stack([[0.0, -ca * cb, -sa * cb], [cb, sa * sb, -ca * sb]])
    rates = np.linalg.lstsq(jac, ud_local, rcond=None)[0]
    return (a, b), rates


class ClosedLoop:
    """A Pinocchio model with point constraints; `points` lists, per constraint, the two
    (joint, local point) it ties together."""

    def __init__(self, model, points, platform_joint):
        self.model, self.data = model, model.createData()
        self.points = points
        self.platform = platform_joint
        self.constraints = pin.StdVec_RigidConstraintModel()
        for (j1, p1), (j2, p2) in points:
            self.constraints.append(pin.RigidConstraintModel(
                pin.ContactType.CONTACT_3D, model, j1, pin.SE3(np.eye(3), p1), j2,
                pin.SE3(np.eye(3), p2), pin.LOCAL))
        self.cdata = pin.StdVec_RigidConstraintData()
        for c in self.constraints:
            self.cdata.append(c.createData())
        pin.initConstraintDynamics(model, self.data, self.constraints, self.cdata)
        self.prox = pin.ProximalSettings(PROX["accuracy"], PROX["mu"], PROX["max_iter"])

    def accelerations(self, q, v, tau):
        return pin.constraintDynamics(self.model, self.data, q, v, tau, self.constraints,
                                      self.cdata, self.prox)

    def _point_motion(self, joint, p):
        """World position, velocity and classical acceleration of a body point (after
        forwardKinematics with q, v, a)."""
        m, d = self.model, self.data
        oMi = d.oMi[joint]
        r = oMi.rotation @ p
        vel = pin.getVelocity(m, d, joint, pin.LOCAL_WORLD_ALIGNED)
        acc = pin.getAcceleration(m, d, joint, pin.LOCAL_WORLD_ALIGNED)
        w = vel.angular
        pos = oMi.translation + r
        pv = vel.linear + np.cross(w, r)
        # Classical acceleration of the joint origin, then rigid-body transport to the point.
        a0 = acc.linear + np.cross(w, vel.linear)
        pa = a0 + np.cross(acc.angular, r) + np.cross(w, np.cross(w, r))
        return pos, pv, pa

    def closure_residual(self, q, v, a=None):
        """Largest mismatch of the constrained points: position (m), velocity (m/s) and, with
        accelerations a, acceleration (m/s^2)."""
        a = np.zeros(self.model.nv) if a is None else a
        pin.forwardKinematics(self.model, self.data, q, v, a)
        res = np.zeros(3)
        for (j1, p1), (j2, p2) in self.points:
            m1 = self._point_motion(j1, p1)
            m2 = self._point_motion(j2, p2)
            res = np.maximum(res, [np.abs(x - y).max() for x, y in zip(m1, m2)])
        return res

    def platform_acceleration(self, q, v, a):
        """Classical acceleration of the platform frame origin and angular acceleration, both
        in the world frame."""
        pin.forwardKinematics(self.model, self.data, q, v, a)
        _, _, lin = self._point_motion(self.platform, np.zeros(3))
        ang = pin.getAcceleration(self.model, self.data, self.platform,
                                  pin.LOCAL_WORLD_ALIGNED).angular
        return lin, ang

    def platform_placement(self, q):
        pin.forwardKinematics(self.model, self.data, q)
        return self.data.oMi[self.platform]


class GoughStewartPin(ClosedLoop):
    """Platform: translation, then yaw, pitch, roll revolutes (R = Rz Ry Rx, the FMU's rpy);
    leg i: revolutes x, y at A_i (frame z along the home leg), prismatic z."""

    def __init__(self, md, home=(0.0, 0.0, 0.6)):
        P = start_values(md)
        self.P = P
        ang = lambda n, i: P[f"{n}.angle[{i}]"]
        self.A = [P["base.radius"] * np.array([np.cos(ang("base", i)), np.sin(ang("base", i)), 0])
                  for i in range(1, 7)]
        self.B = [P["platform.radius"] * np.array([np.cos(ang("platform", i)),
                                                   np.sin(ang("platform", i)), 0])
                  for i in range(1, 7)]
        m = pin.Model()
        m.gravity.linear = np.array([0.0, 0.0, -P["g"]])
        j = m.addJoint(0, pin.JointModelTranslation(), pin.SE3.Identity(), "platform_t")
        j = m.addJoint(j, pin.JointModelRZ(), pin.SE3.Identity(), "platform_yaw")
        j = m.addJoint(j, pin.JointModelRY(), pin.SE3.Identity(), "platform_pitch")
        jp = m.addJoint(j, pin.JointModelRX(), pin.SE3.Identity(), "platform_roll")
        c = [P[f"platform.inertia[{k}]"] for k in range(1, 7)]
        inertia = np.array([[c[0], c[3], c[4]], [c[3], c[1], c[5]], [c[4], c[5], c[2]]])
        m.appendBodyToJoint(jp, pin.Inertia(P["platform.mass"], np.zeros(3), inertia),
                            pin.SE3.Identity())
        self.leg_frames, self.leg_joints = [], []
        ib, ih = P["leg.lower.inertia"], P["leg.upper.inertia"]
        for i in range(6):
            rot = frame_z_along(np.array(home) + self.B[i] - self.A[i])
            j1 = m.addJoint(0, pin.JointModelRX(), pin.SE3(rot, self.A[i]), f"leg{i + 1}_ux")
            j2 = m.addJoint(j1, pin.JointModelRY(), pin.SE3.Identity(), f"leg{i + 1}_uy")
            j3 = m.addJoint(j2, pin.JointModelPZ(), pin.SE3.Identity(), f"leg{i + 1}_p")
            m.appendBodyToJoint(j2, pin.Inertia(P["leg.lower.mass"],
                                                np.array([0, 0, P["leg.lower.com"]]),
                                                np.diag([ib, ib, 0.0])), pin.SE3.Identity())
            m.appendBodyToJoint(j3, pin.Inertia(P["leg.upper.mass"],
                                                np.array([0, 0, -P["leg.upper.com"]]),
                                                np.diag([ih, ih, 0.0])), pin.SE3.Identity())
            self.leg_frames.append(rot)
            self.leg_joints.append((j1, j2, j3))
        points = [((self.leg_joints[i][2], np.zeros(3)), (jp, self.B[i])) for i in range(6)]
        super().__init__(m, points, jp)
        self.actuated = [m.joints[j3].idx_v for (_, _, j3) in self.leg_joints]

    def state(self, p, rpy, v, w, legs):
        """(q, v) of the tree for the FMU state: platform p, rpy, world twist (v, w), and the
        FMU's leg outputs legs[i] = (q_i, qd_i, u_i, ud_i)."""
        m = self.model
        q = np.zeros(m.nq)
        q[0:3] = p
        q[3:6] = rpy[2], rpy[1], rpy[0]
        qd = np.zeros(m.nv)
        for i, (length, rate, u, ud) in enumerate(legs):
            rot = self.leg_frames[i]
            (a, b), rates = universal_angles(rot.T @ u, rot.T @ ud)
            k = 6 + 3 * i
            q[k:k + 3] = a, b, length
            qd[k:k + 3] = rates[0], rates[1], rate
        pin.computeJointJacobians(m, self.data, q)
        jac = pin.getJointJacobian(m, self.data, self.platform, pin.LOCAL_WORLD_ALIGNED)[:, :6]
        qd[:6] = np.linalg.solve(jac, np.concatenate([v, w]))
        return q, qd

    def torques(self, f):
        tau = np.zeros(self.model.nv)
        tau[self.actuated] = f
        return tau

    def leg_lengths(self, q):
        return q[[6 + 3 * i + 2 for i in range(6)]]


EPSILON = [-1.0, -1.0, 1.0, 1.0]  # nacelle side of each leg
LATERAL = [1.0, -1.0, -1.0, 1.0]  # sign of c_i = (0, s_i w, 0)


class QuattroPin(ClosedLoop):
    """Bar: translation then yaw about z; plates: translations; arm i: revolute about z_p at
    P_i (frame x radial, z = z_p); forearm: revolutes x, y at the arm tip, body along z."""

    def __init__(self, md, home_z):
        P = start_values(md)
        self.P = P
        elbow = {v.name: v.start for v in md.modelVariables if v.name.endswith(".elbow")}
        assert set(elbow.values()) == {"1"}, f"only the elbow-out branch is modelled: {elbow}"
        self.l, self.L = P["arm.length"], P["forearm.length"]
        self.h, w = P["nacelle.h"], P["nacelle.w"]
        psi = [P[f"base.angle[{i}]"] for i in range(1, 5)]
        self.radial = [np.array([np.cos(a), np.sin(a), 0.0]) for a in psi]
        self.axis = [np.array([-np.sin(a), np.cos(a), 0.0]) for a in psi]
        pivot = [P["base.radius"] * r for r in self.radial]
        self.c = [np.array([0.0, LATERAL[i] * w, 0.0]) for i in range(4)]
        M = P["nacelle.mass"] + P["payload.mass"]
        i_n = P["nacelle.inertia"]
        hh = 0.5 * self.h
        m_pl = min(0.1 * M, 0.25 * i_n / hh ** 2)
        m = pin.Model()
        m.gravity.linear = np.array([0.0, 0.0, -P["g"]])
        jt = m.addJoint(0, pin.JointModelTranslation(), pin.SE3.Identity(), "bar_t")
        jb = m.addJoint(jt, pin.JointModelRZ(), pin.SE3.Identity(), "bar_yaw")
        m.appendBodyToJoint(jb, pin.Inertia(M - 2 * m_pl, np.zeros(3),
                                            np.diag([0.0, 0.0, i_n - 2 * m_pl * hh ** 2])),
                            pin.SE3.Identity())
        self.plates = {}
        for side in (-1.0, 1.0):  # the plate of the legs with epsilon = side, at t - side h/2 x_e
            j = m.addJoint(0, pin.JointModelTranslation(), pin.SE3.Identity(), f"plate{side:+.0f}")
            m.appendBodyToJoint(j, pin.Inertia(m_pl, np.zeros(3), np.zeros((3, 3))),
                                pin.SE3.Identity())
            self.plates[side] = j
        self.arm_frames, self.forearm_frames, self.leg_joints = [], [], []
        ip, ia = P["arm.inertia"], P["forearm.inertia"]
        q_home = np.pi / 6
        for i in range(4):
            rot = np.column_stack([self.radial[i], [0.0, 0.0, -1.0], self.axis[i]])
            ja = m.addJoint(0, pin.JointModelRZ(), pin.SE3(rot, pivot[i]), f"arm{i + 1}")
            m.armature[m.joints[ja].idx_v] = P[f"joint[{i + 1}].armature"]
            # Only the inertia about the actuator axis enters the dynamics of a fixed axis.
            m.appendBodyToJoint(ja, pin.Inertia(P["arm.mass"], np.array([self.l / 2, 0, 0]),
                                                np.diag([0.0, ip, ip])), pin.SE3.Identity())
            # Universal frame: z along the forearm of the home pose, seen from the arm.
            x_p = np.cos(q_home) * self.radial[i] - np.sin(q_home) * np.array([0, 0, 1.0])
            b0 = np.array([0, 0, home_z]) - (self.c[i] + EPSILON[i] * hh * np.array([1.0, 0, 0]))
            x_a = (b0 - pivot[i] - self.l * x_p) / self.L
            arm_rot = rot @ pin.utils.rotate("z", q_home)
            frot = frame_z_along(arm_rot.T @ x_a)
            j1 = m.addJoint(ja, pin.JointModelRX(), pin.SE3(frot, np.array([self.l, 0, 0])),
                            f"forearm{i + 1}_ux")
            j2 = m.addJoint(j1, pin.JointModelRY(), pin.SE3.Identity(), f"forearm{i + 1}_uy")
            m.appendBodyToJoint(j2, pin.Inertia(P["forearm.mass"],
                                                np.array([0, 0, self.L / 2]),
                                                np.diag([ia, ia, 0.0])), pin.SE3.Identity())
            self.arm_frames.append(rot)
            self.forearm_frames.append(frot)
            self.leg_joints.append((ja, j1, j2))
        points = [((self.plates[s], np.zeros(3)), (jb, np.array([-s * hh, 0.0, 0.0])))
                  for s in (-1.0, 1.0)]
        points += [((self.leg_joints[i][2], np.array([0, 0, self.L])),
                    (self.plates[EPSILON[i]], -self.c[i])) for i in range(4)]
        super().__init__(m, points, jb)
        self.actuated = [m.joints[ja].idx_v for (ja, _, _) in self.leg_joints]

    def state(self, p, theta, v, wz, legs):
        """(q, v) of the tree for the FMU state and its leg outputs legs[i] =
        (q_i, qd_i, x_a, xd_a)."""
        m = self.model
        q, qd = np.zeros(m.nq), np.zeros(m.nv)
        x_e = np.array([np.cos(theta), np.sin(theta), 0.0])
        y_e = np.array([-np.sin(theta), np.cos(theta), 0.0])
        q[0:3], q[3], qd[0:3], qd[3] = p, theta, v, wz
        for side, j in self.plates.items():
            k = m.joints[j].idx_q
            q[k:k + 3] = p - side * 0.5 * self.h * x_e
            qd[k:k + 3] = v - side * 0.5 * self.h * wz * y_e
        for i, (angle, rate, x_a, xd_a) in enumerate(legs):
            ja, j1, _ = self.leg_joints[i]
            q[m.joints[ja].idx_q], qd[m.joints[ja].idx_v] = angle, rate
            # The forearm's direction relative to the turning arm.
            frame = self.arm_frames[i] @ pin.utils.rotate("z", angle) @ self.forearm_frames[i]
            rel_rate = xd_a - np.cross(rate * self.axis[i], x_a)
            (a, b), rates = universal_angles(frame.T @ x_a, frame.T @ rel_rate)
            k = m.joints[j1].idx_q
            q[k:k + 2], qd[k:k + 2] = (a, b), rates
        return q, qd

    def torques(self, tau_arms):
        tau = np.zeros(self.model.nv)
        tau[self.actuated] = tau_arms
        return tau

    def arm_angles(self, q):
        return q[[self.model.joints[ja].idx_q for (ja, _, _) in self.leg_joints]]

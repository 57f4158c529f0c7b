"""The flexible links of `robofmu flex` FMUs against Exudyn's geometrically exact beams
(tests/python/exudyn_beams.py), built from the FMU's own start values: clamped-free link
frequencies, and the two-link arm on a held base (its joints turning freely) with 1-4 bending
modes per link: the first two coupled frequencies, and 0.5 s of the tip deflection after a
joint-torque pulse; the same for the loaded basis (`robofmu flex --basis loaded`) at 1 and 2
modes, the joint armature against a rotary inertia on Exudyn's hub, and the frequencies and
the tip response on the mobile base (the platform not held; both bases at 1-4 modes).
Exudyn's mesh error is shown by two meshes (linear elements: O(h^2), Richardson-extrapolated)
and is far below every bound asserted here; where an FMU error is below it (the tip after the
pulse from two modes in places), the test says so and asserts only that.

The arm is straight (q = 0) with g = 0, so its motion splits into two planes:
- horizontal: joint 1 turns (a pin on the held base), link 1 bends along its y axis
  (`bending_y`), link 2 along its z axis (`bending_z`), joint 2 does not turn in this plane;
- vertical: joint 1 does not turn (link 1 clamped), link 1 bends along z, joint 2 turns
  (a pin at link 1's tip), link 2 bends along y.
"""
import dataclasses
import os
import pathlib
import subprocess

import fmpy
import numpy as np
import pytest

from conftest import ROOT
from exudyn_beams import CLAMP, JOINT, PIN, PLATFORM, RIGID, Beam, PlanarArm, Platform
from fmu_linearisation import Linearisation

TOOL = pathlib.Path(os.environ.get("ROBOFMU_TOOL", ROOT / "target/release/robofmu"))
MODES = (1, 2, 3, 4)
# Plane -> (spec of n modes per link, driven joint, Exudyn roots, world axis of the deflection).
PLANES = {
    "horizontal": ("by={n},0;bz=0,{n}", 1, (PIN, RIGID), 2),
    "vertical": ("by=0,{n};bz={n},0", 2, (CLAMP, JOINT), 3),
}
# Held base: a platform 1e9 times the arm's mass and yaw inertia moves by 1e-9 of the arm
# (the platform is the FMU's only base; these parameters hold it). No gravity and no damping,
# so that the comparison is of the undamped linear vibration Exudyn's eigenvalues describe.
HELD = {"g": 0.0, "platform.mass": 1e9, "platform.yaw_inertia": 1e9,
        **{f"link[{i}].{k}": 0.0 for i in (1, 2) for k in ("kv", "gamma")}}
MESHES = (8, 16)
# Mode counts per link of the loaded basis (`robofmu flex --basis loaded`) in the held-base
# and frequency studies (the mobile-base tip study takes all of MODES).
LOADED_MODES = (1, 2)


def generate(tmp, spec, basis="paper"):
    path = tmp / (spec.replace(";", "_").replace(",", "").replace("=", "") + f"_{basis}.fmu")
    if not path.exists():
        subprocess.run([str(TOOL), "flex", spec, "--basis", basis, "-o", str(path)],
                       check=True, capture_output=True, text=True)
    return str(path)


def start_values(path):
    return {v.name: float(v.start) for v in fmpy.read_model_description(path).modelVariables
            if v.start is not None and v.type in ("Real", "Integer", "Enumeration")}


def joint_indices(spec):
    """Indices of the joint angles in theta: each link's angle precedes its modes."""
    counts = {k: [int(c) for c in v.split(",")]
              for k, v in (p.split("=") for p in spec.split(";"))}
    per_link = [sum(c[i] for c in counts.values()) for i in range(2)]
    return [0, 1 + per_link[0]]


def richardson(coarse, fine):
    """Limit and error estimate of an O(h^2) sequence on meshes h and h/2."""
    return fine + (fine - coarse) / 3, np.abs(fine - coarse) / 3


@pytest.fixture(scope="module")
def fmus(tmp_path_factory):
    if not TOOL.exists():
        pytest.fail(f"{TOOL} is missing: build it with `cargo build --release --bin robofmu`")
    tmp = tmp_path_factory.mktemp("flex")
    return ({(plane, n): generate(tmp, PLANES[plane][0].format(n=n))
             for plane in PLANES for n in MODES}
            | {(plane, n, "loaded"): generate(tmp, PLANES[plane][0].format(n=n), "loaded")
               for plane in PLANES for n in MODES}
            | {"default": generate(tmp, "by=1,1")})


def links_of(path):
    start = start_values(path)
    return [Beam.from_start_values(start, i) for i in (1, 2)], start["tip.mass"]


def test_clamped_free_frequencies_of_each_link_equal_exudyn(fmus):
    """`link[i].bending_*.freq[k]` is the clamped-free Timoshenko beam alone: Exudyn's
    cantilever on 64 and 128 elements differs from its O(h^2) Richardson limit by < 2e-4
    (the mesh error of 128 elements); that limit agrees with the FMU to 1e-7, a thousandth of
    the correction, so the mesh converges to the FMU's frequencies."""
    path = fmus[("horizontal", 2)]
    links, _ = links_of(path)
    names = [f"link[{i}].bending_{d}.freq[{k}]" for i, d in ((1, "y"), (2, "z")) for k in (1, 2)]
    r = fmpy.simulate_fmu(path, stop_time=1e-3, output=names)
    fmu = np.array([r[n][0] for n in names]).reshape(2, 2)
    for i, beam in enumerate(links):
        f64, f128 = (PlanarArm([beam], [CLAMP], n, 0.0).frequencies(2) for n in (64, 128))
        exact, est = richardson(f64, f128)
        print(f"link {i + 1}: FMU {fmu[i]} Hz, Exudyn {exact} Hz (mesh estimate {est / exact})")
        assert np.all(est / exact < 2e-4)
        np.testing.assert_allclose(fmu[i], exact, rtol=1e-7)
        assert np.all(np.abs(fmu[i] - exact) < 1e-3 * est)


def exudyn_frequencies(links, roots, tip):
    f = [PlanarArm(links, roots, n, tip).frequencies(2) for n in MESHES]
    return richardson(*f)


def test_one_mode_per_link_is_too_stiff_because_the_hub_turns(fmus):
    """The paper's basis (MobileFlex2: one clamped-free mode per link in its joint's plane,
    link 1 rigid vertically, link 2 rigid horizontally) rings at 266 Hz (joint 2, vertical)
    and 136 Hz (joint 1, horizontal); the same beams in Exudyn ring at 184 Hz and 65 Hz:
    +44 % and +109 %. Locking the joint that turns (the clamp the modes were computed for)
    brings the vertical case (link 2 alone with the tip mass) to +0.7 %: its error is the
    hub's free rotation, which a clamped-free mode cannot follow with zero moment at the pin.
    The horizontal case keeps +10 % locked: link 1's free-end mode cannot carry the moment
    of the outer link and tip mass at its end (the outer links' inertia)."""
    path = fmus["default"]
    (l1, l2), tip = links_of(path)
    lin = Linearisation(path, HELD, ["tau[1]", "tau[2]"])
    fmu = lin.frequencies([0, 2], 2)
    rigid = dataclasses.replace(l2, youngs_modulus=l2.youngs_modulus * 1e4)
    vertical, ev = exudyn_frequencies([l2], [PIN], tip)
    horizontal, eh = exudyn_frequencies([l1, rigid], [PIN, RIGID], tip)
    # Locked: horizontal, a 1 m cantilever (link 1 flexible, link 2 rigid, the tip mass);
    # vertical, link 2 clamped at link 1's tip with the tip mass.
    locked_fmu = lin.locked_frequencies([0, 2], 2)
    locked_v, _ = exudyn_frequencies([l2], [CLAMP], tip)
    locked_h, _ = exudyn_frequencies([l1, rigid], [CLAMP, RIGID], tip)
    print(f"\nMobileFlex2 (held base): FMU {fmu} Hz; Exudyn horizontal {horizontal[0]:.2f} Hz,"
          f" vertical {vertical[0]:.2f} Hz (mesh estimates {eh[0]:.1e}, {ev[0]:.1e})")
    print(f"joints locked: FMU {locked_fmu} Hz; Exudyn horizontal {locked_h[0]:.3f},"
          f" vertical {locked_v[0]:.3f} Hz")
    err_h, err_v = fmu[0] / horizontal[0] - 1, fmu[1] / vertical[0] - 1
    print(f"free hub: +{100 * err_h:.1f} % (horizontal), +{100 * err_v:.1f} % (vertical)")
    assert 1.05 < err_h < 1.12 and 0.42 < err_v < 0.46
    assert locked_h[0] < locked_v[0]
    err_locked = locked_fmu / [locked_h[0], locked_v[0]] - 1
    print(f"locked: +{100 * err_locked[0]:.2f} % (horizontal), +{100 * err_locked[1]:.2f} %"
          " (vertical)")
    assert 0.08 < err_locked[0] < 0.12 and 0.004 < err_locked[1] < 0.01


def test_coupled_frequencies_converge_to_exudyn_and_robofmu_estimates_the_limit(fmus):
    """The held two-link arm, both links flexible in the plane of the joint that turns, with
    1-4 bending modes per link: the FMU's first two coupled frequencies (its linearisation
    through Model Exchange) against Exudyn (16 and 32 elements per link, extrapolated). The
    assumed-mode model is a Rayleigh-Ritz model on nested bases: too stiff, less with every
    mode. `robofmu flex` prints the first coupled frequency and its converged estimate from
    the model alone (modes 4-6 extrapolated; default, mobile base: +0.1 % against the held
    one) and warns above 10 %: the estimate lies within 1 % of Exudyn, and the warning comes
    exactly where Exudyn's error exceeds 10 %."""
    rows = []
    for plane, (spec, joint, roots, _) in PLANES.items():
        links, tip = links_of(fmus[(plane, 1)])
        fe = [PlanarArm(links, roots, n, tip).frequencies(2) for n in (16, 32)]
        exact, est = richardson(*fe)
        errors = []
        for n in MODES:
            s = spec.format(n=n)
            f = Linearisation(fmus[(plane, n)], HELD, ["tau[1]", "tau[2]"]).frequencies(
                joint_indices(s), 2)
            errors.append(f / exact - 1)
            out = subprocess.run([str(TOOL), "flex", s, "-o", os.devnull + ".fmu"],
                                 capture_output=True, text=True).stderr
            converged = float(out.split("converged estimate ")[1].split(" Hz")[0])
            warned = "warning: these modes leave" in out
            rows.append((plane, n, f, exact, errors[-1], converged, warned))
            assert abs(converged / exact[0] - 1) < 0.01, out
            assert warned == (errors[-1][0] > 0.10), out
        errors = np.array(errors)
        print(f"\n{plane}: Exudyn {exact} Hz (16 -> 32 elements moved it by {3 * est / exact})")
        assert np.all(errors > 0)
        assert np.all(np.diff(errors, axis=0) < 0)
        # The extrapolated limit is left with the O(h^4) part of the mesh error, a thousandth
        # of the O(h^2) correction on the cantilever (first test); the FMU's errors are above
        # a twentieth of the correction, so their sign and order are Exudyn-proof.
        assert np.all(0.05 * 3 * est[0] / exact[0] < errors[:, 0])
    print("| plane | modes/link | f1 FMU | f1 Exudyn | f1 error | f2 FMU | f2 Exudyn | f2 error |"
          " robofmu estimate of f1 | warns |")
    for plane, n, f, exact, e, conv, warned in rows:
        print(f"| {plane} | {n} | {f[0]:.2f} | {exact[0]:.2f} | {100 * e[0]:+.2f} % | {f[1]:.1f} |"
              f" {exact[1]:.1f} | {100 * e[1]:+.2f} % | {conv:.2f} | {'yes' if warned else 'no'} |")


def test_loaded_basis_is_much_closer_at_one_and_two_modes(fmus):
    """The loaded basis (`robofmu flex --basis loaded`): each link's modes with the joint's
    pin at its root where the joint turns and everything outboard as a tip body (a rigid
    body through a joint that does not turn in the plane, condensed through one that does).
    The same held arm and Exudyn limit as the convergence study; the loaded basis is a
    Rayleigh-Ritz basis too (too stiff, less with every mode), and at 1 and 2 modes per link
    its first coupled frequency is several times closer to Exudyn than the paper's (measured:
    +0.29 % against +36 % at one mode, horizontal). `robofmu flex --basis loaded` prints the
    loaded basis's first frequency and does not warn."""
    print()
    rows = []
    for plane, (spec, joint, roots, _) in PLANES.items():
        links, tip = links_of(fmus[(plane, 1)])
        exact, _ = richardson(*[PlanarArm(links, roots, n, tip).frequencies(2)
                                for n in (16, 32)])
        paper, loaded = [], []
        for n in LOADED_MODES:
            s = spec.format(n=n)
            for basis, out in (("paper", paper), ("loaded", loaded)):
                path = fmus[(plane, n)] if basis == "paper" else fmus[(plane, n, basis)]
                f = Linearisation(path, HELD, ["tau[1]", "tau[2]"]).frequencies(
                    joint_indices(s), 2)
                out.append(f / exact - 1)
                rows.append((plane, n, basis, f, exact, out[-1]))
            # `robofmu flex` estimates and warns in the chosen basis: none of these warns.
            log = subprocess.run([str(TOOL), "flex", s, "--basis", "loaded", "-o",
                                  os.devnull + ".fmu"], capture_output=True, text=True).stderr
            chosen = float(log.split("first coupled frequency ")[1].split(" Hz")[0])
            assert abs(chosen / (1 + loaded[-1][0]) / exact[0] - 1) < 1e-3, log
            assert "warning" not in log, log
        paper, loaded = np.array(paper), np.array(loaded)
        print(f"{plane}: f1 error, paper {100 * paper[:, 0]} %, loaded {100 * loaded[:, 0]} %")
        assert np.all(loaded[:, 0] > 0) and np.all(np.diff(loaded[:, 0]) < 0)
        assert np.all(loaded[:, 0] < paper[:, 0] / 4), (paper, loaded)
    print("| plane | modes/link | basis | f1 FMU | f1 Exudyn | f1 error | f2 FMU | f2 error |")
    for plane, n, basis, f, exact, e in rows:
        print(f"| {plane} | {n} | {basis} | {f[0]:.2f} | {exact[0]:.2f} | {100 * e[0]:+.2f} % |"
              f" {f[1]:.1f} | {100 * e[1]:+.2f} % |")


ARMATURE = 0.5  # kg m^2 on joint 1, about the arm's own inertia about the joint (0.45)


def test_joint_armature_against_a_rotary_inertia_on_the_exudyn_hub(fmus):
    """`joint[1].armature` (the motor's reflected inertia on the joint's diagonal of the
    mass matrix) against Exudyn with the same rotary inertia on the pinned hub, the held arm
    in the horizontal plane (the plane where joint 1 turns, the hub fixed to the ground, so
    that the rotor's rate is the joint's). The rotor's inertia holds the hub back, so the pin
    acts more like a clamp with the outer link swinging on link 1: the first frequency falls
    (49.7 -> 14.1 Hz). The paper's clamped modes suit that better than a free pin (+10 % at one
    mode instead of +36 %); the loaded basis, whose root is a pin with this rotary inertia, is
    within 1e-4 from one mode."""
    spec, joint, roots, _ = PLANES["horizontal"]
    links, tip = links_of(fmus[("horizontal", 1)])
    free, _ = exudyn_frequencies(links, roots, tip)
    exact, _ = richardson(*[PlanarArm(links, roots, n, tip, hub_inertia=ARMATURE).frequencies(2)
                            for n in MESHES])
    start = {**HELD, "joint[1].armature": ARMATURE}
    errors = {}
    for basis, modes in (("paper", MODES), ("loaded", LOADED_MODES)):
        for n in modes:
            path = fmus[("horizontal", n)] if basis == "paper" else fmus[("horizontal", n, basis)]
            f = Linearisation(path, start, ["tau[1]", "tau[2]"]).frequencies(
                joint_indices(spec.format(n=n)), 2)
            errors[(basis, n)] = f[0] / exact[0] - 1
    print(f"\narmature {ARMATURE} kg m^2: Exudyn {exact[0]:.2f} Hz (without: {free[0]:.2f} Hz);"
          " f1 error " + ", ".join(f"{b} {n}: {100 * e:+.4f} %" for (b, n), e in errors.items()))
    assert exact[0] < 0.5 * free[0]
    paper = np.array([errors[("paper", n)] for n in MODES])
    loaded = np.array([errors[("loaded", n)] for n in LOADED_MODES])
    assert np.all(paper > 0) and np.all(np.diff(paper) < 0)
    assert 0.05 < paper[0] < 0.15
    assert np.all(np.abs(loaded) < 1e-4)


# Mobile base: the FMU's own platform (20 kg, 1 kg m^2, wheels, G and O1 0.1 m ahead of A).
MOBILE = {"g": 0.0, **{f"link[{i}].{k}": 0.0 for i in (1, 2) for k in ("kv", "gamma")}}


def convergence_rate(n, e):
    """p and the mode count reaching 1 % of e(n) ~ C n^-p, fitted through the last two."""
    p = np.log(e[-2] / e[-1]) / np.log(n[-1] / n[-2])
    reach = next((k for k, v in zip(n, e) if v < 0.01), None)
    return p, reach if reach is not None else n[-1] * (e[-1] / 0.01) ** (1 / p)


def test_coupled_frequencies_on_the_mobile_base_converge_to_exudyn(fmus):
    """The same study on the mobile base (the platform not held). Exudyn's platform is a rigid
    body in the plane of its yaw: the axle centre A slides along the heading, the wheels hold
    it laterally (the no-slip constraint, holonomic at first order about rest), it yaws about
    A; link 1 is pinned 0.1 m ahead of A. The FMU integrates the full nonholonomic base; its
    linearisation at rest is this one. In the vertical plane the platform can only slide along
    the straight arm (the links are axially rigid in the FMU), so the root stays a clamp and
    Exudyn's model is the held one. Both bases converge from above."""
    print()
    rows = []
    for plane, (spec, joint, roots, _) in PLANES.items():
        links, tip = links_of(fmus[(plane, 1)])
        start = start_values(fmus[(plane, 1)])
        pf = Platform.from_start_values(start)
        mobile_roots = (PLATFORM, *roots[1:]) if roots[0] == PIN else roots
        exact, est = richardson(*[PlanarArm(links, mobile_roots, n, tip, platform=pf)
                                  .frequencies(2) for n in (16, 32)])
        held, _ = richardson(*[PlanarArm(links, roots, n, tip).frequencies(2) for n in (16, 32)])
        errors = {}
        for basis, modes in (("paper", MODES), ("loaded", LOADED_MODES)):
            for n in modes:
                path = fmus[(plane, n)] if basis == "paper" else fmus[(plane, n, basis)]
                f = Linearisation(path, MOBILE, ["tau[1]", "tau[2]"]).frequencies(
                    joint_indices(spec.format(n=n)), 2)
                errors[(basis, n)] = f / exact - 1
                rows.append((plane, n, basis, f, exact, errors[(basis, n)]))
        paper = np.array([errors[("paper", n)][0] for n in MODES])
        loaded = np.array([errors[("loaded", n)][0] for n in LOADED_MODES])
        p, reach = convergence_rate(np.array(MODES), paper)
        print(f"{plane}: Exudyn mobile {exact} Hz, held {held} Hz; paper f1 error ~ N^-{p:.2f},"
              f" 1 % at N = {reach:.1f}; loaded {100 * loaded} %")
        assert np.all(paper > 0) and np.all(np.diff(paper) < 0)
        assert np.all(loaded > 0) and np.all(np.diff(loaded) < 0)
        assert np.all(loaded < paper[:len(loaded)] / 4)
        assert np.all(0.05 * 3 * est[0] / exact[0] < paper)
    print("| plane | modes/link | basis | f1 FMU | f1 Exudyn | f1 error | f2 FMU | f2 error |")
    for plane, n, basis, f, exact, e in rows:
        print(f"| {plane} | {n} | {basis} | {f[0]:.2f} | {exact[0]:.2f} | {100 * e[0]:+.2f} % |"
              f" {f[1]:.1f} | {100 * e[1]:+.2f} % |")


# The tip response: Kelvin-Voigt K_v = 7e6 Pa.s on both links in both codes (zeta = 1.2 % on
# the vertical first coupled mode, growing with frequency), so that after the pulse the
# response is the decaying first coupled vibration and not the phase of undamped modes at
# kilohertz that no mesh of a fixed size resolves over 0.5 s; no air damping (Exudyn's beam
# has none).
DAMPED = {**HELD, **{f"link[{i}].kv": 7e6 for i in (1, 2)}}
PULSE = 2e-3      # s: joint torque TAU0 sin^2(pi t / PULSE), then free
TAU0 = 10.0       # N.m
STOP = 0.5        # s
FORCED = 0.02     # s: the pulse and the ringing of the higher modes it excites


def pulse(t):
    return TAU0 * np.sin(np.pi * t / PULSE) ** 2 if t < PULSE else 0.0


def fmu_tip_deflection(path, joint, axis, base=DAMPED, pulse_step=2e-5, step=1e-4):
    """Co-simulation of the arm (held by the `base` start values, or not) under the torque
    pulse on `joint` (sampled at the midpoint of each communication step, O(h^2)); the tip
    deflection ee.p - ee.p_rigid along world `axis` every `step`."""
    md = fmpy.read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = fmpy.instantiate_fmu(fmpy.extract(path), md, fmi_type="CoSimulation")
    start = {**base, "solver.rel_tol": 1e-10, "solver.abs_tol": 1e-14}
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.setReal([vr[k] for k in start], list(start.values()))
    fmu.exitInitializationMode()
    out = [vr[f"ee.p[{axis}]"], vr[f"ee.p_rigid[{axis}]"]]
    k, ys = 0, [0.0]
    pulse_steps = int(round(PULSE / pulse_step))
    sample = int(round(step / pulse_step))
    while k < pulse_steps:
        t = k * pulse_step
        fmu.setReal([vr[f"tau[{joint}]"]], [pulse(t + pulse_step / 2)])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=pulse_step)
        k += 1
        if k % sample == 0:
            p, pr = fmu.getReal(out)
            ys.append(p - pr)
    fmu.setReal([vr[f"tau[{joint}]"]], [0.0])
    for j in range(int(round(PULSE / step)), int(round(STOP / step))):
        fmu.doStep(currentCommunicationPoint=j * step, communicationStepSize=step)
        p, pr = fmu.getReal(out)
        ys.append(p - pr)
    fmu.terminate()
    fmu.freeInstance()
    return np.arange(len(ys)) * step, np.array(ys)


EXUDYN_TIP = {}


def exudyn_tip(fmus, plane, mobile=False):
    """Exudyn's tip deflection after the pulse, 8 elements at 2e-5 s and 16 at 1e-5 s (each
    run once per module): the held arm, or on the platform where joint 1 turns (in the
    vertical plane the mobile base's root is the held clamp, see the frequency study)."""
    spec, joint, roots, _ = PLANES[plane]
    if mobile and roots[0] == PIN:
        roots = (PLATFORM, *roots[1:])
    key = (plane, roots)
    if key not in EXUDYN_TIP:
        links, tip = links_of(fmus[(plane, 1)])
        pf = Platform.from_start_values(start_values(fmus[(plane, 1)]))
        links = [dataclasses.replace(b, kelvin_voigt=7e6) for b in links]
        EXUDYN_TIP[key] = [PlanarArm(links, roots, n, tip, torque=pulse, driven=joint - 1,
                                     platform=pf).tip_deflection(STOP, h, 1e-4)
                           for n, h in ((8, 2e-5), (16, 1e-5))]
    return EXUDYN_TIP[key]


def tip_errors(runs):
    """Largest |FMU - Exudyn| over the forced window and after it, relative to Exudyn's
    peak, of a tip deflection y (on Exudyn's fine run's sample times)."""
    t, exudyn = runs[1]
    forced = t <= FORCED
    scale = np.max(np.abs(exudyn))

    def errors(y):
        e = np.abs(y - exudyn) / scale
        return e[forced].max(), e[~forced].max()
    return errors, scale


def test_tip_response_to_a_joint_torque_pulse_converges_to_exudyn(fmus):
    """0.5 s of the tip deflection after a 2 ms joint-torque pulse, 1-4 modes per link,
    against Exudyn (8 elements at 2e-5 s and 16 at 1e-5 s: their difference bounds its
    error). Two windows: the forced part (the pulse and 20 ms after, where the deflection
    under a moment at the pin needs the higher modes) and the free vibration after it."""
    print()
    rows = []
    for plane, (spec, joint, roots, axis) in PLANES.items():
        runs = exudyn_tip(fmus, plane)
        t = runs[1][0]
        errors, scale = tip_errors(runs)
        mesh = errors(runs[0][1])
        errs = []
        for n in MODES:
            tf, y = fmu_tip_deflection(fmus[(plane, n)], joint, axis)
            assert len(tf) == len(t) and np.allclose(tf, t, atol=1e-9)
            errs.append(errors(y))
            rows.append((plane, n, *errs[-1]))
        errs = np.array(errs)
        loaded = []
        for n in LOADED_MODES:
            tf, y = fmu_tip_deflection(fmus[(plane, n, "loaded")], joint, axis)
            loaded.append(errors(y))
            rows.append((f"{plane} (loaded basis)", n, *loaded[-1]))
        loaded = np.array(loaded)
        print(f"{plane}: tip peak {scale:.3e} m; Exudyn 8 -> 16 elements: forced"
              f" {100 * mesh[0]:.1f} %, free {100 * mesh[1]:.1f} %")
        for n, (ef, ev) in zip(MODES, errs):
            print(f"  {n} modes/link: forced {100 * ef:5.1f} %, free {100 * ev:5.1f} %")
        for n, (ef, ev) in zip(LOADED_MODES, loaded):
            print(f"  loaded basis, {n} modes/link: forced {100 * ef:5.1f} %,"
                  f" free {100 * ev:5.1f} %")
        # The loaded basis's one mode follows the free vibration better than the paper's.
        assert loaded[0, 1] < errs[0, 1]
        # Exudyn converges (linear elements and the trapezoidal rule: O(h^2), so the fine
        # run's error is about a third of the change) and the FMU's error falls with every mode.
        assert np.all(np.array(mesh) < 0.08)
        assert np.all(np.diff(errs, axis=0) < 0)
        # The forced part needs the higher modes everywhere: above Exudyn's error for all N.
        assert np.all(errs[:, 0] > mesh[0])
        if plane == "horizontal":
            # The free vibration carries the first frequency's +5.8 % (4 modes) over 25
            # periods: a phase error that only more modes remove.
            assert np.all(errs[:, 1] > mesh[1])
            assert errs[-1, 0] < 0.2 and 0.4 < errs[-1, 1] < 0.6
        else:
            # One mode is 12 % off; from two on the FMU is within Exudyn's own mesh change.
            assert errs[0, 1] > 3 * mesh[1] and np.all(errs[1:, 1] < mesh[1])
            assert errs[-1, 0] < 0.15
    print("| plane | modes/link | tip error, first 20 ms | tip error, 20 ms - 0.5 s |")
    for plane, n, ef, ev in rows:
        print(f"| {plane} | {n} | {100 * ef:.1f} % | {100 * ev:.1f} % |")


# Mobile base with the tip study's Kelvin-Voigt damping.
MOBILE_DAMPED = {**MOBILE, **{f"link[{i}].kv": 7e6 for i in (1, 2)}}


def test_tip_response_on_the_mobile_base_converges_to_exudyn(fmus):
    """The tip study on the mobile base (platform free; Exudyn's platform as in the frequency
    study, the motor's reaction on its yaw), 1-4 modes per link in both bases, the same
    windows and Exudyn meshes as on the held base. Horizontal: the pulse turns the arm one way
    and the platform the other; the platform's change of the tip deflection (0.7 % of its
    peak: the first frequency moves by 0.06 %, a phase over 25 periods) is reproduced by the
    loaded basis to 10 % of that change, within Exudyn's own uncertainty of it (its 8 -> 16
    elements change of it is 34 %). Vertical: the root is the held clamp to first order
    (Exudyn's held model); the FMU's free platform leaves the tip as on the held base."""
    print()
    rows = []
    for plane, (spec, joint, roots, axis) in PLANES.items():
        runs = exudyn_tip(fmus, plane, mobile=True)
        held_runs = exudyn_tip(fmus, plane)
        held = held_runs[1][1]
        t = runs[1][0]
        errors, scale = tip_errors(runs)
        mesh = errors(runs[0][1])
        moved = np.max(np.abs(runs[1][1] - held)) / scale
        errs = {}
        for basis in ("paper", "loaded"):
            for n in MODES:
                path = fmus[(plane, n)] if basis == "paper" else fmus[(plane, n, basis)]
                tf, y = fmu_tip_deflection(path, joint, axis, MOBILE_DAMPED)
                assert len(tf) == len(t) and np.allclose(tf, t, atol=1e-9)
                errs[basis] = errs.get(basis, []) + [errors(y)]
                rows.append((plane, basis, n, *errs[basis][-1]))
        paper, loaded = np.array(errs["paper"]), np.array(errs["loaded"])
        print(f"{plane}: tip peak {scale:.3e} m, {100 * moved:.2f} % of it from the held base;"
              f" Exudyn 8 -> 16 elements: forced {100 * mesh[0]:.1f} %, free {100 * mesh[1]:.1f} %")
        for basis, e in (("paper", paper), ("loaded", loaded)):
            print(f"  {basis}: forced " + ", ".join(f"{100 * v:.1f}" for v in e[:, 0])
                  + " %; free " + ", ".join(f"{100 * v:.1f}" for v in e[:, 1]) + " %")
        # Exudyn converges as on the held base; the forced window needs the higher modes in
        # both bases (above Exudyn's error for all N) and its error falls with every mode.
        assert np.all(np.array(mesh) < 0.08)
        assert np.all(np.diff(paper[:, 0]) < 0) and np.all(np.diff(loaded[:, 0]) < 0)
        assert np.all(paper[:, 0] > mesh[0]) and np.all(loaded[:, 0] > mesh[0])
        # After the pulse the loaded basis is within Exudyn's own mesh change from two modes,
        # where its error stops falling (1.4-1.7 % horizontal, 0.8 % vertical: Exudyn's
        # error, a third of its 8 -> 16 change, not the FMU's); one mode is above it.
        assert loaded[0, 1] > mesh[1] and np.all(loaded[1:, 1] < mesh[1])
        if plane == "horizontal":
            # The paper basis's free vibration carries its frequency error as phase: it falls
            # with every mode and stays far above Exudyn's error (50 % at four modes).
            assert np.all(np.diff(paper[:, 1]) < 0) and np.all(paper[:, 1] > mesh[1])
            assert paper[-1, 0] < 0.2 and 0.4 < paper[-1, 1] < 0.6
            assert np.all(loaded[:, 1] < paper[:, 1] / 4)
        # The platform's own effect: the FMU's mobile-minus-held tip deflection (loaded basis,
        # two modes, the same pulse on the held base) against Exudyn's.
        _, y_held = fmu_tip_deflection(fmus[(plane, 2, "loaded")], joint, axis)
        _, y_mobile = fmu_tip_deflection(fmus[(plane, 2, "loaded")], joint, axis, MOBILE_DAMPED)
        if plane == "horizontal":
            assert 0.002 < moved < 0.02
            change = runs[1][1] - held
            change_mesh = np.max(np.abs(runs[0][1] - held_runs[0][1] - change))
            change_err = np.max(np.abs(y_mobile - y_held - change))
            print(f"  platform's change of the tip: Exudyn {np.max(np.abs(change)):.3e} m"
                  f" (8 -> 16 elements: {change_mesh / np.max(np.abs(change)):.1%}), FMU"
                  f" (loaded, 2 modes) off by {change_err / np.max(np.abs(change)):.1%}")
            assert change_err < min(change_mesh, 0.2 * np.max(np.abs(change)))
        else:
            # One paper mode is 12 % off; from two on within Exudyn's own mesh change, where
            # the paper's error still falls (1.8, 1.1, 0.7 %) but Exudyn cannot confirm it.
            assert paper[0, 1] > 3 * mesh[1] and np.all(paper[1:, 1] < mesh[1])
            assert paper[-1, 0] < 0.15
            # The FMU's free platform moves the vertical response at second order only.
            print(f"  FMU (loaded, 2 modes) free platform - held: "
                  f"{np.max(np.abs(y_mobile - y_held)) / scale:.1e} of the peak")
            assert np.max(np.abs(y_mobile - y_held)) < 1e-3 * scale
    print("| plane | basis | modes/link | tip error, first 20 ms | tip error, 20 ms - 0.5 s |")
    for plane, basis, n, ef, ev in rows:
        print(f"| {plane} | {basis} | {n} | {100 * ef:.1f} % | {100 * ev:.1f} % |")

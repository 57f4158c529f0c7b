"""The SSP systems of packaging/systems/ for the control tests: where they are, whether they
hold the FMUs now in dist/, and their runs in every master (cached per process)."""
import pathlib
import sys
import zipfile

import fmpy
import numpy as np
import pytest

from conftest import DIST, ROOT

sys.path.insert(0, str(ROOT / "packaging"))
import cosim_masters  # noqa: E402

SYSTEMS = ROOT / "packaging" / "systems"
MASTERS = list(cosim_masters.MASTERS)
STOP = 2.5
N = {"Zoro1": 6, "RRR": 3}
LIMITS = {"Zoro1": np.array([40.0, 40.0, 20.0, 5.0, 5.0, 2.0]), "RRR": np.array([3.0, 30.0, 5.0])}


def ssp_path(name):
    """packaging/systems/<name>.ssp, refused when missing or when an FMU inside it is not the
    one in dist/ (a stale system would test old binaries)."""
    p = SYSTEMS / f"{name}.ssp"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `cargo run --release --bin packaging -- systems`")
    with zipfile.ZipFile(p) as z:
        for res in (n for n in z.namelist() if n.startswith("resources/") and n.endswith(".fmu")):
            inside = z.read(res)
            dist = DIST / pathlib.Path(res).name
            if not dist.exists() or dist.read_bytes() != inside:
                pytest.fail(f"{p}: {res} differs from {dist}: rerun `packaging -- systems`")
    return str(p)


_cache = {}


def run(master, arm, controller, overrides=None):
    """Record of system <arm>_<controller> in `master`: time (n,), q, qd, q_ref, tau (the
    torque the robot receives), each (N, n)."""
    key = (master, arm, controller, tuple(sorted((overrides or {}).items())))
    if key not in _cache:
        n = N[arm]
        names = [f"{c}.{v}[{i}]" for c, v in (("robot", "q"), ("robot", "qd"), ("trajectory", "q_ref"), ("robot", "tau"))
                 for i in range(1, n + 1)]
        r = cosim_masters.run(master, ssp_path(f"{arm}_{controller}"), names, STOP, overrides=overrides)
        g = lambda c, v: np.array([r[f"{c}.{v}[{i}]"] for i in range(1, n + 1)])  # noqa: E731
        _cache[key] = {"time": r["time"], "q": g("robot", "q"), "qd": g("robot", "qd"),
                       "q_ref": g("trajectory", "q_ref"), "tau": g("robot", "tau")}
    return _cache[key]


def model_description(fmu):
    return fmpy.read_model_description(str(DIST / f"{fmu}.fmu"))

"""The 3D views of runs in a real browser: headless Chromium (the Debian package, WebGL on
SwiftShader) loads the demo pages (ZORO-1 under PID in fmpy's SSP master, the flexible mobile
manipulator under PID in libcosim: 30,000 samples), screenshots them frozen at t = 0 and at the
end (`?t=0`, `?t=end`), and reads back where the page drew each part (`data-screen`)."""
import html
import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

import numpy as np
import pytest
from PIL import Image

from conftest import DIST, ROOT, fmu_path

sys.path.insert(0, str(ROOT / "python"))
from robofmu.view import tool, view  # noqa: E402

SIZE = (800, 600)
BACKGROUND = np.array([244, 244, 244])
TOOL = [200, 60, 160]  # src/cosim/scene.rs colors::TOOL
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
         f"--window-size={SIZE[0]},{SIZE[1]}"]


def chromium(args, url):
    with tempfile.TemporaryDirectory() as profile:
        p = subprocess.run(["chromium", *FLAGS, f"--user-data-dir={profile}", *args, url],
                           capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
    return p.stdout


def screenshot(page, t, png):
    chromium([f"--screenshot={png}"], f"file://{page}?t={t}&w={SIZE[0]}&h={SIZE[1]}")
    return np.asarray(Image.open(png).convert("RGB"), dtype=int)


def drawn(page, t):
    """The page's own account after loading: shown frame, each part's pixel, load time."""
    body = re.search(r"<body([^>]*)>", chromium(["--dump-dom"], f"file://{page}?t={t}&w={SIZE[0]}&h={SIZE[1]}")).group(1)
    attrs = {k: html.unescape(v) for k, v in re.findall(r'data-([a-z-]+)="([^"]*)"', body)}
    assert attrs.get("ready") == "1" and attrs["canvas"] == f"{SIZE[0]}x{SIZE[1]}", attrs
    return int(attrs["frame"]), json.loads(attrs["screen"]), float(attrs["load-ms"])


def page_data(page):
    text = pathlib.Path(page).read_text()
    block = text.split('<script type="application/json" id="robofmu-data">')[1].split("</script>")[0]
    return json.loads(block.replace("<\\/", "</"))


@pytest.fixture(scope="module")
def demos(tmp_path_factory):
    """Runs the two demo scripts (as packaging/demo.sh does) into a fresh folder."""
    out = tmp_path_factory.mktemp("demo")
    systems = ROOT / "packaging" / "systems"
    py = sys.executable
    for script, ssp in (("demo_control.py", "Zoro1_PID.ssp"),
                        ("demo_mobile_flex.py", "MobileFlex2_PID.ssp")):
        subprocess.run([py, str(ROOT / "packaging" / script), "--ssp", str(systems / ssp),
                        "--dist", str(DIST), "--out", str(out)], check=True, cwd=ROOT,
                       capture_output=True)
    return out


@pytest.mark.parametrize("name,frames", [("demo_zoro1_pid", 2500), ("demo_mobile_flex_pid", 3000)])
def test_demo_page_draws_the_robot_and_its_motion(demos, tmp_path, name, frames):
    page = demos / f"{name}.html"
    data = page_data(page)
    assert len(data["times"]) == frames
    first, last = screenshot(page, "0", tmp_path / "t0.png"), screenshot(page, "end", tmp_path / "end.png")
    assert first.shape == (SIZE[1], SIZE[0], 3)
    # Drawn: the robot's colours (saturated; the background and grid are grey) fill part of the
    # middle of the canvas, where the page centres the run's bounds.
    h, w = SIZE[1], SIZE[0]
    middle = (slice(h // 5, 4 * h // 5), slice(w // 5, 4 * w // 5))
    for img in (first, last):
        saturation = img.max(axis=2) - img.min(axis=2)
        assert (saturation[middle] > 60).sum() > 1500, (saturation[middle] > 60).sum()
        assert np.abs(img[h // 2, 5] - BACKGROUND).max() < 40  # left edge: background or grid
    # Moved: the end effector (the tool-coloured sphere) is elsewhere on screen at the end, and
    # the images differ around it there and where it started.
    k0, screen0, _ = drawn(page, "0")
    k1, screen1, _ = drawn(page, "end")
    assert (k0, k1) == (0, frames - 1)
    tool_part = next(i for i, p in enumerate(data["parts"]) if p["color"] == TOOL)
    (x0, y0), (x1, y1) = screen0[tool_part], screen1[tool_part]
    assert np.hypot(x1 - x0, y1 - y0) > 10, (screen0[tool_part], screen1[tool_part])
    for x, y in ((x0, y0), (x1, y1)):
        window = (slice(y - 6, y + 7), slice(x - 6, x + 7))
        diff = np.abs(first[window] - last[window]).max(axis=2)
        assert (diff > 40).sum() > 20, (name, x, y)
    # Kept for a look (doc/ holds the committed copies).
    os.makedirs(ROOT / "out", exist_ok=True)
    Image.fromarray(last.astype(np.uint8)).save(ROOT / "out" / f"{name}_end.png")


def test_load_time_of_a_30000_sample_run_is_reported(tmp_path):
    """Measured, not asserted: milliseconds from navigation to the first drawn frame of a
    30,000-step run of the mobile manipulator (`packaging simulate`, 0.1 ms steps for 3 s), as
    the page is by default (3,000 frames) and with every sample a frame."""
    csv = tmp_path / "run.csv"
    names = ["q[1]", "q[2]", "link[1].bending_y.delta[1]", "link[2].bending_y.delta[1]",
             "base.x", "base.y", "base.phi", "wheelR.angle", "wheelL.angle", "ee.p[3]"]
    subprocess.run([str(ROOT / "target" / "release" / "packaging"), "simulate", "MobileFlex2", "--stop", "3", "--step", "1e-4",
                    "--set", "qd0[1]=1", "--out", str(csv)] + sum([["--output", n] for n in names], []),
                   check=True, capture_output=True)
    report = []
    for frames in (3000, 30001):
        page = tmp_path / f"view{frames}.html"
        start = time.perf_counter()
        subprocess.run(tool() + [str(csv), "--fmu", fmu_path("MobileFlex2"), "-o", str(page),
                                 "--max-frames", str(frames)], check=True, capture_output=True)
        write_s = time.perf_counter() - start
        assert len(page_data(page)["times"]) == frames
        k, _, ms = drawn(page, "end")
        assert k == frames - 1
        report.append(f"{frames} frames: page written in {write_s:.2f} s, "
                      f"{page.stat().st_size / 1e6:.1f} MB, drawn {ms:.0f} ms after navigation")
    print("30,001-sample run: " + "; ".join(report))


def run_of(model, stop=0.05, **start):
    import fmpy
    return fmpy.simulate_fmu(fmu_path(model), stop_time=stop, output_interval=0.01,
                             start_values=start)


def test_python_helper_returns_the_page_of_an_fmpy_result(tmp_path):
    r = run_of("Zoro1", 0.2, **{"q0[2]": 0.4})
    out = tmp_path / "z.html"
    text = view(r, fmu_path("Zoro1"), out, output="ee.p[3]")
    assert text == out.read_text()
    data = page_data(out)
    assert data["output"]["name"] == "ee.p[3]"
    assert np.allclose(data["output"]["values"], r["ee.p[3]"], rtol=0, atol=1e-12)
    assert np.allclose(data["times"], r["time"], rtol=0, atol=1e-12)


def test_bad_runs_fail_with_the_missing_columns_named_and_no_file(tmp_path):
    rrr = run_of("RRRArm")
    out = tmp_path / "v.html"
    with pytest.raises(RuntimeError, match=r"q\[4\], q\[5\], q\[6\]"):
        view(rrr, fmu_path("Zoro1"), out)
    with pytest.raises(RuntimeError, match="another FMU"):
        view(run_of("Zoro1"), fmu_path("RRRArm"), out)
    empty = tmp_path / "empty.csv"
    empty.write_text('"time","q[1]"\n')
    p = subprocess.run(tool() + [str(empty), "--fmu", fmu_path("RRRArm"), "-o", str(out)],
                       capture_output=True, text=True)
    assert p.returncode != 0 and "no samples" in p.stderr, p.stderr
    assert list(tmp_path.iterdir()) == [empty]

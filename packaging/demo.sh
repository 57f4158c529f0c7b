#!/usr/bin/env bash
# The main job: build every FMU into dist/ and run a demo co-simulation (RRRArm in fmpy under
# a torque profile), writing out/demo_rrr_arm.png; then the SSP systems and ZORO-1 under PID
# in fmpy's SSP master, writing out/demo_zoro1_pid.png; then the flexible mobile manipulator
# under joint PID in libcosim, writing out/demo_mobile_flex_pid.png. The two PID demos also
# write the 3D views of their runs, out/demo_zoro1_pid.html and out/demo_mobile_flex_pid.html.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/setup-env.sh
cargo run --release --bin packaging -- build --out dist
.venv/bin/python packaging/demo.py --out out
cargo run --release --bin packaging -- systems
.venv/bin/python packaging/demo_control.py --out out
.venv/bin/python packaging/demo_mobile_flex.py --out out

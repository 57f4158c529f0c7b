#!/usr/bin/env bash
# The main job: build every FMU into dist/ and run a demo co-simulation (RRRArm in fmpy under
# a torque profile), writing out/demo_rrr_arm.png; then the SSP systems and ZORO-1 under PID
# in fmpy's SSP master, writing out/demo_zoro1_pid.png; then the flexible mobile manipulator
# under joint PID in libcosim, writing out/demo_mobile_flex_pid.png. The two PID demos also
# write the 3D views of their runs, out/demo_zoro1_pid.html and out/demo_mobile_flex_pid.html.
# Last, UR5 and Panda from their URDFs with robofmu (out/ur5.fmu, out/panda.fmu).
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/setup-env.sh
cargo run --release --bin packaging -- build --out dist
# The user's tool (robofmu urdf | dh | flex | …), next to the FMU binary it ships.
cargo build --release --bin robofmu
.venv/bin/python packaging/demo.py --out out
cargo run --release --bin packaging -- systems
.venv/bin/python packaging/demo_control.py --out out
.venv/bin/python packaging/demo_mobile_flex.py --out out
# Your own robot: UR5 and Panda (URDFs of example-robot-data) as FMUs, in under a second each.
robots=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
target/release/robofmu urdf "$robots/ur_description/urdf/ur5_robot.urdf" -o out/ur5.fmu
target/release/robofmu urdf "$robots/panda_description/urdf/panda.urdf" -o out/panda.fmu
target/release/robofmu info out/ur5.fmu

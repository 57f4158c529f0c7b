#!/usr/bin/env bash
# Forward dynamics: our ABA against Pinocchio's C++ ABA, side by side in one run, on the same
# model and the same random states; the full Jacobian of ABA w.r.t. (q, v, tau) by our dual
# numbers against Pinocchio's computeABADerivatives; then the 1 ms fmi2DoStep of a generated
# UR5 FMU and one fmi2GetDerivatives of it in Model Exchange against Pinocchio's ABA.
#
#   bash packaging/bench-vs-pinocchio.sh [ROUNDS]
#
# PROFILE=fmu-dev builds and runs the Rust side with that Cargo profile instead of release (LTO);
# SKIP_SETUP=1 skips packaging/setup-env.sh (a git worktree sharing another checkout's .venv).
#
# ZORO-1: the chain the Zoro1 FMU builds from its start values, written as numbers by
# `packaging dynamics-probe Zoro1 --write-model`; the C++ side (benches/pinocchio, header-only
# Pinocchio of the `pin` wheel, -O3) builds its pinocchio::Model from that file. Both sides
# time 100 sweeps over the same 64 states per round and print the median over ROUNDS rounds.
# URDF robots (UR5, Panda, Talos reduced; example-robot-data, fixed base): `robofmu urdf`
# generates the FMU, `packaging tree-probe` runs the engine that FMU runs on its
# resources/model.json, and the C++ side gets its model from Pinocchio's own URDF parser
# (pinocchio::urdf::buildModel) reading the same file; one sweep over the same 1000 states per
# round, median over ROUNDS rounds. Accelerations are compared before anything is timed.
# The measurements alternate (Rust, C++, Rust, C++) so that a load change on the shared
# machine hits both; each ratio uses the better of each side's runs. Not part of the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-31}"
profile="${PROFILE:-release}"
bin="target/$profile"
[ "${SKIP_SETUP:-0}" = 1 ] || bash packaging/setup-env.sh
prefix="$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
# Pinocchio's headers need Eigen's and its URDF parser urdfdom's; the pin wheel brings neither
# (cmeel-eigen, cmeel-urdfdom and cmeel-urdfdom-headers do, pinned in packaging/requirements.txt).
[ -d "$prefix/include/eigen3" ] || { echo "no Eigen headers in $prefix (cmeel-eigen)" >&2; exit 1; }
[ -f "$prefix/include/urdfdom_headers/urdf_model/model.h" ] ||
  { echo "no urdfdom headers in $prefix (cmeel-urdfdom-headers)" >&2; exit 1; }
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
cargo build -q --profile "$profile" --lib --bin packaging --bin robofmu
PATH="$PWD/.venv/bin:$PATH" cmake -S benches/pinocchio -B target/pinocchio-bench \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -Wno-author -Wno-deprecated >/dev/null
PATH="$PWD/.venv/bin:$PATH" cmake --build target/pinocchio-bench >/dev/null

dir=target/pinocchio-bench
./$bin/packaging dynamics-probe Zoro1 --write-model --out "$dir/zoro1_model.txt"
.venv/bin/python - "$dir/states.csv" <<'EOF'
import sys
import numpy as np
rng = np.random.default_rng(7)
n = 64
x = np.hstack([rng.uniform(-np.pi, np.pi, (n, 6)), rng.uniform(-3, 3, (n, 6)),
               rng.uniform(-5, 5, (n, 6)), np.zeros((n, 6))])
np.savetxt(sys.argv[1], x, delimiter=",", fmt="%.17g")
EOF

# Same accelerations first: the timed code is the checked code.
./$bin/packaging dynamics-probe Zoro1 --states "$dir/states.csv" --out "$dir/ours.csv"
.venv/bin/python - "$dir" <<'EOF'
import sys
import numpy as np
import pinocchio as pin
d = sys.argv[1]
lines = [l.split() for l in open(f"{d}/zoro1_model.txt") if l.strip()]
rows = [np.array(l, dtype=float) for l in lines]
m = pin.Model()
for i, r in enumerate(rows[:-1]):
    X = pin.SE3(pin.utils.rotate("x", r[0]), np.array([r[1], 0, 0])) * \
        pin.SE3(pin.utils.rotate("z", r[3]), np.array([0, 0, r[2]]))
    j = m.addJoint(i, pin.JointModelRZ(), X, f"j{i + 1}")
    I = np.array([[r[8], r[11], r[12]], [r[11], r[9], r[13]], [r[12], r[13], r[10]]])
    m.appendBodyToJoint(j, pin.Inertia(r[4], r[5:8], I), pin.SE3.Identity())
m.gravity = pin.Motion(rows[-1], np.zeros(3))
data = m.createData()
x = np.loadtxt(f"{d}/states.csv", delimiter=",")
ours = np.loadtxt(f"{d}/ours.csv", delimiter=",")[:, -6:]
err = max(np.max(np.abs(ours[k] - pin.aba(m, data, s[:6], s[6:12], s[12:18]))) /
          np.max(np.abs(ours[k])) for k, s in enumerate(x))
print(f"ABA agreement with Pinocchio on the benchmark states: max relative difference {err:.1e}")
assert err < 1e-10
EOF

best_rust=inf best_pin_local=inf best_pin_world=inf
for _ in 1 2; do
  r=$(./$bin/packaging dynamics-probe Zoro1 --states "$dir/states.csv" --time-rounds "$rounds")
  read -r pl pw _ < <("$dir/aba_bench" "$dir/zoro1_model.txt" "$dir/states.csv" "$rounds")
  best_rust=$(python3 -c "print(min(float('$best_rust'), $r))")
  best_pin_local=$(python3 -c "print(min(float('$best_pin_local'), $pl))")
  best_pin_world=$(python3 -c "print(min(float('$best_pin_world'), $pw))")
done
python3 - "$best_rust" "$best_pin_local" "$best_pin_world" <<'EOF'
import sys
rust, local, world = map(float, sys.argv[1:])
pin_best = min(local, world)
print(f"ZORO-1 forward dynamics, ns per call (median of rounds, best of 2 runs):")
print(f"  robofmu SerialChain::aba              {rust:8.1f} ns")
print(f"  Pinocchio aba, Convention::LOCAL      {local:8.1f} ns")
print(f"  Pinocchio aba, Convention::WORLD      {world:8.1f} ns")
print(f"  ratio robofmu / Pinocchio (faster)    {rust / pin_best:8.2f}")
EOF

# URDF robots, fixed base.
robots="$prefix/share/example-robot-data/robots"
urdf_rows=()
for spec in UR5:ur_description/urdf/ur5_robot.urdf Panda:panda_description/urdf/panda.urdf \
  Talos_reduced:talos_data/robots/talos_reduced.urdf; do
  name=${spec%%:*} urdf="$robots/${spec#*:}"
  fmu="$dir/$name.fmu"
  ./$bin/robofmu urdf "$urdf" -o "$fmu" --root fixed >/dev/null
  # Same random states for both sides; prints nv and the gravity the FMU carries; refuses
  # nq != nv.
  nv_g=$(.venv/bin/python - "$urdf" "$fmu" "$dir/$name-states.csv" <<'EOF'
import json
import sys
import zipfile
import numpy as np
import pinocchio as pin
urdf, fmu, out = sys.argv[1:]
m = pin.buildModelFromUrdf(urdf)
if m.nq != m.nv:
    sys.exit(f"{urdf}: nq = {m.nq} != nv = {m.nv} (continuous joints): q would not mean the same")
robot = json.loads(zipfile.ZipFile(fmu).read("resources/model.json"))["robot"]
rng = np.random.default_rng(7)
n, nv = 1000, m.nv
x = np.hstack([rng.uniform(-np.pi, np.pi, (n, nv)), rng.uniform(-3, 3, (n, nv)),
               rng.uniform(-5, 5, (n, nv)), np.zeros((n, nv))])
np.savetxt(out, x, delimiter=",", fmt="%.17g")
print(nv, repr(float(robot["gravity"])))
EOF
  )
  read -r nv g <<<"$nv_g"
  # Same accelerations first: the timed code (both sides) is the checked code.
  ./$bin/packaging tree-probe "$fmu" --states "$dir/$name-states.csv" >"$dir/$name-ours.csv"
  "$dir/urdf_aba_bench" "$urdf" "$dir/$name-states.csv" 1 "$g" "$dir/$name-pin.csv" >/dev/null
  .venv/bin/python - "$name" "$dir/$name-ours.csv" "$dir/$name-pin.csv" <<'EOF'
import sys
import numpy as np
name, ours, theirs = sys.argv[1:]
theirs = np.loadtxt(theirs, delimiter=",", ndmin=2)
ours = np.loadtxt(ours, delimiter=",", ndmin=2)[:, -theirs.shape[1]:]
assert ours.shape == theirs.shape, (ours.shape, theirs.shape)
err = max(np.max(np.abs(a - b)) / np.max(np.abs(b)) for a, b in zip(ours, theirs))
print(f"{name}: ABA agreement with Pinocchio's C++ ABA on its own URDF model, benchmark "
      f"states: max relative difference {err:.1e}")
assert err < 1e-10
EOF
  best_ours=inf best_local=inf best_world=inf
  for _ in 1 2; do
    r=$(./$bin/packaging tree-probe "$fmu" --states "$dir/$name-states.csv" \
      --time-rounds "$rounds")
    p=$("$dir/urdf_aba_bench" "$urdf" "$dir/$name-states.csv" "$rounds" "$g" "$dir/$name-pin.csv")
    read -r r _ <<<"$r"
    read -r pl pw _ <<<"$p"
    best_ours=$(python3 -c "print(min(float('$best_ours'), $r))")
    best_local=$(python3 -c "print(min(float('$best_local'), $pl))")
    best_world=$(python3 -c "print(min(float('$best_world'), $pw))")
  done
  urdf_rows+=("$name $nv $best_ours $best_local $best_world")
  # The peer of one fmi2GetDerivatives of the UR5 FMU (below): Pinocchio's better ABA.
  if [ "$name" = UR5 ]; then ur5_pin=$(python3 -c "print(min($best_local, $best_world))"); fi
done
python3 - "${urdf_rows[@]}" <<'EOF'
import sys
print("URDF robots (fixed base), forward dynamics, ns per call (median of rounds, best of 2 runs):")
print(f"  {'robot':<14} {'nv':>3} {'robofmu tree ABA':>17} {'Pinocchio LOCAL':>16} "
      f"{'Pinocchio WORLD':>16} {'ratio robofmu/Pinocchio':>24}")
for row in sys.argv[1:]:
    name, nv, ours, local, world = row.split()
    ours, local, world = float(ours), float(local), float(world)
    print(f"  {name:<14} {nv:>3} {ours:14.1f} ns {local:13.1f} ns {world:13.1f} ns "
          f"{ours / min(local, world):24.2f}")
EOF

# Jacobians ∂q̈/∂(q, v, τ): our dual numbers (one dual ABA per column, 3 nv columns;
# `packaging tree-probe --jacobian`) and our analytical derivatives (Carpentier & Mansard's RNEA
# derivatives and M⁻¹, what the tree FMUs' fmi2GetDirectionalDerivative caches per point;
# `--jacobian --analytic`) against
# Pinocchio's analytical computeABADerivatives, on the same models and states as above. ZORO-1
# as the FMU that `robofmu dh examples/dh/zoro1.toml` makes (the tree engine) against the C++
# model of the chain; then the shipped Zoro1's DH chain on the same states.
# Agreement first, then timing alternated as above.
./$bin/robofmu dh examples/dh/zoro1.toml -o "$dir/ZORO1.fmu" >/dev/null
cp "$dir/states.csv" "$dir/ZORO1-states.csv"
jac_rows=()
for name in ZORO1 UR5 Panda; do
  if [ "$name" = ZORO1 ]; then
    model=(dh "$dir/zoro1_model.txt")
  else
    g=$(.venv/bin/python -c "import json, sys, zipfile; print(repr(float(json.loads(zipfile.ZipFile(sys.argv[1]).read('resources/model.json'))['robot']['gravity'])))" "$dir/$name.fmu")
    urdf=$robots/ur_description/urdf/ur5_robot.urdf
    [ "$name" = Panda ] && urdf=$robots/panda_description/urdf/panda.urdf
    model=(urdf "$urdf" "$g")
  fi
  ./$bin/packaging tree-probe "$dir/$name.fmu" --states "$dir/$name-states.csv" \
    --jacobian >"$dir/$name-jac-ours.csv"
  ./$bin/packaging tree-probe "$dir/$name.fmu" --states "$dir/$name-states.csv" \
    --jacobian --analytic >"$dir/$name-jac-analytic.csv"
  "$dir/aba_derivatives_bench" "${model[@]}" "$dir/$name-states.csv" 1 "$dir/$name-jac-pin.csv" >/dev/null
  for kind in ours:duals analytic:analytical; do
    .venv/bin/python - "$name" "$dir/$name-jac-${kind%%:*}.csv" "$dir/$name-jac-pin.csv" "${kind#*:}" <<'EOF'
import sys
import numpy as np
name, ours, theirs, how = sys.argv[1:]
ours, theirs = (np.loadtxt(f, delimiter=",", ndmin=2) for f in (ours, theirs))
assert ours.shape == theirs.shape, (ours.shape, theirs.shape)
nn = ours.shape[1] // 3
err = max(np.max(np.abs(a[k * nn:(k + 1) * nn] - b[k * nn:(k + 1) * nn]))
          / max(1.0, np.max(np.abs(b[k * nn:(k + 1) * nn])))
          for a, b in zip(ours, theirs) for k in range(3))
print(f"{name}: Jacobian of ABA ({how}) vs Pinocchio computeABADerivatives, benchmark "
      f"states: max relative difference {err:.1e}")
assert err < 1e-9
EOF
  done
  best_ours=inf best_an=inf best_pin=inf
  for _ in 1 2; do
    r=$(./$bin/packaging tree-probe "$dir/$name.fmu" --states "$dir/$name-states.csv" \
      --jacobian --time-rounds "$rounds")
    p=$("$dir/aba_derivatives_bench" "${model[@]}" "$dir/$name-states.csv" "$rounds" "$dir/$name-jac-pin.csv")
    a=$(./$bin/packaging tree-probe "$dir/$name.fmu" --states "$dir/$name-states.csv" \
      --jacobian --analytic --time-rounds "$rounds")
    read -r r _ <<<"$r"
    read -r a _ <<<"$a"
    best_ours=$(python3 -c "print(min(float('$best_ours'), $r))")
    best_an=$(python3 -c "print(min(float('$best_an'), $a))")
    best_pin=$(python3 -c "print(min(float('$best_pin'), $p))")
  done
  nv=$(head -1 "$dir/$name-states.csv" | awk -F, '{print NF / 4}')
  jac_rows+=("$name $nv $best_ours $best_an $best_pin")
done
# The shipped Zoro1 FMU's own engine, the DH chain (SerialChain<6>, one Dual64 ABA per column;
# `packaging dynamics-probe Zoro1 --jacobian`), on the ZORO-1 states against the same
# Pinocchio Jacobians.
./$bin/packaging dynamics-probe Zoro1 --states "$dir/ZORO1-states.csv" --jacobian \
  --out "$dir/Zoro1-jac-chain.csv"
.venv/bin/python - "$dir/Zoro1-jac-chain.csv" "$dir/ZORO1-jac-pin.csv" <<'EOF'
import sys
import numpy as np
ours, theirs = (np.loadtxt(f, delimiter=",", ndmin=2) for f in sys.argv[1:])
assert ours.shape == theirs.shape, (ours.shape, theirs.shape)
nn = ours.shape[1] // 3
err = max(np.max(np.abs(a[k * nn:(k + 1) * nn] - b[k * nn:(k + 1) * nn]))
          / max(1.0, np.max(np.abs(b[k * nn:(k + 1) * nn])))
          for a, b in zip(ours, theirs) for k in range(3))
print(f"Zoro1 (DH chain): Jacobian of ABA (dual numbers) vs Pinocchio computeABADerivatives: "
      f"max relative difference {err:.1e}")
assert err < 1e-9
EOF
best_ours=inf best_pin=inf
for _ in 1 2; do
  r=$(./$bin/packaging dynamics-probe Zoro1 --states "$dir/ZORO1-states.csv" \
    --jacobian --time-rounds "$rounds")
  p=$("$dir/aba_derivatives_bench" dh "$dir/zoro1_model.txt" "$dir/ZORO1-states.csv" "$rounds" \
    "$dir/ZORO1-jac-pin.csv")
  best_ours=$(python3 -c "print(min(float('$best_ours'), $r))")
  best_pin=$(python3 -c "print(min(float('$best_pin'), $p))")
done
jac_rows+=("Zoro1-chain 6 $best_ours - $best_pin")
python3 - "${jac_rows[@]}" <<'EOF'
import sys
print("Full Jacobian of ABA w.r.t. (q, v, tau), ns per Jacobian (median of rounds, best of 2 runs):")
print(f"  {'robot':<11} {'nv':>3} {'robofmu duals (3 nv ABA)':>25} {'ratio':>6} "
      f"{'robofmu analytical':>19} {'ratio':>6} {'Pinocchio computeABADerivatives':>32}")
for row in sys.argv[1:]:
    name, nv, ours, an, pin = row.split()
    ours, pin = float(ours), float(pin)
    an_cols = (f"{float(an):16.1f} ns {float(an) / pin:6.2f}" if an != "-"
               else f"{'-':>19} {'':>6}")
    print(f"  {name:<11} {nv:>3} {ours:22.1f} ns {ours / pin:6.2f} {an_cols} {pin:29.1f} ns")
EOF

# One 1 ms fmi2DoStep of the generated UR5 FMU through the C ABI (benches/fmu_step.rs), unzipped
# with its resources: fmi2Instantiate reads resources/model.json through fmuResourceLocation.
rm -rf "$dir/UR5"
.venv/bin/python -c "import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])" \
  "$dir/UR5.fmu" "$dir/UR5"
bench_profile=()
[ "$profile" = release ] || bench_profile=(--profile "$profile")
# Then one fmi2SetContinuousStates + fmi2GetDerivatives of the same FMU in Model Exchange, beside
# Pinocchio's ABA of UR5 measured above.
ROBOFMU_PEER_ABA_NS="${ur5_pin:-}" ROBOFMU_GENERATED_FMU="$dir/UR5" \
  cargo bench -q "${bench_profile[@]}" --bench fmu_step

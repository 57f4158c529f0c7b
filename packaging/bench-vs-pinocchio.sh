#!/usr/bin/env bash
# Forward dynamics of ZORO-1: our ABA against Pinocchio's C++ ABA, side by side in one run, on
# the same model and the same random states.
#
#   bash packaging/bench-vs-pinocchio.sh [ROUNDS]
#
# The model is the chain the Zoro1 FMU builds from its start values, written as numbers by
# `packaging dynamics-probe Zoro1 --write-model`; the C++ side (benches/pinocchio, header-only
# Pinocchio of the `pin` wheel, -O3) builds its pinocchio::Model from that file. Both sides
# time 100 sweeps over the same 64 states per round and print the median over ROUNDS rounds.
# The two measurements alternate (Rust, C++, Rust, C++) so that a load change on the shared
# machine hits both; the ratio uses the better of each side's runs. Not part of the test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
rounds="${1:-31}"
bash packaging/setup-env.sh
prefix="$(.venv/bin/python -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')/cmeel.prefix"
# Pinocchio's headers need Eigen's; the pin wheel does not bring them (cmeel-eigen does, pinned
# in packaging/requirements.txt).
[ -d "$prefix/include/eigen3" ] || { echo "no Eigen headers in $prefix (cmeel-eigen)" >&2; exit 1; }
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
cargo build -q --release --bin packaging
PATH="$PWD/.venv/bin:$PATH" cmake -S benches/pinocchio -B target/pinocchio-bench \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release -Wno-author -Wno-deprecated >/dev/null
PATH="$PWD/.venv/bin:$PATH" cmake --build target/pinocchio-bench >/dev/null

dir=target/pinocchio-bench
./target/release/packaging dynamics-probe Zoro1 --write-model --out "$dir/zoro1_model.txt"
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
./target/release/packaging dynamics-probe Zoro1 --states "$dir/states.csv" --out "$dir/ours.csv"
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
  r=$(./target/release/packaging dynamics-probe Zoro1 --states "$dir/states.csv" --time-rounds "$rounds")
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

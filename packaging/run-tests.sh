#!/usr/bin/env bash
# Every test: formatting and lints, the Rust unit and integration tests (dynamics oracles,
# the C ABI loaded as an importer would), then the Python tests with fmpy and the other
# masters on the FMUs freshly built into dist/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/setup-env.sh
export CARGO_BUILD_JOBS="${CARGO_BUILD_JOBS:-2}"
cargo fmt --check
cargo clippy --all-targets -- -D warnings
cargo run --release --bin packaging -- build --out dist
# The user's tool (robofmu urdf | dh | flex | …), next to the FMU binary it ships.
cargo build --release --bin robofmu
cargo run --release --bin packaging -- systems
# Tests run optimised (profile fmu-dev: release without LTO) because the dynamics oracles
# integrate for seconds; the C-ABI tests load the shipped release binary, not a test build.
ROBOFMU_LIB="$PWD/target/release/librobofmu.so" cargo test --profile fmu-dev
# Memory: 1,000 instantiate/initialise/step/serialise/free cycles per FMU, and the fixed-seed
# fuzz run (20,000 calls), under memcheck: no invalid access, no byte definitely lost.
# (Possibly-lost blocks are the catalog's hash tables, held through an interior pointer.)
memcheck="valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite --error-exitcode=1 -q"
cargo build --profile fmu-dev --example abuse_cycles
ROBOFMU_LIB="$PWD/target/release/librobofmu.so" $memcheck target/fmu-dev/examples/abuse_cycles 1000
ROBOFMU_LIB="$PWD/target/release/librobofmu.so" ROBOFMU_FUZZ_CALLS=20000 \
  CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="$memcheck" \
  cargo test --profile fmu-dev --test fuzz_abi random_call_sequences
# Fixed cost in instructions, not seconds: every one of 1,000 open-loop MobileFlex3 steps of
# rosw and rosw4 executes within 1 % of the median step's instructions (valgrind callgrind).
MAX_SPREAD=1.01 bash packaging/callgrind-step-cost.sh 1000
.venv/bin/python -m pytest -q tests/python

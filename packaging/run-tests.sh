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
cargo run --release --bin packaging -- systems
# Tests run optimised (profile fmu-dev: release without LTO) because the dynamics oracles
# integrate for seconds; the C-ABI tests load the shipped release binary, not a test build.
ROBOFMU_LIB="$PWD/target/release/librobofmu.so" cargo test --profile fmu-dev
.venv/bin/python -m pytest -q tests/python

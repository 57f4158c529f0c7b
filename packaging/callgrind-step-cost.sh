#!/usr/bin/env bash
# Machine-independent cost of every fixed-cost communication step: instructions counted by
# valgrind --tool=callgrind for each 1 ms do_step of examples/step_cost.rs (the real-time
# bench's open-loop torque program, which sets every mode ringing and whips the arm), dumped
# after every call of its `one_step`. Prints, per solver, the median, least and most
# instructions per step and most / median: a fixed-cost step executes the same work whatever
# the state, so the spread of the bench's step times beyond it is the machine's.
#
#   bash packaging/callgrind-step-cost.sh [STEPS]     (default 10000; MODEL=MobileFlex3)
#
# With MAX_SPREAD=x (packaging/run-tests.sh: 1.01 over 1,000 steps) it fails when a solver's
# most / median exceeds x: a check that the fixed-cost step keeps no state-dependent path.
set -euo pipefail
cd "$(dirname "$0")/.."
steps="${1:-10000}"
model="${MODEL:-MobileFlex3}"
case "$steps" in '' | *[!0-9]*) echo "STEPS must be a whole number, not '$steps'" >&2; exit 2 ;; esac
[ "$steps" -ge 2 ] || { echo "STEPS must be at least 2 (the first step holds the set-up), not $steps" >&2; exit 2; }
cargo build -q --profile fmu-dev --example step_cost
bin="${CARGO_TARGET_DIR:-target}/fmu-dev/examples/step_cost"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "$model, $steps steps of 1 ms, open-loop torque program; instructions per step (Ir)"
printf '%-14s %12s %12s %12s %12s\n' solver median least most most/median
for row in "rosw h=1e-3:4:1e-3" "rosw4 h=1e-3:5:1e-3" "rosw4 h=5e-4:5:5e-4"; do
  IFS=: read -r label method h <<<"$row"
  rm -f "$tmp"/cg*
  valgrind --tool=callgrind --callgrind-out-file="$tmp/cg" --dump-after='*one_step*' \
    --dump-line=no --dump-instr=no "$bin" "$model" "$method" "$h" "$steps" >/dev/null 2>"$tmp/log" ||
    { cat "$tmp/log" >&2; exit 1; }
  # Dump k holds step k and the loop's few instructions since dump k − 1; the first also holds
  # the set-up and the last file the exit: both are left out.
  seq -f "$tmp/cg.%.0f" 2 "$steps" | xargs awk '/^summary:/ { print $2; nextfile }' | sort -n >"$tmp/ir"
  n="$(wc -l <"$tmp/ir")"
  [ "$n" -eq "$((steps - 1))" ] || { echo "$label: $n dumps, expected $((steps - 1))" >&2; exit 1; }
  awk -v label="$label" -v max="${MAX_SPREAD:-}" '{ v[NR] = $1 } END {
    med = v[int((NR + 1) / 2)]
    printf "%-14s %12d %12d %12d %12.4f\n", label, med, v[1], v[NR], v[NR] / med
    if (max != "" && v[NR] / med > max) {
      printf "%s: the most expensive step executes %.4f x the median step'"'"'s instructions, more than MAX_SPREAD = %s\n", label, v[NR] / med, max > "/dev/stderr"
      exit 1
    }
  }' "$tmp/ir"
done

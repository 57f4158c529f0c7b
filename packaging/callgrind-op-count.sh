#!/usr/bin/env bash
# Machine-independent cost of one evaluation of Korayem & Shafei's equations of motion: instructions
# counted by valgrind --tool=callgrind for the paper's case (n links, m bending modes each,
# mobile base) at the four (n, m) of their Table 1 comparison. Each point runs
# examples/eom_eval.rs with K1 and K2 evaluations and prints (Ir(K2) − Ir(K1)) / (K2 − K1), so
# that building the model cancels; "rem" is the remainder of that division (0: every
# evaluation executes the same instructions).
#
#   bash packaging/callgrind-op-count.sh        (PROFILE=release for the shipped build)
set -euo pipefail
cd "$(dirname "$0")/.."
profile="${PROFILE:-fmu-dev}"
k1="${K1:-100}"
k2="${K2:-600}"
cargo build -q --profile "$profile" --example eom_eval
dir="$profile"
[ "$profile" = dev ] && dir=debug
bin="${CARGO_TARGET_DIR:-target}/$dir/examples/eom_eval"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
ir() {
  valgrind --tool=callgrind --callgrind-out-file="$tmp/out" "$bin" "$@" >/dev/null 2>"$tmp/log" ||
    { cat "$tmp/log" >&2; exit 1; }
  awk '/^summary:/ { print $2 }' "$tmp/out"
}
echo "profile $profile, K = $k1 and $k2"
printf '%-8s %-8s %14s %5s\n' "(n, m)" "what" "Ir/evaluation" "rem"
for nm in "2 1" "2 2" "3 2" "4 3"; do
  set -- $nm
  for what in forward inertia; do
    a="$(ir "$1" "$2" "$k1" "$what")"
    b="$(ir "$1" "$2" "$k2" "$what")"
    d=$((b - a))
    printf '%-8s %-8s %14d %5d\n' "($1, $2)" "$what" $((d / (k2 - k1))) $((d % (k2 - k1)))
  done
done

#!/usr/bin/env bash
# jamb against BehaviorTree.CPP on the same trees, side by side in one run, one core each:
# for each tree, 5 runs of 0.5 s of each engine, alternating, repeated REPS times; prints
# the medians and their ratio per repetition (the machine may be shared: compare ratios).
#
#   benches/btcpp/build.sh BTCPP_SRC            # once: builds target/btcpp/tick_rate
#   cargo build --release
#   benches/btcpp/compare.sh [BENCH_DIR] [REPS]
#
# BENCH_DIR holds NAME.xml and NAME.yaml pairs of the same tree (default ../shared/bench).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
dir=${1:-$root/../shared/bench}
reps=${2:-3}
jamb=${JAMB:-$root/target/release/jamb}
btcpp=${BTCPP_TICK_RATE:-$root/target/btcpp/tick_rate}
for tool in "$jamb" "$btcpp"; do
  [ -x "$tool" ] || { echo "missing $tool (see the usage at the top of $0)" >&2; exit 1; }
done
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
jamb_rate() {
  for _ in 1 2 3 4 5; do
    taskset -c 0 "$jamb" bench tree "$1" --seconds 0.5 | sed -n 's/^ticks_per_second: //p'
  done | median
}
btcpp_rate() { taskset -c 0 "$btcpp" "$1" --seconds 0.5 --runs 5 | sed -n 's/^ticks_per_second: //p'; }
printf '%-12s %4s %14s %14s %7s\n' tree rep jamb BT.CPP ratio
for xml in "$dir"/*.xml; do
  name=$(basename "$xml" .xml)
  yaml="$dir/$name.yaml"
  [ -f "$yaml" ] || continue
  for rep in $(seq 1 "$reps"); do
    b=$(btcpp_rate "$xml")
    j=$(jamb_rate "$yaml")
    printf '%-12s %4s %14s %14s %7.2f\n' "$name" "$rep" "$j" "$b" "$(echo "$j / $b" | bc -l)"
  done
done

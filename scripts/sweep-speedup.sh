#!/usr/bin/env bash
# The sweep's speed-up on 2 worker threads over 1 (issue 8's target: >= 1.8x), on the
# same sweep: `slidemode sweep scenarios/sweep_small.toml --samples N` with
# RAYON_NUM_THREADS=1 and =2, alternating for R rounds, each into a fresh directory.
# Prints each run's wall and user-CPU seconds, then the best wall time of each thread
# count and their ratio.
#
#   scripts/sweep-speedup.sh [N=48] [R=3]
#   taskset -c 0,1 scripts/sweep-speedup.sh     # pinned to two cores
#
# On a shared machine the ratio measures the cores the sweep could get, not the code:
# the user-CPU column shows whether the work itself grew with the thread count.
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-48}
rounds=${2:-3}
cargo build --release --features cli --quiet
bin=target/release/slidemode
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
declare -A best
for r in $(seq 1 "$rounds"); do
    for t in 1 2; do
        out="$tmp/t$t-r$r"
        times=$( { RAYON_NUM_THREADS=$t /usr/bin/time -f '%e %U' "$bin" sweep \
            scenarios/sweep_small.toml --samples "$n" --out "$out" 2>&1 >/dev/null; } | tail -1)
        read -r wall user <<<"$times"
        echo "threads $t round $r: wall $wall s, user CPU $user s"
        if [[ -z "${best[$t]:-}" ]] || awk "BEGIN{exit !($wall < ${best[$t]})}"; then
            best[$t]=$wall
        fi
    done
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v a="${best[1]}" -v b="${best[2]}" \
    'BEGIN { printf "best wall: 1 thread %.2f s, 2 threads %.2f s, speed-up %.2fx\n", a, b, a / b }'

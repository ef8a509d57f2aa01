#!/usr/bin/env bash
# Our rigid-body algorithms against Pinocchio's, timed side by side on this machine (the
# table in docs/dynamics.md, issue 9):
#
#   scripts/pinocchio-bench/run.sh [ROUNDS]      # default 5 rounds
#
# Installs Pinocchio 4.1 (PyPI's `pin`, with `cmeel-eigen` for Eigen's headers) into a
# venv under target/, compiles bench.cpp against its headers with -O3 -march=native (the
# templates are instantiated here, not taken from the wheel's library; ~6 min once),
# writes each arm's model with Pinocchio's own URDF parser, then runs ROUNDS rounds, each
# Pinocchio's harness then ours (`cargo bench --bench versus_pinocchio`, the same method:
# thread CPU time per call in the fastest of 101 batches of 2000 calls), both pinned to
# core 1. The raw figures of round K go to target/pinocchio-bench/round-K.tsv; at the end,
# per arm and algorithm, the fastest over the rounds of Pinocchio's time and of ours
# (fixed and run-time path) and their ratios ours / Pinocchio's. The fastest, not the
# median: on a shared machine other tenants and interrupts only ever add time (medians
# moved by up to 2x between rounds here, the fastest batches by a few per cent).
set -euo pipefail
rounds=${1:-5}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=$root/target/pinocchio-bench
venv=$out/venv
ref=$root/../shared/reference/pinocchio/urdf
mkdir -p "$out"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet 'pin==4.1.0' 'cmeel-eigen==3.4.1'
fi
prefix=$(find "$venv" -maxdepth 5 -type d -name cmeel.prefix | head -1)
exe=$out/pinocchio
if [ ! -x "$exe" ] || [ "$here/bench.cpp" -nt "$exe" ]; then
  # The definitions Pinocchio's CMake package exports to its users.
  g++ -std=c++17 -O3 -march=native -DNDEBUG -DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS \
    -DBOOST_MPL_LIMIT_LIST_SIZE=30 -DBOOST_MPL_LIMIT_VECTOR_SIZE=30 \
    -DBOOST_FUSION_INVOKE_MAX_ARITY=12 -w \
    -I"$prefix/include" -I"$prefix/include/eigen3" "$here/bench.cpp" -o "$exe" \
    -L"$prefix/lib" -Wl,-rpath,"$prefix/lib" -lpinocchio_default -lboost_serialization
fi
# The 2-DOF arm: the article's (crate's `two_link_description`) against Pinocchio's
# twolink_rigid.urdf — the same topology (two revolute joints), which is all the time
# depends on.
args=()
for arm in two_link:twolink_rigid ur5:ur5 panda:panda_arm7; do
  bin=$out/${arm%%:*}.bin
  "$venv/bin/python" -c 'import sys, pinocchio as pin; pin.buildModelFromUrdf(sys.argv[1]).saveToBinary(sys.argv[2])' \
    "$ref/${arm#*:}.urdf" "$bin"
  args+=("${arm%%:*}" "$bin")
done
(cd "$root" && cargo bench --bench versus_pinocchio --no-run --quiet)
ours=$(cd "$root" && cargo bench --bench versus_pinocchio --no-run --message-format=json 2>/dev/null |
  python3 -c 'import sys, json
for l in sys.stdin:
    m = json.loads(l)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "versus_pinocchio" and m.get("executable"):
        print(m["executable"])')
for k in $(seq 1 "$rounds"); do
  { taskset -c 1 "$exe" "${args[@]}" | sed 's/^/pinocchio\t/'
    (cd "$root" && taskset -c 1 "$ours" --bench) | sed 's/^/ours\t/'; } > "$out/round-$k.tsv"
  echo "round $k of $rounds done ($(cat /proc/loadavg))" >&2
done
python3 - "$out" "$rounds" <<'PY'
import sys
out, rounds = sys.argv[1], int(sys.argv[2])
runs = []
for k in range(1, rounds + 1):
    d = {}
    for line in open(f"{out}/round-{k}.tsv"):
        who, arm, alg, ns = line.split()
        d[(who, arm, alg)] = float(ns)
    runs.append(d)
print("| arm | algorithm | Pinocchio | ours, fixed | ours, run-time | ratio fixed | ratio run-time |")
print("|---|---|---|---|---|---|---|")
for arm in ["two_link", "ur5", "panda"]:
    for alg in ["rnea", "crba", "aba", "coriolis", "nle", "gravity", "minv", "fk", "jacobian", "rnea_derivatives", "aba_derivatives"]:
        p = [r[("pinocchio", arm, alg)] for r in runs]
        f = [r[("ours", arm, alg)] for r in runs]
        t = [r[("ours", "rt_" + arm, alg)] for r in runs]
        p, f, t = min(p), min(f), min(t)
        print(f"| {arm} | {alg} | {p:.0f} ns | {f:.0f} ns | {t:.0f} ns | {f / p:.2f} | {t / p:.2f} |")
PY

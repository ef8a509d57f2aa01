#!/usr/bin/env bash
# The crate under cargo-mutants, module group by module group, in shards sized for a
# 2-core machine. Not part of .ci/run: the whole crate takes many hours (docs/testing.md).
#
#   scripts/mutants.sh list                  # the groups, their files and mutant counts
#   scripts/mutants.sh run GROUP [K N]       # one group (or its shard K of N: a job-array task)
#   scripts/mutants.sh recheck GROUP [scoped]  # re-test that group's survivors against the
#                                            # whole `cargo test --all-features` (or, with
#                                            # `scoped`, the group's tests again: after
#                                            # adding tests there, in seconds per mutant)
#   scripts/mutants.sh summary               # caught / viable per group and per module
#   scripts/mutants.sh all                   # every group, then every recheck, then the summary
#
# Why groups: cargo-mutants rebuilds every test target of the package for each mutant
# unless the targets are named with --cargo-arg (arguments after `--` reach only the test
# phase, not the build), and the crate has 54 test binaries and 10 examples. Each group
# builds and runs only the tests that exercise it (a mutant caught there is caught by the
# full suite too), so a mutant costs seconds, not a minute; `recheck` then gives each
# survivor the whole suite, so the score is that of `cargo test --all-features`.
#
# Output: mutants.out/GROUP[-K-of-N]/mutants.out/{outcomes.json,caught.txt,missed.txt,…}.
# MUTANTS_ARGS adds options (e.g. "--in-place" to reuse ./target instead of a copy).
set -euo pipefail
cd "$(dirname "$0")/.."

# group | files (-f globs) | test targets
groups() {
    cat <<'EOF'
laws|src/laws/*.rs src/adaptation/*.rs|lib laws laws_families laws_families_closed_loop verify_laws verify_laws_families verify_saturation verify_closed_loop boundaries any_states forwarding validation verify_paper alloc_laws bad_inputs component_state observer
surfaces|src/surfaces/*.rs|lib surfaces verify_surfaces surfaces_closed_loop surfaces_alloc any_states forwarding validation component_state integrator_suite bad_inputs verify_paper
observers|src/observers/*.rs|lib observers observers_closed_loop verify_observers observers_alloc observer verify_observer any_states forwarding validation bad_inputs verify_paper
verify|src/verify/*.rs|lib verify_laws verify_laws_families verify_surfaces verify_observers verify_observer verify_closed_loop verify_paper verify_plant verify_saturation verify_alloc
dynamics|src/dynamics/*.rs|lib dynamics_alloc dynamics_dh dynamics_errors dynamics_reference dynamics_runtime dynamics_spatial dynamics_tree dynamics_two_link urdf_errors urdf_limits urdf_reference fuzz_regressions link_uncertainty
core|src/sim/*.rs src/controller/*.rs src/state.rs src/model.rs src/error.rs src/reference.rs src/context.rs src/scalar.rs|lib integrators integrator_suite alloc_sim component_state bad_inputs validation boundaries verify_paper observer laws paper_example nonideal
plants|src/plants/*.rs src/sensors/*.rs|lib nonideal alloc_nonideal verify_plant verify_saturation link_uncertainty dynamics_two_link verify_paper observer
scenario|src/metrics/*.rs src/scenario/*.rs|lib scenario paper_example boundaries verify_paper
cli|src/bin/slidemode/*.rs src/bin/slidemode/../../../examples/paper/*.rs|paper_example cli_run cli_sweep cli_errors cli_models cli_outputs merge_boxes dynamics_tool fuzz_regressions
EOF
}

field() { groups | awk -F'|' -v g="$1" -v k="$2" '$1 == g { print $k }'; }

# -f arguments for a group.
file_args() {
    local f
    for f in $(field "$1" 2); do printf -- '-f\n%s\n' "$f"; done
}

# --cargo-arg arguments naming the group's test targets (the cli group needs its feature).
target_args() {
    local t
    [ "$1" = cli ] && printf -- '--cargo-arg=--features=cli\n'
    for t in $(field "$1" 3); do
        if [ "$t" = lib ]; then printf -- '--cargo-arg=--lib\n'; else printf -- '--cargo-arg=--test=%s\n' "$t"; fi
    done
}

need_group() {
    [ -n "$(field "$1" 1)" ] || { echo "unknown group '$1'; groups: $(groups | cut -d'|' -f1 | tr '\n' ' ')" >&2; exit 2; }
}

command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked

run_group() {
    local g=$1 out="mutants.out/$1" shard=()
    need_group "$g"
    if [ $# -ge 3 ]; then
        out="mutants.out/$1-$2-of-$3"
        shard=(--shard "$2/$3")
    fi
    mkdir -p "$out"
    local files targets
    mapfile -t files < <(file_args "$g")
    mapfile -t targets < <(target_args "$g")
    # shellcheck disable=SC2086
    cargo mutants "${shard[@]}" "${files[@]}" "${targets[@]}" --output "$out" ${MUTANTS_ARGS:-} || true
}

# The survivors (missed, timed out) of every output of the group, and only those,
# re-tested in OUT-recheck (the scoped run's record stays). MUTANTS_SKIP_TIMEOUTS=1 leaves
# the timed-out ones out (each costs a minute or more and times out again unless the code
# changed). A survivor whose line has moved since is not found: run the group again.
recheck_group() {
    local g=$1 out
    need_group "$g"
    local files tests=(--all-features) names
    mapfile -t files < <(file_args "$g")
    [ "${2:-}" = scoped ] && mapfile -t tests < <(target_args "$g")
    for out in mutants.out/"$g" mutants.out/"$g"-*-of-*; do
        [[ $out == *-recheck* ]] && continue
        [ -f "$out/mutants.out/outcomes.json" ] || continue
        local lists=("$out/mutants.out/missed.txt")
        [ -z "${MUTANTS_SKIP_TIMEOUTS:-}" ] && lists+=("$out/mutants.out/timeout.txt")
        mapfile -t names < <(cat "${lists[@]}" 2>/dev/null | python3 -c 'import re, sys
for line in sys.stdin:
    if line.strip():
        print("--re=^" + re.escape(line.rstrip("\n")) + "$")')
        [ ${#names[@]} -gt 0 ] || continue
        rm -rf "$out-recheck"
        # shellcheck disable=SC2086
        cargo mutants "${files[@]}" "${tests[@]}" "${names[@]}" --output "$out-recheck" ${MUTANTS_ARGS:-} || true
    done
}

summary() {
    python3 - "$(groups)" <<'PY'
import fnmatch, glob, json, os, subprocess, sys
table = [line.split("|") for line in sys.argv[1].splitlines()]
groups = [g for g, _, _ in table]
# Only mutants the code still has count: one changed since its run (or excluded as
# equivalent in .cargo/mutants.toml since) is left out; run it again to count it.
current = set(subprocess.run(["cargo", "mutants", "--list"], capture_output=True, text=True,
                             check=True).stdout.splitlines())
final = {}
for g in groups:
    outs = [d for d in glob.glob(f"mutants.out/{g}") + glob.glob(f"mutants.out/{g}-*-of-*")
            if "-recheck" not in d]
    # A recheck's verdict (the latest's, for several) replaces the scoped run's.
    rechecks = sorted((r for d in outs for r in glob.glob(f"{d}-recheck*")), key=os.path.getmtime)
    for d in outs + rechecks:
        f = f"{d}/mutants.out/outcomes.json"
        if not os.path.isfile(f):
            continue
        for o in json.load(open(f)).get("outcomes", []):
            s = o.get("scenario")
            if isinstance(s, dict) and "Mutant" in s and s["Mutant"]["name"] in current:
                m = s["Mutant"]
                final[m["name"]] = (g, m["file"], o.get("summary", "?"))
# Mutants of each group's files that no run has reached yet.
listed = {}
for name in current:
    path = name.split(":", 1)[0]
    g = next((g for g, files, _ in table if any(fnmatch.fnmatch(path, f) for f in files.split())), "?")
    listed.setdefault(g, set()).add(name)
not_run = {g: len(names - final.keys()) for g, names in listed.items()}
def module(path):
    parts = path.split("/")
    return "/".join(parts[:2]) if len(parts) > 2 else path
rows = {}
for g, path, s in final.values():
    for k in (("group", g), ("module", module(path)), ("crate", "all")):
        c = rows.setdefault(k, {})
        c[s] = c.get(s, 0) + 1
def line(name, c):
    caught, missed, timeout, unviable = (c.get(k, 0) for k in ("CaughtMutant", "MissedMutant", "Timeout", "Unviable"))
    viable = caught + missed + timeout
    pct = f"{100 * caught / viable:5.1f} %" if viable else "    —"
    return f"{name:28} caught {caught:5} / viable {viable:5} = {pct}  (missed {missed}, timeout {timeout}, unviable {unviable})"
for kind in ("group", "module", "crate"):
    print(f"by {kind}:")
    for (k, name), c in sorted(rows.items()):
        if k == kind:
            print("  " + line(name, c))
print("not run yet:", ", ".join(f"{g} {n}" for g, n in sorted(not_run.items()) if n) or "none",
      f"(of {len(current)} mutants)")
print("timeouts count as not caught")
PY
}

case "${1:-}" in
list)
    for g in $(groups | cut -d'|' -f1); do
        mapfile -t files < <(file_args "$g")
        n=$(cargo mutants --list "${files[@]}" 2>/dev/null | wc -l)
        printf '%-10s %5d mutants  files: %s\n           tests: %s\n' "$g" "$n" "$(field "$g" 2)" "$(field "$g" 3)"
    done
    ;;
run) shift; run_group "$@" ;;
recheck) shift; recheck_group "$@" ;;
summary) summary ;;
all)
    for g in $(groups | cut -d'|' -f1); do run_group "$g"; done
    for g in $(groups | cut -d'|' -f1); do recheck_group "$g"; done
    summary
    ;;
*)
    sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac

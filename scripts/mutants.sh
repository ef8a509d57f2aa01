#!/usr/bin/env bash
# The crate under cargo-mutants, module group by module group, in shards sized for a
# 2-core machine. Not part of .ci/run: the whole crate takes many hours (docs/testing.md).
#
#   scripts/mutants.sh list                  # the groups, their files and mutant counts
#   scripts/mutants.sh run GROUP [K N]       # one group (or its shard K of N: a job-array task);
#                                            # MUTANTS_PENDING=1: only its mutants that have no
#                                            # verdict yet (here or in the committed records);
#                                            # MUTANTS_FILES="a.rs b.rs": only those files;
#                                            # MUTANTS_TARGETS="t1 t2": a first pass against
#                                            # only those of its tests (then `recheck GROUP
#                                            # scoped` gives the survivors all of them)
#   scripts/mutants.sh recheck GROUP [scoped]  # re-test that group's survivors against the
#                                            # whole `cargo test --all-features` (or, with
#                                            # `scoped`, the group's tests again: after
#                                            # adding tests there, in seconds per mutant;
#                                            # with MUTANTS_TARGETS, only those of them: a
#                                            # middle pass whose survivors a plain `scoped`
#                                            # recheck then settles)
#   scripts/mutants.sh summary               # caught / viable per group and per module
#   scripts/mutants.sh record                # this machine's finished outputs, as committed
#                                            # records in docs/mutants/ (a few KB each)
#   scripts/mutants.sh all                   # every group, then every recheck, then the summary
#
# Why groups: cargo-mutants rebuilds every test target of the package for each mutant
# unless the targets are named with --cargo-arg (arguments after `--` reach only the test
# phase, not the build), and the crate has 54 test binaries and 10 examples. Each group
# builds and runs only the tests that exercise it (a mutant caught there is caught by the
# full suite too), so a mutant costs seconds, not a minute; `recheck` then gives each
# survivor the whole suite, so the score is that of `cargo test --all-features`.
#
# Output: mutants.out/GROUP[-K-of-N]/mutants.out/{outcomes.json,caught.txt,missed.txt,…},
# and mutants.out/…/commit (the commit it ran on). `record` copies the verdicts to
# docs/mutants/OUTPUT@COMMIT.tsv; summary and recheck read both, and a verdict counts while
# its mutant's file is unchanged since that commit (scripts/mutants_records.py), so shards
# run on different machines and days add up.
# MUTANTS_ARGS adds options (e.g. "--in-place" to reuse ./target instead of a copy).
set -euo pipefail
cd "$(dirname "$0")/.."

# A proptest test that fails under one mutant saves its case in tests/*.proptest-regressions,
# and every later mutant's run would replay it: verdicts from tests the suite does not have.
export PROPTEST_DISABLE_FAILURE_PERSISTENCE=1

# group | files (-f globs) | test targets (`lib`: the library's unit tests; `bin`: those of the
# `slidemode` command, e.g. `read_input` in dynamics_cmd.rs)
groups() {
    cat <<'EOF'
laws|src/laws/*.rs src/adaptation/*.rs|lib laws laws_families laws_families_closed_loop verify_laws verify_laws_families verify_saturation verify_closed_loop boundaries any_states forwarding validation verify_paper alloc_laws bad_inputs component_state observer
surfaces|src/surfaces/*.rs|lib surfaces verify_surfaces surfaces_closed_loop surfaces_alloc any_states forwarding validation component_state integrator_suite bad_inputs verify_paper
observers|src/observers/*.rs|lib observers observers_closed_loop verify_observers observers_alloc observer verify_observer any_states forwarding validation bad_inputs verify_paper
verify|src/verify/adaptive.rs src/verify/closed_loop.rs src/verify/counterexample.rs src/verify/gain_bound.rs src/verify/guarantee.rs src/verify/guarantees.rs src/verify/guarantees_laws.rs src/verify/harness.rs src/verify/mod.rs src/verify/model.rs src/verify/observer.rs src/verify/quadrature.rs src/verify/reaching.rs src/verify/runner.rs src/verify/saturated_gain.rs src/verify/strategies.rs src/verify/super_twisting.rs src/verify/surface.rs|lib verify_laws verify_laws_families laws_families verify_surfaces verify_observer verify_closed_loop verify_paper verify_plant verify_saturation verify_super_twisting verify_alloc verify_configs
verify-observers|src/verify/observer_convergence.rs src/verify/chen.rs|lib verify_observers verify_observer verify_configs
dynamics|src/dynamics/*.rs|lib dynamics_alloc dynamics_dh dynamics_errors dynamics_reference dynamics_runtime dynamics_spatial dynamics_tree dynamics_two_link urdf_errors urdf_limits urdf_reference fuzz_regressions link_uncertainty
core|src/sim/*.rs src/controller/*.rs src/state.rs src/model.rs src/error.rs src/reference.rs src/context.rs src/scalar.rs|lib integrators integrator_suite alloc_sim component_state bad_inputs validation boundaries verify_paper observer laws paper_example nonideal
plants|src/plants/*.rs src/sensors/*.rs|lib nonideal alloc_nonideal verify_plant verify_saturation link_uncertainty dynamics_two_link verify_paper observer
scenario|src/metrics/*.rs src/scenario/*.rs|lib scenario paper_example boundaries verify_paper
cli-dynamics|src/bin/slidemode/dynamics_cmd.rs src/bin/slidemode/states.rs|bin dynamics_tool cli_outputs fuzz_regressions
cli-merge|src/bin/slidemode/merge.rs src/bin/slidemode/plot.rs|merge_boxes cli_sweep cli_outputs
paper|src/bin/slidemode/../../../examples/paper/*.rs|paper_example cli_run cli_outputs
cli|src/bin/slidemode/main.rs src/bin/slidemode/rng.rs src/bin/slidemode/run_cmd.rs src/bin/slidemode/scenario.rs src/bin/slidemode/source.rs src/bin/slidemode/sweep.rs|cli_run cli_sweep cli_sweep_plan cli_errors cli_source cli_models cli_outputs cli_rng fuzz_regressions
EOF
}

field() { groups | awk -F'|' -v g="$1" -v k="$2" '$1 == g { print $k }'; }

# -f arguments for a group (MUTANTS_FILES: only these of its files, e.g. to give a second
# machine the end of a long group while the first works from its start).
file_args() {
    local f
    for f in ${MUTANTS_FILES:-$(field "$1" 2)}; do printf -- '-f\n%s\n' "$f"; done
}

# --cargo-arg arguments naming the group's test targets (the command-line groups need their
# feature, and build with Cargo.toml's `mutants-cli` profile).
target_args() {
    local t
    case "$1" in cli | cli-* | paper) printf -- '--profile=mutants-cli\n--cargo-arg=--features=cli\n' ;; esac
    for t in ${2:-$(field "$1" 3)}; do
        case "$t" in
        lib) printf -- '--cargo-arg=--lib\n' ;;
        bin) printf -- '--cargo-arg=--bin=slidemode\n' ;; # the command's unit tests
        *) printf -- '--cargo-arg=--test=%s\n' "$t" ;;
        esac
    done
}

need_group() {
    [ -n "$(field "$1" 1)" ] || { echo "unknown group '$1'; groups: $(groups | cut -d'|' -f1 | tr '\n' ' ')" >&2; exit 2; }
}

command -v cargo-mutants >/dev/null || cargo install cargo-mutants --locked

run_group() {
    local g=$1 out="mutants.out/$1" shard=()
    need_group "$g"
    if [ -n "${MUTANTS_FILES:-}" ]; then
        local first=${MUTANTS_FILES%% *}
        first=${first##*/}
        out="$out-${first%.rs}"
    fi
    [ -z "${MUTANTS_TARGETS:-}" ] || out="$out-quick"
    if [ $# -ge 3 ]; then
        out="$out-$2-of-$3"
        shard=(--shard "$2/$3")
    fi
    local files targets pending=()
    mapfile -t files < <(file_args "$g")
    mapfile -t targets < <(target_args "$g" "${MUTANTS_TARGETS:-}")
    if [ -n "${MUTANTS_PENDING:-}" ]; then
        mapfile -t pending < <(records pending "$g" | as_re_args)
        [ ${#pending[@]} -gt 0 ] || { echo "$g: every mutant has a verdict"; return 0; }
    fi
    fresh_output "$out"
    # shellcheck disable=SC2086
    cargo mutants "${shard[@]}" "${files[@]}" "${targets[@]}" "${pending[@]}" --output "$out" ${MUTANTS_ARGS:-} || true
}

# The group's survivors (missed, timed out: the latest verdict of each mutant, from this
# machine's outputs or the committed records) re-tested in mutants.out/GROUP-recheck.
# MUTANTS_SKIP_TIMEOUTS=1 leaves the timed-out ones out (each costs a minute or more and
# times out again unless the code changed).
recheck_group() {
    local g=$1 out="mutants.out/$1-recheck"
    need_group "$g"
    local files tests=(--all-features) names
    mapfile -t files < <(file_args "$g")
    [ "${2:-}" = scoped ] && mapfile -t tests < <(target_args "$g" "${MUTANTS_TARGETS:-}")
    # A middle pass is recorded apart from the full recheck that may follow on this commit.
    [ -z "${MUTANTS_TARGETS:-}" ] || out="$out-quick"
    mapfile -t names < <(records survivors "$g" | as_re_args)
    [ ${#names[@]} -gt 0 ] || { echo "$g: no survivors to recheck"; return 0; }
    fresh_output "$out"
    # shellcheck disable=SC2086
    cargo mutants "${files[@]}" "${tests[@]}" "${names[@]}" --output "$out" ${MUTANTS_ARGS:-} || true
}

# An empty output directory OUT stamped with the commit. An earlier output there is first
# recorded (docs/mutants/), so that its verdicts are neither lost nor read as this run's.
fresh_output() {
    if [ -f "$1/mutants.out/outcomes.json" ]; then records record; fi
    rm -rf "$1"
    mkdir -p "$1"
    stamp_commit "$1"
}

# The commit an output ran on, and whether the tree had uncommitted changes (`record` keeps
# only clean runs: a verdict must name the code it measured).
stamp_commit() {
    local state=clean
    [ -z "$(git status --porcelain -- src tests examples Cargo.toml .cargo)" ] || state=dirty
    echo "$(git rev-parse HEAD) $state" > "$1/commit"
}

records() { python3 scripts/mutants_records.py "$(groups)" "$@"; }

# Mutant names (one per line) as --re arguments matching exactly those mutants.
as_re_args() {
    python3 -c 'import re, sys
for line in sys.stdin:
    print("--re=^" + re.escape(line.rstrip("\n")) + "$")'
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
summary) records summary ;;
record) records record ;;
all)
    for g in $(groups | cut -d'|' -f1); do run_group "$g"; done
    for g in $(groups | cut -d'|' -f1); do recheck_group "$g"; done
    records summary
    ;;
*)
    sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac

#!/usr/bin/env python3
"""Mutation verdicts of scripts/mutants.sh: this machine's outputs and the committed records.

    mutants_records.py GROUPS summary            caught / viable per group, module, crate
    mutants_records.py GROUPS survivors GROUP    names of the group's missed (and timed-out,
                                                 unless MUTANTS_SKIP_TIMEOUTS is set) mutants
    mutants_records.py GROUPS pending GROUP      names of the group's mutants with no verdict yet
    mutants_records.py GROUPS record             this machine's finished outputs → docs/mutants/

GROUPS is scripts/mutants.sh's group table (name|file globs|test targets per line).

A verdict comes from a cargo-mutants output under mutants.out/ (whose `commit` file names
the commit it ran on) or from a record under docs/mutants/ (the same verdicts, a few KB,
committed so that shards run on different machines and days add up). A verdict counts only
while it still describes the code: the mutant is still generated (same file, line, column
and replacement) and its file is unchanged since the commit the verdict was measured on
(apart from a trailing unit-test module: tests, there or under tests/, change no mutant;
a verdict "missed" may be out of date after new tests, which `recheck` settles).
Of several verdicts for one mutant the latest finished wins (a recheck after new tests
replaces the first pass).
"""
import fnmatch
import glob
import json
import os
import subprocess
import sys

RECORDS = "docs/mutants"
VERDICTS = {"CaughtMutant": "caught", "MissedMutant": "missed", "Timeout": "timeout",
            "Unviable": "unviable"}


def git(*args):
    return subprocess.run(["git", *args], capture_output=True, text=True, check=True).stdout


def group_table():
    return [line.split("|") for line in sys.argv[1].splitlines() if line.strip()]


def group_of(table, path):
    return next((g for g, files, _ in table
                 if any(fnmatch.fnmatch(path, f) for f in files.split())), "?")


def local_outputs():
    """(name, commit, finished, {mutant: verdict}) of each finished output under mutants.out/."""
    for d in sorted(glob.glob("mutants.out/*")):
        f = f"{d}/mutants.out/outcomes.json"
        if not os.path.isfile(f):
            continue
        commit_file = f"{d}/commit"
        commit = open(commit_file).read().split()[0] if os.path.isfile(commit_file) else None
        verdicts = {}
        for o in json.load(open(f)).get("outcomes", []):
            s = o.get("scenario")
            if isinstance(s, dict) and "Mutant" in s and o.get("summary") in VERDICTS:
                verdicts[s["Mutant"]["name"]] = VERDICTS[o["summary"]]
        yield os.path.basename(d), commit, os.path.getmtime(f), verdicts


def committed_records():
    for f in sorted(glob.glob(f"{RECORDS}/*.tsv")):
        header, verdicts = {}, {}
        for line in open(f):
            line = line.rstrip("\n")
            if line.startswith("# ") and ": " in line:
                k, v = line[2:].split(": ", 1)
                header[k] = v
            elif line and not line.startswith("#"):
                verdict, name = line.split("\t", 1)
                verdicts[name] = verdict
        yield os.path.basename(f)[:-4], header["commit"], float(header["finished"]), verdicts


def program(source):
    """A file's text without its trailing unit-test module (`#[cfg(test)]` then `mod`) and
    its comment lines (`//`, `///`, `//!` after indentation): a test added there or a
    comment reworded changes no mutant, as a test added under tests/ changes none. (A
    comment that adds or removes lines moves the mutants below it, whose names then no
    longer match: those are run again.)"""
    lines = source.splitlines()
    for i, line in enumerate(lines[:-1]):
        if line == "#[cfg(test)]" and lines[i + 1].startswith("mod "):
            lines = lines[:i]
            break
    return "\n".join(l for l in lines if not l.lstrip().startswith("//")).rstrip()


def final_verdicts():
    """{mutant: (verdict, source)} over every source still valid, and the stale count."""
    current = set(subprocess.run(["cargo", "mutants", "--list"], capture_output=True, text=True,
                                 check=True).stdout.splitlines())
    unchanged = {}

    def still_valid(name, commit):
        if name not in current:
            return False
        if commit is None:  # an output from before commit files: trusted by name, as before
            return True
        # The paper example's files are named through the binary's `#[path]`
        # (src/bin/slidemode/../../../examples/paper/…), which `git show` does not resolve.
        path = os.path.normpath(name.split(":", 1)[0])
        if (commit, path) not in unchanged:
            then = subprocess.run(["git", "show", f"{commit}:{path}"], capture_output=True,
                                  text=True)
            now = open(path).read() if os.path.isfile(path) else None
            unchanged[(commit, path)] = (then.returncode == 0 and now is not None
                                         and program(then.stdout) == program(now))
        return unchanged[(commit, path)]

    sources = sorted(list(committed_records()) + list(local_outputs()), key=lambda s: s[2])
    final, stale = {}, set()
    for source, commit, _, verdicts in sources:
        for name, verdict in verdicts.items():
            if still_valid(name, commit):
                final[name] = (verdict, source)
                stale.discard(name)
            elif name in current and name not in final:
                stale.add(name)
    return current, final, stale


def summary():
    table = group_table()
    current, final, stale = final_verdicts()

    def module(path):
        # src/bin/slidemode/… and examples/paper/… (named through the binary's #[path]).
        parts = os.path.normpath(path).split("/")
        depth = 3 if parts[:2] == ["src", "bin"] else 2
        return "/".join(parts[:depth]) if len(parts) > depth else "/".join(parts)

    rows = {}
    for name, (verdict, _) in final.items():
        path = name.split(":", 1)[0]
        for key in (("group", group_of(table, path)), ("module", module(path)), ("crate", "all")):
            c = rows.setdefault(key, {})
            c[verdict] = c.get(verdict, 0) + 1
    for kind in ("group", "module", "crate"):
        print(f"by {kind}:")
        for (k, name), c in sorted(rows.items()):
            if k != kind:
                continue
            caught, missed, timeout, unviable = (c.get(v, 0) for v in VERDICTS.values())
            viable = caught + missed + timeout
            pct = f"{100 * caught / viable:5.1f} %" if viable else "    —"
            print(f"  {name:28} caught {caught:5} / viable {viable:5} = {pct}"
                  f"  (missed {missed}, timeout {timeout}, unviable {unviable})")
    not_run = {}
    for name in current - final.keys():
        g = group_of(table, name.split(":", 1)[0])
        not_run[g] = not_run.get(g, 0) + 1
    print("not run yet:", ", ".join(f"{g} {n}" for g, n in sorted(not_run.items())) or "none",
          f"(of {len(current)} mutants; {len(stale)} of them have a verdict from before their"
          " file changed)")
    print("timeouts count as not caught")


def survivors(group):
    table = group_table()
    _, final, _ = final_verdicts()
    kept = {"missed"} if os.environ.get("MUTANTS_SKIP_TIMEOUTS") else {"missed", "timeout"}
    for name, (verdict, _) in sorted(final.items()):
        if verdict in kept and group_of(table, name.split(":", 1)[0]) == group:
            print(name)


def pending(group):
    table = group_table()
    current, final, _ = final_verdicts()
    for name in sorted(current - final.keys()):
        if group_of(table, name.split(":", 1)[0]) == group:
            print(name)


def record():
    """Each finished output that names its commit, as docs/mutants/OUTPUT@COMMIT.tsv."""
    os.makedirs(RECORDS, exist_ok=True)
    version = subprocess.run(["cargo", "mutants", "--version"], capture_output=True,
                             text=True).stdout.strip()
    for name, commit, finished, verdicts in local_outputs():
        if commit is None:
            print(f"mutants.out/{name}: no commit file, not recorded", file=sys.stderr)
            continue
        if open(f"mutants.out/{name}/commit").read().split()[1:] != ["clean"]:
            print(f"mutants.out/{name}: ran on a tree with uncommitted changes, not recorded",
                  file=sys.stderr)
            continue
        path = f"{RECORDS}/{name}@{commit[:7]}.tsv"
        counts = {v: sum(1 for x in verdicts.values() if x == v) for v in VERDICTS.values()}
        lines = [f"# {version}, scripts/mutants.sh output {name}",
                 f"# commit: {commit}",
                 f"# finished: {finished:.0f}",
                 "# " + ", ".join(f"{v} {n}" for v, n in counts.items())]
        lines += [f"{v}\t{m}" for m, v in sorted(verdicts.items())]
        tmp = path + ".tmp"
        with open(tmp, "w") as out:
            out.write("\n".join(lines) + "\n")
        os.replace(tmp, path)
        print(f"{path}: {len(verdicts)} verdicts")


if __name__ == "__main__":
    command = sys.argv[2] if len(sys.argv) > 2 else ""
    if command == "summary":
        summary()
    elif command == "survivors" and len(sys.argv) == 4:
        survivors(sys.argv[3])
    elif command == "pending" and len(sys.argv) == 4:
        pending(sys.argv[3])
    elif command == "record":
        record()
    else:
        print(__doc__, file=sys.stderr)
        sys.exit(2)

#!/usr/bin/env python3
"""Mutation check of the effects: does a fast test fail when an effect's contribution is removed or negated?

In a scratch copy of the source tree (never the checkout itself) each mutant of tests/mutation/mutants.tsv is
applied on its own, the engine and the test programs are rebuilt, and the fast tests run one at a time,
fastest first, until one fails: that test killed the mutant. A mutant no test kills within the fast tests is
reported as SURVIVED, and the script exits 1.

Fast tests: every ctest test without the `hard` label that passes on the unmutated tree in under
--timeout seconds (measured once, in the baseline run, and kept in the scratch directory until the sources
change). Each test of a mutant gets the same bound, so a mutant that hangs a test is killed by the timeout.

Usage: tests/mutation/run_mutants.py [--only ID,ID] [--quick] [--tests REGEX] [--scratch DIR] [--timeout S]
       [--jobs N] [--table FILE] [--markdown]
--tests restricts the fast tests (e.g. to one file's cases, to see whether they alone kill each mutant).
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
# A few mutants that together touch the fused pair pass, a wall force, an integrator term and a transport cap:
# the --quick subset.
QUICK = ["morris_viscosity.off", "wall_wall_repulsion.off", "xsph.sign", "flux_cap.off"]


def log(msg):
    print(msg, flush=True)


def read_table(path):
    mutants = {}
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line or line.startswith("#") or line.startswith("id\t"):
            continue
        cols = line.split("\t")
        if len(cols) != 4:
            sys.exit(f"{path}:{n}: expected 4 tab-separated columns (id, file, original, replacement)")
        mutants.setdefault(cols[0], []).append((cols[1], cols[2], cols[3]))
    return mutants


def source_files():
    out = subprocess.run(["git", "-C", str(REPO), "ls-files", "-co", "--exclude-standard"], check=True,
                         capture_output=True, text=True).stdout.split("\n")
    return [f for f in out if f and (REPO / f).is_file() and not f.startswith("build")]


def sync_tree(src_dir):
    """Copies the checkout (tracked and untracked files) to src_dir and removes the files the checkout no longer
    has (a moved source would otherwise stay in the copy); unchanged files keep their time stamps so the scratch
    build stays incremental. Returns a digest of the sources."""
    digest = hashlib.sha256()
    files = source_files()
    for f in sorted(files):
        data = (REPO / f).read_bytes()
        digest.update(f.encode() + b"\0" + hashlib.sha256(data).digest())
        dst = src_dir / f
        if not dst.exists() or dst.read_bytes() != data:
            dst.parent.mkdir(parents=True, exist_ok=True)
            dst.write_bytes(data)
    keep = set(files)
    for old in src_dir.rglob("*"):
        if old.is_file() and old.relative_to(src_dir).as_posix() not in keep:
            old.unlink()
    return digest.hexdigest()


def write_touched(path, text):
    path.write_text(text)
    now = time.time()
    os.utime(path, (now, now))  # a restored file's time stamp must be newer than the mutant's objects


def configure(src_dir, build_dir):
    if (build_dir / "CMakeCache.txt").exists():
        return
    cmd = ["cmake", "-S", str(src_dir), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release", "-DCELLSIM_WITH_GL=OFF"]
    if shutil.which("ninja"):
        cmd += ["-G", "Ninja"]
    if shutil.which("ccache"):
        cmd.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def list_tests(build_dir):
    out = subprocess.run(["ctest", "--test-dir", str(build_dir), "--show-only=json-v1"], check=True,
                         capture_output=True, text=True).stdout
    tests = []
    for t in json.loads(out)["tests"]:
        props = {p["name"]: p["value"] for p in t.get("properties", [])}
        if "hard" in props.get("LABELS", []) or "command" not in t:
            continue
        tests.append({"name": t["name"], "command": t["command"], "cwd": props.get("WORKING_DIRECTORY"),
                      "env": props.get("ENVIRONMENT", [])})
    return tests


def run_test(test, timeout):
    env = dict(os.environ)
    for kv in test["env"]:
        k, _, v = kv.partition("=")
        env[k] = v
    start = time.monotonic()
    try:
        r = subprocess.run(test["command"], cwd=test["cwd"], env=env, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL, timeout=timeout)
        ok = r.returncode == 0
        why = "" if ok else f"exit {r.returncode}"
    except subprocess.TimeoutExpired:
        ok, why = False, f"timeout {timeout:.0f} s"
    return ok, why, time.monotonic() - start


def targets_of(tests, build_dir):
    names = {"cellsim"}
    for t in tests:
        exe = Path(t["command"][0])
        if exe.is_relative_to(build_dir):
            names.add(exe.name)
    return sorted(names)


def build(build_dir, targets, jobs):
    r = subprocess.run(["nice", "cmake", "--build", str(build_dir), "-j", str(jobs), "--target", *targets],
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return r.returncode == 0, r.stdout[-3000:]


def baseline(tests, scratch, digest, timeout, jobs):
    cache = scratch / "baseline.json"
    names = sorted(t["name"] for t in tests)
    if cache.exists():
        data = json.loads(cache.read_text())
        if data.get("digest") == digest and data.get("timeout") == timeout:
            known = {f["name"]: f for f in data["fast"] + data["slow"]}
            if all(n in known for n in names):  # a subset of an earlier baseline: reuse it
                fast = [f for f in data["fast"] if f["name"] in set(names)]
                slow = [s for s in data["slow"] if s["name"] in set(names)]
                return fast, slow
    log(f"baseline: running {len(tests)} tests on the unmutated tree (bound {timeout:.0f} s each)")
    fast, slow = [], []

    def one(t):
        ok, why, secs = run_test(t, timeout)
        (fast if ok else slow).append({"name": t["name"], "seconds": secs, "why": why})
        if not ok:
            log(f"  not fast: {t['name']} ({why}, {secs:.1f} s)")

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        list(pool.map(one, tests))
    fast.sort(key=lambda x: x["seconds"])
    cache.write_text(json.dumps({"digest": digest, "timeout": timeout, "fast": fast, "slow": slow}, indent=1))
    # (a run over a subset of the tests overwrites the cache with that subset)
    return fast, slow


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", type=Path, default=REPO / "tests/mutation/mutants.tsv")
    ap.add_argument("--only", default="", help="comma-separated mutant ids")
    ap.add_argument("--quick", action="store_true", help="only the mutants " + ", ".join(QUICK))
    ap.add_argument("--scratch", type=Path, default=Path(os.environ.get("TMPDIR", "/tmp")) /
                    f"cellsim-mutation-{os.getuid()}")
    ap.add_argument("--timeout", type=float, default=60.0, help="bound of each test [s] (a fast test: 60)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--markdown", action="store_true", help="print the result table as Markdown")
    ap.add_argument("--tests", default="", help="only the fast tests whose name matches this regular expression")
    args = ap.parse_args()

    mutants = read_table(args.table)
    chosen = list(mutants)
    if args.quick:
        chosen = QUICK
    if args.only:
        chosen = args.only.split(",")
    for m in chosen:
        if m not in mutants:
            sys.exit(f"unknown mutant '{m}' (see {args.table})")

    src_dir, build_dir = args.scratch / "src", args.scratch / "build"
    src_dir.mkdir(parents=True, exist_ok=True)
    # A previous run that was interrupted may have left a mutant in the copy: syncing restores every file.
    digest = sync_tree(src_dir)
    # Every snippet must still match exactly once, before anything is built.
    for m in chosen:
        for f, orig, _ in mutants[m]:
            text = (src_dir / f).read_text()
            if text.count(orig + "\n") != 1:
                sys.exit(f"mutant {m}: '{orig.strip()}' is not a line found exactly once in {f}; update {args.table}")
    configure(src_dir, build_dir)
    # Everything once (ctest discovers the doctest cases of a program only once it is built), then per mutant
    # only the programs the fast tests run.
    ok, out = build(build_dir, ["all"], args.jobs)
    if not ok:
        sys.exit("the unmutated tree does not build:\n" + out)
    tests = [t for t in list_tests(build_dir) if re.search(args.tests, t["name"])]
    targets = targets_of(tests, build_dir)
    fast, slow = baseline(tests, args.scratch, digest, args.timeout, args.jobs)
    by_name = {t["name"]: t for t in tests}
    log(f"{len(fast)} fast tests ({len(slow)} not fast), {len(chosen)} mutants")

    results = []
    for m in chosen:
        originals, mutated = {}, {}
        for f, orig, repl in mutants[m]:
            if f not in originals:
                originals[f] = mutated[f] = (src_dir / f).read_text()
            mutated[f] = mutated[f].replace(orig + "\n", repl + "\n", 1)
        for f, text in mutated.items():
            write_touched(src_dir / f, text)
        start = time.monotonic()
        built, out = build(build_dir, targets, args.jobs)
        killer, why, tried = None, "", 0
        if not built:
            killer, why = "(does not compile)", out.strip().splitlines()[-1] if out.strip() else ""
        else:
            for t in fast:
                tried += 1
                passed, why, _ = run_test(by_name[t["name"]], args.timeout)
                if not passed:
                    killer = t["name"]
                    break
        for f, text in originals.items():
            write_touched(src_dir / f, text)
        secs = time.monotonic() - start
        results.append({"mutant": m, "killer": killer, "why": why, "tests_run": tried, "seconds": secs})
        log(f"{m}: " + (f"killed by '{killer}' ({why}; test {tried} of {len(fast)})" if killer else
                        f"SURVIVED all {len(fast)} fast tests") + f", {secs:.0f} s")
    build(build_dir, targets, args.jobs)  # leave the scratch build unmutated

    (args.scratch / "results.json").write_text(json.dumps(results, indent=1))
    survived = [r["mutant"] for r in results if not r["killer"]]
    if args.markdown:
        print("\n| mutant | killed by | tests run |\n|---|---|---|")
        for r in results:
            print(f"| `{r['mutant']}` | {r['killer'] or '**survived**'} | {r['tests_run']} |")
    log(f"\n{len(results) - len(survived)} of {len(results)} mutants killed" +
        (f"; survived: {', '.join(survived)}" if survived else ""))
    return 1 if survived else 0


if __name__ == "__main__":
    sys.exit(main())

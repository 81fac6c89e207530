#!/usr/bin/env python3
"""Mutation check of the test suite: applies each one-line bug of scripts/mutants.json to a
scratch copy of the source tree under /tmp (never to the working tree), builds the affected
test binary there (ccache makes all but the mutated object a cache hit), runs the tests the
list names, and prints caught/survived per mutant and the total (README "Tests").

    scripts/mutants.py                  # every mutant of the list
    scripts/mutants.py --only qp_verify_last_step decision_search_bound
    scripts/mutants.py --list other.json --keep

Exit status: 0 when every mutant was caught, 1 when one survived, 2 when the list does not
match the sources, the unmutated tests fail, or a mutant does not compile.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
# a mutant whose tests run longer than this has hung them: that counts as caught
TEST_TIMEOUT_S = 600


def load_list(path):
    with open(path, encoding="utf-8") as f:
        mutants = json.load(f)["mutants"]
    ids = set()
    for m in mutants:
        for key in ("id", "file", "line", "mutant", "target", "tests", "what"):
            if key not in m:
                raise SystemExit(f"mutants: {m.get('id', '?')}: missing '{key}'")
        if m["id"] in ids:
            raise SystemExit(f"mutants: {m['id']} is listed twice")
        ids.add(m["id"])
    return mutants


def copy_tree(dst):
    """The working tree as git sees it (tracked and untracked, ignored files left out)."""
    listed = subprocess.run(
        ["git", "-C", ROOT, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        check=True, capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, listed):
        src = os.path.join(ROOT, rel)
        if not os.path.isfile(src) or os.path.islink(src):
            continue  # deleted in the working tree, a submodule, or a link
        os.makedirs(os.path.dirname(os.path.join(dst, rel)), exist_ok=True)
        shutil.copy2(src, os.path.join(dst, rel))


def mutate(text, m):
    """`text` with the occurrence-th line equal to m['line'] (ignoring indentation) replaced."""
    lines = text.split("\n")
    hits = [i for i, line in enumerate(lines) if line.strip() == m["line"].strip()]
    occurrence = m.get("occurrence")
    if occurrence is None and len(hits) != 1:
        raise ValueError(f"the line occurs {len(hits)} times (give 'occurrence')")
    index = 0 if occurrence is None else occurrence - 1
    if index >= len(hits):
        raise ValueError(f"the line occurs {len(hits)} times, not {occurrence}")
    i = hits[index]
    indent = lines[i][: len(lines[i]) - len(lines[i].lstrip())]
    lines[i] = indent + m["mutant"].strip()
    return "\n".join(lines)


def run(cmd, cwd, env, timeout=None):
    try:
        p = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
        return p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        out = e.stdout or ""
        return None, out.decode(errors="replace") if isinstance(out, bytes) else out


def failed_tests(output):
    return sorted(set(re.findall(r"^\[  FAILED  \] (\S+\.\S+) \(", output, re.M)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--list", default=os.path.join(HERE, "mutants.json"))
    ap.add_argument("--only", nargs="+", metavar="ID", help="run only these mutants")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", action="store_true", help="keep the scratch copy")
    args = ap.parse_args()

    mutants = load_list(args.list)
    if args.only:
        unknown = set(args.only) - {m["id"] for m in mutants}
        if unknown:
            raise SystemExit(f"mutants: not in the list: {', '.join(sorted(unknown))}")
        mutants = [m for m in mutants if m["id"] in args.only]

    scratch = tempfile.mkdtemp(prefix="ddplan-mutants-", dir="/tmp")
    src = os.path.join(scratch, "src")
    build = os.path.join(src, "build")
    env = dict(os.environ)
    # ccache shares objects with a build at <checkout>/build when paths are taken relative to
    # the copy's parent, as base_dir=/work does for a checkout /work/<name>
    env["CCACHE_BASEDIR"] = scratch
    started = time.monotonic()
    try:
        copy_tree(src)
        originals = {}
        for m in mutants:  # the whole list must match the sources before anything is built
            path = os.path.join(src, m["file"])
            try:
                originals.setdefault(m["file"], open(path, encoding="utf-8").read())
                mutate(originals[m["file"]], m)
            except (OSError, ValueError) as e:
                print(f"mutants: {m['id']}: {m['file']}: {e}", file=sys.stderr)
                return 2

        rc, out = run(["cmake", "-S", src, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                       "-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"], scratch, env)
        if rc != 0:
            print(out, file=sys.stderr)
            return 2
        targets = sorted({m["target"] for m in mutants})
        rc, out = run(["cmake", "--build", build, "-j", str(args.jobs), "--target", *targets],
                      scratch, env)
        if rc != 0:
            print(out[-4000:], file=sys.stderr)
            return 2
        # the unmutated tests must pass, or no verdict below means anything
        for target in targets:
            filters = ":".join(m["tests"] for m in mutants if m["target"] == target)
            rc, out = run([os.path.join(build, "bin", target), f"--gtest_filter={filters}"],
                          src, env, TEST_TIMEOUT_S)
            if rc != 0:
                print(f"mutants: {target} fails without a mutant: {failed_tests(out)}",
                      file=sys.stderr)
                return 2
        print(f"baseline built and passing ({time.monotonic() - started:.0f} s)", flush=True)

        rows = []
        for m in mutants:
            path = os.path.join(src, m["file"])
            t0 = time.monotonic()
            with open(path, "w", encoding="utf-8") as f:
                f.write(mutate(originals[m["file"]], m))
            try:
                rc, out = run(["cmake", "--build", build, "-j", str(args.jobs), "--target",
                               m["target"]], scratch, env)
                if rc != 0:
                    verdict, by = "does not compile", ""
                else:
                    rc, out = run([os.path.join(build, "bin", m["target"]),
                                   f"--gtest_filter={m['tests']}"], src, env, TEST_TIMEOUT_S)
                    if rc is None:
                        verdict, by = "caught", "(tests hung: timeout)"
                    elif rc != 0:
                        verdict, by = "caught", ", ".join(failed_tests(out)) or f"exit {rc}"
                    else:
                        verdict, by = "SURVIVED", ""
            finally:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(originals[m["file"]])
            rows.append((m, verdict, by))
            print(f"{m['id']}: {verdict} {by} ({time.monotonic() - t0:.0f} s)", flush=True)

        print()
        print("| mutant | file | what | caught by |")
        print("|---|---|---|---|")
        for m, verdict, by in rows:
            names = by.split(", ")
            short = ", ".join(names[:2]) + (f" (+{len(names) - 2} more)" if len(names) > 2 else "")
            cell = short if verdict == "caught" else f"**{verdict}**"
            print(f"| `{m['id']}` | `{m['file']}` | {m['what']} | {cell} |")
        caught = sum(1 for _, v, _ in rows if v == "caught")
        print(f"\ncaught {caught} of {len(rows)} ({100.0 * caught / max(len(rows), 1):.0f} %) "
              f"in {time.monotonic() - started:.0f} s")
        if any(v == "does not compile" for _, v, _ in rows):
            return 2
        return 0 if caught == len(rows) else 1
    finally:
        if args.keep:
            print(f"scratch copy kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())

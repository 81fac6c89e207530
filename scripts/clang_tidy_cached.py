#!/usr/bin/env python3
"""Runs clang-tidy (.clang-tidy) over planner/, bridge/ and twin/, skipping a file whose
translation unit is unchanged since it last ran clean.

  scripts/clang_tidy_cached.py BUILD_DIR [-j JOBS]

A file's key is the SHA-256 of its preprocessed text (the compile command of BUILD_DIR's
compile_commands.json with -E, the source root cut out of the line markers, so a fresh clone
elsewhere gets the same key), the .clang-tidy file and `clang-tidy --version`. A file that ran
clean leaves its key in ${XDG_CACHE_HOME:-~/.cache}/ddplan/clang-tidy/ (DDPLAN_TIDY_CACHE
overrides; an empty value turns the cache off); only clean results are kept, so a finding is
reported again on every run until it is fixed. Exit 1 if clang-tidy reports anything."""
import concurrent.futures
import hashlib
import json
import os
import pathlib
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
LAYERS = ("planner/", "bridge/", "twin/")


def cache_dir():
    if "DDPLAN_TIDY_CACHE" in os.environ:
        value = os.environ["DDPLAN_TIDY_CACHE"]
        return pathlib.Path(value) if value else None
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return pathlib.Path(base) / "ddplan" / "clang-tidy"


def preprocess_argv(entry):
    """The entry's compile command turned into a preprocessor run to stdout."""
    argv = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    out, skip = [], False
    for a in argv:
        if skip:
            skip = False
            continue
        if a in ("-o", "-MF", "-MT", "-MQ"):
            skip = True
            continue
        if a in ("-c", "-MD", "-MMD") or a.startswith("-o"):
            continue
        out.append(a)
    return out + ["-E"]


def key_of(entry, salt):
    text = subprocess.run(preprocess_argv(entry), cwd=entry["directory"], check=True,
                          capture_output=True).stdout
    digest = hashlib.sha256(salt)
    digest.update(entry["file"].encode())
    digest.update(text.replace(str(ROOT).encode() + b"/", b""))
    return digest.hexdigest()


def tidy(build, entry):
    cmd = ["clang-tidy", "-p", str(build), "--quiet", "--extra-arg=-Wno-unknown-warning-option",
           str(ROOT / entry["file"])]
    r = subprocess.run(cmd, capture_output=True, text=True)
    # clang-tidy prints "N warnings generated" on stderr even for system headers it filtered
    findings = r.returncode != 0 or ": warning:" in r.stdout or ": error:" in r.stdout
    return findings, r.stdout + (r.stderr if r.returncode != 0 else "")


def main():
    args = sys.argv[1:]
    jobs = os.cpu_count() or 2
    if "-j" in args:
        i = args.index("-j")
        jobs = int(args[i + 1])
        del args[i:i + 2]
    if len(args) != 1:
        sys.exit(__doc__)
    build = pathlib.Path(args[0]).resolve()
    entries = []
    for e in json.loads((build / "compile_commands.json").read_text()):
        rel = os.path.relpath(e["file"], ROOT)
        if rel.startswith(LAYERS) and rel.endswith(".cc"):
            entries.append(dict(e, file=rel))
    entries.sort(key=lambda e: e["file"])
    version = subprocess.run(["clang-tidy", "--version"], check=True, capture_output=True).stdout
    salt = version + (ROOT / ".clang-tidy").read_bytes()
    cache = cache_dir()
    if cache is not None:
        cache.mkdir(parents=True, exist_ok=True)

    def one(entry):
        key = key_of(entry, salt) if cache is not None else None
        if key is not None and (cache / key).exists():
            return entry["file"], "cached", ""
        findings, text = tidy(build, entry)
        if findings:
            return entry["file"], "findings", text
        if key is not None:
            (cache / key).touch()
        return entry["file"], "clean", ""

    counts = {"cached": 0, "clean": 0, "findings": 0}
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        for file, outcome, text in pool.map(one, entries):
            counts[outcome] += 1
            if text:
                print(f"== {file}\n{text}", end="" if text.endswith("\n") else "\n")
    print(f"clang-tidy: {len(entries)} files, {counts['cached']} unchanged since a clean run, "
          f"{counts['clean']} checked clean, {counts['findings']} with findings")
    return 1 if counts["findings"] else 0


if __name__ == "__main__":
    sys.exit(main())

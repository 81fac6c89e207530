#!/usr/bin/env python3
"""Records what the planner and the twin do, minus wall-clock fields, so two builds can be
compared bit for bit (a refactoring must not change behaviour).

  scripts/behaviour_snapshot.py BIN_DIR OUT_DIR      # record one build's behaviour
  scripts/compare_behaviour.sh OLD_BIN NEW_BIN       # record both and diff them

For every models/problems/*.json: the `plan` output. For every shipped scenario x truth x
planner (the cases `twin sweep` runs): the run metrics and every planning cycle's plan
(`twin run --json --log`). Then one `twin report` (pedestrian_may_cross, two seeds, one level of
every perturbation: its runs.json) and one clip's frames (`twin run --frames`, OSMesa, small).
Wall-clock fields (plan solve_ms, metrics wall_time_s and plan_ms) are removed; everything
else, floats included, is kept exactly as printed (17 digits); frames byte for byte."""
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
WALL_CLOCK_METRICS = ("wall_time_s", "plan_ms")


def strip_plan(plan):
    plan.get("stats", {}).pop("solve_ms", None)
    return plan


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def case(bin_dir, out_dir, index, entry):
    scenario = ROOT / "models" / "scenarios" / (entry["_file"])
    stem = f"{index:03d}"
    metrics = out_dir / f"{stem}.metrics.json"
    log = out_dir / f"{stem}.plans.jsonl"
    cmd = [str(bin_dir / "twin"), "run", str(scenario), "--planner", entry["planner"],
           "--json", str(metrics), "--log", str(log)]
    for agent, future in sorted(entry["truth"].items()):
        cmd += ["--truth", f"{agent}={future}"]
    run(cmd)
    m = json.loads(metrics.read_text())
    for k in WALL_CLOCK_METRICS:
        m.pop(k, None)
    metrics.write_text(json.dumps(m, indent=1, sort_keys=True) + "\n")
    lines = [json.dumps(strip_plan(json.loads(l)), sort_keys=True) for l in log.read_text().splitlines()]
    log.write_text("\n".join(lines) + "\n")
    return stem


def report_and_frames(bin_dir, out_dir):
    scenario = str(ROOT / "models" / "scenarios" / "pedestrian_may_cross.yaml")
    report = out_dir / "report.tmp"
    run([str(bin_dir / "twin"), "report", scenario, "--seeds", "2", "--out", str(report),
         "--noise", "3", "--shift", "0.5", "--speed", "0.7", "--latency", "0.1", "--no-plots"])
    runs = json.loads((report / "runs.json").read_text())
    for r in runs:
        for k in WALL_CLOCK_METRICS:
            r.pop(k, None)
    (out_dir / "report.runs.json").write_text(json.dumps(runs, indent=1, sort_keys=True) + "\n")
    for f in report.iterdir():
        f.unlink()
    report.rmdir()
    frames = out_dir / "frames"
    frames.mkdir()
    run([str(bin_dir / "twin"), "run", scenario, "--frames", str(frames), "--size", "160x120",
         "--fps", "4", "--gl", "osmesa"])


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    bin_dir = pathlib.Path(sys.argv[1]).resolve()
    out_dir = pathlib.Path(sys.argv[2]).resolve()
    out_dir.mkdir(parents=True, exist_ok=True)
    for problem in sorted((ROOT / "models" / "problems").glob("*.json")):
        plan = json.loads(run([str(bin_dir / "plan"), str(problem)]))
        (out_dir / f"plan.{problem.stem}.json").write_text(
            json.dumps(strip_plan(plan), indent=1, sort_keys=True) + "\n")
    # the sweep's own list of cases (scenario x truth x planner)
    cases = []
    for scenario in sorted((ROOT / "models" / "scenarios").glob("*.yaml")):
        sweep = out_dir / f"sweep.{scenario.stem}.json"
        subprocess.run([str(bin_dir / "twin"), "sweep", str(scenario), "--json", str(sweep)],
                       check=False, capture_output=True)
        for entry in json.loads(sweep.read_text()):
            entry["_file"] = scenario.name
            cases.append(entry)
        sweep.unlink()
    jobs = os.cpu_count() or 2
    with concurrent.futures.ThreadPoolExecutor(jobs) as pool:
        list(pool.map(lambda ie: case(bin_dir, out_dir, *ie), enumerate(cases)))
    report_and_frames(bin_dir, out_dir)
    print(f"{len(cases)} runs and {len(list((ROOT / 'models' / 'problems').glob('*.json')))} "
          f"plans recorded in {out_dir}")


if __name__ == "__main__":
    main()

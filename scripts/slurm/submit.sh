#!/usr/bin/env bash
# Submits a sharded `twin report` or `twin sweep` to Slurm as one array job and one merge job
# (README "Shards, the manifest and the merge").
#
# Usage: scripts/slurm/submit.sh --tasks K [--wait] report|sweep ARGS...
#   ARGS exactly as `twin report` / `twin sweep` take them, --out DIR / --json FILE included
#   (and no --shard: task I of the array runs --shard I/K). Task I writes DIR.shard-I (report)
#   or FILE.shard-I with its FILE.shard-I.shard.json (sweep); the merge job, started after every
#   task ended whatever its status (afterany: a failed task is then reported by the merge as
#   missing runs rather than hidden), writes DIR or FILE. Prints the array's and the merge's
#   job ids; --wait blocks until the merge has ended and exits with its status (0: merged,
#   1: runs missing or a sweep expectation failed, 2: bad shards). Without --wait it exits 0
#   once both are submitted. Slurm's logs: DIR.slurm/ or FILE.slurm/ (task-I.log, merge.log).
#
# sbatch's own environment variables set the rest (SBATCH_PARTITION, SBATCH_TIMELIMIT,
# SBATCH_ACCOUNT, ...); TWIN names the twin binary (default: build/bin/twin of this clone).
# Every path is made absolute: the jobs run in this directory, on a filesystem every node shares.
set -euo pipefail

usage() {
  echo "usage: scripts/slurm/submit.sh --tasks K [--wait] report|sweep ARGS..." >&2
  exit 2
}

here=$(cd "$(dirname "$0")" && pwd)
twin=${TWIN:-$here/../../build/bin/twin}
tasks=""
wait=no
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) [ $# -ge 2 ] || usage; tasks=$2; shift 2 ;;
    --tasks=*) tasks=${1#--tasks=}; shift ;;
    --wait) wait=yes; shift ;;
    report|sweep) break ;;
    *) usage ;;
  esac
done
[ $# -ge 1 ] || usage
command=$1
shift
case "$tasks" in
  ''|*[!0-9]*) echo "submit.sh: --tasks: expected a whole number from 1 to 10000" >&2; exit 2 ;;
esac
if [ "$tasks" -lt 1 ] || [ "$tasks" -gt 10000 ]; then
  echo "submit.sh: --tasks: expected a whole number from 1 to 10000" >&2
  exit 2
fi
[ -x "$twin" ] || { echo "submit.sh: $twin: no twin binary (build it, or set TWIN)" >&2; exit 2; }
twin=$(cd "$(dirname "$twin")" && pwd)/$(basename "$twin")

# the output option: --out for report, --json for sweep; its value, and the others as given
if [ "$command" = report ]; then option=--out; else option=--json; fi
target=""
rest=()
while [ $# -gt 0 ]; do
  case "$1" in
    "$option") [ $# -ge 2 ] || usage; target=$2; shift 2 ;;
    "$option"=*) target=${1#"$option"=}; shift ;;
    --shard|--shard=*) echo "submit.sh: --shard: the array sets it (task I of K)" >&2; exit 2 ;;
    *) rest+=("$1"); shift ;;
  esac
done
[ -n "$target" ] || { echo "submit.sh: $command needs $option" >&2; exit 2; }
case "$target" in /*) ;; *) target=$PWD/$target ;; esac
target=${target%/}

logs=$target.slurm
mkdir -p "$logs"
array=$(sbatch --parsable --job-name="ddplan-$command" --array="0-$((tasks - 1))" \
  --output="$logs/task-%a.log" "$here/shard_task.sh" "$twin" "$command" "$option" "$target" \
  "$tasks" "${rest[@]}")
array=${array%%;*}  # --parsable: "ID" or "ID;CLUSTER"
echo "array job $array: $tasks tasks of twin $command"

merge_args=(--parsable --job-name="ddplan-$command-merge" --dependency="afterany:$array"
  --output="$logs/merge.log")
if [ "$wait" = yes ]; then
  printf 'merge job (waiting for it and the array to end): '  # sbatch prints the id
  status=0
  sbatch "${merge_args[@]}" --wait "$here/merge_task.sh" "$twin" "$command" "$option" \
    "$target" "$tasks" || status=$?
  echo "merge ended with status $status (log: $logs/merge.log)"
  exit "$status"
fi
merge=$(sbatch "${merge_args[@]}" "$here/merge_task.sh" "$twin" "$command" "$option" "$target" \
  "$tasks")
echo "merge job ${merge%%;*}: writes $target"

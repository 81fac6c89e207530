#!/usr/bin/env bash
# One task of submit.sh's array job (sbatch runs it with the task's SLURM_ARRAY_TASK_ID):
#   shard_task.sh TWIN report|sweep --out|--json TARGET K ARGS...
# runs `TWIN COMMAND ARGS... --shard I/K --out TARGET.shard-I` (or --json TARGET.shard-I).
set -euo pipefail
twin=$1 command=$2 option=$3 target=$4 tasks=$5
shift 5
i=${SLURM_ARRAY_TASK_ID:?shard_task.sh runs as a task of a Slurm array job}
exec "$twin" "$command" "$@" --shard "$i/$tasks" "$option" "$target.shard-$i"

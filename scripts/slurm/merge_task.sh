#!/usr/bin/env bash
# The merge job of submit.sh: merge_task.sh TWIN report|sweep --out|--json TARGET K
# merges the shards TARGET.shard-0 .. TARGET.shard-(K-1) into TARGET (`twin COMMAND merge`);
# its exit status is the job's. A task that failed left no shard: the merge is given the
# shards that exist and names the runs it lacks (status 1), so a lost task is never hidden.
set -euo pipefail
twin=$1 command=$2 option=$3 target=$4 tasks=$5
shards=()
for ((i = 0; i < tasks; i++)); do
  shard=$target.shard-$i
  if [ "$command" = report ]; then record=$shard/shard.json; else record=$shard.shard.json; fi
  if [ -e "$record" ]; then
    shards+=("$shard")
  else
    echo "merge_task.sh: task $i left no shard ($record)" >&2
  fi
done
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge_task.sh: no task of the array left a shard; nothing merged" >&2
  exit 1
fi
exec "$twin" "$command" merge "$option" "$target" "${shards[@]}"

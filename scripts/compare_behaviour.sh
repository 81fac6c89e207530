#!/usr/bin/env bash
# Shows that two builds behave identically: every `plan` output for models/problems and every
# shipped scenario x truth x planner run (metrics and each cycle's plan), wall-clock fields
# aside, must match byte for byte. Usage: scripts/compare_behaviour.sh OLD_BIN_DIR NEW_BIN_DIR
# (e.g. a build of the previous commit in /tmp/old/build/bin and build/bin). Exit 1 on a diff.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: $0 OLD_BIN_DIR NEW_BIN_DIR" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
scripts/behaviour_snapshot.py "$1" "$out/old"
scripts/behaviour_snapshot.py "$2" "$out/new"
if diff -rq "$out/old" "$out/new" > "$out/differ"; then
  echo "compare_behaviour: identical ($(ls "$out/new" | wc -l) files)"
else
  sed 's/^Files .*\/\([^/ ]*\) and .*/differs: \1/' "$out/differ"
  echo "compare_behaviour: $(wc -l < "$out/differ") of $(ls "$out/new" | wc -l) files differ"
  exit 1
fi

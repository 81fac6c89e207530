#!/usr/bin/env bash
# A real Slurm run of a sharded report: starts a one-node Slurm on this machine (Debian's
# slurm-wlm and munge, installed if absent; README "Shards, the manifest and the merge"),
# submits a 3-task array + merge of a small report through scripts/slurm/submit.sh --wait,
# and checks the merged runs.json equals a local single-machine run's (wall-clock fields
# aside). Everything lives in one temporary folder: munge's key and socket, slurm.conf
# (SLURM_CONF), the state and spool folders, the logs; the ports are free ones picked here,
# so a cluster already on this machine is neither used nor disturbed. Every daemon started
# is stopped by its pid on exit, whatever the outcome.
#
# Needs root (slurmd starts the jobs as their user). Not root: skipped, unless CI=true (CI
# runs as root; there it must run). Usage: scripts/slurm/test_local_cluster.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin=${1:-build}/bin
if [ "$(id -u)" != 0 ]; then
  if [ "${CI:-}" = true ]; then echo "test_local_cluster.sh: needs root under CI" >&2; exit 1; fi
  echo "test_local_cluster.sh: not root: skipped (CI runs it as root)"
  exit 0
fi
if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null ||
  ! command -v munged >/dev/null || ! command -v sbatch >/dev/null; then
  echo "== installing slurm-wlm and munge"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge
fi

tmp=$(mktemp -d /tmp/ddplan-slurm.XXXXXX)
pids=()
cleanup() {
  local status=$? pid
  # newest first: slurmd, slurmctld, then munged
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do
    pid=${pids[i]}
    if kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid" 2>/dev/null || true
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
  if [ "$status" != 0 ]; then
    for log in "$tmp"/*.log "$tmp"/cluster.slurm/*.log; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 40 "$log"; }
    done
  fi
  rm -rf "$tmp"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# munge: its own key (1024 random bytes, mode 400), socket and files; as root, hence --force
mkdir -m 700 "$tmp/munge"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged --foreground --force --socket="$socket" --key-file="$tmp/munge/munge.key" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munged.log" >>"$tmp/munged.log" 2>&1 &
pids+=($!)

read -r ctld_port node_port < <(python3 -c '
import socket
ss = [socket.socket() for _ in range(2)]
for s in ss: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in ss])')
host=$(hostname -s)
mkdir -p "$tmp/state" "$tmp/spool"
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=ddplan-test
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$node_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmUser=root
SlurmdUser=root
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=ddplan Nodes=$host Default=YES MaxTime=30 State=UP
CONF
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
slurmctld -D -i -f "$SLURM_CONF" >>"$tmp/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >>"$tmp/slurmd.log" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 60); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 1
done
[ "$state" = idle ] || { echo "test_local_cluster.sh: the node is '$state', not idle" >&2; exit 1; }
echo "== one-node Slurm up on $host (ports $ctld_port, $node_port)"

scenario=models/scenarios/pedestrian_may_cross.yaml
args=(--seeds 2 --no-plots --noise none --shift none --speed none --latency none)
"$bin/twin" report "$scenario" "${args[@]}" --out "$tmp/local" >/dev/null
TWIN=$bin/twin timeout 300 scripts/slurm/submit.sh --tasks 3 --wait report "$scenario" \
  "${args[@]}" --out "$tmp/cluster"
python3 - "$tmp/local/runs.json" "$tmp/cluster/runs.json" <<'PY'
import json, sys
def runs(path):
    rs = json.load(open(path))
    for r in rs:
        r.pop("wall_time_s"); r.pop("plan_ms")
    return rs
local, cluster = runs(sys.argv[1]), runs(sys.argv[2])
if local != cluster:
    sys.exit(f"the merged runs.json differs from the local run's ({len(cluster)} vs {len(local)} runs)")
print(f"the merged runs.json ({len(cluster)} runs from 3 Slurm tasks) is the local run's")
PY

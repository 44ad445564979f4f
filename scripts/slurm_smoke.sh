#!/usr/bin/env bash
# A real Slurm run of a tiny sweep on a single-node cluster started here (docs/experiments.md):
# installs Debian's Slurm 22.05 if missing, starts slurmctld and slurmd (no systemd, no munge), submits
# the sweep as a job array with `usc sweep slurm --submit`, kills one task while it runs, resubmits the
# unfinished indices, collects, and checks that every item's result equals the same item run locally.
# Stops the daemons on every exit path. Last line: {"tasks": N, "completed": N, "identical_to_local": true}.
#   scripts/slurm_smoke.sh [path/to/usc]      (default: build/usc)
set -euo pipefail
cd "$(dirname "$0")/.."
USC="$(realpath "${1:-build/usc}")"
[ -x "$USC" ] || { echo "slurm_smoke: $USC not found (build first: scripts/build.sh)"; exit 1; }

PKGS=(slurmctld slurmd slurm-client)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "slurm_smoke: installing ${missing[*]}"
  $SUDO apt-get update -q > /dev/null
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" > /dev/null
fi

T="$(mktemp -d /tmp/usc_slurm.XXXXXX)"
PIDS=()
cleanup() {
  local rc=$?
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${PIDS[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  if [ $rc -ne 0 ]; then
    echo "slurm_smoke: failed (rc $rc); daemon logs:"
    tail -n 20 "$T"/slurmctld.log "$T"/slurmd.log 2>/dev/null || true
    tail -n 5 "$T"/slurm/slurm/*.out 2>/dev/null || true
  fi
  rm -rf "$T"
  exit $rc
}
trap cleanup EXIT INT TERM

CPUS="$(nproc)"
mkdir -p "$T/state" "$T/spool"
cat > "$T/slurm.conf" <<EOF
ClusterName=usc-smoke
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=$(id -un)
SlurmctldPort=6917
SlurmdPort=6918
AuthType=auth/none
CredType=cred/none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/slurmctld.pid
SlurmdPidFile=$T/slurmd.pid
SlurmctldLogFile=$T/slurmctld.log
SlurmdLogFile=$T/slurmd.log
ReturnToService=2
SchedulerParameters=defer_batch=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$CPUS State=UNKNOWN
PartitionName=smoke Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$T/slurm.conf"

slurmctld -D -f "$SLURM_CONF" > "$T/slurmctld.out" 2>&1 & PIDS+=($!)
slurmd -D -N localhost -f "$SLURM_CONF" > "$T/slurmd.out" 2>&1 & PIDS+=($!)
for _ in $(seq 100); do
  sinfo -h -o '%T' 2>/dev/null | grep -Eq '^(idle|mixed)' && break
  sleep 0.3
done
sinfo -h -o '%T' | grep -Eq '^(idle|mixed)' || { echo "slurm_smoke: the node did not come up"; exit 1; }

# Four items of a few thousand steps each: 2 agents x 2 seeds, tiny networks.
cat > "$T/grid.yaml" <<'EOF'
name: slurm-smoke
envs: [CarGoal1]
agents: [sc, usc]
seeds: [0, 1]
steps: 30000
set:
  agent.actor_hidden: [16, 16]
  agent.critic_hidden: [16, 16]
  agent.batch: 32
  agent.warmup_steps: 200
  agent.update_after: 200
  train.max_episode_steps: 200
  train.eval_every: 0
  train.eval_episodes: 1
  train.log_every: 250
  train.checkpoint_every: 1000
eval: {episodes: 2}
EOF
"$USC" sweep plan "$T/grid.yaml" --out "$T/slurm" > /dev/null
"$USC" sweep plan "$T/grid.yaml" --out "$T/local" > /dev/null
N=$(grep -c '"index"' "$T/slurm/manifest.json")

wait_job() {  # polls until the job has left the queue (time limit 300 s)
  for _ in $(seq 1500); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  echo "slurm_smoke: job $1 still queued after 300 s"; squeue; return 1
}

JOB=$("$USC" sweep slurm "$T/slurm" --submit --max-parallel 2 --time 00:10:00 --json | tail -1 |
      sed -n 's/.*"job_id":"\([0-9]*\)".*/\1/p')
[ -n "$JOB" ] || { echo "slurm_smoke: no job id from usc sweep slurm --submit"; exit 1; }
echo "slurm_smoke: submitted job $JOB ($N tasks)"

# Kill one task while it runs: its item is left with checkpoints and no result. The kill waits for that
# item's first checkpoint (not a fixed time), so it lands mid-run however fast the machine is.
item_id() {  # the manifest's id of array index $1
  /usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); print(m["items"][int(sys.argv[2])]["id"])' \
    "$T/slurm/manifest.json" "$1"
}
KILLED=""
for _ in $(seq 600); do
  KILLED=$(squeue -h -j "$JOB" -t RUNNING -o '%i' 2>/dev/null | grep '_' | head -1 || true)
  [ -n "$KILLED" ] && break
  sleep 0.1
done
[ -n "$KILLED" ] || { echo "slurm_smoke: never saw a running task to kill"; exit 1; }
RUN="$T/slurm/runs/$(item_id "${KILLED#*_}")/run"
for _ in $(seq 600); do
  [ -n "$(ls "$RUN/checkpoints" 2>/dev/null)" ] && break
  sleep 0.05
done
# SIGKILL to the batch process itself (`usc`, exec'd by the script): a crash, no checkpoint on the way out.
scancel --batch --signal=KILL "$KILLED" 2>/dev/null || true
echo "slurm_smoke: killed task $KILLED"
wait_job "$JOB"

PENDING=$("$USC" sweep status "$T/slurm" --pending-array)
echo "slurm_smoke: unfinished after the first job: ${PENDING:-none}"
[ -n "$PENDING" ] || { echo "slurm_smoke: the killed task's item finished anyway: the kill came too late"; exit 1; }
if [ -n "$PENDING" ]; then
  JOB2=$("$USC" sweep slurm "$T/slurm" --pending --submit --json | tail -1 | sed -n 's/.*"job_id":"\([0-9]*\)".*/\1/p')
  [ -n "$JOB2" ] || { echo "slurm_smoke: resubmission gave no job id"; exit 1; }
  echo "slurm_smoke: resubmitted indices $PENDING as job $JOB2"
  wait_job "$JOB2"
fi

"$USC" sweep collect "$T/slurm" > /dev/null
"$USC" sweep run "$T/local" --jobs 2 > /dev/null

# Same items, same seeds: the same results (wall-clock time aside).
strip() { sed -e 's/"wall_seconds": [^,}]*,\{0,1\}//' "$1"; }
completed=0
identical=true
for d in "$T/local/runs/"*/; do
  id=$(basename "$d")
  f="$T/slurm/runs/$id/result.json"
  if [ -f "$f" ]; then completed=$((completed + 1)); else identical=false; continue; fi
  if ! diff <(strip "$d/result.json") <(strip "$f") > /dev/null; then
    echo "slurm_smoke: item $id differs between Slurm and the local run"; identical=false
  fi
done
echo "{\"tasks\": $N, \"completed\": $completed, \"identical_to_local\": $identical}"
[ "$completed" -eq "$N" ] && [ "$identical" = true ]

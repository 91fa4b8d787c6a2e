#!/usr/bin/env bash
# make test-farm (docs/farm.md): frames sharded on a real Slurm job array are
# the bytes one process writes.
#
# Installs Debian's slurm-wlm and munge if missing (as scripts/setup.sh
# does), starts a single-node Slurm on this machine (munged, slurmctld and
# slurmd, run directly as root: no systemd needed), submits
# examples/farm/slurm_array.sh as a 4-task array (sbatch --array=0-3) on a
# small turntable, waits for it, checks the shard manifests with
# `canopy check-manifests --verify` and compares every frame's bytes with one
# single-process run of the same shot. Then it stops the daemons it started
# and removes everything it wrote (the Slurm configuration, state and logs
# live in a temporary folder; /etc/slurm is not touched; a munge key is only
# created, and then removed, if there was none). Installed packages stay, as
# with scripts/setup.sh. Exit 0 when every frame matches, 1 on any
# difference or failure.
#
# Environment: CANOPY (default build/canopy), FARM_SIZE (192x192),
# FARM_FRAMES (24), FARM_TIMEOUT (seconds to wait for the job, 900),
# FARM_KEEP=1 keeps the temporary folder (frames, logs) for looking at.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
canopy=${CANOPY:-$root/build/canopy}
size=${FARM_SIZE:-192x192}
frames=${FARM_FRAMES:-24}
timeout_s=${FARM_TIMEOUT:-900}
tasks=4

say() { printf 'test-farm: %s\n' "$*"; }
die() {
  printf 'test-farm: FAIL: %s\n' "$*" >&2
  exit 1
}

[ -x "$canopy" ] || die "no $canopy (run make build first)"
canopy="$(cd "$(dirname "$canopy")" && pwd)/$(basename "$canopy")" # absolute: the job runs elsewhere
[ "$(id -u)" -eq 0 ] || die "needs root: it installs packages and runs slurmctld/slurmd as root"
for d in slurmctld slurmd; do
  if [ -n "$(pgrep -x "$d" || true)" ]; then
    die "a $d is already running on this machine; not touching an existing Slurm"
  fi
done

# 1. Everything this run writes lives here (and goes at the end); the
# daemons' and tools' chatter goes to $noise.
tmp=$(mktemp -d /tmp/canopy-farm.XXXXXX)
chmod 0755 "$tmp"
noise="$tmp/noise.log"
started_munged=0
created_key=0
created_run=0
cleanup() {
  status=$?
  set +e
  if [ -n "${jobid:-}" ] && [ "$status" -ne 0 ]; then scancel "$jobid" 2>>"$noise"; fi
  for d in slurmd slurmctld; do
    pidf="$tmp/state/$d.pid"
    if [ -s "$pidf" ]; then
      pid=$(cat "$pidf")
      kill "$pid" 2>>"$noise"
      for _ in $(seq 50); do kill -0 "$pid" 2>>"$noise" || break; sleep 0.1; done
    fi
  done
  if [ "$started_munged" = 1 ] && [ -s /run/munge/munged.pid ]; then
    pid=$(cat /run/munge/munged.pid)
    kill "$pid" 2>>"$noise"
    for _ in $(seq 50); do kill -0 "$pid" 2>>"$noise" || break; sleep 0.1; done
  fi
  if [ "$created_run" = 1 ]; then rm -rf /run/munge; fi
  if [ "$created_key" = 1 ]; then rm -f /etc/munge/munge.key; fi
  if [ "${FARM_KEEP:-0}" = 1 ]; then
    say "kept $tmp"
  else
    rm -rf "$tmp"
  fi
  if [ "$status" -eq 0 ]; then say "PASS"; else printf 'test-farm: FAIL (exit %d)\n' "$status" >&2; fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

# 2. Packages, by Debian name (idempotent, as scripts/setup.sh).
missing=()
for p in slurm-wlm munge; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>>"$noise" | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq >>"$noise"
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >>"$noise" 2>&1
fi

# 3. munge: a key if there is none, the daemon if it is not running.
if [ ! -s /etc/munge/munge.key ]; then
  say "creating a munge key (removed at the end)"
  mungekey --create --keyfile=/etc/munge/munge.key
  chown munge:munge /etc/munge/munge.key
  chmod 0400 /etc/munge/munge.key
  created_key=1
fi
if ! munge -n 2>>"$noise" | unmunge >>"$noise" 2>&1; then
  if [ ! -d /run/munge ]; then created_run=1; fi
  install -d -o munge -g munge -m 0755 /run/munge
  runuser -u munge -- /usr/sbin/munged
  started_munged=1
  for _ in $(seq 50); do [ -S /run/munge/munge.socket.2 ] && break; sleep 0.1; done
  munge -n | unmunge >>"$noise" || die "munged does not answer"
fi

# 4. slurm.conf: this host is the controller and the one node, with the
# CPUs, cores and memory slurmd itself detects.
host=$(hostname -s)
mkdir -p "$tmp/state/ctld" "$tmp/state/d" "$tmp/frames" "$tmp/single" "$tmp/logs"
node=$(slurmd -C | head -1)
case "$node" in
  NodeName=*) ;;
  *) die "slurmd -C printed '$node'" ;;
esac
node=${node#NodeName=* } # keep CPUs=... RealMemory=...
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
# A single-node Slurm for make test-farm (scripts/test-farm.sh).
ClusterName=canopytest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$tmp/state/ctld
SlurmdSpoolDir=$tmp/state/d
SlurmctldPidFile=$tmp/state/slurmctld.pid
SlurmdPidFile=$tmp/state/slurmd.pid
SlurmctldLogFile=$tmp/state/slurmctld.log
SlurmdLogFile=$tmp/state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MailProg=/bin/true
MinJobAge=3600
NodeName=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=farm Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
say "node: $host $node"

# 5. The daemons.
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 100); do
  state=$(sinfo -h -n "$host" -o %T 2>>"$noise" || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || die "node $host is '${state:-not known}', not idle (see $tmp/state/*.log)"
say "slurm $(sinfo -V | cut -d' ' -f2): node $host idle"

# 6. The array job: examples/farm/slurm_array.sh itself, on a small shot.
scene=examples/farm/turntable.toml # the script's own; these flags win over it
shot=(--size "$size" --frame-count "$frames")
t0=$(date +%s.%N)
jobid=$(PATH="$(dirname "$canopy"):$PATH" sbatch --parsable --array=0-$((tasks - 1)) --chdir="$root" \
  --output="$tmp/logs/task_%A_%a.log" examples/farm/slurm_array.sh "${shot[@]}" \
  -o "$tmp/frames/frame_%04d.png")
jobid=${jobid%%;*}
say "submitted array job $jobid (${tasks} tasks): canopy animate $scene ${shot[*]} --shard auto"
deadline=$(($(date +%s) + timeout_s))
while [ -n "$(squeue -h -j "$jobid" 2>>"$noise")" ]; do
  [ "$(date +%s)" -lt "$deadline" ] || die "job $jobid still running after ${timeout_s} s"
  sleep 0.5
done
t1=$(date +%s.%N)
states=$(scontrol -o show job "$jobid" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .*ExitCode=\([0-9:]*\) .*/\1 \2 \3/p' | sort -n)
printf '%s\n' "$states" | while read -r t st ec; do say "task $t: $st exit $ec"; done
ok=$(printf '%s\n' "$states" | grep -c ' COMPLETED 0:0$' || true)
if [ "$ok" -ne "$tasks" ]; then
  cat "$tmp"/logs/*.log >&2 || true
  die "$ok of $tasks tasks completed"
fi
say "array job done in $(awk "BEGIN{printf \"%.1f\", $t1 - $t0}") s"

# 7. The manifests.
manifests=()
for i in $(seq 0 $((tasks - 1))); do manifests+=("$tmp/frames/manifest_${i}_of_${tasks}.toml"); done
"$canopy" check-manifests "${manifests[@]}" --verify || die "check-manifests"
for m in "${manifests[@]}"; do
  nums=$(sed -n 's/^frame = //p' "$m" | tr '\n' ' ')
  say "$(basename "$m"): $(echo "$nums" | wc -w) frames: $nums"
done

# 8. One process, the same shot; every frame compared byte for byte.
t2=$(date +%s.%N)
(cd "$root" && "$canopy" animate "$scene" "${shot[@]}" -o "$tmp/single/frame_%04d.png" --quiet)
t3=$(date +%s.%N)
say "single process done in $(awk "BEGIN{printf \"%.1f\", $t3 - $t2}") s"
same=0
differ=0
for f in "$tmp"/single/frame_*.png; do
  g="$tmp/frames/$(basename "$f")"
  if [ -f "$g" ] && cmp -s "$f" "$g"; then
    same=$((same + 1))
  else
    say "differs: $(basename "$f")"
    differ=$((differ + 1))
  fi
done
n_single=$(find "$tmp/single" -name 'frame_*.png' | wc -l)
n_farm=$(find "$tmp/frames" -name 'frame_*.png' | wc -l)
say "frames: $n_farm from the array, $n_single from one process, $same identical, $differ different"
if [ "$n_single" -ne "$frames" ] || [ "$n_farm" -ne "$frames" ]; then die "expected $frames frames each"; fi
[ "$differ" -eq 0 ] || die "$differ frames differ"
say "sha256 of all frames: $(cat "$tmp"/frames/frame_*.png | sha256sum | cut -c1-16)"

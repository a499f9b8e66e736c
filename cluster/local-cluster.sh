#!/usr/bin/env bash
# A single-node Slurm cluster on localhost, for testing the job-array
# scripts: munged, slurmctld and slurmd started directly (no systemd), all
# state, sockets, keys and logs in one directory. Runs as root (the daemons
# and jobs run as the calling user).
#
#   cluster/local-cluster.sh up DIR     start; prints `export SLURM_CONF=...`
#   cluster/local-cluster.sh down DIR   stop the daemons started by `up`
#
# `up` waits (at most 60 s) until the node is idle; `down` waits (at most
# 20 s per daemon) for each daemon to exit, then kills it. The ports are
# SWIRL_SLURM_PORT and the next one [default 16817], so a system Slurm on
# the standard 6817/6818 is not disturbed. Needs Debian's slurm-wlm and munge
# (slurmctld, slurmd, munged, scontrol, sinfo on PATH or in /usr/sbin).
set -euo pipefail
export PATH="$PATH:/usr/sbin:/sbin"

usage() { echo "usage: $0 up|down DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd=$1
dir=$(mkdir -p "$2" && cd "$2" && pwd)
port=${SWIRL_SLURM_PORT:-16817}

# Stops the daemon whose pid file is $1: TERM, wait, then KILL.
stop_daemon() {
  local pidfile=$1 pid i
  [ -s "$pidfile" ] || return 0
  pid=$(cat "$pidfile")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null || true
    for i in $(seq 1 40); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.5
    done
    kill -KILL "$pid" 2>/dev/null || true
  fi
  rm -f "$pidfile"
}

if [ "$cmd" = down ]; then
  stop_daemon "$dir/slurmd.pid"
  stop_daemon "$dir/slurmctld.pid"
  stop_daemon "$dir/munged.pid"
  exit 0
fi
[ "$cmd" = up ] || usage

for tool in munged slurmctld slurmd scontrol sinfo; do
  command -v "$tool" >/dev/null || { echo "$0: $tool not found (apt-get install slurm-wlm munge)" >&2; exit 1; }
done
chmod 700 "$dir"
mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
chmod 700 "$dir/munge"

# munge: a fresh key and its own socket.
if [ ! -s "$dir/munge/munge.key" ]; then
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
fi
munged --force --socket="$dir/munge/munge.sock" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/munge.seed"

cpus=$(nproc)
user=$(id -un)
cat > "$dir/slurm.conf" <<CONF
ClusterName=swirl-local
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.sock
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
MailProg=/bin/true
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=swirl0 NodeHostname=$(hostname -s) NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=swirl0 Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -c -f "$SLURM_CONF"
slurmd -N swirl0 -f "$SLURM_CONF"

# Ready when the node is idle (or mixed: already running something).
for i in $(seq 1 120); do
  state=$(sinfo -h -n swirl0 -o %t 2>/dev/null || true)
  case "$state" in
    idle* | mix*) echo "export SLURM_CONF=$SLURM_CONF"; exit 0 ;;
  esac
  sleep 0.5
done
echo "$0: the node did not become idle within 60 s (state: ${state:-none}); logs in $dir" >&2
tail -n 20 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
exit 1

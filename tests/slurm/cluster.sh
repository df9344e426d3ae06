#!/bin/bash
# A one-node SLURM cluster on localhost for the slurm test: munged, slurmctld and slurmd, all
# state under DIR, on two free ports of their own (neither a real cluster's daemons nor a
# leftover test cluster are disturbed).
#   tests/slurm/cluster.sh start DIR   prints the export line for SLURM_CONF
#   tests/slurm/cluster.sh stop DIR
# Needs root and Debian's slurm-wlm and munge (`.ci/run` installs them).
set -euo pipefail
action=$1
dir=$(realpath -m "$2")
conf=$dir/slurm.conf

stop() {  # and wait (10 s at most) until they are gone
  pids=()
  for pidfile in "$dir"/slurmd.pid "$dir"/slurmctld.pid "$dir"/munge/munged.pid; do
    [ -f "$pidfile" ] && pids+=("$(cat "$pidfile")")
  done
  [ ${#pids[@]} -gt 0 ] || return 0
  kill "${pids[@]}" 2> /dev/null || true
  for _ in $(seq 50); do
    kill -0 "${pids[@]}" 2> /dev/null || return 0
    sleep 0.2
  done
  return 0
}

case $action in
stop) stop ;;
start)
  mkdir -p "$dir"/state "$dir"/spool "$dir"/munge
  host=$(hostname -s)
  cpus=$(nproc)
  memory=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  listening() { (: > /dev/tcp/127.0.0.1/"$1") 2> /dev/null; }
  port=$((20000 + ($$ % 5000) * 2))
  while listening "$port" || listening $((port + 1)); do port=$((port + 2)); done
  # munge: its own socket and key, so the system's munged (if any) is left alone.
  chown munge:munge "$dir"/munge
  if [ -f /etc/munge/munge.key ]; then
    cp /etc/munge/munge.key "$dir"/munge/munge.key
  else
    mungekey --create --keyfile="$dir"/munge/munge.key
  fi
  chown munge:munge "$dir"/munge/munge.key
  chmod 600 "$dir"/munge/munge.key
  runuser -u munge -- /usr/sbin/munged --socket="$dir"/munge/socket --key-file="$dir"/munge/munge.key \
    --pid-file="$dir"/munge/munged.pid --log-file="$dir"/munge/munged.log --seed-file="$dir"/munge/seed
  cat > "$conf" <<CONF
ClusterName=rbc2dtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$conf
  /usr/sbin/slurmctld -f "$conf"
  /usr/sbin/slurmd -f "$conf"
  for _ in $(seq 60); do
    if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
      echo "export SLURM_CONF=$conf"
      exit 0
    fi
    sleep 1
  done
  echo "cluster.sh: the node did not come up; logs in $dir" >&2
  stop
  exit 1
  ;;
*) echo "usage: cluster.sh start|stop DIR" >&2; exit 2 ;;
esac

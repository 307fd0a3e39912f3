#!/usr/bin/env bash
# A single-node Slurm cluster in one folder, for the `slurm` tests and for trying `sandpile
# submit` by hand:  slurm_test_cluster.sh start DIR  (then export SLURM_CONF=DIR/slurm.conf)
# and  slurm_test_cluster.sh stop DIR . Needs no systemd and no system folders; munged, slurmctld
# and slurmd run as the calling user and every file they write stays in DIR.
# What a cluster on one machine needs, measured with Slurm 22.05 (Debian 12):
# - proctrack/linuxproc: the cgroup default fails every step where the freezer cgroup is not
#   mounted (containers, CI), and srun still exits 0;
# - select/cons_tres with CR_Core, so array tasks share the node; task/none; no accounting;
# - munged refuses a socket folder of mode 700 (755 works; the key stays 600);
# - slurmd's pid file appears after slurmd returns, so start waits for it.
# Slurm's ports are fixed by the config: one such cluster at a time on a machine.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop DIR" >&2
  exit 2
}
[ $# -eq 2 ] || usage
action=$1
dir=$(realpath -m "$2")
ctld_port=${SANDPILE_SLURM_PORT:-46817}
PATH=$PATH:/usr/sbin:/sbin

wait_for_file() {  # FILE SECONDS
  local k
  for ((k = 0; k < $2 * 10; ++k)); do
    [ -s "$1" ] && return 0
    sleep 0.1
  done
  echo "$0: $1 did not appear within $2 s; logs in $dir" >&2
  return 1
}

write_config() {
  local node user
  node=$(hostname -s)
  user=$(id -un)
  cat > "$dir/slurm.conf" <<CONF
ClusterName=sandpiletest
SlurmctldHost=$node
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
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
ReturnToService=2
MinJobAge=300
KillWait=5
SlurmctldTimeout=30
SlurmdTimeout=30
MpiDefault=none
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
}

start() {
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chmod 755 "$dir/munge"
  [ -s "$dir/munge.key" ] || mungekey -c -k "$dir/munge.key"
  chmod 600 "$dir/munge.key"
  munged --socket="$dir/munge/munge.socket" --key-file="$dir/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munged.seed"
  wait_for_file "$dir/munged.pid" 10
  write_config
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -i
  wait_for_file "$dir/slurmctld.pid" 20
  slurmd
  wait_for_file "$dir/slurmd.pid" 20
  local k
  for ((k = 0; k < 200; ++k)); do
    if sinfo -h -o %t 2>/dev/null | grep -q -E '^(idle|mix|alloc)'; then
      echo "$dir/slurm.conf"
      return 0
    fi
    sleep 0.1
  done
  echo "$0: the node did not come up within 20 s; logs in $dir" >&2
  sinfo >&2 || true
  return 1
}

pid_of() {  # PIDFILE: its pid, or nothing
  [ -s "$1" ] && cat "$1" || true
}

running() {  # PIDS...: exit 0 while any of them runs
  local pid
  for pid in "$@"; do
    kill -0 "$pid" 2>/dev/null && return 0
  done
  return 1
}

stop() {
  export SLURM_CONF=$dir/slurm.conf
  # The daemons remove their pid files as they exit, so the pids are read first. Jobs go first:
  # a job step whose controller is gone keeps its slurmstepd waiting for it.
  local daemons=() pid k
  for pid in $(pid_of "$dir/slurmctld.pid") $(pid_of "$dir/slurmd.pid"); do daemons+=("$pid"); done
  local munged
  munged=$(pid_of "$dir/munged.pid")
  if [ -e "$SLURM_CONF" ] && running "${daemons[@]}"; then
    scancel --quiet --user "$(id -un)" 2>/dev/null || true
    for ((k = 0; k < 100; ++k)); do
      # squeue lists pending, running and completing jobs.
      [ -z "$(squeue --noheader --format %i 2>/dev/null)" ] && break
      sleep 0.1
    done
    scontrol shutdown 2>/dev/null || true
  fi
  for ((k = 0; k < 100; ++k)); do
    running "${daemons[@]}" || break
    sleep 0.1
  done
  # Whatever is left of this cluster: its daemons and the step daemons of its spool folder.
  for pid in "${daemons[@]}" $(pgrep -f "^slurmstepd: \[" 2>/dev/null); do
    if [ -e "/proc/$pid" ] && { [[ " ${daemons[*]} " == *" $pid "* ]] ||
      grep -qs "$dir" "/proc/$pid/environ"; }; then
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
  if [ -n "$munged" ]; then
    kill "$munged" 2>/dev/null || true
    for ((k = 0; k < 50; ++k)); do
      running "$munged" || return 0
      sleep 0.1
    done
    kill -KILL "$munged" 2>/dev/null || true
  fi
}

case "$action" in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac

#!/usr/bin/env bash
# Start a single-node SLURM cluster on localhost for the tests: munged, slurmctld and slurmd
# as root, without systemd, with every file (config, key, state, logs, PIDs) in one directory.
# Usage: tests/slurm/start.sh [STATE_DIR]   (default /tmp/vtu-slurm; needs root)
# /etc/slurm/slurm.conf becomes a symlink to STATE_DIR/slurm.conf: job steps inside a job
# (srun, run by the executor plugin after it clears SLURM_* variables) find the config only
# there. An existing real /etc/slurm/slurm.conf is never replaced: the script stops instead.
# Stop with tests/slurm/stop.sh STATE_DIR (removes the symlink too).
# Set VTU_SLURM_SKIP_INSTALL=1 to skip the apt-get step when the packages are installed.
set -euo pipefail

STATE=${1:-/tmp/vtu-slurm}
PACKAGES=(slurmctld slurmd slurm-client munge)
SYSTEM_CONF=/etc/slurm/slurm.conf
WAIT_SECONDS=${VTU_SLURM_WAIT_SECONDS:-120}

installed_count() {
  dpkg-query -W -f='${Status}\n' "${PACKAGES[@]}" 2>/dev/null | grep -c 'install ok installed'
}

install_packages() {
  [ "${VTU_SLURM_SKIP_INSTALL:-0}" = 1 ] && return
  [ "$(installed_count)" -eq ${#PACKAGES[@]} ] && return
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${PACKAGES[@]}"
}

# Real memory in MB as slurmd sees it, minus a margin so slurmd never finds less than configured.
real_memory_mb() {
  awk '/^MemTotal:/ {printf "%d", $2 / 1024 * 0.95}' /proc/meminfo
}

write_munge_key() {
  dd if=/dev/urandom of="$STATE/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$STATE/munge.key"
}

write_slurm_conf() {
  local host cpus
  host=$(hostname -s)
  cpus=$(nproc)
  cat > "$STATE/slurm.conf" <<CONF
ClusterName=vtu
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$STATE/munge.socket
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
# finished jobs stay visible to squeue (the workflow's status command) for this long
MinJobAge=600
SlurmctldPort=${VTU_SLURMCTLD_PORT:-6817}
SlurmdPort=${VTU_SLURMD_PORT:-6818}
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$(real_memory_mb) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
}

link_system_conf() {
  if [ -e "$SYSTEM_CONF" ] && ! [ -L "$SYSTEM_CONF" ]; then
    echo "slurm: $SYSTEM_CONF is a real config; not replacing it" >&2
    return 1
  fi
  mkdir -p "$(dirname "$SYSTEM_CONF")"
  ln -sfn "$STATE/slurm.conf" "$SYSTEM_CONF"
}

start_daemons() {
  munged --force --key-file="$STATE/munge.key" --socket="$STATE/munge.socket" \
    --pid-file="$STATE/munged.pid" --log-file="$STATE/munged.log" --seed-file="$STATE/munged.seed"
  slurmctld -f "$STATE/slurm.conf" -i
  slurmd -f "$STATE/slurm.conf"
}

wait_for_idle_node() {
  local deadline=$((SECONDS + WAIT_SECONDS))
  until sinfo --noheader --states=idle --format=%n 2>/dev/null | grep -q .; do
    if [ $SECONDS -ge $deadline ]; then
      echo "slurm: node not idle after ${WAIT_SECONDS}s" >&2
      sinfo -N -l >&2 || true
      tail -n 20 "$STATE"/*.log >&2 || true
      return 1
    fi
    sleep 1
  done
}

main() {
  [ "$(id -u)" = 0 ] || { echo "slurm: start.sh must run as root" >&2; exit 1; }
  install_packages
  if [ -e "$STATE/slurmctld.pid" ]; then
    echo "slurm: $STATE already holds a running cluster; stop it first" >&2
    exit 1
  fi
  mkdir -p "$STATE/ctld" "$STATE/slurmd"
  chmod 0700 "$STATE"
  write_munge_key
  write_slurm_conf
  link_system_conf
  start_daemons
  wait_for_idle_node
  echo "slurm: node $(hostname -s) idle, config $SYSTEM_CONF -> $STATE/slurm.conf"
}

main

#!/usr/bin/env bash
# Stop the daemons tests/slurm/start.sh started in STATE_DIR, each by the PID it recorded.
# Usage: tests/slurm/stop.sh [STATE_DIR]   (default /tmp/vtu-slurm). Leaves the logs in place;
# removes /etc/slurm/slurm.conf only if it is start.sh's symlink into STATE_DIR.
set -uo pipefail

STATE=${1:-/tmp/vtu-slurm}
SYSTEM_CONF=/etc/slurm/slurm.conf

stop_by_pid_file() {
  local pid_file=$1 pid
  [ -s "$pid_file" ] || return 0
  pid=$(cat "$pid_file")
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid"
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -0 "$pid" 2>/dev/null && kill -KILL "$pid"
  fi
  rm -f "$pid_file"
}

# slurmd first (it talks to slurmctld), munged last (both authenticate through it)
for daemon in slurmd slurmctld munged; do
  stop_by_pid_file "$STATE/$daemon.pid"
done

if [ "$(readlink "$SYSTEM_CONF" 2>/dev/null)" = "$STATE/slurm.conf" ]; then
  rm -f "$SYSTEM_CONF"
fi

#!/usr/bin/env bash
# Stops the one-node cluster that start_local_slurm.sh brought up in DIR: cancels its jobs,
# then stops slurmd, slurmctld and munged by their pid files in DIR and waits for each to end
# (SIGKILL after 10 s). A daemon that is not running is skipped, so it is safe to call twice
# or after a failed start. Usage: stop_local_slurm.sh DIR
set -uo pipefail

[ $# -eq 1 ] || { echo "usage: $0 DIR" >&2; exit 2; }
[ -d "$1" ] || exit 0
dir=$(cd "$1" && pwd)

if [ -f "$dir/slurm.conf" ] && [ -f "$dir/run/slurmctld.pid" ]; then
  SLURM_CONF="$dir/slurm.conf" timeout 5 scancel --full --quiet --user=root 2>/dev/null || true
fi

# running: its /proc entry there and not a zombie (a container's init may not reap a daemon)
alive() {
  local stat
  stat=$(cat "/proc/$1/stat" 2>/dev/null) || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

stop_pid_file() {  # stop_pid_file FILE NAME
  local file=$1 name=$2 pid
  [ -f "$file" ] || return 0
  pid=$(cat "$file" 2>/dev/null || true)
  case $pid in '' | *[!0-9]*) rm -f "$file"; return 0 ;; esac
  # only a process of that name: a pid file left by a crash may name a reused pid
  if [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$name" ]; then
    kill -TERM "$pid" 2>/dev/null || true
    for _ in $(seq 100); do
      alive "$pid" || break
      sleep 0.1
    done
    if alive "$pid"; then
      echo "$0: $name ($pid) did not stop in 10 s: killed" >&2
      kill -KILL "$pid" 2>/dev/null || true
    fi
  fi
  rm -f "$file"
}

stop_pid_file "$dir/run/slurmd.pid" slurmd
stop_pid_file "$dir/run/slurmctld.pid" slurmctld
stop_pid_file "$dir/run/munged.pid" munged
exit 0

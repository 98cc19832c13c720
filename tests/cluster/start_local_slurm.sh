#!/usr/bin/env bash
# Brings up a one-node Slurm cluster in DIR, without systemd (docs/design.md section 7.1,
# "Running on a cluster"): a munged of its own (its key, socket, pid and log in
# DIR, so a system munged is left alone), then slurmctld and slurmd with DIR/slurm.conf, every
# port non-default and every pid, log, spool and state path inside DIR. Waits until sinfo
# shows the node idle, then prints the line to paste on stdout:
#
#   export SLURM_CONF=DIR/slurm.conf
#
# Usage: start_local_slurm.sh DIR [TIMEOUT_S]   (TIMEOUT_S: how long to wait, default 30)
# Stop it with stop_local_slurm.sh DIR. Needs root (SlurmUser=root), as in CI's containers.
# Exit codes: 0 up; 1 it did not come up (the daemons' logs are shown); 2 usage, or Slurm or
# munge is not installed.
set -euo pipefail

usage() { echo "usage: $0 DIR [TIMEOUT_S]" >&2; exit 2; }
[ $# -ge 1 ] && [ $# -le 2 ] || usage
timeout_s=${2:-30}
for tool in munged mungekey slurmctld slurmd sinfo; do
  command -v "$tool" >/dev/null ||
    { echo "$0: $tool not found (apt-get install slurm-wlm munge)" >&2; exit 2; }
done
[ "$(id -u)" -eq 0 ] || { echo "$0: needs root (the daemons run as SlurmUser=root)" >&2; exit 2; }

mkdir -p "$1"
dir=$(cd "$1" && pwd)
chmod 700 "$dir"
mkdir -p "$dir/munge" "$dir/log" "$dir/spool" "$dir/state" "$dir/run" "$dir/tmp"
chmod 700 "$dir/munge"

log_tails() {
  for f in "$dir"/log/*.log; do
    [ -f "$f" ] || continue
    echo "--- last lines of $f" >&2
    tail -n 20 "$f" >&2
  done
}
fail() {  # says why, shows the logs, and stops what did start
  echo "$0: $*" >&2
  log_tails
  "$(dirname "$0")/stop_local_slurm.sh" "$dir" || true
  exit 1
}

# two free TCP ports, one for slurmctld and one for slurmd
free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])' 2>/dev/null || echo $((20000 + RANDOM % 20000))
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done

# munge: a key of its own
socket="$dir/munge/munge.socket"
if [ ! -f "$dir/munge/munge.key" ]; then
  mungekey --create --keyfile="$dir/munge/munge.key" 2>"$dir/log/mungekey.log" ||
    fail "mungekey could not create $dir/munge/munge.key"
fi
chmod 600 "$dir/munge/munge.key"
munged --force --socket="$socket" --key-file="$dir/munge/munge.key" \
  --pid-file="$dir/run/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$dir/munge/munged.seed" || fail "munged did not start"
munge --socket="$socket" -n | unmunge --socket="$socket" >/dev/null \
  || fail "munge -n | unmunge failed on $socket"

host=$(hostname -s)
cpus=$(nproc)
conf="$dir/slurm.conf"
cat >"$conf" <<CONF
# One-node cluster of tests/cluster/start_local_slurm.sh (docs/design.md section 7.1)
ClusterName=acrllocal
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
# array tasks start as soon as cores free up (the default waits up to 3 s between batches)
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MailProg=/bin/true
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmdSpoolDir=$dir/spool
StateSaveLocation=$dir/state
TmpFS=$dir/tmp
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=2000 State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"

slurmctld -f "$conf" || fail "slurmctld did not start"
slurmd -f "$conf" || fail "slurmd did not start"

deadline=$((SECONDS + timeout_s))
state=""
while [ $SECONDS -lt $deadline ]; do
  state=$(sinfo -h -N -n "$host" -o '%t' 2>/dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] ||
  fail "the node $host is not idle after ${timeout_s} s (sinfo says '${state:-nothing}')"
echo "$0: the one-node cluster is up in $dir (node $host, $cpus CPUs)" >&2
echo "export SLURM_CONF=$conf"

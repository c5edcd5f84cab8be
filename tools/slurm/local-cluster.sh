#!/usr/bin/env bash
# A one-node Slurm cluster in a folder of its own, for trying the batch scripts beside this
# one without a real cluster (and for the tests): munged and slurmctld and slurmd from
# Debian's munge and slurm-wlm, with their keys, sockets, state and logs all under DIR.
#
#   tools/slurm/local-cluster.sh start DIR    starts it; then: export SLURM_CONF=DIR/slurm.conf
#   tools/slurm/local-cluster.sh stop DIR     stops it
#
# `start` waits until the node takes jobs, and fails (exit 1), saying why, if it does not.
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
action=$1
dir=$(mkdir -p "$2" && cd "$2" && pwd)

fail() {
  echo "local-cluster: $*" >&2
  for log in "$dir"/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [ -s "$log" ] && { echo "--- last lines of $log:" >&2; tail -n 15 "$log" >&2; }
  done
  exit 1
}

stop() {
  for pidfile in "$dir"/slurmd.pid "$dir"/slurmctld.pid; do
    [ -s "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  for pidfile in "$dir"/slurmd.pid "$dir"/slurmctld.pid; do
    [ -s "$pidfile" ] && kill -9 "$(cat "$pidfile")" 2>/dev/null || true
    rm -f "$pidfile"
  done
  [ -S "$dir/munge.socket" ] && munged --socket="$dir/munge.socket" --stop >/dev/null 2>&1 || true
  rm -f "$dir/munged.pid"
}

case "$action" in
  stop) stop; exit 0 ;;
  start) ;;
  *) usage ;;
esac

for program in munged mungekey slurmctld slurmd sinfo; do
  command -v "$program" >/dev/null || PATH=$PATH:/usr/sbin command -v "$program" >/dev/null ||
    fail "$program is not installed (Debian: apt-get install munge slurm-wlm)"
done
export PATH=$PATH:/usr/sbin

# A free pair of TCP ports for the controller and the node.
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])' 2>/dev/null || echo $((20000 + RANDOM % 20000)))
node=$(hostname -s)
cpus=$(nproc)
user=$(id -un)
mkdir -p "$dir/spool" "$dir/state" "$dir/munge"
chmod 700 "$dir/munge"

# munge: its own key and socket; it refuses a key others can read.
[ -s "$dir/munge/munge.key" ] || mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
munged --force --socket="$dir/munge.socket" --key-file="$dir/munge/munge.key" --log-file="$dir/munged.log" \
  --pid-file="$dir/munged.pid" --seed-file="$dir/munge/munged.seed" ||
  fail "munged did not start"

cat > "$dir/slurm.conf" <<CONF
ClusterName=factstudio-local
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
KillWait=5
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=local Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf

slurmctld -c -f "$dir/slurm.conf" || fail "slurmctld did not start"
slurmd -f "$dir/slurm.conf" || fail "slurmd did not start"

for _ in $(seq 1 60); do
  state=$(sinfo -h -N -o '%t' 2>/dev/null | head -n 1 || true)
  case "$state" in
    idle|mix|alloc) echo "local-cluster: node $node is $state; export SLURM_CONF=$dir/slurm.conf"; exit 0 ;;
  esac
  sleep 1
done
fail "the node did not come up within 60 s (its state: ${state:-none})"

# A real single-node Slurm cluster for tests (docs: ../shared/reference/slurm.md's recipe):
# munged, slurmctld and slurmd on localhost with their config, state, logs and pid files in a
# fresh directory, stopped by the PIDs in their pid files, never by name. Sourced by bash.
#   slurm_start DIR   0: the node is idle; 77: Slurm cannot start here (the reason on stdout)
#   slurm_stop        stops the daemons started, newest first

slurm_dir=""

# Waits up to $2 tenths of a second for process $1 to exit.
slurm_wait_exit() {
  for _ in $(seq 1 "$2"); do kill -0 "$1" 2>/dev/null || return 0; sleep 0.1; done
  return 1
}

slurm_stop() {
  [ -n "$slurm_dir" ] || return 0
  for daemon in slurmd slurmctld munged; do
    pid_file="$slurm_dir/run/$daemon.pid"
    [ -s "$pid_file" ] || continue
    pid=$(cat "$pid_file")
    kill "$pid" 2>/dev/null && slurm_wait_exit "$pid" 100
  done
}

# The node line of `slurmd -C` (its real CPU and memory layout), reached at 127.0.0.1 so no
# name resolution is needed.
slurm_node_line() {
  echo "$(slurmd -C | head -1) NodeAddr=127.0.0.1"
}

slurm_write_conf() {
  local d=$1 host=$2 node=$3
  cat >"$d/etc/slurm.conf" <<CONF
ClusterName=lageaci
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmctldPort=6817
SlurmdPort=6818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/run/munge.sock,cred_expire=10
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=1,sched_interval=2
MailProg=/bin/true
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
JobRequeue=1
ReturnToService=2
MinJobAge=300
KillWait=5
$node State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
}

slurm_start() {
  local d=$1
  [ "$(id -u)" -eq 0 ] || { echo "not root: slurmctld and slurmd need root here"; return 77; }
  for tool in mungekey munged slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
    command -v "$tool" >/dev/null ||
      { echo "no $tool on PATH (apt-get install slurm-wlm munge)"; return 77; }
  done
  mkdir -p "$d"/etc "$d"/state "$d"/spool "$d"/log "$d"/munge "$d"/run
  chmod 700 "$d/munge"
  chmod 755 "$d" "$d/run"  # munged's socket directory needs o+x
  slurm_dir=$d
  mungekey --create --keyfile="$d/munge/munge.key" >/dev/null 2>&1 ||
    { echo "mungekey failed"; return 77; }
  munged --socket="$d/run/munge.sock" --key-file="$d/munge/munge.key" \
    --log-file="$d/log/munged.log" --pid-file="$d/run/munged.pid" \
    --seed-file="$d/munge/munged.seed" || { echo "munged did not start"; return 77; }
  slurm_write_conf "$d" "$(hostname -s)" "$(slurm_node_line)"
  export SLURM_CONF="$d/etc/slurm.conf"
  slurmctld || { echo "slurmctld did not start: $(tail -3 "$d/log/slurmctld.log")"; return 77; }
  slurmd || { echo "slurmd did not start: $(tail -3 "$d/log/slurmd.log")"; return 77; }
  for _ in $(seq 1 300); do
    sinfo -h -o %T 2>/dev/null | grep -q '^idle' && return 0
    sleep 0.1
  done
  echo "the node did not become idle in 30 s: $(tail -3 "$d/log/slurmctld.log")"
  return 77
}

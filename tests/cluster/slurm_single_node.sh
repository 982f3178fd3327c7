#!/usr/bin/env bash
# Prove the workflow on a real SLURM: as root on a Debian machine, install slurm-wlm and munge,
# start slurmctld and slurmd as a one-node cluster on this machine, run the default workflow
# through snakemake-executor-plugin-slurm (profiles/slurm) to the end, check that its JSON and
# PLY artefacts equal those of a local run (fame compare), and stop the daemons.
#
#   tests/cluster/slurm_single_node.sh [--local DIR]
#
# --local DIR compares with the results of a local run already made in DIR (a checkout of the
# same commit, run with `snakemake --cores 2`) instead of making one. Wall times of both runs
# are printed. Needs the project installed with its cluster extra (pip install -e '.[cluster]').
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
local_dir=""
if [ "${1:-}" = "--local" ]; then local_dir="$(cd "$2" && pwd)"; fi
[ "$(id -u)" = 0 ] || { echo "run as root (it installs and starts the SLURM daemons)"; exit 2; }
export VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
  apt-get install -y -q slurm-wlm munge >/dev/null \
    || { apt-get update -q >/dev/null && apt-get install -y -q slurm-wlm munge >/dev/null; }
fi
python -c "import snakemake_executor_plugin_slurm" 2>/dev/null \
  || pip install -q -e "$here[cluster]"

work="$(mktemp -d /tmp/fame-slurm.XXXXXX)"
conf="$work/etc"
mkdir -p "$conf" /run/munge /run/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm
chown munge:munge /run/munge /var/log/munge /var/lib/munge
chown slurm:slurm /var/spool/slurmctld /var/log/slurm
host="$(hostname -s)"
memory=$(( $(free -m | awk '/^Mem:/ {print $7}') * 9 / 10 ))
cpus="$(nproc)"
cat > "$conf/slurm.conf" <<CONF
ClusterName=fame
SlurmctldHost=$host
AuthType=auth/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
ReturnToService=2
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
SlurmctldPidFile=/run/slurm/slurmctld.pid
SlurmdPidFile=/run/slurm/slurmd.pid
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
# The jobs' own srun reads the default place, /etc/slurm/slurm.conf: put it there for the
# run, and give back any that was there before.
mkdir -p /etc/slurm
if [ -e /etc/slurm/slurm.conf ]; then mv /etc/slurm/slurm.conf "$conf/slurm.conf.before"; fi
cp "$conf/slurm.conf" /etc/slurm/slurm.conf
export SLURM_CONF=/etc/slurm/slurm.conf

pids=()
stop() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  wait 2>/dev/null || true
  if [ "${started_munge:-0}" = 1 ]; then pkill -x munged || true; fi
  rm -f /etc/slurm/slurm.conf
  if [ -e "$conf/slurm.conf.before" ]; then mv "$conf/slurm.conf.before" /etc/slurm/slurm.conf; fi
  echo "stopped the SLURM daemons"
}
trap stop EXIT
started_munge=0
if ! pgrep -x munged >/dev/null; then
  su -s /bin/sh munge -c /usr/sbin/munged && started_munge=1
fi
slurmctld -D -f "$SLURM_CONF" > "$work/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -f "$SLURM_CONF" > "$work/slurmd.out" 2>&1 & pids+=($!)
for _ in $(seq 60); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo -h -o "%P %t %c CPUs %m MB" | grep -q idle || { echo "the node did not come up"; cat "$work"/*.out; exit 1; }
echo "SLURM up: $(sinfo -h -o '%P %t %c CPUs %m MB')"

checkout() {  # a copy of the working tree's tracked and new files, without results
  mkdir -p "$1"
  (cd "$here" && git ls-files -co --exclude-standard -z | xargs -0 cp --parents -t "$1")
}
cluster_dir="$work/cluster"
checkout "$cluster_dir"
if [ -z "$local_dir" ]; then
  local_dir="$work/local"
  checkout "$local_dir"
  start=$(date +%s)
  (cd "$local_dir" && PYTHONPATH="$local_dir" snakemake --cores 2 > "$work/local.log" 2>&1)
  echo "local run: $(( $(date +%s) - start )) s"
fi
start=$(date +%s)
(cd "$cluster_dir" && PYTHONPATH="$cluster_dir" snakemake --profile profiles/slurm \
   --slurm-status-command squeue --slurm-init-seconds-before-status-checks 5 \
   > "$work/cluster.log" 2>&1) || { tail -40 "$work/cluster.log"; exit 1; }
echo "SLURM run: $(( $(date +%s) - start )) s ($(grep -c 'has been submitted with SLURM jobid' "$work/cluster.log" || true) jobs submitted; log $work/cluster.log)"
PYTHONPATH="$cluster_dir" python -m fame.cli compare "$local_dir/results" "$cluster_dir/results"

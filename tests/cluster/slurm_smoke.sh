#!/usr/bin/env bash
# A real SLURM run of a slice of the smoke workflow: installs Slurm, munge and MariaDB (for
# slurmdbd, which sacct reads) from the machine's package manager, starts mariadbd, munged,
# slurmdbd, slurmctld and slurmd for one local node,
# runs the workflow through the SLURM executor with workflow/profiles/slurm, checks with
# sacct that every job completed, runs the same config locally, compares the tables, and
# stops the daemons it started, by their process ids. Run from the repository root, as
# root (`bash tests/cluster/slurm_smoke.sh`; .ci/run runs it as its own step).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
PY=${PY:-$ROOT/.venv/bin/python}
SMK=${SMK:-$ROOT/.venv/bin/snakemake}
T0=$(date +%s)

need=()
command -v slurmctld >/dev/null || need+=(slurm-wlm)
command -v munged >/dev/null || need+=(munge)
command -v slurmdbd >/dev/null || need+=(slurmdbd)
command -v mariadbd >/dev/null || need+=(mariadb-server)
if [ ${#need[@]} -gt 0 ]; then
  echo "installing ${need[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${need[@]}" >/dev/null
fi
"$PY" -m pip install -q "snakemake-executor-plugin-slurm>=1.0"

WORK=$(mktemp -d /tmp/sph-slurm.XXXXXX)
chmod 755 "$WORK"
mkdir -p "$WORK"/{state,spool,log,munge,db}
HOST=$(hostname -s)
CPUS=$(nproc)
MEM=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
# jobs' own srun calls read /etc/slurm/slurm.conf: link ours there, and put back what was
# there before on exit
export SLURM_CONF=/etc/slurm/slurm.conf
mkdir -p /etc/slurm /run/munge
for f in slurm.conf slurmdbd.conf; do
  if [ -e "/etc/slurm/$f" ] || [ -L "/etc/slurm/$f" ]; then mv "/etc/slurm/$f" "$WORK/$f.before"; fi
done
ln -s "$WORK/slurm.conf" /etc/slurm/slurm.conf
ln -s "$WORK/slurmdbd.conf" /etc/slurm/slurmdbd.conf
cat > "$WORK/slurm.conf" <<CONF
ClusterName=sphci
SlurmctldHost=$HOST
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$WORK/state
SlurmdSpoolDir=$WORK/spool
SlurmctldPidFile=$WORK/slurmctld.pid
SlurmdPidFile=$WORK/slurmd.pid
SlurmctldLogFile=$WORK/log/slurmctld.log
SlurmdLogFile=$WORK/log/slurmd.log
SlurmctldPort=6817
SlurmdPort=6818
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
ReturnToService=2
MinJobAge=3600
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
AccountingStoragePort=6819
JobAcctGatherType=jobacct_gather/linux
JobCompType=jobcomp/none
NodeName=$HOST CPUs=$CPUS RealMemory=$MEM State=UNKNOWN
PartitionName=debug Nodes=$HOST Default=YES MaxTime=INFINITE State=UP
CONF
cat > "$WORK/slurmdbd.conf" <<CONF
AuthType=auth/munge
DbdHost=localhost
DbdPort=6819
SlurmUser=root
StorageType=accounting_storage/mysql
StorageHost=127.0.0.1
StoragePort=3307
StorageUser=root
StorageLoc=slurm_acct_db
PidFile=$WORK/slurmdbd.pid
LogFile=$WORK/log/slurmdbd.log
CONF
chmod 600 "$WORK/slurmdbd.conf"

cleanup() {
  for d in slurmd slurmctld slurmdbd munged mariadbd; do
    pidfile="$WORK/$d.pid"
    if [ -s "$pidfile" ]; then
      pid=$(cat "$pidfile")
      kill "$pid" 2>/dev/null || true
      for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    fi
  done
  for f in slurm.conf slurmdbd.conf; do
    rm -f "/etc/slurm/$f"
    if [ -e "$WORK/$f.before" ] || [ -L "$WORK/$f.before" ]; then mv "$WORK/$f.before" "/etc/slurm/$f"; fi
  done
}
trap cleanup EXIT

# MariaDB for slurmdbd: a private data folder, port 3307 on the loopback only
mariadb-install-db --no-defaults --datadir="$WORK/db" --user=root \
  --auth-root-authentication-method=normal --skip-test-db > "$WORK/log/dbinit.log" 2>&1
mariadbd --no-defaults --datadir="$WORK/db" --user=root --socket="$WORK/mysql.sock" \
  --pid-file="$WORK/mariadbd.pid" --bind-address=127.0.0.1 --port=3307 \
  --log-error="$WORK/log/mariadb.log" > /dev/null 2>&1 &
for _ in $(seq 60); do
  mariadb --no-defaults -S "$WORK/mysql.sock" -uroot -e "select 1" >/dev/null 2>&1 && break
  sleep 1
done

# munge: its own key, on the default socket (the Slurm clients look there)
dd if=/dev/urandom bs=1 count=1024 of="$WORK/munge/munge.key" status=none
chmod 400 "$WORK/munge/munge.key"
munged --force --key-file="$WORK/munge/munge.key" --pid-file="$WORK/munged.pid" \
  --log-file="$WORK/log/munged.log" --seed-file="$WORK/munge/seed"
slurmdbd
for _ in $(seq 60); do sacctmgr -n list cluster >/dev/null 2>&1 && break; sleep 1; done
sacctmgr -i add cluster sphci >/dev/null
slurmctld
slurmd
for _ in $(seq 60); do
  sinfo -h -o %T 2>/dev/null | grep -q idle && break
  sleep 1
done
sinfo
sinfo -h -o %T | grep -q idle || { echo "slurmd did not come up"; cat "$WORK"/log/*.log; exit 1; }

CFG=tests/cluster/config.yaml
rm -rf results/cluster_ci results/cluster_ci_local
# through SLURM: the profile, with this machine's partition and no account
# (a 2-CPU node: simulate gets 2 threads, not the profile's 16)
"$SMK" all --workflow-profile workflow/profiles/slurm --configfile "$CFG" \
  --default-resources slurm_partition=debug runtime=30 mem_mb=2000 cpus_per_task=1 \
  --set-threads simulate=2 compile_numba=1 \
  --set-resources simulate:cpus_per_task=2 simulate:mem_mb=4000 simulate:runtime=30 \
  --slurm-no-account --jobs 2 --latency-wait 10 > "$WORK/log/snakemake.log" 2>&1 \
  || { tail -40 "$WORK/log/snakemake.log"; exit 1; }
grep -c "submitted with SLURM jobid" "$WORK/log/snakemake.log" | sed 's/^/jobs submitted to slurmctld: /' 
# the same config locally
"$SMK" all --cores 2 --configfile "$CFG" \
  --config results=results/cluster_ci_local >/dev/null 2>&1

"$PY" tests/cluster/check_slurm.py "$WORK/log/snakemake.log" results/cluster_ci results/cluster_ci_local
echo "SLURM step: $(( $(date +%s) - T0 )) s wall"

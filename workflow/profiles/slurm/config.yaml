# SLURM through Snakemake's executor plugin (docs/workflow.md, a cluster):
#   pip install -e ".[cluster]"      (snakemake-executor-plugin-slurm)
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/cluster.yaml
# What to set for your cluster, here or on the command line:
#   slurm_partition, slurm_account  your partition and account (--slurm-no-account where
#                                   the cluster takes jobs without one)
#   set-resources: simulate         cores, memory and runtime of one simulation; the finest
#                                   runs of config/cluster.yaml need about 2-6 h on 16 cores
#   set-threads: simulate           the Numba threads (keep it equal to cpus_per_task)
#   jobs                            how many jobs may wait in the queue at once
# tests/cluster/slurm_smoke.sh runs this profile on a local one-node cluster, with the
# resources of a 2-CPU node given on its command line.
executor: slurm
jobs: 50
latency-wait: 60
keep-going: true
rerun-incomplete: true
default-resources:
  slurm_partition: "compute"
  slurm_account: ""
  runtime: 30          # minutes
  mem_mb: 4000
  cpus_per_task: 1
set-threads:
  simulate: 16
  compile_numba: 1
set-resources:
  simulate:
    runtime: 720       # minutes
    mem_mb: 16000
    cpus_per_task: 16

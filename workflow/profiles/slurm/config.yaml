# SLURM through Snakemake's executor plugin:
#   pip install -e ".[cluster]"      (snakemake-executor-plugin-slurm)
#   snakemake --workflow-profile workflow/profiles/slurm --configfile config/cluster.yaml
# Set your partition and account below (or with --default-resources on the command line).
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
    runtime: 720       # minutes; the finest runs of config/cluster.yaml need about 2-6 h on 16 cores
    mem_mb: 16000
    cpus_per_task: 16

# Snakemake profile for a Slurm cluster (snakemake-executor-plugin-slurm, pinned in
# requirements.lock):  snakemake --profile profiles/slurm [TARGETS]
#
# Each rule declares `threads` and `resources: mem_mb, runtime` (minutes); the plugin maps them
# to sbatch --cpus-per-task, --mem and --time. Rules that declare nothing get the defaults below.
# On a real cluster add your account and partition, here or on the command line:
#   --default-resources slurm_account=ACCOUNT slurm_partition=PARTITION
# (or --slurm-no-account where accounts are not used, as on the local test cluster).
executor: slurm
jobs: 200
latency-wait: 60
rerun-incomplete: true
default-resources:
  mem_mb: 2000
  runtime: 30
# Status by squeue: works without slurmdbd (where sacct fails); sacct is the plugin's default
# and is better where accounting runs: delete these two lines there.
slurm-status-command: squeue
slurm-init-seconds-before-status-checks: 5

# Run FAME on a SLURM cluster: snakemake --profile profiles/slurm
# (pip install -e '.[cluster]' installs snakemake-executor-plugin-slurm).
# Every rule declares mem_mb and runtime (minutes); cheap bookkeeping rules are local rules
# that run where snakemake runs. Add your site's account and partition here or on the command
# line, e.g. --default-resources slurm_account=ACC slurm_partition=PART.
executor: slurm
jobs: 64
latency-wait: 60
scheduler: greedy
default-resources:
  mem_mb: 1000
  runtime: 30

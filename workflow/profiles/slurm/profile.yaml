# SLURM cluster: `snakemake --profile workflow/profiles/slurm [--configfile config/paper.yaml]`
# (snakemake-executor-plugin-slurm). Per-rule resources: simulate takes threads
# (-> --cpus-per-task) and mem_mb from the config's `simulate` section and a runtime (minutes)
# estimated per case from its size (sphcore.study.transom.runtime_minutes); the light rules
# get the values below. Site settings come from the environment (unset: SLURM's defaults):
#   export TRANSOM_SLURM_PARTITION=compute TRANSOM_SLURM_ACCOUNT=myproject
# Job status: the executor plugin asks sacct (needs SLURM accounting, slurmdbd); a cluster
# without it needs `--slurm-status-command squeue` and MinJobAge >= 120 s in its slurm.conf.
executor: slurm
jobs: 50
keep-going: true            # a failed case keeps its log; the other cases go on
rerun-incomplete: true
printshellcmds: true
latency-wait: 60
default-resources:
  mem_mb: 2000
  runtime: 15
  slurm_partition: "__import__('os').environ.get('TRANSOM_SLURM_PARTITION', '')"
  slurm_account: "__import__('os').environ.get('TRANSOM_SLURM_ACCOUNT', '')"
retries: 3                  # a job killed at its time limit resumes from its checkpoint
set-resources:
  simulate:                 # SIGTERM 5 min before the time limit: the solver checkpoints and
    slurm_extra: "'--signal=TERM@300'"   # exits 143; the retry resumes (--resume). The rule
                            # adds these 5 min to its runtime (SIGTERM_LEAD_MIN, simulate.smk)
  extract_surface:          # paper cases: ~300k gauge samples and a 580k-particle snapshot
    mem_mb: 6000
    runtime: 30

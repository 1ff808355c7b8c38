# One SPH run per case. The CLI sets numba's threads from --threads (numba ignores
# OMP_NUM_THREADS); it writes OUT.h5 atomically (and OUT.xdmf) and exits non-zero on failure,
# leaving its log. Runtime (minutes, SLURM) is estimated from the case's size, and so is the
# priority: the largest runs start first (sphcore.study.cost.start_priority).
# Long runs: checkpoints go to results/<study>/runs/{case}.h5.work/ (not an output; removed by the solver
# after success) every simulate.checkpoint_minutes; `--resume` makes a retry (profiles set
# `retries`) continue from the newest one, and SIGTERM (SLURM's --signal before the time limit)
# writes one before the job ends. Snakemake deletes the log before each attempt, so it holds
# the last attempt (which says where it resumed from); under SLURM each attempt's job log stays
# in .snakemake/slurm_logs/rule_simulate/{case}/ (the solver's exit status is in it).
# The SLURM profile asks for that SIGTERM SIGTERM_LEAD_MIN minutes before the time limit
# (--signal=TERM@300): the request is the estimate plus the lead. Without it, a job asking for
# no more than the lead (the smoke cases' 5 min) got its SIGTERM within a minute of starting,
# on every attempt, and only jobs shorter than that finished.
SIGTERM_LEAD_MIN = 5


rule simulate:
    input:
        case=f"{R}/cases/{{case}}.yaml",
    output:
        run=f"{R}/runs/{{case}}.h5",
    log:
        f"{R}/logs/simulate/{{case}}.log",
    benchmark:
        f"{R}/benchmarks/simulate/{{case}}.tsv"
    threads: config["simulate"]["threads"]
    priority: lambda wc: cost.start_priority(ALL_CASES[wc.case])
    resources:
        mem_mb=config["simulate"]["mem_mb"],
        runtime=lambda wc, threads: cost.runtime_minutes(
            ALL_CASES[wc.case], config["simulate"]["planning_rate"], threads,
            config["simulate"]["runtime_safety_factor"], config["simulate"]["min_runtime_min"])
        + SIGTERM_LEAD_MIN,
    params:
        solver=SOLVER,
        checkpoint_minutes=config["simulate"].get("checkpoint_minutes", 20),
    shell:
        "exec {params.solver} run {input.case} -o {output.run} --threads {threads} --progress log"
        " --resume --checkpoint-minutes {params.checkpoint_minutes} >> {log} 2>&1"

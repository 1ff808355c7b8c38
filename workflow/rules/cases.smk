# Froude number -> sphcore case file (+ the derived numbers the analysis reads); also the
# still-water run of each resolution (STILL_CASES: the gauge's noise floor).
# params.spec holds only this case's part of the config: adding a Froude number to a list
# changes no other case's params, so only the new chain runs. Its priority is its run's
# (workflow/rules/simulate.smk): the largest case's file is written first, and its run starts.
# A flume case with a precursor (config flume.precursor_draft_over_dx) is written warm from the
# precursor's run (sphcore.study.warm): its inputs are that run and its plan.
rule make_case:
    priority: lambda wc: cost.start_priority(ALL_CASES[wc.case])
    input:
        unpack(lambda wc: warm.precursor_inputs(R, ALL_CASES[wc.case])),
    output:
        case=f"{R}/cases/{{case}}.yaml",
        plan=f"{R}/cases/{{case}}.plan.json",
    params:
        spec=lambda wc: ALL_CASES[wc.case],
    script:
        "../scripts/make_case.py"

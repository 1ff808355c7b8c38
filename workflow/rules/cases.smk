# Froude number -> sphcore case file (+ the derived numbers the analysis reads); also the
# still-water run of each resolution (STILL_CASES: the gauge's noise floor).
# params.spec holds only this case's part of the config: adding a Froude number to a list
# changes no other case's params, so only the new chain runs. Its priority is its run's
# (workflow/rules/simulate.smk): the largest case's file is written first, and its run starts.
rule make_case:
    priority: lambda wc: transom.start_priority(ALL_CASES[wc.case])
    output:
        case=f"{R}/cases/{{case}}.yaml",
        plan=f"{R}/cases/{{case}}.plan.json",
    params:
        spec=lambda wc: ALL_CASES[wc.case],
    script:
        "../scripts/make_case.py"

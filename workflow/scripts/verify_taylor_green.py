"""Taylor-Green vortex: the run's /diagnostics as the decay series (t, kinetic energy, max speed);
an empty series when the run failed (its comparison reports the failure)."""
import pandas as pd

from sphcore.study import verification

if verification.failed_runs(dict(snakemake.input.items())):
    pd.DataFrame(columns=["t_s", "kinetic_energy_J_per_m", "max_speed_m_per_s"]).to_csv(
        snakemake.output.series, index=False)
else:
    run = verification.run_paths(dict(snakemake.input.items()))["status"]
    verification.taylor_green_series(run).to_csv(snakemake.output.series, index=False)

"""Taylor-Green vortex: the run's /diagnostics as the decay series (t, kinetic energy, max speed)."""
from sphcore.study import verification

verification.taylor_green_series(snakemake.input.run).to_csv(snakemake.output.series, index=False)

"""Metrics, bootstrap intervals and Fr_L mean profiles -> the paper's claims checked
(sphcore.study.claims)."""
import pandas as pd

from sphcore.study import claims

p = snakemake.params
table = pd.read_csv(snakemake.input.metrics)
tails = {c: claims.rooster_tail(pd.read_csv(m)) for c, m in zip(p.cases, snakemake.input.means)}
speeds = dict(zip(table["case"], table["U_m_per_s"]))
costs = {c: claims.crest_cost(p.specs[c], speeds[c], p.gravity) for c in p.cases
         if not claims.is_crest(tails[c])}
result = claims.check_claims(table, pd.read_csv(snakemake.input.uncertainty), tails, p.tolerances,
                             p.trim, costs)
claims.write_claims(result, snakemake.output.csv, snakemake.output.html, p.study)

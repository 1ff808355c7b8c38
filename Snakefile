# transom-sph: the study of Dashtimanesh & Ghadimi (2014), "SPS turbulent modeling of high speed
# transom stern flow", from one config. Layout: docs/design.md section 1; usage: README.md, "The transom study".
#   .venv/bin/snakemake --profile workflow/profiles/default                      # quick study
#   .venv/bin/snakemake --profile workflow/profiles/default --configfile config/standard.yaml
#   .venv/bin/snakemake --profile workflow/profiles/default --report results/quick/report.html
# Each study writes under results/<study>/ (its config's `study` key); the verification suite
# under results/verification/.
import re
import shutil
import sys
from pathlib import Path

from snakemake.utils import min_version

min_version("9.19")


configfile: "config/config.yaml"


from sphcore.study import cost, ladder, transom, warm
from sphcore.study.config import ConfigError, check_config, load_schema

try:
    check_config(config, load_schema(Path(workflow.basedir) / "workflow/schemas/config.schema.yaml"))
except ConfigError as err:
    sys.exit(str(err))

# every output of this study: a tier (quick, standard, paper, smoke) never overwrites another's
R = f"results/{config['study']}"
CASES = transom.study_cases(config)
# the coarser grids of the convergence ladder (config `convergence`; none without it)
LADDER = ladder.grids(config)
LADDER_CASES = ladder.ladder_cases(config)
MEASURED = {**CASES, **LADDER_CASES}
# one still-water run per resolution: the gauge's noise floor (case_metrics reads it)
STILL_CASES = {**transom.still_cases(config), **ladder.ladder_still_cases(config)}
# flume.precursor_draft_over_dx > 0: each flume Fr_T case starts warm from its precursor's mean flow
PRECURSORS = warm.precursor_cases(MEASURED)
ALL_CASES = {**MEASURED, **STILL_CASES, **PRECURSORS}
FR_T_CASES = [n for n, s in CASES.items() if s["family"] == "fr_t"]
FR_L_CASES = [transom.fr_l_name(f, config["fr_l"]["trim_deg"]) for f in config["fr_l"]["froude"]]
SWEEP = config["trim_sweep"]
TRIM_CASES = [transom.fr_l_name(SWEEP["froude_l"], t) for t in SWEEP["trim_deg"]] if SWEEP else []
SNAPSHOT_CASE = transom.fr_l_name(**config["figures"]["snapshot_case"])
FIG4_CASES = [transom.fr_t_name(f) for f in config["figures"]["fig4_froude_t"]]
# the solver: config simulate.solver, else the sphcore installed beside this Python
SOLVER = config["simulate"].get("solver") or shutil.which(
    "sphcore", path=str(Path(sys.executable).parent)) or "sphcore"


wildcard_constraints:
    case="|".join(re.escape(n) for n in ALL_CASES),


report: "workflow/report/workflow.rst"


include: "workflow/rules/cases.smk"
include: "workflow/rules/simulate.smk"
include: "workflow/rules/analyse.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/convergence.smk"
include: "workflow/rules/verification.smk"


rule all:
    default_target: True
    input:
        f"{R}/tables/metrics.csv",
        f"{R}/tables/paper_claims.csv",
        f"{R}/report/provenance.html",
        expand(f"{R}/figures/{{fig}}.{{ext}}", fig=FIGURES, ext=("png", "pdf")),
        [f"{R}/tables/convergence.csv"] if LADDER else [],

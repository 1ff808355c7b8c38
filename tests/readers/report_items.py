"""What the Snakemake report of a study should list, from the workflow itself (not from the report):
every output file of the default target's DAG (`snakemake --summary`) that its rule flags with
`report(...)`, with the flag's category, subcategory and caption file.

    python report_items.py CONFIG.yaml   ->  JSON list on stdout (run in the repository root)
"""

import json
import re
import subprocess
import sys
from pathlib import Path

from snakemake.api import SnakemakeApi
from snakemake.io import is_flagged
from snakemake.settings.types import ConfigSettings, OutputSettings, ResourceSettings


def flagged_outputs(configfile):
    """{rule: [(regex of the output, report flag)]} of the report-flagged outputs."""
    out = {}
    with SnakemakeApi(OutputSettings(quiet={"all"})) as api:
        wf = api.workflow(snakefile=Path("Snakefile"), resource_settings=ResourceSettings(cores=1),
                          config_settings=ConfigSettings(configfiles=[Path(configfile)]))
        for rule in wf._workflow.rules:
            for f in rule.output:
                if is_flagged(f, "report"):
                    out.setdefault(rule.name, []).append((f.regex(), f.flags["report"]))
    return out


def dag_outputs(configfile):
    """[(file, rule)] of the default target's DAG."""
    proc = subprocess.run([str(Path(sys.executable).parent / "snakemake"), "--profile",
                           "workflow/profiles/default", "--cores", "1", "--configfile",
                           configfile, "--summary"], capture_output=True, text=True, check=True)
    rows = [line.split("\t") for line in proc.stdout.splitlines()]
    return [(r[0], r[2]) for r in rows[1:] if len(r) > 2 and r[0] != "output_file"]


def caption_text(flag):
    """The caption's opening words, as plain text (up to the first markup, 8 words at most)."""
    if flag.caption is None:
        return ""
    path = Path(flag.caption.get_path_or_uri(secret_free=True))
    if not path.exists():
        return ""
    text = " ".join(path.read_text().split())
    text = re.split(r"[`{*|\[_\\]", text)[0]
    return " ".join(text.split()[:8]).rstrip(" :(,")


def main(configfile):
    flags = flagged_outputs(configfile)
    items = []
    for path, rule in dag_outputs(configfile):
        for regex, flag in flags.get(rule, []):
            if re.fullmatch(regex, path):
                items.append({"path": path, "rule": rule, "category": flag.category or "Other",
                              "subcategory": flag.subcategory or "Other",
                              "caption": caption_text(flag)})
    json.dump(items, sys.stdout, indent=1)


if __name__ == "__main__":
    main(sys.argv[1])

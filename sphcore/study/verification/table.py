"""The verification table: one comparison per row (case, quantity, measured, reference, error,
tolerance, criterion, unit, pass, note), result files read back, the collected table, and the
figure helpers shared by the families.

Row criteria (``criterion`` column):
* ``rel``: error = (measured - reference) / reference, pass if |error| <= tolerance;
* ``abs``: error = measured - reference, pass if |error| <= tolerance;
* ``max``: the measured number is itself an error or a bound; pass if measured <= tolerance;
* ``min``: pass if measured >= tolerance;
* ``band``: the reference is an interval [lo, hi] (reported in the tolerance column); error = the
  distance outside it (0 inside), pass if inside;
* ``info``: reported, not judged.
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from sphcore.study.verification.schemes import scheme_of

G = 9.81
ROOT = Path(__file__).resolve().parents[3]


def row(case, quantity, measured, reference, tolerance, criterion="rel", unit="", note=""):
    """One comparison (see the module docstring for the criteria)."""
    m = float(measured) if measured is not None else math.nan
    ok = math.isfinite(m)
    if criterion == "rel":
        err = (m - reference) / reference if ok else math.nan
        passed = ok and abs(err) <= tolerance
    elif criterion == "abs":
        err = m - reference if ok else math.nan
        passed = ok and abs(err) <= tolerance
    elif criterion == "max":
        err, passed = m, ok and m <= tolerance
    elif criterion == "min":
        err, passed = m, ok and m >= tolerance
    elif criterion == "band":
        lo, hi = tolerance
        err = (max(lo - m, 0.0, m - hi)) if ok else math.nan
        passed = ok and lo <= m <= hi
        tolerance = f"[{lo:.4g}, {hi:.4g}]"
    elif criterion == "info":
        err, passed = math.nan, None
    else:
        raise ValueError(f"unknown criterion {criterion!r}")
    if not ok and criterion != "info":
        note = (note + "; " if note else "") + "not measured (NaN)"
    verdict = "INFO" if passed is None else ("PASS" if passed else "FAIL")
    ref = f"[{reference[0]:.4g}, {reference[1]:.4g}]" if isinstance(reference, (tuple, list)) \
        else reference
    return {"case": case, "quantity": quantity, "measured": m, "reference": ref, "error": err,
            "tolerance": tolerance, "criterion": criterion, "unit": unit, "pass": verdict,
            "note": note}


def write_rows(rows, path):
    pd.DataFrame(rows).to_csv(path, index=False)


def table_markdown(table) -> str:
    """The comparison table as GitHub markdown (numbers to 4 significant digits)."""
    def fmt(v):
        if isinstance(v, float):
            return "" if math.isnan(v) else f"{v:.4g}"
        return str(v)
    cols = [c for c in ("scheme", "case", "quantity", "measured", "reference", "error",
                        "tolerance", "criterion", "pass") if c in table.columns]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in table.iterrows():
        lines.append("| " + " | ".join(fmt(r[c]) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def read_reference(path) -> pd.DataFrame:
    return pd.read_csv(path, comment="#")


def read_run(path) -> dict:
    """Diagnostics, probes and snapshots of a result file, as numpy arrays."""
    from sphcore.io import open_result

    with open_result(path) as f:
        out = {"meta": dict(f["meta"].attrs),
               "diag": {k: f["diagnostics"][k][:] for k in f["diagnostics"]},
               "probes": {name: {k: g[k][:] for k in g} for name, g in f["probes"].items()},
               "snaps": [dict({k: g[k][:] for k in g}, t=float(g.attrs["t"]))
                         for g in (f["snapshots"][n] for n in sorted(f["snapshots"]))]}
    return out


STATUS_SUFFIX = ".status.json"


def _statuses(inputs: dict):
    """(input name, status path) of every run status file among a rule's inputs."""
    for key, value in inputs.items():
        for path in (value if isinstance(value, (list, tuple)) else [value]):
            if str(path).endswith(STATUS_SUFFIX):
                yield key, str(path)


# exit codes of `sphcore run` that stopped it after a checkpoint without a result: the wall-time
# limit (3), SIGINT and SIGTERM (128 + signal; sphcore.cli)
INTERRUPTED_EXITS = (3, 130, 143)


def interrupted(returncode: int) -> bool:
    """True for a run stopped from outside (signal, wall-time limit): not a result to record, but a
    job to resume (workflow/scripts/verify_run.py passes --resume)."""
    return returncode in INTERRUPTED_EXITS or returncode < 0


def failed_runs(inputs: dict) -> list:
    """(run name, one-line diagnosis) of each failed run among the inputs (workflow/scripts/
    verify_run.py writes the status files)."""
    import json

    out = []
    for _, path in _statuses(inputs):
        status = json.loads(Path(path).read_text())
        if not status["ok"]:
            out.append((Path(path).name[:-len(STATUS_SUFFIX)], status["reason"]))
    return out


def run_paths(inputs: dict) -> dict:
    """The inputs with each run status file replaced by the result file it names."""
    import json

    def resolve(path):
        path = str(path)
        return json.loads(Path(path).read_text())["run"] if path.endswith(STATUS_SUFFIX) else path

    return {k: [resolve(p) for p in v] if isinstance(v, (list, tuple)) else resolve(v)
            for k, v in inputs.items()}


def failure_outputs(outputs: dict, failed: list) -> list:
    """Rows (one FAIL per failed run, with its diagnosis) and placeholder files for the other
    outputs of a family whose runs did not all complete."""
    text = "; ".join(f"{name}: {reason}" for name, reason in failed)
    for key, path in outputs.items():
        if key == "rows":
            continue
        if str(path).endswith(".csv"):
            pd.DataFrame({"note": [f"run failed: {text}"]}).to_csv(path, index=False)
        elif key.endswith("_png") or str(path).endswith(".png"):
            import matplotlib
            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
            fig = plt.figure(figsize=(6, 1.5))
            fig.text(0.02, 0.5, "no figure, a run failed:\n" + text[:300], fontsize=7, wrap=True,
                     va="center")
            _save(fig, path, outputs.get("figure_pdf"))
    return [row(name, "the run completes", math.nan, 0.0, 0.0, "max", "",
                f"run failed: {reason}") for name, reason in failed]


def _save(fig, out_png, out_pdf=None):
    import matplotlib.pyplot as plt

    fig.savefig(out_png, dpi=130)
    if out_pdf:
        fig.savefig(out_pdf)
    plt.close(fig)


def _fig(outputs, key):
    return outputs[f"{key}_png"], outputs.get(f"{key}_pdf")


def collect_table(row_files, out_csv, out_md, out_html):
    """All comparison rows -> the verification table (CSV, markdown, HTML for the report)."""
    table = pd.concat([pd.read_csv(p).assign(scheme=scheme_of(p)) for p in row_files],
                      ignore_index=True)
    table = table[["scheme", *[c for c in table.columns if c != "scheme"]]]
    table.to_csv(out_csv, index=False)
    summary = "; ".join(
        f"{scheme}: " + ", ".join(f"{k} {v}" for k, v in sorted(g["pass"].value_counts().items()))
        for scheme, g in table.groupby("scheme", sort=False))
    Path(out_md).write_text(f"Verification: {summary}\n\n" + table_markdown(table))
    colour = {"PASS": "#d9f2d9", "FAIL": "#f8d0d0", "INFO": "#eeeeee"}
    styled = table.to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="")
    for k, c in colour.items():
        styled = styled.replace(f"<td>{k}</td>", f'<td style="background:{c}">{k}</td>')
    Path(out_html).write_text(f"<html><body><h2>Verification ({summary})</h2>\n{styled}\n</body></html>\n")
    return table

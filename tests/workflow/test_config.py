"""The study config: schema refusals (one line, key and reason), overrides, dry runs."""
import copy
from pathlib import Path

import pytest
import yaml

from sphcore.study.config import ConfigError, check_config, load_schema

from conftest import ROOT, snakemake

CONFIGS = ["config/config.yaml", "config/flume.yaml", "config/standard.yaml", "config/paper.yaml",
           "config/smoke.yaml"]
SCHEMA = load_schema(ROOT / "workflow/schemas/config.schema.yaml")


def load(name="config/config.yaml"):
    return yaml.safe_load((ROOT / name).read_text())


@pytest.mark.parametrize("name", CONFIGS)
def test_shipped_configs_are_valid(name):
    check_config(load(name), SCHEMA)


def _set(cfg, dotted, value):
    *path, last = dotted.split(".")
    node = cfg
    for p in path:
        node = node[int(p)] if p.isdigit() else node[p]
    if value is KeyError:
        del node[last]
    else:
        node[last] = value
    return cfg


@pytest.mark.parametrize("key, value, key_in_message, reason", [
    ("fr_t.max_depth_froude", 1.0, "fr_t.max_depth_froude", "maximum"),
    ("fr_t.froude", [1.0, -1.0], "fr_t.froude[1]", "minimum"),
    ("fr_t.froude", [1.0, 1.0], "fr_t.froude", "non-unique"),
    ("fr_l.depth_m", "deep", "fr_l.depth_m", "not of type 'number'"),
    ("physics.kernel", "gauss", "physics.kernel", "is not one of"),
    ("resolution.fr_t_draft_over_dx", KeyError, "resolution.fr_t_draft_over_dx", "is required"),
    ("fr_l.colour", "red", "fr_l.colour", "not a known key"),
    ("figures.snapshot_case", {"froude_l": 9.0, "trim_deg": 4.0}, "figures.snapshot_case", "not a case"),
    ("figures.fig4_froude_t", [0.75], "figures.fig4_froude_t[0]", "not in fr_t.froude"),
    ("simulate.threads", 0, "simulate.threads", "minimum"),
    ("setup", "towing", "setup", "is not one of ['towed', 'flume']"),
    ("flume.plate_over_draft", 5, "flume.plate_over_draft", "less than the minimum of 10"),
    ("flume.outflow_wavelengths", 0.5, "flume.outflow_wavelengths", "less than the minimum of 1"),
    ("flume.buffer_layers", 2, "flume.buffer_layers", "thinner than the kernel support 2h = 2.6 dx"),
    ("physics.boundary_layers", 2, "physics.boundary_layers",
     "2 wall layers are thinner than the kernel support 2h = 2.6 dx; use at least 3"),
    ("flume.length_m", 3.0, "flume.length_m", "not a known key"),
    ("study", "../quick", "study", "not a safe folder name"),
    ("study", "a b", "study", "not a safe folder name"),
    ("study", "verification", "study", "is taken"),
    ("convergence", {"froude_t": [2.25], "ratio": 2.0,
                     "targets": {"wavelength": 0.1, "wave_slope": 0.1, "max_rms": 0.2}},
     "convergence.froude_t[0]", "not in fr_t.froude"),
    ("convergence", {"froude_t": [2.0], "ratio": 2.0,
                     "targets": {"wavelength": 0.1, "wave_slope": 0.1, "max_rms": 0.2}},
     "convergence.ratio", "T/dx = 0.5 (from resolution.fr_t_draft_over_dx = 2), below 1"),
    ("convergence", {"froude_t": [2.0], "ratio": 2.0, "targets": {"wavelength": 0.1}},
     "convergence.targets.wave_slope", "is required"),
])
def test_bad_configs_are_refused_with_key_and_reason(key, value, key_in_message, reason):
    cfg = _set(load(), key, value)
    with pytest.raises(ConfigError) as err:
        check_config(cfg, SCHEMA)
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith(f"config: {key_in_message}: ") and reason in msg, msg


def test_setup_defaults_to_towed_and_the_flume_to_its_schema_defaults():
    cfg = load("config/smoke.yaml")      # no setup, no flume section
    assert "setup" not in cfg and "flume" not in cfg
    check_config(cfg, SCHEMA)
    assert cfg["setup"] == "towed"
    assert cfg["flume"] == {"plate_over_draft": 10, "outflow_wavelengths": 1, "buffer_layers": 4,
                            "outflow": "fixed", "damping_rate": 0, "precursor_draft_over_dx": 0, "warm_depth": "settled",
                            "precursor_periods": 1, "floor": "fixed"}
    cfg = load()
    cfg["flume"] = {"plate_over_draft": 12}
    assert check_config(cfg, SCHEMA)["flume"]["plate_over_draft"] == 12


def test_command_line_strings_are_coerced():
    # `snakemake --config 'fr_t={froude: [1.0, 2.5]}'` delivers strings (YAML BaseLoader)
    cfg = load()
    cfg["fr_t"]["froude"] = ["0.5", "1.5", "2.5", "3.5"]
    cfg["trim_sweep"] = "null"
    check_config(cfg, SCHEMA)
    assert cfg["fr_t"]["froude"] == [0.5, 1.5, 2.5, 3.5] and cfg["trim_sweep"] is None


@pytest.mark.parametrize("name", CONFIGS)
def test_dry_run_of_every_config(name, workflow_copy):
    res = snakemake(workflow_copy, "-n", "--configfile", name)
    assert res.returncode == 0, res.stderr[-2000:]
    out = res.stdout + res.stderr
    cfg = load(name)
    from sphcore.study import ladder, transom
    measured = len(transom.study_cases(cfg)) + len(ladder.ladder_cases(cfg))   # + coarser grids
    stills = {**transom.still_cases(cfg), **ladder.ladder_still_cases(cfg)}   # the noise floors
    assert any(line.split()[:2] == ["simulate", str(measured + len(stills))]
               for line in out.splitlines()), out[-3000:]
    assert any(line.split()[:2] == ["case_metrics", str(measured)]
               for line in out.splitlines()), out[-3000:]   # the still-water runs get no row
    # every output of the study lies in its own folder, results/<study>/
    outputs = [f.strip() for line in out.splitlines() if line.strip().startswith(("output:", "log:"))
               for f in line.split(":", 1)[1].split(",")]
    assert outputs and all(f.startswith(f"results/{cfg['study']}/") for f in outputs), outputs[:5]
    assert any(line.split()[:2] == ["convergence_table", "1"] for line in out.splitlines()) \
        == bool(cfg.get("convergence"))


def test_the_largest_case_is_written_and_run_first(workflow_copy):
    """Dry run of the quick study: make_case and simulate carry the case's start priority
    (sphcore.study.cost.start_priority), the same for both rules of one case, so the largest
    case's file is not starved behind the other runs and its run starts first."""
    import re

    res = snakemake(workflow_copy, "-n", "--configfile", "config/config.yaml")
    assert res.returncode == 0, res.stderr[-2000:]
    jobs = re.findall(r"rule (make_case|simulate):\n(?:.*\n)*?\s+wildcards: case=(\S+)\n"
                      r"\s+priority: (\d+)", res.stdout + res.stderr)
    found = {(rule, case): int(p) for rule, case, p in jobs}
    cases = {case for _, case in found}
    assert len(cases) >= 12, sorted(found)
    assert all(found[("make_case", c)] == found[("simulate", c)] >= 1 for c in cases)
    assert max(cases, key=lambda c: found[("simulate", c)]) == "FrT3.50"


def test_dry_run_slurm_profile_declares_resources(workflow_copy):
    res = snakemake(workflow_copy, "-n", "--profile", "workflow/profiles/slurm",
                    "--configfile", "config/paper.yaml", "--cores", "16")
    assert res.returncode == 0, res.stderr[-2000:]
    out = res.stdout + res.stderr
    sim = [b for b in out.split("\n\n") if "rule simulate:" in b]
    assert len(sim) == 14, out[-3000:]   # 12 cases, a still-water run per resolution (6.7, 17)
    for block in sim:   # threads -> cpus-per-task, memory and a per-case runtime in minutes
        assert "threads: 16" in block and "mem_mb=8000" in block and "runtime=" in block, block
    runtimes = [int(b.split("runtime=")[1].split(",")[0].split()[0]) for b in sim]
    assert min(runtimes) >= 60 and max(runtimes) > 5 * min(runtimes)   # sized per case
    assert "mem_mb=6000" in out   # set-resources of extract_surface


def test_bad_config_stops_snakemake_before_any_job(workflow_copy):
    res = snakemake(workflow_copy, "-n", "--config", "fr_t={max_depth_froude: 1.5}")
    assert res.returncode != 0
    lines = [l for l in res.stderr.splitlines() if l.startswith("config:")]
    assert lines == ["config: fr_t.max_depth_froude: 1.5 is greater than or equal to the maximum of 1"]
    assert not (workflow_copy / "results").exists()


def test_config_override_adds_one_case(workflow_copy):
    res = snakemake(workflow_copy, "-n", "--configfile", "config/smoke.yaml",
                    "--config", "fr_t={froude: [1.0, 2.0, 2.75]}")
    assert res.returncode == 0, res.stderr[-2000:]
    # 3 cases, the still-water run and the new case
    assert "FrT2.75" in res.stdout and any(l.split()[:2] == ["simulate", "5"] for l in res.stdout.splitlines())


def test_physics_enums_are_the_registry_options():
    # snakemake validates with the YAML file, so its option lists are written out: they must agree
    from sphcore import registry
    physics = SCHEMA["properties"]["physics"]["properties"]
    assert physics["kernel"]["enum"] == list(registry.KERNEL.names)
    assert physics["scheme"]["enum"] == list(registry.SCHEME.names)
    for key, choice in (("viscosity", registry.VISCOSITY), ("density_filter", registry.DENSITY_FILTER),
                        ("density_diffusion", registry.DENSITY_DIFFUSION)):
        assert physics[key]["properties"]["model"]["enum"] == list(choice.names), key


def test_results_dir_command(tmp_path):
    """`python -m sphcore.study.config` (the Makefile's --report folder): the merged configs'
    results/<study>, or one line and exit 2."""
    import subprocess
    import sys

    def run(*paths):
        return subprocess.run([sys.executable, "-m", "sphcore.study.config", *paths], cwd=ROOT,
                              capture_output=True, text=True, timeout=60)

    ok = run("config/config.yaml", "config/standard.yaml")
    assert ok.returncode == 0 and ok.stdout == "results/standard\n", ok.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text("study: ../quick\n")
    for args in ((str(bad),), ("config/config.yaml", str(bad)), ("nope.yaml",), ()):
        res = run(*args)
        assert res.returncode == 2 and res.stdout == "" and len(res.stderr.splitlines()) == 1, res
    assert "study: '../quick' is not a safe folder name" in run("config/config.yaml", str(bad)).stderr


def test_wall_layers_are_checked_against_the_schemes_support():
    """The modern scheme's h = 1.5 dx (registry.SCHEME_PRESETS) needs 3 layers, not the config's
    h_over_dx = 1.3: the scheme decides h."""
    cfg = _set(_set(load(), "physics.scheme", "modern"), "physics.boundary_layers", 3)
    check_config(cfg, SCHEMA)
    with pytest.raises(ConfigError, match="kernel support 2h = 3 dx; use at least 3"):
        check_config(_set(cfg, "physics.boundary_layers", 2), SCHEMA)

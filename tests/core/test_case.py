"""Tests for sphcore.case: loading, defaults and every refusal (the message names the key)."""

import copy
import dataclasses
import hashlib
import math
from pathlib import Path

import pytest
import yaml

from sphcore.case import (Block, Body, Case, CaseError, Eos, ForceProbe, Motion, PressureProbe, SurfaceProbe, Tank,
                          case_sha256, load_case, parse_case)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"

BASE = {
    "name": "t",
    "dx": 0.1,
    "time": {"end": 1.0, "snapshot_every": 0.1, "probe_every": 0.01},
    "fluid": [{"box": [[0.0, 0.0], [1.0, 0.5]]}],
    "walls": [{"tank": {"box": [[0.0, 0.0], [3.0, 1.5]]}}],
    "bodies": [{"name": "hull", "box": [[1.0, 0.45], [2.0, 0.8]],
                "motion": {"velocity": [-1.0, 0.0], "ramp": 0.5}}],
    "probes": [{"name": "wake", "kind": "surface", "frame": "hull", "x": [0.0, 0.1], "z": [0.3, 1.0]},
               {"name": "bottom", "kind": "pressure", "points": [[1.0, 0.02]]},
               {"name": "drag", "kind": "force", "body": "hull"}],
}


DELETE = object()


def case_text(**changes) -> str:
    """YAML of BASE changed at paths such as bodies__0__box (DELETE removes, index len appends)."""
    data = copy.deepcopy(BASE)
    for path, value in changes.items():
        *parents, last = path.split("__")
        node = data
        for part in parents:
            node = node[int(part)] if isinstance(node, list) else node[part]
        if isinstance(node, list):
            last = int(last)
        if value is DELETE:
            del node[last]
        elif isinstance(node, list) and last == len(node):
            node.append(value)
        else:
            node[last] = value
    return yaml.safe_dump(data, sort_keys=False)



def refused(text: str) -> CaseError:
    with pytest.raises(CaseError) as info:
        parse_case(text)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(info.value.key + ": ")
    return info.value


def test_base_case_loads_with_defaults():
    case = parse_case(case_text())
    assert case.name == "t" and case.dx == 0.1
    assert case.h_over_dx == 1.3 and math.isclose(case.h, 0.13)
    assert case.kernel == "cubic_spline" and case.gravity == (0.0, -9.81) and case.rho0 == 1000.0
    assert case.eos == Eos(gamma=7.0, coef_sound=10.0, c0=None)
    assert case.viscosity.model == "laminar_sps" and case.viscosity.nu == 1e-6
    assert (case.density_filter.model, case.density_filter.every) == ("mls", 30)
    assert (case.density_diffusion.model, case.density_diffusion.delta) == ("none", 0.1)
    assert case.time.cfl == 0.2 and case.time.dt_fixed is None
    assert (case.checkpoint.every_minutes, case.checkpoint.every_steps) == (30.0, 0)
    assert case.periodic_x is False and case.periodic_z is False
    assert case.domain == ((0.0, 0.0), (3.0, 1.5))
    assert case.walls == (Tank(box=((0.0, 0.0), (3.0, 1.5)), layers=3, open_top=True),)
    hull = case.bodies[0]
    assert hull.layers == 3 and hull.trim_deg == 0.0 and hull.motion.velocity == (-1.0, 0.0)
    assert [type(p) for p in case.probes] == [SurfaceProbe, PressureProbe, ForceProbe]
    assert case.probes[0].x == (0.0, 0.1) and case.probes[0].z == (0.3, 1.0)
    assert case.probes[1].frame == "fixed" and case.probes[1].points == ((1.0, 0.02),)


def test_minimal_case_has_empty_walls_bodies_probes():
    case = parse_case(case_text(walls=DELETE, bodies=DELETE, probes=DELETE))
    assert case.walls == () and case.bodies == () and case.probes == () and case.domain is None


def test_extra_keys_are_read():
    text = case_text(density_diffusion={"model": "molteni", "delta": 0.2},
                     checkpoint={"every_minutes": 5.0, "every_steps": 100},
                     walls=[{"tank": {"box": [[0, 0], [3, 1.5]], "layers": 4, "open_top": False}},
                            {"block": {"box": [[2.5, 0], [3, 0.2]]}}],
                     time__dt_fixed=1e-4, kernel="wendland_c2", eos={"c0": 30})
    case = parse_case(text)
    assert (case.density_diffusion.model, case.density_diffusion.delta) == ("molteni", 0.2)
    assert (case.checkpoint.every_minutes, case.checkpoint.every_steps) == (5.0, 100)
    assert case.walls[0] == Tank(box=((0, 0), (3, 1.5)), layers=4, open_top=False)
    assert case.walls[1] == Block(box=((2.5, 0.0), (3.0, 0.2)))
    assert case.time.dt_fixed == 1e-4 and case.kernel == "wendland_c2"
    assert case.eos.c0 == 30.0 and case.eos.coef_sound is None


def test_c0_wins_over_coef_sound():
    case = parse_case(case_text(eos={"coef_sound": 12, "c0": 40}))
    assert (case.eos.c0, case.eos.coef_sound) == (40.0, None)


def test_artificial_viscosity_has_alpha_only():
    case = parse_case(case_text(viscosity={"model": "artificial", "alpha": 0.02}))
    assert (case.viscosity.model, case.viscosity.alpha) == ("artificial", 0.02)
    err = refused(case_text(viscosity={"model": "artificial", "nu": 1e-6}))
    assert err.key == "viscosity.nu" and "alpha" in str(err)


def test_yaml_12_exponent_floats_and_ints_as_numbers():
    text = case_text().replace("dx: 0.1", "dx: 1e-1")
    assert parse_case(text).dx == 0.1
    case = parse_case(case_text(time__end=2))
    assert case.time.end == 2.0 and isinstance(case.time.end, float)


def test_default_pivot_is_aft_bottom_corner():
    assert Body(name="a", box=((1.0, 0.4), (2.0, 0.6)), motion=Motion((-1.0, 0.0))).pivot == (2.0, 0.4)
    assert Body(name="a", box=((1.0, 0.4), (2.0, 0.6))).pivot == (2.0, 0.4)
    assert Body(name="a", box=((1.0, 0.4), (2.0, 0.6)), motion=Motion((0.5, 0.0))).pivot == (1.0, 0.4)
    case = parse_case(case_text(bodies__0__motion={"velocity": [1.0, 0.0]}))
    assert case.bodies[0].pivot == (1.0, 0.45)
    case = parse_case(case_text(bodies__0__pivot=[1.5, 0.5]))
    assert case.bodies[0].pivot == (1.5, 0.5)


def test_dataclasses_are_frozen():
    case = parse_case(case_text())
    with pytest.raises(dataclasses.FrozenInstanceError):
        case.dx = 0.2


def test_source_text_and_sha256():
    text = case_text() + "# a comment kept verbatim\n"
    case = parse_case(text)
    assert case.source_text == text
    assert case_sha256(case) == hashlib.sha256(text.encode()).hexdigest()
    assert case_sha256(parse_case(case_text())) != case_sha256(case)


def test_sha256_of_a_modern_case_follows_its_scheme_preset(monkeypatch):
    """The same modern-scheme text under another preset is another case: a result or checkpoint
    made under the old preset must not be taken for it (a verification run was reused so)."""
    from sphcore import registry
    text = case_text(scheme="modern")
    before = case_sha256(parse_case(text))
    assert before != hashlib.sha256(text.encode()).hexdigest()
    changed = {**registry.SCHEME_PRESETS["modern"], "shifting": {"model": "fickian", "coefficient": 2.0}}
    monkeypatch.setitem(registry.SCHEME_PRESETS, "modern", changed)
    assert parse_case(text).shifting.coefficient == 2.0
    assert case_sha256(parse_case(text)) != before


def test_load_case_reads_file(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text(case_text())
    assert load_case(path).source_text == case_text()


@pytest.mark.parametrize("name", ["dam_break.yaml", "transom.yaml"])
def test_examples_are_valid(name):
    case = load_case(EXAMPLES / name)
    assert case.dx == 0.02 and case.time.snapshot_every == 0.1 and case.time.probe_every == 0.01


def test_dam_break_example_geometry():
    case = load_case(EXAMPLES / "dam_break.yaml")
    assert case.fluid[0].box == ((0.0, 0.0), (1.0, 2.0))
    assert case.walls == (Tank(box=((0.0, 0.0), (4.0, 3.0)), layers=3, open_top=True),)
    assert case.time.end == 1.0
    assert case.probes[0].x == (0.5, 1.5, 2.5) and case.probes[0].z == (0.0, 3.0)
    assert case.probes[1].points == ((3.99, 0.1),)


# ---------------------------------------------------------------- file-level refusals


def test_missing_file(tmp_path):
    with pytest.raises(CaseError, match="nope.yaml: no such case file"):
        load_case(tmp_path / "nope.yaml")


@pytest.mark.parametrize("text, reason", [
    ("", "empty"),
    ("# only a comment\n", "empty"),
    ("name: [unclosed\n", "not valid YAML"),
    ("- a\n- b\n", "not a mapping"),
    ("just text\n", "not a mapping"),
    ("name: a\nname: b\n", "duplicate key"),
])
def test_bad_files(tmp_path, text, reason):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(CaseError) as info:
        load_case(path)
    assert str(info.value).startswith(f"{path}: ") and reason in str(info.value)
    assert "\n" not in str(info.value)


# ---------------------------------------------------------------- key-level refusals

REFUSALS = {
    # unknown keys, at every level
    "unknown top key": (dict(colour="red"), "colour", "allowed keys"),
    "unknown nested key": (dict(eos={"gama": 7}), "eos.gama", "gamma"),
    "unknown time key": (dict(time__stop=1.0), "time.stop", "end"),
    "unknown body key": (dict(bodies__0__boxx=1), "bodies[0] (hull).boxx", "box"),
    "unknown tank key": (dict(walls__0__tank__height=1), "walls[0].tank.height", "open_top"),
    "unknown wall kind": (dict(walls=[{"tnak": {"box": [[0, 0], [1, 1]]}}]), "walls[0].tnak", "tank, block"),
    "two wall kinds": (dict(walls=[{"tank": {"box": [[0, 0], [3, 2]]}, "block": {"box": [[0, 0], [1, 1]]}}]),
                       "walls[0]", "exactly one"),
    "unknown motion key": (dict(bodies__0__motion__speed=1), "bodies[0] (hull).motion.speed", "velocity"),
    "unknown probe key": (dict(probes__1__x=[1.0]), "probes[1].x", "points"),
    "unknown checkpoint key": (dict(checkpoint={"minutes": 3}), "checkpoint.minutes", "every_minutes"),
    # wrong types
    "dx as text": (dict(dx="0.1"), "dx", "expected a number"),
    "dx as bool": (dict(dx=True), "dx", "expected a number"),
    "layers as float": (dict(walls__0__tank__layers=2.5), "walls[0].tank.layers", "integer"),
    "open_top as int": (dict(walls__0__tank__open_top=1), "walls[0].tank.open_top", "true or false"),
    "periodic_x as text": (dict(periodic_x="no"), "periodic_x", "true or false"),
    "gravity one value": (dict(gravity=[9.81]), "gravity", "[x, z]"),
    "gravity text item": (dict(gravity=[0.0, "g"]), "gravity[1]", "expected a number"),
    "fluid as mapping": (dict(fluid={"box": [[0, 0], [1, 1]]}), "fluid", "expected a list"),
    "time as list": (dict(time=[1.0]), "time", "expected a mapping"),
    "name empty": (dict(name=""), "name", "non-empty"),
    "body name number": (dict(bodies__0__name=3), "bodies[0].name", "non-empty name"),
    "nan": (dict(rho0=float("nan")), "rho0", "finite"),
    # missing required keys
    "no name": (dict(name=DELETE), "name", "required"),
    "no dx": (dict(dx=DELETE), "dx", "required"),
    "no time": (dict(time=DELETE), "time", "required"),
    "no fluid": (dict(fluid=DELETE), "fluid", "required"),
    "no time.end": (dict(time__end=DELETE), "time.end", "required"),
    "no snapshot_every": (dict(time__snapshot_every=DELETE), "time.snapshot_every", "required"),
    "no probe_every": (dict(time__probe_every=DELETE), "time.probe_every", "required"),
    "no fluid box": (dict(fluid=[{}]), "fluid[0].box", "required"),
    "no body name": (dict(bodies__0__name=DELETE), "bodies[0].name", "required"),
    "no body box": (dict(bodies__0__box=DELETE), "bodies[0] (hull).box", "required"),
    "no probe kind": (dict(probes__2__kind=DELETE), "probes[2].kind", "required"),
    "no probe name": (dict(probes__2__name=DELETE), "probes[2].name", "required"),
    "no surface z": (dict(probes__0__z=DELETE), "probes[0].z", "required"),
    "empty fluid list": (dict(fluid=[]), "fluid", "empty"),
    # non-positive and out-of-range numbers
    "dx zero": (dict(dx=0), "dx", "> 0"),
    "dx negative": (dict(dx=-0.1), "dx", "> 0"),
    "h_over_dx zero": (dict(h_over_dx=0.0), "h_over_dx", "> 0"),
    "end zero": (dict(time__end=0.0), "time.end", "> 0"),
    "snapshot negative": (dict(time__snapshot_every=-0.1), "time.snapshot_every", "> 0"),
    "probe_every zero": (dict(time__probe_every=0), "time.probe_every", "> 0"),
    "cfl zero": (dict(time__cfl=0.0), "time.cfl", "> 0"),
    "cfl above one": (dict(time__cfl=1.5), "time.cfl", "(0, 1]"),
    "dt_fixed negative": (dict(time__dt_fixed=-1e-4), "time.dt_fixed", "> 0"),
    "filter every zero": (dict(density_filter={"every": 0}), "density_filter.every", ">= 1"),
    "filter every float": (dict(density_filter={"every": 30.0}), "density_filter.every", "integer"),
    "rho0 negative": (dict(rho0=-1.0), "rho0", "> 0"),
    "ramp negative": (dict(bodies__0__motion__ramp=-1.0), "bodies[0] (hull).motion.ramp", ">= 0"),
    "checkpoint steps negative": (dict(checkpoint={"every_steps": -1}), "checkpoint.every_steps", ">= 0"),
    # unknown choices
    "kernel": (dict(kernel="gaussian"), "kernel", "cubic_spline, wendland_c2"),
    "viscosity model": (dict(viscosity={"model": "sph"}), "viscosity.model", "laminar_sps, laminar, artificial"),
    "filter model": (dict(density_filter={"model": "mls2"}), "density_filter.model", "mls, shepard, none"),
    "diffusion model": (dict(density_diffusion={"model": "antuono"}), "density_diffusion.model", "molteni"),
    "probe kind": (dict(probes__1__kind="velocity"), "probes[1].kind", "surface, pressure, force"),
    # boxes and layers
    "inverted fluid box": (dict(fluid__0__box=[[1.0, 0.0], [0.0, 0.5]]), "fluid[0].box", "xmax > xmin"),
    "flat tank box": (dict(walls__0__tank__box=[[0, 0], [3, 0]]), "walls[0].tank.box", "inverted"),
    "inverted body box": (dict(bodies__0__box=[[1.0, 0.8], [2.0, 0.45]]), "bodies[0] (hull).box", "zmax > zmin"),
    "inverted block box": (dict(walls=[{"block": {"box": [[2, 0], [1, 1]]}}]), "walls[0].block.box", "inverted"),
    "inverted domain": (dict(domain=[[0, 0], [0, 1]]), "domain", "inverted"),
    "box one corner": (dict(fluid__0__box=[[0, 0]]), "fluid[0].box", "two corners"),
    "tank layers zero": (dict(walls__0__tank__layers=0), "walls[0].tank.layers", ">= 1"),
    "body layers zero": (dict(bodies__0__layers=0), "bodies[0] (hull).layers", ">= 1"),
    # geometry
    "fluid outside tank": (dict(fluid=[{"box": [[0, 0], [1, 0.5]]}, {"box": [[2.5, 0], [3.5, 0.5]]}]),
                           "fluid[1].box", "outside every tank"),
    "fluid box too thin": (dict(fluid__0__box=[[0, 0], [1, 0.04]]), "fluid[0].box", "no particle"),
    # 3.04 m is 30.4 dx: the floor's rows would step 1.4 dx where they meet the far side wall
    "tank not whole dx": (dict(walls__0__tank__box=[[0, 0], [3.04, 1.5]]), "walls[0].tank.box",
                          "x-extent 3.04 m is 30.4 dx, not a whole number (dx = 0.1): the wall rows step "
                          "unevenly at the far corner; make it 3 or 3.1 m"),
    "tank height not whole dx": (dict(walls__0__tank__box=[[0, 0], [3.0, 1.55]]), "walls[0].tank.box",
                                 "z-extent 1.55 m is 15.5 dx"),
    "body into bottom": (dict(bodies__0__box=[[1.0, -0.05], [2.0, 0.8]]), "bodies[0] (hull).box", "walls[0].tank"),
    "body into side": (dict(bodies__0__box=[[2.5, 0.45], [3.1, 0.8]]), "bodies[0] (hull).box", "walls[0].tank"),
    "body into block": (dict(walls__1={"block": {"box": [[1.8, 0.0], [2.5, 0.5]]}}), "bodies[0] (hull).box", "walls[1].block"),
    "trimmed body into bottom": (dict(bodies__0__box=[[1.0, 0.1], [2.0, 0.5]], bodies__0__trim_deg=-10.0),
                                 "bodies[0] (hull).box", "trimmed -10"),
    # names and frames
    "probe frame unknown": (dict(probes__0__frame="boat"), "probes[0].frame", "no body named 'boat'"),
    "force body unknown": (dict(probes__2__body="boat"), "probes[2].body", "no body named 'boat'"),
    "duplicate body": (dict(bodies__1={"name": "hull", "box": [[2.2, 0.45], [2.8, 0.8]]}), "bodies[1] (hull).name",
                       "duplicate name 'hull'"),
    "duplicate probe": (dict(probes__2__name="wake"), "probes[2].name", "duplicate name 'wake'"),
    "body named fixed": (dict(bodies__0__name="fixed", probes=[]), "bodies[0] (fixed).name", "fixed frame"),
    # surface probes
    "surface x empty": (dict(probes__0__x=[]), "probes[0].x", "empty"),
    "surface z inverted": (dict(probes__0__z=[1.0, 0.3]), "probes[0].z", "zlo < zhi"),
    "surface z three": (dict(probes__0__z=[0.0, 0.5, 1.0]), "probes[0].z", "[zlo, zhi]"),
    "pressure no points": (dict(probes__1__points=[]), "probes[1].points", "empty"),
    # periodic domains
    "periodic without domain": (dict(walls=[], bodies=[], probes=[], periodic_x=True), "domain", "required"),
    "period not whole dx": (dict(walls=[], bodies=[], probes=[], periodic_x=True, domain=[[0, 0], [1.05, 1]]),
                            "domain", "whole number of dx"),
    "tank not matching period": (dict(periodic_x=True, domain=[[0, 0], [2.0, 1.5]]), "walls[0].tank.box",
                                 "x-extent differs"),
    "fluid outside period": (dict(walls=[], bodies=[], probes=[], periodic_x=True, domain=[[0, 0], [0.8, 1]]),
                             "fluid[0].box", "outside the periodic domain"),
}


@pytest.mark.parametrize("changes, key, reason", REFUSALS.values(), ids=REFUSALS.keys())
def test_refusal_names_the_key(changes, key, reason):
    err = refused(case_text(**changes))
    assert err.key == key
    assert reason in str(err)


def test_body_touching_wall_face_is_accepted():
    case = parse_case(case_text(bodies__0__box=[[2.0, 0.45], [3.0, 0.8]]))
    assert case.bodies[0].box == ((2.0, 0.45), (3.0, 0.8))


def test_rotated_body_clear_of_walls_is_accepted():
    case = parse_case(case_text(bodies__0__box=[[1.0, 0.1], [2.0, 0.5]], bodies__0__trim_deg=5.0))
    assert case.bodies[0].trim_deg == 5.0


# ---------------------------------------------------------------- new keys: velocity, initial

NEW_KEY_REFUSALS = {
    "velocity one value": (dict(fluid__0__velocity=[1.0]), "fluid[0].velocity", "[x, z]"),
    "velocity text": (dict(fluid__0__velocity=[1.0, "fast"]), "fluid[0].velocity[1]", "expected a number"),
    "wave too high": (dict(fluid__0__wave={"amplitude": 0.6, "wavelength": 2.0}), "fluid[0].wave.amplitude",
                      "below the box height"),
    "wave no wavelength": (dict(fluid__0__wave={"amplitude": 0.1}), "fluid[0].wave.wavelength", "required"),
    "initial unknown field": (dict(initial={"field": "vortex"}), "initial.field", "use one of taylor_green"),
    "initial no field": (dict(initial={"speed": 1.0}), "initial.field", "required"),
    "initial missing parameter": (dict(initial={"field": "taylor_green", "speed": 1.0}), "initial.length", "add length"),
    "initial unknown parameter": (dict(initial={"field": "taylor_green", "speed": 1.0, "length": 1.0, "nu": 1}),
                                  "initial.nu", "speed, length"),
    "initial length zero": (dict(initial={"field": "taylor_green", "speed": 1.0, "length": 0}), "initial.length",
                            "> 0"),
    "initial and box velocity": (dict(fluid__0__velocity=[1.0, 0.0],
                                      initial={"field": "taylor_green", "speed": 1.0, "length": 1.0}),
                                 "fluid[0].velocity", "conflicts with initial.field"),
    "profile x decreasing": (dict(fluid__0__profile={"x": [1.0, 0.0], "elevation": [0.0, 0.1]}),
                             "fluid[0].profile.x", "do not increase"),
    "profile lengths differ": (dict(fluid__0__profile={"x": [0.0, 1.0], "elevation": [0.0, 0.1, 0.2]}),
                               "fluid[0].profile.elevation", "one elevation per x"),
    "profile below the box": (dict(fluid__0__profile={"x": [0.0, 1.0], "elevation": [0.0, -0.5]}),
                              "fluid[0].profile.elevation", "below the box's bottom"),
    "profile one point": (dict(fluid__0__profile={"x": [0.0, 1.0], "elevation": [0.0]}), "fluid[0].profile.elevation",
                          "at least two"),
    "velocity field short row": (dict(fluid__0__velocity_field={"x": [0.0, 1.0], "z": [0.0, 0.5],
                                                                "u": [[1.0, 1.0], [1.0]], "w": [[0, 0], [0, 0]]}),
                                 "fluid[0].velocity_field.u[1]", "at least two"),
    "velocity field rows": (dict(fluid__0__velocity_field={"x": [0.0, 1.0, 2.0], "z": [0.0, 0.5],
                                                           "u": [[1, 1], [1, 1]], "w": [[0, 0, 0], [0, 0, 0]]}),
                            "fluid[0].velocity_field.u", "not 2 rows of 3 values"),
    "velocity field z repeated": (dict(fluid__0__velocity_field={"x": [0.0, 1.0], "z": [0.5, 0.5],
                                                                 "u": [[1, 1], [1, 1]], "w": [[0, 0], [0, 0]]}),
                                  "fluid[0].velocity_field.z", "do not increase"),
    "velocity field and velocity": (dict(fluid__0__velocity=[1.0, 0.0],
                                         fluid__0__velocity_field={"x": [0.0, 1.0], "z": [0.0, 0.5],
                                                                   "u": [[1, 1], [1, 1]], "w": [[0, 0], [0, 0]]}),
                                    "fluid[0].velocity", "drop one of them"),
    "velocity field and initial": (dict(fluid__0__velocity_field={"x": [0.0, 1.0], "z": [0.0, 0.5],
                                                                  "u": [[1, 1], [1, 1]], "w": [[0, 0], [0, 0]]},
                                        initial={"field": "taylor_green", "speed": 1.0, "length": 1.0}),
                                   "fluid[0].velocity_field", "conflicts with initial.field"),
    "two errors, the shallower wins": (dict(colour="red", dx=-1.0), "colour", "unknown key"),
    "belt across its faces": (dict(walls__1={"block": {"box": [[0.0, -0.1], [3.0, 0.0]], "velocity": [1.0, 0.5]}}),
                              "walls[1].block.velocity", "give [u, 0] or [0, w]"),
    "belt velocity one value": (dict(walls__1={"block": {"box": [[0.0, -0.1], [3.0, 0.0]], "velocity": [1.0]}}),
                                "walls[1].block.velocity", "[x, z]"),
}


@pytest.mark.parametrize("changes, key, reason", NEW_KEY_REFUSALS.values(), ids=NEW_KEY_REFUSALS.keys())
def test_new_key_refusal_names_the_key(changes, key, reason):
    err = refused(case_text(**changes))
    assert err.key == key
    assert reason in str(err)


def test_velocity_and_initial_are_read():
    case = parse_case(case_text(fluid__0__velocity=[1, -0.5]))
    assert case.fluid[0].velocity == (1.0, -0.5) and case.initial is None
    assert parse_case(case_text()).fluid[0].velocity == (0.0, 0.0)
    case = parse_case(case_text(initial={"field": "taylor_green", "speed": 2, "length": 1.0}))
    assert case.initial.field == "taylor_green"
    assert (case.initial.param("speed"), case.initial.param("length")) == (2.0, 1.0)
    case = parse_case(case_text(walls__1={"block": {"box": [[0.0, -0.1], [3.0, 0.0]], "velocity": [2, 0]}},
                                walls__2={"block": {"box": [[3.0, -0.1], [3.5, 0.0]]}}))
    assert case.walls[1].velocity == (2.0, 0.0) and case.walls[2].velocity == (0.0, 0.0)


def test_profile_and_velocity_field_are_read_and_evaluated():
    """The tabulated surface is linear between its points and held beyond them; the velocity
    field is bilinear, so it reproduces u = 1 + x + 2 z and w = x z at any point, held at the
    grid's edge values outside it."""
    grid_x, grid_z = [0.0, 0.5, 1.0], [0.0, 0.5]
    case = parse_case(case_text(fluid__0__profile={"x": [0.2, 0.8], "elevation": [0.1, -0.1]},
                                fluid__0__velocity_field={
                                    "x": grid_x, "z": grid_z,
                                    "u": [[1 + x + 2 * z for x in grid_x] for z in grid_z],
                                    "w": [[x * z for x in grid_x] for z in grid_z]}))
    box = case.fluid[0]
    assert box.surface([0.0, 0.2, 0.5, 0.8, 1.0]) == pytest.approx([0.6, 0.6, 0.5, 0.4, 0.4])
    assert box.highest_surface() == pytest.approx(0.6)
    u, w = box.velocity_field.at([0.3, 0.9, 0.75], [0.1, 0.45, 0.25])
    assert u == pytest.approx([1.5, 2.8, 2.25]) and w == pytest.approx([0.03, 0.405, 0.1875])
    u, w = box.velocity_field.at([-1.0, 2.0], [0.25, 1.0])
    assert u == pytest.approx([1.5, 3.0]) and w == pytest.approx([0.0, 0.5])


# ---------------------------------------------------------------- the schema


ROOT = Path(__file__).resolve().parents[2]
CASE_FILES = sorted([*EXAMPLES.glob("*.yaml"), *(ROOT / "config/verification").glob("*.yaml")])


def test_schema_options_come_from_the_registries():
    from sphcore import initial, registry
    from sphcore.case import case_schema
    props = case_schema()["properties"]
    assert props["kernel"]["enum"] == list(registry.KERNEL.names)
    assert props["kernel"]["default"] == registry.KERNEL.default == Case.__dataclass_fields__["kernel"].default
    for key, choice in (("viscosity", registry.VISCOSITY), ("density_filter", registry.DENSITY_FILTER),
                        ("density_diffusion", registry.DENSITY_DIFFUSION)):
        assert props[key]["properties"]["model"]["enum"] == list(choice.names)
        assert props[key]["properties"]["model"]["default"] == choice.default
    assert props["probes"]["items"]["properties"]["kind"]["enum"] == list(registry.PROBE_KIND.names)
    assert props["initial"]["properties"]["field"]["enum"] == list(initial.FIELDS)
    assert props["h_over_dx"]["default"] == 1.3 and props["gravity"]["default"] == [0.0, -9.81]
    assert props["time"]["properties"]["cfl"]["default"] == 0.2


@pytest.mark.parametrize("path", CASE_FILES, ids=[p.name for p in CASE_FILES])
def test_shipped_cases_pass_the_published_schema(path):
    # what an editor does with docs/case.schema.json (plain draft 2020-12), and what sphcore does
    import json

    import jsonschema
    schema = json.loads((ROOT / "docs/case.schema.json").read_text())
    jsonschema.Draft202012Validator(schema).validate(yaml.safe_load(path.read_text()))
    load_case(path)


def test_every_error_is_one_line_for_random_junk():
    # values of the wrong kind everywhere: always a CaseError, never another exception
    junk = [None, "x", 3, -1.5, True, [], {}, [1, 2, 3], {"a": 1}, float("inf")]
    for key in ["dx", "time", "fluid", "walls", "bodies", "probes", "eos", "viscosity", "initial", "domain"]:
        for value in junk:
            try:
                parse_case(case_text(**{key: value}))
            except CaseError as err:
                assert "\n" not in str(err) and str(err).startswith(err.key + ": ")


def test_interfaces_doc_has_the_generated_option_tables():
    from sphcore import initial, registry
    doc = (ROOT / "docs/interfaces.md").read_text()
    for choice in registry.CHOICES:
        if choice is not registry.PARTICLE_KIND:
            assert registry.markdown_table(choice) in doc, f"docs/interfaces.md: regenerate the {choice.key} table"
    assert initial.markdown_table() in doc

"""Tests for sphcore.geometry: particle counts and positions worked out by hand."""

import math
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from sphcore.case import CaseError, load_case, parse_case
from sphcore.state import BODY, FLUID, WALL
from sphcore.geometry import (body_aft_point, body_points, build_particles, domain_bounds,
                              inside_body, lattice_axis)

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
DX = 0.1
TIME = {"end": 1.0, "snapshot_every": 0.1, "probe_every": 0.1}


def make_case(fluid, walls=(), bodies=(), **extra):
    """A case at dx 0.1 from fluid boxes, wall items and bodies."""
    data = {"name": "g", "dx": DX, "time": TIME, "fluid": [{"box": b} for b in fluid],
            "walls": list(walls), "bodies": list(bodies), **extra}
    return parse_case(yaml.safe_dump(data))


def tank(box, **options):
    return {"tank": {"box": box, **options}}


def body(box, **options):
    return {"name": options.pop("name", "hull"), "box": box, **options}


def points(p, kind):
    sel = p.kind == kind
    return np.column_stack([p.x[sel], p.z[sel]])


def as_set(xz):
    return {(round(x, 9), round(z, 9)) for x, z in xz}


def min_distance(a, b):
    return np.sqrt(((a[:, None, :] - b[None, :, :]) ** 2).sum(-1)).min()


def test_lattice_axis_stops_below_hi():
    assert np.allclose(lattice_axis(0.0, 1.0, DX), np.arange(10) * DX + 0.05)
    assert np.allclose(lattice_axis(0.0, 0.25, DX), [0.05, 0.15])
    assert np.allclose(lattice_axis(0.0, 0.2501, DX), [0.05, 0.15, 0.25])
    assert lattice_axis(0.0, 0.05, DX).size == 0


def test_fluid_box_count_and_order():
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]]]))
    assert p.x.size == 50 and np.all(p.kind == FLUID)
    assert (p.x[0], p.z[0]) == pytest.approx((0.05, 0.05))
    assert (p.x[1], p.z[1]) == pytest.approx((0.15, 0.05))  # x fastest, then rows in z
    assert (p.x[10], p.z[10]) == pytest.approx((0.05, 0.15))
    assert (p.x[-1], p.z[-1]) == pytest.approx((0.95, 0.45))
    assert np.all(p.body == -1) and np.all(p.surface_z == 0.5)
    assert p.kind.dtype == np.int8 and p.body.dtype == np.int16 and p.x.dtype == np.float64


def test_open_tank_walls():
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]])]))
    walls = points(p, WALL)
    # bottom: 3 rows of 3 + 10 + 3; sides: 2 x 3 columns of 5 rows
    assert len(walls) == 3 * 16 + 2 * 3 * 5 == 78
    assert (p.kind == FLUID).sum() == 50
    bottom = walls[walls[:, 1] < 0]
    assert sorted(set(np.round(bottom[:, 1], 9))) == [-0.25, -0.15, -0.05]
    assert bottom[:, 0].min() == pytest.approx(-0.25) and bottom[:, 0].max() == pytest.approx(1.25)
    assert (-0.25, -0.25) in as_set(walls) and (1.25, -0.25) in as_set(walls)
    sides = walls[walls[:, 1] > 0]
    assert sorted(set(np.round(sides[:, 0], 9))) == [-0.25, -0.15, -0.05, 1.05, 1.15, 1.25]
    assert sides[:, 1].min() == pytest.approx(0.05) and sides[:, 1].max() == pytest.approx(0.45)
    assert np.all(np.isnan(p.surface_z[p.kind == WALL])) and np.all(p.body[p.kind == WALL] == -1)


def test_whole_dx_tank_rows_are_evenly_spaced_through_the_corners():
    # the case check refuses a tank that is not a whole number of dx: with one, every wall row runs
    # at exactly dx spacing from one side wall through the floor into the other (no step at a corner)
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.7, 0.5]], open_top=False)]))
    walls = points(p, WALL)
    for row in (-0.25, -0.15, -0.05, 0.55, 0.65, 0.75):
        x = np.sort(walls[np.isclose(walls[:, 1], row), 0])
        assert np.diff(x) == pytest.approx(np.full(x.size - 1, DX)) and x[-1] == pytest.approx(1.95)
    for column in (-0.25, -0.05, 1.75, 1.95):
        z = np.sort(walls[np.isclose(walls[:, 0], column), 1])
        assert np.diff(z) == pytest.approx(np.full(z.size - 1, DX))


def test_closed_tank_adds_top_rows():
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]], open_top=False)]))
    walls = points(p, WALL)
    assert len(walls) == 78 + 3 * 16
    top = walls[walls[:, 1] > 0.5]
    assert sorted(set(np.round(top[:, 1], 9))) == [0.55, 0.65, 0.75]
    assert (1.25, 0.75) in as_set(top)


def test_tank_layers_and_no_fluid_at_walls():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 1.0]], layers=2)])
    p = build_particles(case)
    assert (p.kind == WALL).sum() == 2 * 14 + 2 * 2 * 10
    assert min_distance(points(p, FLUID), points(p, WALL)) == pytest.approx(DX)


def test_block_fills_box_and_displaces_fluid():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]]], [{"block": {"box": [[0.4, 0.0], [0.6, 0.2]]}}])
    p = build_particles(case)
    assert as_set(points(p, WALL)) == {(0.45, 0.05), (0.55, 0.05), (0.45, 0.15), (0.55, 0.15)}
    assert (p.kind == FLUID).sum() == 46


def test_body_shell_counts():
    one = build_particles(make_case([[[0.0, 0.0], [3.0, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.8]], layers=1)]))
    assert (one.kind == BODY).sum() == 40 - 8 * 2  # a 10 x 4 lattice less its 8 x 2 core
    two = build_particles(make_case([[[0.0, 0.0], [3.0, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 1.0]], layers=2)]))
    assert (two.kind == BODY).sum() == 60 - 6 * 2
    thin = build_particles(make_case([[[0.0, 0.0], [3.0, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.8]], layers=2)]))
    assert (thin.kind == BODY).sum() == 40  # thinner than 2 layers: filled
    shell = points(one, BODY)
    assert (1.05, 0.45) in as_set(shell) and (1.15, 0.55) not in as_set(shell)


def test_body_index_and_order():
    case = make_case([[[0.0, 0.0], [3.0, 0.3]]], [tank([[0.0, 0.0], [3.0, 1.5]])],
                     bodies=[body([[0.5, 0.4], [1.0, 0.8]], name="a", layers=1),
                             body([[2.0, 0.4], [2.5, 0.8]], name="b", layers=1)])
    p = build_particles(case)
    assert np.all(np.diff(p.kind) >= 0)  # fluid, then walls, then bodies
    assert list(np.unique(p.body[p.kind == BODY], return_counts=True)[1]) == [5 * 4 - 3 * 2] * 2
    assert np.all(p.body[p.kind == BODY][:14] == 0) and np.all(p.body[p.kind == BODY][14:] == 1)
    assert np.all(p.x[p.body == 1] > 2.0) and np.all(np.isnan(p.surface_z[p.kind == BODY]))


def test_trim_rotates_bow_up_about_aft_bottom_corner():
    theta = math.radians(10.0)
    towed = make_case([[[0, 0], [3, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.6]], trim_deg=10.0, layers=1,
                                                         motion={"velocity": [-1.0, 0.0]})]).bodies[0]
    corners = towed.corners()
    assert corners[0] == pytest.approx([2.0 - math.cos(theta), 0.4 + math.sin(theta)])  # bow (x-min) up
    assert corners[1] == pytest.approx([2.0, 0.4])  # pivot: aft-bottom corner
    assert body_aft_point(towed) == pytest.approx((2.0, 0.4))
    # lattice point (1.05, 0.45) is (-0.95, 0.05) from the pivot; rotated clockwise by 10 deg
    expected = (2.0 - 0.95 * math.cos(theta) + 0.05 * math.sin(theta), 0.4 + 0.95 * math.sin(theta) + 0.05 * math.cos(theta))
    x, z = body_points(towed, DX)
    assert np.hypot(x - expected[0], z - expected[1]).min() < 1e-12


def test_trim_when_towed_in_plus_x():
    theta = math.radians(10.0)
    case = make_case([[[0, 0], [3, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.6]], trim_deg=10.0,
                                                        motion={"velocity": [1.0, 0.0]})])
    hull = case.bodies[0]
    assert hull.pivot == (1.0, 0.4)
    assert hull.corners()[1] == pytest.approx([1.0 + math.cos(theta), 0.4 + math.sin(theta)])  # bow (x-max) up
    assert body_aft_point(hull) == pytest.approx((1.0, 0.4))


def test_aft_point_moves_with_pivot_elsewhere():
    theta = math.radians(10.0)
    case = make_case([[[0, 0], [3, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.6]], trim_deg=10.0, pivot=[1.5, 0.5],
                                                        motion={"velocity": [-1.0, 0.0]})])
    # aft-bottom (2.0, 0.4) is (0.5, -0.1) from the pivot; clockwise by 10 deg
    expected = (1.5 + 0.5 * math.cos(theta) - 0.1 * math.sin(theta), 0.5 - 0.5 * math.sin(theta) - 0.1 * math.cos(theta))
    assert body_aft_point(case.bodies[0]) == pytest.approx(expected)


def test_fluid_excluded_inside_body():
    case = make_case([[[0.0, 0.0], [3.0, 1.0]]], bodies=[body([[1.0, 0.5], [2.0, 1.5]], layers=2)])
    p = build_particles(case)
    fluid = points(p, FLUID)
    assert len(fluid) == 300 - 10 * 5
    assert not inside_body(case.bodies[0], fluid[:, 0], fluid[:, 1], DX).any()
    assert min_distance(fluid, points(p, BODY)) == pytest.approx(DX)


def test_fluid_excluded_inside_trimmed_body():
    case = make_case([[[0.0, 0.0], [3.0, 1.0]]], bodies=[body([[1.0, 0.5], [2.0, 1.5]], trim_deg=7.0,
                                                              motion={"velocity": [-1.0, 0.0]})])
    p = build_particles(case)
    fluid = points(p, FLUID)
    assert not inside_body(case.bodies[0], fluid[:, 0], fluid[:, 1], DX).any()
    assert min_distance(fluid, points(p, BODY)) > DX / 2
    # brute force: every lattice point outside the trimmed box and farther than dx/2 from the body
    gx, gz = np.meshgrid(np.arange(30) * DX + 0.05, np.arange(10) * DX + 0.05)
    lattice = np.column_stack([gx.ravel(), gz.ravel()])
    outside = lattice[~inside_body(case.bodies[0], lattice[:, 0], lattice[:, 1], DX)]
    gap = np.sqrt(((outside[:, None, :] - points(p, BODY)[None]) ** 2).sum(-1)).min(axis=1)
    assert as_set(fluid) == as_set(outside[gap > DX / 2])
    assert 250 < len(fluid) < 300  # bow-up lifts the bottom off part of the water


def test_periodic_tank_has_no_side_walls():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]], layers=3)], periodic_x=True)
    p = build_particles(case)
    walls = points(p, WALL)
    assert len(walls) == 3 * 10  # each bottom row holds period / dx particles
    assert np.all(walls[:, 1] < 0)
    row = np.sort(walls[np.isclose(walls[:, 1], -0.05), 0])
    assert row == pytest.approx(np.arange(10) * DX + 0.05)
    assert row[0] + 1.0 - row[-1] == pytest.approx(DX)  # continuous across the seam
    assert (p.kind == FLUID).sum() == 50


def test_periodic_z_tank_has_only_side_walls():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]], layers=3, open_top=False)],
                     periodic_z=True)
    walls = points(build_particles(case), WALL)
    assert len(walls) == 2 * 3 * 5
    assert np.all((walls[:, 0] < 0) | (walls[:, 0] > 1.0))


def test_surface_z_is_the_top_of_each_fluid_box():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]], [[1.0, 0.0], [2.0, 0.3]]], [tank([[0.0, 0.0], [2.0, 1.0]])])
    p = build_particles(case)
    fluid = p.kind == FLUID
    assert fluid.sum() == 50 + 30
    assert np.all(p.surface_z[fluid][:50] == 0.5) and np.all(p.surface_z[fluid][50:] == 0.3)
    assert np.all(p.x[fluid][50:] > 1.0)


def test_overlapping_fluid_boxes_keep_the_earlier_point():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]], [[0.5, 0.0], [1.5, 0.3]]])
    p = build_particles(case)
    assert p.x.size == 50 + (30 - 5 * 3)
    overlap = (p.x > 0.5) & (p.x < 1.0) & (p.z < 0.3)
    assert overlap.sum() == 15 and np.all(p.surface_z[overlap] == 0.5)
    assert len(as_set(np.column_stack([p.x, p.z]))) == p.x.size


def test_offset_overlapping_boxes_drop_points_within_half_dx():
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]], [[0.02, 0.0], [1.02, 0.5]]]))
    assert p.x.size == 50  # every later point is 0.02 from an earlier one
    p = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]], [[1.0, 0.0], [2.0, 0.5]]]))
    assert p.x.size == 100  # abutting boxes: nothing dropped


def test_half_dx_is_within_reach_but_a_diagonal_half_offset_is_not():
    shifted = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]], [[0.05, 0.0], [1.05, 0.5]]]))
    assert shifted.x.size == 50  # each later point exactly dx/2 from an earlier one
    staggered = build_particles(make_case([[[0.0, 0.0], [1.0, 0.5]], [[0.05, 0.05], [1.05, 0.55]]]))
    assert staggered.x.size == 100  # dx/sqrt(2) apart: kept


def test_inside_body_includes_the_faces():
    case = make_case([[[0, 0], [3, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.6]], trim_deg=90.0, pivot=[2.0, 0.4],
                                                        motion={"velocity": [-1.0, 0.0]})])
    # bow-up by 90 deg about (2.0, 0.4): the box now spans x 2.0..2.2, z 0.4..1.4
    x, z = np.array([2.0, 2.2, 2.1, 2.1, 1.99, 2.21, 1.5]), np.array([1.0, 1.0, 1.4, 0.4, 1.0, 1.0, 0.5])
    inside = inside_body(case.bodies[0], x, z, DX)
    assert inside.tolist() == [True, True, True, True, False, False, False]


def test_build_is_deterministic():
    case = load_case(EXAMPLES / "transom.yaml")
    a, b = build_particles(case), build_particles(case)
    for name in ("x", "z", "kind", "body", "surface_z"):
        assert np.array_equal(getattr(a, name), getattr(b, name), equal_nan=True)


def test_fluid_swallowed_by_body_is_refused():
    case = make_case([[[1.2, 0.5], [1.8, 0.7]]], bodies=[body([[1.0, 0.4], [2.0, 0.8]])])
    with pytest.raises(CaseError) as info:
        build_particles(case)
    assert info.value.key == "fluid" and "no fluid particle" in str(info.value)


def test_domain_bounds_cover_tank_with_margin_and_headroom():
    case = make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]])])
    m = 2 * 1.3 * DX
    assert domain_bounds(case) == pytest.approx((-0.3 - m, 1.3 + m, -0.3 - m, 0.5 + m + 0.5))
    periodic = make_case([[[0.0, 0.0], [1.0, 0.5]]], [tank([[0.0, 0.0], [1.0, 0.5]])], periodic_x=True)
    assert domain_bounds(periodic)[:2] == (0.0, 1.0)


def test_domain_bounds_cover_body_travel():
    case = make_case([[[0.0, 0.0], [3.0, 0.3]]], bodies=[body([[1.0, 0.4], [2.0, 0.8]],
                                                              motion={"velocity": [-1.5, 0.0]})])
    m = 2 * 1.3 * DX
    xmin, xmax, zmin, zmax = domain_bounds(case)
    assert xmin == pytest.approx(1.0 - 1.5 * TIME["end"] - m) and xmax == pytest.approx(3.0 + m)
    assert zmax == pytest.approx(0.8 + m + 0.8)  # no tank: headroom is the particles' height


def test_dam_break_example_counts():
    p = build_particles(load_case(EXAMPLES / "dam_break.yaml"))
    assert (p.kind == FLUID).sum() == 50 * 100
    assert (p.kind == WALL).sum() == 3 * (3 + 200 + 3) + 2 * 3 * 150


def test_paper_size_case_builds_quickly():
    case = make_case([[[0.0, 0.0], [60.0, 1.0]]], [tank([[0.0, 0.0], [60.0, 2.0]])],
                     bodies=[body([[30.0, 1.2], [31.0, 1.6]], trim_deg=3.0)], dx=0.01)
    start = time.perf_counter()
    p = build_particles(case)
    assert time.perf_counter() - start < 10.0
    assert (p.kind == FLUID).sum() == 6000 * 100
    assert (p.kind == WALL).sum() == 3 * (3 + 6000 + 3) + 2 * 3 * 200
    assert (p.kind == BODY).sum() == 100 * 40 - 94 * 34


def raked_body(angle=30.0, length=0.4, velocity=-1.0, trim=0.0):
    return {"name": "hull", "box": [[1.0, 0.5], [2.0, 1.2]], "layers": 2, "trim_deg": trim,
            "bow_rake": {"angle_deg": angle, "length": length},
            "motion": {"velocity": [velocity, 0.0]}}


@pytest.mark.parametrize("velocity", [-1.0, 1.0])
def test_bow_rake_cuts_the_wedge_at_the_bow_and_keeps_the_shell(velocity):
    """Towed in -x the bow is the x-min end: no body particle lies below the line rising at 30
    deg from the keel point 0.4 m aft of the bow; the box's other faces keep their 2 layers."""
    body = raked_body(velocity=velocity)
    case = make_case([[[0.0, 0.0], [3.0, 0.6]]], [tank([[0.0, 0.0], [3.0, 2.0]])], [body])
    x, z = body_points(case.bodies[0], DX)
    bow = 1.0 if velocity < 0 else 2.0
    along = np.abs(x - bow)                                   # distance aft of the bow
    rake_z = 0.5 + (0.4 - along) * math.tan(math.radians(30.0))
    assert np.all((along >= 0.4) | (z > rake_z - 1e-9))
    depth = case.bodies[0].depth(x, z)
    assert depth.min() > 0.0 and depth.max() < 2 * DX
    # the aft half is untouched: the same points as the box without a rake
    plain = make_case([[[0.0, 0.0], [3.0, 0.6]]], [tank([[0.0, 0.0], [3.0, 2.0]])],
                      [{k: v for k, v in body.items() if k != "bow_rake"}])
    px, pz = body_points(plain.bodies[0], DX)
    aft = lambda xs: np.abs(xs - bow) > 0.6                  # noqa: E731
    assert sorted(zip(x[aft(x)], z[aft(x)])) == sorted(zip(px[aft(px)], pz[aft(px)]))
    # the cut-away wedge is outside the body (fluid may fill it), the box above it inside
    aft_dir = 1.0 if velocity < 0 else -1.0
    probe = np.array([bow + aft_dir * 0.05] * 2), np.array([0.55, 0.9])
    assert list(inside_body(case.bodies[0], *probe, DX)) == [False, True]


def test_bow_rake_ghost_vectors_mirror_through_the_raked_face():
    from sphcore.geometry import ghost_vectors

    case = make_case([[[0.0, 0.0], [3.0, 0.6]]], [tank([[0.0, 0.0], [3.0, 2.0]])], [raked_body()])
    p = build_particles(case)
    idx, vec = ghost_vectors(case, p)
    body = case.bodies[0]
    (px, pz), (nx, nz) = body.rake_face()
    on_rake = [k for k, i in enumerate(idx) if p.kind[i] == BODY
               and abs(p.x[i] - 1.1) < 0.06 and p.z[i] < 0.75]
    assert on_rake
    for k in on_rake:
        i = idx[k]
        d = (p.x[i] - px) * nx + (p.z[i] - pz) * nz
        np.testing.assert_allclose(vec[k], -2.0 * d * np.array([nx, nz]), atol=1e-12)


@pytest.mark.parametrize("angle, length", [(60.0, 0.9), (10.0, 1.0)])
def test_bow_rake_that_does_not_fit_is_refused(angle, length):
    with pytest.raises(CaseError, match=r"bodies\[0\] \(hull\)\.bow_rake.*does not fit"):
        make_case([[[0.0, 0.0], [3.0, 0.6]]], [tank([[0.0, 0.0], [3.0, 2.0]])],
                  [raked_body(angle, length)])

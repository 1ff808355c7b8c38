"""The named schemes: `scheme: modern` presets the Wendland C2 kernel at h = 1.5 dx, mDBC,
delta-SPH, shifting and the leapfrog; explicit keys win."""

from sphcore.registry import SCHEME_PRESETS

BASE = {"name": "s", "dx": 0.05, "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
        "fluid": [{"box": [[0.0, 0.0], [1.0, 0.5]]}],
        "walls": [{"tank": {"box": [[0.0, 0.0], [1.0, 1.0]]}}]}


def test_paper_scheme_is_the_default(make_case):
    case = make_case(BASE)
    assert case.scheme == "paper" and SCHEME_PRESETS["paper"] == {}
    assert (case.kernel, case.h_over_dx) == ("cubic_spline", 1.3)      # paper Eq. 5, h = 1.3 dx
    assert (case.boundary.model, case.shifting.model, case.density_filter.model,
            case.density_diffusion.model, case.integrator) == ("dbc", "none", "mls", "none", "symplectic")


def test_modern_scheme_presets_and_explicit_keys_override(make_case):
    case = make_case({**BASE, "scheme": "modern"})
    assert (case.boundary.model, case.shifting.model, case.shifting.coefficient,
            case.shifting.divergence_correction, case.density_filter.model,
            case.density_diffusion.model, case.density_diffusion.delta) \
        == ("mdbc", "fickian", 1.0, True, "none", "fourtakas", 0.1)
    assert case.integrator == "leapfrog"
    assert (case.kernel, case.h_over_dx) == ("wendland_c2", 1.5)
    assert 2.0 * case.h <= 3 * case.dx + 1e-12      # its support fits the three wall layers
    assert case.viscosity.model == "laminar_sps"           # the paper's viscosity stays
    tuned = make_case({**BASE, "scheme": "modern", "shifting": {"coefficient": 2.0},
                       "boundary": {"model": "dbc"}, "integrator": "symplectic",
                       "kernel": "cubic_spline", "h_over_dx": 1.3})
    assert (tuned.shifting.model, tuned.shifting.coefficient, tuned.boundary.model,
            tuned.integrator, tuned.kernel, tuned.h_over_dx) == ("fickian", 2.0, "dbc",
                                                                 "symplectic", "cubic_spline", 1.3)


def test_unknown_scheme_is_one_line(make_case):
    import pytest
    from sphcore.case import CaseError
    with pytest.raises(CaseError) as err:
        make_case({**BASE, "scheme": "fancy"})
    assert str(err.value).startswith("scheme: unknown scheme 'fancy'; use one of paper, modern")

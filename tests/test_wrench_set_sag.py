"""The sag-aware available wrench set: the straight-cable limit gives the zonotope, the
radius is checked by linear programs, the discretisation error bound holds, and the
catenary tensions of the aas solvers lie in the set."""

from dataclasses import replace

import numpy as np
import pytest

import fastcdpr as fc
from fastcdpr.core.robots import Poses, statics
from fastcdpr.core.wrench_set_sag import max_step_lp, sag_curves, sag_margins, section_radius_sag
from fastcdpr.core.wrench_sets import hyperplane_shifting


@pytest.fixture(scope="module")
def fast():
    return fc.load_robot(fc.shipped_robot("fast_six_tower"))


@pytest.fixture(scope="module")
def centre():
    return Poses(np.array([[0.0, 0.0, 140.0], [0.0, 0.0, 150.0]]), np.broadcast_to(np.eye(3), (2, 3, 3)))


def test_straight_cable_limit_is_the_zonotope(fast, centre):
    stiff = replace(fast, ea=np.full(6, 1e12), cables=(replace(fast.cables[0], weight_per_length=np.zeros(6)),))
    curves = sag_curves(stiff, centre, samples=5)
    assert np.max(curves.deviation) < 1e-9 * np.max(np.abs(curves.wrench))  # straight segments
    st = statics(stiff, centre)
    np.testing.assert_allclose(curves.wrench[:, :, -1], np.swapaxes(st.A, -1, -2) * stiff.tension_max, rtol=1e-9)
    sm = sag_margins(stiff, centre, samples=5)
    np.testing.assert_allclose(sm.fmi, sm.fmi_chord, rtol=1e-7)
    np.testing.assert_allclose(sm.mmi, sm.mmi_chord, rtol=1e-7)


def test_sag_curves_hold_the_requested_tensions(fast, centre):
    curves = sag_curves(fast, centre, samples=9)
    force = curves.wrench[..., :3]
    np.testing.assert_allclose(np.linalg.norm(force, axis=-1), curves.tension, rtol=1e-7)
    assert np.all(np.diff(curves.unstrained_length, axis=-1) < 0)  # shorter cable, higher tension
    chord = statics(fast, centre).chords
    cosine = np.einsum("pmkj,pmj->pmk", force, chord) / (curves.tension * np.linalg.norm(chord, axis=-1)[..., None])
    assert np.all(cosine < 1.0) and np.all(np.diff(cosine, axis=-1) > 0)  # sag: the end force turns towards the chord


def test_radius_is_confirmed_by_linear_programs(fast, centre):
    curves = sag_curves(fast, centre, samples=9)
    st = statics(fast, centre)
    facets = hyperplane_shifting(st.A[0], fast.tension_min, fast.tension_max)
    rng = np.random.default_rng(1)
    for free in (np.arange(3), np.arange(3, 6)):
        r, c = section_radius_sag(curves.wrench[0], st.q[0], free, facets.normal[facets.valid])
        assert r > 0
        along = np.zeros(6)
        along[free] = c[free] / np.linalg.norm(c[free])
        assert max_step_lp(curves.wrench[0], st.q[0], along) == pytest.approx(r, rel=1e-6)
        for _ in range(25):
            u = np.zeros(6)
            u[free] = rng.normal(size=3)
            assert max_step_lp(curves.wrench[0], st.q[0], u / np.linalg.norm(u)) >= r * (1 - 1e-7)


def test_discretisation_error_bound_holds(fast, centre):
    coarse = sag_margins(fast, centre, samples=5)
    fine = sag_margins(fast, centre, samples=17)  # its samples contain the coarse ones
    assert np.all(fine.fmi >= coarse.fmi - 1e-6 * np.abs(coarse.fmi))
    assert np.all(fine.fmi <= coarse.fmi + coarse.fmi_error)
    assert np.all(fine.mmi <= coarse.mmi + coarse.mmi_error)
    assert np.all(fine.fmi_error < coarse.fmi_error / 3)  # error ~ 1/K^2 once the sampling resolves the low-tension bend


def test_catenary_equilibrium_lies_in_the_sag_set(fast, centre):
    """The iteration method's tensions are inside the bounds on the axis, so the weight is
    inside the sag-aware set (FMI > 0); the chord zonotope's straight cables need less
    tension to hold the weight, closer to the 120 kN bound, so its FMI is smaller."""
    t = fc.tensions(fast, centre, method="iteration")
    assert t.feasible.all() and np.all(t.tension > 150e3)
    sm = sag_margins(fast, centre, samples=9)
    assert np.all(sm.fmi > 0) and np.all(sm.fmi > 3 * np.abs(sm.fmi_chord))


def test_sag_set_and_catenary_equilibrium_agree_off_axis(fast):
    """Where the iteration method's tensions leave the bounds the sag-aware FMI is negative,
    and where they stay inside it is positive, also where the chord zonotope says infeasible."""
    pos = np.array([[10.0, 0.0, 150.0], [0.0, 20.0, 160.0], [30.0, 0.0, 170.0]])
    poses = Poses(pos, np.broadcast_to(np.eye(3), (3, 3, 3)))
    inside = fc.tensions(fast, poses, method="iteration").feasible
    sm = sag_margins(fast, poses, samples=9)
    np.testing.assert_array_equal(inside, [True, True, False])
    np.testing.assert_array_equal(sm.fmi > 0, inside)
    assert np.all(sm.fmi_chord < 0)

"""Mode tracking by continuation (``bladeshaft.tracking``): resolution independence.

Independent facts used:

- a conservative gyroscopic system is a Hermitian eigenproblem in ``omega``; in a generic
  one-parameter family without symmetry its eigenvalue branches never cross (von Neumann
  and Wigner), so on the anisotropic support every continued branch keeps its rank in
  the sorted spectrum, and each near-approach is a veering;
- on an isotropic support forward and backward modes are decoupled (pure whirl, forward
  fraction exactly 0 or 1): their curves cross, and a branch never changes whirl;
- two-mode model problems with closed-form eigenvalues: a veering of set width, an exact
  crossing, and a coalescence (a square-root branch point, where no assignment exists).
"""

import warnings

import numpy as np
import pytest

from bladeshaft.errors import BladeshaftWarning, ModelError
from bladeshaft.model import Rotor
from bladeshaft.solve import forward_fraction
from bladeshaft.tracking import Batch, Tracked, track
from tests.tracking_models import (
    MemoSolver,
    differing,
    fan_rotor,
    old_tracked,
    veering_rotor,
)

FINE = np.linspace(0.0, 600.0, 4001)  # 0.15 rad/s


def shared(n):
    """Speeds of an n-point sweep over 0-600 rad/s, and their rows in FINE."""
    step = (FINE.size - 1) // (n - 1)
    rows = np.arange(0, FINE.size, step)
    assert np.array_equal(FINE[rows], np.linspace(0.0, 600.0, n))
    return FINE[rows], rows


def whirl(tracked: Tracked, mass) -> np.ndarray:
    return np.array([forward_fraction(v, mass) for v in tracked.vectors])


# ---------------------------------------------------------------- anisotropic veerings
# The 4001-speed references of the anisotropic and isotropic fan sweeps (25 s and 18 s)
# run in CI's slow pass with the tests on them; the default pass keeps the same checks on
# faster models: the veering of the issue (veering_412), the isotropic truss's crossings
# (test_isotropic_truss_crossings_where_the_anisotropic_one_veers), the model problems.
SLOW_REFERENCE = pytest.mark.slow


@pytest.fixture(scope="module")
def aniso():
    """8-sector truss disk (its 6 lowest ND = 1 pairs, 16 DOFs) on a support 1.5 times
    stiffer in v, phi_x: 12 veerings over 0-600 rad/s, the closest 0.03 %."""
    memo = MemoSolver(veering_rotor(n_pairs=6))
    return memo, track(memo, FINE)


@SLOW_REFERENCE
def test_anisotropic_model_is_conservative_and_hard_for_the_old_tracker(aniso):
    memo, fine = aniso
    assert np.all(fine.eigenvalues.real == 0)  # Hermitian solve: the rank argument holds
    speeds, rows = shared(41)
    old = differing(old_tracked(memo, speeds), old_tracked(memo, FINE)[rows])
    assert old > 100, old  # control: the old tracker's curves depend on the resolution


@pytest.mark.parametrize("n", [41, 101, 401])
@SLOW_REFERENCE
def test_coarse_curves_equal_fine_curves_at_shared_points(aniso, n):
    memo, fine = aniso
    speeds, rows = shared(n)
    coarse = track(memo, speeds)
    assert coarse.eigenvalues.shape == (n, fine.n_modes)  # refinement points are internal
    assert differing(coarse.eigenvalues, fine.eigenvalues[rows]) == 0
    assert coarse.n_inserted > 0 and not coarse.unresolved


@SLOW_REFERENCE
def test_nonuniform_subsets_give_the_same_curves(aniso):
    memo, fine = aniso
    rng = np.random.default_rng(9)
    for size in (3, 17, 60):
        rows = np.unique(np.r_[0, rng.choice(FINE.size, size, replace=False)])
        sub = track(memo, FINE[rows])
        assert differing(sub.eigenvalues, fine.eigenvalues[rows]) == 0, size


@SLOW_REFERENCE
def test_anisotropic_branches_keep_their_rank(aniso):
    """No crossings in a generic Hermitian family: curve j is the j-th frequency."""
    _, fine = aniso
    omega = fine.eigenvalues.imag
    np.testing.assert_array_equal(omega, np.sort(omega, axis=1))
    assert np.all(np.diff(omega, axis=1) > 0)


# ------------------------------------------------------ the veering of the issue (412)
@pytest.fixture(scope="module")
def veering_412():
    """The full 8-sector model (15 pairs, 34 DOFs) around its veering of modes 7 and 8
    near 414 rad/s (forward and backward character exchanged across it)."""
    memo = MemoSolver(veering_rotor())
    fine = np.linspace(390.0, 435.0, 301)  # 0.15 rad/s, as the 4001-speed sweep
    coarse = np.array([390.0, 405.0, 420.0, 435.0])  # 15 rad/s, as the 41-speed sweep
    return memo, fine, coarse


def test_veering_is_followed_as_one_branch(veering_412):
    memo, speeds, _ = veering_412
    tr = track(memo, speeds)
    omega = tr.eigenvalues.imag
    lower, upper = 6, 7  # modes 7 and 8 in ascending order at 390 rad/s
    gap = omega[:, upper] - omega[:, lower]
    closest = int(np.argmin(gap))
    assert 405 < speeds[closest] < 420
    assert 0 < gap[closest] < 2e-3 * omega[closest, lower]  # veering, not a crossing
    assert np.all(np.diff(np.sort(omega, axis=1), axis=1) > 0)  # sorted never cross
    # the branch is continuous: no jump of the order of the gap anywhere
    assert np.max(np.abs(np.diff(omega[:, lower], 2))) < 0.25 * gap[closest]
    # and it changes whirl along the way (points carry the labels, not curves)
    ff = whirl(tr, memo.mass)[:, lower]
    assert ff[0] > 0.5 > ff[-1]
    assert ff[-1] < 0.1 and ff[0] > 0.9


def test_coarse_sweep_stays_on_its_branch_through_the_veering(veering_412):
    memo, fine_speeds, coarse_speeds = veering_412
    fine = track(memo, fine_speeds)
    rows = np.searchsorted(fine_speeds, coarse_speeds)
    assert np.allclose(fine_speeds[rows], coarse_speeds, rtol=0, atol=1e-9)
    coarse = track(memo, coarse_speeds)
    assert differing(coarse.eigenvalues, fine.eigenvalues[rows], rtol=1e-8) == 0
    assert coarse.n_inserted > 0 and coarse.smallest_step < 15.0
    # control: today's tracker jumps to the other branch on the coarse sweep only
    old_coarse = old_tracked(memo, coarse_speeds)
    assert differing(old_coarse, old_tracked(memo, fine_speeds)[rows], rtol=1e-8) > 0


def test_log_spaced_stiffness_sweep_coarse_equals_fine():
    """Over a factor on the shaft stiffness at 400 rad/s, bisected at geometric means."""
    memo = MemoSolver(veering_rotor(n_pairs=6), speed_rad_s=400.0)
    factors = np.geomspace(1e-2, 1e2, 801)
    fine = track(memo, factors, spacing="log")
    rows = np.arange(0, factors.size, 40)
    coarse = track(memo, np.geomspace(1e-2, 1e2, 21), spacing="log")
    assert differing(coarse.eigenvalues, fine.eigenvalues[rows], rtol=1e-8) == 0
    assert coarse.n_inserted > 0
    for tr in (coarse, fine):  # Hermitian and generic: every branch keeps its rank
        assert np.all(tr.eigenvalues.real == 0)
        assert np.all(np.diff(tr.eigenvalues.imag, axis=1) > 0)
    old = differing(old_tracked(memo, coarse.parameters), old_tracked(memo, factors)[rows],
                    rtol=1e-8)
    assert old > 0  # control


def test_persistent_degeneracy_of_a_stiffness_sweep_at_rest():
    """At rest on an isotropic support every pair is double at every shaft stiffness:
    the basis inside each pair is a free choice, which must not make the coarse sweep
    ambiguous (a warning is an error here) nor its curves differ from the fine one's."""
    memo = MemoSolver(fan_rotor(), speed_rad_s=0.0)
    factors = np.geomspace(1e-3, 1e3, 301)
    fine = track(memo, factors, spacing="log")
    coarse = track(memo, factors[::25], spacing="log")
    lam = fine.eigenvalues
    assert np.allclose(np.sort(lam.imag, axis=1)[:, 0::2], np.sort(lam.imag, axis=1)[:, 1::2],
                       rtol=1e-10)
    assert differing(coarse.eigenvalues, lam[::25], rtol=1e-8) == 0
    assert not coarse.unresolved and not fine.unresolved


# ------------------------------------------------------------- isotropic crossings
@pytest.fixture(scope="module")
def fan():
    memo = MemoSolver(fan_rotor())
    return memo, track(memo, FINE[::2])  # 2001 speeds, 0.3 rad/s


@pytest.mark.parametrize("n", [41, 101])
@SLOW_REFERENCE
def test_isotropic_crossings_stay_crossings(fan, n):
    memo, fine = fan
    speeds, rows = shared(n)
    coarse = track(memo, speeds)
    for tr in (coarse, fine):
        ff = whirl(tr, memo.mass)
        assert np.all(np.minimum(ff, 1 - ff) < 1e-9)  # pure whirl at every point
        assert np.all((ff > 0.5) == (ff[0] > 0.5))  # each curve keeps it, rest included
        assert not tr.unresolved
    assert differing(coarse.eigenvalues, fine.eigenvalues[rows // 2]) == 0
    assert coarse.n_inserted == 0  # decoupled crossings cost no refinement
    assert len(coarse.crossings) >= 3
    # control: forward and backward curves do cross (the ascending order changes whirl)
    ff = whirl(coarse, memo.mass)
    ascending = np.take_along_axis(ff > 0.5, np.argsort(coarse.eigenvalues.imag, axis=1), 1)
    assert np.any(ascending != ascending[0])


def test_isotropic_truss_crossings_where_the_anisotropic_one_veers():
    """The disk of the veering tests on an isotropic support: its veerings are crossings."""
    from tests.tracking_models import anisotropic_shaft, truss_disk

    memo = MemoSolver(Rotor(truss_disk(n_pairs=6), anisotropic_shaft(ratio=1.0)))
    fine = track(memo, FINE[::4])  # 1001 speeds
    speeds, rows = shared(41)
    coarse = track(memo, speeds)
    assert differing(coarse.eigenvalues, fine.eigenvalues[rows // 4]) == 0
    for tr in (coarse, fine):
        ff = whirl(tr, memo.mass)
        assert np.all(np.minimum(ff, 1 - ff) < 1e-9)
        assert np.all((ff > 0.5) == (ff[0] > 0.5))
    assert len(coarse.crossings) >= 10


def test_rest_point_repeated_roots_split_like_the_first_nonzero_speed():
    memo = MemoSolver(fan_rotor())  # not the fan fixture: its fine sweep is not needed
    rest = memo.solutions([0.0])[0].eigenvalues
    assert np.allclose(rest[0::2], rest[1::2], rtol=1e-12)  # every pair is double at rest
    ends = []
    for first in (15.0, 0.3, 1e-3):
        tr = track(memo, [0.0, first, 30.0])
        ff = whirl(tr, memo.mass)
        assert np.all(np.minimum(ff, 1 - ff) < 1e-9)
        np.testing.assert_array_equal(ff[0] > 0.5, ff[1] > 0.5)
        np.testing.assert_array_equal(ff[0] > 0.5, ff[2] > 0.5)
        # each double root gives one forward and one backward branch
        order = np.argsort(tr.eigenvalues[0].imag, kind="stable")
        fw = (ff[0] > 0.5)[order]
        assert np.all(fw[0::2] != fw[1::2])
        # where each (double root, whirl) branch is at 30 rad/s: the same for any first
        # nonzero speed (inside a block the curve numbering itself is arbitrary)
        ends.append({(k // 2, bool(fw[k])): tr.eigenvalues[2, order[k]]
                     for k in range(order.size)})
    for other in ends[1:]:
        assert other.keys() == ends[0].keys()
        assert all(other[key] == pytest.approx(ends[0][key], rel=1e-9) for key in other)
    # forward branches rise, backward ones fall (gyroscopic splitting)
    for (pair, forward), value in ends[0].items():
        assert (value.imag > rest[2 * pair].imag) == forward


# ----------------------------------------------------------- two-mode model problems
def two_mode(width, *, omega0=100.0, slope=1.0, coalesce=False):
    """``solve`` for two modes near ``omega0``: diabatic frequencies ``omega0 +/- slope
    p`` coupled to a veering of width ``width`` (gap ``2 slope width``); or with
    ``coalesce``, ``lambda = i omega0 +/- sqrt(-p)``: two frequencies for p < 0, one
    frequency and growth rates +/- sqrt(p) for p > 0, a branch point at 0."""

    def solve(values):
        lam, vec = [], []
        for p in np.asarray(values, dtype=float):
            if coalesce:
                r = np.sqrt(complex(-p))
                l2 = np.array([1j * omega0 - 1j * r, 1j * omega0 + 1j * r])
                v2 = np.array([[1.0, 1.0], [-r, r]]) if p != 0 else np.eye(2)
            else:
                h = np.array([[slope * p, slope * width], [slope * width, -slope * p]])
                w, v = np.linalg.eigh(h)
                l2, v2 = 1j * (omega0 + w), v
            lam.append(l2)
            vec.append(v2.astype(complex))
        return Batch(np.array(lam), np.array(vec), np.eye(2))

    return solve


@pytest.mark.parametrize("width", [1e-2, 1e-1, 1.0])
def test_straddled_veering_is_resolved(width):
    """A veering one step straddles keeps the modes' frequency order (adiabatic), as a fine
    sweep finds it, by refinement (the two modes are the whole spectrum: no cluster)."""
    p = np.array([-4.0, 3.3, 9.0])  # one step straddles the veering at p = 0
    tr = track(two_mode(width), p)
    assert np.array_equal(tr.permutations, np.tile([0, 1], (3, 1)))  # adiabatic: rank kept
    fine = track(two_mode(width), np.linspace(-4.0, 9.0, 131))
    shared = [0, 73, 130]  # -4, 3.3, 9 in the fine sweep
    assert np.allclose(fine.parameters[shared], p)
    assert np.array_equal(fine.permutations[shared], tr.permutations)
    assert not tr.crossings
    assert tr.n_inserted > 0


def test_exact_crossing_costs_nothing_and_narrow_veering_is_a_crossing():
    p = np.array([-4.0, 3.3, 9.0])
    for width in (0.0, 1e-9):  # below min_step (1e-6 * 9)
        tr = track(two_mode(width), p)
        assert np.array_equal(tr.permutations[1:], [[1, 0], [1, 0]])  # diabatic
        assert len(tr.crossings) == 1
    assert track(two_mode(0.0), p).n_inserted == 0


def test_a_branch_point_is_crossed_by_the_fixed_rule_without_a_warning():
    """Two eigenvalues coalescing (a square-root branch point): no step resolves it, so it
    is recorded and crossed by the fixed rule, the same way at any resolution."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tr = track(two_mode(0.0, coalesce=True), np.array([-1.0, 0.3, 1.0]))
        finer = track(two_mode(0.0, coalesce=True), np.array([-1.0, -0.4, 0.3, 0.7, 1.0]))
    assert not tr.unresolved
    (a, b), = tr.branch_points  # one finest interval, at the branch point
    assert a < 0 < b and b - a < 1e-5
    np.testing.assert_array_equal(tr.eigenvalues, finer.eigenvalues[[0, 2, 4]])


def test_solve_is_called_in_batches_and_once_for_the_requested_points():
    calls = []
    inner = two_mode(0.05)

    def solve(values):
        calls.append(np.array(values))
        return inner(values)

    p = np.linspace(-6.0, 6.0, 7)
    tr = track(solve, p)
    np.testing.assert_array_equal(calls[0], p)
    assert sum(c.size for c in calls[1:]) == tr.n_inserted == tr.n_solved - p.size
    assert len(calls) - 1 <= 30  # one batch per refinement level
    assert all(c.size >= 1 for c in calls)


def test_well_separated_modes_cost_one_solve():
    calls = []
    inner = two_mode(5.0)

    def solve(values):
        calls.append(values)
        return inner(values)

    tr = track(solve, np.linspace(-1.0, 1.0, 11))
    assert len(calls) == 1 and tr.n_inserted == 0


def test_per_point_mass_and_input_errors():
    inner = two_mode(0.05)

    def solve(values):
        b = inner(values)
        mass = np.broadcast_to(2.0 * np.eye(2), (len(values), 2, 2))
        return Batch(b.eigenvalues, b.vectors, mass)

    tr = track(solve, np.array([-4.0, 3.3, 9.0]))
    assert np.array_equal(tr.permutations, np.tile([0, 1], (3, 1)))
    with pytest.raises(ModelError, match="increasing"):
        track(solve, [0.0, 0.0, 1.0])
    with pytest.raises(ModelError, match="Batch"):
        track(lambda v: None, [0.0, 1.0])
    with pytest.raises(ModelError, match="mass"):
        Batch(np.zeros((2, 2)), np.zeros((2, 2, 2)), np.eye(3))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        single = track(solve, [1.0])
    assert single.permutations.shape == (1, 2) and single.n_solved == 1


def test_a_flutter_onset_is_crossed_the_same_way_at_every_resolution():
    """At the boundary of a flutter region two eigenvalues coalesce and their shapes become
    one: no refinement can tell the branches apart, so a fixed rule crosses the branch
    point. Coarse (121) and fine (1201) stiffness sweeps of the lumped fan without
    Coriolis at 400 rad/s (flutter below 0.09 EI) then agree at every shared point, with
    no warning, and the sweep really is unstable there (the case is not trivial)."""
    from pathlib import Path

    from bladeshaft import Shaft, load_disk_npz, stiffness_sweep

    fan = load_disk_npz(Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz")
    rotor = Rotor(fan.truncated(4), Shaft.cantilever(5.6e6, 0.889))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        coarse = stiffness_sweep(rotor, np.geomspace(1e-3, 1e3, 121), 400.0, coriolis=False)
        fine = stiffness_sweep(rotor, np.geomspace(1e-3, 1e3, 1201), 400.0, coriolis=False)
    assert coarse.unstable.any()
    lam_c = coarse.growth_rate_1_s + 2j * np.pi * coarse.frequency_hz
    lam_f = (fine.growth_rate_1_s + 2j * np.pi * fine.frequency_hz)[::10]
    np.testing.assert_allclose(lam_c, lam_f, rtol=0, atol=1e-9 * np.abs(lam_f).max())


def test_an_ambiguity_no_refinement_resolves_warns_naming_the_interval():
    """Never silent: two distinct modes whose solver basis spins erratically (no shape
    correlation survives any step, and the shapes are distinct, not coalescing) stay
    unresolved, with one warning naming the intervals."""
    def solve(values):
        theta = np.pi * np.sin(1e9 * np.asarray(values))  # erratic at every scale
        c, s = np.cos(theta), np.sin(theta)
        vectors = np.stack([np.stack([c, s], axis=1), np.stack([-s, c], axis=1)], axis=2)
        lam = np.tile(1j * np.array([1.0, 1.5]), (len(values), 1))
        return Batch(eigenvalues=lam, vectors=vectors.astype(complex), mass=np.eye(2))

    with pytest.warns(BladeshaftWarning, match="ambiguous") as record:
        tr = track(solve, np.array([0.0, 1.0]), max_refinements=3)
    assert len(record) == 1 and tr.unresolved
    a, b = tr.unresolved[0]
    assert f"[{a:.6g}, {b:.6g}]" in str(record[0].message)


@pytest.mark.parametrize("kwargs, message", [
    (dict(max_refinements=2.0), r"max_refinements must be an integer; got 2.0"),
    (dict(max_refinements=True), r"max_refinements must be an integer; got True"),
    (dict(max_inserted=-1), r"max_inserted must be an integer >= 0"),
    (dict(spacing="lin"), r"spacing must be one of 'linear', 'log'"),
    (dict(min_step=float("nan")), r"min_step must be a finite number"),
    (dict(mac_min=True), r"mac_min must be a number; got True"),
    (dict(parameters=[1.0, 0.5]), r"parameters must be strictly increasing"),
    (dict(parameters=[[0.0, 1.0]]), r"parameters must have shape N"),
    (dict(parameters=[0.0, 1.0], spacing="log"), r"spacing 'log' needs parameters > 0"),
])
def test_track_refuses_bad_options_by_name(kwargs, message):
    """The tracker's options pass the package's validators: 2.0 and True are no integers."""
    kwargs = {"parameters": [0.0, 1.0], **kwargs}
    with pytest.raises(ModelError, match=message):
        track(lambda values: None, kwargs.pop("parameters"), **kwargs)

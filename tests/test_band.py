"""The band solver (issue 15) against full-order dense solves, and its mode counts.

The reference at every speed is the whole spectrum of the companion linearization of the
rotor's own ``M, C, K`` (``scipy.linalg.eig`` on the dense ``2n x 2n`` state matrix): the
band solver (sparse shift-invert Arnoldi, :mod:`bladeshaft.solve.band`), the counts
(:mod:`bladeshaft.solve.count`) and the tracker are none of them involved in it.

The rotors: a 30-element Timoshenko shaft carrying three identical flexible fans (the
lumped fan, 3 ND = 1 pairs each: near-degenerate clusters of modes, the hard case for
tracking and for Krylov solvers) and a rigid disk, on two bearings, order 142 (above
:data:`~bladeshaft.sweep.BAND_MIN_ORDER`): conservative (isotropic, undamped bearings) and
not (the first bearing anisotropic and damped).
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from bladeshaft.assembly import coefficients
from bladeshaft.errors import SolverError
from bladeshaft.inputs import load_disk_npz
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing, RigidDisk
from bladeshaft.solve import band, single_threaded_blas
from bladeshaft.solve.count import contour_count, sylvester_count
from bladeshaft.sweep import BAND_MIN_ORDER, campbell

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"
N_EL = 30
N_MODES = 16
SPEEDS = np.linspace(0.0, 1500.0, 11)
TOL = 1e-8  # the agreement with the full model, relative


@cache
def stages_rotor(damped: bool, bearings: bool = True) -> Rotor:
    """Three identical flexible fans and a rigid disk on a hollow steel shaft."""
    shaft = BeamShaft(np.linspace(0.0, 1.5, N_EL + 1), 0.12, 0.08, 211e9, 81.2e9, 7810.0,
                      shear=True)
    fan = load_disk_npz(FAN).truncated(3)
    disks = [MountedDisk(s, fan) for s in (9, 15, 21)]
    disks.append(RigidDisk(station=27, mass_kg=40.0, polar_inertia_kg_m2=1.2,
                           diametral_inertia_kg_m2=0.7))
    first = (dict(kxx=1.5e8, kyy=2.5e8, cxx=3e3, cyy=4e3) if damped
             else dict(kxx=2e8, kyy=2e8))
    supports = [Bearing(station=0, **first), Bearing(station=N_EL, kxx=2e8, kyy=2e8)]
    return Rotor(shaft=shaft, bearings=supports if bearings else [], disks=disks)


def full_spectrum(rotor: Rotor, speed_rad_s: float) -> np.ndarray:
    """Every eigenvalue with ``Im >= 0`` of the dense state matrix, ascending ``|lambda|``."""
    m, c, k = (a[0] for a in coefficients(rotor).batch(np.array([speed_rad_s])))
    n = m.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)],
                  [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
    with single_threaded_blas():
        lam = scipy.linalg.eigvals(a)
    scale = np.max(np.abs(lam))
    lam = lam[lam.imag >= -1e-9 * scale]
    lam.imag[np.abs(lam.imag) <= 1e-9 * scale] = 0.0
    return lam[np.argsort(np.abs(lam), kind="stable")]


def band_eigenvalues(sweep) -> np.ndarray:
    """The band's eigenvalues at each speed, ascending ``|lambda|`` (K, n_modes)."""
    lam = sweep.growth_rate_1_s + 2j * np.pi * sweep.frequency_hz
    out = []
    for row in lam:
        row = row[np.isfinite(row)]
        out.append(row[np.argsort(np.abs(row), kind="stable")])
    return np.array(out)


def test_the_rotor_is_solved_by_the_band_solver_by_default():
    order = coefficients(stages_rotor(True)).n_dof
    assert order == 4 * (N_EL + 1) + 3 * 2 * 3 == 142
    assert order >= BAND_MIN_ORDER


@pytest.mark.parametrize("damped", [False, True], ids=["conservative", "anisotropic damped"])
def test_band_is_the_lowest_modes_of_the_full_model(damped):
    rotor = stages_rotor(damped)
    sweep = campbell(rotor, SPEEDS, n_modes=N_MODES, solver="band")
    got = band_eigenvalues(sweep)
    assert got.shape == (SPEEDS.size, N_MODES)
    for i, speed in enumerate(SPEEDS):
        want = full_spectrum(rotor, speed)[:N_MODES]
        # the identical fans give pairs of modes closer than 1e-8: compare as sets, in order
        err = np.abs(got[i] - want) / np.abs(want)
        assert np.max(err) <= TOL, (speed, np.max(err))
    # every reported pair carries its backward error, under the bound
    finite = np.isfinite(sweep.frequency_hz)
    assert np.all(sweep.residual[finite] <= band.BACKWARD_ERROR_BOUND)
    assert np.all(sweep.verified[finite])
    if damped:  # growth rates are physics here: the bearing damping decays every mode
        assert np.all(sweep.growth_rate_1_s[finite] < 0.0)


@pytest.mark.parametrize("damped", [False, True], ids=["conservative", "anisotropic damped"])
def test_reported_pairs_are_eigenpairs_of_the_full_model(damped):
    """Each vector with its eigenvalue satisfies the dense quadratic problem to round-off."""
    rotor = stages_rotor(damped)
    speeds = SPEEDS[[0, 5, 10]]
    sweep = campbell(rotor, speeds, n_modes=N_MODES, solver="band")
    m, c, k = coefficients(rotor).batch(speeds)
    lam = sweep.growth_rate_1_s + 2j * np.pi * sweep.frequency_hz
    for i in range(speeds.size):
        cols = np.flatnonzero(np.isfinite(lam[i]))
        x = sweep.vectors[i][:, cols]
        li = lam[i, cols]
        r = m[i] @ x * li**2 + c[i] @ x * li + k[i] @ x
        norms = [np.linalg.norm(a, 1) for a in (m[i], c[i], k[i])]
        scale = (np.abs(li) ** 2 * norms[0] + np.abs(li) * norms[1] + norms[2])
        eta = np.linalg.norm(r, axis=0) / (scale * np.linalg.norm(x, axis=0))
        assert np.max(eta) <= 1e-10, (speeds[i], np.max(eta))


def test_max_frequency_band_is_every_mode_below_it():
    rotor = stages_rotor(True)
    top_hz = 150.0
    sweep = campbell(rotor, SPEEDS, max_frequency_hz=top_hz, solver="band")
    for i, speed in enumerate(SPEEDS):
        full = full_spectrum(rotor, speed)
        want = full[np.abs(full) <= 2 * np.pi * top_hz]
        row = sweep.growth_rate_1_s[i] + 2j * np.pi * sweep.frequency_hz[i]
        row = row[np.isfinite(row)]
        row = row[np.argsort(np.abs(row))]
        assert row.size == want.size, (speed, row.size, want.size)
        assert np.max(np.abs(row - want) / np.abs(want)) <= TOL


def test_free_free_rotor_rigid_modes_at_zero_then_the_flexible_ones():
    """Rigid-body modes deflated (reported at exactly zero), the flexible ones found.

    The band solver itself (:func:`~bladeshaft.solve.band.solve_band`) at rest; the
    tracked sweep through the zero-frequency passage is the next test.
    """
    rotor = stages_rotor(False, bearings=False)
    poly = coefficients(rotor)
    n_rigid = poly.rigid_body_modes.shape[1]
    assert n_rigid == 4  # two translations, two tilts
    solution = band.solve_band(poly, [0.0], n_modes=12)
    got = solution.eigenvalues[0][solution.in_band[0]]
    assert np.all(got[:n_rigid] == 0)
    full = full_spectrum(rotor, 0.0)
    # the dense solve finds the rigid-body roots at round-off (here below 1e-3 rad/s)
    flexible = full[np.abs(full) > 1e-6 * np.abs(full).max()][: 12 - n_rigid]
    assert np.max(np.abs(got[n_rigid:] - flexible) / np.abs(flexible)) <= TOL
    assert np.all(solution.residual[0][solution.in_band[0]] <= band.BACKWARD_ERROR_BOUND)
    assert list(solution.count_method) == ["not counted"]  # deflated, not found: said so


def test_free_free_rotor_band_sweep_is_the_dense_sweep(recwarn):
    """Spinning up from rest, a free rotor's tilt partners leave zero as the gyroscopic
    precession: the band reports the zero roots as the dense solver pairs them (four modes
    at rest, three spinning), so the tracked curves are the dense sweep's, column by
    column, and no interval is left ambiguous (before: a warning and 1024 inserted points
    per interval near rest)."""
    rotor = stages_rotor(False, bearings=False)
    band_sweep = campbell(rotor, SPEEDS, n_modes=12, solver="band")
    dense_sweep = campbell(rotor, SPEEDS, solver="dense")
    got = band_sweep.frequency_hz  # NaN where a curve is outside the band
    # the curves in the band at every speed are the dense sweep's columns (a curve that
    # enters the band from above takes a free column, not the dense one's)
    kept = np.all(np.isfinite(got), axis=0)
    assert np.sum(kept) >= 8
    got, want = got[:, kept], dense_sweep.frequency_hz[:, :kept.size][:, kept]
    assert np.array_equal(got == 0, want == 0)
    assert np.sum(want[0] == 0) == 4 and np.sum(want[1] == 0) == 3
    flexible = want > 0
    assert np.max(np.abs(got[flexible] - want[flexible]) / want[flexible]) <= TOL
    for row, full in zip(band_sweep.frequency_hz, dense_sweep.frequency_hz, strict=True):
        assert np.sum(np.isfinite(row)) >= 12
        np.testing.assert_allclose(np.sort(row[np.isfinite(row)])[:12], np.sort(full)[:12],
                                   rtol=TOL, atol=0)
    assert not [w for w in recwarn if "ambiguous" in str(w.message)]


def test_long_free_shaft_at_rest_keeps_every_flexible_mode_in_the_band():
    """A free-free shaft of 121 stations at rest: the translations' and tilts' Jordan
    partners (no damper or gyroscopic term touches them at rest) split off zero by round-off
    to about sqrt(eps) of the eigenvalue scale, past the zero threshold; the band then took
    one of them for a mode and dropped a member of the first bending pair (five zeros and
    30.45 Hz once, where the dense solve has four and the pair). Deflated with the rigid
    states, the band's 12 modes are the dense ones."""
    shaft = BeamShaft(positions_m=list(np.linspace(0.0, 3.0, 121)), outer_diameter_m=0.1,
                      inner_diameter_m=0.0, youngs_modulus_pa=2.1e11,
                      shear_modulus_pa=8.1e10, density_kg_m3=7850.0)
    rotor = Rotor(shaft=shaft, bearings=[],
                  disks=[RigidDisk(0, 50.0, 2.0, 1.0), RigidDisk(120, 80.0, 3.0, 1.6)])
    speeds = np.array([0.0])  # at rest: spinning, the tilts' partners leave zero anyway
    got = campbell(rotor, speeds, n_modes=12, solver="band").frequency_hz
    want = campbell(rotor, speeds, solver="dense").frequency_hz
    for row, full in zip(got, want, strict=True):
        mine, dense = np.sort(row[np.isfinite(row)])[:12], np.sort(full)[:12]
        assert np.array_equal(mine == 0, dense == 0)
        flexible = dense > 0
        np.testing.assert_allclose(mine[flexible], dense[flexible], rtol=TOL, atol=0)


def test_count_methods_say_which_speeds_were_counted():
    conservative = campbell(stages_rotor(False), SPEEDS, n_modes=N_MODES, solver="band")
    assert set(conservative.count_method) == {"Sylvester inertia"}
    damped = campbell(stages_rotor(True), SPEEDS, n_modes=N_MODES, solver="band")
    counted = np.flatnonzero(damped.count_method == "argument principle")
    assert list(counted) == [0, SPEEDS.size // 2, SPEEDS.size - 1]
    assert set(np.delete(damped.count_method, counted)) == {"not counted"}
    dense = campbell(stages_rotor(True), SPEEDS[:3], solver="dense")
    assert set(dense.count_method) == {"every mode solved"}


def _gap_radius(lam: np.ndarray, below: int) -> float:
    """A radius between the ``below``-th and the next root, in a gap of the spectrum."""
    size = np.sort(np.abs(lam))
    return 0.5 * (size[below - 1] + size[below])


@pytest.mark.parametrize("speed", [0.0, 900.0])
@pytest.mark.parametrize("below", [1, 7, 20])
def test_sylvester_count_is_the_number_of_frequencies_below(speed, below):
    rotor = stages_rotor(False)
    full = full_spectrum(rotor, speed)
    # a conservative point: every root on the imaginary axis; the gap between distinct ones
    freqs = np.unique(np.round(full.imag, 6))
    omega = 0.5 * (freqs[below - 1] + freqs[below]) if below < freqs.size else None
    m, c, k = coefficients(rotor).sparse_at(speed)
    want = int(np.sum(full.imag < omega))
    assert sylvester_count(m, c, k, omega) == want


@pytest.mark.parametrize("speed", [0.0, 1500.0])
def test_contour_count_is_the_number_of_roots_inside(speed):
    rotor = stages_rotor(True)
    full = full_spectrum(rotor, speed)
    m, c, k = coefficients(rotor).sparse_at(speed)
    for below in (4, 12):
        radius = _gap_radius(full, below)
        inside = full[np.abs(full) < radius]
        # a complex root counts with its conjugate; a real one once
        want = inside.size + int(np.sum(inside.imag > 0))
        assert contour_count(m, c, k, radius) == want
        # dividing out known roots (a solver's) changes nothing, even a wrong one: each
        # known root counts once, and winds back once if it is no root
        known = np.concatenate([inside[:2], inside[:2].conj()])
        assert contour_count(m, c, k, radius, known=known) == want
        fake = np.array([0.5 * radius * np.exp(0.6j), 0.5 * radius * np.exp(-0.6j)])
        assert contour_count(m, c, k, radius, known=np.concatenate([known, fake])) == want


@pytest.mark.parametrize("damped", [False, True], ids=["Sylvester", "argument principle"])
def test_a_mode_the_arnoldi_iteration_steps_over_is_caught(monkeypatch, damped):
    """A Krylov solve that converges and still skips a mode is refused, naming the speed."""
    real = band._arpack

    def skipping(speed, count, v0=None, wide=False):
        lam, states, zeros = real(speed, count + 1, v0, wide)
        keep = np.delete(np.arange(lam.size), 3)[:count]  # the 4th mode is never found
        return lam[keep], states[:, keep], zeros

    monkeypatch.setattr(band, "_arpack", skipping)
    with pytest.raises(SolverError, match=r"at 0 rad/s: .* a mode was missed"):
        campbell(stages_rotor(damped), SPEEDS, n_modes=N_MODES, solver="band")


def test_band_curves_do_not_depend_on_the_speed_grid():
    """Tracking guarantee kept: the curves of a coarse grid are those of a fine one."""
    rotor = stages_rotor(True)
    coarse = campbell(rotor, SPEEDS, n_modes=N_MODES, solver="band")
    fine_speeds = np.linspace(SPEEDS[0], SPEEDS[-1], 4 * (SPEEDS.size - 1) + 1)
    fine = campbell(rotor, fine_speeds, n_modes=N_MODES, solver="band")
    at = np.searchsorted(fine_speeds, SPEEDS)
    fine_f = fine.frequency_hz[at]
    for j in range(coarse.frequency_hz.shape[1]):
        curve = coarse.frequency_hz[:, j]
        ok = np.isfinite(curve)
        matches = [np.allclose(fine_f[ok, jj], curve[ok], rtol=1e-9, atol=0.0)
                   for jj in range(fine_f.shape[1])]
        assert any(matches), f"coarse curve {j} is no fine curve"


@pytest.mark.slow  # about 15 s
def test_a_band_of_nearly_every_mode_is_refused_or_solved_densely():
    """solver="band" says why it cannot; "auto" solves such a band densely by itself."""
    small = Rotor(shaft=BeamShaft(np.linspace(0.0, 1.0, 4), 0.1, 0.0, 211e9, 81.2e9, 7810.0),
                  bearings=[Bearing(station=0, kxx=1e8, kyy=1e8),
                            Bearing(station=3, kxx=1e8, kyy=1e8)])
    assert coefficients(small).n_dof == 16
    with pytest.raises(band.BandTooWide, match=r"the 12 lowest modes.*order 16.*'dense'"):
        campbell(small, [0.0, 10.0], n_modes=12, solver="band")
    rotor = stages_rotor(True)
    speeds = SPEEDS[[0, 10]]
    top_hz = 3000.0  # 38 modes: the band grows 12, 24, 48 and passes a third of 142
    sweep = campbell(rotor, speeds, max_frequency_hz=top_hz)
    assert set(sweep.count_method) == {"every mode solved"}
    for i, speed in enumerate(speeds):
        full = full_spectrum(rotor, speed)
        want = np.sort(full.imag[(full.imag > 0) & (full.imag <= 2 * np.pi * top_hz)])
        got = np.sort(2 * np.pi * sweep.frequency_hz[i][np.isfinite(sweep.frequency_hz[i])])
        assert got.size == want.size == 38
        assert np.max(np.abs(got - want) / want) <= TOL

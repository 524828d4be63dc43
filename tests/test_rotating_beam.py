"""Validation ladder 4: centrifugal stiffening of a rotating cantilever by the strip method.

References
----------
* Published table (hub radius 0), first and second flapwise modes,
  ``omega / sqrt(EI / (rho A L^4))`` against ``lambda = Omega sqrt(rho A L^4 / EI)``
  (Wright, Smith, Thresher & Wang 1982; :mod:`tests.reference.rotating_beam_table`).
* Hub radius = blade length: no table was at hand offline; the reference is a
  Chebyshev-collocation solve of the continuous rotating-beam equation
  (:mod:`tests.reference.beam`), which reproduces the published hub-radius-0 table to 2e-5.

The reduced model uses b = 6 hub-fixed lumped-beam modes (60 elements) on a 3-blade
rotor with a rigid shaft; flapwise motion has no Coriolis or spin-softening term, so only
the strip stiffening acts.
"""

import numpy as np
import pytest

from bladeshaft.assembly import assemble
from bladeshaft.model import Rotor, Shaft
from bladeshaft.solve import natural_modes
from tests.disks import beam_rotor_disk
from tests.reference.beam import rotating_beam_spectral
from tests.reference.rotating_beam_table import WRIGHT_1982_HUB0

PUBLISHED_HUB0 = WRIGHT_1982_HUB0


def _rotating_frequencies(disk, lam):
    sol = natural_modes(assemble(Rotor(disk, Shaft.rigid()), lam, frame="rotating"))
    # each ND = 1 pair appears twice (forward and backward, equal in the rotating frame)
    return 2 * np.pi * sol.frequency_hz[::2]


@pytest.fixture(scope="module")
def beam_disk_hub0():
    return beam_rotor_disk(hub_radius=0.0)


@pytest.mark.parametrize("lam", sorted(PUBLISHED_HUB0))
def test_strip_stiffening_matches_published_table_hub_radius_0(beam_disk_hub0, lam):
    got = _rotating_frequencies(beam_disk_hub0, lam)[:2]
    want = np.array(PUBLISHED_HUB0[lam])
    # discretization: 60 lumped elements, O(h^2) ~ 1e-4 on mode 1, 5e-4 on mode 2
    np.testing.assert_allclose(got, want, rtol=1e-3)


def test_spectral_reference_reproduces_published_table():
    for lam, want in PUBLISHED_HUB0.items():
        np.testing.assert_allclose(rotating_beam_spectral(lam, 0.0, 2), want, rtol=2e-5)


@pytest.mark.parametrize("lam", [0, 3, 6, 9, 12])
def test_strip_stiffening_hub_radius_equal_to_blade_length(lam):
    disk = beam_rotor_disk(hub_radius=1.0)
    got = _rotating_frequencies(disk, lam)[:2]
    np.testing.assert_allclose(got, rotating_beam_spectral(lam, 1.0, 2), rtol=1e-3)


def test_strip_error_converges_quadratically():
    """The strip and lumping error falls as h^2 (fitted slope of log error vs log h)."""
    ref = rotating_beam_spectral(12.0, 1.0, 1)[0]
    sizes = np.array([10, 20, 40])
    errors = [abs(_rotating_frequencies(beam_rotor_disk(hub_radius=1.0, n_elements=n), 12.0)[0]
                  - ref) / ref for n in sizes]
    slope = np.polyfit(np.log(1.0 / sizes), np.log(errors), 1)[0]
    assert 1.8 < slope < 2.3, (errors, slope)


def test_strip_masses_scale_the_tension():
    """Given strip masses equal to the point masses the default is reproduced; doubled,
    the stiffening doubles (the tension is linear in the outboard mass)."""
    import dataclasses

    def strip_stiffness(d):
        return d.integrals.strips[4:, 4:]

    disk = beam_rotor_disk(hub_radius=1.0, n_elements=10, n_modes=3)
    same = disk.mass[disk.radial_strips]
    base = strip_stiffness(disk)
    tol = 1e-13 * np.abs(base).max()
    np.testing.assert_allclose(
        strip_stiffness(dataclasses.replace(disk, radial_strip_mass=same)), base, atol=tol)
    np.testing.assert_allclose(
        strip_stiffness(dataclasses.replace(disk, radial_strip_mass=2 * same)), 2 * base,
        atol=2 * tol)


def test_another_strip_breakdown_reuses_every_integral_but_the_strips():
    """``with_strips`` on a disk whose integrals exist recomputes the strip term only; the
    result equals a disk built from scratch with those strips, term by term."""
    import dataclasses

    disk = beam_rotor_disk(hub_radius=1.0, n_elements=10, n_modes=3)
    _ = disk.integrals
    half = disk.radial_strips[:, ::2]
    fast = disk.with_strips(radial_strips=half)
    fresh = dataclasses.replace(disk, radial_strips=half)
    for f in dataclasses.fields(fast.integrals):
        a, b = getattr(fast.integrals, f.name), getattr(fresh.integrals, f.name)
        if b is None:  # this disk has no geometric stiffness
            assert a is None
            continue
        np.testing.assert_allclose(a, b, rtol=0, atol=1e-13 * np.abs(b).max())
    assert fast.integrals.mass is disk.integrals.mass  # shared, not recomputed

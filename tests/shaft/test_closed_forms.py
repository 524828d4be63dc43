"""Beam shafts against closed-form beam frequencies, with fitted convergence slopes.

References (each a textbook result, not this code's output):

* Euler-Bernoulli, pinned-pinned: ``omega_n = (n pi / L)^2 sqrt(E I / (rho A))``;
  free-free: ``omega_n = (beta_n L)^2 / L^2 sqrt(E I / (rho A))`` with
  ``cos(beta L) cosh(beta L) = 1`` (Blevins, *Formulas for Natural Frequency and Mode
  Shape*, Table 8-1); cantilever ``cos(beta L) cosh(beta L) = -1`` (1.8751, 4.6941);
  roots found here by bisection.
* Timoshenko, pinned-pinned (Timoshenko 1921; Han, Benaroya & Wei, J. Sound Vib. 225,
  1999): with ``w = W sin(k z)``, ``theta = Theta cos(k z)``, ``k = n pi / L``, the
  equations ``rho A w'' = kappa G A (w'' - theta')`` (time derivatives on the left) and
  ``rho I theta'' = E I theta'' + kappa G A (w' - theta)`` give
  ``(kappa G A k^2 - rho A w^2) (E I k^2 + kappa G A - rho I w^2) = (kappa G A k)^2``,
  the lower root being the bending frequency; ``kappa`` is Cowper's (1966) hollow circle.
* Spinning Rayleigh beam (rotary inertia and gyroscopics, no shear), pinned-pinned: mode
  ``n`` whirls at the roots of ``(rho A + rho I k^2) w^2 -+ rho J Omega k^2 w - E I k^4 = 0``,
  ``J = 2 I``; the upper sign is forward whirl (stiffened), the lower backward.

The Euler-Bernoulli cases without rotary inertia use ``rotary_inertia=False`` (the textbook
beam); the spinning case keeps it, as every shaft does.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
from scipy.optimize import brentq

from bladeshaft.shaft import BeamShaft, Bearing, ShaftSystem, section_properties, shear_coefficient
from tests.shaft.shaft_helpers import STEEL, complex_modes, fitted_slope, forward_fraction, keep

E, G, RHO = STEEL["youngs_modulus_pa"], STEEL["shear_modulus_pa"], STEEL["density_kg_m3"]
MESHES = (4, 8, 16, 32)
SECTIONS = {"solid": (0.05, 0.0), "hollow": (0.05, 0.03)}


def shaft(n_elements, length, outer, inner, **options):
    return BeamShaft(np.linspace(0.0, length, n_elements + 1), outer, inner, E, G, RHO,
                     **options)


def xz_plane(n_stations, pinned):
    """Indexes of ``u`` and ``phi_y`` (one bending plane), end ``u`` removed if pinned."""
    idx = [4 * i + j for i in range(n_stations) for j in (0, 3)]
    if pinned:
        idx = [i for i in idx if i not in (0, 4 * (n_stations - 1))]
    return idx


def plane_eigenvalues(s, pinned):
    idx = xz_plane(s.n_stations, pinned)
    return sla.eigh(keep(s.stiffness, idx), keep(s.mass, idx), eigvals_only=True)


def beam_roots(sign, count):
    """``beta L`` of ``cos(x) cosh(x) = sign``, one within 0.4 of each ``(j + 1/2) pi``.

    ``sign = 1``: free-free (j >= 1); ``sign = -1``: cantilever (j >= 0).
    """
    first = 1 if sign > 0 else 0
    return np.array([brentq(lambda x: np.cos(x) * np.cosh(x) - sign, (j + 0.5) * np.pi - 0.4,
                            (j + 0.5) * np.pi + 0.4) for j in range(first, first + count)])


@pytest.mark.parametrize("section", SECTIONS)
def test_euler_bernoulli_pinned_pinned_converges_as_h4(section):
    """First three frequencies: measured error 6.4e-8, 1.0e-6, 5.2e-6 at 32 elements,
    fitted slopes 4.00, 3.99, 3.97 over 8-32 elements (cubic Hermite: h^4 expected)."""
    outer, inner = SECTIONS[section]
    area, second = section_properties(outer, inner)
    length = 1.0
    exact = (np.arange(1, 4) * np.pi / length) ** 2 * np.sqrt(E * second / (RHO * area))
    errors = np.array([
        np.abs(np.sqrt(plane_eigenvalues(shaft(n, length, outer, inner, shear=False,
                                               rotary_inertia=False), True)[:3]) / exact - 1)
        for n in MESHES])
    assert np.all(errors[-1] < [1e-7, 2e-6, 1e-5])
    for mode in range(3):
        assert fitted_slope(MESHES[1:], errors[1:, mode]) == pytest.approx(4.0, abs=0.1)


@pytest.mark.parametrize("section", SECTIONS)
def test_euler_bernoulli_free_free_converges_as_h4(section):
    """Two rigid-body modes at zero, then the first three flexible frequencies: measured
    error 3.3e-7, 2.5e-6, 9.6e-6 at 32 elements, slopes 3.97, 3.93, 3.89 over 8-32."""
    outer, inner = SECTIONS[section]
    area, second = section_properties(outer, inner)
    length = 1.0
    exact = (beam_roots(1, 3) / length) ** 2 * np.sqrt(E * second / (RHO * area))
    errors = []
    for n in MESHES:
        w2 = plane_eigenvalues(shaft(n, length, outer, inner, shear=False,
                                     rotary_inertia=False), False)
        assert np.all(np.abs(w2[:2]) < 1e-8 * w2[2])  # rigid translation and tilt
        errors.append(np.abs(np.sqrt(w2[2:5]) / exact - 1))
    errors = np.array(errors)
    assert np.all(errors[-1] < [1e-6, 5e-6, 2e-5])
    for mode in range(3):
        assert fitted_slope(MESHES[1:], errors[1:, mode]) == pytest.approx(4.0, abs=0.15)


def test_cantilever_through_a_clamped_station():
    """A clamp removes all four coordinates of its station: the cantilever's first two
    frequencies in both planes (measured error 2.6e-8 and 1.0e-6 with 24 elements)."""
    length, outer, inner = 0.8, 0.04, 0.0
    area, second = section_properties(outer, inner)
    s = shaft(24, length, outer, inner, shear=False, rotary_inertia=False)
    system = ShaftSystem(s, bearings=[Bearing(0, clamped=True)])
    assert system.free.tolist() == list(range(4, 4 * 25))
    m, _, k = system.at(0.0)
    w = np.sqrt(sla.eigh(k, m, eigvals_only=True)[:4])
    exact = (beam_roots(-1, 2) / length) ** 2 * np.sqrt(
        E * second / (RHO * area))
    assert np.all(np.abs(w / np.repeat(exact, 2) - 1) < np.repeat([5e-8, 2e-6], 2))


def timoshenko_pinned_pinned(n, length, outer, inner):
    area, second = section_properties(outer, inner)
    nu = E / (2 * G) - 1
    m2 = (inner / outer) ** 2
    kappa = 6 * (1 + nu) * (1 + m2) ** 2 / ((7 + 6 * nu) * (1 + m2) ** 2 + (20 + 12 * nu) * m2)
    k, kga, ei = n * np.pi / length, kappa * G * area, E * second
    # (kga k^2 - rho A w2)(ei k^2 + kga - rho I w2) - (kga k)^2 = 0, a quadratic in w2
    roots = np.roots([RHO * area * RHO * second,
                      -(kga * k**2 * RHO * second + RHO * area * (ei * k**2 + kga)),
                      kga * k**2 * (ei * k**2 + kga) - (kga * k) ** 2])
    return np.sqrt(np.min(roots.real))


def test_timoshenko_pinned_pinned_converges_as_h2():
    """A stubby hollow beam (L / do = 5) where shear and rotary inertia lower the first
    three frequencies by 8, 23 and 37 % from Euler-Bernoulli.

    Measured error 5.0e-5, 5.5e-4, 1.9e-3 at 32 elements, fitted slopes 2.01, 2.01, 2.00
    over 8-32 elements: the interdependent-interpolation element (Nelson; Friswell et al.)
    interpolates the deflection by the static Timoshenko solution, whose shear strain
    ``-E I / (kappa G A) w'''`` is constant in each element, so the shear energy converges
    like h^2 (an Euler-Bernoulli element, Phi = 0, keeps h^4 above).
    """
    length, outer, inner = 0.5, 0.1, 0.06
    area, second = section_properties(outer, inner)
    exact = np.array([timoshenko_pinned_pinned(n, length, outer, inner) for n in (1, 2, 3)])
    euler = (np.arange(1, 4) * np.pi / length) ** 2 * np.sqrt(E * second / (RHO * area))
    assert np.all(exact / euler < [0.93, 0.78, 0.64])  # shear matters here
    errors = np.array([
        np.abs(np.sqrt(plane_eigenvalues(shaft(n, length, outer, inner, shear=True),
                                         True)[:3]) / exact - 1)
        for n in MESHES])
    assert np.all(errors[-1] < [6e-5, 6e-4, 2e-3])
    for mode in range(3):
        assert fitted_slope(MESHES[1:], errors[1:, mode]) == pytest.approx(2.0, abs=0.05)


def rayleigh_whirl(n, omega, length, outer, inner):
    """(forward, backward) whirl frequency of mode n of the spinning pinned Rayleigh beam."""
    area, second = section_properties(outer, inner)
    k = n * np.pi / length
    a, b, c = RHO * area + RHO * second * k**2, RHO * 2 * second * omega * k**2, E * second * k**4
    root = np.sqrt(b * b + 4 * a * c)
    return (b + root) / (2 * a), (root - b) / (2 * a)


@pytest.mark.parametrize("speed", [2000.0, 8000.0])
def test_spinning_rayleigh_beam_whirl_converges_as_h4(speed):
    """Forward and backward whirl of the first three modes of a spinning pinned-pinned
    hollow shaft (L = 0.6 m, do = 0.15 m): the gyroscopic split is 3 % and 12 % at 2000 and
    8000 rad/s. Measured error at 32 elements <= 6.8e-8 (mode 1), 1.1e-6 (2), 5.5e-6 (3);
    fitted slopes 3.97-4.00 over 8-32 elements. Whirl from the eigenvectors' forward
    content ``|X_u + i X_v|`` (every mode is purely one or the other here)."""
    length, outer, inner = 0.6, 0.15, 0.05
    exact = np.array([rayleigh_whirl(n, speed, length, outer, inner) for n in (1, 2, 3)])
    errors = []
    for n in MESHES:
        s = shaft(n, length, outer, inner, shear=False)
        last = 4 * n
        idx = [i for i in range(4 * (n + 1)) if i not in (0, 1, last, last + 1)]
        lam, vec = complex_modes(keep(s.mass, idx), speed * keep(s.gyroscopic, idx),
                                 keep(s.stiffness, idx))
        u = [j for j, i in enumerate(idx) if i % 4 == 0]
        v = [j for j, i in enumerate(idx) if i % 4 == 1]
        lam, vec = lam[:6], vec[:, :6]  # b1 < f1 < b2 < f2 < b3 < f3 here
        fraction = np.array([forward_fraction(vec[:, j], u, v) for j in range(6)])
        assert np.all(np.abs(fraction - 0.5) > 0.499)  # pure forward or backward
        assert np.max(np.abs(lam.real)) < 1e-12 * np.max(lam.imag)  # undamped
        forward, backward = lam.imag[fraction > 0.5], lam.imag[fraction < 0.5]
        errors.append(np.r_[forward / exact[:, 0] - 1, backward / exact[:, 1] - 1])
    errors = np.abs(np.array(errors))
    assert np.all(errors[-1] < np.tile([1e-7, 2e-6, 1e-5], 2))
    for mode in range(6):
        assert fitted_slope(MESHES[1:], errors[1:, mode]) == pytest.approx(4.0, abs=0.1)


@pytest.mark.parametrize("nu", [0.0, 0.3, 0.5])
def test_cowper_shear_coefficient_limits(nu):
    """Cowper (1966), Table 1: solid circle ``6 (1 + nu) / (7 + 6 nu)``, thin-walled tube
    ``2 (1 + nu) / (4 + 3 nu)`` (the hollow-circle formula at r = 0 and r -> 1)."""
    assert shear_coefficient(0.1, 0.0, nu) == pytest.approx(6 * (1 + nu) / (7 + 6 * nu),
                                                            rel=1e-15)
    assert shear_coefficient(0.1, 0.1 * (1 - 1e-9), nu) == pytest.approx(
        2 * (1 + nu) / (4 + 3 * nu), rel=1e-8)

"""Validation ladder 1: a rigid disk overhung on a cantilever shaft, in closed form.

Reference: the quartic of :mod:`tests.reference.rigid_rotor` (positive roots whirl
forward, negative roots backward).
"""

import numpy as np
import pytest

from bladeshaft.assembly import assemble
from bladeshaft.model import BladedDisk, Rotor, Shaft
from bladeshaft.solve import natural_modes
from bladeshaft.sweep import campbell
from tests.reference.rigid_rotor import overhung_rotor_whirl

N = 8
RADIUS, Z_OFFSET, POINT_MASS = 0.45, 0.12, 3.0
EI, LENGTH = 5.6e6, 0.889


def rigid_ring():
    angle = 2 * np.pi * np.arange(N) / N
    # two rings at different z so that Id and Ip are independent
    nodes = np.concatenate([
        np.c_[RADIUS * np.cos(angle), RADIUS * np.sin(angle), np.full(N, Z_OFFSET)],
        np.c_[0.2 * np.cos(angle + 0.3), 0.2 * np.sin(angle + 0.3), np.full(N, -0.05)],
    ])
    mass = np.r_[np.full(N, POINT_MASS), np.full(N, 1.5)]
    return BladedDisk(N, nodes, mass, np.zeros(0), np.zeros((0, 2, 2 * N, 3)))


def closed_form(omega):
    m = N * (POINT_MASS + 1.5)
    g = N * (POINT_MASS * Z_OFFSET + 1.5 * -0.05)
    ip = N * (POINT_MASS * RADIUS**2 + 1.5 * 0.2**2)
    idia = N * (POINT_MASS * Z_OFFSET**2 + 1.5 * 0.05**2) + ip / 2
    roots = overhung_rotor_whirl(EI, LENGTH, m, g, idia, ip, omega)
    return np.sort(roots[roots > 0]), np.sort(-roots[roots < 0])


@pytest.mark.parametrize("method", ["gyroscopic", "general"])
@pytest.mark.parametrize("omega", [0.0, 150.0, 400.0, 1500.0])
def test_rigid_overhung_rotor_matches_closed_form(omega, method):
    mats = assemble(Rotor(rigid_ring(), Shaft.cantilever(EI, LENGTH)), omega)
    sol = natural_modes(mats, method=method)
    fw, bw = closed_form(omega)
    f = 2 * np.pi * sol.frequency_hz
    got_fw = np.sort(f[sol.whirl == "forward"])
    got_bw = np.sort(f[sol.whirl == "backward"])
    if omega == 0.0:  # repeated roots: whirl undefined, compare the set;
        np.testing.assert_allclose(np.sort(f), np.sort(np.r_[fw, bw]), rtol=1e-10)
    else:
        np.testing.assert_allclose(got_fw, fw, rtol=1e-10)
        np.testing.assert_allclose(got_bw, bw, rtol=1e-10)
        np.testing.assert_allclose(np.sort(sol.forward_fraction), [0, 0, 1, 1], atol=1e-12)
    np.testing.assert_allclose(sol.growth_rate_1_s, 0, atol=1e-9 * f.max())


def test_rigid_disk_matrices_have_the_textbook_form():
    disk = rigid_ring()
    mats = assemble(Rotor(disk, Shaft.cantilever(EI, LENGTH)), 300.0)
    m = N * (POINT_MASS + 1.5)
    g = N * (POINT_MASS * Z_OFFSET + 1.5 * -0.05)
    ip = N * (POINT_MASS * RADIUS**2 + 1.5 * 0.2**2)
    idia = N * (POINT_MASS * Z_OFFSET**2 + 1.5 * 0.05**2) + ip / 2
    want_m = np.array([[m, 0, 0, g], [0, m, -g, 0], [0, -g, idia, 0], [g, 0, 0, idia]])
    np.testing.assert_allclose(mats.mass, want_m, rtol=1e-12, atol=1e-12 * m)
    want_c = np.zeros((4, 4))
    want_c[2, 3], want_c[3, 2] = 300.0 * ip, -300.0 * ip
    np.testing.assert_allclose(mats.damping, want_c, atol=1e-9 * ip * 300)
    np.testing.assert_allclose(mats.stiffness, Shaft.cantilever(EI, LENGTH).stiffness,
                               rtol=1e-12, atol=1e-6)


def test_campbell_tracks_forward_and_backward_branches_from_rest():
    """From the repeated roots at rest the tracked curves split into pure whirls."""
    speeds = np.linspace(0, 2000, 21)
    sw = campbell(Rotor(rigid_ring(), Shaft.cantilever(EI, LENGTH)), speeds)
    for j in range(4):
        ff = sw.forward_fraction[:, j]
        assert np.ptp(ff) < 1e-12 and min(ff[0], 1 - ff[0]) < 1e-12  # one whirl, rest too
    for k, omega in enumerate(speeds):
        fw, bw = closed_form(omega)
        for j in range(4):
            ref = fw if sw.forward_fraction[0, j] > 0.5 else bw
            assert np.min(np.abs(2 * np.pi * sw.frequency_hz[k, j] - ref)) < 1e-9 * ref.max()


def test_shaft_inertia_lumped_at_the_hub_equals_the_same_inertia_as_disk_points():
    """A ring of point masses at the hub attachment plane (z = 0) has m, Ip and Id = Ip/2;
    given instead as the shaft's lumped inertia it must give the same rotor."""
    angle = 2 * np.pi * np.arange(N) / N
    ring_r, ring_m = 0.3, 2.5
    extra = np.c_[ring_r * np.cos(angle), ring_r * np.sin(angle), np.zeros(N)]
    base = rigid_ring()
    both = BladedDisk(N, np.r_[base.nodes, extra], np.r_[base.mass, np.full(N, ring_m)],
                      np.zeros(0), np.zeros((0, 2, 3 * N, 3)))
    ip = N * ring_m * ring_r**2
    lumped = Shaft.cantilever(EI, LENGTH, mass_kg=N * ring_m, polar_inertia_kg_m2=ip,
                              diametral_inertia_kg_m2=ip / 2)
    for omega in (0.0, 700.0):
        a = natural_modes(assemble(Rotor(both, Shaft.cantilever(EI, LENGTH)), omega))
        b = natural_modes(assemble(Rotor(base, lumped), omega))
        np.testing.assert_allclose(b.frequency_hz, a.frequency_hz, rtol=1e-12)

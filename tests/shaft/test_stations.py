"""Rigid disks, bearings and shafts given as matrices, against the conventions in closed form.

* A slice of beam moving rigidly is a rigid disk: mass ``rho A L``, diametral inertia
  ``rho I L + m L^2 / 12`` about its centre, polar inertia ``rho J L = 2 rho I L`` with
  ``+Ip`` in the ``(phi_x, phi_y)`` entry of G, the sign a :class:`RigidDisk` uses.
* A rigid disk overhung on a massless cantilever (given as matrices, read from a
  ``shaft.npz`` file): the quartic ``(k11 - m w^2)(k44 - Id w^2 + Ip Omega w) = k14^2``,
  positive roots forward (gyroscopic stiffening), negative backward.
* A mass on a bearing ``f = -K x - C x'`` with ``kxy = -kyx = q``: with ``r = u + i v``,
  ``m r'' + c r' + (k - i q) r = 0``, so ``q > 0`` drives forward whirl.
* Tabulated coefficients: linear interpolation, by hand.
"""

from __future__ import annotations

import numpy as np
import pytest

from bladeshaft.shaft import (
    BeamShaft,
    Bearing,
    MatrixShaft,
    RigidDisk,
    ShaftSystem,
    element_matrices,
    load_shaft_npz,
    section_properties,
    station_matrices,
)
from tests.shaft.shaft_helpers import STEEL, complex_modes, forward_fraction

E, G, RHO = STEEL["youngs_modulus_pa"], STEEL["shear_modulus_pa"], STEEL["density_kg_m3"]


def rigid_motion_about_centre(length):
    """8 x 4: element coordinates of a rigid motion given at the element's mid-point."""
    t = np.zeros((8, 4))
    for end, z in ((0, -length / 2), (4, length / 2)):
        t[end + 0, 0], t[end + 0, 3] = 1.0, z     # u = u_c + z phi_y
        t[end + 1, 1], t[end + 1, 2] = 1.0, -z    # v = v_c - z phi_x
        t[end + 2, 2] = t[end + 3, 3] = 1.0
    return t


@pytest.mark.parametrize("shear", [True, False])
@pytest.mark.parametrize("length", [0.2, 1e-3])
def test_a_rigidly_moving_slice_is_a_rigid_disk(shear, length):
    outer, inner = 0.3, 0.1
    el = element_matrices(length, outer, inner, E, G, RHO, shear=shear)
    area, second = section_properties(outer, inner)
    m = RHO * area * length
    disk = RigidDisk(0, mass_kg=m, polar_inertia_kg_m2=2 * RHO * second * length,
                     diametral_inertia_kg_m2=RHO * second * length + m * length**2 / 12)
    t = rigid_motion_about_centre(length)
    # (the 1 mm Timoshenko slice has Phi = 2.7e5: its mass coefficients cancel to ~1e-12)
    np.testing.assert_allclose(t.T @ el.mass @ t, disk.mass_matrix, rtol=0,
                               atol=1e-11 * m)
    np.testing.assert_allclose(t.T @ el.gyroscopic @ t, disk.gyroscopic_matrix, rtol=0,
                               atol=1e-13 * disk.polar_inertia_kg_m2)
    assert disk.gyroscopic_matrix[2, 3] > 0  # +Ip at (phi_x, phi_y)
    np.testing.assert_allclose(t.T @ el.stiffness @ t, 0.0,
                               atol=1e-12 * np.max(np.abs(el.stiffness)))


def test_rigid_disks_add_on_their_station():
    shaft = BeamShaft([0.0, 0.3, 0.7], 0.05, 0.0, E, G, RHO)
    disks = [RigidDisk(1, 12.0, 0.2, 0.11), RigidDisk(1, 3.0, 0.05, 0.03)]
    system = ShaftSystem(shaft, rigid_disks=disks)
    dm = np.zeros((12, 12))
    dm[4:8, 4:8] = np.diag([15.0, 15.0, 0.14, 0.14])
    dg = np.zeros((12, 12))
    dg[6, 7], dg[7, 6] = 0.25, -0.25
    np.testing.assert_array_equal(system.mass - shaft.mass, dm)
    np.testing.assert_array_equal(system.gyroscopic - shaft.gyroscopic, dg)
    m, c, k, free = station_matrices(shaft, rigid_disks=disks, speed_rad_s=300.0)
    np.testing.assert_array_equal(c, 300.0 * (shaft.gyroscopic + dg))
    np.testing.assert_array_equal(k, shaft.stiffness)
    assert free.tolist() == list(range(12))


def cantilever_tip_stiffness(ei, length):
    """Literal 8 x 8 stiffness of a massless Euler-Bernoulli element (u, v, phi_x, phi_y)^2."""
    a, b, c, d = 12 * ei / length**3, 6 * ei / length**2, 4 * ei / length, 2 * ei / length
    k = np.zeros((8, 8))
    xz = [0, 3, 4, 7]  # u1, phi_y1, u2, phi_y2 with phi_y = du/dz
    k[np.ix_(xz, xz)] = [[a, b, -a, b], [b, c, -b, d], [-a, -b, a, -b], [b, d, -b, c]]
    yz = [1, 2, 5, 6]  # v1, phi_x1, v2, phi_x2 with phi_x = -dv/dz
    k[np.ix_(yz, yz)] = [[a, -b, -a, -b], [-b, c, b, d], [-a, b, a, b], [-b, d, b, c]]
    return k


def test_overhung_disk_on_a_shaft_file(tmp_path):
    ei, length, m, ip, i_d = 5.6e6, 0.889, 150.0, 40.0, 22.0
    path = tmp_path / "shaft.npz"
    np.savez(path, positions_m=[0.0, length], mass=np.zeros((8, 8)),
             stiffness=cantilever_tip_stiffness(ei, length))
    shaft = load_shaft_npz(path)
    system = ShaftSystem(shaft, [Bearing(0, clamped=True)], [RigidDisk(1, m, ip, i_d)])
    assert system.coordinates == ("u_1", "v_1", "phi_x_1", "phi_y_1")
    k11, k14, k44 = 12 * ei / length**3, -6 * ei / length**2, 4 * ei / length
    for speed in (0.0, 200.0, 600.0):
        quartic = (np.polynomial.Polynomial([k11, 0, -m])
                   * np.polynomial.Polynomial([k44, ip * speed, -i_d]) - k14**2)
        roots = np.sort(quartic.roots().real)
        lam, vec = complex_modes(*system.at(speed))
        w = lam.imag
        if speed == 0.0:
            np.testing.assert_allclose(w, np.sort(np.abs(roots)), rtol=1e-12)  # +-w pairs
            continue
        fraction = np.array([forward_fraction(vec[:, j], [0], [1]) for j in range(4)])
        assert np.all(np.abs(fraction - 0.5) > 0.4999)
        np.testing.assert_allclose(w[fraction > 0.5], np.sort(roots[roots > 0]), rtol=1e-12)
        np.testing.assert_allclose(w[fraction < 0.5], np.sort(-roots[roots < 0]), rtol=1e-12)


def test_cross_coupled_bearing_drives_forward_whirl():
    m, i_d, kt = 20.0, 0.5, 4e5           # kg, kg m^2, N m/rad (tilts kept finite)
    k, q, c = 1e7, 2e6, 300.0             # N/m, N/m, N s/m
    mass, stiffness = np.zeros((8, 8)), np.zeros((8, 8))
    mass[:4, :4] = np.diag([m, m, i_d, i_d])
    stiffness[2, 2] = stiffness[3, 3] = kt
    shaft = MatrixShaft([0.0, 0.1], mass, stiffness)
    bearing = Bearing(0, kxx=k, kxy=q, kyx=-q, kyy=k, cxx=c, cyy=c)
    system = ShaftSystem(shaft, [bearing, Bearing(1, clamped=True)])
    lam, vec = complex_modes(*system.at(0.0))
    tilt = np.sqrt(kt / i_d)
    translation = np.abs(lam.imag - tilt) > 1e-6 * tilt
    lam, vec = lam[translation], vec[:, translation]
    # m s^2 + c s + (k - i q) = 0 (r = u + i v): its Im > 0 root whirls forward, the
    # conjugate of its Im < 0 root backward.
    roots = np.roots([m, c, k - 1j * q])
    forward, backward = roots[roots.imag > 0][0], np.conj(roots[roots.imag < 0][0])
    fraction = np.array([forward_fraction(vec[:, j], [0], [1]) for j in range(2)])
    np.testing.assert_allclose(lam[fraction > 0.5], [forward], rtol=1e-12)
    np.testing.assert_allclose(lam[fraction < 0.5], [backward], rtol=1e-12)
    assert forward.real > 0 > backward.real  # q / (2 sqrt(m k)) exceeds c / (2 m)


def test_tabulated_bearing_interpolates_linearly():
    b = Bearing(2, kxx=[1e6, 2e6, 4e6], kxy=5e5, kyx=[0.0, -1e5, -3e5], kyy=[2e6, 2e6, 3e6],
                cxx=[10.0, 20.0, 60.0], speeds_rad_s=[0.0, 100.0, 300.0], name="B2")
    k, c = b.coefficients(200.0)
    np.testing.assert_allclose(k, [[3e6, 5e5], [-2e5, 2.5e6]], rtol=1e-15)
    np.testing.assert_allclose(c, [[40.0, 0.0], [0.0, 0.0]], rtol=1e-15)
    k, c = b.coefficients(300.0)  # the table's ends are inside it
    np.testing.assert_allclose(k, [[4e6, 5e5], [-3e5, 3e6]], rtol=0)
    k, _ = b.coefficients(25.0)
    np.testing.assert_allclose(k[0, 0], 1.25e6, rtol=1e-15)


def test_bearings_add_on_u_v_and_a_clamp_removes_its_station():
    shaft = BeamShaft([0.0, 0.4, 0.9], [0.06, 0.05], 0.02, E, G, RHO)
    b1 = Bearing(1, kxx=1e7, kxy=2e6, kyx=-1e6, kyy=3e7, cxx=100.0, cxy=5.0, cyx=-4.0,
                 cyy=200.0)
    b2 = Bearing(1, kxx=1e6, cyy=50.0)
    system = ShaftSystem(shaft, [b1, b2, Bearing(2, clamped=True),
                                 Bearing(2, kxx=1e9)])  # ignored: its station is clamped
    np.testing.assert_array_equal(system.free, np.arange(8))
    m, c, k = system.at(150.0)
    dk, dc = np.zeros((8, 8)), np.zeros((8, 8))
    dk[4:6, 4:6] = [[1.1e7, 2e6], [-1e6, 3e7]]
    dc[4:6, 4:6] = [[100.0, 5.0], [-4.0, 250.0]]
    np.testing.assert_array_equal(k - shaft.stiffness[:8, :8], dk)
    np.testing.assert_allclose(c - 150.0 * shaft.gyroscopic[:8, :8], dc, rtol=0, atol=1e-12)
    np.testing.assert_array_equal(m, shaft.mass[:8, :8])


def test_free_free_rotor_has_rigid_body_modes():
    """No bearings: two translations and two tilts at zero frequency (at rest)."""
    shaft = BeamShaft(np.linspace(0.0, 1.0, 11), 0.05, 0.02, E, G, RHO)
    system = ShaftSystem(shaft, rigid_disks=[RigidDisk(5, 10.0, 0.1, 0.06)])
    m, _, k = system.at(0.0)
    w2 = np.sort(np.linalg.eigvals(np.linalg.solve(m, k)).real)
    assert np.all(np.abs(w2[:4]) < 1e-8 * w2[4])
    assert w2[4] > 0

"""Rotating-frame interference data (:func:`bladeshaft.fe.nodal_diameter_campbell`).

References: at rest the nonrotating sector solve (:func:`nodal_diameter_frequencies`);
at speed a direct prestressed sector eigensolve written out here
(``solve_harmonic(sector, 1, n, stiffness=K + Omega^2 (kron(K_sigma, I_3) - S))``, the
matrices taken from the prestress module, not from the code under test); and the sign
of the centrifugal stiffening of the flap family (Southwell: ``f^2 = f_0^2 + s Omega^2``
with ``s > 0`` for flapwise bending, e.g. Wright et al., J. Appl. Mech. 49, 1982).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from bladeshaft.errors import ModelError
from bladeshaft.fe import (
    BladedDiskParams,
    BladeGeometry,
    DiskGeometry,
    MeshResolution,
    nodal_diameter_campbell,
    nodal_diameter_frequencies,
    sector_mesh,
)
from bladeshaft.fe.cyclic import cyclic_sector, solve_harmonic
from bladeshaft.fe.prestress import sector_prestress, spin_softening_matrix

SPEEDS = np.array([0.0, 1500.0, 3000.0])  # rad/s; first (flap) family 350 Hz at rest
N_MODES = 3


def _params():
    return BladedDiskParams(
        n_blades=5,
        disk=DiskGeometry(
            hub_radius_m=0.04, rim_radius_m=0.12, thickness_m=0.03, axial_offset_m=0.01
        ),
        blade=BladeGeometry(
            span_m=0.1,
            chord_m=0.02,
            thickness_m=0.004,
            stagger_rad=0.4,
            twist_rad=0.3,
            tip_thickness_m=0.003,
        ),
        resolution=MeshResolution(n_radial=2, n_tangential=3, n_span=3, n_chord=1),
    )


@pytest.fixture(scope="module")
def campbell():
    return nodal_diameter_campbell(_params(), SPEEDS, N_MODES)


def test_shapes_and_metadata(campbell):
    assert campbell.n_blades == 5
    np.testing.assert_array_equal(campbell.nodal_diameters, [0, 1, 2])
    np.testing.assert_array_equal(campbell.speeds_rad_s, SPEEDS)
    f = campbell.frequency_hz
    assert f.shape == (SPEEDS.size, 3, N_MODES)
    assert np.all(np.diff(f, axis=-1) >= 0.0)
    assert not f.flags.writeable


def test_at_rest_equals_nodal_diameter_frequencies(campbell):
    ref = nodal_diameter_frequencies(_params(), N_MODES)
    for j, k in enumerate(campbell.nodal_diameters):
        np.testing.assert_allclose(campbell.frequency_hz[0, j], ref[int(k)], rtol=1e-9)


def test_nd1_matches_direct_prestressed_sector_solve(campbell):
    sector = cyclic_sector(sector_mesh(_params()))
    _, _, k_sigma = sector_prestress(sector)
    g = sp.kron(k_sigma, sp.eye(3)) - spin_softening_matrix(
        sector.basis, sector.material.density_kg_m3
    )
    for i, omega in enumerate(SPEEDS):
        direct = solve_harmonic(sector, 1, N_MODES, stiffness=sector.stiffness + omega**2 * g)
        np.testing.assert_allclose(campbell.frequency_hz[i, 1], direct.frequency_hz, rtol=1e-6)


def test_first_family_stiffens_with_speed(campbell):
    f1 = campbell.frequency_hz[:, :, 0]  # (speed, nd): the first (flapwise) family
    assert np.all(np.diff(f1, axis=0) > 0.0)
    # a visible effect at the top speed (Omega / 2 pi = 477 Hz > f_0): more than 10 %
    assert np.all(f1[-1] > 1.1 * f1[0])


def test_invalid_arguments_are_refused():
    with pytest.raises(ModelError, match="speeds_rad_s"):
        nodal_diameter_campbell(_params(), [0.0, np.nan], 2)
    with pytest.raises(ModelError, match="nodal diameters"):
        nodal_diameter_campbell(_params(), [0.0], 2, nodal_diameters=[3])
    with pytest.raises(ModelError, match="n_modes"):
        nodal_diameter_campbell(_params(), [0.0], 0)

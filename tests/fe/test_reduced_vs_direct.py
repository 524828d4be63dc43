"""Reduced coupled model against the direct full-order FE solve of the whole rotor.

Reference: :mod:`bladeshaft.fe.direct`, every DOF of the full-annulus FE model of a
3-blade disk plus the four hub coordinates, rotating frame, isotropic cantilever shaft,
centrifugal prestress included, solved by ARPACK shift-invert; the ND = 1 modes are
picked by their harmonic content. The reduced model gets the ND = 1 pairs of the same FE
model. With all of them and the consistent mass it must agree to solver round-off; lumping
the mass or truncating the basis must show (the table of errors against b is printed by
``benchmarks/reduced_vs_direct.py``: 1.4e-3 at b = 1, 1.9e-4 at b = 8, 3e-7 at b = 32,
4e-10 with all 360 pairs; lumped mass levels off at 6.5e-4).
"""

import numpy as np
import pytest

from bladeshaft import BladedDisk, Rotor, Shaft, assemble, fe, natural_modes
from bladeshaft.fe.cyclic import (
    cyclic_sector,
    full_annulus,
)
from bladeshaft.fe.geometry import sector_mesh
from bladeshaft.fe.prestress import sector_prestress
from bladeshaft.model import cantilever_stiffness
from tests.reference.fe_direct import (
    annulus_vector_matrix,
    direct_rotating_eigen,
    every_nd1_pair_disk,
    nd1_content,
)

SPEED = 300.0  # rad/s
K_SHAFT = cantilever_stiffness(2.0e4, 0.5)
N_COMPARED = 6  # lowest coupled rotating-frame frequencies compared


def small_rotor_params():
    return fe.BladedDiskParams(
        n_blades=3,
        disk=fe.DiskGeometry(hub_radius_m=0.05, rim_radius_m=0.2, thickness_m=0.08,
                             axial_offset_m=0.02),
        blade=fe.BladeGeometry(span_m=0.25, chord_m=0.06, thickness_m=0.006,
                               stagger_rad=0.4),
        resolution=fe.MeshResolution(n_radial=1, n_span=2, n_chord=1),
    )


@pytest.fixture(scope="module")
def model():
    disk, sector, annulus, k_sigma = every_nd1_pair_disk(small_rotor_params())
    k_full = annulus_vector_matrix(sector, annulus, sector.stiffness)
    lam_d, vec, free = direct_rotating_eigen(sector, annulus, k_full, K_SHAFT, SPEED, 14,
                                             k_sigma_sector=k_sigma)
    nd1 = nd1_content(annulus, vec, free)
    assert np.all((nd1 < 1e-6) | (nd1 > 1 - 1e-6))  # each mode one harmonic family
    direct = np.sort(lam_d[nd1 > 0.5].imag)[:N_COMPARED]
    return disk, direct


def reduced_rotating(disk):
    sol = natural_modes(assemble(Rotor(disk, Shaft.matrix(K_SHAFT)), SPEED))
    lam = np.where(sol.forward_fraction > 0.5, sol.eigenvalues - 1j * SPEED,
                   sol.eigenvalues + 1j * SPEED)
    lam = np.r_[lam, lam.conj()]
    return np.sort(lam[lam.imag > 0].imag)[:N_COMPARED]


def test_all_nd1_pairs_with_consistent_mass_equal_the_direct_solve(model):
    disk, direct = model
    err = np.max(np.abs(reduced_rotating(disk) / direct - 1))
    assert err < 1e-8, err  # ARPACK shift-invert round-off on a 1300-DOF pencil (4e-10)


def test_consistent_not_lumped_mass_matches_the_direct_solve(model):
    """With 32 pairs the consistent model is at 3e-7; lumping the same mass costs 6e-4."""
    disk, direct = model
    disk = disk.truncated(32)
    lumped = BladedDisk(disk.n_blades, disk.nodes, disk.mass, disk.frequency_hz, disk.modes,
                        geometric_stiffness=disk.geometric_stiffness)
    err_consistent = np.max(np.abs(reduced_rotating(disk) / direct - 1))
    err_lumped = np.max(np.abs(reduced_rotating(lumped) / direct - 1))
    assert err_lumped > 100 * err_consistent, (err_lumped, err_consistent)


def test_truncated_basis_converges_to_the_direct_solve(model):
    disk, direct = model
    errors = [np.max(np.abs(reduced_rotating(disk.truncated(b)) / direct - 1))
              for b in (1, 2, 4, 8)]
    assert errors[-1] < errors[0] / 3 and errors[-1] < 1e-3, errors


def test_harmonic1_block_equals_the_full_annulus_solve(model):
    """The exact harmonic +1 restriction (sector size) against the full annulus."""
    from tests.reference.fe_direct import harmonic1_rotating_eigen

    _, direct = model
    params = small_rotor_params()
    sector = cyclic_sector(sector_mesh(params))
    annulus = full_annulus(sector)
    _, _, k_sigma = sector_prestress(sector)
    lam = harmonic1_rotating_eigen(sector, annulus, K_SHAFT, SPEED, 0.0, 10,
                                   k_sigma_sector=k_sigma)
    h1 = np.sort(lam[lam.imag > 0].imag)[:N_COMPARED]
    np.testing.assert_allclose(h1, direct, rtol=1e-9)

"""Validation ladder 3: the reduced model is exact when all ND = 1 modes are kept.

Reference: ``reference/full_order.py``, the full-order linearized equations of a small
lumped cyclic truss in the rotating frame, with every DOF of every point, built from the
exact derivatives of the kinematics (successive rotations, as in the seed paper) and
checked there against finite differences of the exact kinetic energy. The reduced model
(hub coordinates + all ND = 1 pairs) is solved in the fixed frame; on an isotropic shaft
each mode is a pure whirl, and a forward (backward) mode at ``lambda`` appears in the
rotating frame at ``lambda - i Omega`` (``lambda + i Omega``). Those must be eigenvalues of
the full-order system, to round-off. The full-order system also holds the other ND
families, which do not couple with the shaft.
"""

import numpy as np
import pytest

from bladeshaft import truss as lumped
from bladeshaft.assembly import assemble
from bladeshaft.model import BladedDisk, Rotor, Shaft, cantilever_stiffness
from bladeshaft.solve import natural_modes
from tests.disks import tiny_truss
from tests.reference.full_order import full_order_matrices, rotating_eigenvalues


def _disk(truss, n_pairs, geometric=False):
    data = lumped.hub_fixed_modes(truss, n_pairs, geometric_stiffness=geometric)
    return BladedDisk(**{k: v for k, v in data.items()
                         if k not in ("radial_strips", "tangential_strips")})


def general_isotropic_shaft():
    """Symmetric and commuting with J: blocks a I, e I and a coupling c I + d J, c != 0."""
    a, e, c, d = 3.0e5, 2.0e4, 1.5e4, -4.0e4
    j = np.array([[0.0, -1.0], [1.0, 0.0]])
    coupling = c * np.eye(2) + d * j
    return np.block([[a * np.eye(2), coupling], [coupling.T, e * np.eye(2)]])


def _max_mismatch(reduced_rot, full):
    """Largest relative distance from a reduced rotating-frame eigenvalue to the full set."""
    scale = np.max(np.abs(full))
    return max(np.min(np.abs(full - lam)) / scale for lam in reduced_rot)


def _reduced_in_rotating_frame(rotor, omega):
    sol = natural_modes(assemble(rotor, omega))
    fw = sol.forward_fraction
    if omega > 0:  # at rest the pairs are repeated roots and the whirl is undefined
        assert np.all(np.minimum(fw, 1 - fw) < 1e-9)  # isotropic: pure whirls
    lam = np.where(fw > 0.5, sol.eigenvalues - 1j * omega, sol.eigenvalues + 1j * omega)
    return np.r_[lam, lam.conj()]


CASES = {
    "cantilever": lambda: cantilever_stiffness(2.0e4, 0.6),
    "general isotropic 4x4": general_isotropic_shaft,
}


@pytest.mark.parametrize("geometric", [False, True], ids=["no prestress", "geometric"])
@pytest.mark.parametrize("shaft", sorted(CASES))
@pytest.mark.parametrize("n_blades, n_free", [(3, 2), (5, 3)])
def test_reduced_equals_full_order_rotating_frame(n_blades, n_free, shaft, geometric):
    truss = tiny_truss(n_blades, n_free)
    n_pairs = 3 * n_free  # every ND = 1 pair of the model
    disk = _disk(truss, n_pairs, geometric)
    k_shaft = CASES[shaft]()
    k_sigma = lumped.geometric_stiffness_matrix(truss) if geometric else None
    for omega in (0.0, 35.0, 120.0):
        full = rotating_eigenvalues(*full_order_matrices(truss, omega, k_shaft, k_sigma))
        rotor = Rotor(disk, Shaft.matrix(k_shaft))
        reduced = _reduced_in_rotating_frame(rotor, omega)
        assert reduced.size == 2 * (4 + 2 * n_pairs)
        err = _max_mismatch(reduced, full)
        assert err < 1e-10, (omega, err)


def test_truncated_basis_is_not_exact():
    """Control: dropping pairs loses exactness, so the test above can fail."""
    truss = tiny_truss(5, 3)
    disk = _disk(truss, 9).truncated(4)
    k_shaft = cantilever_stiffness(2.0e4, 0.6)
    full = rotating_eigenvalues(*full_order_matrices(truss, 120.0, k_shaft))
    reduced = _reduced_in_rotating_frame(Rotor(disk, Shaft.matrix(k_shaft)), 120.0)
    assert _max_mismatch(reduced, full) > 1e-6


def test_rigid_shaft_rotating_frame_output_matches_full_order():
    """frame = "rotating" on a rigid shaft is the hub-clamped full-order spectrum."""
    truss = tiny_truss(4, 2)
    disk = _disk(truss, 6, geometric=True)
    k_sigma = lumped.geometric_stiffness_matrix(truss)
    omega = 80.0
    m, g, k = full_order_matrices(truss, omega, np.eye(4), k_sigma)
    full = rotating_eigenvalues(m[4:, 4:], g[4:, 4:], k[4:, 4:])  # hub clamped
    sol = natural_modes(assemble(Rotor(disk, Shaft.rigid()), omega, frame="rotating"))
    lam = np.r_[sol.eigenvalues, sol.eigenvalues.conj()]
    assert _max_mismatch(lam, full) < 1e-10

"""Stress of the FE disk's mode pairs at the quadrature points of one sector.

The stress is linear in the displacement, so a forced response's stress amplitude is the
sum of each pair coordinate's modal stress weighted by the coordinate's disk-frame
amplitude (:mod:`bladeshaft.response`). By cyclic symmetry a travelling-wave combination of
an ND = 1 pair has the same von Mises amplitude in every sector, so one sector suffices:
sector copy 0, whose frame is the disk frame (no rotation of the components). Its points are
found among the disk's points by position (the disk must come from these parameters), the
displacement of every mode member gathered there, and the Cauchy stress recovered at the
quadrature points with :func:`bladeshaft.fe.prestress.stress_field`.

Cost: the sector mesh and its vector basis only (no assembly, no solve): 0.3 s for the
E3-like fan of the examples, so it is recomputed on demand rather than cached.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from bladeshaft.errors import ModelError

from .elasticity import DEFAULT_INTORDER, scalar_basis, vector_basis
from .geometry import BladedDiskParams, sector_mesh
from .prestress import stress_field

__all__ = ["VOIGT", "sector_modal_stress"]

VOIGT = ((0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1))
"""Stress components in Voigt order: ``xx, yy, zz, yz, xz, xy``."""


def sector_modal_stress(params: BladedDiskParams, nodes: np.ndarray, modes: np.ndarray,
                        *, tolerance: float = 1e-7) -> tuple[np.ndarray, np.ndarray]:
    """Stress per unit modal coordinate of every mode member on sector copy 0.

    Parameters
    ----------
    params : BladedDiskParams
        The FE disk's parameters.
    nodes : (P, 3) array
        The disk's points (full annulus, disk frame), as built from ``params``.
    modes : (b, 2, P, 3) array
        Cos and sin members of each pair, as the coupled model uses them (canonical).
    tolerance : float
        A sector point must lie within ``tolerance`` times the disk's size of a disk point.

    Returns
    -------
    stress : (2b, 6, Q) array
        Cauchy stress [Pa] per unit modal coordinate, Voigt order (:data:`VOIGT`), members
        ``c1, s1, c2, ...``, at the ``Q = n_elements * n_quadrature`` points of the sector.
    points : (Q, 3) array
        Those quadrature points [m].

    Raises
    ------
    ModelError
        If the sector's points are not among ``nodes`` (another model's disk).
    """
    if not isinstance(params, BladedDiskParams):
        raise ModelError(f"params must be a BladedDiskParams; got {type(params).__name__}")
    nodes = np.asarray(nodes, dtype=float)
    modes = np.asarray(modes, dtype=float)
    mesh = sector_mesh(params).mesh
    basis = vector_basis(mesh, DEFAULT_INTORDER)
    points = scalar_basis(mesh, DEFAULT_INTORDER).doflocs.T
    distance, index = cKDTree(nodes).query(points)
    size = float(np.max(np.linalg.norm(nodes, axis=1)))
    if distance.max() > tolerance * size:
        raise ModelError("the FE sector's points are not the disk's points: the disk was not "
                         "built from these parameters")
    members = modes.reshape(-1, *modes.shape[2:])  # (2b, P, 3)
    out = np.empty((members.shape[0], 6, basis.nelems * basis.X.shape[1]))
    for j, member in enumerate(members):
        sigma = stress_field(basis, params.material, member[index])  # (3, 3, ne, nq)
        out[j] = np.stack([sigma[a, b].ravel() for a, b in VOIGT])
    where = np.asarray(basis.global_coordinates()).reshape(3, -1).T
    return out, np.ascontiguousarray(where)

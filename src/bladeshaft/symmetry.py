"""Cyclic and rotational symmetry: the helpers every layer shares.

- :func:`rotation_z`: the 3 x 3 rotation about the shaft axis ``+z``.
- :func:`sector_permutation` and :func:`sector_shift`: the point map of the rotation by one
  sector, ``2 pi / N``, and that rotation applied to a displacement field.
- :func:`pair_rotation`: ``J``, the quarter turn on every coordinate pair ``(u, v)``,
  ``(phi_x, phi_y)``, ``(qc_n, qs_n)``; the frame change and the whirl use it.
- :func:`engine_order_nodal_diameter`: the nodal diameter an engine order excites on a
  disk of ``N`` sectors (aliasing).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.spatial import cKDTree

from .errors import ModelError

__all__ = ["rotation_z", "sector_permutation", "sector_shift", "pair_rotation",
           "engine_order_nodal_diameter"]


def rotation_z(angle_rad: float) -> np.ndarray:
    """3 x 3 rotation by ``angle_rad`` about ``+z``."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def sector_permutation(nodes: np.ndarray, n_blades: int, tolerance: float) -> np.ndarray:
    """Index map of the sector shift: point ``p`` moves to point ``perm[p]``.

    Rotating the assembly by ``2 pi / n_blades`` about ``z`` takes the equilibrium
    position of point ``p`` to that of point ``perm[p]``.

    Raises
    ------
    ModelError
        If some point has no image within ``tolerance`` times the disk's largest
        radius, i.e. the points are not cyclic-symmetric with ``n_blades`` sectors.
    """
    size = max(float(np.max(np.linalg.norm(nodes, axis=1), initial=0.0)), 1e-300)
    shifted = nodes @ rotation_z(2.0 * np.pi / n_blades).T
    distance, perm = cKDTree(nodes).query(shifted)
    bad = np.flatnonzero(distance > tolerance * size)
    if bad.size:
        p = int(bad[0])
        raise ModelError(
            f"disk.nodes are not cyclic-symmetric with n_blades = {n_blades}: point {p} at "
            f"{np.round(nodes[p], 6).tolist()} m has no image under a rotation by 360/"
            f"{n_blades} deg ({bad.size} such points)"
        )
    if np.unique(perm).size != perm.size:
        raise ModelError("disk.nodes contains coincident points; every point must be unique")
    return perm


def sector_shift(field: np.ndarray, perm: np.ndarray, n_blades: int) -> np.ndarray:
    """The displacement field ``field`` (P, 3) rotated with the assembly by one sector.

    ``out[perm[p]] = R(2 pi / N) field[p]``: what the deformed assembly looks like after
    the rotation, sampled at the (permuted) points.
    """
    out = np.empty_like(field)
    out[perm] = field @ rotation_z(2.0 * np.pi / n_blades).T
    return out


@lru_cache(maxsize=64)
def pair_rotation(n_pairs: int) -> np.ndarray:
    """``J``: block-diagonal ``[[0, -1], [1, 0]]`` on ``n_pairs`` coordinate pairs (read-only)."""
    j = np.kron(np.eye(n_pairs), np.array([[0.0, -1.0], [1.0, 0.0]]))
    j.setflags(write=False)
    return j


def engine_order_nodal_diameter(order: int, n_blades: int) -> int:
    """Nodal diameter excited by engine order ``order`` on ``n_blades`` sectors.

    A stationary ``k``-lobed distortion seen by ``N`` blades excites the harmonic
    ``k mod N``, folded onto ``0 ... N // 2`` (the zigzag of the ZZENF diagram).
    """
    k = int(order) % int(n_blades)
    return min(k, int(n_blades) - k)

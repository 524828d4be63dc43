"""Sparse matrices of a truss disk: stiffness, mass, sector shift, geometric stiffness.

DOFs point-major ``3 p + (x, y, z)``, SI units (N/m, kg); no clamping applied.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from bladeshaft._validate import as_float
from bladeshaft.errors import ModelError
from bladeshaft.symmetry import rotation_z

from .model import TrussDisk

__all__ = ["stiffness_matrix", "mass_matrix", "shift_operator", "geometric_stiffness_matrix"]

def _block_pattern(springs: np.ndarray, blocks: np.ndarray, n_points: int) -> sp.csr_matrix:
    """Assemble per-spring 3x3 blocks B as [[B, -B], [-B, B]] on (a, b)."""
    a, b = springs[:, 0], springs[:, 1]
    i3 = np.arange(3)
    rows, cols, vals = [], [], []
    for pa, pb, sign in ((a, a, 1.0), (b, b, 1.0), (a, b, -1.0), (b, a, -1.0)):
        r = 3 * pa[:, None, None] + i3[None, :, None]
        c = 3 * pb[:, None, None] + i3[None, None, :]
        rows.append(np.broadcast_to(r, blocks.shape).ravel())
        cols.append(np.broadcast_to(c, blocks.shape).ravel())
        vals.append((sign * blocks).ravel())
    n = 3 * n_points
    if not rows:
        return sp.csr_matrix((n, n))
    return sp.csr_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))), shape=(n, n)
    )


def _directions(truss: TrussDisk) -> tuple[np.ndarray, np.ndarray]:
    d = truss.nodes[truss.springs[:, 1]] - truss.nodes[truss.springs[:, 0]]
    length = np.linalg.norm(d, axis=1)
    return d / length[:, None], length


def stiffness_matrix(truss: TrussDisk) -> sp.csr_matrix:
    """Truss stiffness, N/m, (3P, 3P) sparse, DOFs point-major (x, y, z); no clamping."""
    e, _ = _directions(truss)
    blocks = truss.spring_stiffness[:, None, None] * e[:, :, None] * e[:, None, :]
    return _block_pattern(truss.springs, blocks, truss.n_points)


def mass_matrix(truss: TrussDisk) -> sp.dia_matrix:
    """Lumped mass matrix, kg, (3P, 3P) diagonal sparse."""
    return sp.diags(np.repeat(truss.mass, 3))


def shift_operator(truss: TrussDisk) -> sp.csr_matrix:
    """Sector shift T (3P, 3P): ``(T d)[sector_perm[p]] = R_z(beta) d[p]``.

    T rotates a displacement field with the assembly by ``+beta``; it commutes with the
    stiffness and mass matrices and ``T^N = I``.
    """
    p = truss.n_points
    r = rotation_z(truss.sector_angle)
    i3 = np.arange(3)
    rows = 3 * truss.sector_perm[:, None, None] + i3[None, :, None]
    cols = 3 * np.arange(p)[:, None, None] + i3[None, None, :]
    vals = np.broadcast_to(r, (p, 3, 3))
    return sp.csr_matrix(
        (vals.ravel(), (np.broadcast_to(rows, (p, 3, 3)).ravel(),
                        np.broadcast_to(cols, (p, 3, 3)).ravel())),
        shape=(3 * p, 3 * p),
    )


def geometric_stiffness_matrix(truss: TrussDisk, speed_rad_s: float = 1.0) -> sp.csr_matrix:
    """Truss geometric stiffness of the static centrifugal prestress, per Omega^2.

    Solves the linear static problem ``K u = f`` on the non-clamped points with the
    centrifugal load ``f_p = m_p Omega^2 (x_p, y_p, 0)`` (N) at spin speed
    ``Omega = speed_rad_s``, takes the spring tensions ``N = k e . (u_b - u_a)`` and
    assembles ``N / L (I - e e^T)`` on the 3x3 blocks (pattern ``[[G, -G], [-G, G]]``). The
    prestress is linear in ``Omega^2``, so the returned matrix, divided by ``Omega^2``, is
    independent of the speed up to round-off; units N/m per (rad/s)^2, shape (3P, 3P),
    DOFs as :func:`stiffness_matrix`.
    """
    speed = as_float(speed_rad_s, name="speed_rad_s")
    if speed == 0.0:
        raise ModelError("speed_rad_s must be nonzero (the prestress is scaled by 1/Omega^2)")
    free = truss.free_dofs
    f = (truss.mass[:, None] * speed**2 * truss.nodes * np.array([1.0, 1.0, 0.0])).ravel()
    kff = stiffness_matrix(truss)[free][:, free].tocsc()
    u = np.zeros(3 * truss.n_points)
    with threadpool_limits(1):
        try:
            u[free] = spla.splu(kff).solve(f[free])
        except RuntimeError as exc:  # singular factor
            raise ModelError(f"truss stiffness with the clamped points removed is singular "
                             f"(a mechanism): {exc}") from exc
    e, length = _directions(truss)
    du = u.reshape(-1, 3)[truss.springs[:, 1]] - u.reshape(-1, 3)[truss.springs[:, 0]]
    tension = truss.spring_stiffness * np.einsum("ij,ij->i", e, du)
    blocks = (tension / length)[:, None, None] * (np.eye(3)[None] - e[:, :, None] * e[:, None, :])
    return _block_pattern(truss.springs, blocks, truss.n_points) / speed**2

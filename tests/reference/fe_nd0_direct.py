"""Direct full-order solve of an FE disk whose rigid hub is free in axial translation and twist.

The ND = 0 counterpart of :mod:`tests.reference.fe_direct`: every DOF of every non-hub
point of the full annulus (the elastic stiffness assembled from rotated copies of the
sector, no cyclic constraint, no modal truncation) beside the hub's axial translation
``w`` and twist ``theta_z``, which carry the hub points rigidly, on an axial and a
torsional spring, in the rotating frame. With ``Mc`` the scalar consistent mass,
``S = [e_z]x``, ``P = diag(1, 1, 0)`` and ``B = [e_z, S Q, I_free]`` the rigid hub fields
and the free DOFs, as the Lagrangian of ``r = w e_z + R_z(theta) (Q + d)`` gives::

    M = B^T (Mc x I3) B,   G = 2 Omega B^T (Mc x S) B,
    K = K_elastic + K_springs + Omega^2 K_sigma - Omega^2 (B^T (Mc x P) B + H)

``H`` the Hessian of ``sum_pq Mc_pq (P Q_p) . r2_q``, ``r2 = theta S d + 1/2 theta^2 S^2 Q``:
``H[theta, d_q,k] = (Mc P Q)_q . (S e_k)`` and ``H[theta, theta] = -(P Q)^T (Mc x I3) (P Q)``.
Its ND = 0 part is its restriction to the sector-invariant fields (the hub coordinates and,
for each free point of copy 0 and each component ``e_k``, the field ``R(j beta) e_k`` on
that point's image in every copy ``j``; built here from the annulus' point numbering, not
from the cyclic constraint of the sector solve), an exact restriction: the cyclic system
leaves those fields invariant, so its eigenvalues are exactly the ND = 0 family coupled to
``w`` and ``theta_z`` (as ``nd0_full_order.py`` does for the lumped truss).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
from threadpoolctl import threadpool_limits

from bladeshaft.fe.cyclic import CyclicSector, FullAnnulus
from bladeshaft.symmetry import rotation_z

__all__ = ["nd0_direct_matrices", "sector_invariant_basis", "nd0_direct_eigenvalues"]

_S = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
_P = np.diag([1.0, 1.0, 0.0])


def nd0_direct_matrices(sector: CyclicSector, annulus: FullAnnulus, stiffness_full,
                        hub_stiffness_2x2, speed_rad_s: float, *, k_sigma_sector=None,
                        coriolis: bool = True):
    """Sparse full-order ``(M, G, K)`` on ``[w, theta_z, free DOFs]`` and the free points."""
    nodes = annulus.nodes
    n_pts = nodes.shape[0]
    mc = sp.csr_matrix(annulus.scalar_mass)
    free = np.flatnonzero(~annulus.hub)
    free_dof = (3 * free[:, None] + np.arange(3)).ravel()
    sel = sp.csr_matrix((np.ones(free_dof.size), (free_dof, np.arange(free_dof.size))),
                        shape=(3 * n_pts, free_dof.size))
    hub = np.zeros((n_pts, 3, 2))
    hub[:, 2, 0] = 1.0                         # w: every point moves along e_z
    hub[:, :, 1] = nodes @ _S.T                # theta_z: e_z x Q
    b = sp.hstack([sp.csr_matrix(hub.reshape(3 * n_pts, 2)), sel]).tocsr()
    op = lambda a: sp.kron(mc, sp.csr_matrix(a)).tocsr()  # noqa: E731
    omega = float(speed_rad_s)
    m = (b.T @ op(np.eye(3)) @ b).tocsr()
    g = (2.0 * omega * (b.T @ op(_S) @ b)).tocsr()
    soft = (b.T @ op(_P) @ b).tolil()
    pq = nodes.copy()
    pq[:, 2] = 0.0
    mc_pq = mc @ pq
    h = sp.lil_matrix(soft.shape)
    for k in range(3):  # theta x (d_q = e_k): (Mc P Q)_q . (e_z x e_k)
        cols = 2 + 3 * np.arange(free.size) + k
        h[1, cols] = mc_pq[free] @ (_S @ np.eye(3)[k])
    h = h.tocsr()
    h = (h + h.T).tolil()
    h[1, 1] = -float(np.sum(pq * mc_pq))
    k_free = stiffness_full[free_dof][:, free_dof]
    if k_sigma_sector is not None:
        ks = sp.kron(annulus.assemble(k_sigma_sector), sp.eye(3)).tocsr()
        k_free = k_free + omega**2 * ks[free_dof][:, free_dof]
    k = sp.bmat([[sp.csr_matrix(np.asarray(hub_stiffness_2x2, dtype=float)), None],
                 [None, k_free]], format="csr")
    k = (k - omega**2 * (soft.tocsr() + h.tocsr())).tocsr()
    return m, (g if coriolis else sp.csr_matrix(g.shape)), k, free


def sector_invariant_basis(annulus: FullAnnulus, free: np.ndarray) -> sp.csr_matrix:
    """``(2 + 3 F, 2 + 3 F / N)`` orthonormal basis of ``[w, theta_z, invariant fields]``."""
    n_sec = annulus.n_sectors
    pu = annulus.unique_points.size
    beta = 2.0 * np.pi / n_sec
    column_of = -np.ones(annulus.nodes.shape[0], dtype=np.int64)
    column_of[free] = np.arange(free.size)
    reps = free[free < pu]                     # the free points of copy 0
    rows, cols, vals = [0, 1], [0, 1], [1.0, 1.0]
    for i, p in enumerate(reps):
        for j in range(n_sec):
            image = j * pu + p                 # copy j holds point p rotated by j beta
            rot = rotation_z(j * beta)
            for k in range(3):
                for a in range(3):
                    if rot[a, k] != 0.0:
                        rows.append(2 + 3 * column_of[image] + a)
                        cols.append(2 + 3 * i + k)
                        vals.append(rot[a, k] / np.sqrt(n_sec))
    assert np.all(column_of[np.add.outer(np.arange(n_sec) * pu, reps)] >= 0)
    return sp.csr_matrix((vals, (rows, cols)), shape=(2 + 3 * free.size, 2 + 3 * reps.size))


def nd0_direct_eigenvalues(sector, annulus, stiffness_full, hub_stiffness_2x2, speed_rad_s,
                           **options) -> np.ndarray:
    """Every eigenvalue of the full-order system's ND = 0 part (dense, inverted first-order form).

    The FE stiffness spans ~13 decades, so the plain companion pencil loses the lowest
    roots (4e-4 here); with ``mu = 1 / lambda``, ``(mu^2 K + mu G + M) x = 0`` and the
    companion matrix ``[[0, I], [-K^-1 M, -K^-1 G]]`` the lowest roots are its largest
    eigenvalues, which ``eigvals`` returns to working precision.
    """
    m, g, k, free = nd0_direct_matrices(sector, annulus, stiffness_full, hub_stiffness_2x2,
                                        speed_rad_s, **options)
    z = sector_invariant_basis(annulus, free)
    m_r, g_r, k_r = ((z.T @ a @ z).toarray() for a in (m, g, k))
    n = m_r.shape[0]
    with threadpool_limits(1):
        lu = sla.lu_factor(k_r)
        companion = np.block([[np.zeros((n, n)), np.eye(n)],
                              [-sla.lu_solve(lu, m_r), -sla.lu_solve(lu, g_r)]])
        mu = sla.eigvals(companion)
    return 1.0 / mu


def harmonic0_rotating_matrices(sector: CyclicSector, hub_stiffness_2x2, speed_rad_s: float,
                                *, k_sigma_sector=None, coriolis: bool = True):
    """The same full-order system restricted to its ND = 0 part at sector size (sparse).

    The counterpart of :func:`tests.reference.fe_direct.harmonic1_rotating_matrices` for
    harmonic 0: the coordinates ``(w, theta_z, q)``, ``q`` the sector's harmonic-0 DOFs
    (the cyclic constraint of :func:`bladeshaft.fe.cyclic.cyclic_transform`), every block
    ``N W^T A_sector W`` with ``W = [e_z, e_z x Q, T]`` (a full-annulus form, the fields
    matched across the cyclic faces). No modal truncation: for models too large for
    :func:`nd0_direct_matrices` (checked equal to it on a small one).
    """
    from bladeshaft.fe.cyclic import cyclic_transform

    n_sec = sector.n_sectors
    t, _ = cyclic_transform(sector, 0)
    pts = sector.points
    ps = pts.shape[0]
    w_w = np.tile([0.0, 0.0, 1.0], ps)
    w_t = (pts @ _S.T).ravel()
    w = sp.hstack([sp.csc_matrix(w_w[:, None]), sp.csc_matrix(w_t[:, None]), t]).tocsc()
    mc = sp.csr_matrix(sector.scalar_mass)
    op = lambda a: sp.kron(mc, sp.csr_matrix(a)).tocsr()  # noqa: E731
    form = lambda a, left=w, right=w: (n_sec * (left.T @ a @ right)).tocsr()  # noqa: E731
    omega = float(speed_rad_s)
    m = form(op(np.eye(3)))
    g = 2.0 * omega * form(op(_S)) if coriolis else sp.csr_matrix(m.shape)
    soft = form(op(_P)).tolil()
    pq = pts.copy()
    pq[:, 2] = 0.0
    h_tq = n_sec * (pq.ravel() @ (op(_S) @ t))          # (P Q) . (e_z x d), Mc-weighted
    soft[1, 2:] = soft[1, 2:] + h_tq[None, :]
    soft[2:, 1] = soft[2:, 1] + np.asarray(h_tq).reshape(-1, 1)
    soft[1, 1] = soft[1, 1] - n_sec * float(pq.ravel() @ (op(np.eye(3)) @ pq.ravel()))
    k_sec = sector.stiffness
    if k_sigma_sector is not None:
        k_sec = k_sec + omega**2 * sp.kron(k_sigma_sector, sp.eye(3))
    n = w.shape[1]
    k = sp.lil_matrix((n, n))
    k[2:, 2:] = form(k_sec, t, t)
    k[:2, :2] = np.asarray(hub_stiffness_2x2, dtype=float)
    k = (k.tocsr() - omega**2 * soft.tocsr()).tocsr()
    return m, g, k


def harmonic0_lowest(sector, hub_stiffness_2x2, speed_rad_s, n_eig, **options) -> np.ndarray:
    """The ``n_eig`` lowest frequencies ``Im(lambda) > 0`` [rad/s] of the harmonic-0 system
    (ARPACK shift-invert at 0, :func:`tests.reference.fe_direct.quadratic_shift_invert`)."""
    from tests.reference.fe_direct import quadratic_shift_invert

    m, g, k = harmonic0_rotating_matrices(sector, hub_stiffness_2x2, speed_rad_s, **options)
    lam, _ = quadratic_shift_invert(m, g, k, 0.0, 2 * n_eig + 2)
    return np.sort(lam[lam.imag > 0].imag)[:n_eig]

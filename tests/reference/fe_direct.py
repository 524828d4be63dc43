"""Direct full-order solve of the whole FE rotor in the rotating frame (the reference).

Every DOF of every non-hub point of the full annulus is a coordinate, beside the four hub
(shaft-tip) coordinates ``u, v, phi_x, phi_y`` expressed in the rotating frame; the
shaft is isotropic, so its stiffness is the same in both frames. With ``Mc`` the scalar
consistent mass, ``S = [z]x``, ``P = diag(1, 1, 0)`` and ``B = [R, I_free]`` the rigid hub
fields and the free DOFs::

    M = B^T (Mc x I3) B,   G = 2 Omega B^T (Mc x S) B,
    K = K_elastic + K_shaft + Omega^2 K_sigma - Omega^2 (B^T (Mc x P) B + H)

(``H``: the Hessian of the centrifugal second-order terms, theory note), all sparse. The
lowest eigenvalues come from ARPACK in shift-invert mode on the first-order form. Used to
check the reduced coupled model (:mod:`bladeshaft.assembly`) against a solve with no modal
truncation.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import LinearOperator, eigs, splu
from threadpoolctl import threadpool_limits

from bladeshaft.fe.cyclic import CyclicSector, FullAnnulus, sector_shift
from bladeshaft.symmetry import rotation_z

__all__ = ["every_nd1_pair_disk", "annulus_vector_matrix", "direct_rotating_eigen",
           "direct_rotating_matrices", "harmonic1_rotating_eigen", "harmonic1_rotating_matrices",
           "nd1_content", "quadratic_shift_invert"]

_S = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]])
_P = np.diag([1.0, 1.0, 0.0])


def annulus_vector_matrix(sector: CyclicSector, annulus: FullAnnulus,
                          sector_matrix: sp.spmatrix) -> sp.csr_matrix:
    """Full-annulus assembly of a vector sector matrix (``3 P_s x 3 P_s``).

    Copy ``j`` is the sector rotated by ``j beta``: its blocks are ``R_j K R_j^T``.
    """
    n_sec, ps = annulus.n_sectors, sector.n_points
    n_total = 3 * annulus.nodes.shape[0]
    rows, cols, vals = [], [], []
    for j in range(n_sec):
        rot = sp.kron(sp.eye(ps), rotation_z(j * sector.sector_angle_rad))
        kj = sp.coo_matrix(rot @ sector_matrix @ rot.T)
        dof = (3 * annulus.sector_to_global[j][:, None] + np.arange(3)).ravel()
        rows.append(dof[kj.row])
        cols.append(dof[kj.col])
        vals.append(kj.data)
    return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                         shape=(n_total, n_total))


def _tilt_tilt_hessian(nodes: np.ndarray, scalar_mass) -> np.ndarray:
    """(2, 2) Hessian in (phi_x, phi_y) of sum_pq Mc_pq (P Q_p) . 1/2 theta x (theta x Q_q)."""
    pq = nodes.copy()
    pq[:, 2] = 0.0
    s2 = (pq.T @ (scalar_mass @ nodes))[:2, :2]
    return 0.5 * (s2 + s2.T) - np.trace(s2) * np.eye(2)


def _hub_fields(nodes: np.ndarray) -> np.ndarray:
    """(3P, 4): unit translations u, v and the small-tilt fields e_x x Q, e_y x Q."""
    p = nodes.shape[0]
    out = np.zeros((p, 3, 4))
    out[:, 0, 0] = 1.0
    out[:, 1, 1] = 1.0
    out[:, 1, 2], out[:, 2, 2] = -nodes[:, 2], nodes[:, 1]
    out[:, 0, 3], out[:, 2, 3] = nodes[:, 2], -nodes[:, 0]
    return out.reshape(3 * p, 4)


def direct_rotating_matrices(sector: CyclicSector, annulus: FullAnnulus, stiffness_full,
                             shaft_stiffness, speed_rad_s: float, *, k_sigma_sector=None,
                             scalar_mass=None):
    """Sparse full-order ``(M, G, K)`` in the rotating frame and the free-point indexes."""
    nodes = annulus.nodes
    n_pts = nodes.shape[0]
    mc = sp.csr_matrix(annulus.scalar_mass if scalar_mass is None else scalar_mass)
    free = np.flatnonzero(~annulus.hub)
    free_dof = (3 * free[:, None] + np.arange(3)).ravel()
    sel = sp.csr_matrix((np.ones(free_dof.size), (free_dof, np.arange(free_dof.size))),
                        shape=(3 * n_pts, free_dof.size))
    b = sp.hstack([sp.csr_matrix(_hub_fields(nodes)), sel]).tocsr()
    op = lambda a: sp.kron(mc, sp.csr_matrix(a)).tocsr()  # noqa: E731
    omega = float(speed_rad_s)
    m = (b.T @ op(np.eye(3)) @ b).tocsr()
    g = (2.0 * omega * (b.T @ op(_S) @ b)).tocsr()
    soft = (b.T @ op(_P) @ b).tolil()
    # Hessian of sum_pq Mc_pq (P Q_p) . r2_q: tilt x free-DOF and tilt x tilt blocks
    pq = nodes.copy()
    pq[:, 2] = 0.0
    h = sp.lil_matrix(soft.shape)
    mc_pq = mc @ pq  # (P, 3): (Mc P Q)_q
    for k in range(3):  # the free DOF d_q = e_k couples with tilt a by (e_k x (Mc P Q)_q)_a
        cross = np.cross(np.eye(3)[k], mc_pq[free])
        cols = 4 + 3 * np.arange(free.size) + k
        h[2, cols] = cross[:, 0]
        h[3, cols] = cross[:, 1]
    h = h.tocsr()
    h = (h + h.T).tolil()
    h[2:4, 2:4] = _tilt_tilt_hessian(nodes, mc)
    k_free = stiffness_full[free_dof][:, free_dof]
    if k_sigma_sector is not None:
        ks = sp.kron(annulus.assemble(k_sigma_sector), sp.eye(3)).tocsr()
        k_free = k_free + omega**2 * ks[free_dof][:, free_dof]
    k = sp.bmat([[sp.csr_matrix(np.asarray(shaft_stiffness, dtype=float)), None],
                 [None, k_free]], format="csr")
    k = (k - omega**2 * (soft.tocsr() + h.tocsr())).tocsr()
    return m, g, k, free


def quadratic_shift_invert(m, g, k, sigma: complex, n_eig: int):
    """The ``n_eig`` eigenvalues of ``(lambda^2 M + lambda G + K) x = 0`` nearest ``sigma``.

    ARPACK on ``(A - sigma B)^-1 B`` of the first-order form ``A = [[0, I], [-K, -G]]``,
    ``B = diag(I, M)``, applied with one sparse LU of the n x n matrix
    ``Q = K + sigma G + sigma^2 M`` (not of the 2n x 2n pencil): for ``(A - sigma B) (x, y) =
    (a, b)``, ``x = -Q^-1 (b + (G + sigma M) a)`` and ``y = a + sigma x``.

    Returns ``(eigenvalues, vectors)``, the vectors' displacement part (n, n_eig).
    """
    n = m.shape[0]
    complex_input = np.iscomplex(sigma) or any(np.iscomplexobj(a.data) for a in (m, g, k))
    dtype = complex if complex_input else float
    q = (k + sigma * g + sigma**2 * m).astype(dtype).tocsc()
    gm = (g + sigma * m).astype(dtype).tocsr()
    with threadpool_limits(1):
        lu = splu(q, permc_spec="MMD_AT_PLUS_A")  # Q is structurally symmetric (FE)

        def matvec(z):
            a, b = z[:n], m @ z[n:]
            x = -lu.solve(b + gm @ a)
            return np.concatenate([x, a + sigma * x])

        op = LinearOperator((2 * n, 2 * n), matvec=matvec, dtype=dtype)
        nu, vec = eigs(op, k=n_eig, which="LM")
    return sigma + 1.0 / nu, vec[:n]


def direct_rotating_eigen(sector: CyclicSector, annulus: FullAnnulus, stiffness_full,
                          shaft_stiffness, speed_rad_s: float, n_eig: int, *,
                          k_sigma_sector=None, scalar_mass=None):
    """Lowest ``n_eig`` eigenvalues (Im > 0) and eigenvectors of the full-order rotor.

    Returns ``(eigenvalues, vectors, free)``: ``vectors`` (4 + 3 P_free, n) complex.
    """
    m, g, k, free = direct_rotating_matrices(sector, annulus, stiffness_full, shaft_stiffness,
                                             speed_rad_s, k_sigma_sector=k_sigma_sector,
                                             scalar_mass=scalar_mass)
    lam, vec = quadratic_shift_invert(m, g, k, 0.0, 2 * n_eig)
    keep = lam.imag > 0
    lam, vec = lam[keep], vec[:, keep]
    order = np.argsort(lam.imag)
    return lam[order], vec[:, order], free


def nd1_content(annulus: FullAnnulus, vectors: np.ndarray, free: np.ndarray) -> np.ndarray:
    """Share of each full-order eigenvector's disk part in the harmonics +/- 1.

    The sector shift ``S`` has eigenvalues ``exp(i k beta)``; the projection on
    ``k = +/- 1`` is ``(1/N) sum_j (exp(-i beta j) + exp(i beta j)) S^j``.
    """
    n_sec = annulus.n_sectors
    n_pts = annulus.nodes.shape[0]
    beta = 2 * np.pi / n_sec
    out = np.empty(vectors.shape[1])
    for i in range(vectors.shape[1]):
        field = np.zeros((n_pts, 3), dtype=complex)
        field[free] = vectors[4:, i].reshape(-1, 3)
        proj = np.zeros_like(field)
        shifted = field
        for j in range(n_sec):
            proj += 2 * np.cos(beta * j) * shifted / n_sec
            shifted = sector_shift(annulus, shifted)
        out[i] = np.linalg.norm(proj) ** 2 / max(np.linalg.norm(field) ** 2, 1e-300)
    return out


def harmonic1_rotating_matrices(sector: CyclicSector, annulus: FullAnnulus, shaft_stiffness,
                                speed_rad_s: float, *, k_sigma_sector=None):
    """The full-order rotor restricted, exactly, to its harmonic +1 content (sector size).

    The disk's ND = 1 fields and the hub motion span an invariant subspace of the
    full-order rotating-frame equations (cyclic disk, isotropic shaft). Its complex
    harmonic +1 block has the coordinates ``z = (a, c, q)``: ``a`` the complex hub
    translation (field ``(1, i, 0)``, ``u = Re a``, ``v = -Im a``), ``c`` the complex
    tilt (field ``(1, i, 0) x Q``) and ``q`` the sector's harmonic-1 DOFs (the cyclic
    constraint of :func:`bladeshaft.fe.cyclic.cyclic_transform`). With ``W`` the sector
    basis ``[w_a, w_c, T]`` every block is ``N W^H A_sector W`` (a full-annulus form); the
    elastic and geometric stiffness act on ``q`` only. The eigenvalues of the real rotor
    with ND = 1 or hub content are those of this block and their conjugates; no modal
    truncation is involved.

    Returns
    -------
    (M, G, K) : complex sparse matrices of order 2 + n_q
    """
    from bladeshaft.fe.cyclic import cyclic_transform

    n_sec = sector.n_sectors
    t, _ = cyclic_transform(sector, 1)
    pts = sector.points
    ps = pts.shape[0]
    plus = np.array([1.0, 1.0j, 0.0])
    w_a = np.tile(plus, ps)
    w_c = np.cross(plus[None, :], pts).ravel()
    w = sp.hstack([sp.csc_matrix(w_a[:, None]), sp.csc_matrix(w_c[:, None]), t]).tocsc()
    mc = sp.csr_matrix(sector.scalar_mass)
    op = lambda a: sp.kron(mc, sp.csr_matrix(a)).tocsr()  # noqa: E731
    form = lambda a, left=w, right=w: (n_sec * (left.conj().T @ a @ right)).tocsr()  # noqa: E731
    omega = float(speed_rad_s)
    n = w.shape[1]
    m = form(op(np.eye(3)))
    g = 2.0 * omega * form(op(_S))
    soft = form(op(_P)).tolil()
    # centrifugal Hessian: tilt x elastic, (PQ x (1, i, 0))^H Mc d, and tilt x tilt
    pq = pts.copy()
    pq[:, 2] = 0.0
    y_c = np.cross(pq, plus[None, :]).ravel()
    h_cq = n_sec * (y_c.conj() @ (op(np.eye(3)) @ t))
    soft[1, 2:] = soft[1, 2:] + h_cq[None, :]
    soft[2:, 1] = soft[2:, 1] + h_cq.conj()[:, None]
    h_tt = _tilt_tilt_hessian(annulus.nodes, annulus.scalar_mass)
    soft[1, 1] = soft[1, 1] + np.array([1.0, -1.0j]) @ h_tt @ np.array([1.0, 1.0j])
    k_sec = sector.stiffness
    if k_sigma_sector is not None:
        k_sec = k_sec + omega**2 * sp.kron(k_sigma_sector, sp.eye(3))
    k = sp.lil_matrix((n, n), dtype=complex)
    k[2:, 2:] = form(k_sec, t, t)
    hub = np.array([[1.0, 0.0], [1.0j, 0.0], [0.0, 1.0], [0.0, 1.0j]])
    k[:2, :2] = hub.conj().T @ np.asarray(shaft_stiffness, dtype=float) @ hub
    k = (k.tocsr() - omega**2 * soft.tocsr()).tocsr()
    return m, g, k


def harmonic1_rotating_eigen(sector: CyclicSector, annulus: FullAnnulus, shaft_stiffness,
                             speed_rad_s: float, sigma: complex, n_eig: int, *,
                             k_sigma_sector=None) -> np.ndarray:
    """Eigenvalues of the real full-order rotor near ``sigma`` with ND = 1 / hub content.

    The ``n_eig`` eigenvalues of the harmonic +1 block nearest ``sigma`` and their
    conjugates (:func:`harmonic1_rotating_matrices`).
    """
    m, g, k = harmonic1_rotating_matrices(sector, annulus, shaft_stiffness, speed_rad_s,
                                          k_sigma_sector=k_sigma_sector)
    lam, _ = quadratic_shift_invert(m, g, k, complex(sigma), n_eig)
    return np.r_[lam, lam.conj()]


def every_nd1_pair_disk(params):
    """The FE disk of ``params`` with every ND = 1 pair of its sector (a dense solve).

    With all pairs the reduced model spans the whole harmonic-1 space of the FE model, so
    it must agree with any full-order solve restricted to harmonic 1 to round-off.
    Returns ``(disk, sector, annulus, k_sigma)``.
    """
    import scipy.linalg as sla

    from bladeshaft import BladedDisk
    from bladeshaft.fe.cyclic import (
        HarmonicModes,
        cyclic_sector,
        cyclic_transform,
        expand_nd1_pairs,
        full_annulus,
    )
    from bladeshaft.fe.geometry import sector_mesh
    from bladeshaft.fe.prestress import modal_geometric_stiffness, sector_prestress

    sector = cyclic_sector(sector_mesh(params))
    annulus = full_annulus(sector)
    _, _, k_sigma = sector_prestress(sector)
    t, _ = cyclic_transform(sector, 1)
    th = t.conj().T
    kk = (th @ sector.stiffness @ t).toarray()
    mk = (th @ sector.mass @ t).toarray()
    with threadpool_limits(1):
        lam, q = sla.eigh(0.5 * (kk + kk.conj().T), 0.5 * (mk + mk.conj().T))
    shapes = np.array([(t @ q[:, i]).reshape(-1, 3) for i in range(q.shape[1])])
    modes = HarmonicModes(nodal_diameter=1, frequency_hz=np.sqrt(lam) / (2 * np.pi),
                          shapes=shapes)
    pairs = expand_nd1_pairs(sector, annulus, modes)
    disk = BladedDisk(params.n_blades, annulus.nodes, annulus.mass, modes.frequency_hz, pairs,
                      geometric_stiffness=modal_geometric_stiffness(annulus, k_sigma, pairs),
                      mass_matrix=annulus.scalar_mass)
    return disk, sector, annulus, k_sigma

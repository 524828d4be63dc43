"""Hub-fixed, nonrotating ND = 1 mode pairs of a truss disk, as the ``disk.npz`` schema."""

from __future__ import annotations

from typing import Any

import numpy as np
import scipy.linalg
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from threadpoolctl import threadpool_limits

from bladeshaft.errors import ModelError

from .matrices import geometric_stiffness_matrix, shift_operator, stiffness_matrix
from .model import TrussDisk

__all__ = ["hub_fixed_modes"]

def _nd1_projection(t: sp.csr_matrix, n: int, v: np.ndarray) -> np.ndarray:
    """(2/N) sum_j cos(j beta) T^j v: the projector onto the ND = 1 (= ND = N-1) family."""
    beta = 2.0 * np.pi / n
    out = np.zeros_like(v)
    w = v.copy()
    for j in range(n):
        out += np.cos(j * beta) * w
        w = t @ w
    return (2.0 / n) * out


def _nd1_pairs(truss, lam, phi, cluster_rtol, content_atol):
    """Oriented ND = 1 pairs [(omega^2, phic, phis)] from M-orthonormal full-length modes."""
    t = shift_operator(truss)
    m3 = np.repeat(truss.mass, 3)
    beta = truss.sector_angle
    c, s = np.cos(beta), np.sin(beta)
    k = stiffness_matrix(truss)
    clusters, start = [], 0
    for i in range(1, lam.size + 1):
        if i == lam.size or lam[i] - lam[i - 1] > cluster_rtol * max(abs(lam[i]), 1e-300):
            clusters.append(np.arange(start, i))
            start = i
    pairs = []
    for idx in clusters:
        v = phi[:, idx]
        pv = _nd1_projection(t, truss.n_blades, v)
        a = v.T @ (m3[:, None] * pv)
        w, u = np.linalg.eigh(0.5 * (a + a.T))
        off = np.minimum(np.abs(w), np.abs(1.0 - w))
        f_hz = np.sqrt(max(lam[idx[0]], 0.0)) / (2 * np.pi)
        if np.any(off > content_atol):
            raise ModelError(
                f"modes near {f_hz:.6g} Hz mix the ND = 1 family with others (ND = 1 "
                f"content {w.round(6).tolist()}): eigen-solution inaccurate or cluster_rtol "
                f"unsuited to this model"
            )
        sel = w > 0.5
        if sel.sum() % 2:
            raise ModelError(f"odd number ({sel.sum()}) of ND = 1 modes near {f_hz:.6g} Hz")
        basis = v @ u[:, sel]
        while basis.shape[1]:
            pc = basis[:, 0]
            ps = (t @ pc - c * pc) / s
            for vec in (pc, ps):  # M-orthogonalize the rest against the new pair
                basis = basis - np.outer(vec, (m3 * vec) @ basis) / ((m3 * vec) @ vec)
            gram, vecs = np.linalg.eigh(basis.T @ (m3[:, None] * basis))
            keep = gram > 0.5  # the pair removed one dimension each: 0, the rest 1
            basis = (basis @ vecs[:, keep]) / np.sqrt(gram[keep])
            nc, ns = pc @ (m3 * pc), ps @ (m3 * ps)
            if abs(ns / nc - 1.0) > content_atol:
                raise ModelError(f"ND = 1 pair near {f_hz:.6g} Hz: shifted partner has "
                                 f"mass norm ratio {ns / nc:.6g} (expected 1)")
            lam_c, lam_s = pc @ (k @ pc) / nc, ps @ (k @ ps) / ns
            pairs.append((0.5 * (lam_c + lam_s), pc, ps))
    return pairs


def hub_fixed_modes(
    truss: TrussDisk,
    n_pairs: int,
    *,
    method: str = "auto",
    dense_max_dofs: int = 1500,
    n_initial: int | None = None,
    cluster_rtol: float = 1e-6,
    content_atol: float = 1e-5,
    geometric_stiffness: bool = False,
) -> dict[str, Any]:
    """Lowest ``n_pairs`` hub-fixed, non-rotating ND = 1 pairs as a ``disk.npz`` dict.

    The full-annulus eigenproblem ``K phi = omega^2 M phi`` is solved with the clamped
    points removed (``method="dense"``: ``scipy.linalg.eigh`` of all modes;
    ``"sparse"``: ``scipy.sparse.linalg.eigsh`` in shift-invert mode at ``sigma = 0``
    for the lowest modes, starting with ``n_initial`` (default
    ``(n_pairs + 2) * n_blades``) and growing the count by half until ``n_pairs`` complete
    pairs are found below the highest computed cluster; ``"auto"``: dense if the free
    DOFs are at most ``dense_max_dofs``). Eigenvalues within ``cluster_rtol`` (relative)
    of each other form one eigenspace; its ND = 1 part is the image of the projector
    ``(2/N) sum_j cos(j beta) T^j`` (T: :func:`shift_operator`), whose eigenvalues on
    the eigenspace must lie within ``content_atol`` of 0 or 1 (else ModelError). Each
    pair is oriented by construction: ``phis = (T phic - cos(beta) phic) / sin(beta)``,
    so that ``T phic = cos(beta) phic + sin(beta) phis`` (``docs/theory.md``).

    Returns the ``disk.npz`` schema (SI): ``n_blades`` int, ``nodes`` (P, 3) m,
    ``mass`` (P,) kg, ``frequency_hz`` (b,) ascending (Rayleigh quotient, mean of the two
    members), ``modes`` (b, 2, P, 3) the cos and sin members, mass normalized
    (``sum_p m_p |phi_p|^2 = 1``, so phi is in kg^-1/2 and q in kg^1/2 m), zero on
    clamped points, mutually mass-orthogonal; optional
    ``geometric_stiffness`` (2b, 2b) ``Phi^T K_sigma Phi`` per Omega^2 in the order
    c1, s1, c2, s2, ... (if ``geometric_stiffness``; :func:`geometric_stiffness_matrix`),
    and ``radial_strips`` / ``tangential_strips`` if the truss has them.
    """
    n_pairs = int(n_pairs)
    if n_pairs < 1:
        raise ModelError(f"n_pairs must be >= 1; got {n_pairs}")
    if method not in ("auto", "dense", "sparse"):
        raise ModelError(f"method must be 'auto', 'dense' or 'sparse'; got {method!r}")
    free = truss.free_dofs
    nf = free.size
    if nf == 0:
        raise ModelError("the truss has no free (non-clamped) points: no flexible modes")
    if method == "auto":
        method = "dense" if nf <= dense_max_dofs else "sparse"
    mf = np.repeat(truss.mass, 3)[free]
    scale = 1.0 / np.sqrt(mf)
    kt = sp.diags(scale) @ stiffness_matrix(truss)[free][:, free] @ sp.diags(scale)
    p3 = 3 * truss.n_points

    def full(y):
        phi = np.zeros((p3, y.shape[1]))
        phi[free] = scale[:, None] * y
        return phi

    if method == "dense":
        with threadpool_limits(1):
            lam, y = scipy.linalg.eigh(kt.toarray())
        pairs = _nd1_pairs(truss, lam, full(y), cluster_rtol, content_atol)
        if len(pairs) < n_pairs:
            raise ModelError(f"the model has only {len(pairs)} ND = 1 pairs; "
                             f"asked for {n_pairs}")
    else:
        kt = kt.tocsc()
        n_eig = min(nf - 1, n_initial or (n_pairs + 2) * truss.n_blades)
        with threadpool_limits(1):
            lu = spla.splu(kt)
            op = spla.LinearOperator(kt.shape, matvec=lu.solve, dtype=float)
            while True:
                v0 = np.random.default_rng(0).standard_normal(nf)  # reproducible start
                mu, y = spla.eigsh(op, k=n_eig, which="LA", tol=1e-13, v0=v0)
                lam = 1.0 / mu[::-1]
                y = y[:, ::-1]
                lam_top = lam[-1]
                keep = lam < lam_top * (1.0 - 10.0 * cluster_rtol)
                pairs = _nd1_pairs(truss, lam[keep], full(y[:, keep]), cluster_rtol,
                                   content_atol)
                if len(pairs) >= n_pairs:
                    break
                if n_eig >= nf - 1:
                    raise ModelError(f"found only {len(pairs)} ND = 1 pairs below the top of "
                                     f"the spectrum; asked for {n_pairs}")
                n_eig = min(nf - 1, int(1.5 * n_eig) + 1)
    pairs = sorted(pairs, key=lambda x: x[0])[:n_pairs]
    p = truss.n_points
    modes = np.stack([np.stack([pc.reshape(p, 3), ps.reshape(p, 3)]) for _, pc, ps in pairs])
    lam = np.array([x[0] for x in pairs])
    out: dict[str, Any] = {
        "n_blades": int(truss.n_blades),
        "nodes": np.array(truss.nodes),
        "mass": np.array(truss.mass),
        "frequency_hz": np.sqrt(np.maximum(lam, 0.0)) / (2.0 * np.pi),
        "modes": modes,
    }
    if geometric_stiffness:
        phi = modes.reshape(2 * n_pairs, 3 * p).T
        ks = geometric_stiffness_matrix(truss)
        g = phi.T @ (ks @ phi)
        out["geometric_stiffness"] = 0.5 * (g + g.T)
    if truss.radial_strips is not None:
        out["radial_strips"] = np.array(truss.radial_strips)
    if truss.tangential_strips is not None:
        out["tangential_strips"] = np.array(truss.tangential_strips)
    return out

"""The previous tracker, kept as the control of the tracking tests and benchmark.

It chains the best eigenvector match (mass-weighted MAC, optimal assignment) between
neighbouring sweep points, with repeated-eigenvalue blocks resolved by projection; it
does not refine, so its curves depend on the sweep's resolution (the defect that
:mod:`bladeshaft.tracking` removes).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

from bladeshaft.solve import mass_norms2

REPEATED_TOLERANCE = 1e-7


def _m_inner(a: np.ndarray, b: np.ndarray, mass: np.ndarray) -> np.ndarray:
    return a.conj().T @ mass @ b


def _mac(a: np.ndarray, b: np.ndarray, mass: np.ndarray) -> np.ndarray:
    num = np.abs(_m_inner(a, b, mass)) ** 2
    na = mass_norms2(a, mass)
    nb = mass_norms2(b, mass)
    return num / np.outer(na, nb)


def _resolve_repeated(sol_vectors, eigenvalues, guide, mass):
    """Replace each repeated-eigenvalue block by the guide vectors projected onto it."""
    vectors = sol_vectors.copy()
    scale = max(float(np.max(np.abs(eigenvalues))), 1.0)
    n = eigenvalues.size
    done = np.zeros(n, dtype=bool)
    for i in range(n):
        if done[i]:
            continue
        block = np.flatnonzero(np.abs(eigenvalues - eigenvalues[i]) <= REPEATED_TOLERANCE * scale)
        done[block] = True
        if block.size < 2:
            continue
        basis = vectors[:, block]
        gram = _m_inner(basis, basis, mass)
        coeff = np.linalg.solve(gram, _m_inner(basis, guide, mass))  # (|block|, n_guide)
        proj = basis @ coeff
        weight = mass_norms2(proj, mass)
        pick = np.argsort(-weight)[: block.size]
        new = proj[:, pick]
        norm = np.sqrt(mass_norms2(new, mass))
        vectors[:, block] = new / norm
    return vectors


def track_neighbours(solutions, mass: np.ndarray):
    """Permutations that order each point's modes by chaining best neighbour matches.

    Parameters
    ----------
    solutions : sequence of ModalSolution
        One per sweep point, in sweep order.
    mass : (n_dof, n_dof) array
        Mass matrix used to weight the correlation.

    Returns
    -------
    perms : (K, n) int array
        ``perms[k, j]`` is the index, at point ``k``, of curve ``j``.
    tracked : (K, n_dof, n) complex array
        The vectors in curve order, repeated blocks resolved.
    """
    eigenvalues = np.array([s.eigenvalues for s in solutions])
    vectors = np.array([s.vectors for s in solutions])
    count = eigenvalues.shape[0]
    perms = np.empty(eigenvalues.shape, dtype=np.intp)
    tracked = np.empty_like(vectors)
    first = vectors[0]
    if count >= 2:
        first = _resolve_repeated(first, eigenvalues[0], vectors[1], mass)
    perms[0] = np.arange(eigenvalues.shape[1])
    tracked[0] = first
    for k in range(1, count):
        guide = tracked[k - 1]
        current = _resolve_repeated(vectors[k], eigenvalues[k], guide, mass)
        rows, cols = linear_sum_assignment(-_mac(guide, current, mass))
        perms[k] = cols[np.argsort(rows)]
        tracked[k] = current[:, perms[k]]
    return perms, tracked

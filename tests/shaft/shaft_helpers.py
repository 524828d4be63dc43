"""Test-only helpers: the quadratic eigenproblem in companion form, whirl, fitted slopes."""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
from threadpoolctl import threadpool_limits

STEEL = {"youngs_modulus_pa": 211e9, "shear_modulus_pa": 81.2e9, "density_kg_m3": 7810.0}


def complex_modes(m, c, k):
    """Roots ``lambda`` with ``Im > 0`` of ``det(lambda^2 M + lambda C + K) = 0``, by ``Im``.

    First companion form ``[[0, I], [-M^-1 K, -M^-1 C]]`` (scipy.linalg.eig), one BLAS
    thread; returns the eigenvalues and the displacement parts of the eigenvectors.
    """
    n = m.shape[0]
    with threadpool_limits(1):
        a = np.block([[np.zeros((n, n)), np.eye(n)],
                      [-np.linalg.solve(m, k), -np.linalg.solve(m, c)]])
        lam, vec = sla.eig(a)
    keep = lam.imag > 0
    lam, vec = lam[keep], vec[:n, keep]
    order = np.argsort(lam.imag)
    return lam[order], vec[:, order]


def orbit_sense(vec, u_index, v_index):
    """``Im(conj(X_u) X_v)`` per station: < 0 forward (counterclockwise about +z), > 0 backward.

    With ``x = Re(X exp(i w t))``, ``w > 0``, a forward circle is ``X_v = -i X_u``.
    """
    return np.imag(np.conj(vec[u_index]) * vec[v_index])


def forward_fraction(vec, u_index, v_index):
    """Share of ``|X_u + i X_v|^2`` (forward content) in the translations."""
    fwd = np.abs(vec[u_index] + 1j * vec[v_index]) ** 2
    bwd = np.abs(vec[u_index] - 1j * vec[v_index]) ** 2
    return fwd.sum() / (fwd.sum() + bwd.sum())


def fitted_slope(n_elements, errors):
    """Least-squares slope of ``log(error)`` against ``log(1 / n_elements)``."""
    return float(np.polyfit(np.log(1.0 / np.asarray(n_elements, float)), np.log(errors), 1)[0])


def keep(matrix, index):
    return matrix[np.ix_(index, index)]

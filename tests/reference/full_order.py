"""Full-order rotating-frame reference for a lumped truss disk on an isotropic shaft.

Written independently of the compact formulas of ``docs/theory.md``: every matrix is
a second derivative of the Lagrangian, built point by point from the exact first and
second derivatives of the kinematics at ``x = 0``. Obviously correct rather than fast
(dense, plain loops); meant for the tiny test models.

Coordinates (all in the frame rotating with the disk at ``omega`` rad/s about +z)::

    x = [u, v, phi_x, phi_y, d_(f1, x), d_(f1, y), d_(f1, z), d_(f2, x), ...]

``u, v`` hub translations, ``phi_x, phi_y`` hub tilts, then the elastic displacement
(relative to the hub frame) of every non-clamped point, in increasing point index.
Kinematics (position of point p, expressed in the rotating frame)::

    r_p = s + R_x(phi_x) R_y(phi_y) (Q_p + d_p),     s = (u, v, 0)

(successive rotations, as in the seed paper; ``d_p = 0`` on clamped points), absolute
velocity ``r_p' + omega e_z x r_p``, ``T = 1/2 sum_p m_p |r_p' + omega e_z x r_p|^2``,
``U = 1/2 d^T K_truss d + 1/2 x_hub^T K_shaft x_hub + 1/2 omega^2 d^T K_sigma d``.

With ``r_p = Q_p + J_p x + 1/2 x^T H_p x + O(3)`` the quadratic part of T is
``1/2 x'^T M x' + x'^T N x + 1/2 x^T K_T x`` and Lagrange's equations give
``M x'' + (N - N^T) x' + (K_U - K_T) x = 0``; terms linear in ``x`` (the steady
centrifugal load) and in ``x'`` (constant momentum) are dropped: the linearization is
about the undeformed configuration.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from threadpoolctl import threadpool_limits

E = np.eye(3)


def cross_matrix(a: np.ndarray) -> np.ndarray:
    """[a]x, with [a]x b = a x b."""
    return np.array([[0.0, -a[2], a[1]], [a[2], 0.0, -a[0]], [-a[1], a[0], 0.0]])


def truss_stiffness_dense(truss) -> np.ndarray:
    """(3P, 3P) truss stiffness by a plain loop over the springs (independent assembly)."""
    p = truss.nodes.shape[0]
    k = np.zeros((3 * p, 3 * p))
    for (a, b), ks in zip(truss.springs, truss.spring_stiffness, strict=True):
        e = truss.nodes[b] - truss.nodes[a]
        e = e / np.linalg.norm(e)
        blk = ks * np.outer(e, e)
        ia, ib = slice(3 * a, 3 * a + 3), slice(3 * b, 3 * b + 3)
        k[ia, ia] += blk
        k[ib, ib] += blk
        k[ia, ib] -= blk
        k[ib, ia] -= blk
    return k


def free_points(truss) -> np.ndarray:
    return np.flatnonzero(~np.asarray(truss.clamped))


def kinematic_derivatives(truss):
    """Per point: (m_p, Q_p, J_p (3, n), H_p (3, n, n)) at x = 0."""
    free = free_points(truss)
    n = 4 + 3 * free.size
    col = {int(p): 4 + 3 * i for i, p in enumerate(free)}
    ex, ey = cross_matrix(E[0]), cross_matrix(E[1])  # dR_x/dphi_x, dR_y/dphi_y at 0
    out = []
    for p in range(truss.nodes.shape[0]):
        q = truss.nodes[p]
        jac = np.zeros((3, n))
        hes = np.zeros((3, n, n))
        jac[:, 0] = E[0]                      # d r / d u
        jac[:, 1] = E[1]                      # d r / d v
        jac[:, 2] = ex @ q                    # d r / d phi_x = [e_x]x Q
        jac[:, 3] = ey @ q                    # d r / d phi_y = [e_y]x Q
        hes[:, 2, 2] = ex @ ex @ q            # d2 R_x / d phi_x^2 = [e_x]x^2
        hes[:, 3, 3] = ey @ ey @ q
        hes[:, 2, 3] = hes[:, 3, 2] = ex @ ey @ q  # (dR_x/dphi_x)(dR_y/dphi_y) Q
        if p in col:
            c = col[p]
            jac[:, c:c + 3] = E               # d r / d d_p = R(0) = I
            for k in range(3):
                hes[:, 2, c + k] = hes[:, c + k, 2] = ex @ E[k]  # phi_x * d_p,k
                hes[:, 3, c + k] = hes[:, c + k, 3] = ey @ E[k]  # phi_y * d_p,k
        out.append((float(truss.mass[p]), q, jac, hes))
    return out


def full_order_matrices(truss, omega: float, shaft_stiffness_4x4, k_sigma=None):
    """(M, G, K) of the full-order rotating-frame equations ``M x'' + G x' + K x = 0``.

    ``shaft_stiffness_4x4``: hub stiffness on (u, v, phi_x, phi_y), isotropic (it is used
    as is in the rotating frame). ``k_sigma``: optional (3P, 3P) geometric stiffness per
    omega^2 (dense or sparse); its free-point part enters as ``omega^2 K_sigma``.
    """
    omega = float(omega)
    free = free_points(truss)
    n = 4 + 3 * free.size
    s = cross_matrix(E[2])                    # e_z x
    m_mat = np.zeros((n, n))
    n_mat = np.zeros((n, n))                  # d2 T / dx' dx
    kt = np.zeros((n, n))                     # d2 T / dx dx
    for m, q, jac, hes in kinematic_derivatives(truss):
        v0 = omega * s @ q                    # velocity at x = 0
        m_mat += m * jac.T @ jac
        # T2 = 1/2 m |J x' + omega S J x|^2 + m v0 . (x'^T H x + 1/2 omega S x^T H x)
        n_mat += m * (omega * jac.T @ s @ jac + np.einsum("k,kij->ij", v0, hes))
        kt += m * (omega**2 * jac.T @ s.T @ s @ jac
                   + omega * np.einsum("k,kij->ij", s.T @ v0, hes))
    dofs = (3 * free[:, None] + np.arange(3)[None, :]).ravel()
    k_u = np.zeros((n, n))
    k_u[:4, :4] = np.asarray(shaft_stiffness_4x4, dtype=float)
    k_u[4:, 4:] = truss_stiffness_dense(truss)[np.ix_(dofs, dofs)]
    if k_sigma is not None:
        ks = k_sigma.toarray() if hasattr(k_sigma, "toarray") else np.asarray(k_sigma)
        k_u[4:, 4:] += omega**2 * ks[np.ix_(dofs, dofs)]
    return m_mat, n_mat - n_mat.T, k_u - kt


def rotating_eigenvalues(m_mat, g_mat, k_mat) -> np.ndarray:
    """Eigenvalues lambda of ``(lambda^2 M + lambda G + K) x = 0`` (first-order form).

    Companion pencil ``A z = lambda B z`` with ``z = (x, x')``, ``A = [[0, I], [-K, -G]]``,
    ``B = diag(I, M)``, solved by ``scipy.linalg.eig``; sorted by ``|Im|`` then ``Im``.
    """
    n = m_mat.shape[0]
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-k_mat, -g_mat]])
    b = np.block([[np.eye(n), np.zeros((n, n))], [np.zeros((n, n)), m_mat]])
    with threadpool_limits(1):
        lam = scipy.linalg.eig(a, b, right=False)
    return lam[np.lexsort((lam.imag, np.abs(lam.imag)))]


def station_rotation(n_pairs: int) -> np.ndarray:
    """``J``: the quarter turn on every coordinate pair (an independent copy)."""
    return np.kron(np.eye(n_pairs), np.array([[0.0, -1.0], [1.0, 0.0]]))


def whole_rotor_full_order(stages, omega, shaft_mass, shaft_gyroscopic, shaft_stiffness,
                           bearing_damping=None, k_sigmas=None):
    """(M, G, K) of a whole lumped rotor in the rotating frame, ``M x'' + G x' + K x = 0``.

    The shaft's station coordinates (station-major ``u, v, phi_x, phi_y``, fixed-frame
    matrices ``M_s``, ``G_s`` (velocity term ``omega G_s``), ``K_s`` and stationary damping
    ``C_b``, all isotropic: commuting with ``J``) are rotated with the disks, ``q = R(omega
    t) x`` (theory note ``docs/theory.md``, "Whole rotors")::

        M_s x'' + (omega (2 M_s J + G_s) + C_b) x' + (K_s - omega^2 M_s + omega^2 G_s J
                                                      + omega C_b J) x = 0

    Each stage ``(station, truss)`` adds the full-order rotating-frame matrices of its
    lumped truss (:func:`full_order_matrices`, every DOF of every free point), its hub
    block on the station's four coordinates, its point DOFs appended stage by stage.
    ``k_sigmas``: optional geometric stiffness per stage (or ``None``).
    """
    omega = float(omega)
    ns = shaft_mass.shape[0]
    j = station_rotation(ns // 2)
    c_b = np.zeros((ns, ns)) if bearing_damping is None else np.asarray(bearing_damping)
    blocks = [full_order_matrices(truss, omega, np.zeros((4, 4)),
                                  None if k_sigmas is None else k_sigmas[i])
              for i, (_, truss) in enumerate(stages)]
    size = ns + sum(b[0].shape[0] - 4 for b in blocks)
    m, g, k = (np.zeros((size, size)) for _ in range(3))
    m[:ns, :ns] = shaft_mass
    g[:ns, :ns] = omega * (2.0 * shaft_mass @ j + shaft_gyroscopic) + c_b
    k[:ns, :ns] = (shaft_stiffness - omega**2 * shaft_mass + omega**2 * shaft_gyroscopic @ j
                   + omega * c_b @ j)
    offset = ns
    for (station, _), (mb, gb, kb) in zip(stages, blocks, strict=True):
        width = mb.shape[0] - 4
        idx = np.r_[4 * station:4 * station + 4, offset:offset + width]
        for target, part in ((m, mb), (g, gb), (k, kb)):
            target[np.ix_(idx, idx)] += part
        offset += width
    return m, g, k

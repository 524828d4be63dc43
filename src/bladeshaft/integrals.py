"""Speed-independent rotating-frame integrals of a point-mass bladed disk.

The formulation (``docs/theory.md``): with ``r1_p = B_p x`` the first-order displacement
field of the generalized coordinates ``x = (u, v, phi_x, phi_y, qc_1, qs_1, ...)``,
``S = [z]x`` and ``P = diag(1, 1, 0)``, the rotating-frame matrices of the disk are::

    M_r  = sum m B^T B
    G_r  = 2 Omega sum m B^T S B                     (gyroscopic + Coriolis, skew)
    Kc_r = -Omega^2 sum m (B^T P B + H)             (spin softening, centrifugal)
    K_r  = K_elastic + Omega^2 K_stiffening + Kc_r

where every ``sum m`` is the bilinear form of the disk's mass operator (lumped or
consistent) and ``H`` the Hessian of ``(P Q) . r2``. This module computes the
speed-independent factors once per disk; :mod:`bladeshaft.assembly` combines them at a
speed and changes the frame.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np
import scipy.sparse as sp

from .errors import ModelError

__all__ = ["DiskIntegrals", "mass_form", "strip_stiffness", "strip_integral", "cyclic_average"]


@dataclass(frozen=True, eq=False)
class DiskIntegrals:
    """Speed-independent rotating-frame integrals of a disk, all ``4 + 2b`` coordinates.

    Coordinate order ``u, v, phi_x, phi_y, qc_1, qs_1, ..., qc_b, qs_b`` (m, m, rad, rad,
    then unit-modal-mass coordinates); every array is read-only.

    Attributes
    ----------
    mass : (n, n) array
        ``sum m B^T B`` [kg, kg m, kg m^2 by coordinate].
    gyroscopic : (n, n) array
        ``sum m B^T S B`` (skew); ``G_r = 2 Omega * gyroscopic``.
    softening : (n, n) array
        ``-sum m (B^T P B + H)``; ``Kc_r = Omega^2 * softening``.
    elastic : (n, n) array
        ``diag(0, 0, 0, 0, k_1, k_1, ...)``, ``k_n = (2 pi f_n)^2`` (unit modal mass).
    strips : (n, n) array or None
        Strip-method centrifugal stiffening per ``Omega^2`` (paper Eq. 8c).
    geometric : (n, n) array or None
        The given modal geometric stiffness per ``Omega^2``.
    rotating_damping : (n, n) array
        ``diag(0, 0, 0, 0, 2 zeta_n omega_n, ...)``, acting in the rotating frame.
    """

    mass: np.ndarray
    gyroscopic: np.ndarray
    softening: np.ndarray
    elastic: np.ndarray
    strips: np.ndarray | None
    geometric: np.ndarray | None
    rotating_damping: np.ndarray

    def __post_init__(self) -> None:
        for f in fields(self):
            a = getattr(self, f.name)
            if a is not None:
                a.setflags(write=False)

    def leading(self, n: int) -> DiskIntegrals:
        """The integrals of the first ``n`` coordinates (a disk truncated to fewer pairs)."""
        return DiskIntegrals(**{
            f.name: None if (a := getattr(self, f.name)) is None else a[:n, :n]
            for f in fields(self)
        })


def checked_point_mass_matrix(value, n_points: int, *, name: str) -> sp.csr_array:
    """A disk's consistent scalar mass matrix [kg], checked.

    Sparse, ``P x P``, finite, symmetric (to 1e-9 of its largest entry); ``name`` is its
    field in the messages.
    """
    try:
        mm = sp.csr_array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ModelError(f"{name} must be a sparse matrix; {exc}") from None
    if mm.shape != (n_points, n_points):
        raise ModelError(f"{name} must have shape {n_points}x{n_points} (one row per "
                         f"point); got {mm.shape}")
    if not np.all(np.isfinite(mm.data)):
        raise ModelError(f"{name} must be finite")
    if mm.nnz and abs(mm - mm.T).max() > 1e-9 * abs(mm).max():
        raise ModelError(f"{name} must be symmetric")
    return mm


def mass_form(mass_operator: sp.csr_array, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``sum_pq M_pq a_p . b_q`` for point fields ``a`` (P, 3, n) and ``b`` (P, 3, m)."""
    p, d, m = b.shape
    mb = (mass_operator @ b.reshape(p, d * m)).reshape(p, d, m)
    return np.einsum("pin,pim->nm", a, mb)


def _zero_z(fields_: np.ndarray) -> np.ndarray:
    out = fields_.copy()
    out[:, 2, :] = 0.0
    return out


def _z_cross(fields_: np.ndarray) -> np.ndarray:
    """``z x b`` for every field vector ``b``."""
    out = np.zeros_like(fields_)
    out[:, 0, :] = -fields_[:, 1, :]
    out[:, 1, :] = fields_[:, 0, :]
    return out


def centrifugal_hessian(nodes: np.ndarray, mass_operator, fields_: np.ndarray) -> np.ndarray:
    """Hessian ``H`` of ``sum_pq M_pq (P Q_p) . r2_q`` in the coordinates (theory note)."""
    n = fields_.shape[2]
    n_points = nodes.shape[0]
    pq = nodes.copy()
    pq[:, 2] = 0.0
    h = np.zeros((n, n))
    # theta x d term: (P Q_p) . (theta x d_q) = theta . (d_q x P Q_p)
    if n > 4:
        phi = fields_[:, :, 4:]
        m_phi = (mass_operator @ phi.reshape(n_points, -1)).reshape(phi.shape)
        cross = np.cross(m_phi, pq[:, :, None], axis=1).sum(axis=0)  # (3, 2b)
        h[2, 4:] = cross[0]
        h[3, 4:] = cross[1]
        h[4:, 2:4] = h[2:4, 4:].T
    # 1/2 theta x (theta x Q) term: second moment S2 = sum_pq M_pq (P Q_p) Q_q^T
    s2 = (pq.T @ (mass_operator @ nodes))[:2, :2]
    h[2:4, 2:4] = 0.5 * (s2 + s2.T) - np.trace(s2) * np.eye(2)
    return h


def strip_stiffness(nodes: np.ndarray, mass: np.ndarray, modal_fields: np.ndarray,
                    families) -> np.ndarray | None:
    """Centrifugal stiffening of the modes by the strip method, per ``Omega^2`` (2b, 2b).

    Along each strip (radially or chordwise inextensible line of points, root to tip)
    the segment between points ``i`` and ``i + 1`` carries the tension
    ``T_i = Omega^2 sum_{k > i} m_k (P Q_k) . e_i`` (``e_i`` the segment direction), and
    its energy is ``1/2 T_i L_i |d'_perp|^2`` with ``d'_perp`` the slope of the
    displacement normal to the segment: the paper's Eq. 8c.

    Parameters
    ----------
    nodes : (P, 3) array
        Point positions [m].
    mass : (P,) array
        Lumped point masses [kg], carried by a strip point unless the family says else.
    modal_fields : (P, 3, 2b) array
        Displacement field of each disk coordinate.
    families : sequence of (strips, strip_mass)
        Strip index tables (S, L) padded with -1, each with its (S, L) carried masses or
        ``None`` for the point masses.

    Returns
    -------
    (2b, 2b) array or None
        ``None`` when there are no strips or no modes.
    """
    families = [(s, m) for s, m in families if s is not None]
    if not families or modal_fields.shape[2] == 0:
        return None
    width = max(s.shape[1] for s, _ in families)

    def pad(a, value):
        return np.pad(a, ((0, 0), (0, width - a.shape[1])), constant_values=value)

    idx = np.concatenate([pad(s, -1) for s, _ in families])
    carried = np.concatenate([
        pad(mass[np.where(s >= 0, s, 0)] if m is None else m, 0.0) for s, m in families
    ])
    valid = idx >= 0
    safe = np.where(valid, idx, 0)
    q = nodes[safe]  # (S, L, 3)
    pq = q.copy()
    pq[..., 2] = 0.0
    m = np.where(valid, carried, 0.0)
    # outboard load F_i = sum_{k > i} m_k P Q_k, for the segment (i, i + 1)
    load = np.cumsum((m[..., None] * pq)[:, ::-1], axis=1)[:, ::-1]
    outboard = load[:, 1:]
    seg_valid = valid[:, 1:] & valid[:, :-1]
    delta = q[:, 1:] - q[:, :-1]
    length = np.linalg.norm(delta, axis=-1)
    if np.any(seg_valid & (length <= 0)):
        raise ModelError("disk strips contain two coincident consecutive points")
    length = np.where(seg_valid, length, 1.0)
    e = delta / length[..., None]
    tension = np.where(seg_valid, np.einsum("slk,slk->sl", outboard, e), 0.0)
    dphi = modal_fields[safe[:, 1:]] - modal_fields[safe[:, :-1]]  # (S, L-1, 3, 2b)
    along = np.einsum("slk,slkn->sln", e, dphi)
    w = tension / length
    k = (np.einsum("sl,slkn,slkm->nm", w, dphi, dphi)
         - np.einsum("sl,sln,slm->nm", w, along, along))
    return 0.5 * (k + k.T)


def cyclic_average(a: np.ndarray, j: np.ndarray, *, name: str, tolerance: float) -> np.ndarray:
    """Project ``a`` on the matrices commuting with ``J``; refuse a large defect.

    A cyclic-symmetric disk with correctly oriented ND = 1 pairs gives matrices that
    commute with ``J`` exactly; the projection ``(a - J a J) / 2`` removes round-off so
    the fixed-frame coefficients are exactly constant.
    """
    sym = 0.5 * (a - j @ a @ j)
    scale = np.max(np.abs(a), initial=0.0)
    defect = np.max(np.abs(a - sym), initial=0.0)
    if scale > 0 and defect > tolerance * scale:
        raise ModelError(
            f"{name} is not cyclic-symmetric (relative defect {defect / scale:.2e} > "
            f"{tolerance:g}): the disk is not axisymmetric in its ND = 1 content"
        )
    return sym


def disk_integrals(*, nodes, mass, mass_operator, fields_, inertia_gram, frequency_hz,
                   damping_ratio, strip_families, geometric_stiffness, pair_rotation,
                   tolerance: float) -> DiskIntegrals:
    """The :class:`DiskIntegrals` of a disk's arrays (:attr:`BladedDisk.integrals`)."""
    b = frequency_hz.size
    n = 4 + 2 * b
    j = pair_rotation
    mass_m = cyclic_average(inertia_gram, j, name="disk mass matrix", tolerance=tolerance)
    gyro = mass_form(mass_operator, fields_, _z_cross(fields_))
    gyro = cyclic_average(0.5 * (gyro - gyro.T), j, name="disk gyroscopic matrix",
                          tolerance=tolerance)
    soft = -(mass_form(mass_operator, fields_, _zero_z(fields_))
             + centrifugal_hessian(nodes, mass_operator, fields_))
    soft = cyclic_average(0.5 * (soft + soft.T), j, name="disk spin-softening matrix",
                          tolerance=tolerance)
    omega_n = 2.0 * np.pi * frequency_hz
    elastic = np.zeros((n, n))
    elastic[4:, 4:] = np.diag(np.repeat(omega_n**2, 2))
    damping = np.zeros((n, n))
    damping[4:, 4:] = np.diag(np.repeat(2.0 * damping_ratio * omega_n, 2))

    return DiskIntegrals(
        mass=mass_m,
        gyroscopic=gyro,
        softening=soft,
        elastic=elastic,
        strips=strip_integral(nodes, mass, fields_, strip_families, pair_rotation=j,
                              tolerance=tolerance),
        geometric=_padded(geometric_stiffness, n, j, "disk.geometric_stiffness", tolerance),
        rotating_damping=damping,
    )


def _padded(k_disk: np.ndarray | None, n: int, j: np.ndarray, name: str,
            tolerance: float) -> np.ndarray | None:
    """A (2b, 2b) modal matrix in the (4 + 2b) coordinates, projected on the commutant."""
    if k_disk is None:
        return None
    out = np.zeros((n, n))
    out[4:, 4:] = k_disk
    return cyclic_average(out, j, name=name, tolerance=tolerance)


def strip_integral(nodes, mass, fields_, strip_families, *, pair_rotation,
                   tolerance: float) -> np.ndarray | None:
    """The strip-method stiffening per ``Omega^2`` in all ``4 + 2b`` coordinates (or None).

    The one integral that depends on the strips: a disk given another strip breakdown
    (:meth:`BladedDisk.with_strips`) recomputes only this.
    """
    return _padded(strip_stiffness(nodes, mass, fields_[:, :, 4:], strip_families),
                   fields_.shape[2], pair_rotation, "strip stiffening", tolerance)

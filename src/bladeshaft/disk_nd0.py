r"""A bladed disk's zero-nodal-diameter (ND = 0) modes, coupled to its station's ``w, theta_z``.

The hub-clamped, nonrotating ND = 0 modes of a cyclic disk are single modes (not pairs):
every sector moves alike, so the pattern is invariant under the rotation about the axis.
By that symmetry they are the only disk modes that couple to the shaft's axial translation
``w`` and twist ``theta_z`` (theory note, section 12), and, being frame-invariant, their
coordinates are the same in the rotating and the fixed frame: no transform is needed.

Kinematics of point ``p`` (equilibrium position ``Q_p`` in the disk frame, mass ``m_p``),
with ``x = (w, theta_z, q_1, ..., q_b)`` and ``S = [e_z]x``, ``P = diag(1, 1, 0)``::

    r_p = w e_z + R_z(theta_z) (Q_p + d_p),   d_p = sum_n q_n psi_n[p]
    r1_p = B_p x,   B_p = [e_z, S Q_p, psi_1[p], ..., psi_b[p]]
    r2_p = theta_z S d_p + 1/2 theta_z^2 S^2 Q_p

and, exactly as for ND = 1 (theory note, section 2), the rotating-frame matrices are::

    M_r  = sum m B^T B
    G_r  = 2 Omega sum m B^T S B                 (Coriolis; skew)
    Kc_r = -Omega^2 sum m (B^T P B + H)          (spin softening)
    K_r  = diag(0, 0, k_1, ..., k_b) + Omega^2 (K_sigma + softening)

``H`` the Hessian of ``(P Q) . r2``: ``H[theta, q_n] = sum m (P Q) . (S psi_n)``,
``H[theta, theta] = -sum m |P Q|^2 = -Ip``, so the rigid twist feels no centrifugal
stiffness (``B_theta^T P B_theta = Ip`` cancels it) and ``w`` couples only through the mass
(``sum m psi_n . e_z``: the umbrella modes). ``K_sigma`` is the modes' geometric stiffness
per ``Omega^2`` when the set carries one (:func:`bladeshaft.truss.hub_fixed_nd0_modes`).

With a consistent scalar mass matrix ``Mc`` (a finite-element disk: the FE generator, the
ANSYS importer) every ``sum m a . b`` above is the bilinear form ``sum_pq Mc_pq a_p . b_q``,
as for ND = 1 (:mod:`bladeshaft.integrals`): ``Ip = sum_pq Mc_pq (P Q_p) . (P Q_q)``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sp

from ._validate import as_array, readonly
from .errors import ModelError
from .integrals import checked_point_mass_matrix, mass_form

__all__ = ["ND0_HUB_DOFS", "ZeroNodalDiameterModes", "nd0_integrals"]

ND0_HUB_DOFS = ("w", "theta_z")
"""The station coordinates the ND = 0 modes couple to (m, rad)."""


def _s(a: np.ndarray) -> np.ndarray:
    """``e_z x a`` along axis 1 of ``(P, 3, n)`` fields."""
    out = np.zeros_like(a)
    out[:, 0] = -a[:, 1]
    out[:, 1] = a[:, 0]
    return out


def nd0_integrals(nodes: np.ndarray, mass: np.ndarray, modes: np.ndarray, *,
                  mass_matrix: sp.sparray | None = None) -> dict:
    """The speed-independent integrals (module docstring) on ``(w, theta_z, q_1, ...)``.

    Parameters
    ----------
    nodes : (P, 3) array
        Point positions ``Q_p`` [m] in the disk frame.
    mass : (P,) array
        Lumped point masses [kg].
    modes : (P, 3, b) array
        The ND = 0 mode shapes (unit modal mass) [m per unit coordinate].
    mass_matrix : (P, P) sparse array, optional
        Consistent scalar mass [kg]; given, every integral is its bilinear form and
        ``mass`` is not used.

    Returns
    -------
    dict
        ``mass``, ``gyroscopic`` (``G_r = 2 Omega * gyroscopic``) and ``softening``
        (``Kc_r = Omega^2 * softening``), each ``(2 + b, 2 + b)``.
    """
    if mass_matrix is not None:
        return _consistent_integrals(nodes, mass_matrix, modes)
    p = nodes.shape[0]
    b = modes.shape[2]
    fields_ = np.zeros((p, 3, 2 + b))
    fields_[:, 2, 0] = 1.0
    fields_[:, :, 1] = _s(nodes[:, :, None])[:, :, 0]
    fields_[:, :, 2:] = modes
    m = mass[:, None, None]
    mass_matrix = np.einsum("pin,pim->nm", fields_, m * fields_)
    gyro = np.einsum("pin,pim->nm", fields_, m * _s(fields_))
    planar = fields_.copy()
    planar[:, 2] = 0.0
    hessian = np.zeros((2 + b, 2 + b))
    pq = nodes.copy()
    pq[:, 2] = 0.0
    hessian[1, 1] = -float(np.sum(mass * np.sum(pq * pq, axis=1)))
    cross = np.einsum("pi,pin->n", mass[:, None] * pq, _s(modes))
    hessian[1, 2:] = cross
    hessian[2:, 1] = cross
    softening = -(np.einsum("pin,pim->nm", fields_, m * planar) + hessian)
    gyro = 0.5 * (gyro - gyro.T)          # skew by construction; remove round-off
    return {"mass": 0.5 * (mass_matrix + mass_matrix.T), "gyroscopic": gyro,
            "softening": 0.5 * (softening + softening.T)}


def _hub_fields(nodes: np.ndarray, modes: np.ndarray) -> np.ndarray:
    """``B`` (P, 3, 2 + b): unit ``w``, the twist field ``e_z x Q``, then the modes."""
    out = np.zeros((nodes.shape[0], 3, 2 + modes.shape[2]))
    out[:, 2, 0] = 1.0
    out[:, :, 1] = _s(nodes[:, :, None])[:, :, 0]
    out[:, :, 2:] = modes
    return out


def _consistent_integrals(nodes: np.ndarray, mass_matrix, modes: np.ndarray) -> dict:
    """:func:`nd0_integrals` with the consistent mass: each ``sum m`` its bilinear form."""
    fields_ = _hub_fields(nodes, modes)
    planar = fields_.copy()
    planar[:, 2] = 0.0
    pq = nodes.copy()
    pq[:, 2] = 0.0
    b = modes.shape[2]
    hessian = np.zeros((2 + b, 2 + b))
    hessian[1, 1] = -float(mass_form(mass_matrix, pq[:, :, None], pq[:, :, None])[0, 0])
    cross = mass_form(mass_matrix, pq[:, :, None], _s(modes))[0]
    hessian[1, 2:] = cross
    hessian[2:, 1] = cross
    mass_ = mass_form(mass_matrix, fields_, fields_)
    gyro = mass_form(mass_matrix, fields_, _s(fields_))
    softening = -(mass_form(mass_matrix, fields_, planar) + hessian)
    gyro = 0.5 * (gyro - gyro.T)          # skew by construction; remove round-off
    return {"mass": 0.5 * (mass_ + mass_.T), "gyroscopic": gyro,
            "softening": 0.5 * (softening + softening.T)}


def _checked_mass_matrix(value, p: int, total: float) -> sp.csr_array:
    """The consistent scalar mass of a set, checked.

    Sparse, ``P x P``, finite, symmetric, and of the lumped masses' total (both describe
    the same disk).
    """
    mm = checked_point_mass_matrix(value, p, name="nd0.mass_matrix")
    if not abs(float(mm.sum()) - total) <= 1e-9 * max(total, 1e-300):
        raise ModelError(f"nd0.mass_matrix weighs {float(mm.sum()):.9g} kg, the point masses "
                         f"(nd0.mass) {total:.9g} kg: they must describe the same disk")
    return mm


@dataclass(frozen=True, eq=False)
class ZeroNodalDiameterModes:
    """The hub-clamped, nonrotating ND = 0 modes of a bladed disk (lumped or consistent mass).

    Parameters
    ----------
    nodes : (P, 3) array
        Point positions [m] in the disk frame (``z`` along the axis from the station).
    mass : (P,) array
        Lumped point masses [kg], >= 0 (the hub's clamped points included: they are part
        of the rigid inertia on ``w`` and ``theta_z``).
    modes : (P, 3, b) array
        Mode shapes, each of unit modal mass ``sum m |psi|^2 = 1`` (checked to 1e-8).
    frequencies_hz : (b,) array
        Their natural frequencies at rest [Hz], >= 0.
    geometric : (b, b) array, optional
        Geometric (centrifugal) stiffness of the modes per ``Omega^2`` [1/rad^2 ... at unit
        modal mass]; symmetric.
    mass_matrix : (P, P) sparse array, optional
        Consistent scalar mass [kg] of a finite-element disk (the same matrix as its
        :class:`~bladeshaft.disk.BladedDisk`'s ``mass_matrix``, of the same total as
        ``mass``): given, the unit modal mass is ``psi^T (Mc x I_3) psi = 1`` and every
        integral is its bilinear form (module docstring); ``mass`` then serves the
        disk-identity check of :class:`~bladeshaft.model.MountedDisk` only.

    Attributes
    ----------
    integrals : dict
        :func:`nd0_integrals` of the set, read-only arrays.
    """

    nodes: np.ndarray
    mass: np.ndarray
    modes: np.ndarray
    frequencies_hz: np.ndarray
    geometric: np.ndarray | None = None
    mass_matrix: sp.sparray | None = None
    integrals: dict = field(init=False, repr=False)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        nodes = as_array(self.nodes, name="nd0.nodes", shape=(None, 3))
        p = nodes.shape[0]
        mass = as_array(self.mass, name="nd0.mass", shape=(p,), nonnegative=True)
        modes = as_array(self.modes, name="nd0.modes", shape=(p, 3, None))
        b = modes.shape[2]
        freqs = as_array(self.frequencies_hz, name="nd0.frequencies_hz", shape=(b,),
                         nonnegative=True)
        mm = None
        if self.mass_matrix is not None:
            mm = _checked_mass_matrix(self.mass_matrix, p, float(np.sum(mass)))
            norms = np.diag(mass_form(mm, modes, modes))
            rule = "psi^T (Mc x I_3) psi = 1"
        else:
            norms = np.einsum("p,pin,pin->n", mass, modes, modes)
            rule = "sum m |psi|^2 = 1"
        bad = np.flatnonzero(np.abs(norms - 1.0) > 1e-8)
        if bad.size:
            raise ModelError(f"nd0.modes must have unit modal mass ({rule}); mode "
                             f"{int(bad[0]) + 1} has {norms[bad[0]]:.9g}")
        set_(self, "mass_matrix", mm)
        if self.geometric is not None:
            geo = as_array(self.geometric, name="nd0.geometric", shape=(b, b))
            if not np.allclose(geo, geo.T, rtol=1e-9, atol=1e-12 * max(np.abs(geo).max(), 1)):
                raise ModelError("nd0.geometric must be symmetric")
            set_(self, "geometric", readonly(0.5 * (geo + geo.T)))
        for key, value in (("nodes", nodes), ("mass", mass), ("modes", modes),
                           ("frequencies_hz", freqs)):
            set_(self, key, readonly(value))
        ints = nd0_integrals(nodes, mass, modes, mass_matrix=mm)
        set_(self, "integrals", {k: readonly(v) for k, v in ints.items()})

    @property
    def n_modes(self) -> int:
        """Number ``b`` of ND = 0 modes."""
        return int(self.modes.shape[2])

    @property
    def elastic(self) -> np.ndarray:
        """``diag(0, 0, k_1, ..., k_b)``, ``k_n = (2 pi f_n)^2``."""
        return np.diag(np.r_[0.0, 0.0, (2.0 * np.pi * self.frequencies_hz) ** 2])

    def truncated(self, n_modes: int) -> ZeroNodalDiameterModes:
        """The first ``n_modes`` modes."""
        geo = None if self.geometric is None else self.geometric[:n_modes, :n_modes]
        return ZeroNodalDiameterModes(self.nodes, self.mass, self.modes[:, :, :n_modes],
                                      self.frequencies_hz[:n_modes], geo, self.mass_matrix)

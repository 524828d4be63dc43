"""Constant-coefficient matrices ``M, C, K`` of the coupled rotor (paper Eq. 10).

The disk's speed-independent rotating-frame integrals (:attr:`BladedDisk.integrals`,
formulas in :mod:`bladeshaft.integrals`) combine at spin speed ``Omega`` into::

    M_r = mass,  G_r = 2 Omega gyroscopic,  K_r = elastic + Omega^2 (softening + stiffening)

and with the pair rotation ``J`` the fixed-frame coefficients are::

    M = M_r,  C = G_r + C_rot - 2 Omega M_r J,  K = K_r - Omega (G_r + C_rot) J + Omega^2 M_r J^2

to which the (possibly anisotropic, damped, cross-coupled) shaft is added as it stands.
Every coefficient is a polynomial in ``Omega`` (:class:`MatrixPolynomial`), so a sweep
forms its matrices at many speeds at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import as_bool, as_choice, as_float
from .errors import ModelError
from .integrals import DiskIntegrals
from .model import Rotor
from .symmetry import pair_rotation

__all__ = ["FRAMES", "STIFFENING_SOURCES", "Matrices", "MatrixPolynomial", "assemble",
           "coefficients"]

FRAMES = ("fixed", "rotating")
"""Frames of the coordinates: fixed in space, or rotating with the disk."""

STIFFENING_SOURCES = ("auto", "strips", "geometric_stiffness", "none")
"""Sources of the centrifugal stiffening of the disk modes (``stiffening_source``)."""


def _readonly(*arrays):
    for a in arrays:
        a.setflags(write=False)


@dataclass(frozen=True, eq=False)
class Matrices:
    """``M x'' + C x' + K x = 0`` at one speed (read-only arrays).

    Attributes
    ----------
    mass, damping, stiffness : (n, n) arrays
        SI units per coordinate (kg, kg m, kg m^2; N s/m ...; N/m ...).
    speed_rad_s : float
        Spin speed Omega [rad/s].
    frame : {"fixed", "rotating"}
        Frame of the coordinates.
    coordinates : tuple of str
        Coordinate names in matrix order (see :func:`bladeshaft.model.coordinate_names`).
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    speed_rad_s: float
    frame: str
    coordinates: tuple[str, ...]

    def __post_init__(self) -> None:
        _readonly(self.mass, self.damping, self.stiffness)

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return self.mass.shape[0]


@dataclass(frozen=True, eq=False)
class MatrixPolynomial:
    """The coefficients as polynomials in the spin speed ``Omega`` [rad/s].

    ``M``, ``C(Omega) = C0 + Omega C1``, ``K(Omega) = K0 + Omega K1 + Omega^2 K2``.

    Attributes
    ----------
    mass : (n, n) array
    damping : tuple (C0, C1) of (n, n) arrays
    stiffness : tuple (K0, K1, K2) of (n, n) arrays
    frame : str
    coordinates : tuple of str
    """

    mass: np.ndarray
    damping: tuple[np.ndarray, np.ndarray]
    stiffness: tuple[np.ndarray, np.ndarray, np.ndarray]
    frame: str
    coordinates: tuple[str, ...]

    def __post_init__(self) -> None:
        _readonly(self.mass, *self.damping, *self.stiffness)

    def at(self, speed_rad_s: float) -> Matrices:
        """The matrices at one speed."""
        speed = as_float(speed_rad_s, name="speed_rad_s")
        _, damping, stiffness = (a[0] for a in self.batch(np.array([speed])))
        return Matrices(mass=self.mass, damping=damping, stiffness=stiffness,
                        speed_rad_s=speed, frame=self.frame, coordinates=self.coordinates)

    def batch(self, speeds_rad_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``M, C, K`` stacked over ``speeds_rad_s``: three (K, n, n) arrays."""
        w = np.asarray(speeds_rad_s, dtype=float)[:, None, None]
        c0, c1 = self.damping
        k0, k1, k2 = self.stiffness
        m = np.broadcast_to(self.mass, (w.shape[0],) + self.mass.shape)
        with np.errstate(over="ignore", invalid="ignore"):
            c, k = c0 + w * c1, k0 + w * k1 + w**2 * k2
        bad = ~(np.all(np.isfinite(c), axis=(1, 2)) & np.all(np.isfinite(k), axis=(1, 2)))
        if np.any(bad):
            raise ModelError(f"speed {w[np.argmax(bad), 0, 0]:g} rad/s makes the matrices "
                             "overflow floating-point range: an impossible spin speed")
        return m, c, k


def _stiffening(ints: DiskIntegrals, source: str) -> np.ndarray | None:
    as_choice(source, name="stiffening_source", choices=STIFFENING_SOURCES)
    if source == "none":
        return None
    if source == "auto":
        return ints.geometric if ints.geometric is not None else ints.strips
    chosen = ints.strips if source == "strips" else ints.geometric
    if chosen is None:
        raise ModelError(f"centrifugal stiffening from {source!r} was asked for, but the "
                         f"disk has no {source.replace('_', ' ')}")
    return chosen


def coefficients(
    rotor: Rotor,
    *,
    frame: str = "fixed",
    coriolis: bool = True,
    centrifugal_stiffening: bool = True,
    stiffening_source: str = "auto",
) -> MatrixPolynomial:
    """The speed polynomials of ``rotor``'s matrices (options as in :func:`assemble`)."""
    as_choice(frame, name="frame", choices=FRAMES)
    coriolis = as_bool(coriolis, name="coriolis")
    centrifugal_stiffening = as_bool(centrifugal_stiffening, name="centrifugal_stiffening")
    if frame == "rotating" and not rotor.shaft.is_rigid:
        raise ModelError("frame = 'rotating' needs a rigid shaft: on a flexible shaft the "
                         "rotating-frame coefficients are periodic unless the support is "
                         "isotropic; use frame = 'fixed'")
    ints = rotor.disk.integrals
    n = ints.mass.shape[0]
    gyro = ints.gyroscopic
    if not coriolis:
        gyro = gyro.copy()
        gyro[4:, :] = 0.0
        gyro[:, 4:] = 0.0
    k2 = ints.softening
    stiff = _stiffening(ints, stiffening_source if centrifugal_stiffening else "none")
    if stiff is not None:
        k2 = k2 + stiff
    keep = slice(4, n) if rotor.shaft.is_rigid else slice(0, n)
    m_r, g1, c_rot, k_el, k2 = (a[keep, keep] for a in (ints.mass, 2.0 * gyro,
                                                         ints.rotating_damping, ints.elastic,
                                                         k2))
    zero = np.zeros_like(m_r)
    if frame == "rotating":
        return MatrixPolynomial(mass=m_r.copy(), damping=(c_rot.copy(), g1),
                                stiffness=(k_el.copy(), zero, k2), frame=frame,
                                coordinates=rotor.coordinates)
    j = pair_rotation(m_r.shape[0] // 2)
    mass = m_r.copy()
    c0, c1 = c_rot.copy(), g1 - 2.0 * m_r @ j
    k0, k1, k2 = k_el.copy(), -c_rot @ j, k2 - g1 @ j + m_r @ j @ j
    if not rotor.shaft.is_rigid:
        shaft = rotor.shaft
        k0[:4, :4] += shaft.stiffness
        c0[:4, :4] += shaft.damping
        mass[:4, :4] += np.diag([shaft.mass_kg] * 2 + [shaft.diametral_inertia_kg_m2] * 2)
        # gyroscopic moment of the lumped shaft inertia: Id phi_x'' + Omega Ip phi_y'
        c1[2, 3] += shaft.polar_inertia_kg_m2
        c1[3, 2] -= shaft.polar_inertia_kg_m2
    return MatrixPolynomial(mass=mass, damping=(c0, c1), stiffness=(k0, k1, k2), frame=frame,
                            coordinates=rotor.coordinates)


def assemble(
    rotor: Rotor,
    speed_rad_s: float,
    *,
    frame: str = "fixed",
    coriolis: bool = True,
    centrifugal_stiffening: bool = True,
    stiffening_source: str = "auto",
) -> Matrices:
    """Matrices ``M, C, K`` of ``rotor`` spinning at ``speed_rad_s``.

    Parameters
    ----------
    rotor : Rotor
    speed_rad_s : float
        Spin speed Omega [rad/s] about ``+z``.
    frame : {"fixed", "rotating"}
        ``"fixed"`` (default): coordinates fixed in space, constant coefficients for any
        shaft. ``"rotating"``: coordinates rotating with the disk; rigid shaft only
        (the paper's fixed-hub rotating frequencies).
    coriolis : bool
        ``False`` drops the rotating-frame velocity terms that involve a flexible
        coordinate, keeping the rigid-disk gyroscopic ones (paper Figs. 9 and 12).
    centrifugal_stiffening : bool
        ``False`` drops the strip / geometric-stiffness term (spin softening stays).
    stiffening_source : {"auto", "strips", "geometric_stiffness", "none"}
        Where the stiffening comes from; ``"auto"`` takes the disk's geometric stiffness
        if given, else its strips, else none.
    """
    return coefficients(rotor, frame=frame, coriolis=coriolis,
                        centrifugal_stiffening=centrifugal_stiffening,
                        stiffening_source=stiffening_source).at(speed_rad_s)

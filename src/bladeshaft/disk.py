"""The bladed disk in modal form: hub-fixed, nonrotating ND = 1 mode pairs of a cyclic disk.

Coordinates and units (SI throughout)
-------------------------------------
* Disk frame: ``z`` along the shaft axis, measured from the hub attachment point (the
  shaft station carrying the disk); ``x``, ``y`` in the plane of rotation. The disk spins
  about ``+z``.
* Generalized coordinates of a disk, in this order::

      u, v, phi_x, phi_y, qc_1, qs_1, ..., qc_b, qs_b

  ``u``, ``v`` [m] hub translations, ``phi_x``, ``phi_y`` [rad] hub tilts about ``x``
  and ``y`` (``phi_y = du/dz``, ``phi_x = -dv/dz``), ``qc_n``, ``qs_n`` the cos/sin
  members of the n-th hub-fixed, nonrotating one-nodal-diameter (ND = 1) mode pair,
  normalized here to unit modal mass [kg^0.5 m].
"""

from __future__ import annotations

import copy
import dataclasses
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ._validate import as_array, as_float, as_int, as_strips
from .errors import ModelError
from .integrals import (
    DiskIntegrals,
    checked_point_mass_matrix,
    disk_integrals,
    mass_form,
    strip_integral,
)
from .symmetry import pair_rotation, sector_permutation, sector_shift

__all__ = ["HUB_DOFS", "BladedDisk", "coordinate_names", "MAX_CYCLIC_TOLERANCE"]

HUB_DOFS = ("u", "v", "phi_x", "phi_y")
"""Names of the hub (shaft station) coordinates, in matrix order: m, m, rad, rad."""

MAX_CYCLIC_TOLERANCE = 1e-2
"""Largest accepted ``cyclic_tolerance``: past it a mode of another nodal diameter, or no
symmetry at all, would pass the ND = 1 checks."""


def coordinate_names(n_modes: int, *, rigid_shaft: bool = False) -> tuple[str, ...]:
    """Names of the generalized coordinates of one disk in matrix order."""
    disk = tuple(f"q{cs}_{n + 1}" for n in range(n_modes) for cs in ("c", "s"))
    return disk if rigid_shaft else HUB_DOFS + disk


def _check_positive_semidefinite(mass_matrix: sp.csr_array) -> None:
    """Refuse an indefinite consistent mass matrix (Sylvester's law of inertia).

    A sparse LU with a symmetric fill-reducing ordering and diagonal pivots only is an
    ``L D L^T`` in disguise: the signs of ``U``'s diagonal are the inertia of the matrix
    (0.6 s for the 42 000-point E3-like fan). Zero pivots are allowed: a reduced quadrature
    (ANSYS's 14-point rule for the 20-node brick) leaves zero-energy point patterns, and the
    basis is checked for positive kinetic energy separately.
    """
    try:
        lu = spla.splu(mass_matrix.tocsc(), permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                       options={"SymmetricMode": True})
    except RuntimeError:  # an exactly zero pivot: semidefinite at best, the basis decides
        return
    pivots = lu.U.diagonal()
    negative = pivots < -1e-10 * np.max(np.abs(pivots))
    if not np.array_equal(lu.perm_r, lu.perm_c) or np.any(negative):
        raise ModelError(f"disk.mass_matrix is indefinite ({int(np.sum(negative))} negative "
                         "pivots): a mass matrix gives no motion a negative kinetic energy")


def _shift_residual(phic, phis, shift_c, shift_s, beta: float, sign: float) -> float:
    """Relative misfit of the sector-shifted pair to ``R(beta)`` (``sign = -1``: reversed).

    A correctly oriented pair shifts as ``phic -> cos(beta) phic + sin(beta) phis`` and
    ``phis -> -sin(beta) phic + cos(beta) phis``; with the sin member reversed, ``sign``
    flips it back.
    """
    c, s = np.cos(beta), np.sin(beta)
    rc = np.linalg.norm(shift_c - (c * phic + sign * s * phis))
    rs = np.linalg.norm(sign * shift_s - (-s * phic + sign * c * phis))
    return float((rc + rs) / (np.linalg.norm(phic) + np.linalg.norm(phis)))


_STRIP_FIELDS = ("radial_strips", "radial_strip_mass", "tangential_strips",
                 "tangential_strip_mass")


def _checked_strips(values: dict, n_points: int) -> dict:
    """The strip fields validated (point indexes in range, masses of the same shape)."""
    out = {}
    for key in ("radial_strips", "tangential_strips"):
        strips = as_strips(values[key], n_points=n_points, name=f"disk.{key}")
        out[key] = strips
        mass_key = key.replace("strips", "strip_mass")
        mass = values[mass_key]
        if mass is not None:
            if strips is None:
                raise ModelError(f"disk.{mass_key} needs disk.{key}")
            mass = as_array(mass, name=f"disk.{mass_key}", shape=strips.shape,
                            nonnegative=True)
        out[mass_key] = mass
    return out


@dataclass(frozen=True, eq=False)
class BladedDisk:
    """Modal model of a cyclic-symmetric bladed disk, hub fixed, not rotating.

    Parameters
    ----------
    n_blades : int
        Number of identical sectors N (>= 3).
    nodes : (P, 3) array
        Equilibrium positions of the mass points in the disk frame [m]: ``z`` from the hub
        attachment point along the shaft. Include the hub's own points (zero in every
        mode); the rigid-disk inertia comes from all points.
    mass : (P,) array
        Lumped point masses [kg]. Used by the strip method, and for every inertia sum
        unless ``mass_matrix`` is given.
    frequency_hz : (b,) array
        Hub-fixed, nonrotating natural frequency of each ND = 1 pair [Hz].
    modes : (b, 2, P, 3) array
        Cos and sin member of each pair, Cartesian disk-frame components, any
        normalization. Stored canonical: each member scaled to unit modal mass and each
        pair oriented as the theory note requires ("Pair orientation": the sin member's
        sign flipped where needed, see :attr:`flipped`).
    geometric_stiffness : (2b, 2b) array, optional
        Modal geometric (stress) stiffness per ``Omega**2`` [kg] in the order c1, s1, ...,
        projected on ``modes`` exactly as given; rescaled here with the modes.
    radial_strips, tangential_strips : (S, L) int arrays, optional
        Point indexes root to tip of the strips of the centrifugal-stiffening strip
        method (paper Eq. 8c), padded at the end with -1.
    radial_strip_mass, tangential_strip_mass : (S, L) arrays, optional
        Mass [kg] each strip point carries in the strip method, when a strip stands for a
        band of points (a coarse breakdown, paper Fig. 3); default the point's ``mass``.
    mass_matrix : (P, P) sparse array, optional
        Consistent scalar mass matrix over the points [kg]; every mass sum of the
        formulation becomes the bilinear form with it.
    damping_ratio : float or (b,) array, optional
        Modal viscous damping ratio of the disk modes, acting in the rotating frame.
    cyclic_tolerance : float
        Relative tolerance of the cyclic-symmetry checks (point images, pair shift,
        commutation of the disk matrices with the pair rotation). Default 1e-5, at most
        :data:`MAX_CYCLIC_TOLERANCE`.
    mass_matrix_checked : bool
        ``mass_matrix`` is known positive semidefinite, so its factorization (the one
        expensive check of construction, 0.3 s for the E3-like fan) is skipped: set for an
        FE disk read from a cache entry verified by its checksum, which was checked before
        it was written by this package version. Its shape, symmetry and total are still
        checked. Default ``False``.
    truncated_from : BladedDisk, optional
        Set by :meth:`truncated` only: the disk whose first pairs this one keeps. Such a
        disk is checked to be a leading block of it instead of being validated again
        (every property checked at construction holds for a leading block), and its
        :attr:`integrals` are the leading blocks of the parent's.

    Attributes
    ----------
    flipped : tuple of bool
        Per pair, whether the sin member's sign was flipped to orient it.
    """

    n_blades: int
    nodes: np.ndarray
    mass: np.ndarray
    frequency_hz: np.ndarray
    modes: np.ndarray
    geometric_stiffness: np.ndarray | None = None
    radial_strips: np.ndarray | None = None
    tangential_strips: np.ndarray | None = None
    radial_strip_mass: np.ndarray | None = None
    tangential_strip_mass: np.ndarray | None = None
    mass_matrix: sp.csr_array | None = None
    damping_ratio: np.ndarray | float = 0.0
    cyclic_tolerance: float = 1e-5
    mass_matrix_checked: bool = field(default=False, repr=False)
    truncated_from: BladedDisk | None = field(default=None, repr=False)
    flipped: tuple[bool, ...] = field(default=(), init=False)

    def __post_init__(self) -> None:
        if self.truncated_from is not None:
            self._check_leading_block()
            return
        set_ = object.__setattr__
        n_blades = as_int(self.n_blades, name="disk.n_blades")
        if n_blades < 3:
            raise ModelError(
                f"disk.n_blades must be >= 3 (only then does ND = 1 alone couple with the "
                f"shaft); got {n_blades}"
            )
        set_(self, "n_blades", n_blades)
        set_(self, "cyclic_tolerance", as_float(
            self.cyclic_tolerance, name="disk.cyclic_tolerance", positive=True,
            maximum=MAX_CYCLIC_TOLERANCE))
        nodes = as_array(self.nodes, name="disk.nodes", shape=(None, 3))
        n_points = nodes.shape[0]
        if n_points == 0:
            raise ModelError("disk.nodes must hold at least one point")
        mass = as_array(self.mass, name="disk.mass", shape=(n_points,), nonnegative=True)
        if mass.sum() <= 0:
            raise ModelError("disk.mass must have a positive total")
        freq = as_array(self.frequency_hz, name="disk.frequency_hz", shape=(None,),
                        positive=True)
        b = freq.size
        modes = np.array(as_array(self.modes, name="disk.modes", shape=(b, 2, n_points, 3)))
        set_(self, "nodes", nodes)
        set_(self, "mass", mass)
        set_(self, "frequency_hz", freq)
        set_(self, "mass_matrix", self._checked_mass_matrix(n_points))
        zeta = as_array(self.damping_ratio, name="disk.damping_ratio", nonnegative=True)
        if zeta.ndim == 0:
            zeta = np.full(b, float(zeta))
        set_(self, "damping_ratio", as_array(zeta, name="disk.damping_ratio", shape=(b,),
                                             nonnegative=True))
        for key, value in _checked_strips(
                {key: getattr(self, key) for key in _STRIP_FIELDS}, n_points).items():
            set_(self, key, value)

        perm = sector_permutation(nodes, self.n_blades, self.cyclic_tolerance)
        if self.mass_matrix is None and np.max(np.abs(mass[perm] - mass)) > (
            self.cyclic_tolerance * mass.max()
        ):
            raise ModelError("disk.mass is not cyclic-symmetric: a point and its sector "
                             "image have different masses")
        scale, flipped = self._canonical_pairs(modes, perm)
        modes *= scale[:, :, None, None]
        modes.setflags(write=False)
        set_(self, "modes", modes)
        set_(self, "flipped", tuple(bool(f) for f in flipped))
        if self.geometric_stiffness is not None:
            kg = as_array(self.geometric_stiffness, name="disk.geometric_stiffness",
                          shape=(2 * b, 2 * b), symmetric=True)
            d = scale.reshape(-1)
            kg = d[:, None] * kg * d[None, :]
            kg.setflags(write=False)
            set_(self, "geometric_stiffness", kg)
        self._check_mass_positive_definite()

    # -- validation helpers (construction only) ------------------------------------------
    def _check_leading_block(self) -> None:
        parent = self.truncated_from
        b = self.frequency_hz.size
        same = (isinstance(parent, BladedDisk) and parent.truncated_from is None
                and self.n_blades == parent.n_blades and b < parent.n_modes
                and self.nodes is parent.nodes and self.mass is parent.mass
                and self.mass_matrix is parent.mass_matrix
                and np.array_equal(self.frequency_hz, parent.frequency_hz[:b])
                and np.array_equal(self.modes, parent.modes[:b]))
        if not same:
            raise ModelError("disk.truncated_from must be the disk whose first pairs this "
                             "one keeps; build truncated disks with BladedDisk.truncated()")
        object.__setattr__(self, "flipped", parent.flipped[:b])

    def _checked_mass_matrix(self, n_points: int) -> sp.csr_array | None:
        if self.mass_matrix is None:
            return None
        mm = checked_point_mass_matrix(self.mass_matrix, n_points, name="disk.mass_matrix")
        if mm.sum() <= 0:
            raise ModelError("disk.mass_matrix must have a positive total mass")
        if not self.mass_matrix_checked:
            _check_positive_semidefinite(mm)
        return mm

    def _canonical_pairs(self, modes: np.ndarray, perm: np.ndarray):
        """Unit-modal-mass scale of each member and the orientation flips (theory note)."""
        b = modes.shape[0]
        beta = 2.0 * np.pi / self.n_blades
        scale = np.ones((b, 2))
        flipped = np.zeros(b, dtype=bool)
        for n in range(b):
            label = f"disk.modes pair {n + 1} ({self.frequency_hz[n]:.6g} Hz)"
            for k, member in enumerate(("cos", "sin")):
                phi = modes[n, k]
                mm = float(mass_form(self.mass_operator, phi[:, :, None], phi[:, :, None])[0, 0])
                if not mm > 0:
                    raise ModelError(f"{label}: the {member} member has zero modal mass")
                scale[n, k] = 1.0 / np.sqrt(mm)
            phic, phis = modes[n, 0] * scale[n, 0], modes[n, 1] * scale[n, 1]
            shift_c = sector_shift(phic, perm, self.n_blades)
            shift_s = sector_shift(phis, perm, self.n_blades)
            r_plus, r_minus = (_shift_residual(phic, phis, shift_c, shift_s, beta, sign)
                               for sign in (1.0, -1.0))
            if r_minus < self.cyclic_tolerance <= r_plus:
                flipped[n] = True
                scale[n, 1] = -scale[n, 1]
            elif r_plus >= self.cyclic_tolerance:
                raise ModelError(
                    f"{label} is not a one-nodal-diameter pair of a cyclic model with "
                    f"{self.n_blades} sectors: under the sector shift its members do not "
                    f"rotate into each other (relative residual {min(r_plus, r_minus):.2e}, "
                    f"tolerance {self.cyclic_tolerance:g}). Give the cos and sin members of "
                    f"an ND = 1 mode, with the same normalization."
                )
        return scale, flipped

    def _check_mass_positive_definite(self) -> None:
        gram = self.inertia_gram
        scale = np.sqrt(np.abs(np.diag(gram))) + 1e-300
        normalized = gram / scale[:, None] / scale[None, :]
        names = coordinate_names(self.n_modes)
        threshold = 1e-10

        def smallest(k: int) -> float:
            return float(np.linalg.eigvalsh(normalized[:k, :k])[0])

        if smallest(len(names)) > threshold:
            return
        # The smallest eigenvalue of the leading k x k block does not increase with k
        # (interlacing): bisect for the first coordinate that makes the basis dependent.
        lo, hi = 3, len(names)  # smallest(lo) > threshold (or lo = 3), smallest(hi) <= it
        while hi - lo > 1:
            mid = (lo + hi) // 2
            lo, hi = (mid, hi) if smallest(mid) > threshold else (lo, mid)
        k = hi
        if k <= 4:
            raise ModelError("disk: the rigid-disk inertia is singular (all mass on the shaft "
                             "axis in one plane?); mass and diametral inertia must be positive")
        raise ModelError(
            f"disk.modes pair {(k - 5) // 2 + 1} ({names[k - 1]}) makes the mass matrix "
            f"singular: it is (nearly) a rigid-body motion of the disk or a combination of "
            f"the other modes (smallest normalized eigenvalue {smallest(k):.1e})"
        )

    # -- derived quantities ---------------------------------------------------------------
    @property
    def n_modes(self) -> int:
        """Number b of ND = 1 mode pairs."""
        return int(self.frequency_hz.size)

    @property
    def n_points(self) -> int:
        """Number P of mass points."""
        return int(self.nodes.shape[0])

    @cached_property
    def mass_operator(self) -> sp.csr_array:
        """The P x P scalar mass operator: ``mass_matrix``, else ``diag(mass)`` [kg]."""
        if self.mass_matrix is not None:
            return self.mass_matrix
        return sp.diags_array(self.mass, format="csr")

    @cached_property
    def fields(self) -> np.ndarray:
        """First-order displacement field of each generalized coordinate, (P, 3, 4 + 2b).

        ``r1_p = B_p x`` with ``x = (u, v, phi_x, phi_y, qc_1, qs_1, ...)``: unit hub
        translations, the small-tilt fields ``theta x Q_p``, and the canonical modes.
        """
        q = self.nodes
        zero, one = np.zeros(self.n_points), np.ones(self.n_points)
        hub = np.stack(
            [
                np.stack([one, zero, zero], axis=1),
                np.stack([zero, one, zero], axis=1),
                np.stack([zero, -q[:, 2], q[:, 1]], axis=1),  # e_x x Q
                np.stack([q[:, 2], zero, -q[:, 0]], axis=1),  # e_y x Q
            ],
            axis=2,
        )
        disk = self.modes.reshape(2 * self.n_modes, self.n_points, 3).transpose(1, 2, 0)
        out = np.concatenate([hub, disk], axis=2)
        out.setflags(write=False)
        return out

    @cached_property
    def inertia_gram(self) -> np.ndarray:
        """Mass matrix ``sum_pq M_pq B_p^T B_q`` of all 4 + 2b coordinates."""
        if self.truncated_from is not None:
            n = 4 + 2 * self.n_modes
            return self.truncated_from.inertia_gram[:n, :n]
        out = mass_form(self.mass_operator, self.fields, self.fields)
        out = 0.5 * (out + out.T)
        out.setflags(write=False)
        return out

    @property
    def total_mass_kg(self) -> float:
        """Total mass of the disk [kg]."""
        return float(self.inertia_gram[0, 0])

    @property
    def static_moment_kg_m(self) -> float:
        """``sum m z``: the first moment of the mass along the shaft axis from the hub."""
        return float(self.inertia_gram[0, 3])

    @property
    def polar_inertia_kg_m2(self) -> float:
        """``Ip = sum m (x^2 + y^2)`` about the shaft axis."""
        r2 = self.nodes[:, 0:1] ** 2 + self.nodes[:, 1:2] ** 2
        ones = np.ones((self.n_points, 1))
        return float(mass_form(self.mass_operator, r2[:, :, None], ones[:, :, None])[0, 0])

    @property
    def diametral_inertia_kg_m2(self) -> float:
        """``Id = sum m z^2 + Ip / 2`` about a diameter through the hub attachment point."""
        return float(self.inertia_gram[2, 2])

    @cached_property
    def integrals(self) -> DiskIntegrals:
        """Speed-independent rotating-frame integrals of all ``4 + 2b`` coordinates.

        Computed on first use and kept with this disk (a truncated disk takes the leading
        blocks of its parent's).
        """
        if self.truncated_from is not None:
            return self.truncated_from.integrals.leading(4 + 2 * self.n_modes)
        return disk_integrals(
            nodes=self.nodes, mass=self.mass, mass_operator=self.mass_operator,
            fields_=self.fields, inertia_gram=self.inertia_gram,
            frequency_hz=self.frequency_hz, damping_ratio=self.damping_ratio,
            strip_families=((self.radial_strips, self.radial_strip_mass),
                            (self.tangential_strips, self.tangential_strip_mass)),
            geometric_stiffness=self.geometric_stiffness,
            pair_rotation=pair_rotation(2 + self.n_modes), tolerance=self.cyclic_tolerance)

    def use_integrals(self, integrals: DiskIntegrals) -> None:
        """Keep ``integrals`` as this disk's :attr:`integrals` instead of computing them.

        For integrals computed from exactly this disk's arrays before (a verified cache
        entry: :func:`bladeshaft.inputs.generated_disk.generated_disk`); only their shapes
        are checked. Has no effect once :attr:`integrals` were computed.
        """
        n = 4 + 2 * self.n_modes
        for f in dataclasses.fields(integrals):
            a = getattr(integrals, f.name)
            if a is not None and np.shape(a) != (n, n):
                raise ModelError(f"disk integrals {f.name}: shape {np.shape(a)}, expected "
                                 f"({n}, {n})")
        self.__dict__.setdefault("integrals", integrals)  # where cached_property keeps it

    def with_strips(self, *, radial_strips=None, tangential_strips=None,
                    radial_strip_mass=None, tangential_strip_mass=None) -> BladedDisk:
        """The same disk with another strip breakdown; only the strips are validated.

        The result shares this disk's validated nodes, masses, modes and mass matrix and
        what depends on them alone (mass operator, fields, inertia); its integrals are
        computed for the new strips on first use. Omitted strips are absent.

        Parameters
        ----------
        radial_strips, tangential_strips : (S, L) int arrays, optional
            Point indexes of each strip, padded with -1.
        radial_strip_mass, tangential_strip_mass : (S, L) arrays, optional
            The mass each strip point carries [kg] (default: the point masses).
        """
        if self.truncated_from is not None:
            raise ModelError("with_strips() applies to a full disk, not a truncated one")
        checked = _checked_strips({"radial_strips": radial_strips,
                                   "tangential_strips": tangential_strips,
                                   "radial_strip_mass": radial_strip_mass,
                                   "tangential_strip_mass": tangential_strip_mass},
                                  self.n_points)
        new = copy.copy(self)  # no __post_init__: everything but the strips is unchanged
        for key, value in checked.items():
            object.__setattr__(new, key, value)
        new.__dict__.pop("integrals", None)
        if "integrals" in self.__dict__:  # only the strip term depends on the strips
            new.__dict__["integrals"] = dataclasses.replace(self.integrals, strips=strip_integral(
                nodes=new.nodes, mass=new.mass, fields_=new.fields,
                strip_families=((new.radial_strips, new.radial_strip_mass),
                                (new.tangential_strips, new.tangential_strip_mass)),
                pair_rotation=pair_rotation(2 + new.n_modes),
                tolerance=new.cyclic_tolerance))
        return new

    def truncated(self, n_modes: int) -> BladedDisk:
        """The same disk with only its first ``n_modes`` pairs (0 gives the rigid disk).

        The result shares this disk's arrays and integrals (:attr:`truncated_from`).
        """
        n_modes = as_int(n_modes, name="n_modes", minimum=0, maximum=self.n_modes)
        if n_modes == self.n_modes:
            return self
        parent = self.truncated_from or self
        keep = slice(0, 2 * n_modes)
        kg = None if self.geometric_stiffness is None else self.geometric_stiffness[keep, keep]
        return BladedDisk(
            n_blades=self.n_blades, nodes=self.nodes, mass=self.mass,
            frequency_hz=self.frequency_hz[:n_modes], modes=self.modes[:n_modes],
            geometric_stiffness=kg, radial_strips=self.radial_strips,
            tangential_strips=self.tangential_strips,
            radial_strip_mass=self.radial_strip_mass,
            tangential_strip_mass=self.tangential_strip_mass, mass_matrix=self.mass_matrix,
            damping_ratio=self.damping_ratio[:n_modes], cyclic_tolerance=self.cyclic_tolerance,
            truncated_from=parent)

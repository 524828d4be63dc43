r"""The rotor's axial and torsional coordinates: ``M, C, K`` of every station's ``w, theta_z``.

A separate, additive assembly beside :mod:`bladeshaft.assembly` (which keeps the lateral
``u, v, phi_x, phi_y`` and is unchanged). On an axisymmetric shaft without axial force or
torque the axial and torsional motions decouple exactly from the lateral ones (theory note,
section 12), and from each other, so they form a system of their own, ``2 n`` coordinates
``w_k, theta_z_k`` (station-major; :data:`~bladeshaft.shaft.AXIAL_TORSION_DOFS`):

- the shaft's bar matrices in tension and torsion (:func:`~bladeshaft.shaft.
  shaft_axial_torsion`: ``E A``, ``rho A``, ``G J``, ``rho J`` from the same sections);
- each :class:`~bladeshaft.shaft.RigidDisk` its mass on ``w`` and its polar inertia ``Ip``
  on ``theta_z`` (a lumped torsional inertia is a ``RigidDisk`` of that ``Ip``, mass 0 if
  it should not weigh axially);
- each bearing's ``kzz, czz`` on ``w`` and its torsional stiffness/damping to ground on
  ``theta_z``; a clamped bearing (or station) removes both coordinates;
- each :class:`~bladeshaft.shaft.TorsionalCoupling` between two stations' twists;
- the rotor's Rayleigh damping (``alpha M + beta K`` of everything but the bearings, as
  ROSS forms it on its six coordinates) and the shaft's own Rayleigh damping, in either
  frame: ``w`` and ``theta_z`` are the same in the fixed and rotating frames (they are
  invariant under a rotation about ``Z``), so no circulatory term arises;
- each flexible disk (:class:`~bladeshaft.model.MountedDisk` with ``nd0``): its
  hub-clamped ND = 0 modes (:class:`~bladeshaft.disk_nd0.ZeroNodalDiameterModes`) coupled
  to its station's ``w, theta_z`` by the disk's Lagrangian (hub rigid-body inertia,
  Coriolis ``2 Omega G``, spin softening and centrifugal stiffening ``Omega^2 (...)``;
  :mod:`bladeshaft.disk_nd0`), its mode coordinates ``<disk>.q0_1 ...`` appended after
  the stations, disk by disk. These modes are frame-invariant, so the rotating-frame
  matrices are the fixed-frame ones. A flexible disk without ``nd0`` is refused by name
  (treating it as rigid would silently drop its blades' ND = 0 modes).

A rotor of rigid disks has nothing that depends on the speed: an axisymmetric bar's axial
and torsional motions feel no gyroscopic or centrifugal term at this order.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ._validate import as_bool, as_float, freeze
from .assembly import Matrices
from .errors import ModelError
from .model import MountedDisk, Rotor
from .model.support import Shaft
from .shaft import AXIAL_TORSION_DOFS, shaft_axial_torsion

__all__ = ["MIXED_RATIO", "TORSIONAL_AXIAL_SOLVERS", "TorsionalAxialModes",
           "TorsionalAxialResonance", "TorsionalAxialSweep", "assemble_torsional_axial",
           "energy_shares", "mode_labels",
           "torsional_axial_campbell", "torsional_axial_coordinate_names",
           "torsional_axial_modes", "torsional_axial_polynomial",
           "torsional_axial_resonances"]

_RIGID_BODY_TOLERANCE = 1e-9  # as assembly.RIGID_BODY_TOLERANCE, relative to the term's size


def torsional_axial_coordinate_names(n_stations: int) -> tuple[str, ...]:
    """``("w_0", "theta_z_0", "w_1", ...)``: every station's axial/torsional coordinates."""
    return tuple(f"{dof}_{k}" for k in range(n_stations) for dof in AXIAL_TORSION_DOFS)


def _disk_prefix(index: int, disk: MountedDisk) -> str:
    return disk.name or f"disk{index}"


def _flexible_disks(rotor: Rotor) -> list[tuple[int, MountedDisk]]:
    """The rotor's flexible disks ``(index, disk)``, the family's model checked by name."""
    if isinstance(rotor.shaft, Shaft):
        raise ModelError("torsional/axial motion needs a shaft of beam elements (BeamShaft or "
                         "ElementShaft); the one-station support Shaft has no axial or "
                         "torsional stiffness")
    flexible = [(i, d) for i, d in enumerate(rotor.disks) if isinstance(d, MountedDisk)]
    for _, d in flexible:
        if d.nd0 is None:
            raise ModelError(f"torsional/axial motion of a flexible bladed disk ({d.label}) "
                             "needs its ND = 0 modes: give MountedDisk(..., nd0=...) "
                             "(bladeshaft.truss.hub_fixed_nd0_modes), or the disk as a "
                             "RigidDisk (its mass and polar inertia)")
    return flexible


def _all_names(rotor: Rotor, flexible) -> list[str]:
    """Every station's ``w, theta_z`` (clamped ones too), then each flexible disk's modes."""
    names = list(torsional_axial_coordinate_names(rotor.n_stations))
    for i, d in flexible:
        names += [f"{_disk_prefix(i, d)}.q0_{n + 1}" for n in range(d.nd0.n_modes)]
    return names


def _full_matrices(rotor: Rotor, speed: float, coriolis: bool, stiffening: bool):
    """``(M, C, K, names)`` on every station (clamped ones included), then the ND = 0 modes."""
    flexible = _flexible_disks(rotor)
    shaft = shaft_axial_torsion(rotor.shaft)
    ns = 2 * rotor.n_stations
    names = _all_names(rotor, flexible)
    size = len(names)
    mass, damping, stiffness = (np.zeros((size, size)) for _ in range(3))
    mass[:ns, :ns] = shaft.mass.toarray()
    stiffness[:ns, :ns] = shaft.stiffness.toarray()
    if rotor.shaft_damping is not None:
        # the shaft's own Rayleigh damping; w and theta_z are frame-invariant, so the
        # rotating (internal) kind adds no circulatory stiffness here
        damping[:ns, :ns] += np.asarray(rotor.shaft_damping.matrix(mass[:ns, :ns],
                                                                   stiffness[:ns, :ns]))
    for d in rotor.rigid_disks:
        w, t = 2 * d.station, 2 * d.station + 1
        mass[w, w] += d.mass_kg
        mass[t, t] += d.polar_inertia_kg_m2
    offset = ns
    for _, d in flexible:
        # the ND = 0 block: hub (w, theta_z) on the station, the modes appended (theory
        # note, section 12); frame-invariant, so the rotating-frame matrices stand as they are
        nd0 = d.nd0
        ints = nd0.integrals
        b = nd0.n_modes
        idx = np.r_[2 * d.station, 2 * d.station + 1, offset:offset + b]
        block = np.ix_(idx, idx)
        k_disk = nd0.elastic + speed**2 * ints["softening"]
        if stiffening and nd0.geometric is not None:
            k_disk[2:, 2:] += speed**2 * nd0.geometric
        mass[block] += ints["mass"]
        stiffness[block] += k_disk
        if coriolis:
            damping[block] += 2.0 * speed * ints["gyroscopic"]
        offset += b
    for c in rotor.torsional_couplings:
        k, cc = c.matrices()
        index = np.ix_([2 * c.station_a + 1, 2 * c.station_b + 1],
                       [2 * c.station_a + 1, 2 * c.station_b + 1])
        stiffness[index] += k
        damping[index] += cc
    if rotor.rayleigh_damping is not None:  # of everything but the bearings, as ROSS
        # (a flexible disk: its hub inertia only; its modes keep their own damping)
        damping[:ns, :ns] += np.asarray(rotor.rayleigh_damping.matrix(mass[:ns, :ns],
                                                                      stiffness[:ns, :ns]))
    for b in rotor.active_bearings:
        w, t = 2 * b.station, 2 * b.station + 1
        stiffness[w, w] += b.kzz
        damping[w, w] += b.czz
        stiffness[t, t] += b.torsional_stiffness_n_m_rad
        damping[t, t] += b.torsional_damping_n_m_s_rad
    return mass, damping, stiffness, tuple(names)


def _rigid_body_modes(keep: np.ndarray, n_stations: int,
                      stiffness: np.ndarray) -> np.ndarray | None:
    """The uniform axial translation and uniform twist, where no stiffness restrains them.

    (A free twist stays a null vector of ``K`` at every speed with flexible disks too: its
    spin softening cancels, theory note section 12; the solver needs ``K N = 0`` only.)
    """
    modes = []
    # measured against the stiffness acting on the station coordinates (shaft, bearings,
    # couplings, the disks' hub terms), not the whole K: the ND = 0 modes' own modal
    # stiffnesses (2 pi f)^2 of an FE disk reach 1e13 and would make a weak torsional
    # spring look like none (K dense, or the band path's sparse K)
    stations = int(np.count_nonzero(keep[:2 * n_stations]))
    on_stations = abs(stiffness[:, :stations])
    scale_k = max(float(on_stations.max()) if np.prod(on_stations.shape) else 0.0, 1.0)
    for offset in (0, 1):
        r = np.zeros(keep.size)
        r[offset:2 * n_stations:2] = 1.0
        r = r[keep]
        if not r.any():
            continue
        if np.abs(stiffness @ r).max() <= _RIGID_BODY_TOLERANCE * scale_k:
            modes.append(r / np.linalg.norm(r))
    return np.column_stack(modes) if modes else None


def assemble_torsional_axial(rotor: Rotor, speed_rad_s: float = 0.0, *, coriolis: bool = True,
                             stiffening: bool = True) -> Matrices:
    """``M, C, K`` of the rotor's axial and torsional coordinates (module docstring).

    Parameters
    ----------
    rotor : Rotor
        On a :class:`~bladeshaft.shaft.BeamShaft` or :class:`~bladeshaft.shaft.
        ElementShaft`; every flexible disk with its ``nd0`` modes.
    speed_rad_s : float
        Spin speed [rad/s]; the matrices of a rotor of rigid disks do not depend on it.
    coriolis : bool
        Keep the flexible disks' Coriolis matrix ``2 Omega G`` (default True).
    stiffening : bool
        Keep the ND = 0 modes' centrifugal (geometric) stiffening, when the set carries
        one (default True). Spin softening is always kept (it is kinetic).

    Returns
    -------
    Matrices
        Coordinates ``w_k, theta_z_k`` of the stations that are not clamped, then the
        ND = 0 mode coordinates of each flexible disk, in the fixed frame (the same as the
        rotating one for these coordinates); ``rigid_body_modes`` the unrestrained uniform
        translation and/or twist, for the solver to deflate.

    Raises
    ------
    ModelError
        For a shaft without axial/torsional matrices (the one-station ``Shaft``, a
        ``MatrixShaft``), a flexible disk without ``nd0``, or a coordinate without mass
        (every coordinate of a shaft with density has mass; a massless shaft between heavy
        stations is not condensed here).
    """
    speed = as_float(speed_rad_s, name="speed_rad_s")
    mass, damping, stiffness, names = _full_matrices(
        rotor, speed, as_bool(coriolis, name="coriolis"), as_bool(stiffening, name="stiffening"))
    keep, kept = _kept(rotor, names)
    index = np.ix_(keep, keep)
    m, c, k = mass[index], damping[index], stiffness[index]
    _check_mass(kept, np.diag(m))
    return Matrices(m, c, k, speed, "fixed", kept, _rigid_body_modes(keep, rotor.n_stations, k))


def _kept(rotor: Rotor, names) -> tuple[np.ndarray, tuple[str, ...]]:
    """The coordinates that are not clamped (a mask of ``names``) and their names."""
    keep = np.ones(len(names), dtype=bool)
    for s in rotor.clamped_stations:
        keep[2 * s:2 * s + 2] = False
    if not keep[:2 * rotor.n_stations].any() and len(names) == 2 * rotor.n_stations:
        raise ModelError("the rotor has no axial or torsional degrees of freedom: every "
                         "station is clamped")
    return keep, tuple(n for n, x in zip(names, keep, strict=True) if x)


def _check_mass(kept: tuple[str, ...], diagonal: np.ndarray) -> None:
    massless = [kept[i] for i in np.flatnonzero(diagonal <= 0.0)]
    if massless:
        raise ModelError(f"torsional/axial coordinate(s) {massless[:4]} carry no mass (a "
                         "massless shaft or station); give the shaft a density or the station "
                         "a RigidDisk")


def torsional_axial_polynomial(rotor: Rotor, *, coriolis: bool = True,
                               stiffening: bool = True):
    """The sparse coefficients of the axial/torsional coordinates over spin speed.

    ``M``, ``C(Omega) = C0 + Omega C1 + Omega^2 C2``, ``K(Omega) = K0 + Omega^2 K2``
    (:mod:`bladeshaft.torsional_axial_band`): the matrices of
    :func:`assemble_torsional_axial` at every speed, to round-off, in time and memory
    linear in the order.

    Parameters
    ----------
    rotor : Rotor
    coriolis, stiffening : bool
        As :func:`assemble_torsional_axial`.

    Returns
    -------
    bladeshaft.torsional_axial_band.TorsionalAxialPolynomial
        On the coordinates of :func:`assemble_torsional_axial`, its rigid-body modes too.

    Raises
    ------
    ModelError
        As :func:`assemble_torsional_axial`.
    """
    import scipy.sparse as sp

    from .torsional_axial_band import TorsionalAxialPolynomial, sparse_coefficients

    flexible = _flexible_disks(rotor)
    mass, damping, stiffness = sparse_coefficients(
        rotor, flexible, as_bool(coriolis, name="coriolis"),
        as_bool(stiffening, name="stiffening"))
    keep, kept = _kept(rotor, _all_names(rotor, flexible))
    pick = np.flatnonzero(keep)

    def cut(a):
        a = sp.csr_array(a)
        a.sum_duplicates()
        return sp.csr_array(a[pick][:, pick])

    mass = cut(mass)
    _check_mass(kept, mass.diagonal())
    k0 = cut(stiffness[0])
    return TorsionalAxialPolynomial(
        mass=mass, damping=tuple(cut(c) for c in damping), stiffness=(k0, cut(stiffness[1])),
        coordinates=kept, rigid_body_modes=_rigid_body_modes(keep, rotor.n_stations, k0))


@dataclass(frozen=True, eq=False)
class TorsionalAxialModes:
    """The natural modes of the axial/torsional coordinates at one speed.

    Attributes
    ----------
    eigenvalues : (n,) complex array
        ``lambda = sigma + i omega`` [1/s], one per conjugate pair (``omega >= 0``), in the
        dense solver's order (rising frequency).
    vectors : (n_dof, n) complex array
        Mode shapes (unit modal mass), rows in the order of ``coordinates``.
    axial_fraction : (n,) array
        Each mode's share of kinetic energy ``x^H M x`` in the axial coordinates ``w``
        (1: purely axial, 0: purely torsional).
    coordinates : tuple of str
    speed_rad_s : float
    residual : (n,) array
        Backward error of each eigenpair.
    """

    eigenvalues: np.ndarray
    vectors: np.ndarray
    axial_fraction: np.ndarray
    coordinates: tuple[str, ...]
    speed_rad_s: float
    residual: np.ndarray

    def __post_init__(self) -> None:
        freeze(self, "eigenvalues", "vectors", "axial_fraction", "residual")

    @property
    def frequencies_hz(self) -> np.ndarray:
        """Damped natural frequencies ``omega / (2 pi)`` [Hz]."""
        return self.eigenvalues.imag / (2.0 * np.pi)

    @property
    def kinds(self) -> tuple[str, ...]:
        """``"axial"`` or ``"torsional"`` per mode (more than half its kinetic energy)."""
        return tuple("axial" if f > 0.5 else "torsional" for f in self.axial_fraction)


def torsional_axial_modes(matrices: Matrices, *, method: str = "auto") -> TorsionalAxialModes:
    """Solve ``(lambda^2 M + lambda C + K) x = 0`` on the axial/torsional coordinates.

    The dense solver of :func:`bladeshaft.solve.natural_modes` (its rigid-body deflation
    too), without the lateral whirl (``w`` and ``theta_z`` do not whirl).

    Parameters
    ----------
    matrices : Matrices
        From :func:`assemble_torsional_axial`.
    method : {"auto", "gyroscopic", "general"}
        As :func:`bladeshaft.solve.natural_modes`.
    """
    from .solve.dense import solve_batch

    sol = solve_batch(matrices.mass[None], matrices.damping[None], matrices.stiffness[None],
                      method=method, rigid_body_modes=matrices.rigid_body_modes)
    vectors = sol.vectors[0]
    axial = np.array([n.startswith("w_") for n in matrices.coordinates])
    mx = matrices.mass @ vectors
    energy = np.real(np.conj(vectors) * mx)
    total = energy.sum(axis=0)
    fraction = np.divide(energy[axial].sum(axis=0), total, out=np.zeros_like(total),
                         where=total > 0)
    return TorsionalAxialModes(sol.eigenvalues[0], vectors, np.clip(fraction, 0.0, 1.0),
                               matrices.coordinates, matrices.speed_rad_s, sol.residual[0])


# -- Campbell sweep of the torsional/axial family -------------------------------------------

MIXED_RATIO = 0.5
"""A mode label names a second group when its share is at least this fraction of the
first's (as :data:`bladeshaft.character.MIXED_RATIO` for the lateral labels)."""


def _groups(coordinates: tuple[str, ...]) -> tuple[tuple[str, ...], np.ndarray]:
    """Group names and each coordinate's group index: shaft axial, shaft torsion, disks."""
    names = ["shaft axial", "shaft torsion"]
    index = np.zeros(len(coordinates), dtype=np.int64)
    for i, c in enumerate(coordinates):
        if c.startswith("w_"):
            index[i] = 0
        elif c.startswith("theta_z_"):
            index[i] = 1
        else:
            group = f"{c.rsplit('.q0_', 1)[0]} ND0"
            if group not in names:
                names.append(group)
            index[i] = names.index(group)
    return tuple(names), index


def energy_shares(vectors: np.ndarray, mass: np.ndarray,
                  coordinates: tuple[str, ...]) -> tuple[tuple[str, ...], np.ndarray]:
    """Each mode's kinetic-energy share per group, ``E_g = x_g^H M_gg x_g`` normalized.

    Groups: ``"shaft axial"`` (every station's ``w``), ``"shaft torsion"`` (every
    ``theta_z``) and ``"<disk> ND0"`` (a flexible disk's ND = 0 modes); the cross blocks
    (a hub motion with the disk modes) are left out, as in :mod:`bladeshaft.character`.

    Returns
    -------
    groups : tuple of str
    shares : (..., n_groups, n) array
        Summing to 1 over the groups.
    """
    groups, index = _groups(coordinates)
    shares = []
    for g in range(len(groups)):
        pick = np.flatnonzero(index == g)
        x = vectors[..., pick, :]
        mx = np.einsum("ij,...jn->...in", mass[np.ix_(pick, pick)], x)
        shares.append(np.real(np.sum(np.conj(x) * mx, axis=-2)))
    shares = np.stack(shares, axis=-2)
    total = shares.sum(axis=-2, keepdims=True)
    return groups, shares / np.where(total > 0, total, 1.0)


def mode_labels(groups: tuple[str, ...], shares: np.ndarray) -> np.ndarray:
    """``"fan ND0 + shaft torsion"``: the largest group, a strong second after ``+``."""
    order = np.argsort(-shares, axis=-2)
    first = np.take_along_axis(shares, order[..., :1, :], axis=-2)[..., 0, :]
    second = np.take_along_axis(shares, order[..., 1:2, :], axis=-2)[..., 0, :]
    names = np.asarray(groups, dtype=object)
    a, b = names[order[..., 0, :]], names[order[..., 1, :]]
    out = np.where(second >= MIXED_RATIO * first, a + " + " + b, a)
    return out.astype(str)


@dataclass(frozen=True, eq=False)
class TorsionalAxialSweep:
    """Tracked axial/torsional modes over spin speed (a torsional/axial Campbell diagram).

    Column ``j`` of every ``(K, n)`` array is one tracked curve, numbered by ascending
    frequency at the first speed. These modes do not whirl (``w``, ``theta_z`` and the
    ND = 0 modes are invariant under the spin): there is no forward or backward.

    Attributes
    ----------
    speed_rad_s : (K,) array
        Spin speeds [rad/s].
    frequency_hz, growth_rate_1_s : (K, n) arrays
        Damped natural frequency [Hz] and ``Re(lambda)`` [1/s].
    vectors : (K, n_dof, n) complex array
        Tracked eigenvectors (unit mass norm).
    coordinates : tuple of str
    mass : (n_dof, n_dof) array
    groups : tuple of str
        The energy groups of :func:`energy_shares`.
    shares : (K, n_groups, n) array
        Each mode's kinetic-energy share per group.
    residual : (K, n) array
        Backward error of each eigenpair.
    growth_rate_tolerance_1_s : (K, n) array or None
        The solve's error bound on each growth rate [1/s]
        (:attr:`bladeshaft.solve.ModalSolution.growth_rate_tolerance_1_s`, or the band
        solver's): a growth rate above it is an instability, not round-off. ``None``: not
        known (every growth rate above 0 then counts).
    count_method : (K,) str array, optional
        How the number of modes was confirmed at each speed, one of
        :data:`bladeshaft.solve.band.COUNT_METHODS`; ``None`` (a dense sweep): every mode
        solved. A band sweep (``solver="band"``) is NaN at the points outside its band
        (frequency, growth rate, shares, residual), as a lateral band sweep.
    """

    speed_rad_s: np.ndarray
    frequency_hz: np.ndarray
    growth_rate_1_s: np.ndarray
    vectors: np.ndarray
    coordinates: tuple[str, ...]
    mass: np.ndarray
    groups: tuple[str, ...]
    shares: np.ndarray
    residual: np.ndarray
    growth_rate_tolerance_1_s: np.ndarray | None = None
    count_method: np.ndarray | None = None

    def __post_init__(self) -> None:
        freeze(self, "speed_rad_s", "frequency_hz", "growth_rate_1_s", "vectors", "mass",
               "shares", "residual")
        if self.growth_rate_tolerance_1_s is not None:
            freeze(self, "growth_rate_tolerance_1_s")
        if self.count_method is not None:
            freeze(self, "count_method")

    @property
    def unstable(self) -> np.ndarray:
        """(K, n) mask of the points that grow by more than the solve's error bound.

        As :attr:`bladeshaft.sweep.Sweep.unstable`: an undamped mode's growth rate is
        round-off of either sign, never an instability.
        """
        tolerance = (0.0 if self.growth_rate_tolerance_1_s is None
                     else self.growth_rate_tolerance_1_s)
        return self.growth_rate_1_s > tolerance

    @property
    def damping_ratio(self) -> np.ndarray:
        """(K, n) ``-Re(lambda) / |lambda|`` [-], NaN where a mode does not oscillate."""
        from .solve import damping_ratio

        return damping_ratio(self.growth_rate_1_s + 2j * np.pi * self.frequency_hz)

    @property
    def log_decrement(self) -> np.ndarray:
        """(K, n) ``-2 pi Re(lambda) / Im(lambda)`` [-] (ROSS's); NaN where not oscillating."""
        from .solve import log_decrement

        return log_decrement(self.growth_rate_1_s + 2j * np.pi * self.frequency_hz)

    @property
    def n_modes(self) -> int:
        """Number of tracked curves."""
        return int(self.frequency_hz.shape[1])

    @property
    def label(self) -> np.ndarray:
        """(K, n) labels of every mode at every speed (:func:`mode_labels`)."""
        return mode_labels(self.groups, self.shares)

    @property
    def curve_labels(self) -> list[str]:
        """One label per curve: the one it has at most of its speeds (first on a tie).

        Of the speeds where the curve is solved (a band sweep's NaN points have none).
        """
        out = []
        solved = np.isfinite(self.frequency_hz)
        for column, here in zip(self.label.T, solved.T, strict=True):
            column = column[here] if here.any() else column
            values, counts = np.unique(column, return_counts=True)
            best = counts.max()
            out.append(str(next(v for v in column if counts[values == v][0] == best)))
        return out

    def columns(self, index) -> TorsionalAxialSweep:
        """The sweep with only the curves ``index`` (a slice or columns), in that order."""
        return replace(self, **{name: getattr(self, name)[..., index] for name in _PER_CURVE
                                if getattr(self, name) is not None})

    def lowest(self, n_modes: int | None) -> TorsionalAxialSweep:
        """The first ``n_modes`` curves (all when ``None``)."""
        if n_modes is None or n_modes >= self.n_modes:
            return self
        return self.columns(slice(0, n_modes))

    def restricted(self, inside: np.ndarray) -> TorsionalAxialSweep:
        """The sweep with only the points ``inside`` (K, n) of each curve (others NaN).

        Curves with no point inside are dropped; tracking is unchanged (as
        :meth:`bladeshaft.sweep.Sweep.restricted`).
        """
        inside = np.asarray(inside, dtype=bool) & np.isfinite(self.frequency_hz)
        cols = np.flatnonzero(inside.any(axis=0))
        kept, inside = self.columns(cols), inside[:, cols]
        masked = {name: np.where(inside[:, None, :] if name == "shares" else inside,
                                 getattr(kept, name), np.nan)
                  for name in _PER_CURVE if name != "vectors"
                  and getattr(kept, name) is not None}
        return replace(kept, **masked)


_PER_CURVE = ("frequency_hz", "growth_rate_1_s", "vectors", "shares", "residual",
              "growth_rate_tolerance_1_s")
"""The :class:`TorsionalAxialSweep` arrays with one entry per curve on their last axis."""

TORSIONAL_AXIAL_SOLVERS = ("dense", "band")
"""The solvers of :func:`torsional_axial_campbell`: every mode densely, or the band
(:mod:`bladeshaft.torsional_axial_band`)."""


def torsional_axial_campbell(rotor: Rotor, speeds_rad_s, *, coriolis: bool = True,
                             stiffening: bool = True, solver: str = "dense",
                             n_modes: int | None = None, max_frequency_hz: float | None = None,
                             progress=None) -> TorsionalAxialSweep:
    """The tracked axial/torsional modes of ``rotor`` over spin speed.

    Parameters
    ----------
    rotor : Rotor
        As :func:`assemble_torsional_axial`.
    speeds_rad_s : sequence of float
        Strictly increasing speeds [rad/s], >= 0.
    coriolis, stiffening : bool
        As :func:`assemble_torsional_axial`.
    solver : {"dense", "band"}
        ``"dense"`` (default): every mode at every speed (dense solves); ``"band"``: only
        the band, on sparse matrices (:mod:`bladeshaft.torsional_axial_band`, the lateral
        family's :func:`bladeshaft.solve.band.solve_band`), which needs ``n_modes`` or
        ``max_frequency_hz``.
    n_modes : int, optional
        With ``"band"``: the ``n_modes`` modes of smallest ``|lambda|`` at each speed (the
        undamped natural frequency ``2 pi f_n``); with ``"dense"``: not taken (use
        :meth:`TorsionalAxialSweep.lowest`).
    max_frequency_hz : float, optional
        With ``"band"``: every mode with ``|lambda| <= 2 pi max_frequency_hz`` [Hz].
    progress : callable, optional
        ``progress(done, total)`` after each requested speed of a band solve.

    Returns
    -------
    TorsionalAxialSweep
        The modes of the axial/torsional coordinates (every one, or the band's, NaN
        outside it), tracked by continuation (:func:`bladeshaft.tracking.track`,
        mass-weighted correlation); a band sweep's ``count_method`` says how each speed's
        number of modes was confirmed.

    Raises
    ------
    ModelError
        For ``"band"`` without exactly one of ``n_modes`` and ``max_frequency_hz``, or
        either with ``"dense"``.
    SolverError
        From the band solver: a mode of the band not verified, or its count not matching
        an independent one (the speed is named).
    """
    from ._validate import as_array, as_choice, as_increasing, as_int
    from .solve.dense import solve_batch
    from .tracking import Batch, track

    speeds = as_increasing(speeds_rad_s, name="speeds_rad_s")
    as_array(speeds, name="speeds_rad_s", nonnegative=True)
    as_choice(solver, name="solver", choices=TORSIONAL_AXIAL_SOLVERS)
    if solver == "band":
        if (n_modes is None) == (max_frequency_hz is None):
            raise ModelError("solver 'band' needs exactly one of n_modes and "
                             "max_frequency_hz (the band)")
        if n_modes is not None:
            n_modes = as_int(n_modes, name="n_modes", minimum=1)
        else:
            max_frequency_hz = as_float(max_frequency_hz, name="max_frequency_hz",
                                        positive=True)
        return _band_campbell(rotor, np.asarray(speeds, dtype=float), n_modes,
                              max_frequency_hz, coriolis, stiffening, progress)
    if n_modes is not None or max_frequency_hz is not None:
        raise ModelError("n_modes and max_frequency_hz choose the band of solver 'band'; the "
                         "dense solver solves every mode (keep the lowest curves with "
                         "TorsionalAxialSweep.lowest)")
    first = assemble_torsional_axial(rotor, float(speeds[0]), coriolis=coriolis,
                                     stiffening=stiffening)
    mass = first.mass
    residuals = {}

    def solve(values: np.ndarray) -> Batch:
        mats = [assemble_torsional_axial(rotor, float(s), coriolis=coriolis,
                                         stiffening=stiffening) for s in values]
        sol = solve_batch(np.stack([m.mass for m in mats]), np.stack([m.damping for m in mats]),
                          np.stack([m.stiffness for m in mats]),
                          rigid_body_modes=first.rigid_body_modes)
        if not residuals:
            residuals["first"] = sol.residual
            residuals["tolerance"] = sol.growth_rate_tolerance_1_s
        return Batch(sol.eigenvalues, sol.vectors, mass)

    tracked = track(solve, speeds)
    lam = tracked.eigenvalues
    groups, shares = energy_shares(tracked.vectors, mass, first.coordinates)
    residual = np.take_along_axis(residuals["first"], tracked.permutations, axis=1)
    tolerance = np.take_along_axis(residuals["tolerance"], tracked.permutations, axis=1)
    return TorsionalAxialSweep(np.array(speeds, dtype=float), lam.imag / (2 * np.pi), lam.real,
                               tracked.vectors, first.coordinates, np.array(mass), groups,
                               shares, residual, tolerance)


def _band_campbell(rotor, speeds, n_modes, max_frequency_hz, coriolis, stiffening,
                   progress) -> TorsionalAxialSweep:
    """``torsional_axial_campbell(..., solver="band")``: NaN outside the band, dense order."""
    from .torsional_axial_band import band_modes

    poly = torsional_axial_polynomial(rotor, coriolis=coriolis, stiffening=stiffening)
    band = band_modes(poly, speeds, n_modes=n_modes, max_frequency_hz=max_frequency_hz,
                      progress=progress)
    lam = band.eigenvalues
    groups, shares = energy_shares(band.vectors, band.mass, poly.coordinates)
    sweep = TorsionalAxialSweep(np.array(speeds, dtype=float), lam.imag / (2 * np.pi),
                                lam.real, band.vectors, poly.coordinates, band.mass, groups,
                                shares, band.residual,
                                growth_rate_tolerance_1_s=band.growth_rate_tolerance_1_s,
                                count_method=band.count_method)
    return _dense_order(sweep.restricted(band.in_band))


def _dense_order(sweep: TorsionalAxialSweep) -> TorsionalAxialSweep:
    """The curves in the dense sweep's order: ascending frequency at the first speed.

    As the dense solver orders a point's modes (:func:`bladeshaft.solve.dense._select`):
    by ``Im(lambda)``, stable, real roots (frequency 0) from the largest ``Re`` down; the
    band solver's are by ``|lambda|``, which differs where a root is real (overdamped).
    Curves that enter the band after the first speed follow, in the order of the speed
    and frequency where they enter.
    """
    freq, growth = sweep.frequency_hz, sweep.growth_rate_1_s
    entry = np.argmax(np.isfinite(freq), axis=0)          # the first speed in the band
    cols = np.arange(freq.shape[1])
    f0, g0 = freq[entry, cols], growth[entry, cols]
    order = np.lexsort((cols, np.where(f0 == 0.0, -g0, 0.0), f0, entry))
    return sweep.columns(order)


# -- crossings with engine-order and fixed-frequency lines ----------------------------------

@dataclass(frozen=True)
class TorsionalAxialResonance:
    """A crossing of a tracked axial/torsional curve with an excitation line.

    Either an engine-order line ``f = k Omega / 2 pi`` (``order = k``,
    ``fixed_frequency_hz`` None; ``k = 1`` is a torsional critical speed) or a
    fixed-frequency line ``f = f_0`` (``order`` None; e.g. twice a 50 Hz grid, 100 Hz, the
    electrical torque of a generator's unbalanced load).

    Attributes
    ----------
    mode : int
        Tracked curve number (1-based, the sweep's column + 1).
    order : int or None
    fixed_frequency_hz : float or None
        ``f_0`` [Hz].
    speed_rad_s, frequency_hz : float
        The crossing, interpolated linearly between the two bracketing sweep points (its
        error shrinks with the square of the speed step).
    label : str
        What the mode is at the nearer sweep point (:func:`mode_labels`).
    """

    mode: int
    order: int | None
    fixed_frequency_hz: float | None
    speed_rad_s: float
    frequency_hz: float
    label: str

    @property
    def line(self) -> str:
        """``"1x"``, ``"2x"``, ... or ``"100 Hz"``: the line it lies on."""
        return f"{self.order}x" if self.order is not None else f"{self.fixed_frequency_hz:g} Hz"


def torsional_axial_resonances(sweep: TorsionalAxialSweep, engine_orders=(1,),
                               fixed_frequencies_hz=()) -> list[TorsionalAxialResonance]:
    """Crossings of every tracked curve with ``k Omega`` and with fixed frequencies.

    The torsional critical speeds are the crossings of the ``1x`` line and, for an
    excitation of a fixed frequency (a grid's, its double), of that line.

    Parameters
    ----------
    sweep : TorsionalAxialSweep
        From :func:`torsional_axial_campbell`.
    engine_orders : sequence of int
        Orders ``k >= 1`` (default ``(1,)``).
    fixed_frequencies_hz : sequence of float
        Line frequencies [Hz], > 0.

    Returns
    -------
    list of TorsionalAxialResonance
        Sorted by speed, engine-order lines before fixed ones at a tie. A zero-frequency
        curve (a free twist or translation) crosses nothing.
    """
    from ._validate import as_int
    from .limits import MAX_ENGINE_ORDER, MAX_ENGINE_ORDERS, MAX_FIXED_FREQUENCIES

    if not isinstance(sweep, TorsionalAxialSweep):
        raise ModelError(f"sweep must be a TorsionalAxialSweep; got {type(sweep).__name__}")
    orders = list(engine_orders)
    if len(orders) > MAX_ENGINE_ORDERS:
        raise ModelError(f"engine_orders lists {len(orders)} orders; at most "
                         f"{MAX_ENGINE_ORDERS}")
    orders = [as_int(k, name=f"engine_orders[{i}]", minimum=1, maximum=MAX_ENGINE_ORDER)
              for i, k in enumerate(orders)]
    fixed = list(fixed_frequencies_hz)
    if len(fixed) > MAX_FIXED_FREQUENCIES:
        raise ModelError(f"fixed_frequencies_hz lists {len(fixed)} frequencies; at most "
                         f"{MAX_FIXED_FREQUENCIES}")
    fixed = [as_float(f, name=f"fixed_frequencies_hz[{i}]", positive=True)
             for i, f in enumerate(fixed)]
    speeds, freq = sweep.speed_rad_s, sweep.frequency_hz
    labels = sweep.label
    lines = [(k, None, k * speeds / (2 * np.pi)) for k in orders]
    lines += [(None, f, np.full(speeds.size, f)) for f in fixed]
    out = []
    for order, f0, line in lines:
        gap = freq - line[:, None]                            # (K, n)
        lo, hi = gap[:-1], gap[1:]
        crossing = ((lo > 0) & (hi <= 0)) | ((lo < 0) & (hi >= 0))
        crossing &= (freq[:-1] > 0) & (freq[1:] > 0)          # never a rigid-body root
        for i, mode in zip(*np.nonzero(crossing), strict=True):
            t = lo[i, mode] / (lo[i, mode] - hi[i, mode])
            speed = speeds[i] + t * (speeds[i + 1] - speeds[i])
            near = i if t < 0.5 else i + 1
            out.append(TorsionalAxialResonance(
                mode=int(mode) + 1, order=order, fixed_frequency_hz=f0,
                speed_rad_s=float(speed),
                frequency_hz=float(f0 if f0 is not None else order * speed / (2 * np.pi)),
                label=str(labels[near, mode])))
    return sorted(out, key=lambda r: (r.speed_rad_s, r.order is None, r.order or 0,
                                      r.fixed_frequency_hz or 0.0))

"""Constant-coefficient matrices ``M, C, K`` of the coupled rotor (paper Eq. 10).

One bladed disk. The disk's speed-independent rotating-frame integrals
(:attr:`BladedDisk.integrals`, formulas in :mod:`bladeshaft.integrals`) combine at spin
speed ``Omega`` into::

    M_r = mass,  G_r = 2 Omega gyroscopic,  K_r = elastic + Omega^2 (softening + stiffening)

and with the pair rotation ``J`` the disk's fixed-frame block (order ``4 + 2b``, the hub
coordinates first) is::

    M = M_r,  C = G_r + C_rot - 2 Omega M_r J,  K = K_r - Omega (G_r + C_rot) J + Omega^2 M_r J^2

The rotor. The shaft is added in the fixed frame as it stands (it may be anisotropic,
damped, cross-coupled): for the single-station form the 4 x 4 support of
:class:`~bladeshaft.model.Shaft`; for a whole rotor every station's ``u, v, phi_x, phi_y``
(station-major), with the shaft's ``M_s``, ``C_s + Omega G_s``, ``K_s``, the rigid disks'
inertia and gyroscopic terms and the bearings' 2 x 2 ``K_b``, ``C_b`` on their station's
``u, v``. Each bladed disk's block is scattered onto its own station: the hub block adds to
that station's four coordinates (its rigid inertia counted once, there), its pair
coordinates are appended after all stations, disk by disk. Then

1. the coordinates of clamped stations are removed;
2. coordinates without mass (a zero row of ``M``) are condensed statically,
   ``K0 <- K0_rr - K0_rc K0_cc^-1 K0_cr``: exact when they carry no velocity term and
   their stiffness does not depend on speed, refused (:class:`ModelError`) otherwise;
3. the rigid-body modes are found: the rigid motions of the shaft line (two translations,
   two tilts) that every stiffness term annihilates (a free-free or singly supported
   rotor); the solver deflates them exactly (:mod:`bladeshaft.solve`).

Every coefficient is a polynomial in ``Omega`` (:class:`MatrixPolynomial`), plus, for a
bearing tabulated against speed, a term interpolated linearly in its table
(:class:`BearingTable`), so a sweep forms its matrices at many speeds at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validate import as_bool, as_choice, as_float, readonly
from .disk import BladedDisk
from .errors import ModelError
from .integrals import DiskIntegrals
from .model import Rotor, coordinate_names, disk_coordinate_names
from .shaft import station_coordinate_names
from .symmetry import pair_rotation

__all__ = ["FRAMES", "STIFFENING_SOURCES", "RIGID_BODY_TOLERANCE", "BearingTable", "Matrices",
           "MatrixPolynomial", "assemble", "coefficients", "disk_block"]

FRAMES = ("fixed", "rotating")
"""Frames of the coordinates: fixed in space, or rotating with the disk."""

STIFFENING_SOURCES = ("auto", "strips", "geometric_stiffness", "none")
"""Sources of the centrifugal stiffening of the disk modes (``stiffening_source``)."""

RIGID_BODY_TOLERANCE = 1e-9
"""A rigid motion of the shaft line is a rigid-body mode when every stiffness term moves
it by less than this fraction of the term's own size (step 3 of the module docstring)."""

_CONDITION_LIMIT = 1e13  # massless coordinates whose stiffness is this ill-conditioned: refused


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
        Coordinate names in matrix order (see :mod:`bladeshaft.model`).
    rigid_body_modes : (n, r) array or None
        The rotor's rigid-body modes (module docstring), for the solver to deflate.
    """

    mass: np.ndarray
    damping: np.ndarray
    stiffness: np.ndarray
    speed_rad_s: float
    frame: str
    coordinates: tuple[str, ...]
    rigid_body_modes: np.ndarray | None = None

    def __post_init__(self) -> None:
        _readonly(self.mass, self.damping, self.stiffness)

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return self.mass.shape[0]


@dataclass(frozen=True, eq=False)
class BearingTable:
    """A bearing's coefficients tabulated against speed, on two coordinates (read-only).

    Attributes
    ----------
    label : str
        How errors name the bearing.
    index : (2,) int array
        Positions of its station's ``u, v`` among the polynomial's coordinates.
    speeds_rad_s : (s,) array
        Table speeds [rad/s], increasing; linear interpolation between them.
    stiffness, damping : (s, 2, 2) arrays
        ``[[kxx, kxy], [kyx, kyy]]`` [N/m] and ``[[cxx, ...]]`` [N s/m] at each speed.
    """

    label: str
    index: np.ndarray
    speeds_rad_s: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray

    def __post_init__(self) -> None:
        _readonly(self.index, self.speeds_rad_s, self.stiffness, self.damping)

    def at(self, speeds_rad_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(K, C)``, each (k, 2, 2), at ``speeds_rad_s`` (k,).

        Raises
        ------
        ModelError
            If a speed lies outside the table (no extrapolation).
        """
        w = np.asarray(speeds_rad_s, dtype=float)
        s = self.speeds_rad_s
        outside = (w < s[0]) | (w > s[-1])
        if np.any(outside):
            bad = float(w[np.flatnonzero(outside)[0]])
            raise ModelError(f"{self.label}: speed {bad:g} rad/s is outside its coefficient "
                             f"table ({s[0]:g} to {s[-1]:g} rad/s); extend speeds_rad_s")
        k = np.empty((w.size, 2, 2))
        c = np.empty((w.size, 2, 2))
        for i in range(2):
            for j in range(2):
                k[:, i, j] = np.interp(w, s, self.stiffness[:, i, j])
                c[:, i, j] = np.interp(w, s, self.damping[:, i, j])
        return k, c


@dataclass(frozen=True, eq=False)
class MatrixPolynomial:
    """The coefficients as functions of the spin speed ``Omega`` [rad/s].

    ``M``, ``C(Omega) = C0 + Omega C1 + sum_b C_b(Omega)``,
    ``K(Omega) = K0 + Omega K1 + Omega^2 K2 + sum_b K_b(Omega)``, the sums over the
    bearings tabulated against speed (:class:`BearingTable`).

    Attributes
    ----------
    mass : (n, n) array
    damping : tuple (C0, C1) of (n, n) arrays
    stiffness : tuple (K0, K1, K2) of (n, n) arrays
    frame : str
    coordinates : tuple of str
    tables : tuple of BearingTable
    rigid_body_modes : (n, r) array or None
        Rigid-body modes (orthonormal columns), ``None`` when there are none.
    expansion : (N, n) array or None
        Maps a vector of the ``n`` coordinates onto all ``N`` station and disk coordinates
        (``all_coordinates``): clamped ones zero, condensed ones recovered statically.
        ``None`` means the identity.
    all_coordinates : tuple of str or None
        Names of those ``N`` coordinates.
    """

    mass: np.ndarray
    damping: tuple[np.ndarray, np.ndarray]
    stiffness: tuple[np.ndarray, np.ndarray, np.ndarray]
    frame: str
    coordinates: tuple[str, ...]
    tables: tuple[BearingTable, ...] = ()
    rigid_body_modes: np.ndarray | None = None
    expansion: np.ndarray | None = None
    all_coordinates: tuple[str, ...] | None = None

    def __post_init__(self) -> None:
        _readonly(self.mass, *self.damping, *self.stiffness)
        for a in (self.rigid_body_modes, self.expansion):
            if a is not None:
                a.setflags(write=False)

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return self.mass.shape[0]

    def at(self, speed_rad_s: float) -> Matrices:
        """The matrices at one speed."""
        speed = as_float(speed_rad_s, name="speed_rad_s")
        _, damping, stiffness = (x[0] for x in self.batch(np.array([speed])))
        return Matrices(mass=self.mass, damping=damping, stiffness=stiffness,
                        speed_rad_s=speed, frame=self.frame, coordinates=self.coordinates,
                        rigid_body_modes=self.rigid_body_modes)

    def batch(self, speeds_rad_s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``M, C, K`` stacked over ``speeds_rad_s``: three (K, n, n) arrays."""
        speeds = np.asarray(speeds_rad_s, dtype=float)
        w = speeds[:, None, None]
        c0, c1 = self.damping
        k0, k1, k2 = self.stiffness
        m = np.broadcast_to(self.mass, (w.shape[0],) + self.mass.shape)
        with np.errstate(over="ignore", invalid="ignore"):
            c, k = c0 + w * c1, k0 + w * k1 + w**2 * k2
        for table in self.tables:
            kb, cb = table.at(speeds)
            ix = np.ix_(table.index, table.index)
            k[(slice(None),) + ix] += kb
            c[(slice(None),) + ix] += cb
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


def disk_block(disk: BladedDisk, *, frame: str = "fixed", coriolis: bool = True,
               centrifugal_stiffening: bool = True, stiffening_source: str = "auto"):
    """One disk's ``(M, C0, C1, K0, K1, K2)``, order ``4 + 2b`` (hub first), no shaft.

    In the fixed frame (module docstring) or, with ``frame = "rotating"``, the
    rotating-frame matrices themselves (``C0 = C_rot``, ``C1 = G_r / Omega``, ``K1 = 0``).
    """
    ints = disk.integrals
    gyro = ints.gyroscopic
    if not coriolis:
        gyro = gyro.copy()
        gyro[4:, :] = 0.0
        gyro[:, 4:] = 0.0
    k2 = ints.softening
    stiff = _stiffening(ints, stiffening_source if centrifugal_stiffening else "none")
    if stiff is not None:
        k2 = k2 + stiff
    m_r, g1, c_rot, k_el = ints.mass, 2.0 * gyro, ints.rotating_damping, ints.elastic
    if frame == "rotating":
        return m_r, c_rot, g1, k_el, np.zeros_like(m_r), k2
    j = pair_rotation(m_r.shape[0] // 2)
    return (m_r, c_rot, g1 - 2.0 * m_r @ j, k_el, -c_rot @ j, k2 - g1 @ j + m_r @ j @ j)


def _rigid_motions(positions_m: np.ndarray, size: int) -> np.ndarray:
    """(size, 4) rigid motions of the shaft line: u, v translations; tilts about y and x.

    Tilt about y: ``u = z - z_mid, phi_y = 1``; about x: ``v = -(z - z_mid), phi_x = 1``
    (``phi_y = du/dz``, ``phi_x = -dv/dz``); disk pair coordinates zero. Unit columns.
    """
    z = positions_m - 0.5 * (positions_m[0] + positions_m[-1])
    r = np.zeros((size, 4))
    for s, zs in enumerate(z):
        r[4 * s, 0] = r[4 * s + 1, 1] = 1.0
        r[4 * s, 2], r[4 * s + 3, 2] = zs, 1.0
        r[4 * s + 1, 3], r[4 * s + 2, 3] = -zs, 1.0
    return r / np.linalg.norm(r, axis=0)


def _rigid_body_modes(motions: np.ndarray, pieces, clamped: np.ndarray) -> np.ndarray:
    """Combinations of ``motions`` that every stiffness piece (and the clamps) annihilate.

    ``pieces``: ``(matrix, index)`` pairs, each acting on the coordinates ``index``; each is
    measured relative to its own size, so a weak bearing still counts as a support.
    """
    rows = [motions[clamped]]
    for matrix, index in pieces:
        scale = float(np.max(np.abs(matrix), initial=0.0))
        if scale == 0.0:
            continue
        sub = motions[index]
        rows.append(matrix @ sub / scale)
        rows.append(matrix.T @ sub / scale)
    stack = np.vstack(rows)
    _, sv, vt = np.linalg.svd(stack, full_matrices=True)
    sv = np.r_[sv, np.zeros(vt.shape[0] - sv.size)]
    null = vt[sv <= RIGID_BODY_TOLERANCE].T
    return motions @ null


def coefficients(
    rotor: Rotor,
    *,
    frame: str = "fixed",
    coriolis: bool = True,
    centrifugal_stiffening: bool = True,
    stiffening_source: str = "auto",
    condense: bool = True,
) -> MatrixPolynomial:
    """The speed polynomials of ``rotor``'s matrices.

    See the module docstring; the options are those of :func:`assemble`. With
    ``condense = False`` the coordinates without mass are kept (step 2 is skipped; ``M`` is
    then singular): the form a forced response solves directly, with loads on any
    station, which no eigensolver accepts.

    Raises
    ------
    ModelError
        For ``frame = "rotating"`` on shaft coordinates, a coordinate without mass that has
        a velocity term, speed-dependent stiffness or no stiffness (it cannot be condensed
        statically), or a rotor without coordinates.
    """
    as_choice(frame, name="frame", choices=FRAMES)
    condense = as_bool(condense, name="condense")
    coriolis = as_bool(coriolis, name="coriolis")
    centrifugal_stiffening = as_bool(centrifugal_stiffening, name="centrifugal_stiffening")
    single = rotor.is_single_station
    if frame == "rotating" and not (single and rotor.shaft.is_rigid):
        raise ModelError("frame = 'rotating' needs a rigid shaft: on a flexible shaft the "
                         "rotating-frame coefficients are periodic unless the support is "
                         "isotropic; use frame = 'fixed'")
    options = dict(frame=frame, coriolis=coriolis, centrifugal_stiffening=centrifugal_stiffening,
                   stiffening_source=stiffening_source)
    n_st = rotor.n_stations
    disks = rotor.flexible_disks
    blocks = [disk_block(disk, **options) for _, _, disk in disks]
    size = 4 * n_st + sum(b[0].shape[0] - 4 for b in blocks)
    mass, c0, c1, k0, k1, k2 = (np.zeros((size, size)) for _ in range(6))
    pieces = []  # stiffness terms, for the rigid-body modes
    tables = []  # (label, station coordinates, speeds, K table, C table)
    clamped = np.zeros(size, dtype=bool)
    hub = slice(0, 4)
    if single:
        shaft = rotor.shaft
        names = coordinate_names(rotor.disk.n_modes)
        if shaft.is_rigid:
            clamped[hub] = True
        else:
            k0[hub, hub] += shaft.stiffness
            c0[hub, hub] += shaft.damping
            pieces.append((shaft.stiffness, np.arange(4)))
            shaft_mass = np.diag([shaft.mass_kg] * 2 + [shaft.diametral_inertia_kg_m2] * 2)
            mass[hub, hub] += shaft_mass
            # gyroscopic moment of the lumped shaft inertia: Id phi_x'' + Omega Ip phi_y'
            c1[2, 3] += shaft.polar_inertia_kg_m2
            c1[3, 2] -= shaft.polar_inertia_kg_m2
            _shaft_damping(rotor.shaft_damping, shaft_mass, shaft.stiffness, hub, c0, k1)
    else:
        shaft = rotor.shaft
        st = slice(0, 4 * n_st)
        names = station_coordinate_names(n_st) + tuple(
            name for (i, _, disk) in disks for name in disk_coordinate_names(i, disk.n_modes))
        mass[st, st] += shaft.mass
        c0[st, st] += shaft.damping
        c1[st, st] += shaft.gyroscopic
        k0[st, st] += shaft.stiffness
        _shaft_damping(rotor.shaft_damping, shaft.mass, shaft.stiffness, st, c0, k1)
        pieces.append((shaft.stiffness, np.arange(4 * n_st)))
        for d in rotor.rigid_disks:
            s = slice(4 * d.station, 4 * d.station + 4)
            mass[s, s] += d.mass_matrix
            c1[s, s] += d.gyroscopic_matrix
        for b in rotor.bearings:
            uv = np.array([4 * b.station, 4 * b.station + 1])
            if b.clamped:
                clamped[4 * b.station:4 * b.station + 4] = True
                continue
            ix = np.ix_(uv, uv)
            if b.is_tabulated:
                k_tab, c_tab = zip(*(b.coefficients(w) for w in b.speeds_rad_s), strict=True)
                tables.append((b.label, uv, b.speeds_rad_s, np.array(k_tab), np.array(c_tab)))
                pieces.extend((k, uv) for k in k_tab)
            else:
                k, c = b.coefficients()
                k0[ix] += k
                c0[ix] += c
                pieces.append((k, uv))
    offset = 4 * n_st
    for (_, station, _), block in zip(disks, blocks, strict=True):
        width = block[0].shape[0] - 4
        idx = np.r_[4 * station:4 * station + 4, offset:offset + width]
        ix = np.ix_(idx, idx)
        for target, part in zip((mass, c0, c1, k0, k1, k2), block, strict=True):
            target[ix] += part
        pieces.extend((part, idx) for part in block[3:])
        offset += width

    kept = np.flatnonzero(~clamped)
    if kept.size == 0:
        raise ModelError("the rotor has no coordinates: every station is clamped and no "
                         "disk has modes")
    where = np.full(size, -1)
    where[kept] = np.arange(kept.size)
    parts = [a[np.ix_(kept, kept)] for a in (mass, c0, c1, k0, k1, k2)]
    kept_tables = []
    for label, uv, speeds, k_tab, c_tab in tables:
        if np.all(where[uv] >= 0):  # a bearing at a clamped station acts on nothing
            kept_tables.append((label, where[uv], speeds, k_tab, c_tab))
    if condense:
        parts, kept_tables, reduce, keep = _condense(parts, kept_tables,
                                                     tuple(names[i] for i in kept))
    else:
        reduce, keep = np.eye(kept.size), np.arange(kept.size)
    expansion = np.zeros((size, keep.size))
    expansion[kept] = reduce
    rigid = _rigid_body_modes(_rigid_motions(rotor.positions_m, size), pieces, clamped)
    rigid = np.linalg.qr(rigid[kept][keep])[0] if rigid.shape[1] else None
    m, c0, c1, k0, k1, k2 = parts
    identity = single and keep.size == size
    return MatrixPolynomial(
        mass=m, damping=(c0, c1), stiffness=(k0, k1, k2), frame=frame,
        coordinates=tuple(names[i] for i in kept[keep]),
        tables=tuple(BearingTable(label, index, speeds, k_tab, c_tab)
                     for label, index, speeds, k_tab, c_tab in kept_tables),
        rigid_body_modes=rigid, expansion=None if identity else readonly(expansion),
        all_coordinates=names)


def _shaft_damping(damping, shaft_mass, shaft_stiffness, where: slice, c0, k1) -> None:
    """Add the shaft's Rayleigh damping (:mod:`bladeshaft.shaft.damping`) in place.

    Stationary: ``C0 += C_s``. Rotating: ``C0 += C_s`` and ``K1 -= C_s J``, the frame change
    of a damping that commutes with ``J`` (refused otherwise: an anisotropic rotating term
    has periodic fixed-frame coefficients).
    """
    if damping is None:
        return
    c_s = damping.matrix(shaft_mass, shaft_stiffness)
    c0[where, where] += c_s
    if damping.frame == "stationary":
        return
    j = pair_rotation(c_s.shape[0] // 2)
    scale = float(np.max(np.abs(c_s), initial=0.0))
    if np.max(np.abs(c_s @ j - j @ c_s), initial=0.0) > 1e-9 * scale:
        raise ModelError("rotating shaft damping needs an isotropic shaft (its mass and "
                         "stiffness must commute with the pair rotation J); give "
                         "frame = 'stationary' or an isotropic shaft")
    k1[where, where] -= c_s @ j


def _condense(parts, tables, names):
    """Static condensation of the coordinates without mass (module docstring, step 2).

    Returns the reduced ``(M, C0, C1, K0, K1, K2)``, the tables re-indexed, the
    (n_kept, n_reduced) map from the reduced coordinates to the kept ones, and the indexes
    (into the kept ones) of the coordinates left.
    """
    m, c0, c1, k0, k1, k2 = parts
    n = m.shape[0]
    massless = np.flatnonzero(np.all(m == 0.0, axis=1))
    if massless.size == 0:
        return parts, tables, np.eye(n), np.arange(n)
    label = lambda i: names[int(i)]  # noqa: E731
    partial = massless[np.isin(massless ^ 1, massless, invert=True)]
    if partial.size:  # coordinates come in pairs (u, v), (phi_x, phi_y), (qc, qs)
        i = int(partial[0])
        raise ModelError(f"coordinate {label(i)} has no mass but its pair partner "
                         f"{label(i ^ 1)} has: the mass must be the same on both members of "
                         "a pair (isotropic)")
    for term, what in ((c0, "damping"), (c1, "a speed-dependent velocity term (gyroscopic, "
                                           "Coriolis)"),
                       (k1, "a stiffness term linear in speed"),
                       (k2, "a stiffness term quadratic in speed")):
        bad = massless[np.any(term[massless] != 0, axis=1) | np.any(term[:, massless] != 0,
                                                                    axis=0)]
        if bad.size:
            raise ModelError(f"coordinate {label(bad[0])} has no mass but {what}: only a "
                             "coordinate without mass, velocity terms and speed-dependent "
                             "stiffness can be condensed; give it mass (or inertia) or "
                             "remove the term")
    for table_label, index, *_ in tables:
        if np.isin(index, massless).any():
            raise ModelError(f"{table_label} is tabulated against speed at a station whose "
                             "coordinates have no mass: they cannot be condensed statically; "
                             "give the station mass")
    keep = np.setdiff1d(np.arange(n), massless)
    if keep.size == 0:
        raise ModelError("no coordinate of the rotor has mass")
    kcc = k0[np.ix_(massless, massless)]
    if np.linalg.cond(kcc) > _CONDITION_LIMIT:
        raise ModelError(f"the coordinates without mass ({', '.join(label(i) for i in massless)}"
                         ") have no (or singular) stiffness of their own, e.g. a massless "
                         "free end: they cannot be condensed")
    recover = -np.linalg.solve(kcc, k0[np.ix_(massless, keep)])
    reduce = np.zeros((n, keep.size))
    reduce[keep, np.arange(keep.size)] = 1.0
    reduce[massless] = recover
    ix = np.ix_(keep, keep)
    k0_red = k0[ix] + k0[np.ix_(keep, massless)] @ recover
    where = np.full(n, -1)
    where[keep] = np.arange(keep.size)
    new_tables = [(lab, where[index], *rest) for lab, index, *rest in tables]
    reduced = [m[ix], c0[ix], c1[ix], k0_red, k1[ix], k2[ix]]
    return reduced, new_tables, reduce, keep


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
        shaft. ``"rotating"``: coordinates rotating with the disk; rigid single-station
        shaft only (the paper's fixed-hub rotating frequencies).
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

"""Parametric geometry and structured hexahedral mesh of one sector of a bladed disk.

Coordinates (SI, metres) are in the *disk frame*: ``z`` along the shaft axis, measured
from the hub attachment point (shaft tip), ``x`` and ``y`` in the plane of rotation. One
sector spans ``0 <= theta <= beta``, ``beta = 2 pi / N``.

The disk is an annulus ``hub_radius_m <= r <= rim_radius_m``, ``|z - axial_offset_m| <=
thickness_m / 2``, meshed as a structured grid in ``(r, theta, z)`` mapped to Cartesian
coordinates (vertices on the true circles; :class:`skfem.MeshHex` is a *linear*-geometry
mesh, so element edges, and the mid-edge points of quadratic elements, lie on chords).

The optional blade (one per sector, centred at ``theta = beta / 2``) is a flat plate in the
developed cylindrical section ``r = const``: at radius ``r`` a section point with chordwise
coordinate ``a`` (``-c/2`` leading edge, ``+c/2`` trailing edge) and thickness coordinate
``b`` lies at

    s = a sin(gamma) + b cos(gamma)          (arc length along e_theta)
    z = axial_offset_m + a cos(gamma) - b sin(gamma)
    theta = beta / 2 + s / r

with the chord ``c(r)`` and thickness ``t(r)`` linear from their root values to
``tip_chord_m`` / ``tip_thickness_m`` (constant if those are ``None``), ``|b| <= t(r) / 2``,
and the stagger angle ``gamma(r) = stagger_rad + twist_rad (r - r_rim) / span_m``
measured from the axial direction ``+z`` towards ``+theta`` (``gamma = 0``: chord along the
shaft axis, ``gamma = pi / 2``: chord tangential). The blade root section coincides with
a block of disk rim nodes: the rim cross-section ``(theta, z)`` of the disk is meshed as
3 x 3 structured blocks whose central block is the blade root, so the blade and the disk
share their nodes (conforming mesh, no tie constraints).

The two cyclic faces ``theta = 0`` and ``theta = beta`` have matching nodes (the same
``(r, z)``, rotated by ``beta``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.spatial import cKDTree
from skfem import MeshHex, MeshHex2

from bladeshaft._validate import as_bool, as_float, as_int
from bladeshaft.errors import ModelError, SolverError

__all__ = [
    "Material",
    "TITANIUM_TI6AL4V",
    "DiskGeometry",
    "BladeGeometry",
    "MeshResolution",
    "BladedDiskParams",
    "SectorMesh",
    "sector_mesh",
    "structured_hexes",
    "refine_grid",
]


@dataclass(frozen=True)
class Material:
    """Isotropic linear elastic material (SI units).

    Parameters
    ----------
    youngs_modulus_pa
        Young's modulus ``E`` in Pa.
    poisson_ratio
        Poisson's ratio, ``-1 < nu < 0.5``.
    density_kg_m3
        Mass density in kg/m^3.

    Notes
    -----
    The defaults are annealed Ti-6Al-4V (E = 113.8 GPa, nu = 0.342, rho = 4430 kg/m^3,
    ASM Aerospace Specification Metals data sheet).
    """

    youngs_modulus_pa: float = 113.8e9
    poisson_ratio: float = 0.342
    density_kg_m3: float = 4430.0

    def __post_init__(self) -> None:
        object.__setattr__(
            self,
            "youngs_modulus_pa",
            as_float(self.youngs_modulus_pa, name="disk.material.youngs_modulus_pa", positive=True),
        )
        object.__setattr__(
            self,
            "density_kg_m3",
            as_float(self.density_kg_m3, name="disk.material.density_kg_m3", positive=True),
        )
        nu = as_float(self.poisson_ratio, name="disk.material.poisson_ratio")
        if not -1.0 < nu < 0.5:
            raise ModelError(f"poisson_ratio must satisfy -1 < nu < 0.5; got {nu!r}")
        object.__setattr__(self, "poisson_ratio", nu)

    @property
    def shear_modulus_pa(self) -> float:
        """Shear modulus ``G = E / (2 (1 + nu))`` in Pa."""
        return self.youngs_modulus_pa / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def lame_parameters_pa(self) -> tuple[float, float]:
        """Lame parameters ``(lambda, mu)`` in Pa."""
        e, nu = self.youngs_modulus_pa, self.poisson_ratio
        return e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), e / (2.0 * (1.0 + nu))


TITANIUM_TI6AL4V = Material()


@dataclass(frozen=True)
class DiskGeometry:
    """Annular disk of constant thickness.

    Parameters
    ----------
    hub_radius_m
        Inner radius (m); the whole inner cylindrical face is clamped to the hub.
    rim_radius_m
        Outer radius (m), ``> hub_radius_m``.
    thickness_m
        Axial thickness (m).
    axial_offset_m
        Axial position ``z`` of the disk mid-plane from the hub attachment point (m).
    """

    hub_radius_m: float
    rim_radius_m: float
    thickness_m: float
    axial_offset_m: float = 0.0

    def __post_init__(self) -> None:
        hub = as_float(self.hub_radius_m, name="disk.geometry.hub_radius_m", positive=True)
        rim = as_float(self.rim_radius_m, name="disk.geometry.rim_radius_m", positive=True)
        if rim <= hub:
            raise ModelError(
                f"disk.geometry.rim_radius_m must exceed disk.geometry.hub_radius_m ({hub!r}); "
                f"got {rim!r}"
            )
        object.__setattr__(self, "hub_radius_m", hub)
        object.__setattr__(self, "rim_radius_m", rim)
        object.__setattr__(
            self,
            "thickness_m",
            as_float(self.thickness_m, name="disk.geometry.thickness_m", positive=True),
        )
        object.__setattr__(
            self,
            "axial_offset_m",
            as_float(self.axial_offset_m, name="disk.geometry.axial_offset_m"),
        )


@dataclass(frozen=True)
class BladeGeometry:
    """Flat-plate blade, one per sector (see the module docstring for the section law).

    Parameters
    ----------
    span_m
        Radial length from the disk rim to the tip (m).
    chord_m
        Root chord (m).
    thickness_m
        Root plate thickness (m).
    stagger_rad
        Root stagger angle from the axial direction towards ``+theta`` (rad),
        ``|stagger_rad| < pi / 2``.
    twist_rad
        Tip stagger minus root stagger (rad), linear over the span.
    tip_chord_m
        Tip chord (m); ``None`` (default) for a constant chord. Linear taper.
    tip_thickness_m
        Tip plate thickness (m); ``None`` (default) for a constant thickness. Linear
        taper from ``thickness_m`` at the root.
    """

    span_m: float
    chord_m: float
    thickness_m: float
    stagger_rad: float = 0.0
    twist_rad: float = 0.0
    tip_chord_m: float | None = None
    tip_thickness_m: float | None = None

    def __post_init__(self) -> None:
        object.__setattr__(
            self, "span_m", as_float(self.span_m, name="disk.blade.span_m", positive=True)
        )
        object.__setattr__(
            self, "chord_m", as_float(self.chord_m, name="disk.blade.chord_m", positive=True)
        )
        object.__setattr__(
            self,
            "thickness_m",
            as_float(self.thickness_m, name="disk.blade.thickness_m", positive=True),
        )
        stagger = as_float(self.stagger_rad, name="disk.blade.stagger_rad")
        twist = as_float(self.twist_rad, name="disk.blade.twist_rad")
        for name, angle in (
            ("disk.blade.stagger_rad", stagger),
            ("stagger at the tip", stagger + twist),
        ):
            if abs(angle) >= 0.5 * math.pi:
                raise ModelError(f"{name} must satisfy |angle| < pi/2 rad; got {angle!r}")
        object.__setattr__(self, "stagger_rad", stagger)
        object.__setattr__(self, "twist_rad", twist)
        if self.tip_chord_m is not None:
            object.__setattr__(
                self,
                "tip_chord_m",
                as_float(self.tip_chord_m, name="disk.blade.tip_chord_m", positive=True),
            )
        if self.tip_thickness_m is not None:
            object.__setattr__(
                self,
                "tip_thickness_m",
                as_float(self.tip_thickness_m, name="disk.blade.tip_thickness_m", positive=True),
            )

    def chord_at(self, fraction: float | np.ndarray) -> float | np.ndarray:
        """Chord (m) at the span fraction ``0`` (root) ... ``1`` (tip)."""
        tip = self.chord_m if self.tip_chord_m is None else self.tip_chord_m
        return self.chord_m + (tip - self.chord_m) * np.asarray(fraction)

    def thickness_at(self, fraction: float | np.ndarray) -> float | np.ndarray:
        """Plate thickness (m) at the span fraction ``0`` (root) ... ``1`` (tip)."""
        tip = self.thickness_m if self.tip_thickness_m is None else self.tip_thickness_m
        return self.thickness_m + (tip - self.thickness_m) * np.asarray(fraction)

    def stagger_at(self, fraction: float | np.ndarray) -> float | np.ndarray:
        """Stagger angle (rad) at the span fraction ``0`` (root) ... ``1`` (tip)."""
        return self.stagger_rad + self.twist_rad * np.asarray(fraction)


@dataclass(frozen=True)
class MeshResolution:
    """Element counts of the structured sector mesh (quadratic elements).

    Parameters
    ----------
    n_radial
        Elements along the disk radius.
    n_tangential
        Elements across the sector angle of a *bladeless* disk. With a blade the
        tangential count is ``2 * n_tangential_fill + n_blade_thickness``.
    n_axial
        Elements through the disk thickness of a *bladeless* disk. With a blade the axial
        count is ``2 * n_axial_fill + n_chord``.
    n_span, n_chord, n_blade_thickness
        Blade elements along the span, the chord and through the thickness (1 or 2
        quadratic elements through the thickness suffice for thin blades).
    n_tangential_fill, n_axial_fill
        Disk elements on each side of the blade root block, tangentially and axially.
    curved
        ``True`` (default): quadratic geometry (:class:`skfem.MeshHex2`, all 27 nodes of
        every element on the exact arcs and blade surfaces); ``False``: linear geometry
        (:class:`skfem.MeshHex`, straight edges, mid-edge points on chords).
    """

    n_radial: int = 4
    n_tangential: int = 2
    n_axial: int = 1
    n_span: int = 4
    n_chord: int = 2
    n_blade_thickness: int = 1
    n_tangential_fill: int = 1
    n_axial_fill: int = 1
    curved: bool = True

    def __post_init__(self) -> None:
        as_bool(self.curved, name="disk.mesh.curved")
        for name in (
            "n_radial",
            "n_tangential",
            "n_axial",
            "n_span",
            "n_chord",
            "n_blade_thickness",
            "n_tangential_fill",
            "n_axial_fill",
        ):
            object.__setattr__(
                self, name, as_int(getattr(self, name), name=f"disk.mesh.{name}", minimum=1)
            )


@dataclass(frozen=True)
class BladedDiskParams:
    """Parameters of the cyclic-symmetric bladed disk built by :func:`sector_mesh`.

    Parameters
    ----------
    n_blades
        Number of sectors ``N >= 3`` (one blade per sector if ``blade`` is given).
    disk
        Disk geometry.
    blade
        Blade geometry, or ``None`` for a plain annular disk.
    material
        Material of disk and blades (default Ti-6Al-4V).
    resolution
        Mesh element counts.
    """

    n_blades: int
    disk: DiskGeometry
    blade: BladeGeometry | None = None
    material: Material = field(default_factory=Material)
    resolution: MeshResolution = field(default_factory=MeshResolution)

    def __post_init__(self) -> None:
        object.__setattr__(self, "n_blades", as_int(self.n_blades, name="disk.n_blades", minimum=3))
        for name, cls in (
            ("disk", DiskGeometry),
            ("material", Material),
            ("resolution", MeshResolution),
        ):
            if not isinstance(getattr(self, name), cls):
                raise ModelError(f"{name} must be a {cls.__name__}; got {getattr(self, name)!r}")
        if self.blade is not None:
            if not isinstance(self.blade, BladeGeometry):
                raise ModelError(f"blade must be a BladeGeometry or None; got {self.blade!r}")
            _blade_root_corners(self)  # raises ModelError if the root does not fit

    @property
    def sector_angle_rad(self) -> float:
        """Sector angle ``beta = 2 pi / N`` (rad)."""
        return 2.0 * math.pi / self.n_blades


@dataclass(frozen=True, eq=False)
class SectorMesh:
    """Hexahedral mesh of one sector plus the structured index arrays of its vertices.

    Attributes
    ----------
    mesh
        Linear-geometry :class:`skfem.MeshHex` of the sector.
    params
        The parameters it was built from.
    disk_vertices
        ``(n_r + 1, n_t + 1, n_z + 1)`` vertex indices of the disk block (radial,
        tangential from ``theta = 0``, axial from the front face ``z`` minimum).
    blade_vertices
        ``(n_thickness + 1, n_chord + 1, n_span + 1)`` vertex indices of the blade block
        (thickness ``b`` from ``-t/2``, chord from the leading edge ``a = -c/2``, span from
        the root), or ``None`` for a bladeless disk. Its ``[:, :, 0]`` slice is shared
        with the rim face of ``disk_vertices``.
    """

    mesh: MeshHex
    params: BladedDiskParams
    disk_vertices: np.ndarray
    blade_vertices: np.ndarray | None

    def __post_init__(self) -> None:
        for name in ("disk_vertices", "blade_vertices"):
            arr = getattr(self, name)
            if arr is not None:
                arr = np.array(arr, dtype=np.int64)
                arr.setflags(write=False)
                object.__setattr__(self, name, arr)


def structured_hexes(index: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Hexahedra (skfem ``MeshHex`` vertex order) of a structured block of vertices.

    Parameters
    ----------
    index
        ``(na + 1, nb + 1, nc + 1)`` integer array of vertex indices.
    points
        ``(3, n_vertices)`` vertex coordinates, used to orient every element with a
        positive Jacobian.

    Returns
    -------
    numpy.ndarray
        ``(8, na * nb * nc)`` connectivity, element order ``a`` fastest, then ``b``,
        then ``c``.
    """
    index = np.asarray(index)
    # local corner offsets in the order used by skfem.MeshHex.init_tensor
    offsets = [
        (0, 0, 0),
        (0, 1, 0),
        (1, 0, 0),
        (0, 0, 1),
        (1, 1, 0),
        (0, 1, 1),
        (1, 0, 1),
        (1, 1, 1),
    ]
    na, nb, nc = (s - 1 for s in index.shape)
    t = np.empty((8, na * nb * nc), dtype=np.int64)
    for row, (da, db, dc) in enumerate(offsets):
        t[row] = index[da : da + na, db : db + nb, dc : dc + nc].transpose(2, 1, 0).ravel()
    # orientation: the reference ordering above is right-handed in (a, b, c)
    p0, pa, pb, pc = (points[:, t[i]] for i in (0, 2, 1, 3))
    det = np.einsum("ij,ij->j", np.cross(pa - p0, pb - p0, axis=0), pc - p0)
    flip = det < 0.0
    t[:, flip] = t[[0, 2, 1, 3, 4, 6, 5, 7]][:, flip]
    return t


def refine_grid(vertices: np.ndarray) -> np.ndarray:
    """Coordinates of the quadratic-element points of a structured vertex block.

    Parameters
    ----------
    vertices
        ``(..., na + 1, nb + 1, nc + 1)`` coordinates (leading axis the Cartesian
        component).

    Returns
    -------
    numpy.ndarray
        ``(..., 2 na + 1, 2 nb + 1, 2 nc + 1)``: vertices at even indices, mid-edge,
        mid-face and centre points (averages of the element vertices, as in a
        linear-geometry mesh) at odd indices.
    """
    out = np.asarray(vertices, dtype=float)
    for axis in (-3, -2, -1):
        n = out.shape[axis]
        shape = list(out.shape)
        shape[axis] = 2 * n - 1
        fine = np.empty(shape)
        even = [slice(None)] * out.ndim
        odd = [slice(None)] * out.ndim
        even[axis] = slice(0, None, 2)
        odd[axis] = slice(1, None, 2)
        lo = [slice(None)] * out.ndim
        hi = [slice(None)] * out.ndim
        lo[axis] = slice(0, n - 1)
        hi[axis] = slice(1, n)
        fine[tuple(even)] = out
        fine[tuple(odd)] = 0.5 * (out[tuple(lo)] + out[tuple(hi)])
        out = fine
    return out


def _blade_root_corners(params: BladedDiskParams) -> np.ndarray:
    """Root section corners ``[a_index, b_index] -> (s, z)`` with ``s`` the rim arc length.

    Raises :class:`ModelError` if the root footprint does not fit inside the rim face
    with a margin, which the 3 x 3 block mesh needs.
    """
    disk, blade = params.disk, params.blade
    assert blade is not None
    arc = disk.rim_radius_m * params.sector_angle_rad
    s_c, z0 = 0.5 * arc, disk.axial_offset_m
    g, c, t = blade.stagger_rad, blade.chord_m, blade.thickness_m
    corners = np.empty((2, 2, 2))
    for ia, a in enumerate((-0.5 * c, 0.5 * c)):
        for ib, b in enumerate((-0.5 * t, 0.5 * t)):
            corners[ia, ib] = (
                s_c + a * math.sin(g) + b * math.cos(g),
                z0 + a * math.cos(g) - b * math.sin(g),
            )
    s_extent = np.ptp(corners[..., 0]) / arc
    z_extent = np.ptp(corners[..., 1]) / disk.thickness_m
    if s_extent > 0.9:
        raise ModelError(
            "blade root footprint must fit inside the sector at the rim: its tangential "
            f"extent is {s_extent:.3g} of the rim arc 2 pi r_rim / N (at most 0.9 allowed); "
            "reduce blade.chord_m, blade.thickness_m or blade.stagger_rad, or the blade count"
        )
    if z_extent > 0.9:
        raise ModelError(
            "blade root footprint must fit inside the disk rim face: its axial extent is "
            f"{z_extent:.3g} of disk.thickness_m (at most 0.9 allowed); increase "
            "disk.geometry.thickness_m or reduce disk.blade.chord_m"
        )
    return corners


def _rim_section_grid(params: BladedDiskParams) -> tuple[np.ndarray, np.ndarray, tuple[int, int]]:
    """2D grid of the rim cross-section: ``(s, z)`` nodes ``(nt + 1, nz + 1)``.

    Returns the arc length ``s`` at the rim, ``z`` and, with a blade, the index offset of
    the blade root block (its thickness axis along the grid's first axis).
    """
    disk, res = params.disk, params.resolution
    arc = disk.rim_radius_m * params.sector_angle_rad
    z_lo = disk.axial_offset_m - 0.5 * disk.thickness_m
    z_hi = disk.axial_offset_m + 0.5 * disk.thickness_m
    if params.blade is None:
        s = np.linspace(0.0, arc, res.n_tangential + 1)
        z = np.linspace(z_lo, z_hi, res.n_axial + 1)
        ss, zz = np.meshgrid(s, z, indexing="ij")
        return ss, zz, (0, 0)

    corners = _blade_root_corners(params)  # [a, b] -> (s, z); a chord, b thickness
    # block vertex grid V[bi, bj] (bi along s / blade thickness, bj along z / chord)
    V = np.empty((4, 4, 2))
    for bi, ib in ((1, 0), (2, 1)):
        for bj, ia in ((1, 0), (2, 1)):
            V[bi, bj] = corners[ia, ib]
    for bj in (1, 2):  # cyclic faces: the same z on both sides
        z_mean = 0.5 * (V[1, bj, 1] + V[2, bj, 1])
        V[0, bj] = (0.0, z_mean)
        V[3, bj] = (arc, z_mean)
    for bi in (1, 2):  # front and rear faces: below / above the root corners
        V[bi, 0] = (V[bi, 1, 0], z_lo)
        V[bi, 3] = (V[bi, 2, 0], z_hi)
    V[0, 0], V[3, 0], V[0, 3], V[3, 3] = (0.0, z_lo), (arc, z_lo), (0.0, z_hi), (arc, z_hi)

    nI = (res.n_tangential_fill, res.n_blade_thickness, res.n_tangential_fill)
    nJ = (res.n_axial_fill, res.n_chord, res.n_axial_fill)
    grid = np.empty((sum(nI) + 1, sum(nJ) + 1, 2))
    i0 = np.concatenate(([0], np.cumsum(nI)))
    j0 = np.concatenate(([0], np.cumsum(nJ)))
    for bi in range(3):
        for bj in range(3):
            xi = np.linspace(0.0, 1.0, nI[bi] + 1)[:, None, None]
            eta = np.linspace(0.0, 1.0, nJ[bj] + 1)[None, :, None]
            block = (
                (1 - xi) * (1 - eta) * V[bi, bj]
                + xi * (1 - eta) * V[bi + 1, bj]
                + (1 - xi) * eta * V[bi, bj + 1]
                + xi * eta * V[bi + 1, bj + 1]
            )
            grid[i0[bi] : i0[bi + 1] + 1, j0[bj] : j0[bj + 1] + 1] = block
    return grid[..., 0], grid[..., 1], (int(i0[1]), int(j0[1]))


def _disk_map(r: np.ndarray, theta: np.ndarray, z: np.ndarray) -> np.ndarray:
    """Cylindrical ``(r, theta, z)`` -> Cartesian ``(3, ...)``."""
    r, theta, z = np.broadcast_arrays(r, theta, z)
    return np.stack((r * np.cos(theta), r * np.sin(theta), z), axis=0)


def _blade_map(params: BladedDiskParams, b_frac, a_frac, span_frac) -> np.ndarray:
    """Section law of the module docstring; fractions in ``[-1/2, 1/2]``, ``[0, 1]``."""
    disk, blade = params.disk, params.blade
    b_frac, a_frac, span_frac = np.broadcast_arrays(b_frac, a_frac, span_frac)
    r = disk.rim_radius_m + blade.span_m * span_frac
    a = a_frac * blade.chord_at(span_frac)
    b = b_frac * blade.thickness_at(span_frac)
    g = blade.stagger_at(span_frac)
    s = a * np.sin(g) + b * np.cos(g)
    z = disk.axial_offset_m + a * np.cos(g) - b * np.sin(g)
    return _disk_map(r, 0.5 * params.sector_angle_rad + s / r, z)


def _refine_1d(x: np.ndarray) -> np.ndarray:
    fine = np.empty(2 * len(x) - 1)
    fine[::2] = x
    fine[1::2] = 0.5 * (x[:-1] + x[1:])
    return fine


def _refine_2d(x: np.ndarray) -> np.ndarray:
    return refine_grid(x[None, :, :, None])[0, :, :, 0]


def sector_mesh(params: BladedDiskParams) -> SectorMesh:
    """Build the structured hexahedral mesh of one sector.

    Parameters
    ----------
    params
        Bladed disk parameters. With ``params.resolution.curved`` (default) the mesh is a
        :class:`skfem.MeshHex2` (a ``MeshHex`` subclass whose 27 geometry nodes per
        element lie on the exact parametric surfaces: circular arcs, twisted blade);
        otherwise a linear-geometry :class:`skfem.MeshHex` (straight chords).

    Returns
    -------
    SectorMesh
        The mesh and the structured vertex index arrays.
    """
    disk, res = params.disk, params.resolution
    beta = params.sector_angle_rad
    s, z, (bi0, bj0) = _rim_section_grid(params)
    r = np.linspace(disk.hub_radius_m, disk.rim_radius_m, res.n_radial + 1)

    def theta_of(s_grid: np.ndarray) -> np.ndarray:
        theta = s_grid / disk.rim_radius_m
        theta[0], theta[-1] = 0.0, beta  # exact cyclic faces
        return theta

    disk_xyz = _disk_map(r[:, None, None], theta_of(s.copy())[None], z[None])
    nt1, nz1 = s.shape
    n_disk = disk_xyz[0].size
    disk_index = np.arange(n_disk).reshape(res.n_radial + 1, nt1, nz1)
    points = [disk_xyz.reshape(3, -1)]
    blade_index = None
    if params.blade is not None:
        nb, nc, ns = res.n_blade_thickness + 1, res.n_chord + 1, res.n_span + 1
        bf = np.linspace(-0.5, 0.5, nb)[:, None, None]
        af = np.linspace(-0.5, 0.5, nc)[None, :, None]
        sf = np.linspace(0.0, 1.0, ns)[None, None, :]
        blade_xyz = _blade_map(params, bf, af, sf)
        blade_index = np.empty((nb, nc, ns), dtype=np.int64)
        # root section: the rim nodes of the central block of the disk section grid
        blade_index[:, :, 0] = disk_index[-1, bi0 : bi0 + nb, bj0 : bj0 + nc]
        blade_index[:, :, 1:] = n_disk + np.arange(nb * nc * (ns - 1)).reshape(nb, nc, ns - 1)
        points.append(blade_xyz[:, :, :, 1:].reshape(3, -1))
    p = np.concatenate(points, axis=1)
    t = [structured_hexes(disk_index, p)]
    if blade_index is not None:
        t.append(structured_hexes(blade_index, p))
    mesh = MeshHex(p, np.concatenate(t, axis=1))
    if res.curved:
        mesh2 = MeshHex2.from_mesh(mesh)
        doflocs = np.array(mesh2.doflocs, dtype=float)
        tree = cKDTree(doflocs.T)
        tol = 1e-9 * (disk.rim_radius_m + (params.blade.span_m if params.blade else 0.0))
        blocks = []
        if params.blade is not None:
            fine_b = np.linspace(-0.5, 0.5, 2 * nb - 1)[:, None, None]
            fine_a = np.linspace(-0.5, 0.5, 2 * nc - 1)[None, :, None]
            fine_s = np.linspace(0.0, 1.0, 2 * ns - 1)[None, None, :]
            blocks.append(
                (refine_grid(p[:, blade_index]), _blade_map(params, fine_b, fine_a, fine_s))
            )
        # the disk last: shared rim points take the disk parametrization
        blocks.append(
            (
                refine_grid(p[:, disk_index]),
                _disk_map(
                    _refine_1d(r)[:, None, None],
                    theta_of(_refine_2d(s))[None],
                    _refine_2d(z)[None],
                ),
            )
        )
        for linear, curved in blocks:
            dist, idx = tree.query(linear.reshape(3, -1).T)
            if dist.max() > tol:
                raise SolverError("FE mesh: quadratic geometry nodes not matched")
            doflocs[:, idx] = curved.reshape(3, -1)
        mesh = MeshHex2(doflocs=doflocs, t=mesh2.t)
    return SectorMesh(
        mesh=mesh, params=params, disk_vertices=disk_index, blade_vertices=blade_index
    )

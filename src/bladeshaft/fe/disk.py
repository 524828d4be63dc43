"""Top level: the built-in FE bladed disk as the core's modal input (``disk.npz`` schema).

:func:`build_disk` returns a dict with exactly these keys (SI units, disk frame, full
annulus; point order of :mod:`bladeshaft.fe.cyclic`):

``n_blades``
    int ``N >= 3``.
``nodes``
    ``(P, 3)`` DOF-point positions (m) of the 27-node elements of all ``N`` sectors, every
    physical point once.
``mass``
    ``(P,)`` lumped point masses (kg): row sums of the scalar consistent mass (positive
    for the 27-node brick; a non-positive sum raises, see
    :func:`bladeshaft.fe.elasticity.lumped_masses`).
``frequency_hz``
    ``(b,)`` hub-clamped, nonrotating ND = 1 natural frequencies (Hz), ascending.
``modes``
    ``(b, 2, P, 3)`` cos and sin member of each ND = 1 pair (m per unit modal
    coordinate), unit modal mass ``phi^T kron(M_s, I_3) phi = 1`` for both members,
    oriented per docs/theory.md; zero at the hub points.
``geometric_stiffness``
    ``(2 b, 2 b)`` ``Phi^T K_sigma(Omega = 1 rad/s) Phi`` in the order ``c1, s1, c2, s2, ...``.
``mass_matrix_data``, ``mass_matrix_indices``, ``mass_matrix_indptr``
    CSR arrays of the ``P x P`` scalar consistent mass (kg).
``radial_strips``, ``tangential_strips``
    ``(S, L)`` int point indices padded with ``-1`` (blades only; all rows have the same
    length here): per blade, the lines of points root -> tip at each chordwise station,
    and leading edge -> trailing edge at each radial station (root section included), on
    every through-thickness point layer by default (``strip_layers="all"``: every blade
    point and its mass is on a strip) or on the mid-surface only
    (``strip_layers="mid_surface"``, which leaves 1/3 of the blade mass off the strips for
    one element through the thickness).
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

from bladeshaft._validate import as_int
from bladeshaft.errors import ModelError, SolverError

from .cyclic import (
    CyclicSector,
    FullAnnulus,
    expand_nd0_modes,
    expand_nd1_pairs,
    full_annulus,
    parametric_sector,
    solve_harmonic,
)
from .geometry import BladedDiskParams, SectorMesh, _blade_map, refine_grid, sector_mesh
from .prestress import modal_geometric_stiffness, sector_prestress

__all__ = ["build_disk", "build_nd0", "nodal_diameter_frequencies", "blade_point_grid",
           "blade_strips", "coarse_blade_strips", "strip_breakdowns"]


def blade_point_grid(smesh: SectorMesh, sector: CyclicSector) -> np.ndarray:
    """Sector point indices of the blade's quadratic-element points.

    Returns
    -------
    numpy.ndarray
        ``(2 n_thickness + 1, 2 n_chord + 1, 2 n_span + 1)`` point indices (thickness
        from ``-t/2``, chord from the leading edge, span from the root).
    """
    if smesh.blade_vertices is None:
        raise ModelError("the disk has no blades: no blade point grid")
    params = smesh.params
    if params.resolution.curved:
        nb, nc, ns = smesh.blade_vertices.shape
        xyz = _blade_map(
            params,
            np.linspace(-0.5, 0.5, 2 * nb - 1)[:, None, None],
            np.linspace(-0.5, 0.5, 2 * nc - 1)[None, :, None],
            np.linspace(0.0, 1.0, 2 * ns - 1)[None, None, :],
        )
    else:
        xyz = refine_grid(smesh.mesh.p[:, smesh.blade_vertices])
    dist, idx = cKDTree(sector.points).query(xyz.reshape(3, -1).T)
    scale = params.disk.rim_radius_m + params.blade.span_m
    if dist.max() > 1e-7 * scale:
        raise SolverError("FE disk: blade points not found among the DOF points (mesh "
                          "construction failed)")
    return idx.reshape(xyz.shape[1:])


def blade_strips(
    smesh: SectorMesh, sector: CyclicSector, annulus: FullAnnulus, layers: str = "all"
) -> tuple[np.ndarray, np.ndarray]:
    """Radial and tangential strips of all blades (full-annulus point indices).

    Parameters
    ----------
    smesh, sector, annulus
        The sector mesh, assembled sector and full-annulus point set.
    layers
        ``"all"`` (default): one family of strips per through-thickness point layer
        (``2 n_thickness + 1`` layers), so that every blade point, hence all of the blade's
        lumped mass, lies on a radial and on a tangential strip. ``"mid_surface"``: the
        mid-surface layer only (for one element through the thickness it carries 2/3 of
        the blade mass, and the strip stiffening is low by the same factor).

    Returns
    -------
    radial, tangential : numpy.ndarray
        ``(N * n_layers * (2 n_chord + 1), 2 n_span + 1)`` root -> tip, and
        ``(N * n_layers * (2 n_span + 1), 2 n_chord + 1)`` leading -> trailing edge;
        ordered by blade, then layer (from ``b = -t/2``), then station.
    """
    grid = blade_point_grid(smesh, sector)  # (thickness, chord, span)
    if layers == "all":
        sheets = grid
    elif layers == "mid_surface":
        sheets = grid[grid.shape[0] // 2][None]  # thickness coordinate b = 0
    else:
        raise ModelError(f"strip layers must be 'all' or 'mid_surface'; got {layers!r}")
    g = annulus.sector_to_global
    radial = np.concatenate([g[j][sheet] for j in range(annulus.n_sectors) for sheet in sheets])
    tangential = np.concatenate(
        [g[j][sheet.T] for j in range(annulus.n_sectors) for sheet in sheets]
    )
    return radial.astype(np.int64), tangential.astype(np.int64)


def coarse_blade_strips(
    smesh: SectorMesh, sector: CyclicSector, annulus: FullAnnulus, n_radial: int,
    n_tangential: int
) -> dict:
    """A coarse strip breakdown of every blade: ``n_radial`` and ``n_tangential`` strips.

    As in the seed paper's Fig. 2, the blade is represented by ``n_radial`` radial strips
    (root -> tip) at evenly spread chordwise stations and ``n_tangential`` tangential
    strips (leading -> trailing edge) at evenly spread radial stations, on the blade's
    mid-surface. Each strip stands for a band of stations: a radial strip point carries
    the lumped mass of every point of its chordwise band (all thickness layers) at that
    radial station, a tangential strip point that of its radial band at that chordwise
    station, so each family carries the whole blade mass.

    Returns
    -------
    dict
        ``radial_strips``, ``tangential_strips`` (int) and ``radial_strip_mass``,
        ``tangential_strip_mass`` (kg), in the ``disk.npz`` schema.
    """
    grid = blade_point_grid(smesh, sector)  # (thickness, chord, span) sector points
    n_thick, n_ch, n_sp = grid.shape
    n_radial = as_int(n_radial, name="strips: n_radial", minimum=1, maximum=n_ch)
    n_tangential = as_int(n_tangential, name="strips: n_tangential", minimum=1, maximum=n_sp)
    g = annulus.sector_to_global
    mid = n_thick // 2
    chord_bands = np.array_split(np.arange(n_ch), n_radial)
    span_bands = np.array_split(np.arange(n_sp), n_tangential)
    radial, radial_mass, tangential, tangential_mass = [], [], [], []
    for j in range(annulus.n_sectors):
        points = g[j][grid]  # full-annulus indexes, (thickness, chord, span)
        mass = annulus.mass[points]
        for band in chord_bands:
            radial.append(points[mid, band[len(band) // 2], :])
            radial_mass.append(mass[:, band, :].sum(axis=(0, 1)))
        for band in span_bands:
            tangential.append(points[mid, :, band[len(band) // 2]])
            tangential_mass.append(mass[:, :, band].sum(axis=(0, 2)))
    return {
        "radial_strips": np.array(radial, dtype=np.int64),
        "tangential_strips": np.array(tangential, dtype=np.int64),
        "radial_strip_mass": np.array(radial_mass),
        "tangential_strip_mass": np.array(tangential_mass),
    }


def strip_breakdowns(params: BladedDiskParams, counts) -> list[dict]:
    """Coarse strip breakdowns of the FE model of ``params``, one per entry of ``counts``.

    :func:`coarse_blade_strips` for each ``(n_radial, n_tangential)`` in ``counts``, with the
    point numbering of :func:`build_disk`; the sector is assembled once.
    """
    if params.blade is None:
        raise ModelError("a strip breakdown needs blades")
    smesh = sector_mesh(params)
    sector = parametric_sector(params)
    annulus = full_annulus(sector)
    return [coarse_blade_strips(smesh, sector, annulus, r, t) for r, t in counts]


def build_disk(
    params: BladedDiskParams,
    n_modes: int,
    *,
    geometric_stiffness: bool = True,
    lumping: str = "row_sum",
    strip_layers: str = "all",
    progress=None,
) -> dict:
    """Build the FE bladed disk and return the core's modal input (module docstring).

    Parameters
    ----------
    params
        Bladed disk parameters.
    n_modes
        Number ``b`` of ND = 1 mode pairs (the lowest, hub clamped, at rest).
    geometric_stiffness
        Compute the centrifugal prestress and ``geometric_stiffness`` (default ``True``).
    lumping
        Point-mass lumping, ``"row_sum"`` (default) or ``"hrz"``.
    strip_layers
        ``"all"`` (default) or ``"mid_surface"``: which through-thickness point layers
        of the blades carry strips (:func:`blade_strips`).
    progress : callable, optional
        ``progress(done, total)`` after each stage of the build (assembly, annulus,
        sector eigensolve, expansion, prestress, strips).

    Returns
    -------
    dict
        Keys and units in the module docstring.
    """
    if not isinstance(params, BladedDiskParams):
        raise ModelError(f"params must be a BladedDiskParams; got {type(params).__name__}")
    total = 4 + int(geometric_stiffness) + int(params.blade is not None)
    done = 0
    if progress is not None:
        progress(done, total)

    def step():
        nonlocal done
        done += 1
        if progress is not None:
            progress(done, total)

    smesh = sector_mesh(params)
    sector = parametric_sector(params)
    step()
    annulus = full_annulus(sector, lumping=lumping)
    step()
    modes = solve_harmonic(sector, 1, n_modes)
    step()
    pairs = expand_nd1_pairs(sector, annulus, modes)
    step()
    m = annulus.scalar_mass.tocsr()
    m.sort_indices()
    out = {
        "n_blades": int(params.n_blades),
        "nodes": np.array(annulus.nodes),
        "mass": np.array(annulus.mass),
        "frequency_hz": np.array(modes.frequency_hz),
        "modes": pairs,
        "mass_matrix_data": m.data.copy(),
        "mass_matrix_indices": m.indices.astype(np.int64),
        "mass_matrix_indptr": m.indptr.astype(np.int64),
    }
    if geometric_stiffness:
        _, _, k_sigma = sector_prestress(sector)
        out["geometric_stiffness"] = modal_geometric_stiffness(annulus, k_sigma, pairs)
        step()
    if params.blade is not None:
        out["radial_strips"], out["tangential_strips"] = blade_strips(
            smesh, sector, annulus, strip_layers
        )
        step()
    return out


def build_nd0(
    params: BladedDiskParams,
    n_modes: int,
    *,
    geometric_stiffness: bool = True,
    lumping: str = "row_sum",
) -> dict:
    """The hub-clamped, nonrotating ND = 0 modes of the FE disk, as ``disk.npz`` arrays.

    The clamped sector solved at harmonic index 0 (a real problem: every sector moves
    alike), expanded to the full annulus in the point order of :func:`build_disk` (same
    ``params`` and ``lumping``, same points), each mode of unit modal mass against the
    consistent scalar mass (the ``mass_matrix_*`` arrays of :func:`build_disk`).

    Parameters
    ----------
    params
        Bladed disk parameters.
    n_modes
        Number ``b0`` of ND = 0 modes (the lowest).
    geometric_stiffness
        Also return ``nd0_geometric_stiffness``: ``Psi^T kron(K_sigma, I_3) Psi`` per
        ``Omega^2`` of the centrifugal prestress, exactly as for the ND = 1 pairs
        (:func:`~bladeshaft.fe.prestress.modal_geometric_stiffness`; the scalar
        ``K_sigma`` is the ``k = 0`` sector's, so the projection is exact). Default True.
    lumping
        ``"row_sum"`` (default) or ``"hrz"``, as :func:`build_disk`'s.

    Returns
    -------
    dict
        ``nd0_frequency_hz`` ``(b0,)`` [Hz], ascending; ``nd0_modes`` ``(b0, P, 3)`` [m per
        unit modal coordinate], zero at the hub points; ``nd0_geometric_stiffness``
        ``(b0, b0)`` (with ``geometric_stiffness``).
    """
    if not isinstance(params, BladedDiskParams):
        raise ModelError(f"params must be a BladedDiskParams; got {type(params).__name__}")
    sector = parametric_sector(params)
    annulus = full_annulus(sector, lumping=lumping)
    modes = solve_harmonic(sector, 0, n_modes)
    psi = expand_nd0_modes(sector, annulus, modes)
    out = {"nd0_frequency_hz": np.array(modes.frequency_hz), "nd0_modes": psi}
    if geometric_stiffness:
        _, _, k_sigma = sector_prestress(sector)
        # (b0, 1, P, 3): one member per mode in modal_geometric_stiffness's pair layout
        out["nd0_geometric_stiffness"] = modal_geometric_stiffness(annulus, k_sigma,
                                                                   psi[:, None])
    return out


def nodal_diameter_frequencies(
    params: BladedDiskParams, n_modes: int, nodal_diameters=None
) -> dict[int, np.ndarray]:
    """Hub-clamped natural frequencies at rest per nodal diameter (interference diagram).

    Parameters
    ----------
    params
        Bladed disk parameters.
    n_modes
        Modes per nodal diameter.
    nodal_diameters
        Iterable of ``k`` in ``0 ... N // 2``; ``None`` (default) for all of them.

    Returns
    -------
    dict
        ``{k: (n_modes,) frequencies in Hz}``, in the order given.
    """
    sector = parametric_sector(params)
    if nodal_diameters is None:
        nodal_diameters = range(params.n_blades // 2 + 1)
    return {
        int(k): np.array(solve_harmonic(sector, k, n_modes).frequency_hz) for k in nodal_diameters
    }

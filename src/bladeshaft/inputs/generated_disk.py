"""``[disk] generator = "fe"``: a bladed disk built by the built-in finite-element model.

::

    [disk]
    generator = "fe"
    n_blades = 24
    n_modes = 6                 # ND = 1 pairs computed (hub clamped, at rest)
    nd0_n_modes = 6             # ND = 0 modes, with [analysis] motion not lateral (default
                                # n_modes)
    cache = true                # default: reuse the modes of an identical model

    [disk.geometry]             # bladeshaft.fe.DiskGeometry, SI
    hub_radius_m = 0.2
    rim_radius_m = 0.36
    thickness_m = 0.1
    axial_offset_m = 0.1

    [disk.blade]                # bladeshaft.fe.BladeGeometry; omit for a plain disk
    span_m = 0.69
    chord_m = 0.25
    thickness_m = 0.012
    stagger_rad = 0.6
    twist_rad = 0.3

    [disk.material]             # bladeshaft.fe.Material (default Ti-6Al-4V)
    [disk.mesh]                 # bladeshaft.fe.MeshResolution (element counts)

This module parses the tables into :class:`bladeshaft.fe.BladedDiskParams` and caches
what :func:`bladeshaft.fe.generate_disk` computes from them (the size check against
:data:`~bladeshaft.limits.MAX_FE_SECTOR_DOFS`, then the build): the modes are cached
(:class:`bladeshaft.cache.ArrayCache`: the user cache folder by default, verified on
reading, written atomically) under a hash of everything that defines them (parameters,
mode count, FE and package version), so a second run only re-solves the small coupled
problem. The ND = 0 set (:func:`generated_nd0`, only with ``[analysis] motion`` not
lateral) is an entry of its own, under the parameters and ``nd0_n_modes``: a lateral run
neither builds nor reads it. Every key, unit and default: ``docs/model_file.md``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from pathlib import Path

import numpy as np

from .._validate import as_bool, as_int
from ..cache import ArrayCache
from ..disk_nd0 import ZeroNodalDiameterModes
from ..errors import ModelError
from .disk_npz import disk_from_arrays

FE_VERSION = 1
"""Bump when the FE model changes what it computes for the same parameters."""

_KEYS = {"generator", "n_blades", "n_modes", "nd0_n_modes", "cache", "geometry", "blade",
         "material", "mesh", "damping_ratio", "cyclic_tolerance"}


def _build(cls, table, name: str):
    if not isinstance(table, dict):
        raise ModelError(f"[{name}] must be a table")
    allowed = {f.name for f in dataclasses.fields(cls)}
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in [{name}]; allowed: {sorted(allowed)}")
    try:  # the parameter classes validate every value (type, sign, range) themselves
        return cls(**table)
    except TypeError as exc:
        raise ModelError(f"[{name}]: {exc}") from None


def fe_params(table: dict):
    """The FE parameters of a ``[disk] generator = "fe"`` table."""
    from .. import fe

    unknown = sorted(set(table) - _KEYS)
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in [disk] (generator = 'fe'); allowed: "
                         f"{sorted(_KEYS)}")
    if "geometry" not in table:
        raise ModelError("[disk.geometry] is required with generator = 'fe'")
    return fe.BladedDiskParams(
        n_blades=as_int(table.get("n_blades"), name="disk.n_blades", minimum=3),
        disk=_build(fe.DiskGeometry, table["geometry"], "disk.geometry"),
        blade=_build(fe.BladeGeometry, table["blade"], "disk.blade") if "blade" in table
        else None,
        material=_build(fe.Material, table.get("material", {}), "disk.material"),
        resolution=_build(fe.MeshResolution, table.get("mesh", {}), "disk.mesh"),
    )


def check_size(params, log: Callable[[str], None] | None = None) -> int:
    """:func:`bladeshaft.fe.check_sector_size` (kept under its former name)."""
    from .. import fe

    return fe.check_sector_size(params, log)


def generated_disk(table: dict, *, log: Callable[[str], None] | None = None,
                   cache_dir: Path | None = None,
                   progress: Callable[[int, int], None] | None = None, **disk_options):
    """Build (or read from the verified cache) the FE disk of a ``[disk]`` table.

    Parameters
    ----------
    table : dict
        The ``[disk]`` table.
    log : callable, optional
        Receives progress messages about the FE build; ``None`` says nothing.
    cache_dir : Path, optional
        Cache folder (default :func:`bladeshaft.cache.default_cache_dir`).
    progress : callable, optional
        ``progress(done, total)`` through the stages of an FE build (none from the cache).
    **disk_options
        ``damping_ratio``, ``cyclic_tolerance`` of :class:`~bladeshaft.model.BladedDisk`.

    Returns
    -------
    (BladedDisk, BladedDiskParams)
    """
    from .. import fe

    params = fe_params(table)
    n_modes = as_int(table.get("n_modes", 4), name="disk.n_modes", minimum=1, maximum=1000)
    _nd0_count(table)  # checked whatever the motion, as every key of the table
    use_cache = as_bool(table.get("cache", True), name="disk.cache")
    cache = ArrayCache(cache_dir)
    definition = {"params": dataclasses.asdict(params), "n_modes": n_modes,
                  "fe_version": FE_VERSION}
    data = cache.load("fe-disk", definition) if use_cache else None
    if data is not None:
        # verified by its checksum, and validated before it was stored (below)
        disk = disk_from_arrays(data, source="generated FE disk", mass_matrix_checked=True,
                                **disk_options)
        _cached_integrals(disk, cache, definition)
        return disk, params
    data = fe.generate_disk(params, n_modes, log=log, progress=progress,
                            note=" (cached for later runs)" if use_cache else "")
    disk = disk_from_arrays(data, source="generated FE disk", **disk_options)
    if use_cache:  # only a disk that passed every check is cached
        cache.store("fe-disk", definition, {k: np.asarray(v) for k, v in data.items()})
    return disk, params


def _cached_integrals(disk, cache: ArrayCache, definition: dict) -> None:
    """The disk's integrals from the cache, or computed now and cached for the next run.

    They depend on the FE disk and on the ``[disk]`` options (damping ratio, cyclic
    tolerance), which are part of the entry's definition.
    """
    from ..integrals import DiskIntegrals

    key = {**definition, "damping_ratio": np.asarray(disk.damping_ratio).tolist(),
           "cyclic_tolerance": disk.cyclic_tolerance}
    data = cache.load("fe-disk-integrals", key)
    names = [f.name for f in dataclasses.fields(DiskIntegrals)]
    required = {"mass", "gyroscopic", "softening", "elastic", "rotating_damping"}
    if data is not None and required <= set(data) <= set(names):
        disk.use_integrals(DiskIntegrals(**{name: data.get(name) for name in names}))
        return
    integrals = disk.integrals
    cache.store("fe-disk-integrals", key,
                {name: np.asarray(a) for name in names
                 if (a := getattr(integrals, name)) is not None})


def _nd0_count(table: dict) -> int:
    """``nd0_n_modes``: how many ND = 0 modes (default ``n_modes``, as many as ND = 1 pairs)."""
    default = as_int(table.get("n_modes", 4), name="disk.n_modes", minimum=1, maximum=1000)
    return as_int(table.get("nd0_n_modes", default), name="disk.nd0_n_modes", minimum=1,
                  maximum=1000)


def generated_nd0(table: dict, disk, *, log: Callable[[str], None] | None = None,
                  cache_dir: Path | None = None) -> ZeroNodalDiameterModes:
    """The ND = 0 set of a ``[disk] generator = "fe"`` table's disk (or the verified cache's).

    :func:`bladeshaft.fe.build_nd0`: the lowest ``nd0_n_modes`` hub-clamped, nonrotating
    ND = 0 modes of the FE model with their geometric stiffness per ``Omega^2``, on the
    points and the consistent mass of ``disk``.

    Parameters
    ----------
    table : dict
        The ``[disk]`` table.
    disk : BladedDisk
        Its disk, from :func:`generated_disk` (the same table): the ND = 0 modes live on
        its points and are normalized against its consistent mass.
    log : callable, optional
        Told that the ND = 0 build starts; ``None`` says nothing.
    cache_dir : Path, optional
        Cache folder (default :func:`bladeshaft.cache.default_cache_dir`).

    Returns
    -------
    ZeroNodalDiameterModes
    """
    from .. import fe

    params = fe_params(table)
    n_modes = _nd0_count(table)
    use_cache = as_bool(table.get("cache", True), name="disk.cache")
    cache = ArrayCache(cache_dir)
    # its own entry, keyed by everything that defines the ND = 0 modes
    definition = {"params": dataclasses.asdict(params), "nd0_n_modes": n_modes,
                  "fe_version": FE_VERSION}
    data = cache.load("fe-disk-nd0", definition) if use_cache else None
    if data is None:
        fe.check_sector_size(params)
        if log is not None:
            log("building the ND = 0 modes of the finite-element bladed disk"
                + (" (cached for later runs)" if use_cache else "") + " ...")
        data = fe.build_nd0(params, n_modes)
        cached = False
    else:
        cached = True
    nd0 = ZeroNodalDiameterModes(
        disk.nodes, disk.mass, np.moveaxis(np.asarray(data["nd0_modes"]), 0, -1),
        data["nd0_frequency_hz"], data["nd0_geometric_stiffness"], disk.mass_matrix)
    if use_cache and not cached:  # only a set that passed every check is cached
        cache.store("fe-disk-nd0", definition, {k: np.asarray(v) for k, v in data.items()})
    return nd0

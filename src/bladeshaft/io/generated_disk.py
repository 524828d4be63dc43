"""``[disk] generator = "fe"``: a bladed disk built by the built-in finite-element model.

::

    [disk]
    generator = "fe"
    n_blades = 24
    n_modes = 6                 # ND = 1 pairs computed (hub clamped, at rest)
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

The modes are cached in ``.bladeshaft_cache/`` beside the model file (or the folder the
caller names) under a hash of everything that defines them (parameters, mode count, cache
format version), so a second run only re-solves the small coupled problem. A damaged
cache file is rebuilt, with a :class:`~bladeshaft.errors.BladeshaftWarning`.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import warnings
from collections.abc import Callable
from pathlib import Path

from .._validate import as_bool, as_int
from ..errors import BladeshaftWarning, ModelError
from .disk_npz import disk_from_arrays, load_disk_npz, save_disk_npz

CACHE_VERSION = 1
"""Bump when the FE model changes what it computes for the same parameters."""

_KEYS = {"generator", "n_blades", "n_modes", "cache", "geometry", "blade", "material", "mesh",
         "damping_ratio", "cyclic_tolerance"}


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


def cache_key(params, n_modes: int) -> str:
    """A hash of everything that defines the FE modes."""
    text = json.dumps({"params": dataclasses.asdict(params), "n_modes": n_modes,
                       "version": CACHE_VERSION}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:20]


def generated_disk(table: dict, base_dir: Path, *, log: Callable[[str], None] | None = None,
                   cache_dir: Path | None = None, **disk_options):
    """Build (or read from the cache) the FE disk of a ``[disk]`` table.

    Parameters
    ----------
    table : dict
        The ``[disk]`` table.
    base_dir : Path
        Folder of the model file (default home of the cache).
    log : callable, optional
        Receives a progress message before the FE build; ``None`` says nothing.
    cache_dir : Path, optional
        Cache folder (default ``base_dir / ".bladeshaft_cache"``).
    **disk_options
        ``damping_ratio``, ``cyclic_tolerance`` of :class:`~bladeshaft.model.BladedDisk`.

    Returns
    -------
    (BladedDisk, BladedDiskParams)
    """
    from .. import fe

    params = fe_params(table)
    n_modes = as_int(table.get("n_modes", 4), name="disk.n_modes", minimum=1)
    use_cache = as_bool(table.get("cache", True), name="disk.cache")
    folder = base_dir / ".bladeshaft_cache" if cache_dir is None else cache_dir
    path = folder / f"fe-{cache_key(params, n_modes)}.npz"
    if use_cache and path.is_file():
        try:
            return load_disk_npz(path, **disk_options), params
        except ModelError as exc:
            warnings.warn(f"rebuilding the damaged FE cache {path} ({exc})", BladeshaftWarning,
                          stacklevel=2)
    if log is not None:
        log("building the finite-element bladed disk"
            + (" (cached for later runs)" if use_cache else "") + " ...")
    data = fe.build_disk(params, n_modes)
    if use_cache:
        save_disk_npz(path, data, overwrite=True)  # our own cache file, keyed by content
    return disk_from_arrays(data, source="generated FE disk", **disk_options), params

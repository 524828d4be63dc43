"""The TOML model file (a contract; keys may be added, never changed in meaning).

::

    [disk]
    modes = "disk.npz"          # relative to the TOML file (or generator = "fe", see
                                # bladeshaft.io.generated_disk), or an ANSYS cyclic modal
                                # result "disk.rst" with options in [disk.import]
                                # (bladeshaft.io.ansys_rst.RstImportOptions)
    damping_ratio = 0.0         # optional: modal damping of the disk modes (rotating)
    n_modes = 4                 # optional: use only the first n pairs of the file

    [shaft]
    kind = "cantilever"         # "cantilever" | "matrix" | "rigid"
    EI = 5.6e6                  # N m^2       (cantilever)
    length = 0.889              # m           (cantilever)
    stiffness = [[...4x4...]]   # order u, v, phi_x, phi_y: N/m, N/rad, N m/rad (matrix)
    damping = [[...4x4...]]     # optional stationary damping, same order
    mass_kg = 0.0               # optional shaft inertia lumped at the hub
    diametral_inertia_kg_m2 = 0.0
    polar_inertia_kg_m2 = 0.0

    [analysis]
    speeds_rad_s = [0.0, 100.0, 200.0]   # or {start = 0.0, stop = 600.0, num = 61}
    frame = "fixed"             # or "rotating" (rigid shaft only)
    coriolis = true
    centrifugal_stiffening = true
    stiffening_source = "auto"  # "auto" | "strips" | "geometric_stiffness" | "none"
    engine_orders = 6           # resonances with k * Omega for k = 1..6 (or a list)
    operating_range_rad_s = [300.0, 500.0]   # optional: shaded, resonances in it flagged

    [stiffness_sweep]           # optional: frequencies against shaft stiffness
    speeds_rad_s = [0.0, 400.0]
    scale = {start = 1e-3, stop = 1e3, num = 61}   # log-spaced factor on the stiffness
                                                   # (on EI for a cantilever), or a list
    n_modes = [1, 4]            # optional: disk pairs kept, one sweep each (default: all)
    coriolis = [true, false]    # optional: one sweep each (default: analysis.coriolis)

    [convergence]               # optional: fixed-hub rotating frequencies against the
    speed_rad_s = 400.0         # number of disk pairs kept (paper Fig. 4)
    strips = [[2, 4], [4, 8]]   # optional, FE disks: and against coarse strip breakdowns
                                # [n_radial, n_tangential] per blade (paper Fig. 3)

    [interference]              # optional, FE disks: ZZENF diagram of every nodal diameter
    speeds_rad_s = [0.0, 400.0] # rotating frame, hub clamped, prestress, no Coriolis
    n_modes = 4                 # mode families per nodal diameter
"""

from __future__ import annotations

import tomllib
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._validate import as_array, as_bool, as_choice, as_float, as_int
from ..assembly import FRAMES, STIFFENING_SOURCES
from ..errors import ModelError
from ..limits import MAX_ENGINE_ORDER, MAX_ENGINE_ORDERS, MAX_SWEEP_POINTS
from ..model import SHAFT_KINDS, BladedDisk, Rotor, Shaft
from .cache import ArrayCache
from .disk_npz import load_disk_npz
from .generated_disk import generated_disk

__all__ = ["Analysis", "StiffnessSweepSpec", "ConvergenceSpec", "InterferenceSpec", "ModelFile",
           "load_model"]

_SECTIONS = {
    "disk": {"modes", "damping_ratio", "n_modes", "cyclic_tolerance", "import"},
    "shaft": {"kind", "EI", "length", "stiffness", "damping", "mass_kg",
              "diametral_inertia_kg_m2", "polar_inertia_kg_m2"},
    "analysis": {"speeds_rad_s", "frame", "coriolis", "centrifugal_stiffening",
                 "stiffening_source", "engine_orders", "operating_range_rad_s"},
    "stiffness_sweep": {"speeds_rad_s", "scale", "n_modes", "coriolis"},
    "convergence": {"speed_rad_s", "strips"},
    "interference": {"speeds_rad_s", "n_modes"},
}
_REQUIRED_SECTIONS = ("disk", "shaft", "analysis")
_SHAFT_INERTIA = ("mass_kg", "diametral_inertia_kg_m2", "polar_inertia_kg_m2")
_SHAFT_KEYS = {"cantilever": {"kind", "EI", "length", "damping", *_SHAFT_INERTIA},
               "matrix": {"kind", "stiffness", "damping", *_SHAFT_INERTIA},
               "rigid": {"kind"}}


@dataclass(frozen=True, eq=False)
class Analysis:
    """The ``[analysis]`` section: the Campbell sweep and the physics switches."""

    speeds_rad_s: np.ndarray
    frame: str = "fixed"
    coriolis: bool = True
    centrifugal_stiffening: bool = True
    stiffening_source: str = "auto"
    engine_orders: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
    operating_range_rad_s: tuple[float, float] | None = None

    @property
    def assembly_options(self) -> dict:
        """Keywords of :func:`bladeshaft.assembly.assemble` and the sweeps."""
        return {"frame": self.frame, "coriolis": self.coriolis,
                "centrifugal_stiffening": self.centrifugal_stiffening,
                "stiffening_source": self.stiffening_source}


@dataclass(frozen=True, eq=False)
class StiffnessSweepSpec:
    """The ``[stiffness_sweep]`` section: one sweep per speed, pair count and switch."""

    speeds_rad_s: tuple[float, ...]
    scale: np.ndarray
    n_modes: tuple[int, ...]
    coriolis: tuple[bool, ...]


@dataclass(frozen=True)
class ConvergenceSpec:
    """The ``[convergence]`` section: rotating frequencies against pairs and strips."""

    speed_rad_s: float
    strips: tuple[tuple[int, int], ...] = ()


@dataclass(frozen=True)
class InterferenceSpec:
    """The ``[interference]`` section (generated FE disks only)."""

    speeds_rad_s: tuple[float, ...]
    n_modes: int


@dataclass(frozen=True, eq=False)
class ModelFile:
    """A loaded model file: the rotor and what to compute."""

    path: Path
    rotor: Rotor
    analysis: Analysis
    stiffness_sweep: StiffnessSweepSpec | None = None
    convergence: ConvergenceSpec | None = None
    interference: InterferenceSpec | None = None
    fe_params: object | None = None  # bladeshaft.fe.BladedDiskParams of a generated disk
    fe_cache: object | None = None  # bladeshaft.io.cache.ArrayCache of its FE products


# -- helpers shared by the tables -------------------------------------------------------
def _check_keys(table, section: str, allowed=None) -> dict:
    if not isinstance(table, dict):
        raise ModelError(f"[{section}] must be a table")
    allowed = _SECTIONS[section] if allowed is None else allowed
    unknown = sorted(set(table) - allowed)
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in [{section}]; allowed: {sorted(allowed)}")
    return table


def _required(table: dict, key: str, section: str):
    if key not in table:
        raise ModelError(f"{section}.{key} is required")
    return table[key]


def _values(value, name: str, *, log: bool) -> np.ndarray:
    """A list of numbers, or ``{start, stop, num}`` (linear, or log-spaced if ``log``)."""
    if isinstance(value, dict):
        if set(value) != {"start", "stop", "num"}:
            raise ModelError(f"{name} as a table needs exactly start, stop, num; got "
                             f"{sorted(value)}")
        start = as_float(value["start"], name=f"{name}.start", positive=log)
        stop = as_float(value["stop"], name=f"{name}.stop", positive=log)
        num = as_int(value["num"], name=f"{name}.num", minimum=1, maximum=MAX_SWEEP_POINTS)
        return np.geomspace(start, stop, num) if log else np.linspace(start, stop, num)
    if not isinstance(value, list) or not value:
        raise ModelError(f"{name} must be a non-empty list of numbers or a table "
                         "{start, stop, num}")
    if len(value) > MAX_SWEEP_POINTS:
        raise ModelError(f"{name} lists {len(value)} values; at most {MAX_SWEEP_POINTS}")
    return np.array([as_float(v, name=f"{name}[{i}]") for i, v in enumerate(value)])


def _int_list(value, name: str, *, minimum: int, maximum: int | None = None) -> tuple[int, ...]:
    if not isinstance(value, list):
        raise ModelError(f"{name} must be a list of integers; got {value!r}")
    return tuple(as_int(v, name=f"{name}[{i}]", minimum=minimum, maximum=maximum)
                 for i, v in enumerate(value))


# -- one parser per table ----------------------------------------------------------------
def _disk(table, base_dir: Path, log: Callable[[str], None] | None,
          cache_dir: Path | None) -> tuple[BladedDisk, object | None]:
    """``[disk]``: a disk.npz file, or the built-in FE generator (with its sub-tables)."""
    if not isinstance(table, dict):
        raise ModelError("[disk] must be a table")
    options = {}
    if "damping_ratio" in table:
        options["damping_ratio"] = table["damping_ratio"]
    if "cyclic_tolerance" in table:
        options["cyclic_tolerance"] = as_float(table["cyclic_tolerance"],
                                               name="disk.cyclic_tolerance")
    if "generator" in table:
        if table["generator"] != "fe":
            raise ModelError(f"disk.generator must be 'fe'; got {table['generator']!r}")
        if "modes" in table:
            raise ModelError("give either disk.modes (a file) or disk.generator, not both")
        disk, params = generated_disk(table, log=log, cache_dir=cache_dir, **options)
        return disk, params
    _check_keys(table, "disk")
    if not isinstance(table.get("modes"), str):
        raise ModelError("disk.modes must name the disk modes file (.npz, or an ANSYS cyclic "
                         "modal .rst; relative to the TOML file), or disk.generator = 'fe' "
                         "build one")
    path = base_dir / table["modes"]
    if path.suffix.lower() == ".rst":  # the format by the file's extension
        from .ansys_rst import load_disk_rst

        imported = table.get("import", {})
        if not isinstance(imported, dict):
            raise ModelError("[disk.import] must be a table of ANSYS import options")
        if "cyclic_tolerance" in options:
            raise ModelError("for an ANSYS .rst disk give the tolerance as "
                             "disk.import.cyclic_tolerance, not disk.cyclic_tolerance")
        disk = load_disk_rst(path, **options, **imported)
    else:
        if "import" in table:
            raise ModelError("[disk.import] applies to an ANSYS .rst file only; "
                             f"disk.modes is {table['modes']!r}")
        disk = load_disk_npz(path, **options)
    if "n_modes" in table:
        disk = disk.truncated(as_int(table["n_modes"], name="disk.n_modes", minimum=0,
                                     maximum=disk.n_modes))
    return disk, None


def _shaft(table) -> Shaft:
    """``[shaft]``: a cantilever, a 4 x 4 matrix or a rigid support."""
    if not isinstance(table, dict):
        raise ModelError("[shaft] must be a table")
    kind = as_choice(table.get("kind"), name="shaft.kind", choices=SHAFT_KINDS)
    wrong = sorted(set(table) - _SHAFT_KEYS[kind])
    if wrong:
        raise ModelError(f"shaft key(s) {wrong} do not apply to kind = {kind!r}; allowed: "
                         f"{sorted(_SHAFT_KEYS[kind])}")
    if kind == "rigid":
        return Shaft.rigid()
    extras = {k: as_float(table[k], name=f"shaft.{k}", nonnegative=True)
              for k in _SHAFT_INERTIA if k in table}
    damping = None
    if "damping" in table:
        damping = as_array(table["damping"], name="shaft.damping", shape=(4, 4))
    if kind == "cantilever":
        return Shaft.cantilever(as_float(_required(table, "EI", "shaft"), name="shaft.EI",
                                         positive=True),
                                as_float(_required(table, "length", "shaft"),
                                         name="shaft.length", positive=True),
                                damping=damping, **extras)
    if "stiffness" not in table:
        raise ModelError("shaft.stiffness (4x4, order u, v, phi_x, phi_y) is required for "
                         "kind = 'matrix'")
    stiffness = as_array(table["stiffness"], name="shaft.stiffness", shape=(4, 4))
    return Shaft.matrix(stiffness, damping, **extras)


def _engine_orders(value) -> tuple[int, ...]:
    if isinstance(value, list):
        if len(value) > MAX_ENGINE_ORDERS:
            raise ModelError(f"analysis.engine_orders lists {len(value)} orders; at most "
                             f"{MAX_ENGINE_ORDERS}")
        return _int_list(value, "analysis.engine_orders", minimum=1, maximum=MAX_ENGINE_ORDER)
    return tuple(range(1, as_int(value, name="analysis.engine_orders", minimum=0,
                                 maximum=MAX_ENGINE_ORDERS) + 1))


def _operating_range(value) -> tuple[float, float] | None:
    if value is None:
        return None
    if not isinstance(value, list) or len(value) != 2:
        raise ModelError(f"analysis.operating_range_rad_s must be [low, high]; got {value!r}")
    low, high = (as_float(v, name="analysis.operating_range_rad_s", nonnegative=True)
                 for v in value)
    if not low < high:
        raise ModelError(f"analysis.operating_range_rad_s must be [low, high] with "
                         f"0 <= low < high; got {value!r}")
    return low, high


def _analysis(table, rotor: Rotor) -> Analysis:
    """``[analysis]``: the Campbell sweep, the physics switches and the resonances."""
    analysis = Analysis(
        speeds_rad_s=_values(_required(table, "speeds_rad_s", "analysis"),
                             "analysis.speeds_rad_s", log=False),
        frame=as_choice(table.get("frame", "fixed"), name="analysis.frame", choices=FRAMES),
        coriolis=as_bool(table.get("coriolis", True), name="analysis.coriolis"),
        centrifugal_stiffening=as_bool(table.get("centrifugal_stiffening", True),
                                       name="analysis.centrifugal_stiffening"),
        stiffening_source=as_choice(table.get("stiffening_source", "auto"),
                                    name="analysis.stiffening_source",
                                    choices=STIFFENING_SOURCES),
        engine_orders=_engine_orders(table.get("engine_orders", 6)),
        operating_range_rad_s=_operating_range(table.get("operating_range_rad_s")),
    )
    if analysis.frame == "rotating" and not rotor.shaft.is_rigid:
        raise ModelError("analysis.frame = 'rotating' needs shaft.kind = 'rigid'")
    return analysis


def _stiffness_sweep(table, rotor: Rotor, analysis: Analysis) -> StiffnessSweepSpec:
    """``[stiffness_sweep]``: frequencies against a factor on the shaft stiffness."""
    if rotor.shaft.is_rigid:
        raise ModelError("[stiffness_sweep] needs a flexible shaft (kind 'cantilever' or "
                         "'matrix')")
    speeds = _values(_required(table, "speeds_rad_s", "stiffness_sweep"),
                     "stiffness_sweep.speeds_rad_s", log=False)
    scale = _values(_required(table, "scale", "stiffness_sweep"), "stiffness_sweep.scale",
                    log=True)
    if np.any(scale <= 0):
        raise ModelError("stiffness_sweep.scale values must be > 0")
    n_modes = _int_list(table.get("n_modes", [rotor.disk.n_modes]), "stiffness_sweep.n_modes",
                        minimum=0, maximum=rotor.disk.n_modes)
    coriolis = table.get("coriolis", [analysis.coriolis])
    if not isinstance(coriolis, list):
        raise ModelError(f"stiffness_sweep.coriolis must be a list of true/false; got "
                         f"{coriolis!r}")
    coriolis = tuple(as_bool(c, name="stiffness_sweep.coriolis") for c in coriolis)
    return StiffnessSweepSpec(tuple(float(s) for s in speeds), scale, n_modes, coriolis)


def _convergence(table, rotor: Rotor, fe_params) -> ConvergenceSpec:
    """``[convergence]``: rotating frequencies against pairs kept, and strip breakdowns."""
    if rotor.disk.n_modes == 0:
        raise ModelError("[convergence] needs a disk with modes")
    speed = as_float(_required(table, "speed_rad_s", "convergence"),
                     name="convergence.speed_rad_s", nonnegative=True)
    strips = table.get("strips", [])
    if not isinstance(strips, list) or not all(isinstance(c, list) and len(c) == 2
                                               for c in strips):
        raise ModelError(f"convergence.strips must be a list of [n_radial, n_tangential] "
                         f"positive integer pairs; got {strips!r}")
    counts = tuple(tuple(as_int(v, name="convergence.strips", minimum=1) for v in c)
                   for c in strips)
    if counts and fe_params is None:
        raise ModelError("convergence.strips needs the built-in FE disk (disk.generator "
                         "= 'fe'), which can lay out coarser strips")
    return ConvergenceSpec(speed_rad_s=speed, strips=counts)


def _interference(table, fe_params) -> InterferenceSpec:
    """``[interference]``: ZZENF data of every nodal diameter (built-in FE disk only)."""
    if fe_params is None:
        raise ModelError("[interference] needs the built-in FE disk (disk.generator = "
                         "'fe'): it solves every nodal diameter, not only ND = 1")
    speeds = _values(_required(table, "speeds_rad_s", "interference"),
                     "interference.speeds_rad_s", log=False)
    n = as_int(table.get("n_modes", 4), name="interference.n_modes", minimum=1)
    return InterferenceSpec(tuple(float(v) for v in speeds), n)


def load_model(path: str | Path, *, log: Callable[[str], None] | None = None,
               cache_dir: str | Path | None = None) -> ModelFile:
    """Read and validate a TOML model file.

    Parameters
    ----------
    path : str or Path
        The model file.
    log : callable, optional
        Receives progress messages (the FE build); ``None`` says nothing.
    cache_dir : str or Path, optional
        Folder of the FE disk cache (default :func:`bladeshaft.io.cache.default_cache_dir`:
        ``$BLADESHAFT_CACHE_DIR``, else the user cache folder).

    Raises
    ------
    ModelError
        With the offending key named, for any missing, unknown or invalid entry.
    """
    path = Path(path)
    if not path.is_file():
        raise ModelError(f"model file not found: {path}")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelError(f"{path}: not UTF-8 text (byte {exc.start}); a model file is TOML "
                         "in UTF-8") from None
    except OSError as exc:
        raise ModelError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ModelError(f"{path}: invalid TOML ({exc})") from None
    except RecursionError:
        raise ModelError(f"{path}: nested too deeply to be a model file") from None
    return model_from_mapping(doc, path=path, log=log, cache_dir=cache_dir)


def model_from_mapping(doc: dict, *, path: str | Path,
                       log: Callable[[str], None] | None = None,
                       cache_dir: str | Path | None = None) -> ModelFile:
    """Validate an already parsed model file (the dict ``tomllib`` gives).

    The entry point for a model changed in memory (a study case): the same parsers and
    checks as :func:`load_model`, file names inside resolved against ``path``'s folder.

    Parameters
    ----------
    doc : dict
        The TOML document.
    path : str or Path
        The model file it stands for (named in messages, and the base of relative file
        names; it need not exist).
    log, cache_dir
        As in :func:`load_model`.

    Raises
    ------
    ModelError
        With the offending key named, for any missing, unknown or invalid entry.
    """
    path = Path(path)
    if not isinstance(doc, dict):
        raise ModelError(f"{path}: a model must be a table of sections")
    unknown = sorted(set(doc) - set(_SECTIONS))
    if unknown:
        raise ModelError(f"{path}: unknown section(s) {unknown}; allowed: {sorted(_SECTIONS)}")
    for section in _REQUIRED_SECTIONS:
        if section not in doc:
            raise ModelError(f"{path}: missing section [{section}]")
    for section, table in doc.items():
        if section != "disk":  # [disk] is checked by the kind of disk it describes
            _check_keys(table, section)  # every key, before any expensive step

    disk, fe_params = _disk(doc["disk"], path.parent, log,
                            None if cache_dir is None else Path(cache_dir))
    rotor = Rotor(disk, _shaft(doc["shaft"]))
    analysis = _analysis(doc["analysis"], rotor)
    return ModelFile(
        path=path, rotor=rotor, analysis=analysis,
        stiffness_sweep=(_stiffness_sweep(doc["stiffness_sweep"], rotor, analysis)
                         if "stiffness_sweep" in doc else None),
        convergence=(_convergence(doc["convergence"], rotor, fe_params)
                     if "convergence" in doc else None),
        interference=(_interference(doc["interference"], fe_params)
                      if "interference" in doc else None),
        fe_params=fe_params,
        fe_cache=(ArrayCache(cache_dir) if fe_params is not None
                  and as_bool(doc["disk"].get("cache", True), name="disk.cache") else None),
    )

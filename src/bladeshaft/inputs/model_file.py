"""The TOML model file (a contract; keys may be added, never changed in meaning).

:func:`load_model` reads and validates a model file (:func:`model_from_mapping` an already
parsed one, e.g. a study case) into a :class:`ModelFile`: the rotor and what to compute.
Every table and key, with its unit, default and meaning, is documented in
``docs/model_file.md`` (the reference): ``[disk]`` (a ``disk.npz`` or ANSYS ``.rst`` file,
or ``generator = "fe"`` with ``[disk.geometry]``, ``[disk.blade]``, ``[disk.material]``,
``[disk.mesh]``), ``[disk.import]``, ``[shaft]`` (``cantilever``, ``matrix``, ``rigid``; a
whole rotor's ``beam``, ``matrices``), ``[shaft.rayleigh_damping]``, ``[[bearing]]``,
``[[disk]]``, ``[analysis]``, ``[stiffness_sweep]``, ``[convergence]``,
``[interference]``, ``[mode_shapes]``, and the forced response's ``[[unbalance]]``,
``[[harmonic_load]]``, ``[response]``, ``[frf]``.

Unknown sections and keys, values of the wrong type and values out of range are
:class:`~bladeshaft.errors.ModelError` naming the key, raised before any expensive step.
"""

from __future__ import annotations

import tomllib
import warnings
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from .._validate import as_array, as_bool, as_choice, as_float, as_increasing, as_int
from ..assembly import FRAMES, STIFFENING_SOURCES
from ..cache import ArrayCache
from ..errors import BladeshaftWarning, ModelError
from ..limits import (
    MAX_ENGINE_ORDER,
    MAX_ENGINE_ORDERS,
    MAX_FIXED_FREQUENCIES,
    MAX_SWEEP_POINTS,
    check_speeds,
)
from ..model import SHAFT_KINDS, BladedDisk, MountedDisk, Rotor, Shaft
from ..response import RESPONSE_DOFS, Excitation, HarmonicLoad, Unbalance
from ..response.torsional_axial import TORSIONAL_AXIAL_LOAD_DIRECTIONS, TorsionalAxialLoad
from ..shaft import (
    ALL_COEFFICIENTS,
    AXIAL_TORSIONAL_COEFFICIENTS,
    SHAFT_DAMPING_FRAMES,
    BeamShaft,
    Bearing,
    ElementShaft,
    Material,
    MatrixShaft,
    RayleighDamping,
    RigidDisk,
    RotorRayleighDamping,
    ShaftElement,
    TorsionalCoupling,
    load_shaft_npz,
)
from ..sweep import BAND_MIN_ORDER, BEARING_FREQUENCIES, MOTIONS, SOLVERS
from ..units import RAD_S_PER_RPM
from .bounds import (
    check_beam_geometry,
    check_cantilever_length,
    check_disk_damping,
    check_excitation_scales,
    check_rotor_scales,
)
from .disk_npz import load_disk_nd0, load_disk_npz
from .generated_disk import generated_disk
from .spools_file import (
    INTERSHAFT_KEYS,
    NOT_COUPLED,
    SPOOL_KEYS,
    grouped_tables,
    intershaft_bearings,
    is_coupled,
    refuse_sections,
    shaft_of,
    spool_engine_orders,
    spool_tables,
)

__all__ = ["Analysis", "StiffnessSweepSpec", "ConvergenceSpec", "InterferenceSpec",
           "ModeShapesSpec", "ResponseSpec", "FrfSpec", "ModelFile", "load_model"]

_SECTIONS = {
    "disk": {"modes", "damping_ratio", "n_modes", "cyclic_tolerance", "import"},
    "shaft": {"kind", "EI", "length", "stiffness", "damping", "mass_kg",
              "diametral_inertia_kg_m2", "polar_inertia_kg_m2", "file", "positions_m",
              "outer_diameter_m", "inner_diameter_m", "youngs_modulus_pa", "shear_modulus_pa",
              "density_kg_m3", "shear", "rayleigh_damping", "material", "span",
              "outer_diameter_right_m", "inner_diameter_right_m", "rotary_inertia",
              "gyroscopic"},
    "material": {"name", "youngs_modulus_pa", "density_kg_m3", "shear_modulus_pa",
                 "poisson_ratio"},
    "bearing": {"station", *ALL_COEFFICIENTS, *AXIAL_TORSIONAL_COEFFICIENTS, "speeds_rad_s",
                "frequencies_rad_s", "interpolation", "outside", "clamped", "name"},
    "analysis": {"speeds_rad_s", "speeds_rpm", "frame", "coriolis", "centrifugal_stiffening",
                 "stiffening_source", "engine_orders", "operating_range_rad_s",
                 "operating_range_rpm", "max_frequency_hz", "n_modes", "solver",
                 "bearing_frequency", "motion", "fixed_frequencies_hz"},
    "stiffness_sweep": {"speeds_rad_s", "speeds_rpm", "scale", "n_modes", "coriolis"},
    "convergence": {"speed_rad_s", "speed_rpm", "strips"},
    "interference": {"speeds_rad_s", "speeds_rpm", "n_modes"},
    "mode_shapes": {"speeds_rad_s", "speeds_rpm", "modes", "frames"},
    "unbalance": {"station", "magnitude_kg_m", "phase_rad", "grade_mm_s", "api_4w_n",
                  "mass_kg", "max_speed_rad_s", "max_speed_rpm"},
    "harmonic_load": {"station", "direction", "force_n", "moment_n_m", "phase_rad", "order",
                      "frequency_hz"},
    "response": {"speeds_rad_s", "speeds_rpm", "stations", "orbit_speeds_rad_s",
                 "orbit_speeds_rpm", "reference_station", "truncation", "refine"},
    "frf": {"speeds_rad_s", "speeds_rpm", "frequencies_hz", "input_station", "input",
            "stations"},
    "rotor": {"rayleigh_damping"},
    "intershaft_bearing": INTERSHAFT_KEYS,  # checked by inputs/spools_file.py
    "torsional_coupling": {"station_a", "station_b", "stiffness_n_m_rad", "damping_n_m_s_rad",
                           "name"},
}
_ARRAY_SECTIONS = ("disk", "bearing", "unbalance", "harmonic_load",
                   "material", "intershaft_bearing", "torsional_coupling")  # [[...]] tables
_SHAFT_KEY_SECTIONS = ("bearing", "disk", "unbalance", "harmonic_load", "response", "frf",
                       "mode_shapes", "stiffness_sweep")
"""Tables that take ``shaft = "name"`` with ``[[shaft]]`` tables (several shafts)."""
_RAYLEIGH_KEYS = {"alpha_1_s", "beta_s", "frame"}
MAX_FRAMES = 360
"""Most frames per whirl period of a mode-shape animation."""
_REQUIRED_SECTIONS = ("shaft", "analysis")  # and [disk] for the single-station kinds
STATION_SHAFT_KINDS = ("beam", "matrices", "elements", "ross")
"""``shaft.kind`` of a whole rotor (a shaft of stations, with [[bearing]] and [[disk]])."""
_ROTOR_RAYLEIGH_KEYS = {"alpha_1_s", "beta_s"}
_BEAM_KEYS = {"kind", "positions_m", "outer_diameter_m", "inner_diameter_m",
              "youngs_modulus_pa", "shear_modulus_pa", "density_kg_m3", "shear",
              "rayleigh_damping", "material"}
_BEAM_MATERIAL_KEYS = ("youngs_modulus_pa", "shear_modulus_pa", "density_kg_m3")
_ELEMENT_KEYS = {"kind", "positions_m", "span", "material", "outer_diameter_m",
                 "inner_diameter_m", "outer_diameter_right_m", "inner_diameter_right_m",
                 "shear", "rotary_inertia", "gyroscopic", "rayleigh_damping"}
_ELEMENT_COLUMNS = ("outer_diameter_m", "inner_diameter_m", "outer_diameter_right_m",
                    "inner_diameter_right_m")
_RIGID_DISK_KEYS = {"station", "mass", "polar_inertia", "diametral_inertia", "name"}
_SHAFT_INERTIA = ("mass_kg", "diametral_inertia_kg_m2", "polar_inertia_kg_m2")
_SHAFT_KEYS = {"cantilever": {"kind", "EI", "length", "damping", "rayleigh_damping",
                              *_SHAFT_INERTIA},
               "matrix": {"kind", "stiffness", "damping", "rayleigh_damping", *_SHAFT_INERTIA},
               "rigid": {"kind"}}


DEFAULT_BAND_MARGIN = 1.15
"""The default band's top over the highest engine-order line at the top speed."""

DEFAULT_BAND_MODES = 24
"""The default band where there is no engine-order line (a sweep at rest only)."""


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
    n_modes: int | None = None
    max_frequency_hz: float | None = None
    solver: str = "auto"
    bearing_frequency: str = "matched"
    spool_engine_orders: tuple[tuple[str, tuple[int, ...]], ...] | None = None
    """Several shafts (``[[shaft]]`` tables): each spool's orders, ``((name, orders), ...)``
    in the order of the spools; its lines are ``k |speed_ratio| Omega``. ``engine_orders``
    then holds the reference shaft's orders (empty if it has none)."""
    spool_speed_ratios: tuple[float, ...] = ()
    """Several shafts: ``|speed_ratio|`` of each entry of ``spool_engine_orders``."""
    motion: str = "lateral"
    """Which family the model describes (:data:`~bladeshaft.sweep.MOTIONS`): ``"lateral"``
    (default), ``"torsional_axial"`` (every station's ``w, theta_z``, the flexible disks'
    ND = 0 modes) or ``"all"`` (both): the main job solves the families it names
    (:func:`bladeshaft.analysis.run`; ``"torsional_axial"`` skips the lateral steps)."""
    fixed_frequencies_hz: tuple[float, ...] = ()
    """Fixed-frequency excitation lines [Hz] of the torsional/axial family (e.g. ``(100.0,)``,
    twice a 50 Hz grid): its resonances with them are found as with the engine orders
    (:func:`bladeshaft.torsional_axial.torsional_axial_resonances`). Empty by default;
    refused with ``motion = "lateral"`` (it means nothing to the lateral family)."""

    def band_options(self, rotor: Rotor) -> dict:
        """The band the main job's Campbell sweeps compute, as :func:`campbell` keywords.

        ``solver = "dense"``, or ``"auto"`` on a rotor of order below
        :data:`~bladeshaft.sweep.BAND_MIN_ORDER`: every mode, ``{}`` (``n_modes`` then only
        restricts what is reported). Otherwise the band of ``n_modes``, else of
        ``max_frequency_hz`` (the figures' top), else the default: every mode below
        :data:`DEFAULT_BAND_MARGIN` times the highest engine order at the top speed, the
        modes an engine-order line can cross in the sweep (:data:`DEFAULT_BAND_MODES`
        modes for a sweep at rest). Above the band nothing is computed: ``any_unstable``
        covers the band. ``"auto"`` still solves a band densely where it holds more than a
        third of the modes (:func:`~bladeshaft.sweep.campbell`). With a bearing tabulated
        against the whirl frequency and ``bearing_frequency = "matched"``: that band,
        solved densely (:func:`~bladeshaft.sweep.matched_whirl`).
        """
        if self.bearing_frequency == "matched" and any(
                b.is_frequency_dependent for b in rotor.active_bearings):
            # the matched whirl iterates dense solves of the band's modes only: never the
            # spurious top of a discretization, whose whirl leaves every bearing's table
            return {**self._band(), "solver": "dense"}
        if self.solver == "dense" or (self.solver == "auto" and rotor.n_dof < BAND_MIN_ORDER):
            return {}
        return {**self._band(), "solver": self.solver}

    def _band(self) -> dict:
        """``n_modes``, else ``max_frequency_hz``, else the default band (band_options)."""
        if self.n_modes is not None:
            return {"n_modes": self.n_modes}
        if self.max_frequency_hz is not None:
            return {"max_frequency_hz": self.max_frequency_hz}
        top_rad_s = float(np.max(self.speeds_rad_s))
        top_order = self.top_order
        if top_rad_s > 0 and top_order > 0:
            top_hz = DEFAULT_BAND_MARGIN * top_order * top_rad_s / (2 * np.pi)
            return {"max_frequency_hz": top_hz}
        return {"n_modes": DEFAULT_BAND_MODES}

    @property
    def top_order(self) -> float:
        """The steepest engine-order line's slope over the reference speed (0: none).

        ``max(engine_orders)``; with several shafts ``k |speed_ratio|`` over every spool.
        """
        if self.spool_engine_orders is not None:
            return max((max(orders) * ratio for (_, orders), ratio
                        in zip(self.spool_engine_orders, self.spool_speed_ratios, strict=True)
                        if orders), default=0.0)
        return float(max(self.engine_orders, default=0))

    @property
    def eigen_options(self) -> dict:
        """Keywords of the eigen sweeps beyond the assembly: ``bearing_frequency``."""
        return {"bearing_frequency": self.bearing_frequency}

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
    shaft: str | None = None
    """Several shafts: the spool whose shaft stiffness is scaled (``None``: the one shaft)."""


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


@dataclass(frozen=True)
class ModeShapesSpec:
    """The ``[mode_shapes]`` section: coupled mode shapes written for ParaView.

    Attributes
    ----------
    speeds_rad_s : tuple of float
        Speeds of the Campbell sweep at which the modes are written [rad/s].
    modes : tuple of int
        Tracked-curve numbers (1-based, the ``mode`` of ``campbell.csv``).
    frames : int
        Frames of the animation over one whirl period (0: the complex mode only).
    """

    speeds_rad_s: tuple[float, ...]
    modes: tuple[int, ...]
    frames: int = 24
    shaft: str | None = None
    """Several shafts: the one shaft whose station line is drawn (``None``: every shaft's
    of two or more stations)."""


@dataclass(frozen=True, eq=False)
class ResponseSpec:
    """The ``[response]`` section: where and over which speeds the forced response goes.

    Attributes
    ----------
    speeds_rad_s : (K,) array
    stations : tuple of int
    orbit_speeds_rad_s : tuple of float
        Where orbits are drawn (default: the speed of the largest orbit).
    reference_station : int or None
        The unit force of crossing-table orders without an excitation acts here.
    truncation : int or None
        Modal superposition of that many complex modes instead of the direct solve.
    refine : bool
        Add speeds around every resonance of each excitation's order in the speeds' range
        (the peak, its half-power points, points spread across it; default ``True``).
    """

    speeds_rad_s: np.ndarray
    stations: tuple[int, ...]
    orbit_speeds_rad_s: tuple[float, ...] = ()
    reference_station: int | None = None
    truncation: int | None = None
    refine: bool = True


@dataclass(frozen=True, eq=False)
class FrfSpec:
    """The ``[frf]`` section: receptances per unit load at one station."""

    speeds_rad_s: np.ndarray
    frequencies_hz: np.ndarray
    input_station: int | None
    input_coordinate: str
    stations: tuple[int, ...]


@dataclass(frozen=True, eq=False)
class SpoolResponseSpec:
    """Several shafts: the ``[[unbalance]]`` tables by shaft and the ``[response]`` section.

    Attributes
    ----------
    unbalances : tuple of (str, tuple of Unbalance)
        Each shaft's unbalances (stations numbered on it), in the order of the spools;
        each shaft's act at its own speed ``|speed_ratio| x speed``.
    speeds_rad_s : (K,) array
        Reference speeds of the response [rad/s] (default ``[analysis]``'s).
    stations : tuple of (str, int)
        The ``(shaft, station)`` pairs reported (default every station of every shaft).
    """

    unbalances: tuple[tuple[str, tuple[Unbalance, ...]], ...]
    speeds_rad_s: np.ndarray
    stations: tuple[tuple[str, int], ...]
    loads: tuple[tuple[str, Excitation], ...] = ()
    """Each shaft's ``[[harmonic_load]]`` tables, grouped as one rotor's (one
    :class:`~bladeshaft.response.Excitation` per order or fixed frequency; an order
    counts that shaft's speed ``|speed_ratio| x speed``), in the order of the spools."""


@dataclass(frozen=True, eq=False)
class SpoolFrfSpec:
    """Several shafts: the ``[frf]`` section, a unit load on one shaft's station.

    Attributes
    ----------
    speeds_rad_s, frequencies_hz : (P,), (F,) arrays
        Reference speeds [rad/s] and excitation frequencies [Hz].
    shaft : str
        The shaft the unit load is on.
    input_station : int
        Its station (numbered on ``shaft``).
    input_coordinate : str
        ``u``, ``v`` (unit force) or ``phi_x``, ``phi_y`` (unit moment).
    stations : tuple of (str, int)
        The ``(shaft, station)`` outputs (default every station of every shaft).
    """

    speeds_rad_s: np.ndarray
    frequencies_hz: np.ndarray
    shaft: str
    input_station: int
    input_coordinate: str
    stations: tuple[tuple[str, int], ...]


@dataclass(frozen=True, eq=False)
class ModelFile:
    """A loaded model file: the rotor and what to compute.

    ``excitations`` holds the ``[[unbalance]]`` tables as one :class:`~bladeshaft.response.
    Excitation` (first), then the ``[[harmonic_load]]`` tables grouped by order or
    frequency; ``response`` is set whenever there is an excitation. ``disk_fe_params`` has
    one entry per disk of the rotor (``Rotor.disks``; the single-station disk): its FE
    parameters, or ``None`` for a disk read from a file or a rigid one.
    """

    path: Path
    rotor: Rotor  # a CoupledRotor for a model of [[shaft]] tables (several shafts)
    analysis: Analysis
    stiffness_sweep: StiffnessSweepSpec | None = None
    convergence: ConvergenceSpec | None = None
    interference: InterferenceSpec | None = None
    fe_params: object | None = None  # bladeshaft.fe.BladedDiskParams of a generated disk
    mode_shapes: ModeShapesSpec | None = None
    fe_cache: object | None = None  # bladeshaft.cache.ArrayCache of its FE products
    excitations: tuple[Excitation, ...] = ()
    response: ResponseSpec | None = None
    frf: FrfSpec | None = None
    disk_fe_params: tuple[object | None, ...] = ()
    spool_response: SpoolResponseSpec | None = None  # several shafts' [[unbalance]]
    spool_frf: SpoolFrfSpec | None = None  # several shafts' [frf]
    torsional_axial_loads: tuple[tuple[TorsionalAxialLoad, ...], ...] = ()
    """``[[harmonic_load]]`` tables of direction ``"axial"`` / ``"torsion"`` (``analysis.
    motion`` not lateral), grouped by order or fixed frequency like the lateral ones; the
    lateral ``excitations`` never hold them (:func:`_torsional_axial_loads`)."""
    torsional_axial_speeds_rad_s: np.ndarray | None = None
    """Their response's speeds: ``[response] speeds_*``, else ``analysis.speeds_*``."""
    torsional_axial_refine: bool = True
    """``[response] refine``: add speeds that resolve each peak of their response."""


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


def _speeds(table: dict, section: str, *, key: str = "speeds", required: bool = True):
    """``KEY_rad_s`` or ``KEY_rpm`` (exactly one) of ``table`` in rad/s, or ``None``."""
    rad, rpm = f"{key}_rad_s", f"{key}_rpm"
    given = [k for k in (rad, rpm) if k in table]
    if len(given) == 2:
        raise ModelError(f"give {section}.{rad} or {section}.{rpm}, not both")
    if not given:
        if required:
            raise ModelError(f"{section}.{rad} (or {section}.{rpm}) is required")
        return None
    values = _values(table[given[0]], f"{section}.{given[0]}", log=False)
    check_speeds(values, name=f"{section}.{given[0]}",
                 unit="rpm" if given[0] == rpm else "rad/s")
    return values * RAD_S_PER_RPM if given[0] == rpm else values


_SPEED_SECTIONS = ("analysis", "response", "frf", "stiffness_sweep", "interference",
                   "mode_shapes")
"""The sections whose ``speeds_rad_s`` / ``speeds_rpm`` are spin speeds (several shafts:
the reference speed each spool's ``speed_ratio`` multiplies)."""


def _check_speeds_first(doc: dict, spools: list[dict] | None = None) -> None:
    """Every section's speeds bounded (:func:`bladeshaft.limits.check_speeds`) up front.

    Before the rotor is built (an FE disk build takes minutes): a speed past
    :data:`~bladeshaft.limits.MAX_SPEED_RAD_S` is refused at once, as is, with ``spools``
    (the ``[[shaft]]`` tables, their ratios checked), a spool's ``|speed_ratio|`` times a
    reference speed past it. The sections are parsed again, in order, later.
    """
    for section in _SPEED_SECTIONS:
        table = doc.get(section)
        if not isinstance(table, dict):
            continue  # not a table: its own parser names it
        values = _speeds(table, section, required=section == "analysis")
        if values is None:
            continue
        key = "speeds_rpm" if "speeds_rpm" in table else "speeds_rad_s"
        given = values / RAD_S_PER_RPM if key == "speeds_rpm" else values
        for i, spool in enumerate(spools or ()):
            ratio = float(spool.get("speed_ratio", 1.0))
            check_speeds(given, name=f"{section}.{key}", unit=key.partition("_")[2]
                         .replace("rad_s", "rad/s"), ratio=ratio,
                         why=f"[[shaft]] #{i + 1} ({spool['name']!r}).speed_ratio = {ratio:g} "
                             "times")


def _int_list(value, name: str, *, minimum: int, maximum: int | None = None) -> tuple[int, ...]:
    if not isinstance(value, list):
        raise ModelError(f"{name} must be a list of integers; got {value!r}")
    return tuple(as_int(v, name=f"{name}[{i}]", minimum=minimum, maximum=maximum)
                 for i, v in enumerate(value))


# -- one parser per table ----------------------------------------------------------------
def _disk(table, base_dir: Path, log: Callable[[str], None] | None,
          cache_dir: Path | None, progress=None, *,
          nd0_out: list | None = None) -> tuple[BladedDisk, object | None]:
    """``[disk]``: a disk.npz file, or the built-in FE generator (with its sub-tables).

    ``nd0_out``: an ANSYS ``.rst`` disk also reads its ND = 0 set, from the same reading
    of the file, and appends it there.
    """
    if not isinstance(table, dict):
        raise ModelError("[disk] must be a table")
    options = {}
    if "damping_ratio" in table:
        check_disk_damping(table["damping_ratio"], name="disk.damping_ratio")
        options["damping_ratio"] = table["damping_ratio"]
    if "cyclic_tolerance" in table:
        options["cyclic_tolerance"] = as_float(table["cyclic_tolerance"],
                                               name="disk.cyclic_tolerance")
    if "generator" in table:
        if table["generator"] != "fe":
            raise ModelError(f"disk.generator must be 'fe'; got {table['generator']!r}")
        if "modes" in table:
            raise ModelError("give either disk.modes (a file) or disk.generator, not both")
        return generated_disk(table, log=log, cache_dir=cache_dir, progress=progress, **options)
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
        if nd0_out is None:
            disk = load_disk_rst(path, **options, **imported)
        else:
            from .ansys_rst import load_disk_rst_nd0

            disk, modes0 = load_disk_rst_nd0(path, **options, **imported)
            nd0_out.append(modes0)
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
        length = as_float(_required(table, "length", "shaft"), name="shaft.length",
                          positive=True)
        check_cantilever_length(length)  # before EI / length^3 is formed
        return Shaft.cantilever(as_float(_required(table, "EI", "shaft"), name="shaft.EI",
                                         positive=True),
                                length, damping=damping, **extras)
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


def _operating_range(table: dict) -> tuple[float, float] | None:
    keys = [k for k in ("operating_range_rad_s", "operating_range_rpm") if k in table]
    if not keys:
        return None
    if len(keys) == 2:
        raise ModelError("give analysis.operating_range_rad_s or analysis.operating_range_rpm, "
                         "not both")
    key, value = keys[0], table[keys[0]]
    if not isinstance(value, list) or len(value) != 2:
        raise ModelError(f"analysis.{key} must be [low, high]; got {value!r}")
    low, high = (as_float(v, name=f"analysis.{key}", nonnegative=True) for v in value)
    if not low < high:
        raise ModelError(f"analysis.{key} must be [low, high] with 0 <= low < high; got "
                         f"{value!r}")
    check_speeds([low, high], name=f"analysis.{key}", unit="rpm" if key.endswith("_rpm")
                 else "rad/s")
    if key.endswith("_rpm"):
        low, high = low * RAD_S_PER_RPM, high * RAD_S_PER_RPM
    return low, high


def _fixed_frequencies(table: dict, motion: str) -> tuple[float, ...]:
    """``analysis.fixed_frequencies_hz``: positive, finite frequencies [Hz] (default none).

    Lines of the torsional/axial family only: with ``motion = "lateral"`` the key is
    refused by name (a key silently ignored would let the user believe the lateral
    Campbell diagram was checked against them).
    """
    if "fixed_frequencies_hz" not in table:
        return ()
    value = table["fixed_frequencies_hz"]
    if motion == "lateral":
        raise ModelError("analysis.fixed_frequencies_hz is for the torsional/axial family: "
                         "give analysis.motion = 'torsional_axial' or 'all' (the lateral "
                         "family's excitations are the engine orders)")
    if not isinstance(value, list):
        raise ModelError(f"analysis.fixed_frequencies_hz must be a list of frequencies [Hz] "
                         f"> 0, e.g. [100.0]; got {value!r}")
    if len(value) > MAX_FIXED_FREQUENCIES:
        raise ModelError(f"analysis.fixed_frequencies_hz lists {len(value)} frequencies; at "
                         f"most {MAX_FIXED_FREQUENCIES}")
    out = tuple(as_float(f, name=f"analysis.fixed_frequencies_hz[{i}]", positive=True)
                for i, f in enumerate(value))
    if len(set(out)) != len(out):
        raise ModelError(f"analysis.fixed_frequencies_hz lists a frequency twice: {value!r}")
    return out


def _analysis(table, rotor: Rotor) -> Analysis:
    """``[analysis]``: the Campbell sweep, the physics switches and the resonances."""
    cap = table.get("max_frequency_hz")
    analysis = Analysis(
        speeds_rad_s=_speeds(table, "analysis"),
        frame=as_choice(table.get("frame", "fixed"), name="analysis.frame", choices=FRAMES),
        coriolis=as_bool(table.get("coriolis", True), name="analysis.coriolis"),
        centrifugal_stiffening=as_bool(table.get("centrifugal_stiffening", True),
                                       name="analysis.centrifugal_stiffening"),
        stiffening_source=as_choice(table.get("stiffening_source", "auto"),
                                    name="analysis.stiffening_source",
                                    choices=STIFFENING_SOURCES),
        engine_orders=_engine_orders(table.get("engine_orders", 6)),
        operating_range_rad_s=_operating_range(table),
        max_frequency_hz=None if cap is None else as_float(cap, name="analysis.max_frequency_hz",
                                                           positive=True),
        n_modes=(None if "n_modes" not in table else
                 as_int(table["n_modes"], name="analysis.n_modes", minimum=1)),
        solver=as_choice(table.get("solver", "auto"), name="analysis.solver", choices=SOLVERS),
        bearing_frequency=as_choice(table.get("bearing_frequency", "matched"),
                                    name="analysis.bearing_frequency",
                                    choices=BEARING_FREQUENCIES),
        motion=as_choice(table.get("motion", "lateral"), name="analysis.motion",
                         choices=MOTIONS),
    )
    if "fixed_frequencies_hz" in table:
        analysis = replace(analysis, fixed_frequencies_hz=_fixed_frequencies(
            table, analysis.motion))
    if analysis.frame == "rotating" and rotor.has_shaft_coordinates:
        raise ModelError("analysis.frame = 'rotating' needs shaft.kind = 'rigid'")
    negative = np.flatnonzero(analysis.speeds_rad_s < 0)
    if negative.size:  # as [response] refuses them: one sense of spin, about +Z
        i = int(negative[0])
        raise ModelError(f"analysis.speeds_rad_s must be >= 0 (the spin is about +Z, as in "
                         f"[response]); entry {i} is {analysis.speeds_rad_s[i]:g} rad/s")
    return analysis


def _stiffness_sweep(table, rotor: Rotor, analysis: Analysis) -> StiffnessSweepSpec:
    """``[stiffness_sweep]``: frequencies against a factor on the shaft stiffness."""
    if not rotor.has_shaft_coordinates:
        raise ModelError("[stiffness_sweep] needs a flexible shaft (kind 'cantilever' or "
                         "'matrix', or a shaft of stations)")
    speeds = _speeds(table, "stiffness_sweep")
    scale = _values(_required(table, "scale", "stiffness_sweep"), "stiffness_sweep.scale",
                    log=True)
    if np.any(scale <= 0):
        raise ModelError("stiffness_sweep.scale values must be > 0")
    most = max((d.n_modes for _, _, d in rotor.flexible_disks), default=0)
    n_modes = _int_list(table.get("n_modes", [most]), "stiffness_sweep.n_modes",
                        minimum=0, maximum=most)
    coriolis = table.get("coriolis", [analysis.coriolis])
    if not isinstance(coriolis, list):
        raise ModelError(f"stiffness_sweep.coriolis must be a list of true/false; got "
                         f"{coriolis!r}")
    coriolis = tuple(as_bool(c, name="stiffness_sweep.coriolis") for c in coriolis)
    return StiffnessSweepSpec(tuple(float(s) for s in speeds), scale, n_modes, coriolis)


def _convergence(table, rotor: Rotor, fe_params) -> ConvergenceSpec:
    """``[convergence]``: rotating frequencies against pairs kept, and strip breakdowns."""
    rotor.bladed_disk("[convergence]")  # exactly one bladed disk with modes
    keys = [k for k in ("speed_rad_s", "speed_rpm") if k in table]
    if len(keys) != 1:
        raise ModelError("give convergence.speed_rad_s or convergence.speed_rpm (exactly one)")
    speed = as_float(table[keys[0]], name=f"convergence.{keys[0]}", nonnegative=True)
    check_speeds(speed, name=f"convergence.{keys[0]}",
                 unit="rpm" if keys[0] == "speed_rpm" else "rad/s")
    if keys[0] == "speed_rpm":
        speed *= RAD_S_PER_RPM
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
    speeds = _speeds(table, "interference")
    n = as_int(table.get("n_modes", 4), name="interference.n_modes", minimum=1)
    return InterferenceSpec(tuple(float(v) for v in speeds), n)


# -- whole rotors: [shaft] kind = "beam" / "matrices" / "elements", [[bearing]], [[disk]] --
def _materials(tables) -> dict[str, Material]:
    """``[[material]]``: named materials, by name, for ``[shaft] material`` keys."""
    out = {}
    for i, table in enumerate(_array_of_tables(tables, "material")):
        label = f"[[material]] #{i + 1}"
        unknown = sorted(set(table) - _SECTIONS["material"])
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label}; allowed: "
                             f"{sorted(_SECTIONS['material'])}")
        name = _required(table, "name", label)
        if not isinstance(name, str):
            raise ModelError(f"{label}.name must be a string; got {name!r}")
        if name in out:
            raise ModelError(f"{label}: the material name {name!r} is given twice; each "
                             "[[material]] needs its own")
        given = [k for k in ("shear_modulus_pa", "poisson_ratio") if k in table]
        if len(given) != 1:
            raise ModelError(f"{label} ({name!r}): give shear_modulus_pa [Pa] or "
                             f"poisson_ratio, exactly one; got {given or 'neither'}")
        try:
            out[name] = Material(name, _required(table, "youngs_modulus_pa", label),
                                 _required(table, "density_kg_m3", label),
                                 **{given[0]: table[given[0]]})
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
    return out


def _material(name, key: str, materials: dict[str, Material]) -> Material:
    if not isinstance(name, str):
        raise ModelError(f"{key} must name a [[material]] (a string); got {name!r}")
    if name not in materials:
        known = sorted(materials) or "none: add [[material]] tables"
        raise ModelError(f"{key} = {name!r} is not a [[material]] name; known: {known}")
    return materials[name]


def _station_shaft(table: dict, base_dir: Path,
                   materials: dict[str, Material]) -> BeamShaft | ElementShaft | MatrixShaft:
    """``[shaft]`` of a whole rotor: beam elements, a shaft line of elements, or matrices."""
    kind = table["kind"]
    if kind == "matrices":
        wrong = sorted(set(table) - {"kind", "file", "rayleigh_damping"})
        if wrong:
            raise ModelError(f"shaft key(s) {wrong} do not apply to kind = 'matrices'; "
                             "allowed: ['file', 'kind', 'rayleigh_damping']")
        if not isinstance(table.get("file"), str):
            raise ModelError("shaft.file must name the shaft .npz file (relative to the TOML "
                             "file) for kind = 'matrices'")
        return load_shaft_npz(base_dir / table["file"])
    if kind == "elements":
        return _element_shaft(table, materials)
    wrong = sorted(set(table) - _BEAM_KEYS)
    if wrong:
        raise ModelError(f"shaft key(s) {wrong} do not apply to kind = 'beam'; allowed: "
                         f"{sorted(_BEAM_KEYS)}")
    if "material" in table:  # a [[material]] instead of the three numbers
        both = [k for k in _BEAM_MATERIAL_KEYS if k in table]
        if both:
            raise ModelError(f"shaft.material names the material; shaft key(s) {both} would "
                             "give it again (give one or the other)")
        mat = _material(table["material"], "shaft.material", materials)
        moduli = {"youngs_modulus_pa": mat.youngs_modulus_pa,
                  "shear_modulus_pa": mat.shear_modulus_pa, "density_kg_m3": mat.density_kg_m3}
    else:
        moduli = {key: _required(table, key, "shaft") for key in _BEAM_MATERIAL_KEYS}
    values = {key: _required(table, key, "shaft") for key in ("positions_m", "outer_diameter_m")}
    check_beam_geometry(values["positions_m"], values["outer_diameter_m"],
                        table.get("inner_diameter_m", 0.0))
    return BeamShaft(**values, **moduli, inner_diameter_m=table.get("inner_diameter_m", 0.0),
                     shear=as_bool(table.get("shear", True), name="shaft.shear"))


def _column(table: dict, key: str, n_elements: int, *, default=None) -> list:
    """One value per element: a list of ``n_elements``, or one value for all."""
    value = table.get(key, default)
    if isinstance(value, list):
        if len(value) != n_elements:
            raise ModelError(f"shaft.{key} lists {len(value)} value(s); the shaft has "
                             f"{n_elements} element(s) (one per entry of shaft.span, or per "
                             "span): give one value per element, or one value for all")
        return value
    return [value] * n_elements


def _element_shaft(table: dict, materials: dict[str, Material]) -> ElementShaft:
    """``[shaft] kind = "elements"``: per-element columns on the stations."""
    wrong = sorted(set(table) - _ELEMENT_KEYS)
    if wrong:
        raise ModelError(f"shaft key(s) {wrong} do not apply to kind = 'elements'; allowed: "
                         f"{sorted(_ELEMENT_KEYS)} (the materials are [[material]] tables)")
    positions = as_increasing(_required(table, "positions_m", "shaft"),
                              name="shaft.positions_m", min_size=2)
    n_spans = positions.size - 1
    if "span" in table:
        spans = _int_list(table["span"], "shaft.span", minimum=0, maximum=n_spans - 1)
        if not spans:
            raise ModelError("shaft.span must list at least one element's span")
    else:
        spans = tuple(range(n_spans))  # one element on each span
    ne = len(spans)
    names = _column(table, "material", ne, default=_required(table, "material", "shaft"))
    outer = _column(table, "outer_diameter_m", ne,
                    default=_required(table, "outer_diameter_m", "shaft"))
    inner = _column(table, "inner_diameter_m", ne, default=0.0)
    outer_right = _column(table, "outer_diameter_right_m", ne)
    inner_right = _column(table, "inner_diameter_right_m", ne)
    elements = []
    for i, span in enumerate(spans):
        where = f"shaft element {i} (span {span})"
        mat = _material(names[i], f"shaft.material (element {i})" if isinstance(
            table["material"], list) else "shaft.material", materials)
        try:
            elements.append(ShaftElement(span, mat, outer[i], inner[i], outer_right[i],
                                         inner_right[i]))
        except ModelError as exc:
            raise ModelError(f"{where}: {str(exc).removeprefix('shaft element: ')}") from None
    return ElementShaft(positions, elements,
                        shear=as_bool(table.get("shear", True), name="shaft.shear"),
                        rotary_inertia=as_bool(table.get("rotary_inertia", True),
                                               name="shaft.rotary_inertia"),
                        gyroscopic=as_bool(table.get("gyroscopic", True),
                                           name="shaft.gyroscopic"))
def _rotor_rayleigh(doc: dict) -> RotorRayleighDamping | None:
    """``[rotor] rayleigh_damping = {alpha_1_s, beta_s}``: the rotor's Rayleigh damping.

    ``alpha M + beta K`` of the whole rotor but its bearings, stationary (ROSS's
    rotor-level damping, :class:`~bladeshaft.shaft.RotorRayleighDamping`).
    """
    table = doc.get("rotor", {})
    if "rayleigh_damping" not in table:
        return None
    value = table["rayleigh_damping"]
    if not isinstance(value, dict):
        raise ModelError("rotor.rayleigh_damping must be a table {alpha_1_s, beta_s}")
    unknown = sorted(set(value) - _ROTOR_RAYLEIGH_KEYS)
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in rotor.rayleigh_damping; allowed: "
                         f"{sorted(_ROTOR_RAYLEIGH_KEYS)} (it is stationary: no frame)")
    return RotorRayleighDamping(value.get("alpha_1_s", 0.0), value.get("beta_s", 0.0))


def _ross_rotor(doc: dict, path: Path, log, cache, progress):
    """``[shaft] kind = "ross"``: the rotor of a ROSS file, its disks replaced or added to.

    ``[[disk]]`` tables with ``replaces = "<ROSS disk tag>"`` put their disk on that ROSS
    disk's station instead of it (the rigid disk is dropped: the bladed disk brings its own
    inertia, its rigid-body mass and inertias, in its hub block; named as the ROSS disk
    unless ``name`` is given); the others (with ``station``) are added. ``[[bearing]]``
    tables add to the file's bearings and seals.
    """
    from .ross_file import read_ross_parts

    table = doc["shaft"]
    wrong = sorted(set(table) - {"kind", "file"})
    if wrong:
        raise ModelError(f"shaft key(s) {wrong} do not apply to kind = 'ross' (the file holds "
                         "the shaft, its damping included); allowed: ['file', 'kind']")
    if not isinstance(table.get("file"), str):
        raise ModelError("shaft.file must name the ROSS rotor file (.toml or .json, relative "
                         "to the model file) for kind = 'ross'")
    try:
        parts = read_ross_parts(path.parent / table["file"])
    except ModelError as exc:
        raise ModelError(f"shaft.file: {exc}") from None
    ross = parts.rotor
    _warn_ross_thrust(ross, doc, path)
    tags = {}
    for i, (tag, d) in enumerate(zip(parts.disk_tags, ross.disks, strict=True)):
        tags[tag] = tags[d.name] = i
    tables, replaced = [], {}
    for i, t in enumerate(_array_of_tables(doc.get("disk", []), "disk")):
        label = f"[[disk]] #{i + 1}"
        if "replaces" not in t:
            tables.append(t)
            continue
        target = t["replaces"]
        if "station" in t:
            raise ModelError(f"{label}: give replaces (a ROSS disk's tag) or station, not both:"
                             " a disk that replaces one takes its station")
        if not isinstance(target, str) or target not in tags:
            raise ModelError(f"{label}: replaces must be the tag of a disk of the ROSS file, "
                             f"one of {list(parts.disk_tags)}; got {target!r}")
        index = tags[target]
        if index in replaced:
            raise ModelError(f"{label}: the ROSS disk {parts.disk_tags[index]!r} is replaced "
                             f"twice (also by [[disk]] #{replaced[index] + 1})")
        replaced[index] = i
        old = ross.disks[index]
        tables.append({**{k: v for k, v in t.items() if k != "replaces"},
                       "station": old.station, "name": t.get("name", old.name)})
    n = ross.n_stations
    added, added_params = _station_disks(tables, n, path.parent, log, cache, progress,
                                         nd0=_motion(doc) != "lateral")
    kept = tuple(d for i, d in enumerate(ross.disks) if i not in replaced)
    damping = ross.rayleigh_damping
    extra = _rotor_rayleigh(doc)
    if extra is not None:
        if damping is not None:
            raise ModelError("rotor.rayleigh_damping: the ROSS file gives the rotor's alpha, "
                             "beta already; change them there (or remove this key)")
        damping = extra
    rotor = Rotor(shaft=ross.shaft, bearings=ross.bearings + _bearings(doc.get("bearing", []), n),
                  disks=kept + added, shaft_damping=ross.shaft_damping, rayleigh_damping=damping,
                  torsional_couplings=_torsional_couplings(doc.get("torsional_coupling", []),
                                                           n))
    check_rotor_scales(rotor, whole=True)
    return rotor, (None,) * len(kept) + added_params, [{}] * len(kept) + tables


def _rayleigh(table: dict) -> RayleighDamping | None:
    """``[shaft.rayleigh_damping]``: ``alpha M_s + beta K_s``, rotating or stationary."""
    if "rayleigh_damping" not in table:
        return None
    value = table["rayleigh_damping"]
    if not isinstance(value, dict):
        raise ModelError("shaft.rayleigh_damping must be a table {alpha_1_s, beta_s, frame}")
    unknown = sorted(set(value) - _RAYLEIGH_KEYS)
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in [shaft.rayleigh_damping]; allowed: "
                         f"{sorted(_RAYLEIGH_KEYS)}")
    frame = as_choice(value.get("frame", "rotating"), name="shaft.rayleigh_damping.frame",
                      choices=SHAFT_DAMPING_FRAMES)
    return RayleighDamping(value.get("alpha_1_s", 0.0), value.get("beta_s", 0.0), frame)


def _array_of_tables(value, section: str) -> list[dict]:
    if isinstance(value, dict):
        raise ModelError(f"[{section}] must be an array of tables, written [[{section}]] (one "
                         "per item)")
    if not isinstance(value, list) or not all(isinstance(t, dict) for t in value):
        raise ModelError(f"[[{section}]] must be an array of tables")
    return value


def _station(table: dict, label: str, n_stations: int) -> int:
    if "station" not in table:
        raise ModelError(f"{label}: station is required (a 0-based station index)")
    return as_int(table["station"], name=f"{label}.station", minimum=0,
                  maximum=n_stations - 1)


def _bearings(tables, n_stations: int, numbers=None) -> tuple[Bearing, ...]:
    """``[[bearing]]``: constant or tabulated 2 x 2 stiffness, damping and mass, or a clamp.

    Tables against speed (``speeds_rad_s``), whirl frequency (``frequencies_rad_s``) or
    both (arrays of arrays, one row per speed); ``interpolation`` and ``outside`` as
    :class:`~bladeshaft.shaft.Bearing`.
    """
    out = []
    for i, table in enumerate(_array_of_tables(tables, "bearing")):
        # numbers: the tables' own numbers in the file (a spool's tables among all)
        label = f"[[bearing]] #{i + 1 if numbers is None else numbers[i]}"
        unknown = sorted(set(table) - _SECTIONS["bearing"])
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label}; allowed: "
                             f"{sorted(_SECTIONS['bearing'])}")
        station = _station(table, label, n_stations)
        kwargs = {k: table[k] for k in (*ALL_COEFFICIENTS, "speeds_rad_s",
                                        "frequencies_rad_s", "interpolation", "outside")
                  if k in table}
        for key in AXIAL_TORSIONAL_COEFFICIENTS:  # constants: a thrust/torsional restraint
            if key in table:  # >= 0: a negative restraint to ground is no bearing's
                kwargs[key] = as_float(table[key], name=f"{label}.{key}", nonnegative=True)
        try:
            out.append(Bearing(station, **kwargs,
                               clamped=as_bool(table.get("clamped", False),
                                               name=f"{label}.clamped"),
                               name=table.get("name")))
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
    return tuple(out)


def _station_disk_table(table: dict, label: str, n_stations: int) -> tuple[int, str]:
    """The station and kind (``"rigid"``, ``"modes"``, ``"fe"``) of a ``[[disk]]`` table."""
    station = _station(table, label, n_stations)
    rigid = sorted(set(table) & (_RIGID_DISK_KEYS - {"station", "name"}))
    flexible = sorted(set(table) & {"modes", "generator"})
    if rigid and flexible:
        raise ModelError(f"{label}: give either a flexible disk ({' / '.join(flexible)}) or a "
                         f"rigid one ({', '.join(rigid)}), not both")
    if rigid:
        unknown = sorted(set(table) - _RIGID_DISK_KEYS)
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label} (a rigid disk); allowed: "
                             f"{sorted(_RIGID_DISK_KEYS)}")
        if "mass" not in table:
            raise ModelError(f"{label}: mass is required for a rigid disk (kg)")
        return station, "rigid"
    if not flexible:
        raise ModelError(f"{label} needs modes = \"disk.npz\" or generator = \"fe\" (a bladed "
                         "disk), or mass, polar_inertia, diametral_inertia (a rigid disk)")
    if "generator" in table:
        from .generated_disk import _KEYS

        unknown = sorted(set(table) - _KEYS - {"station", "name"})
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label} (generator = 'fe'); "
                             f"allowed: {sorted(_KEYS | {'station', 'name'})}")
        return station, "fe"
    unknown = sorted(set(table) - _SECTIONS["disk"] - {"station", "name"})
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in {label}; allowed: "
                         f"{sorted(_SECTIONS['disk'] | {'station', 'name'})}")
    return station, "modes"


def _station_disks(tables, n_stations: int, base_dir: Path, log, cache_dir: Path | None,
                   progress=None, numbers=None, *, nd0: bool = False):
    """``[[disk]]``: every table checked first, then the disks built (FE ones last).

    ``numbers``: the tables' own numbers in the file (a spool's tables among all).
    ``nd0``: a flexible disk also gets its ND = 0 set (``analysis.motion`` not lateral;
    :func:`_nd0_of`).
    """
    tables = _array_of_tables(tables, "disk")
    numbers = list(range(1, len(tables) + 1)) if numbers is None else list(numbers)
    kinds = [_station_disk_table(t, f"[[disk]] #{numbers[i]}", n_stations)
             for i, t in enumerate(tables)]
    disks, params = [], []
    for i, (table, (station, kind)) in enumerate(zip(tables, kinds, strict=True)):
        label = f"[[disk]] #{numbers[i]}"
        try:
            if kind == "rigid":
                disks.append(RigidDisk(station, as_float(table["mass"], name=f"{label}.mass",
                                                         nonnegative=True),
                                       *(as_float(table.get(k, 0.0), name=f"{label}.{k}",
                                                  nonnegative=True)
                                         for k in ("polar_inertia", "diametral_inertia")),
                                       name=table.get("name")))
                params.append(None)
                continue
            rest = {k: v for k, v in table.items() if k not in ("station", "name")}
            ansys = (kind == "modes" and isinstance(table.get("modes"), str)
                     and Path(table["modes"]).suffix.lower() == ".rst")
            if nd0 and kind != "fe" and not ansys:  # a disk.npz without its set: refused
                modes0 = _nd0_of(table, kind, base_dir)
            read0 = [] if nd0 and ansys else None
            disk, fe_params = _disk(rest, base_dir, log, cache_dir, progress, nd0_out=read0)
            if nd0 and ansys:
                modes0 = read0[0]
            if nd0 and kind == "fe":
                modes0 = _generated_nd0(rest, disk, log, cache_dir)
            disks.append(MountedDisk(station, disk, name=table.get("name"),
                                     nd0=modes0 if nd0 else None))
            params.append(fe_params)
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
    return tuple(disks), tuple(params)


def _generated_nd0(table: dict, disk, log, cache_dir: Path | None):
    """An FE-generated ``[[disk]]``'s ND = 0 set (``nd0_n_modes`` of them, cached)."""
    from .generated_disk import generated_nd0

    return generated_nd0(table, disk, log=log, cache_dir=cache_dir)


def _nd0_of(table: dict, kind: str, base_dir: Path):
    """A flexible ``[[disk]]``'s ND = 0 set, from the ``nd0_*`` arrays of its ``disk.npz``.

    Every ND = 0 mode the file holds (``n_modes`` truncates the lateral set only). An
    FE-generated disk builds its own (:func:`_generated_nd0`), an ANSYS ``.rst`` disk reads
    its harmonic-index-0 sets (:func:`_disk` with ``nd0_out``).
    """
    path = base_dir / table["modes"]
    try:
        return load_disk_nd0(path)
    except ModelError as exc:
        raise ModelError(f"modes: {exc} (analysis.motion is not 'lateral': a flexible disk "
                         "needs the nd0_frequency_hz and nd0_modes arrays in its disk.npz)"
                         ) from None


def _torsional_couplings(tables, n_stations: int) -> tuple[TorsionalCoupling, ...]:
    """``[[torsional_coupling]]``: a torsional spring/damper between two stations' twists."""
    out = []
    for i, table in enumerate(_array_of_tables(tables, "torsional_coupling")):
        label = f"[[torsional_coupling]] #{i + 1}"
        unknown = sorted(set(table) - _SECTIONS["torsional_coupling"])
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label}; allowed: "
                             f"{sorted(_SECTIONS['torsional_coupling'])}")
        for key in ("station_a", "station_b", "stiffness_n_m_rad"):
            if key not in table:
                raise ModelError(f"{label}: {key} is required"
                                 + (" (a 0-based station index)" if key != "stiffness_n_m_rad"
                                    else " (the torsional stiffness, N m/rad)"))
        stations = [as_int(table[k], name=f"{label}.{k}", minimum=0, maximum=n_stations - 1)
                    for k in ("station_a", "station_b")]
        stiffness = as_float(table["stiffness_n_m_rad"], name=f"{label}.stiffness_n_m_rad",
                             nonnegative=True)
        damping = as_float(table.get("damping_n_m_s_rad", 0.0),
                           name=f"{label}.damping_n_m_s_rad", nonnegative=True)
        try:  # the checks of the coupling itself (two stations, its name)
            out.append(TorsionalCoupling(*stations, stiffness, damping, name=table.get("name")))
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
    return tuple(out)


def _motion(doc: dict) -> str:
    """``analysis.motion``: ``"lateral"`` (default), ``"torsional_axial"`` or ``"all"``."""
    table = doc.get("analysis")
    value = table.get("motion", "lateral") if isinstance(table, dict) else "lateral"
    return as_choice(value, name="analysis.motion", choices=MOTIONS)


def _check_torsional_axial(rotor: Rotor, motion: str) -> int | None:
    """With ``motion`` not lateral: the rotor's axial/torsional model must assemble.

    A shaft of elements, every flexible disk's ND = 0 set, every coordinate with mass:
    checked at load rather than deep in a sweep. Returns the family's order (its number
    of coordinates after clamps, which is its number of curves); ``None`` for the lateral
    motion.
    """
    from ..torsional_axial import assemble_torsional_axial

    if motion == "lateral":
        return None
    try:
        return len(assemble_torsional_axial(rotor, 0.0).coordinates)
    except ModelError as exc:
        raise ModelError(f"analysis.motion = {motion!r}: {exc}") from None


def _check_n_modes(rotor: Rotor, analysis: Analysis, family_order: int | None) -> None:
    """``analysis.n_modes`` against the order of the family (or families) it reports.

    ``"lateral"`` and ``"all"``: at most the lateral order (the lateral family reports its
    lowest ``n_modes``; with ``"all"`` the torsional/axial family reports all its curves
    when it has fewer). ``"torsional_axial"``: at most that family's order
    (``family_order``, :attr:`bladeshaft.torsional_axial.TorsionalAxialSweep.n_modes`: two
    per unclamped station plus the flexible disks' ND = 0 modes), the lateral order
    meaning nothing to a run that solves no lateral family.
    """
    n = analysis.n_modes
    if n is None:
        return
    if analysis.motion == "torsional_axial":
        if n > family_order:
            raise ModelError(f"analysis.n_modes must be <= the torsional/axial family's "
                             f"{family_order} modes (motion = 'torsional_axial': two per "
                             f"unclamped station plus the flexible disks' ND = 0 modes); got "
                             f"{n}")
        return
    if n > rotor.n_dof:
        raise ModelError(f"analysis.n_modes must be <= the rotor's {rotor.n_dof} modes; got "
                         f"{n}")


def _refuse_lateral_torsion(doc: dict, path: Path) -> None:
    """``analysis.motion = "lateral"``: the axial/torsional keys refused by name.

    The lateral model never sees a ``[[torsional_coupling]]`` or a ``[[bearing]]``'s
    ``kzz``, ``czz`` or torsional restraint (they act on ``w`` and ``theta_z`` only); given
    with the lateral motion they were ignored in silence, and can mean nothing else than
    that the axial/torsional model was meant. (A ROSS file's own ``kzz``, ``czz`` are the
    peer's model, not a key of this file: :func:`_ross_rotor` warns of them.)
    """
    if _motion(doc) != "lateral":
        return
    why = ("act on the axial and torsional motion only, which analysis.motion = 'lateral' "
           "(the default) does not solve: set analysis.motion = 'torsional_axial' (or "
           "'all'), or remove them")
    if "torsional_coupling" in doc:
        raise ModelError(f"{path}: [[torsional_coupling]] tables {why}")
    tables = doc.get("bearing", [])
    for i, t in enumerate(tables if isinstance(tables, list) else []):
        given = [k for k in AXIAL_TORSIONAL_COEFFICIENTS if isinstance(t, dict) and k in t]
        if given:
            raise ModelError(f"{path}: [[bearing]] #{i + 1}: {given} {why}")


def _warn_ross_thrust(rotor: Rotor, doc: dict, path: Path) -> None:
    """A ROSS file's bearings with ``kzz``/``czz`` under the lateral motion: a warning.

    Unlike a key of the model file (refused: :func:`_refuse_lateral_torsion`) they belong to
    the peer's six-DOF model, which the lateral analysis of the same file rightly leaves
    out; the warning says they are unused here.
    """
    if _motion(doc) != "lateral":
        return
    unused = [f"{b.label} ({', '.join(k for k in ('kzz', 'czz') if getattr(b, k))})"
              for b in rotor.bearings if b.kzz or b.czz]
    if unused:
        warnings.warn(f"{path}: shaft.file: the ROSS bearings' thrust coefficients "
                      f"{', '.join(unused)} act on the axial motion only: unused with "
                      "analysis.motion = 'lateral' (set 'torsional_axial' or 'all' to "
                      "solve it)", BladeshaftWarning, stacklevel=4)

LATERAL_ONLY_SECTIONS = ("stiffness_sweep", "convergence", "interference", "mode_shapes",
                         "response", "frf", "unbalance", "harmonic_load")
"""Tables of the lateral family's steps (shaft-stiffness sweeps, the ND = 1 pairs'
convergence, the nodal-diameter interference, lateral mode shapes, the lateral forced
response): refused with ``analysis.motion = "torsional_axial"``, which solves no lateral
family for them to act on."""


def _torsional_only(doc: dict, section: str) -> bool:
    """``section`` serves the axial/torsional forced response only, and so applies to it.

    ``[[harmonic_load]]`` tables that are all of direction ``"axial"``/``"torsion"``, and a
    ``[response]`` holding only what those take (speeds, ``refine``) beside them.
    """
    loads = doc.get("harmonic_load")
    tables = loads if isinstance(loads, list) else []
    # a lateral table is one of direction x or y; one of no valid direction is refused
    # for its direction by _torsional_axial_loads, the more useful message
    lateral = any(not isinstance(t, dict) or t.get("direction", "x") in ("x", "y")
                  for t in tables)
    torsional = any(_is_torsional_axial(t) for t in tables)
    if section == "harmonic_load":
        return bool(tables) and not lateral
    if section == "response":  # its keys checked with the loads (_torsional_axial_response)
        return torsional and not lateral and "unbalance" not in doc
    return False


def _refuse_lateral_sections(doc: dict, motion: str) -> None:
    """With ``motion = "torsional_axial"``: the lateral-only tables refused by name.

    Skipping one silently would leave the user thinking it was computed; with ``"all"``
    they run on the lateral family as before.
    """
    if motion != "torsional_axial":
        return
    given = [s for s in LATERAL_ONLY_SECTIONS if s in doc and not _torsional_only(doc, s)]
    if given:
        tables = ", ".join(f"[[{s}]]" if s in ("unbalance", "harmonic_load") else f"[{s}]"
                           for s in given)
        raise ModelError(f"{tables}: analysis.motion = 'torsional_axial' solves the "
                         "torsional/axial family only, and these act on the lateral one; "
                         "give analysis.motion = 'all' (both families) or remove them")


def _refuse_coupled_torsion(doc: dict, path: Path) -> None:
    """Several shafts (``[[shaft]]`` tables): the axial/torsional keys refused by name."""
    if _motion(doc) != "lateral":
        raise ModelError(f"{path}: analysis.motion = {_motion(doc)!r} with [[shaft]] tables "
                         "(several shafts) is not built yet: the torsional/axial model is of "
                         "one shaft line")
    if "torsional_coupling" in doc:
        raise ModelError(f"{path}: [[torsional_coupling]] tables with [[shaft]] tables "
                         "(several shafts) are not built yet")
    tables = doc.get("bearing", [])
    for i, t in enumerate(tables if isinstance(tables, list) else []):
        given = sorted(set(t) & set(AXIAL_TORSIONAL_COEFFICIENTS)) if isinstance(t, dict) \
            else []
        if given:
            raise ModelError(f"{path}: [[bearing]] #{i + 1}: {given} (thrust/torsional "
                             "restraint) with [[shaft]] tables (several shafts) are not "
                             "built yet")


# -- forced response: [[unbalance]], [[harmonic_load]], [response], [frf] ------------------
def _excitation_station(table: dict, label: str, rotor: Rotor) -> int:
    """The station of an unbalance or load.

    Required on a shaft of stations; on a rotor of one station (the single-station kinds:
    the hub) it may be omitted, and is then 0.
    """
    if rotor.n_stations == 1 and "station" not in table:
        return 0
    return _station(table, label, rotor.n_stations)


_UNBALANCE_SOURCES = ("magnitude_kg_m", "grade_mm_s", "api_4w_n")


def _unbalance_max_speed(table: dict, label: str, analysis: Analysis) -> float:
    """The maximum continuous speed of a standard unbalance: given, else the range's top."""
    keys = [k for k in ("max_speed_rad_s", "max_speed_rpm") if k in table]
    if len(keys) > 1:
        raise ModelError(f"{label}: give max_speed_rad_s or max_speed_rpm, not both")
    if keys:
        value = as_float(table[keys[0]], name=f"{label}.{keys[0]}", positive=True)
        check_speeds(value, name=f"{label}.{keys[0]}",
                     unit="rpm" if keys[0] == "max_speed_rpm" else "rad/s")
        return value * RAD_S_PER_RPM if keys[0] == "max_speed_rpm" else value
    if analysis.operating_range_rad_s is None:
        raise ModelError(f"{label}: give max_speed_rad_s (or max_speed_rpm), the maximum "
                         "continuous speed of the balance grade / API rule, or "
                         "analysis.operating_range_rad_s (its top is taken)")
    return float(analysis.operating_range_rad_s[1])


def _unbalances(tables, rotor: Rotor, analysis: Analysis, numbers=None
                ) -> tuple[Unbalance, ...]:
    """``[[unbalance]]``: ``m e`` and its angle at a station (the hub).

    ``m e`` given, or from an ISO 21940-11 grade or the API ``4 W / N`` rule. ``numbers``:
    the tables' own numbers in the file (a spool's tables among all).
    """
    out = []
    for i, table in enumerate(_array_of_tables(tables, "unbalance")):
        label = f"[[unbalance]] #{i + 1 if numbers is None else numbers[i]}"
        _check_keys(table, "unbalance")
        station = _excitation_station(table, label, rotor)
        given = [k for k in _UNBALANCE_SOURCES if k in table]
        if len(given) != 1:
            raise ModelError(f"{label}: give exactly one of magnitude_kg_m (m e), grade_mm_s "
                             "(ISO 21940-11 balance grade G, with mass_kg) and api_4w_n = true "
                             f"(API 617 4 W / N, with mass_kg); got {given or 'none'}")
        standard = [k for k in ("mass_kg", "max_speed_rad_s", "max_speed_rpm") if k in table]
        try:
            phase = as_float(table.get("phase_rad", 0.0), name=f"{label}.phase_rad")
            if given[0] == "magnitude_kg_m":
                if standard:
                    raise ModelError(f"{standard} belong to grade_mm_s or api_4w_n, not to "
                                     "magnitude_kg_m")
                out.append(Unbalance(
                    as_float(table["magnitude_kg_m"], name=f"{label}.magnitude_kg_m",
                             nonnegative=True), phase, station))
                continue
            mass = _required(table, "mass_kg", label)
            speed = _unbalance_max_speed(table, label, analysis)
            if given[0] == "grade_mm_s":
                out.append(Unbalance.iso_grade(table["grade_mm_s"], mass, speed,
                                               phase_rad=phase, station=station))
            else:
                if as_bool(table["api_4w_n"], name=f"{label}.api_4w_n") is not True:
                    raise ModelError("api_4w_n must be true (or left out)")
                out.append(Unbalance.api(mass, speed, phase_rad=phase, station=station))
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
    return tuple(out)


def _harmonic_loads(tables, rotor: Rotor, numbers=None) -> tuple[Excitation, ...]:
    """``[[harmonic_load]]``, grouped: the loads of one order (or frequency) act together.

    ``numbers``: the tables' own numbers in the file (a spool's tables among all).
    """
    groups: dict[tuple[str, float], list[HarmonicLoad]] = {}
    for i, table in enumerate(_array_of_tables(tables, "harmonic_load")):
        label = f"[[harmonic_load]] #{i + 1 if numbers is None else numbers[i]}"
        _check_keys(table, "harmonic_load")
        station = _excitation_station(table, label, rotor)
        if ("order" in table) == ("frequency_hz" in table):
            raise ModelError(f"{label}: give exactly one of order (times the speed) and "
                             "frequency_hz (fixed)")
        key = (("order", as_float(table["order"], name=f"{label}.order", positive=True))
               if "order" in table else
               ("frequency_hz", as_float(table["frequency_hz"], name=f"{label}.frequency_hz",
                                         nonnegative=True)))
        try:
            load = HarmonicLoad(
                as_choice(_required(table, "direction", label), name=f"{label}.direction",
                          choices=("x", "y")),
                force_n=as_float(table.get("force_n", 0.0), name=f"{label}.force_n"),
                moment_n_m=as_float(table.get("moment_n_m", 0.0), name=f"{label}.moment_n_m"),
                phase_rad=as_float(table.get("phase_rad", 0.0), name=f"{label}.phase_rad"),
                station=station)
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
        if load.force_n == 0.0 and load.moment_n_m == 0.0:
            raise ModelError(f"{label}: give a nonzero force_n (N) or moment_n_m (N m)")
        groups.setdefault(key, []).append(load)
    return tuple(Excitation.harmonic(loads, **{kind: value}) for (kind, value), loads
                 in groups.items())


def _is_torsional_axial(table) -> bool:
    """A ``[[harmonic_load]]`` of direction ``"axial"`` or ``"torsion"`` (issue 18)."""
    return isinstance(table, dict) and table.get("direction") in TORSIONAL_AXIAL_LOAD_DIRECTIONS


def _torsional_axial_loads(tables, rotor: Rotor, analysis: Analysis
                           ) -> tuple[tuple[TorsionalAxialLoad, ...], ...]:
    """``[[harmonic_load]]`` tables of direction ``"axial"`` (``force_n``) or ``"torsion"``.

    An axial force along ``+Z`` on the station's ``w`` or a torque about ``+Z`` on its
    ``theta_z`` (:class:`~bladeshaft.response.TorsionalAxialLoad`), grouped by order or
    fixed frequency: the loads of one line act together. They need ``analysis.motion``
    not lateral (the lateral model has no ``w``, ``theta_z``). ``tables``: every
    ``[[harmonic_load]]`` table, numbered as in the file.
    """
    groups: dict[tuple[str, float], list[TorsionalAxialLoad]] = {}
    for i, table in enumerate(tables):
        if not _is_torsional_axial(table):
            continue
        label = f"[[harmonic_load]] #{i + 1}"
        _check_keys(table, "harmonic_load")
        direction = table["direction"]
        if analysis.motion == "lateral":
            raise ModelError(f"{label}: direction = {direction!r} loads the axial/torsional "
                             "coordinates, which analysis.motion = 'lateral' (the default) "
                             "does not model; set analysis.motion = 'torsional_axial' or "
                             "'all'")
        used, other = (("force_n", "moment_n_m") if direction == "axial"
                       else ("moment_n_m", "force_n"))
        if other in table:
            raise ModelError(f"{label}: direction = {direction!r} takes {used} "
                             f"({'an axial force, N' if direction == 'axial' else 'a torque, N m'}"
                             f"), not {other}")
        station = _excitation_station(table, label, rotor)
        try:
            if station in rotor.clamped_stations:
                raise ModelError(f"station {station} is clamped; a load there is carried by "
                                 "the clamp and moves nothing")
            amplitude = as_float(_required(table, used, label), name=f"{label}.{used}")
            if amplitude == 0.0:
                raise ModelError(f"{used} is 0: a load of zero excites nothing; give it "
                                 "nonzero or remove the table")
            line = {k: table[k] for k in ("order", "frequency_hz") if k in table}
            load = TorsionalAxialLoad(
                station, axial_force_n=amplitude if direction == "axial" else 0.0,
                torque_n_m=amplitude if direction == "torsion" else 0.0,
                phase_rad=as_float(table.get("phase_rad", 0.0), name=f"{label}.phase_rad"),
                **line)
        except ModelError as exc:
            # the core's field names, as the file's keys
            message = str(exc).replace("torsional_axial_load: ", "").replace(
                "torsional_axial_load.", "")
            raise ModelError(f"{label}: {message}") from None
        key = (("order", load.order) if load.order is not None
               else ("frequency_hz", load.frequency_hz))
        groups.setdefault(key, []).append(load)
    return tuple(tuple(loads) for loads in groups.values())


def _station_list(value, name: str, rotor: Rotor) -> tuple[int, ...]:
    out = _int_list(value, name, minimum=0, maximum=rotor.n_stations - 1)
    if not out:
        raise ModelError(f"{name} must list at least one station")
    return out


def _response(table: dict, rotor: Rotor, analysis: Analysis) -> ResponseSpec:
    """``[response]``: speeds, stations, orbits, the crossing table's reference load."""
    reference = None
    if "reference_station" in table:
        reference = as_int(table["reference_station"], name="response.reference_station",
                           minimum=0, maximum=rotor.n_stations - 1)
    speeds = _speeds(table, "response", required=False)
    if speeds is None:
        speeds = analysis.speeds_rad_s
    orbit = _speeds(table, "response", key="orbit_speeds", required=False)
    orbits = () if orbit is None else tuple(float(v) for v in orbit)
    for name, values in (("response.speeds_rad_s", speeds),
                         ("response.orbit_speeds_rad_s", np.array(orbits))):
        if np.any(values < 0):
            raise ModelError(f"{name} must be >= 0")
    return ResponseSpec(
        speeds_rad_s=speeds,
        stations=(_station_list(table["stations"], "response.stations", rotor)
                  if "stations" in table else tuple(range(rotor.n_stations))),
        orbit_speeds_rad_s=orbits, reference_station=reference,
        truncation=(None if "truncation" not in table else
                    as_int(table["truncation"], name="response.truncation", minimum=1,
                           maximum=rotor.n_dof)),
        refine=as_bool(table.get("refine", True), name="response.refine"),
    )


def _frf_grid(table: dict) -> tuple[np.ndarray, np.ndarray]:
    """``[frf]``'s speeds [rad/s] and frequencies [Hz], each >= 0, their product bounded."""
    speeds = _speeds(table, "frf")
    freqs = _values(_required(table, "frequencies_hz", "frf"), "frf.frequencies_hz", log=False)
    for name, values in (("frf.speeds_rad_s", speeds), ("frf.frequencies_hz", freqs)):
        if np.any(values < 0):
            raise ModelError(f"{name} must be >= 0")
    if speeds.size * freqs.size > MAX_SWEEP_POINTS:
        raise ModelError(f"[frf] asks for {speeds.size} x {freqs.size} solves; at most "
                         f"{MAX_SWEEP_POINTS} (bladeshaft.limits.MAX_SWEEP_POINTS)")
    return speeds, freqs


def _frf(table: dict, rotor: Rotor, response: ResponseSpec | None) -> FrfSpec:
    """``[frf]``: receptances per unit load at one station, at fixed speeds."""
    if "input_station" in table:
        station = as_int(table["input_station"], name="frf.input_station", minimum=0,
                         maximum=rotor.n_stations - 1)
    elif rotor.n_stations == 1:  # the hub of the single-station kinds
        station = 0
    else:
        raise ModelError("frf.input_station is required (a 0-based station index)")
    speeds, freqs = _frf_grid(table)
    default = response.stations if response is not None else tuple(range(rotor.n_stations))
    return FrfSpec(
        speeds_rad_s=speeds, frequencies_hz=freqs, input_station=station,
        input_coordinate=as_choice(table.get("input", "u"), name="frf.input",
                                   choices=RESPONSE_DOFS),
        stations=(_station_list(table["stations"], "frf.stations", rotor)
                  if "stations" in table else default))


def _forced_response(doc: dict, rotor: Rotor, analysis: Analysis):
    """The excitations, ``[response]`` and ``[frf]`` of a model file (checked together)."""
    excitations = ()
    unbalances = _unbalances(doc["unbalance"], rotor, analysis) if "unbalance" in doc else ()
    loads = ()
    if "harmonic_load" in doc:
        tables = _array_of_tables(doc["harmonic_load"], "harmonic_load")
        # the axial/torsional ones (issue 18) go to _torsional_axial_loads alone; the
        # lateral ones keep their numbers in the file
        numbers = [i + 1 for i, t in enumerate(tables) if not _is_torsional_axial(t)]
        lateral = [t for t in tables if not _is_torsional_axial(t)]
        loads = _harmonic_loads(lateral, rotor, numbers=numbers) if lateral else ()
    torsional = _torsional_axial_response(doc, rotor, analysis)
    # typed by the parsers above; now against the rotor's own mass, size and stiffness (and
    # before the excitation is built, which refuses a zero one without the table's name)
    check_excitation_scales(rotor, unbalances, doc.get("harmonic_load", []))
    if unbalances:
        excitations += (Excitation.unbalance(unbalances),)
    excitations += loads
    wanted = excitations or "response" in doc or "frf" in doc
    if wanted and (analysis.frame != "fixed" or not rotor.has_shaft_coordinates):
        raise ModelError("a forced response needs a flexible shaft (the hub of a rigid shaft "
                         "is clamped: a load there moves nothing)")
    if "response" in doc and not excitations and not torsional[0]:
        raise ModelError("[response] needs an excitation: [[unbalance]] or [[harmonic_load]] "
                         "tables")
    response = None
    if excitations:
        response = _response(doc.get("response", {}), rotor, analysis)
        for e in excitations:
            for station in e.stations():
                if station in rotor.clamped_stations:
                    raise ModelError(f"{e.name}: station {station} is clamped; a load there "
                                     "is carried by the clamp")
    frf = _frf(doc["frf"], rotor, response) if "frf" in doc else None
    return excitations, response, frf, torsional


def _torsional_axial_response(doc: dict, rotor: Rotor, analysis: Analysis):
    """``(loads, speeds, refine)`` of the axial/torsional ``[[harmonic_load]]`` tables.

    ``((), None, True)`` without them. The speeds are ``[response]``'s (the forced
    response's speeds), else the analysis speeds; ``refine`` its ``refine`` (default
    true). Without a lateral excitation, ``[response]`` holds only these: its other keys
    describe the lateral response (stations, orbits, truncation, reference station).
    """
    tables = doc.get("harmonic_load", [])
    tables = _array_of_tables(tables, "harmonic_load") if tables else []
    loads = _torsional_axial_loads(tables, rotor, analysis)
    if not loads:
        return (), None, True
    table = doc.get("response", {})
    lateral = "unbalance" in doc or any(not _is_torsional_axial(t) for t in tables)
    if not lateral and isinstance(table, dict):
        extra = sorted(set(table) - {"speeds_rad_s", "speeds_rpm", "refine"})
        if extra:
            raise ModelError(f"response.{extra[0]} describes the lateral forced response, and "
                             "this model has no lateral excitation ([[unbalance]], "
                             "[[harmonic_load]] of direction x or y); the axial/torsional "
                             "loads take only response.speeds_rad_s (or speeds_rpm) and "
                             "response.refine")
    speeds = _speeds(table, "response", required=False) if isinstance(table, dict) else None
    if speeds is None:
        speeds = analysis.speeds_rad_s
    if np.any(speeds < 0):
        raise ModelError("response.speeds_rad_s must be >= 0")
    refine = as_bool(table.get("refine", True) if isinstance(table, dict) else True,
                     name="response.refine")
    return loads, np.array(speeds, dtype=float), refine


def _check_tables_cover(rotor, speeds: np.ndarray, name: str) -> None:
    """Every tabulated bearing's table must hold ``speeds`` (no extrapolation).

    ``rotor``: a Rotor or a CoupledRotor (its spools' bearings and intershaft bearings,
    every table against the reference speed).
    """
    if np.size(speeds) == 0:
        return
    low, high = float(np.min(speeds)), float(np.max(speeds))
    for b in rotor.bearings:
        if (b.is_tabulated and b.outside == "refuse"
                and not (b.speeds_rad_s[0] <= low and high <= b.speeds_rad_s[-1])):
            raise ModelError(f"{b.label}: {name} ({low:g} to {high:g} rad/s) "
                             f"reach outside its table speeds_rad_s ({b.speeds_rad_s[0]:g} to "
                             f"{b.speeds_rad_s[-1]:g} rad/s); extend the table")


def _mode_shapes(table, rotor: Rotor, analysis: Analysis) -> ModeShapesSpec:
    """``[mode_shapes]``: coupled modes at speeds of the Campbell sweep, for ParaView."""
    speeds = _speeds(table, "mode_shapes")
    campbell_speeds = analysis.speeds_rad_s
    tolerance = 1e-9 * max(float(np.max(np.abs(campbell_speeds))), 1.0)
    picked = []
    for i, speed in enumerate(speeds):
        distance = np.abs(campbell_speeds - speed)
        k = int(np.argmin(distance))
        if distance[k] > tolerance:
            near = np.sort(campbell_speeds[np.argsort(distance)[:2]])
            raise ModelError(f"mode_shapes speed {i + 1} ({speed:g} rad/s) is not a speed of "
                             "the Campbell sweep (analysis.speeds_*); the nearest are "
                             f"{', '.join(f'{v:g}' for v in near)} rad/s")
        picked.append(float(campbell_speeds[k]))
    n_curves = rotor.n_dof
    if "modes" not in table:
        raise ModelError(f"mode_shapes.modes is required: a list of tracked-curve numbers "
                         f"1 ... {n_curves}")
    modes = _int_list(table["modes"], "mode_shapes.modes", minimum=1, maximum=n_curves)
    if not modes:
        raise ModelError("mode_shapes.modes must list at least one mode")
    frames = as_int(table.get("frames", 24), name="mode_shapes.frames", minimum=0,
                    maximum=MAX_FRAMES)
    return ModeShapesSpec(tuple(dict.fromkeys(picked)), tuple(dict.fromkeys(modes)), frames)


def _rotor(doc: dict, path: Path, log, cache: Path | None, progress):
    """The rotor of a model file.

    ``[shaft]`` with ``[disk]`` (the single-station kinds), or with ``[[bearing]]`` and
    ``[[disk]]`` tables (a shaft of stations). Returns the rotor, the FE parameters of each
    disk (``None`` for one read from a file, or rigid) and each disk's table, in the order
    of ``Rotor.disks``.
    """
    whole = as_choice(doc["shaft"].get("kind"), name="shaft.kind",
                      choices=SHAFT_KINDS + STATION_SHAFT_KINDS) in STATION_SHAFT_KINDS
    if whole:
        if "mode_shapes" in doc:
            raise ModelError(f"{path}: [mode_shapes] draws one disk on the single-station "
                             f"support (shaft.kind {list(SHAFT_KINDS)}); on a shaft of "
                             "stations the main job draws the shaft lines instead")
        if doc["shaft"]["kind"] == "ross":
            if "material" in doc:
                raise ModelError(f"{path}: [[material]] tables do not apply to shaft.kind "
                                 "'ross' (the ROSS file gives each element's material)")
            return _ross_rotor(doc, path, log, cache, progress)
        shaft = _station_shaft(doc["shaft"], path.parent, _materials(doc.get("material", [])))
        damping = _rayleigh(doc["shaft"])
        bearings = _bearings(doc.get("bearing", []), shaft.n_stations)
        disks, disk_params = _station_disks(doc.get("disk", []), shaft.n_stations, path.parent,
                                            log, cache, progress,
                                            nd0=_motion(doc) != "lateral")
        rotor = Rotor(shaft=shaft, bearings=bearings, disks=disks, shaft_damping=damping,
                      rayleigh_damping=_rotor_rayleigh(doc),
                      torsional_couplings=_torsional_couplings(
                          doc.get("torsional_coupling", []), shaft.n_stations))
        check_rotor_scales(rotor, whole=True)
        disk_tables = _array_of_tables(doc.get("disk", []), "disk")
    else:
        if "bearing" in doc:
            raise ModelError(f"{path}: [[bearing]] tables need a shaft of stations "
                             f"(shaft.kind {list(STATION_SHAFT_KINDS)})")
        if "torsional_coupling" in doc or _motion(doc) != "lateral":
            raise ModelError(f"{path}: analysis.motion = {_motion(doc)!r} and "
                             "[[torsional_coupling]] tables need a shaft of stations of "
                             "elements (shaft.kind 'beam', 'elements' or 'ross'): the "
                             "single-station support has no axial or torsional stiffness")
        if "material" in doc:
            raise ModelError(f"{path}: [[material]] tables are the materials of a shaft of "
                             "stations (shaft.kind 'elements', or 'beam' with shaft.material)")
        if "disk" not in doc:
            raise ModelError(f"{path}: missing section [disk]")
        if isinstance(doc["disk"], list):
            raise ModelError(f"{path}: [[disk]] tables (disks at stations) need a shaft of "
                             f"stations (shaft.kind {list(STATION_SHAFT_KINDS)}); the "
                             "single-station kinds carry one [disk] table")
        shaft = _shaft(doc["shaft"])
        damping = _rayleigh(doc["shaft"])
        disk, fe_params = _disk(doc["disk"], path.parent, log, cache, progress)
        rotor = Rotor(disk, shaft, shaft_damping=damping, rayleigh_damping=_rotor_rayleigh(doc))
        check_rotor_scales(rotor, whole=False)
        disk_params, disk_tables = (fe_params,), [doc["disk"]]
    return rotor, disk_params, disk_tables


def _refuse_shaft_keys(doc: dict, path: Path) -> None:
    """``shaft = "name"`` needs ``[[shaft]]`` tables: refused by name on one ``[shaft]``."""
    for section in _SHAFT_KEY_SECTIONS:
        value = doc.get(section)
        tables = value if isinstance(value, list) else [value] if isinstance(value, dict) \
            else []
        for i, table in enumerate(tables):
            if isinstance(table, dict) and "shaft" in table:
                where = f"[[{section}]] #{i + 1}" if isinstance(value, list) else f"[{section}]"
                raise ModelError(f"{path}: {where}.shaft names one of several [[shaft]] "
                                 "tables; this model has one [shaft] table (unnamed): leave "
                                 "shaft out, or write [[shaft]] tables with name = ...")


def _coupled_rotor(doc: dict, path: Path, log, cache: Path | None, progress):
    """The :class:`CoupledRotor` of a model file of ``[[shaft]]`` tables.

    Each spool a whole rotor of this module's parsers (its ``[[shaft]]`` table, the
    ``[[bearing]]`` and ``[[disk]]`` tables naming it, numbered as in the file), then the
    ``[[intershaft_bearing]]`` tables (:mod:`bladeshaft.inputs.spools_file`). Returns the
    coupled rotor and, per spool name, the FE parameters of each of its disks.

    Raises
    ------
    ModelError
        Naming the table and key: a missing or repeated name, an unknown shaft named by a
        bearing, disk or intershaft bearing, a missing ``shaft =`` with several shafts, a
        ``speed_ratio`` of 0, a refused section (``NOT_COUPLED``), and what a single
        shaft's tables refuse.
    """
    from ..model.spools import CoupledRotor, Spool

    tables = spool_tables(doc, path)
    refuse_sections(doc, path)
    names = [t["name"] for t in tables]
    materials = _materials(doc.get("material", []))
    bearings = grouped_tables(_array_of_tables(doc.get("bearing", []), "bearing"), "bearing",
                              names)
    disks = grouped_tables(_array_of_tables(doc.get("disk", []), "disk"), "disk", names)
    damping = _rotor_rayleigh(doc)
    allowed = {"beam": _BEAM_KEYS, "elements": _ELEMENT_KEYS,
               "matrices": {"kind", "file", "rayleigh_damping"}}
    spools, params = [], {}
    for i, table in enumerate(tables):
        name, label = table["name"], f"[[shaft]] #{i + 1} ({table['name']!r})"
        shaft_table = {k: v for k, v in table.items() if k not in SPOOL_KEYS}
        unknown = sorted(set(shaft_table) - allowed[table["kind"]])
        if unknown:
            raise ModelError(f"unknown key(s) {unknown} in {label} (kind = "
                             f"{table['kind']!r}); allowed: "
                             f"{sorted(allowed[table['kind']] | SPOOL_KEYS)}")
        try:
            shaft = _station_shaft(shaft_table, path.parent, materials)
            shaft_damping = _rayleigh(shaft_table)
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
        own_bearings = _bearings([t for _, t in bearings[name]], shaft.n_stations,
                                 numbers=[n for n, _ in bearings[name]])
        own_disks, disk_params = _station_disks(
            [t for _, t in disks[name]], shaft.n_stations, path.parent, log, cache, progress,
            numbers=[n for n, _ in disks[name]])
        try:
            rotor = Rotor(shaft=shaft, bearings=own_bearings, disks=own_disks,
                          shaft_damping=shaft_damping, rayleigh_damping=damping)
            check_rotor_scales(rotor, whole=True)
        except ModelError as exc:
            raise ModelError(f"{label}: {exc}") from None
        spools.append(Spool(name, rotor, table.get("speed_ratio", 1.0)))
        params[name] = disk_params
    joints = intershaft_bearings(_array_of_tables(doc.get("intershaft_bearing", []),
                                                  "intershaft_bearing"), names)
    return CoupledRotor(spools, joints), params


def _coupled_model(doc: dict, path: Path, log, cache_dir, progress) -> ModelFile:
    """A model file of ``[[shaft]]`` tables (:mod:`bladeshaft.inputs.spools_file`)."""
    from dataclasses import replace

    for section, table in doc.items():  # the refused sections: refused by name, later
        if section not in (*_ARRAY_SECTIONS, *NOT_COUPLED, "shaft", "response",
                           "stiffness_sweep", "frf", "mode_shapes"):
            _check_keys(table, section)
    cache = None if cache_dir is None else Path(cache_dir)
    _check_speeds_first(doc, spool_tables(doc, path))  # before any spool is built
    coupled, params = _coupled_rotor(doc, path, log, cache, progress)
    table = doc["analysis"]
    if table.get("frame", "fixed") != "fixed":
        raise ModelError("analysis.frame must be 'fixed' with [[shaft]] tables: the spools "
                         "turn at different speeds, no frame turns with them all")
    orders = spool_engine_orders(table.get("engine_orders", 6), coupled, _engine_orders)
    analysis = _analysis({k: v for k, v in table.items() if k != "engine_orders"}, coupled)
    reference = next((s.name for s in coupled.spools if s.speed_ratio == 1.0), None)
    analysis = replace(
        analysis, engine_orders=dict(orders).get(reference, ()), spool_engine_orders=orders,
        spool_speed_ratios=tuple(abs(coupled.spool(n).speed_ratio) for n, _ in orders))
    if analysis.n_modes is not None and analysis.n_modes > coupled.n_dof:
        raise ModelError(f"analysis.n_modes must be <= the coupled rotor's {coupled.n_dof} "
                         f"modes; got {analysis.n_modes}")
    _check_tables_cover(coupled, analysis.speeds_rad_s, "analysis.speeds_rad_s")
    response = _spool_response(doc, coupled, analysis)
    if response is not None:
        _check_tables_cover(coupled, response.speeds_rad_s, "response.speeds_rad_s")
    sweep = (_coupled_stiffness_sweep(doc["stiffness_sweep"], coupled, analysis)
             if "stiffness_sweep" in doc else None)
    frf = _coupled_frf(doc["frf"], coupled) if "frf" in doc else None
    if frf is not None:
        _check_tables_cover(coupled, frf.speeds_rad_s, "frf.speeds_rad_s")
    shapes = (_coupled_mode_shapes(doc["mode_shapes"], coupled, analysis)
              if "mode_shapes" in doc else None)
    return ModelFile(path=path, rotor=coupled, analysis=analysis,
                     disk_fe_params=tuple(p for name in coupled.names for p in params[name]),
                     spool_response=response, stiffness_sweep=sweep, spool_frf=frf,
                     mode_shapes=shapes)


def _coupled_mode_shapes(table, coupled, analysis: Analysis) -> ModeShapesSpec:
    """Several shafts: ``[mode_shapes]``, each mode's station lines (``shaft``: one's)."""
    from dataclasses import replace

    if not isinstance(table, dict):
        raise ModelError("[mode_shapes] must be a table")
    unknown = sorted(set(table) - _SECTIONS["mode_shapes"] - {"shaft"})
    if unknown:
        raise ModelError(f"unknown key(s) {unknown} in [mode_shapes]; allowed: "
                         f"{sorted(_SECTIONS['mode_shapes'] | {'shaft'})}")
    shaft = None
    if "shaft" in table:
        shaft = shaft_of(table, "[mode_shapes]", list(coupled.names))
        if coupled.spool(shaft).rotor.n_stations < 2:
            raise ModelError(f"[mode_shapes].shaft = {shaft!r} has one station: no line to "
                             "draw")
    spec = _mode_shapes({k: v for k, v in table.items() if k != "shaft"}, coupled, analysis)
    return replace(spec, shaft=shaft)


_SPOOL_FRF_KEYS = {"speeds_rad_s", "speeds_rpm", "frequencies_hz", "input_station", "input",
                   "stations", "shaft", "output_shaft"}
"""``[frf]`` keys with several shafts."""


def _coupled_frf(table, coupled) -> SpoolFrfSpec:
    """Several shafts: ``[frf]``, a unit load at ``input_station`` of ``shaft``.

    ``stations`` are numbered on ``output_shaft`` (default ``shaft``); without them the
    outputs are every station of every shaft.
    """
    _check_keys(table, "frf", _SPOOL_FRF_KEYS)
    for key in ("shaft", "input_station"):
        if key not in table:
            raise ModelError(f"frf.{key} is required with [[shaft]] tables (the unit load's "
                             f"shaft and its station on it, e.g. shaft = 'hp', "
                             f"input_station = 1)")
    names = list(coupled.names)
    for key in ("shaft", "output_shaft"):
        if key in table and (not isinstance(table[key], str) or table[key] not in names):
            raise ModelError(f"frf.{key} = {table[key]!r} is not a [[shaft]] name; the "
                             f"shafts are {names}")
    shaft = table["shaft"]
    rotor = coupled.spool(shaft).rotor
    station = as_int(table["input_station"], name="frf.input_station", minimum=0,
                     maximum=rotor.n_stations - 1)
    if station in rotor.clamped_stations:
        raise ModelError(f"frf.input_station {station} of shaft {shaft!r} is clamped; the "
                         "clamp carries the load")
    speeds, freqs = _frf_grid(table)
    if "output_shaft" in table and "stations" not in table:
        raise ModelError("frf.output_shaft names the shaft of frf.stations: give the "
                         "stations too (without them the outputs are every station of "
                         "every shaft)")
    if "stations" in table:
        out = table.get("output_shaft", shaft)
        stations = tuple((out, s) for s in _station_list(
            table["stations"], "frf.stations", coupled.spool(out).rotor))
    else:
        stations = tuple((s.name, i) for s in coupled.spools for i in range(s.rotor.n_stations))
    return SpoolFrfSpec(speeds, freqs, shaft, station,
                        as_choice(table.get("input", "u"), name="frf.input",
                                  choices=RESPONSE_DOFS), stations)


def _coupled_stiffness_sweep(table, coupled, analysis: Analysis) -> StiffnessSweepSpec:
    """Several shafts: ``[stiffness_sweep]`` with ``shaft``, the spool whose shaft is scaled.

    Its other keys as for one shaft; ``speeds_rad_s`` the reference speed; ``n_modes`` the
    pairs kept of every bladed disk (at most the most any disk has).
    """
    _check_keys(table, "stiffness_sweep", _SECTIONS["stiffness_sweep"] | {"shaft"})
    if "shaft" not in table:
        raise ModelError("stiffness_sweep.shaft is required with [[shaft]] tables: the name "
                         f"of the spool whose shaft stiffness is scaled, one of "
                         f"{list(coupled.names)}")
    name = table["shaft"]
    if not isinstance(name, str) or name not in coupled.names:
        raise ModelError(f"stiffness_sweep.shaft = {name!r} is not a [[shaft]] name; the "
                         f"shafts are {list(coupled.names)}")
    if not coupled.spool(name).rotor.has_shaft_coordinates:
        raise ModelError(f"stiffness_sweep.shaft = {name!r}: every station of that shaft is "
                         "clamped; its stiffness moves nothing")
    most = max((d.n_modes for s in coupled.spools for _, _, d in s.rotor.flexible_disks),
               default=0)
    speeds = _speeds(table, "stiffness_sweep")
    scale = _values(_required(table, "scale", "stiffness_sweep"), "stiffness_sweep.scale",
                    log=True)
    if np.any(scale <= 0):
        raise ModelError("stiffness_sweep.scale values must be > 0")
    n_modes = _int_list(table.get("n_modes", [most]), "stiffness_sweep.n_modes",
                        minimum=0, maximum=most)
    coriolis = table.get("coriolis", [analysis.coriolis])
    if not isinstance(coriolis, list):
        raise ModelError(f"stiffness_sweep.coriolis must be a list of true/false; got "
                         f"{coriolis!r}")
    coriolis = tuple(as_bool(c, name="stiffness_sweep.coriolis") for c in coriolis)
    return StiffnessSweepSpec(tuple(float(s) for s in speeds), scale, n_modes, coriolis,
                              shaft=name)


_SPOOL_RESPONSE_KEYS = {"speeds_rad_s", "speeds_rpm", "stations", "shaft"}
"""``[response]`` keys with several shafts (the others are refused by name)."""


def _spool_response(doc: dict, coupled, analysis: Analysis) -> SpoolResponseSpec | None:
    """Several shafts: ``[[unbalance]]`` tables by ``shaft`` and ``[response]``.

    A grade's or the API rule's maximum continuous speed is the shaft's own
    (``max_speed_rad_s``; default ``|speed_ratio|`` times the operating range's top).
    """
    from dataclasses import replace

    names = list(coupled.names)
    tables = _array_of_tables(doc.get("unbalance", []), "unbalance")
    loads = _spool_harmonic_loads(doc, coupled)
    if not tables and not loads:
        if "response" in doc:
            raise ModelError("[response] needs an excitation: [[unbalance]] or "
                             "[[harmonic_load]] tables, each with shaft = the shaft it is on")
        return None
    unbalances = []
    grouped = grouped_tables(tables, "unbalance", names) if tables else {}
    for spool in (coupled.spools if tables else ()):
        own = grouped[spool.name]
        if not own:
            continue
        r = abs(spool.speed_ratio)
        scaled = replace(analysis, operating_range_rad_s=(
            None if analysis.operating_range_rad_s is None else
            tuple(r * v for v in analysis.operating_range_rad_s)))
        found = _unbalances([t for _, t in own], spool.rotor, scaled,
                            numbers=[n for n, _ in own])
        for (number, _), u in zip(own, found, strict=True):
            label = f"[[unbalance]] #{number}"
            if u.station in spool.rotor.clamped_stations:
                raise ModelError(f"{label}: station {u.station} of shaft {spool.name!r} is "
                                 "clamped; the clamp carries the load")
            try:
                check_excitation_scales(spool.rotor, [u], [])
            except ModelError as exc:
                raise ModelError(str(exc).replace("[[unbalance]] #1", label)) from None
        unbalances.append((spool.name, found))
    table = doc.get("response", {})
    if not isinstance(table, dict):
        raise ModelError("[response] must be a table")
    unknown = sorted(set(table) - _SPOOL_RESPONSE_KEYS)
    if unknown:
        raise ModelError(f"[response] key(s) {unknown} are not available with [[shaft]] tables "
                         "(several shafts) yet; allowed: "
                         f"{sorted(_SPOOL_RESPONSE_KEYS)}")
    speeds = _speeds(table, "response", required=False)
    speeds = analysis.speeds_rad_s if speeds is None else speeds
    if np.any(speeds < 0):
        raise ModelError("response.speeds_rad_s must be >= 0")
    if "stations" in table:
        shaft = shaft_of(table, "[response]", names)
        rotor = coupled.spool(shaft).rotor
        stations = tuple((shaft, s) for s in _station_list(table["stations"],
                                                            "response.stations", rotor))
    elif "shaft" in table:
        shaft = shaft_of(table, "[response]", names)
        stations = tuple((shaft, s) for s in range(coupled.spool(shaft).rotor.n_stations))
    else:
        stations = tuple((s.name, i) for s in coupled.spools
                         for i in range(s.rotor.n_stations))
    return SpoolResponseSpec(tuple(unbalances), speeds, stations, loads)


def _spool_harmonic_loads(doc: dict, coupled) -> tuple[tuple[str, Excitation], ...]:
    """Several shafts: ``[[harmonic_load]]`` tables by ``shaft``, grouped per shaft.

    On each shaft, as one rotor's: the loads of one order (times that shaft's speed
    ``|speed_ratio| x speed``) or one fixed frequency act together.
    """
    if "harmonic_load" not in doc:
        return ()
    tables = _array_of_tables(doc["harmonic_load"], "harmonic_load")
    grouped = grouped_tables(tables, "harmonic_load", list(coupled.names))
    out = []
    for spool in coupled.spools:
        own = grouped[spool.name]
        if not own:
            continue
        numbers = [n for n, _ in own]
        for number, table in own:
            station = table.get("station")
            if type(station) is int and station in spool.rotor.clamped_stations:
                raise ModelError(f"[[harmonic_load]] #{number}: station {station} of shaft "
                                 f"{spool.name!r} is clamped; the clamp carries the load")
        found = _harmonic_loads([t for _, t in own], spool.rotor, numbers=numbers)
        try:
            check_excitation_scales(spool.rotor, [], [t for _, t in own])
        except ModelError as exc:  # its labels count this shaft's tables: name the file's
            message = str(exc)
            for i, number in enumerate(numbers):
                message = message.replace(f"[[harmonic_load]] #{i + 1}.",
                                          f"[[harmonic_load]] #{number}.")
            raise ModelError(message) from None
        out.extend((spool.name, excitation) for excitation in found)
    return tuple(out)


def load_model(path: str | Path, *, log: Callable[[str], None] | None = None,
               cache_dir: str | Path | None = None,
               progress: Callable[[int, int], None] | None = None) -> ModelFile:
    """Read and validate a TOML model file.

    Parameters
    ----------
    path : str or Path
        The model file.
    log : callable, optional
        Receives progress messages (the FE build); ``None`` says nothing.
    cache_dir : str or Path, optional
        Folder of the FE disk cache (default :func:`bladeshaft.cache.default_cache_dir`:
        ``$BLADESHAFT_CACHE_DIR``, else the user cache folder).
    progress : callable, optional
        ``progress(done, total)`` through the stages of an FE disk build.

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
    return model_from_mapping(doc, path=path, log=log, cache_dir=cache_dir, progress=progress)


def model_from_mapping(doc: dict, *, path: str | Path,
                       log: Callable[[str], None] | None = None,
                       cache_dir: str | Path | None = None,
                       progress: Callable[[int, int], None] | None = None) -> ModelFile:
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
    log, cache_dir, progress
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
    if is_coupled(doc):  # [[shaft]] tables: several coaxial shafts
        _refuse_coupled_torsion(doc, path)
        return _coupled_model(doc, path, log, cache_dir, progress)
    _refuse_shaft_keys(doc, path)
    _refuse_lateral_torsion(doc, path)
    for section, table in doc.items():
        if section not in _ARRAY_SECTIONS:  # checked by the kind of item they describe
            _check_keys(table, section)  # every key, before any expensive step
    _check_speeds_first(doc)  # before the rotor (an FE disk build) is

    cache = None if cache_dir is None else Path(cache_dir)
    rotor, disk_params, disk_tables = _rotor(doc, path, log, cache, progress)
    # the studies of one bladed disk ([convergence], [interference]) take its FE model
    flexible = [i for i, _, _ in rotor.flexible_disks]
    fe_params = disk_params[flexible[0]] if len(flexible) == 1 else None
    for section in ("convergence", "interference"):
        if section in doc and len(flexible) != 1:
            raise ModelError(f"{path}: [{section}] studies one bladed disk; this rotor has "
                             f"{len(flexible)}")
    fe_cache = None
    if fe_params is not None and as_bool(disk_tables[flexible[0]].get("cache", True),
                                         name="disk.cache"):
        fe_cache = ArrayCache(cache_dir)
    analysis = _analysis(doc["analysis"], rotor)
    family_order = None
    if analysis.motion != "lateral":  # solver = "band" too: torsional_axial_campbell's band
        family_order = _check_torsional_axial(rotor, analysis.motion)
        _refuse_lateral_sections(doc, analysis.motion)
    _check_n_modes(rotor, analysis, family_order)
    _check_tables_cover(rotor, analysis.speeds_rad_s, "analysis.speeds_rad_s")
    excitations, response, frf, torsional = _forced_response(doc, rotor, analysis)
    if response is not None:
        _check_tables_cover(rotor, response.speeds_rad_s, "response.speeds_rad_s")
        _check_tables_cover(rotor, np.array(response.orbit_speeds_rad_s),
                            "response.orbit_speeds_rad_s")
    if frf is not None:
        _check_tables_cover(rotor, frf.speeds_rad_s, "frf.speeds_rad_s")
    return ModelFile(
        path=path, rotor=rotor, analysis=analysis,
        stiffness_sweep=(_stiffness_sweep(doc["stiffness_sweep"], rotor, analysis)
                         if "stiffness_sweep" in doc else None),
        convergence=(_convergence(doc["convergence"], rotor, fe_params)
                     if "convergence" in doc else None),
        interference=(_interference(doc["interference"], fe_params)
                      if "interference" in doc else None),
        fe_params=fe_params,
        mode_shapes=(_mode_shapes(doc["mode_shapes"], rotor, analysis)
                     if "mode_shapes" in doc else None),
        fe_cache=fe_cache,
        excitations=excitations,
        response=response,
        frf=frf,
        disk_fe_params=disk_params,
        torsional_axial_loads=torsional[0],
        torsional_axial_speeds_rad_s=torsional[1],
        torsional_axial_refine=torsional[2],
    )

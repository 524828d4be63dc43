"""The one vocabulary of bladeshaft's outputs: unit conversions, the whirl rule, every name.

Every file a run writes names a quantity the way ``results.json`` does (``speed_rad_s``,
``frequency_hz``, ``growth_rate_1_s``, ``whirl``, ...), with its unit in the name where it
is ambiguous; the netCDF writers put the unit and a long name from :data:`QUANTITIES`
in each variable's ``attrs``. This module is the only place that

- converts spin speeds between rad/s and rpm (:func:`rpm`, :func:`rad_s`),
- decides the whirl of a mode from its forward fraction (:func:`is_forward`,
  :func:`whirl_names`: forward when at least :data:`FORWARD_THRESHOLD` of its kinetic
  energy whirls forward),
- names and describes every output quantity (:data:`QUANTITIES`, :func:`quantity`,
  :func:`attrs`).

Units are UDUNITS strings (``"1"`` for a dimensionless number, ``""`` for text and flags,
which have none). Numpy only: the physics core, the writers and the figures all import it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

__all__ = ["RAD_S_PER_RPM", "RPM_PER_RAD_S", "rpm", "rad_s", "FORWARD_THRESHOLD",
           "is_forward", "whirl_names", "Quantity", "QUANTITIES", "quantity", "units_of", "attrs",
           "model_key_unit"]

RAD_S_PER_RPM = np.pi / 30.0
"""1 rpm in rad/s (``*_rpm`` model-file keys are read with it)."""

RPM_PER_RAD_S = 30.0 / np.pi
"""1 rad/s in rpm (every ``speed_rpm`` written and every rpm axis drawn)."""


def rpm(speed_rad_s):
    """A spin speed [rad/s] in rpm: a float for a number, an array for an array.

    Parameters
    ----------
    speed_rad_s : float or array_like

    Returns
    -------
    float or numpy.ndarray
    """
    if isinstance(speed_rad_s, int | float):
        return float(speed_rad_s) * RPM_PER_RAD_S
    return np.asarray(speed_rad_s, dtype=float) * RPM_PER_RAD_S


def rad_s(speed_rpm):
    """A spin speed [rpm] in rad/s: a float for a number, an array for an array.

    Parameters
    ----------
    speed_rpm : float or array_like

    Returns
    -------
    float or numpy.ndarray
    """
    if isinstance(speed_rpm, int | float):
        return float(speed_rpm) * RAD_S_PER_RPM
    return np.asarray(speed_rpm, dtype=float) * RAD_S_PER_RPM


FORWARD_THRESHOLD = 0.5
"""A mode whirls forward when at least this share of its kinetic energy does (theory note:
``forward_fraction`` is exactly 0 or 1 on an isotropic support; on an anisotropic one the
majority decides)."""


def is_forward(forward_fraction) -> np.ndarray:
    """Mask of the modes that whirl forward (``forward_fraction >= FORWARD_THRESHOLD``).

    Parameters
    ----------
    forward_fraction : array_like
        Kinetic-energy share of forward whirl [-]; NaN (a padded entry) is not forward.

    Returns
    -------
    numpy.ndarray of bool
    """
    return np.asarray(forward_fraction, dtype=float) >= FORWARD_THRESHOLD


def whirl_names(forward_fraction, forward: str = "forward",
                backward: str = "backward") -> np.ndarray:
    """``"forward"`` / ``"backward"`` (or the given names) by :func:`is_forward`.

    Parameters
    ----------
    forward_fraction : array_like
    forward, backward : str
        The names (the mode labels use ``"FW"`` and ``"BW"``).

    Returns
    -------
    numpy.ndarray of str
    """
    return np.where(is_forward(forward_fraction), forward, backward)


@dataclass(frozen=True)
class Quantity:
    """One output quantity: its names, unit, meaning and the files it appears in.

    Attributes
    ----------
    names : tuple of str
        The names it goes by (several for a family, e.g. ``u_amplitude_m``,
        ``v_amplitude_m``), each the same in every file.
    units : str
        UDUNITS unit (``"1"`` dimensionless, ``""`` text or flag).
    long_name : str
        What it is.
    files : tuple of str
        The output files that hold it.
    """

    names: tuple[str, ...]
    units: str
    long_name: str
    files: tuple[str, ...]


_CAMPBELL = ("results.json", "campbell.nc", "campbell.csv", "study.nc")
_RESPONSE = ("response.json", "response.nc")
_CROSSINGS = ("response.json", "response.nc", "crossings.csv")
_TA_CURVES = "torsional_axial_campbell.csv"  # the torsional/axial family (motion not lateral)
_TA_CROSSINGS = "torsional_axial_resonances.csv"


def _q(names, units, long_name, *files) -> Quantity:
    names = (names,) if isinstance(names, str) else tuple(names)
    return Quantity(names, units, long_name, tuple(f for group in files for f in
                                                    ((group,) if isinstance(group, str)
                                                     else group)))


QUANTITIES: tuple[Quantity, ...] = (
    # -- the Campbell sweep and its modes ---------------------------------------------------
    _q("speed_rad_s", "rad/s", "spin speed", _CAMPBELL, "resonances.csv", _CROSSINGS,
       "mode_shapes/", _TA_CURVES, _TA_CROSSINGS),
    _q("speed_rpm", "rpm", "spin speed in revolutions per minute", "results.json",
       "campbell.nc", "campbell.csv", "resonances.csv", _CROSSINGS, _TA_CURVES,
       _TA_CROSSINGS),
    _q("mode", "1", "tracked curve, 1-based (column mode - 1 of the sweep's arrays)",
       _CAMPBELL, "resonances.csv", _CROSSINGS, "mode_shapes/", _TA_CURVES, _TA_CROSSINGS),
    _q("curve", "1", "tracked curve (the mode) of each entry of a per-speed list in "
       "ascending frequency order", "results.json"),
    _q("frequency_hz", "Hz", "frequency: a mode's damped natural frequency Im(lambda) / 2 pi; "
       "in the response files the excitation's frequency", _CAMPBELL, "resonances.csv",
       _CROSSINGS, "mode_shapes/", _TA_CURVES, _TA_CROSSINGS),
    _q("growth_rate_1_s", "1/s", "growth rate Re(lambda), > 0 grows", _CAMPBELL,
       "mode_shapes/", _TA_CURVES),
    _q("growth_rate_tolerance_1_s", "1/s", "error bound of the growth rate (unstable: the "
       "growth rate exceeds it)", _CAMPBELL, _TA_CURVES),
    _q("log_decrement", "1", "logarithmic decrement -2 pi Re(lambda) / Im(lambda) (ROSS's); "
       "NaN (null) where the mode does not oscillate", _CAMPBELL, _TA_CURVES),
    _q("damping_ratio", "1", "damping ratio -Re(lambda) / |lambda|; NaN (null) where the mode "
       "does not oscillate", _CAMPBELL, _TA_CURVES),
    _q("forward_fraction", "1", "kinetic-energy share of forward whirl", _CAMPBELL,
       "mode_shapes/"),
    _q("whirl", "", "forward or backward (forward_fraction >= 0.5); for an orbit also "
       "linear", _CAMPBELL, "resonances.csv", _CROSSINGS, "mode_shapes/"),
    _q("unstable", "", "grows by more than the solve's error bound", _CAMPBELL, _TA_CURVES),
    _q("shaft_share", "1", "kinetic-energy share of the shaft coordinates",
       "results.json", "campbell.nc", "campbell.csv"),
    _q("label", "", "what the mode is, e.g. disk 2 FW (bladeshaft.character)",
       "results.json", "campbell.nc", "campbell.csv", "resonances.csv", "mode_shapes/",
       _TA_CURVES, _TA_CROSSINGS),
    _q(("axial_share", "torsion_share", "blade_share"), "1", "torsional/axial family: "
       "kinetic-energy share of the shaft's axial w, its twist theta_z and the flexible "
       "disks' ND = 0 modes", "results.json", _TA_CURVES),
    _q("line", "", "the excitation line of a torsional/axial crossing: 2x (an engine order) "
       "or 100 Hz (a fixed frequency)", "results.json", _TA_CROSSINGS),
    _q("stiffness_scale", "1", "factor on the shaft stiffness (on EI for a cantilever) of a "
       "stiffness sweep", "results.json"),
    _q("order", "1", "engine order k of a crossing (the line k Omega), or of a harmonic "
       "excitation", "results.json", "resonances.csv", _CROSSINGS, _TA_CROSSINGS),
    _q("in_operating_range", "", "the crossing lies in the operating range",
       "results.json", "resonances.csv", _TA_CROSSINGS),
    _q("operating_range_rad_s", "rad/s", "the operating speed range (low, high)",
       "results.json"),
    _q("frame", "", "fixed (coordinates in space) or rotating (with the disk)", "results.json",
       "campbell.nc"),
    _q("coordinates", "", "order of the model's coordinates (campbell.nc: the attribute "
       "coordinates_order, as CF reserves coordinates)", "results.json", "campbell.nc"),
    _q(("nodal_diameter", "family"), "1", "where a mode sits on the interference diagram: "
       "nodal diameter and family (1-based by frequency)", "results.json"),
    _q("excitation_hz", "Hz", "engine-order excitation frequency k Omega / 2 pi",
       "results.json"),
    _q("margin_percent", "%", "100 (frequency - excitation) / excitation", "results.json"),
    _q("n_modes", "1", "number of disk mode pairs kept", "results.json"),
    # -- critical speeds and their map -----------------------------------------------------
    _q("stiffness_n_m", "N/m", "common bearing stiffness of the critical speed map",
       "results.json"),
    _q(("forward_rad_s", "backward_rad_s"), "rad/s", "forward / backward undamped critical "
       "speeds at each stiffness, ascending", "results.json"),
    _q("max_speed_rad_s", "rad/s", "top of the critical speed map; in the crossing table "
       "the speed of the largest-point amplitude peak", "results.json", _CROSSINGS),
    # -- the forced response ---------------------------------------------------------------
    _q("station", "1", "shaft station, 0-based (response.json lists them as stations)",
       _RESPONSE),
    _q("station_z_m", "m", "axial position of a station", _RESPONSE),
    _q(("u_amplitude_m", "v_amplitude_m"), "m", "amplitude |U|, |V| of the translations",
       _RESPONSE),
    _q(("phi_x_amplitude_rad", "phi_y_amplitude_rad"), "rad", "amplitude of the tilts",
       _RESPONSE),
    _q(("u_phase_rad", "v_phase_rad", "phi_x_phase_rad", "phi_y_phase_rad"), "rad",
       "phase angle(X), a lead (x = Re(X exp(i w t)))", _RESPONSE),
    _q(("major_semi_axis_m", "minor_semi_axis_m"), "m", "semi-axes of the orbit", _RESPONSE),
    _q("major_axis_angle_rad", "rad", "angle of the orbit's major axis from X", _RESPONSE),
    _q("bearing", "1", "bearing (its index among those reported)", "response.nc"),
    _q("bearing_station", "1", "station of a bearing", "response.nc"),
    _q(("fx_amplitude_n", "fy_amplitude_n"), "N", "amplitude of a bearing's force on the "
       "shaft (response.nc: bearing_fx_amplitude_n, ...)", _RESPONSE),
    _q(("fx_phase_rad", "fy_phase_rad"), "rad", "phase of a bearing's force on the shaft",
       _RESPONSE),
    _q("major_semi_axis_n", "N", "major semi-axis of a bearing's force orbit", _RESPONSE),
    _q(("tip_amplitude_m", "forward_tip_amplitude_m", "backward_tip_amplitude_m"), "m",
       "blade-tip amplitude bound of a flexible disk (and its forward and backward parts; "
       "response.nc: disk<i>_tip_amplitude_m, ...)", _RESPONSE),
    _q("max_amplitude_m", "m", "largest blade amplitude bound over the disk's points",
       _RESPONSE),
    _q("max_stress_pa", "Pa", "largest von Mises stress amplitude bound (FE disks)",
       _RESPONSE),
    _q("excitation", "", "name of the excitation", _RESPONSE, "crossings.csv"),
    _q("fixed_frequency_hz", "Hz", "frequency of an excitation fixed in frequency", _RESPONSE,
       "results.json", _TA_CROSSINGS),
    _q("unit", "", "unit of an excitation's scale (kg m, N, N m)", _CROSSINGS),
    _q("crossing", "1", "row of the crossing table", "response.nc"),
    _q("disk", "1", "flexible disk, by its index among the rotor's disks", _CROSSINGS),
    _q("range_rad_s", "rad/s", "speed range of the crossing table", "response.json"),
    _q(("tip_point", "max_point"), "1", "disk point of the blade tip and of the largest "
       "amplitude (a row of the disk's nodes)", "response.json"),
    _q("tip_position_m", "m", "position of the tip point in the disk frame",
       "response.json"),
    _q("disk_frame_frequency_hz", "Hz", "frequencies w - Omega and w + Omega at which the "
       "blades see the forward and backward parts", "response.json"),
    _q("scale", "", "an excitation's scale: its largest magnitude, in its unit",
       "response.json"),
    _q(("tip_amplitude_m_per_unit", "max_amplitude_m_per_unit"), "m/unit",
       "peak blade amplitude bound near a crossing per unit of the excitation's scale",
       _CROSSINGS),
    _q("max_stress_pa_per_unit", "Pa/unit", "peak von Mises stress bound near a crossing per "
       "unit of the excitation's scale", _CROSSINGS),
    _q(("tip_speed_rad_s", "stress_speed_rad_s"), "rad/s", "spin speed of the tip "
       "amplitude / stress peak near a crossing", _RESPONSE),
    _q("resonant", "", "the peak lies inside the crossing's bracket", _CROSSINGS),
    _q("input_station", "1", "station of the FRF's unit load", _RESPONSE),
    _q("input", "", "the FRF's unit load: u, v (force), phi_x, phi_y (moment)", _RESPONSE),
    _q("input_unit", "", "unit of the FRF's input: N or N m", _RESPONSE),
    _q(("u_amplitude_m_per_N", "v_amplitude_m_per_N", "phi_x_amplitude_rad_per_N",
        "phi_y_amplitude_rad_per_N"), "m/N, rad/N", "receptance magnitude per unit force "
       "input (_per_N_m and m/(N m), rad/(N m) for a moment)", _RESPONSE),
    # -- verification of every solve ---------------------------------------------------------
    _q("backward_error", "1", "backward error of an eigenpair: the relative perturbation of "
       "M, C, K that makes it exact", "results.json"),
    _q(("max_backward_error", "backward_error_bound"), "1", "largest backward error of a "
       "sweep's eigenpairs, and the bound a verified one stays within", "results.json"),
    _q("relative_residual", "1", "relative residual ||F - D X|| / (||D|| ||X|| + ||F||) of a "
       "forced-response solve (D the dynamic stiffness)", _RESPONSE),
    _q(("max_relative_residual", "residual_bound"), "1", "largest relative residual of a set "
       "of forced-response solves, and the bound a verified one stays within", "response.json"),
    # -- API 617 / API RP 684 criteria (response.json critical_speeds, peaks) -----------------
    _q("peak_speed_rad_s", "rad/s", "spin speed of a critical's unbalance response peak",
       "response.json"),
    _q("peak_amplitude_m", "m", "orbit major semi-axis at that peak", "response.json"),
    _q("half_power_rad_s", "rad/s", "half-power points N1 < N2 of a response peak (amplitude "
       "peak / sqrt 2)", "response.json"),
    _q("amplification_factor", "1", "AF = N_peak / (N2 - N1), the half-power amplification "
       "factor", "response.json"),
    _q(("separation_margin_percent", "required_separation_margin_percent"), "%",
       "separation margin of a critical from the operating range, and the margin API 617 "
       "requires of it", "response.json"),
    _q("passes", "", "the separation margin meets the required one (or none is required)",
       "response.json"),
    _q(("side", "method"), "", "where a critical lies (below, above, inside the operating "
       "range); how its AF was found (half-power, one side, none)", "response.json"),
    _q("campbell_speed_rad_s", "rad/s", "the Campbell resonance a response peak was searched "
       "around", "response.json"),
    # -- studies ---------------------------------------------------------------------------
    _q("case", "1", "case of a study, 0-based", "study.nc", "cases.csv"),
    _q("case_key", "", "hash of everything the case reads: the base file, the case's keys, "
       "each file its model refers to", "study.nc", "cases.csv"),
    _q(("status", "error"), "", "ok or failed, and the error of a failed case", "study.nc",
       "cases.csv"),
    _q("wall_time_s", "s", "wall time of a case on its worker", "study.nc", "cases.csv"),
    _q("nearest_margin_percent", "%", "nearest engine-order resonance margin in the operating "
       "range (0: a crossing inside it)", "study.nc", "cases.csv"),
    _q(("nearest_margin_mode", "nearest_margin_order"), "1", "mode and engine order of that "
       "nearest resonance", "study.nc", "cases.csv"),
    _q("nearest_margin_speed_rad_s", "rad/s", "speed of that nearest resonance", "study.nc",
       "cases.csv"),
    _q("nearest_margin_shaft", "", "several shafts: the shaft whose engine-order line that "
       "nearest resonance is on ('': none)", "study.nc"),
    _q("critical_shaft", "", "several shafts: the shaft whose 1x line a critical speed is "
       "on ('': none)", "study.nc"),
    _q("critical_speed_rad_s", "rad/s", "critical speeds of a case (crossings of 1x), "
       "ascending; NaN where a case has fewer", "study.nc"),
    _q("critical_mode", "1", "tracked curve of a critical speed (0: none)", "study.nc"),
    _q("critical_whirl", "", "whirl of a critical speed ('': none)", "study.nc"),
    _q("critical_log_decrement", "1", "log decrement of the mode at a critical speed",
       "study.nc"),
    _q("critical_amplification_factor", "1", "half-power amplification factor of a "
       "critical's unbalance response peak (NaN: not excited, or no [response])", "study.nc"),
    _q(("critical_separation_margin_percent", "critical_required_separation_margin_percent"),
       "%", "separation margin of a critical from the operating range, and the margin API 617 "
       "requires of it", "study.nc"),
    _q("critical_api", "", "pass or FAIL of a critical's separation margin ('': not assessed)",
       "study.nc"),
    _q(("critical_speeds_rad_s", "critical_whirls"), "", "a case's critical speeds [rad/s] "
       "and their whirls, space-separated (blank: none, or a failed case)", "cases.csv"),
    _q(("critical_amplification_factors", "critical_separation_margins_percent",
        "critical_api_verdicts"), "", "a case's critical AFs, separation margins [%] and "
       "pass / FAIL, space-separated, '-' for a critical without (blank: no [response] with "
       "an unbalance)", "cases.csv"),
    # -- mode shapes -----------------------------------------------------------------------
    _q("amplitude_scale", "kg^(1/2)", "|c|, the factor from the unit-mass-norm mode to the "
       "drawn displacement", "mode_shapes/"),
    _q("phase_rad", "rad", "angle(c): the phase that makes frame 0 the largest deflection",
       "mode_shapes/"),
    _q("time_s", "s", "time of an animation frame", "mode_shapes/"),
    _q(("displacement", "displacement_real", "displacement_imag"), "m", "displacement at a "
       "point: Re A (phase 0), Re A, Im A", "mode_shapes/"),
    _q("amplitude", "m", "|A| at a point", "mode_shapes/"),
    _q("disk_point_index", "1", "row of the disk's nodes of a point (-1 on the shaft)",
       "mode_shapes/"),
    _q("part", "1", "what a cell is: 0 disk, 1 shaft", "mode_shapes/"),
    _q("shaft_index", "1", "several shafts: the drawn shaft's place among the [[shaft]] "
       "tables, 0-based", "mode_shapes/"),
    _q("shafts", "", "several shafts: the shafts a mode's files draw", "mode_shapes/"),
    _q(("vtu", "pvd"), "", "a mode's files: the complex mode and its animation",
       "mode_shapes/"),
    _q("frames", "1", "frames of a mode's animation over one whirl period", "mode_shapes/"),
)
"""Every output quantity (README, "Names and units of every output quantity")."""

_BY_NAME = {name: q for q in QUANTITIES for name in q.names}
_PER_INPUT = re.compile(r"^(?P<base>(u|v|phi_x|phi_y)_amplitude_(m|rad))_per_(?P<unit>N|N_m)$")
_PREFIX = re.compile(r"^(disk\d+|bearing)_(?P<rest>.+)$")


def quantity(name: str) -> Quantity:
    """The :class:`Quantity` of an output name.

    A flat file's ``disk<i>_`` or ``bearing_`` prefix (``disk0_tip_amplitude_m``,
    ``bearing_fx_amplitude_n``) names the part, not the quantity; a receptance per unit
    moment ends ``_per_N_m``.

    Raises
    ------
    KeyError
        For a name outside the vocabulary.
    """
    if name in _BY_NAME:
        return _BY_NAME[name]
    per = _PER_INPUT.match(name)
    if per is not None:
        return _BY_NAME[f"{per['base']}_per_N"]
    prefixed = _PREFIX.match(name)
    if prefixed is not None and prefixed["rest"] in _BY_NAME:
        return _BY_NAME[prefixed["rest"]]
    raise KeyError(f"{name!r} is not an output quantity of bladeshaft (bladeshaft.units)")


def units_of(name: str) -> str:
    """The unit of one output name (a receptance's from its input: ``m/N``, ``rad/(N m)``)."""
    per = _PER_INPUT.match(name)
    if per is not None:
        base = _BY_NAME[per["base"]].units
        return f"{base}/N" if per["unit"] == "N" else f"{base}/(N m)"
    return quantity(name).units


def attrs(name: str) -> dict[str, str]:
    """``{"units": ..., "long_name": ...}`` of an output name, for a netCDF variable.

    Parameters
    ----------
    name : str
        A name of :data:`QUANTITIES` (or a prefixed one, :func:`quantity`).

    Returns
    -------
    dict
    """
    return {"units": units_of(name), "long_name": quantity(name).long_name}


# the model file's rule (docs/model_file.md, "Rules that hold everywhere"): a key's name
# carries its unit where it could be ambiguous; longer suffixes first
_KEY_SUFFIXES = (("_n_m_s_rad", "N m s/rad"), ("_n_m_rad", "N m/rad"), ("_kg_m3", "kg/m³"),
                 ("_kg_m2", "kg m²"), ("_mm_s", "mm/s"),
                 ("_kg_m", "kg m"), ("_n_m", "N m"), ("_rad_s", "rad/s"), ("_1_s", "1/s"),
                 ("_rpm", "rpm"), ("_hz", "Hz"), ("_pa", "Pa"), ("_rad", "rad"),
                 ("_kg", "kg"), ("_m", "m"), ("_n", "N"), ("_s", "s"))
# the older keys whose unit is on that page only, and the dimensionless numbers
_KEY_UNITS = {"EI": "N m²", "length": "m", "mass": "kg", "polar_inertia": "kg m²",
              "diametral_inertia": "kg m²", "damping_ratio": "-", "poisson_ratio": "-",
              "scale": "-", "order": "-", "frames": "-", "truncation": "-",
              "engine_orders": "-", "station": "-", "stations": "-",
              "reference_station": "-", "input_station": "-", "span": "-",
              "speed_ratio": "-", "station_a": "-", "station_b": "-",
              "kzz": "N/m", "czz": "N s/m",  # the thrust bearing's (axial/torsional motion)
              "nd0_n_modes": "-",  # the FE disk's ND = 0 mode count (axial/torsional motion)
              **{f"k{a}{b}": "N/m" for a in "xy" for b in "xy"},
              **{f"c{a}{b}": "N s/m" for a in "xy" for b in "xy"}}


def model_key_unit(key: str) -> str | None:
    """The unit of a (dotted) model-file key as the model-file reference gives it.

    ``"shaft.EI"`` -> ``"N m²"``, ``"disk.blade.span_m"`` -> ``"m"``, ``"disk.n_modes"``
    -> ``"-"`` (counts, stations, orders, ratios and tolerances); ``None`` for a key the
    rules do not cover (text, flags, the 4 x 4 matrices of mixed units). Figures label a
    study's varied keys with it.
    """
    last = re.sub(r"\[\d+\]$", "", key.split(".")[-1])
    if last in _KEY_UNITS:
        return _KEY_UNITS[last]
    if last.startswith("n_") or last.endswith("_tolerance"):
        return "-"  # counts and relative tolerances
    lower = last.lower()
    for suffix, unit in _KEY_SUFFIXES:
        if lower.endswith(suffix):
            return unit
    return None

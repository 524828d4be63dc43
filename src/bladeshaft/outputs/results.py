"""``results.json`` (a contract; keys may be added, never changed in meaning).

Contract keys::

    frame            "fixed" | "rotating"
    speed_rad_s      [K] spin speeds
    frequency_hz     [K][n] ascending at each speed, all n = 4 + 2b (or 2b) modes
    growth_rate_1_s  [K][n] Re(lambda), same order (positive: unstable)
    whirl            [K][n] "forward" | "backward", same order

With ``[analysis] n_modes`` every per-speed list holds the lowest ``n_modes`` modes of that
speed (``n`` = ``n_modes``); ``any_unstable`` still covers every computed mode. A rotor of
order 120 or more computes only a band of modes (``band``: ``solver``, ``n_modes``,
``max_frequency_hz``, ``default``; :func:`band_summary`); ``[analysis] solver = "dense"``
computes every mode as before.

Extensions: ``forward_fraction`` [K][n] (kinetic-energy share of forward whirl, same
order), ``unstable`` [K][n] (growth beyond the solve's error bound, see :mod:`bladeshaft.solve`),
``growth_rate_tolerance_1_s`` [K][n] (that bound), ``log_decrement`` and ``damping_ratio``
[K][n] (ROSS's definitions, ``-2 pi Re / Im`` and ``-Re / |lambda|``; null for a mode that
does not oscillate), ``any_unstable``, ``critical_speeds`` (forward and backward crossings
of the 1x line: mode, speed_rad_s, speed_rpm, frequency_hz, whirl, damping_ratio,
log_decrement), ``critical_speed_map`` (whole rotors on bearings: undamped critical speeds
against a common bearing stiffness),
``curve`` [K][n] (1-based tracked-curve number of each entry: the entries of one
curve across speeds form one continuous mode), ``label`` [K][n] (what the mode is, e.g.
``"disk 2 FW"``, ``"shaft tilt BW"``: :mod:`bladeshaft.character`) and ``shaft_share``
[K][n] (the shaft's share of its kinetic energy; both also in ``uncoupled``, not in
``stiffness_sweeps``), ``resonances`` (engine-order crossings, with the ``label``),
``uncoupled`` and ``stiffness_sweeps`` (the same layout, over speed or stiffness scale),
``convergence``, ``interference`` (with the engine-order ``margins``),
``operating_range_rad_s`` (and ``in_operating_range`` on each resonance),
``torsional_axial_response`` (the axial forces and torques of ``analysis.motion`` not
lateral: :mod:`bladeshaft.outputs.torsional_axial_response`), ``status``
(``"complete"``, or ``"unverified"`` with ``unverified`` naming the sweeps, speeds and
modes that failed their check), ``verification`` in every sweep (``max_backward_error``,
``backward_error_bound``, ``verified``, ``count_method`` (per point: how its number of
modes was confirmed), ``failed``: the (speed or stiffness scale, mode)
points whose eigenpair's backward error exceeds the bound; no number is written for
them) and ``backward_error`` [K][n] (beside ``label``), ``provenance`` (package and
version, model file and its SHA-256, date, command, Python), ``model`` (counts, units,
coordinate order), ``coordinates`` and ``units``.

The file is written compactly (no indentation or spaces: ``separators=(",", ":")``).
"""

from __future__ import annotations

import datetime
import hashlib
import json
import math
import platform
from dataclasses import asdict
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..sweep import Sweep
from ..units import rpm, units_of

if TYPE_CHECKING:
    from ..analysis import AnalysisResult, StiffnessCase

__all__ = ["sweep_dict", "sweep_verification", "unverified_sweeps", "results_document",
           "write_results", "write_resonance_table", "write_analysis", "torsional_axial_dict",
           "write_torsional_axial_campbell_csv", "write_torsional_axial_resonance_table"]


def _finite(x):
    # + 0.0 turns -0.0 (an undamped mode's growth of -0 s^-1) into 0.0: no "-0.0" in a file
    return [None if not math.isfinite(v) else float(v) + 0.0 for v in x]


def _clean(value):
    """A dataclass dict for JSON: non-finite floats become null, -0.0 becomes 0.0."""
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, float):
        return value + 0.0 if math.isfinite(value) else None
    return value


def sweep_dict(sweep: Sweep, *, character: bool = True) -> dict:
    """The per-point lists of a sweep, each row ascending in frequency.

    Points a sweep leaves out (NaN, :meth:`Sweep.lowest`) are dropped from each row. With
    ``character`` (and a sweep that has its mass matrix) also ``label`` and
    ``shaft_share`` (:mod:`bladeshaft.character`); the stiffness sweeps of
    ``results.json`` leave them out (they would double its size).
    """
    order = sweep.ascending()
    width = int(np.max(np.sum(np.isfinite(sweep.frequency_hz), axis=1), initial=0))
    order = order[:, :width]
    take = lambda a: np.take_along_axis(a, order, axis=1)  # noqa: E731
    out = {
        "frame": sweep.frame,
        sweep.parameter_name: _finite(sweep.parameter),
        "frequency_hz": [_finite(r) for r in take(sweep.frequency_hz)],
        "growth_rate_1_s": [_finite(r) for r in take(sweep.growth_rate_1_s)],
        "log_decrement": [_finite(r) for r in take(sweep.log_decrement)],
        "damping_ratio": [_finite(r) for r in take(sweep.damping_ratio)],
        "whirl": take(sweep.whirl).tolist(),
        "forward_fraction": [_finite(r) for r in take(sweep.forward_fraction)],
        "unstable": take(sweep.unstable).tolist(),
        "growth_rate_tolerance_1_s": [_finite(r) for r in take(sweep.growth_rate_tolerance_1_s)],
        "curve": (order + 1).tolist(),
    }
    if character and sweep.mass is not None:
        out["label"] = take(sweep.label).tolist()
        out["shaft_share"] = [_finite(r) for r in take(sweep.shaft_share)]
        if sweep.residual is not None:
            out["backward_error"] = [_finite(r) for r in take(sweep.residual)]
    if sweep.parameter_name != "speed_rad_s":
        out["speed_rad_s"] = float(sweep.speed_rad_s[0])
    out["verification"] = sweep_verification(sweep)
    return out


def band_summary(result: AnalysisResult) -> dict:
    """Which modes the Campbell sweep computed (``Analysis.band_options``).

    ``solver``: ``"dense"`` (every mode of each speed; ``any_unstable`` covers them all)
    or ``"band"`` (only the band, sparse: ``n_modes`` lowest or every mode below
    ``max_frequency_hz``, an undamped natural frequency ``|lambda| / 2 pi``; nothing above
    it is computed and ``any_unstable`` covers the band); ``default``: the band was not
    asked for in the model file.
    """
    spec = result.spec
    options = spec.analysis.band_options(spec.rotor)
    methods = result.campbell.count_method
    dense = methods is None or bool(np.all(methods == "every mode solved"))
    asked = spec.analysis.n_modes is not None or spec.analysis.max_frequency_hz is not None
    # a dense band: the matched whirl of frequency-dependent bearings solves only its band
    banded = not dense or options.get("solver") == "dense"
    return {"solver": "dense" if dense else "band",
            "n_modes": options.get("n_modes") if banded else None,
            "max_frequency_hz": options.get("max_frequency_hz") if banded else None,
            "default": banded and not asked}


def bearing_frequency_summary(result: AnalysisResult) -> dict:
    """How the eigen solves evaluated bearings tabulated against the whirl frequency.

    ``method``: ``"matched"`` (each mode at its own whirl frequency, iterated to
    ``whirl_rtol``: :func:`bladeshaft.sweep.matched_whirl`) or ``"synchronous"`` (every
    mode at whirl frequency = speed), ``[analysis] bearing_frequency``;
    ``frequency_dependent_bearings``: the bearings it concerns (none: the two are the same).
    """
    from ..sweep import WHIRL_RTOL

    an = result.spec.analysis
    names = [b.label for b in result.spec.rotor.active_bearings if b.is_frequency_dependent]
    out = {"method": an.bearing_frequency, "frequency_dependent_bearings": names}
    if an.bearing_frequency == "matched":
        out["whirl_rtol"] = WHIRL_RTOL
    return out


def sweep_verification(sweep: Sweep) -> dict:
    """A sweep's check: largest backward error, its bound, the points that fail it.

    ``failed`` lists each (parameter value, tracked curve) whose eigenpair's backward error
    exceeds :data:`bladeshaft.solve.band.BACKWARD_ERROR_BOUND`; the main job writes no
    number for those points (:func:`bladeshaft.analysis.verified_only`).
    """
    from ..solve.band import BACKWARD_ERROR_BOUND

    res = sweep.residual
    finite = res[np.isfinite(res)] if res is not None else np.empty(0)
    bad = np.argwhere(~sweep.verified)
    return {
        "max_backward_error": float(finite.max()) if finite.size else None,
        "backward_error_bound": BACKWARD_ERROR_BOUND,
        "verified": bad.size == 0,
        # how each point's number of modes was confirmed (solve.band.COUNT_METHODS)
        "count_method": (None if sweep.count_method is None
                         else [str(m) for m in sweep.count_method]),
        "failed": [{sweep.parameter_name: float(sweep.parameter[i]), "mode": int(j) + 1}
                   for i, j in bad],
    }


def unverified_sweeps(result: AnalysisResult) -> list[str]:
    """One phrase per sweep of ``result`` with points that fail their bound."""
    # motion = "torsional_axial": no lateral sweep, its own check below
    sweeps = ([("campbell", result.campbell)] if result.campbell is not None else []) \
        + list(result.uncoupled.items())
    for case in result.stiffness_cases:
        name = f"stiffness sweep at {case.speed_rad_s:g} rad/s, b = {case.n_modes}"
        sweeps.append((name, case.coupled))
        sweeps += [(f"{name}, {k}", sw) for k, sw in case.uncoupled.items()]
    out = []
    for name, sweep in sweeps:
        bad = np.argwhere(~sweep.verified)
        if bad.size:
            values = sorted({float(sweep.parameter[i]) for i in bad[:, 0]})
            modes = sorted({int(j) + 1 for j in bad[:, 1]})
            unit = "rad/s" if sweep.parameter_name == "speed_rad_s" else "(stiffness scale)"
            shown = ", ".join(f"{v:g}" for v in values[:5])
            more = f" and {len(values) - 5} more" if len(values) > 5 else ""
            out.append(f"{name}: modes {', '.join(map(str, modes[:10]))}"
                       f"{' ...' if len(modes) > 10 else ''} at {shown}{more} {unit}")
    family = getattr(result, "torsional_axial", None)
    if family is not None:
        bad = np.argwhere(~torsional_axial_verified(family.reported))
        if bad.size:
            values = sorted({float(family.sweep.speed_rad_s[i]) for i in bad[:, 0]})
            modes = sorted({int(j) + 1 for j in bad[:, 1]})
            out.append("torsional/axial campbell: modes "
                       + ", ".join(map(str, modes[:10])) + (" ..." if len(modes) > 10 else "")
                       + " at " + ", ".join(f"{v:g}" for v in values[:5])
                       + (f" and {len(values) - 5} more" if len(values) > 5 else "")
                       + " rad/s")
    return out


# -- the torsional/axial family (``[analysis] motion`` not lateral) --------------------------

def torsional_axial_verified(sweep) -> np.ndarray:
    """(K, n) mask of a torsional/axial sweep's points whose backward error is in bound.

    The bound of the lateral sweeps (:data:`bladeshaft.solve.band.BACKWARD_ERROR_BOUND`);
    no number is written for a point beyond it.
    """
    from ..solve.band import BACKWARD_ERROR_BOUND

    return ~(sweep.residual > BACKWARD_ERROR_BOUND)


def _blade_share(sweep) -> np.ndarray:
    """(K, n) the flexible disks' ND = 0 modes' share of each mode's kinetic energy."""
    pick = [g for g, name in enumerate(sweep.groups) if name.endswith(" ND0")]
    return sweep.shares[:, pick, :].sum(axis=1)


def _in_range(speed: float, operating) -> bool | None:
    return None if operating is None else bool(operating[0] <= speed <= operating[1])


def torsional_axial_dict(result: AnalysisResult) -> dict:
    """``results.json``'s ``torsional_axial``: the family's curves, crossings and stability.

    Per-point lists ``[K][n]`` as the lateral ones (each row ascending in frequency at its
    speed, ``curve`` the 1-based tracked curve of each entry): ``frequency_hz``,
    ``growth_rate_1_s``, ``log_decrement``, ``damping_ratio`` (null for a mode that does
    not oscillate: a free twist or translation), ``unstable``, ``growth_rate_tolerance_1_s``,
    ``label`` (``"fan ND0 + shaft torsion"``), ``axial_share``, ``torsion_share``,
    ``blade_share`` (kinetic-energy shares of the shaft's ``w``, its ``theta_z`` and the
    disks' ND = 0 modes), ``backward_error``; ``curve_labels`` (one per curve), ``groups``,
    ``coordinates``, ``n_modes_reported``, ``engine_orders``, ``fixed_frequencies_hz``,
    ``coriolis``, ``centrifugal_stiffening``, ``solver`` (``"dense"``: every mode, or
    ``"band"``), ``count_method`` (per speed, how a band's count was confirmed; null for
    a dense sweep), ``any_unstable`` (every computed curve),
    ``resonances`` (``mode``, ``line`` ``"2x"`` / ``"100 Hz"``, ``order`` or
    ``fixed_frequency_hz`` (the other null), ``speed_rad_s``, ``speed_rpm``,
    ``frequency_hz``, ``label``, and with an operating range ``in_operating_range``),
    ``critical_speeds`` (crossings of the 1x line: ``mode``, ``speed_rad_s``,
    ``speed_rpm``, ``frequency_hz``, ``label``, ``damping_ratio``, ``log_decrement``) and
    ``verification`` (``max_backward_error``, ``backward_error_bound``, ``verified``,
    ``failed``).
    """
    from ..solve.band import BACKWARD_ERROR_BOUND

    family = result.torsional_axial
    an = result.spec.analysis
    sweep = family.reported
    ok = torsional_axial_verified(sweep)
    freq = np.where(ok, sweep.frequency_hz, np.nan)
    order = np.argsort(np.where(np.isfinite(freq), freq, np.inf), axis=1, kind="stable")
    take = lambda a: np.take_along_axis(np.asarray(a), order, axis=1)  # noqa: E731
    masked = lambda a: [_finite(r) for r in take(np.where(ok, a, np.nan))]  # noqa: E731
    groups = list(sweep.groups)
    share = {"axial_share": sweep.shares[:, groups.index("shaft axial"), :],
             "torsion_share": sweep.shares[:, groups.index("shaft torsion"), :],
             "blade_share": _blade_share(sweep)}
    finite = sweep.residual[np.isfinite(sweep.residual)]
    operating = an.operating_range_rad_s
    resonances = []
    for r in family.resonances:
        entry = {"mode": r.mode, "line": r.line, "order": r.order,
                 "fixed_frequency_hz": r.fixed_frequency_hz, "speed_rad_s": r.speed_rad_s,
                 "speed_rpm": rpm(r.speed_rad_s), "frequency_hz": r.frequency_hz,
                 "label": r.label}
        if operating is not None:
            entry["in_operating_range"] = _in_range(r.speed_rad_s, operating)
        resonances.append(entry)
    criticals = []
    for c in family.critical_speeds:
        zeta, logdec = family.at_crossing(c)
        criticals.append(_clean({"mode": c.mode, "speed_rad_s": c.speed_rad_s,
                                 "speed_rpm": rpm(c.speed_rad_s),
                                 "frequency_hz": c.frequency_hz, "label": c.label,
                                 "damping_ratio": zeta, "log_decrement": logdec}))
    bad = np.argwhere(~ok)
    return {
        "frame": "fixed",
        "speed_rad_s": _finite(sweep.speed_rad_s),
        "frequency_hz": masked(sweep.frequency_hz),
        "growth_rate_1_s": masked(sweep.growth_rate_1_s),
        "log_decrement": masked(sweep.log_decrement),
        "damping_ratio": masked(sweep.damping_ratio),
        "unstable": take(sweep.unstable & ok).tolist(),
        "growth_rate_tolerance_1_s": masked(sweep.growth_rate_tolerance_1_s),
        "curve": (order + 1).tolist(),
        "label": take(sweep.label).tolist(),
        **{k: [_finite(row) for row in take(v)] for k, v in share.items()},
        "backward_error": [_finite(row) for row in take(sweep.residual)],
        "curve_labels": sweep.curve_labels,
        "groups": groups,
        "coordinates": list(sweep.coordinates),
        "n_modes_reported": family.n_modes,
        "engine_orders": list(family.engine_orders),
        "fixed_frequencies_hz": list(family.fixed_frequencies_hz),
        "coriolis": an.coriolis,
        "centrifugal_stiffening": an.centrifugal_stiffening,
        "solver": "dense" if sweep.count_method is None else "band",
        "count_method": (None if sweep.count_method is None
                         else [str(m) for m in sweep.count_method]),
        "any_unstable": family.any_unstable,
        "resonances": resonances,
        "critical_speeds": criticals,
        "verification": {
            "max_backward_error": float(finite.max()) if finite.size else None,
            "backward_error_bound": BACKWARD_ERROR_BOUND,
            "verified": bad.size == 0,
            "failed": [{"speed_rad_s": float(sweep.speed_rad_s[i]), "mode": int(j) + 1}
                       for i, j in bad]},
    }


def write_torsional_axial_campbell_csv(path: str | Path, result: AnalysisResult) -> Path:
    """``torsional_axial_campbell.csv``: one row per speed and tracked curve.

    Columns ``speed_rad_s, speed_rpm, mode`` (the tracked curve, 1-based),
    ``frequency_hz, growth_rate_1_s, growth_rate_tolerance_1_s, log_decrement,
    damping_ratio, axial_share, torsion_share, blade_share, label, unstable`` (names as
    in ``results.json``'s ``torsional_axial``; empty cells where a point is unverified or
    a mode does not oscillate). The lateral ``campbell.csv`` is untouched.
    """
    import pandas as pd

    sweep = result.torsional_axial.reported
    ok = torsional_axial_verified(sweep)
    count, n = sweep.frequency_hz.shape

    def flat(a, mask=True):
        a = np.asarray(a)
        return (np.where(ok, a, np.nan) if mask else a).reshape(count * n)

    groups = list(sweep.groups)
    columns = {"speed_rad_s": np.repeat(sweep.speed_rad_s, n),
               "speed_rpm": rpm(np.repeat(sweep.speed_rad_s, n)),
               "mode": np.tile(np.arange(1, n + 1), count)}
    for name in ("frequency_hz", "growth_rate_1_s", "growth_rate_tolerance_1_s",
                 "log_decrement", "damping_ratio"):
        columns[name] = flat(getattr(sweep, name))
    columns["axial_share"] = flat(sweep.shares[:, groups.index("shaft axial"), :])
    columns["torsion_share"] = flat(sweep.shares[:, groups.index("shaft torsion"), :])
    columns["blade_share"] = flat(_blade_share(sweep))
    columns["label"] = flat(sweep.label, mask=False)
    columns["unstable"] = flat(sweep.unstable & ok, mask=False)
    path = Path(path)
    pd.DataFrame(columns).to_csv(path, index=False)
    return path


def write_torsional_axial_resonance_table(path: str | Path, result: AnalysisResult) -> Path:
    """``torsional_axial_resonances.csv``: the family's crossings, as ``results.json``'s.

    Columns ``mode, line, order, fixed_frequency_hz, speed_rad_s, speed_rpm,
    frequency_hz, in_operating_range, label`` (``order`` empty on a fixed-frequency
    line, ``fixed_frequency_hz`` empty on an engine-order one; ``in_operating_range``
    empty without an operating range). The lateral ``resonances.csv`` is untouched.
    """
    operating = result.spec.analysis.operating_range_rad_s
    lines = ["mode,line,order,fixed_frequency_hz,speed_rad_s,speed_rpm,frequency_hz,"
             "in_operating_range,label"]
    for r in result.torsional_axial.resonances:
        inside = _in_range(r.speed_rad_s, operating)
        lines.append(f"{r.mode},{r.line},{'' if r.order is None else r.order},"
                     f"{'' if r.fixed_frequency_hz is None else f'{r.fixed_frequency_hz:g}'},"
                     f"{r.speed_rad_s:.4f},{rpm(r.speed_rad_s):.2f},{r.frequency_hz:.4f},"
                     f"{'' if inside is None else inside},{r.label}")
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _stiffness_case(case: StiffnessCase) -> dict:
    doc = sweep_dict(case.coupled, character=False)
    doc.update(n_modes=case.n_modes, coriolis=case.coriolis)
    if getattr(case, "shaft", None) is not None:  # several shafts: the scaled spool
        doc["shaft"] = case.shaft
    doc["uncoupled"] = {name: sweep_dict(sw, character=False)
                        for name, sw in case.uncoupled.items()}
    return doc


def _disk_entries(rotor) -> list[dict]:
    from ..model import MountedDisk

    disks = []
    for i, d in enumerate(rotor.disks):
        entry = {"index": i, "station": d.station}
        if isinstance(d, MountedDisk):
            bd = d.disk
            entry.update(kind="flexible", n_blades=bd.n_blades, n_mode_pairs=bd.n_modes,
                         disk_frequency_hz=bd.frequency_hz.tolist(),
                         disk_mass_kg=bd.total_mass_kg,
                         polar_inertia_kg_m2=bd.polar_inertia_kg_m2,
                         diametral_inertia_kg_m2=bd.diametral_inertia_kg_m2)
        else:
            entry.update(kind="rigid", disk_mass_kg=d.mass_kg,
                         polar_inertia_kg_m2=d.polar_inertia_kg_m2,
                         diametral_inertia_kg_m2=d.diametral_inertia_kg_m2)
        disks.append(entry)
    return disks


def _bearing_entries(rotor) -> list[dict]:
    from ..shaft import COEFFICIENTS, MASS_COEFFICIENTS

    bearings = []
    for b in rotor.bearings:
        entry = {"station": b.station, "clamped": b.clamped, "tabulated": b.is_tabulated}
        if b.is_tabulated:
            entry["speeds_rad_s"] = b.speeds_rad_s.tolist()
        if not b.clamped and b.frequencies_rad_s is None:
            entry.update({k: np.ravel(getattr(b, k)).tolist() if b.is_tabulated
                          else float(getattr(b, k)) for k in COEFFICIENTS})
        elif not b.clamped:  # a frequency axis: each coefficient as given (scalar, 1-D, 2-D)
            entry["frequencies_rad_s"] = b.frequencies_rad_s.tolist()
            entry.update({k: np.asarray(getattr(b, k), dtype=float).tolist()
                          for k in COEFFICIENTS})
        if not b.clamped:
            entry.update(interpolation=b.interpolation, outside=b.outside)
            if b.has_mass:
                entry.update({k: np.asarray(getattr(b, k), dtype=float).tolist()
                              for k in MASS_COEFFICIENTS})
        bearings.append(entry)
    return bearings


def _shaft_summary(shaft) -> dict:
    """What the shaft is, in the model summary.

    The 4 x 4 support's kind (with a cantilever's EI and length), or beam elements, a
    shaft line of elements (``"elements"``) or matrices on stations.
    """
    from ..model import Shaft
    from ..shaft import BeamShaft, ElementShaft

    if isinstance(shaft, Shaft):
        return {"shaft_kind": shaft.kind, "shaft_EI_N_m2": shaft.ei_n_m2,
                "shaft_length_m": shaft.length_m}
    if isinstance(shaft, ElementShaft):
        return {"shaft_kind": "elements", "shaft_mass_kg": shaft.total_mass_kg,
                "shear": shaft.shear}
    beam = isinstance(shaft, BeamShaft)
    return {"shaft_kind": "beam" if beam else "matrices",
            "shaft_mass_kg": shaft.total_mass_kg if beam else None,
            "shear": shaft.shear if beam else None}


def _shaft_damping(rotor) -> dict | None:
    """The shaft's Rayleigh damping (``None`` without)."""
    d = rotor.shaft_damping
    return None if d is None else {"alpha_1_s": d.alpha_1_s, "beta_s": d.beta_s,
                                   "frame": d.frame}


def _coupled_summary(result: AnalysisResult) -> dict:
    """Several shafts: ``rotor = "coupled"``, each spool's parts, the intershaft bearings."""
    from types import SimpleNamespace

    coupled, an = result.spec.rotor, result.spec.analysis
    spools = []
    for s in coupled.spools:
        rotor = s.rotor
        entry = {"name": s.name, "speed_ratio": s.speed_ratio, **_shaft_summary(rotor.shaft),
                 "n_stations": rotor.n_stations, "positions_m": rotor.positions_m.tolist(),
                 "disks": _disk_entries(rotor), "bearings": _bearing_entries(rotor),
                 "shaft_damping": _shaft_damping(rotor)}
        for disk, d in zip(entry["disks"], rotor.disks, strict=True):
            disk["name"] = getattr(d, "name", None)
        spools.append(entry)
    intershaft = []
    for ib in coupled.intershaft_bearings:
        (entry,) = _bearing_entries(SimpleNamespace(bearings=[ib.bearing]))
        del entry["station"], entry["clamped"]
        intershaft.append({"name": ib.label, "shafts": list(ib.shafts),
                           "stations": list(ib.stations), **entry})
    first = coupled.spools[0].rotor
    return {
        "rotor": "coupled",
        "spools": spools,
        "intershaft_bearings": intershaft,
        "n_modes_reported": an.n_modes,
        "coriolis": an.coriolis,
        "centrifugal_stiffening": an.centrifugal_stiffening,
        "engine_orders": list(an.engine_orders),
        "spool_engine_orders": {name: list(ks) for name, ks in an.spool_engine_orders},
        "rotor_rayleigh_damping": (None if first.rayleigh_damping is None else {
            "alpha_1_s": first.rayleigh_damping.alpha_1_s,
            "beta_s": first.rayleigh_damping.beta_s}),
    }


def _model_summary(result: AnalysisResult) -> dict:
    """The rotor's parts, and the one bladed disk's numbers when it has exactly one.

    Several shafts (a :class:`~bladeshaft.model.spools.CoupledRotor`): ``rotor =
    "coupled"``, ``spools`` (each its ``name``, ``speed_ratio`` and the one-rotor keys),
    ``intershaft_bearings`` and ``spool_engine_orders``; ``engine_orders`` is the
    reference shaft's.
    """
    if getattr(result.spec.analysis, "spool_engine_orders", None) is not None:
        return _coupled_summary(result)
    rotor, an = result.spec.rotor, result.spec.analysis
    out = {
        "rotor": "single station" if rotor.n_stations == 1 else "whole",
        **_shaft_summary(rotor.shaft),
        "n_stations": rotor.n_stations,
        "positions_m": rotor.positions_m.tolist(),
        "disks": _disk_entries(rotor),
        "bearings": _bearing_entries(rotor),
        "n_modes_reported": an.n_modes,
        "coriolis": an.coriolis,
        "centrifugal_stiffening": an.centrifugal_stiffening,
        "engine_orders": list(an.engine_orders),
        "shaft_damping": _shaft_damping(rotor),
        "rotor_rayleigh_damping": (None if rotor.rayleigh_damping is None else {
            "alpha_1_s": rotor.rayleigh_damping.alpha_1_s,
            "beta_s": rotor.rayleigh_damping.beta_s}),
    }
    disk = rotor.disk
    if disk is not None:
        out.update(n_blades=disk.n_blades, n_mode_pairs=disk.n_modes,
                   disk_frequency_hz=disk.frequency_hz.tolist(),
                   disk_mass_kg=disk.total_mass_kg,
                   disk_static_moment_kg_m=disk.static_moment_kg_m,
                   polar_inertia_kg_m2=disk.polar_inertia_kg_m2,
                   diametral_inertia_kg_m2=disk.diametral_inertia_kg_m2)
    return out


def provenance(result: AnalysisResult, command: str | None = None) -> dict:
    """Where a result came from: package, model file and its SHA-256, date, command."""
    from .._version import __version__

    path = Path(result.spec.path)
    try:
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        digest = None
    return {
        "package": "bladeshaft",
        "version": __version__,
        "model_file": str(path),
        "model_sha256": digest,
        "created_utc": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "command": command,
        "python": platform.python_version(),
    }


def results_document(result: AnalysisResult, *, command: str | None = None) -> dict:
    """The ``results.json`` document of an analysis (contract keys, then extensions).

    ``status`` is ``"complete"`` when every sweep's eigenpairs pass their check
    (:func:`sweep_verification`), else ``"unverified"``: the document is written last into
    a folder that only becomes visible once every output is in it
    (:mod:`bladeshaft.outputs.folder`).
    """
    if result.campbell is None:  # motion = "torsional_axial": no lateral family
        return _torsional_axial_document(result, command)
    out = sweep_dict(result.reported)
    out["any_unstable"] = bool(result.campbell.unstable.any())
    out["band"] = band_summary(result)
    out["bearing_frequency"] = bearing_frequency_summary(result)
    out["coordinates"] = list(result.campbell.coordinates)
    out["resonances"] = [asdict(r) for r in result.resonances]
    if result.campbell.frame == "fixed":
        out["critical_speeds"] = [_clean(asdict(c)) for c in result.critical_speeds]
    if result.critical_speed_map is not None:
        cmap = result.critical_speed_map
        out["critical_speed_map"] = {
            "definition": "undamped synchronous critical speeds, every bearing replaced by an "
                          "isotropic undamped one of stiffness k (clamps kept)",
            "stiffness_n_m": _finite(cmap.stiffness_n_m),
            "forward_rad_s": [_finite(r) for r in cmap.forward_rad_s],
            "backward_rad_s": [_finite(r) for r in cmap.backward_rad_s],
            "max_speed_rad_s": cmap.max_speed_rad_s,
        }
    if result.uncoupled.items():
        out["uncoupled"] = {name: sweep_dict(sw) for name, sw in result.uncoupled.items()}
    if result.stiffness_cases:
        out["stiffness_sweeps"] = [_stiffness_case(c) for c in result.stiffness_cases]
    out["model"] = _model_summary(result)
    if result.convergence:
        first = result.convergence[0]
        out["convergence"] = {
            "speed_rad_s": first.speed_rad_s,
            "frame": "rotating (rigid shaft)",
            "n_modes": list(range(1, first.frequency_hz.shape[0] + 1)),
            "frequency_hz": {c.stiffening_source: [_finite(row) for row in c.frequency_hz]
                             for c in result.convergence},
        }
        if result.strip_convergence is not None:
            strips = result.strip_convergence
            out["convergence"]["strips"] = {
                "n_radial_n_tangential": [list(c) for c in strips.counts],
                "frequency_hz": [_finite(row) for row in strips.frequency_hz],
            }
    if result.interference is not None:
        diagram = result.interference
        out["interference"] = {
            "frame": diagram.frame,
            "speed_rad_s": _finite(diagram.speeds_rad_s),
            "nodal_diameter": [int(k) for k in diagram.nodal_diameters],
            "frequency_hz": diagram.frequency_hz.tolist(),
            "margins": [asdict(m) for m in result.margins],
        }
    operating = result.spec.analysis.operating_range_rad_s
    if operating is not None:
        low, high = operating
        out["operating_range_rad_s"] = [low, high]
        for entry in out["resonances"]:
            entry["in_operating_range"] = bool(low <= entry["speed_rad_s"] <= high)
    if result.spool_responses:
        out["spool_unbalance_response"] = spool_response_summary(result)
    if getattr(result, "spool_harmonic_responses", ()):
        out["spool_harmonic_response"] = spool_harmonic_summary(result)
    frf = getattr(result, "spool_frf", None)
    if frf is not None:
        finite = frf.relative_residual[np.isfinite(frf.relative_residual)]
        out["spool_frf"] = {
            "input_shaft": frf.input_shaft, "input_station": frf.input_station,
            "input_coordinate": frf.input_coordinate,
            "speed_rad_s": _finite(frf.speed_rad_s), "frequency_hz": _finite(frf.frequency_hz),
            "stations": [{"shaft": a, "station": int(b)} for a, b in frf.stations],
            "max_relative_residual": float(finite.max()) if finite.size else None,
            "verified": bool(frf.verified.all())}
    if getattr(result, "torsional_axial", None) is not None:  # motion = "all"
        out["motion"] = result.spec.analysis.motion
        out["torsional_axial"] = torsional_axial_dict(result)
    failures = (unverified_sweeps(result) + spool_response_failures(result)
                + _torsional_axial_response_entry(out, result))
    out["status"] = "complete" if not failures else "unverified"
    if failures:  # which sweeps, speeds and modes failed their check (no numbers there)
        out["unverified"] = failures
    out["provenance"] = provenance(result, command)
    out["units"] = {name: units_of(name) for name in _UNITS}
    return out


def _torsional_axial_document(result: AnalysisResult, command: str | None) -> dict:
    """``results.json`` of ``motion = "torsional_axial"``: the family, no lateral keys.

    ``motion``, ``torsional_axial`` (:func:`torsional_axial_dict`), ``model``,
    ``operating_range_rad_s``, ``status`` / ``unverified``, ``provenance``, ``units``; the
    lateral contract keys (``frequency_hz``, ``whirl``, ...) are absent, as no lateral
    family was solved (a reader of the lateral keys fails by name, never reads torsional
    curves as whirling ones).
    """
    out = {"motion": result.spec.analysis.motion,
           "torsional_axial": torsional_axial_dict(result),
           "model": _model_summary(result)}
    operating = result.spec.analysis.operating_range_rad_s
    if operating is not None:
        out["operating_range_rad_s"] = list(operating)
    failures = unverified_sweeps(result) + _torsional_axial_response_entry(out, result)
    out["status"] = "complete" if not failures else "unverified"
    if failures:
        out["unverified"] = failures
    out["provenance"] = provenance(result, command)
    out["units"] = {name: units_of(name) for name in _UNITS}
    return out


def _torsional_axial_response_entry(out: dict, result: AnalysisResult) -> list[str]:
    """``out["torsional_axial_response"]`` (axial forces, torques), when there are any.

    Returns its failed checks (unverified solves), for the document's ``status``.
    """
    if not getattr(result, "torsional_axial_responses", ()):
        return []
    from .torsional_axial_response import (
        torsional_axial_response_failures,
        torsional_axial_response_summary,
    )

    out["torsional_axial_response"] = torsional_axial_response_summary(result)
    return torsional_axial_response_failures(result)


_UNITS = ("speed_rad_s", "frequency_hz", "growth_rate_1_s", "growth_rate_tolerance_1_s",
          "shaft_share", "log_decrement", "damping_ratio", "forward_fraction", "speed_rpm",
          "stiffness_n_m", "stiffness_scale")
"""The quantities whose units ``results.json`` lists (:mod:`bladeshaft.units`)."""


def write_results(path: str | Path, document: dict) -> Path:
    """Write ``document`` as compact JSON; the caller decides about overwriting."""
    path = Path(path)
    path.write_text(json.dumps(document, separators=(",", ":"), allow_nan=False) + "\n",
                    encoding="utf-8")
    return path


def write_resonance_table(path: str | Path, result: AnalysisResult) -> Path:
    """The resonance table as CSV, in the names of ``results.json``'s resonances.

    Columns ``mode, order, speed_rad_s, speed_rpm, frequency_hz, whirl,
    in_operating_range, label``; with several shafts a last column ``shaft`` (the spool
    whose order it is).
    """
    operating = result.spec.analysis.operating_range_rad_s
    low, high = operating or (-np.inf, np.inf)
    spools = getattr(result.spec.analysis, "spool_engine_orders", None) is not None
    lines = ["mode,order,speed_rad_s,speed_rpm,frequency_hz,whirl,in_operating_range,label"
             + (",shaft" if spools else "")]
    for r in result.resonances:
        lines.append(f"{r.mode},{r.order},{r.speed_rad_s:.4f},{rpm(r.speed_rad_s):.2f},"
                     f"{r.frequency_hz:.4f},{r.whirl},"
                     f"{'' if operating is None else low <= r.speed_rad_s <= high},{r.label}"
                     + (f",{r.shaft}" if spools else ""))
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def spool_response_failures(result: AnalysisResult) -> list[str]:
    """One phrase per solve set of several shafts beyond its bound.

    Each shaft's unbalance response, and the ``[frf]``.
    """
    out = []
    for r in result.spool_responses:
        bad = r.speed_rad_s[~r.verified]
        if bad.size:
            out.append(f"unbalance response of shaft {r.shaft}: the solves at "
                       + ", ".join(f"{v:g}" for v in bad[:5])
                       + (f" and {bad.size - 5} more" if bad.size > 5 else "") + " rad/s")
    for r in getattr(result, "spool_harmonic_responses", ()):
        bad = r.speed_rad_s[~r.verified]
        if bad.size:
            out.append(f"harmonic response of shaft {r.shaft} ({r.excitation.name}): the "
                       "solves at " + ", ".join(f"{v:g}" for v in bad[:5])
                       + (f" and {bad.size - 5} more" if bad.size > 5 else "") + " rad/s")
    frf = getattr(result, "spool_frf", None)
    if frf is not None and not frf.verified.all():
        out.append(f"frf of several shafts at {int((~frf.verified).sum())} (speed, "
                   "frequency) points")
    return out


def _spool_stations_summary(r, stations) -> list[dict]:
    out = []
    for shaft, station in stations:
        major, minor, _, forward = r.orbit(shaft, station)
        out.append({"shaft": shaft, "station": int(station), "major_m": _finite(major),
                    "minor_m": _finite(minor), "forward": [bool(f) for f in forward]})
    return out


def spool_harmonic_summary(result: AnalysisResult) -> list[dict]:
    """Several shafts: ``spool_harmonic_response`` of ``results.json``.

    Per shaft and order (or fixed frequency) of its ``[[harmonic_load]]`` tables:
    ``shaft`` (the loads'), ``excitation`` (its name, ``order 2`` or ``30 Hz``), ``order``
    (times that shaft's speed) or ``fixed_frequency_hz`` (the other ``null``),
    ``speed_ratio``, ``speed_rad_s`` [K] (reference), ``frequency_hz`` [K],
    ``max_relative_residual``, ``verified`` and ``stations`` as
    ``spool_unbalance_response``'s; every point in ``spool_harmonic_response.csv``.
    """
    spec = result.spec.spool_response
    out = []
    for r in result.spool_harmonic_responses:
        finite = r.relative_residual[np.isfinite(r.relative_residual)]
        out.append({"shaft": r.shaft, "excitation": r.excitation.name,
                    "order": r.excitation.order,
                    "fixed_frequency_hz": r.excitation.frequency_hz,
                    "speed_ratio": r.speed_ratio, "speed_rad_s": _finite(r.speed_rad_s),
                    "frequency_hz": _finite(r.frequency_hz),
                    "max_relative_residual": float(finite.max()) if finite.size else None,
                    "verified": bool(r.verified.all()),
                    "stations": _spool_stations_summary(r, spec.stations)})
    return out


def _orbit_rows(response, stations):
    """CSV cells ``speed_rad_s .. forward`` of a spool response, station by station."""
    for shaft, station in stations:
        amp = response.station(shaft, station)
        major, minor, _, forward = response.orbit(shaft, station)
        for k, speed in enumerate(response.speed_rad_s):
            u, v = amp[k, 0], amp[k, 1]
            yield (f"{speed:.6g},{rpm(speed):.6g},{response.frequency_hz[k]:.6g},{shaft},"
                   f"{station},{abs(u):.6e},{np.angle(u) + 0.0:.6f},{abs(v):.6e},"
                   f"{np.angle(v) + 0.0:.6f},{major[k]:.6e},{minor[k]:.6e},{bool(forward[k])}")


def write_spool_harmonic_table(path: str | Path, result: AnalysisResult) -> Path:
    """Several shafts: every point of each shaft's harmonic-load response as CSV.

    Columns ``load_shaft, excitation, speed_rad_s, speed_rpm, frequency_hz, shaft,
    station, u_amplitude_m, u_phase_rad, v_amplitude_m, v_phase_rad, major_m, minor_m,
    forward``: the shaft whose loads act, their excitation's name (``order 2``, ``30 Hz``),
    then as ``spool_response.csv``.
    """
    lines = ["load_shaft,excitation,speed_rad_s,speed_rpm,frequency_hz,shaft,station,"
             "u_amplitude_m,u_phase_rad,v_amplitude_m,v_phase_rad,major_m,minor_m,forward"]
    stations = result.spec.spool_response.stations
    for r in result.spool_harmonic_responses:
        lines += [f"{r.shaft},{r.excitation.name},{row}" for row in _orbit_rows(r, stations)]
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def spool_response_summary(result: AnalysisResult) -> list[dict]:
    """Several shafts: ``spool_unbalance_response`` of ``results.json``.

    Per shaft with unbalances: ``shaft``, ``speed_ratio``, ``speed_rad_s`` [K] (reference),
    ``frequency_hz`` [K] (its excitation, ``|r| speed / 2 pi``), ``max_relative_residual``,
    ``verified``, and ``stations``: per reported ``(shaft, station)`` its orbit's
    ``major_m`` and ``minor_m`` [K] semi-axes and ``forward`` [K] (turning with ``+Z``);
    every point in ``spool_response.csv``.
    """
    spec = result.spec.spool_response
    out = []
    for r in result.spool_responses:
        stations = []
        for shaft, station in spec.stations:
            major, minor, _, forward = r.orbit(shaft, station)
            stations.append({"shaft": shaft, "station": int(station),
                             "major_m": _finite(major), "minor_m": _finite(minor),
                             "forward": [bool(f) for f in forward]})
        finite = r.relative_residual[np.isfinite(r.relative_residual)]
        out.append({"shaft": r.shaft, "speed_ratio": r.speed_ratio,
                    "speed_rad_s": _finite(r.speed_rad_s),
                    "frequency_hz": _finite(r.frequency_hz),
                    "max_relative_residual": float(finite.max()) if finite.size else None,
                    "verified": bool(r.verified.all()), "stations": stations})
    return out


def write_spool_response_table(path: str | Path, result: AnalysisResult) -> Path:
    """Several shafts: every point of each shaft's unbalance response as CSV.

    Columns ``unbalance_shaft, speed_rad_s, speed_rpm, frequency_hz, shaft, station,
    u_amplitude_m, u_phase_rad, v_amplitude_m, v_phase_rad, major_m, minor_m, forward``:
    the shaft whose unbalances act, the reference speed, their frequency, and the reported
    station's fixed-frame ``u, v`` (``x(t) = Re(X e^(i 2 pi f t))``) and orbit.
    """
    lines = ["unbalance_shaft,speed_rad_s,speed_rpm,frequency_hz,shaft,station,"
             "u_amplitude_m,u_phase_rad,v_amplitude_m,v_phase_rad,major_m,minor_m,forward"]
    stations = result.spec.spool_response.stations
    for r in result.spool_responses:
        lines += [f"{r.shaft},{row}" for row in _orbit_rows(r, stations)]
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def write_spool_frf_table(path: str | Path, result: AnalysisResult) -> Path:
    """Several shafts: every receptance of ``[frf]`` as CSV.

    Columns ``speed_rad_s, speed_rpm, frequency_hz, shaft, station``, then for each of
    ``u, v`` [m per unit load] and ``phi_x, phi_y`` [rad per unit load] its
    ``<dof>_amplitude`` and ``<dof>_phase_rad`` (``x(t) = Re(X e^(i 2 pi f t))``), then
    ``relative_residual`` of the solve.
    """
    frf = result.spool_frf
    dofs = ("u", "v", "phi_x", "phi_y")
    lines = ["speed_rad_s,speed_rpm,frequency_hz,shaft,station,"
             + ",".join(f"{d}_amplitude,{d}_phase_rad" for d in dofs) + ",relative_residual"]
    for p, speed in enumerate(frf.speed_rad_s):
        for q, f in enumerate(frf.frequency_hz):
            for s, (shaft, station) in enumerate(frf.stations):
                x = frf.receptance[p, q, s]
                lines.append(f"{speed:.6g},{rpm(speed):.6g},{f:.6g},{shaft},{station},"
                             + ",".join(f"{abs(v):.6e},{np.angle(v) + 0.0:.6f}" for v in x)
                             + f",{frf.relative_residual[p, q]:.3e}")
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def write_analysis(out_dir: str | Path, result: AnalysisResult, *,
                   command: str | None = None) -> dict:
    """The data files of an analysis into ``out_dir``; returns the ``results.json`` document.

    ``results.json``, ``resonances.csv``, and the Campbell sweep as ``campbell.nc`` and
    ``campbell.csv`` (:mod:`bladeshaft.outputs.labelled`); with ``motion`` not lateral
    also ``torsional_axial_campbell.csv`` and ``torsional_axial_resonances.csv``, and with
    ``motion = "torsional_axial"`` only those and ``results.json``.
    """
    from .labelled import write_campbell_csv, write_campbell_netcdf

    out = Path(out_dir)
    document = results_document(result, command=command)
    if getattr(result, "torsional_axial", None) is not None:  # motion not lateral
        write_torsional_axial_campbell_csv(out / "torsional_axial_campbell.csv", result)
        write_torsional_axial_resonance_table(out / "torsional_axial_resonances.csv", result)
    if getattr(result, "torsional_axial_responses", ()):
        from .torsional_axial_response import write_torsional_axial_response_table

        write_torsional_axial_response_table(out / "torsional_axial_response.csv", result)
    if result.campbell is None:  # motion = "torsional_axial": no lateral files
        write_results(out / "results.json", document)
        return document
    write_resonance_table(out / "resonances.csv", result)
    if result.spool_responses:
        write_spool_response_table(out / "spool_response.csv", result)
    if getattr(result, "spool_harmonic_responses", ()):
        write_spool_harmonic_table(out / "spool_harmonic_response.csv", result)
    if getattr(result, "spool_frf", None) is not None:
        write_spool_frf_table(out / "spool_frf.csv", result)
    write_campbell_csv(out / "campbell.csv", result.campbell)
    provenance_attrs = {f"provenance_{k}": v for k, v in document["provenance"].items()}
    write_campbell_netcdf(out / "campbell.nc", result.campbell, attrs=provenance_attrs)
    write_results(out / "results.json", document)
    return document

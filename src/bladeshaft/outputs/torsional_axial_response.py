"""``torsional_axial_response.csv`` and ``results.json``'s ``torsional_axial_response``.

The steady state under the model file's axial forces and torques (``[[harmonic_load]]``
of direction ``"axial"`` / ``"torsion"``; :mod:`bladeshaft.response.torsional_axial`),
one entry per order (or fixed frequency). Convention ``x(t) = Re(X exp(i w t))``, phase
``angle(X)`` [rad] (a lead), as the lateral response.

``results.json`` key ``torsional_axial_response``: a list, per line, of ``line`` (``"2x"``,
``"100 Hz"``), ``order`` or ``fixed_frequency_hz`` (the other null), ``loads`` (each
``station``, ``axial_force_n``, ``torque_n_m``, ``phase_rad``), ``speed_rad_s`` [K],
``speed_rpm`` [K], ``frequency_hz`` [K], ``stations`` [S], ``station_z_m`` [S],
``w_amplitude_m``, ``w_phase_rad``, ``theta_z_amplitude_rad``, ``theta_z_phase_rad``
[K][S], ``span_torque_amplitude_n_m`` [K][S-1] (the shaft's elastic torque
``(G J / L)(theta_{k+1} - theta_k)`` in span ``k``), ``couplings`` (names) and
``coupling_torque_amplitude_n_m`` [K][C], ``blades`` (per flexible disk: ``disk``,
``index``, ``station``, ``tip_point``, ``tip_position_m``, ``tip_amplitude_m`` [K] and
``max_amplitude_m`` [K], the peak of the ND = 0 elastic displacement relative to the hub
frame, the same on every blade), ``peak`` (the largest ``theta_z`` and ``w`` amplitude
over the speeds and stations, with ``speed_rad_s`` and ``station``), ``relative_residual``
[K], ``verification`` (as ``response.json``'s: the numbers of a failed speed are null) and
``unstable_speeds_rad_s``: the speeds where the torsional/axial family of the same run is
unstable (:meth:`bladeshaft.analysis.TorsionalAxialResult.unstable_at`: a steady state
there means nothing, the free vibration grows), ``[]`` when it is stable at every one,
null when the run has no such sweep.

``torsional_axial_response.csv``: one row per line and speed, the columns ``line,
speed_rad_s, speed_rpm, frequency_hz``, then per station ``s`` ``w_<s>_amplitude_m,
w_<s>_phase_rad, theta_z_<s>_amplitude_rad, theta_z_<s>_phase_rad``, per span
``span_<k>_torque_amplitude_n_m, span_<k>_torque_phase_rad``, per coupling ``j``
``coupling_<j>_torque_amplitude_n_m, ..._phase_rad``, per flexible disk ``<disk>_tip_
amplitude_m, <disk>_max_amplitude_m``, and ``relative_residual`` (units in every name).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..response.system import RESIDUAL_BOUND
from ..units import rpm

__all__ = ["torsional_axial_response_failures", "torsional_axial_response_summary",
           "unstable_response_speeds", "write_torsional_axial_response_table"]


def _floats(values) -> list:
    return [None if not math.isfinite(float(v)) else float(v) for v in np.ravel(values)]


def _masked(values, ok) -> list:
    """Rows of a (K, ...) array as lists, a failed speed's entries null."""
    a = np.asarray(values, dtype=float)
    return [_floats(row) if good else [None] * int(np.prod(a.shape[1:]))
            for row, good in zip(a.reshape(a.shape[0], -1), ok, strict=True)]


def _peak(r, values: np.ndarray, ok: np.ndarray) -> dict | None:
    a = np.where(ok[:, None], np.abs(values), 0.0)
    if not np.any(a > 0):
        return None
    k, s = np.unravel_index(int(np.argmax(a)), a.shape)
    return {"amplitude": float(a[k, s]), "speed_rad_s": float(r.speed_rad_s[k]),
            "station": int(r.stations[s])}


def _entry(r, coupling_names, unstable=None) -> dict:
    ok = r.verified
    finite = r.relative_residual[np.isfinite(r.relative_residual)]
    failed = r.speed_rad_s[~ok]
    twist, axial = _peak(r, r.twist_rad, ok), _peak(r, r.axial_m, ok)
    return {
        "line": r.line, "order": r.order, "fixed_frequency_hz": r.fixed_frequency_hz,
        "loads": [{"station": ld.station, "axial_force_n": ld.axial_force_n,
                   "torque_n_m": ld.torque_n_m, "phase_rad": ld.phase_rad} for ld in r.loads],
        "speed_rad_s": _floats(r.speed_rad_s), "speed_rpm": _floats(rpm(r.speed_rad_s)),
        "frequency_hz": _floats(r.frequency_hz),
        "stations": [int(s) for s in r.stations], "station_z_m": _floats(r.station_z_m),
        "w_amplitude_m": _masked(np.abs(r.axial_m), ok),
        "w_phase_rad": _masked(np.angle(r.axial_m), ok),
        "theta_z_amplitude_rad": _masked(np.abs(r.twist_rad), ok),
        "theta_z_phase_rad": _masked(np.angle(r.twist_rad), ok),
        "span_torque_amplitude_n_m": _masked(np.abs(r.span_torque_n_m), ok),
        "span_torque_phase_rad": _masked(np.angle(r.span_torque_n_m), ok),
        "couplings": list(coupling_names),
        "coupling_torque_amplitude_n_m": _masked(np.abs(r.coupling_torque_n_m), ok),
        "blades": [{"disk": b.name, "index": b.index, "station": b.station,
                    "tip_point": b.tip_point, "tip_position_m": _floats(b.tip_position_m),
                    "tip_amplitude_m": [v[0] for v in _masked(b.tip_amplitude_m[:, None], ok)],
                    "max_amplitude_m": [v[0] for v in _masked(b.max_amplitude_m[:, None], ok)]}
                   for b in r.blades],
        "peak": {"theta_z_rad": twist, "w_m": axial},
        "relative_residual": _floats(r.relative_residual),
        "verification": {"max_relative_residual": float(finite.max()) if finite.size else None,
                         "residual_bound": RESIDUAL_BOUND, "verified": bool(ok.all()),
                         "failed_speeds_rad_s": _floats(failed)},
        "unstable_speeds_rad_s": (None if unstable is None
                                  else _floats(r.speed_rad_s[unstable])),
    }


def unstable_response_speeds(result, response) -> np.ndarray | None:
    """(K,) mask of ``response``'s speeds where the run's torsional/axial family is unstable.

    As ``unstable_speeds_rad_s`` (module docstring); ``None`` without that family's sweep.
    """
    family = getattr(result, "torsional_axial", None)
    return None if family is None else family.unstable_at(response.speed_rad_s)


def _coupling_names(rotor) -> list[str]:
    return [c.label for c in rotor.torsional_couplings]


def torsional_axial_response_summary(result) -> list[dict]:
    """``results.json``'s ``torsional_axial_response`` (module docstring)."""
    names = _coupling_names(result.spec.rotor)
    return [_entry(r, names, unstable_response_speeds(result, r))
            for r in result.torsional_axial_responses]


def torsional_axial_response_failures(result) -> list[str]:
    """What failed its check, for ``results.json``'s ``unverified``."""
    out = []
    for r in getattr(result, "torsional_axial_responses", ()):
        bad = r.speed_rad_s[~r.verified]
        if bad.size:
            out.append(f"torsional/axial response {r.line}: the solve at "
                       f"{', '.join(f'{v:g}' for v in bad[:5])} rad/s fails its residual "
                       f"bound {RESIDUAL_BOUND:g}")
    return out


def _cells(values: np.ndarray, ok: bool) -> list[str]:
    """``amplitude,phase`` cells of complex values (empty for a failed speed)."""
    if not ok:
        return ["", ""] * values.size
    return [c for v in values for c in (f"{abs(v):.6e}", f"{np.angle(v) + 0.0:.6f}")]


def write_torsional_axial_response_table(path: str | Path, result) -> Path:
    """``torsional_axial_response.csv`` (module docstring): one row per line and speed."""
    responses = result.torsional_axial_responses
    first = responses[0]
    n = first.stations.size
    header = ["line", "speed_rad_s", "speed_rpm", "frequency_hz"]
    for s in first.stations:
        header += [f"w_{s}_amplitude_m", f"w_{s}_phase_rad", f"theta_z_{s}_amplitude_rad",
                   f"theta_z_{s}_phase_rad"]
    for k in range(n - 1):
        header += [f"span_{k}_torque_amplitude_n_m", f"span_{k}_torque_phase_rad"]
    for j in range(first.coupling_torque_n_m.shape[1]):
        header += [f"coupling_{j}_torque_amplitude_n_m", f"coupling_{j}_torque_phase_rad"]
    for b in first.blades:
        header += [f"{b.name}_tip_amplitude_m", f"{b.name}_max_amplitude_m"]
    header.append("relative_residual")
    lines = [",".join(header)]
    for r in responses:
        ok = r.verified
        for k, speed in enumerate(r.speed_rad_s):
            row = [r.line, f"{speed:.6g}", f"{rpm(speed):.6g}", f"{r.frequency_hz[k]:.6g}"]
            for s in range(n):
                row += _cells(r.axial_m[k, s:s + 1], ok[k]) + _cells(r.twist_rad[k, s:s + 1],
                                                                     ok[k])
            row += _cells(r.span_torque_n_m[k], ok[k])
            row += _cells(r.coupling_torque_n_m[k], ok[k])
            for b in r.blades:
                row += ([f"{b.tip_amplitude_m[k]:.6e}", f"{b.max_amplitude_m[k]:.6e}"]
                        if ok[k] else ["", ""])
            row.append(f"{r.relative_residual[k]:.3e}")
            lines.append(",".join(row))
    path = Path(path)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path

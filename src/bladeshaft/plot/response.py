"""Forced-response figures: Bode, polar, orbits, blade amplitude and stress, crossings, FRF."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..styles import (
    CURVE_COLOURS,
    ENGINE_ORDER_COLOUR,
    UNSTABLE_COLOUR,
    curve_style,
)
from ._common import (
    _CURVE_LW,
    _UM,
    _axes,
    _finish,
    _labelled,
    _positive,
    _proxy,
    _range_entries,
    _rpm_axis,
    _with_gaps,
)

if TYPE_CHECKING:
    from ..resonance import Resonance
    from ..response import CrossingPeak, ForcedResponse, FrequencyResponse

__all__ = ["bode_diagram", "polar_diagram", "orbit_diagram", "blade_amplitude_diagram",
           "blade_stress_diagram", "crossing_diagram", "frf_diagram", "spool_response_diagram",
           "torsional_axial_response_diagram"]

MAX_SPOOL_CURVES = 12
"""Most curves of :func:`spool_response_diagram` (the first stations given)."""


def _blade_label(blade, disk_names) -> str:
    """A bladed disk's legend name: its name or index, station and blade count."""
    return (f"{_disk_name(blade.index, disk_names)}, station {blade.station}, "
            f"{blade.n_blades} blades")


def _disk_name(index: int, names: Mapping[int, str] | None) -> str:
    """``"fan (disk 0)"`` for a named disk, ``"disk 0"`` otherwise."""
    name = (names or {}).get(index)
    return f"{name} (disk {index})" if name else f"disk {index}"


def _stations(response, stations):
    if stations is None:
        return list(range(response.stations.size))
    where = {int(s): j for j, s in enumerate(response.stations)}
    missing = [s for s in stations if s not in where]
    if missing:
        raise ValueError(f"stations {missing} are not in the response "
                         f"({response.stations.tolist()})")
    return [where[s] for s in stations]


def _excitation_label(response: ForcedResponse) -> str:
    e = response.excitation
    if e.order is not None:
        return f"{e.name} ({e.order:g}x the speed)"
    return f"{e.name} (fixed {e.frequency_hz:g} Hz)"


def bode_diagram(response: ForcedResponse, *, stations: Sequence[int] | None = None, ax=None,
                 rpm_axis: bool = True, log: bool = False, title: str | None = None):
    """Amplitude [µm] and phase of ``u`` (solid) and ``v`` (dashed) against spin speed.

    Parameters
    ----------
    response : ForcedResponse
    stations : sequence of int, optional
        Stations drawn (default all of the response), one colour each.
    ax : pair of Axes, optional
        Amplitude and phase axes (a new two-panel figure when ``None``).
    rpm_axis : bool
        A second speed axis in rpm on top.
    log : bool
        A logarithmic amplitude axis (default linear, from zero: a peak reads as it is).

    Returns
    -------
    numpy.ndarray of two Axes
        The amplitude axes (with the legend) first.
    """
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(2, 1, figsize=(10.5, 7.2), sharex=True,
                               gridspec_kw={"height_ratios": [3, 2]})
        fig.subplots_adjust(left=0.085, right=0.69, bottom=0.08, top=0.88, hspace=0.08)
    amp, phase = ax
    speed = response.speed_rad_s
    for c, j in enumerate(_stations(response, stations)):
        colour, solid, dashed = curve_style(c)
        s = int(response.stations[j])
        for k, (name, ls) in enumerate((("u", solid), ("v", dashed))):
            x = response.amplitude[:, j, k]
            shown = np.abs(x) * _UM
            amp.plot(speed, _positive(shown) if log else shown, ls=ls, color=colour,
                     lw=_CURVE_LW, label=f"station {s}: {name}")
            moving = np.abs(x) > 0
            angle = np.full(speed.shape, np.nan)
            angle[moving] = np.degrees(np.unwrap(np.angle(x[moving])))
            phase.plot(speed, angle, ls=ls, color=colour, lw=1.0)
    if log:
        amp.set_yscale("log")
    else:
        amp.set_ylim(bottom=0.0)
    amp.set_xlim(speed[0], speed[-1])
    low, high = phase.get_ylim()
    phase.set_yticks(np.arange(90 * np.floor(low / 90), 90 * np.ceil(high / 90) + 1, 90))
    if rpm_axis:
        _rpm_axis(amp)
    _finish(amp, _labelled(amp), xlabel="", ylabel="amplitude |U|, |V| [µm]",
            title=title or f"Bode diagram: {_excitation_label(response)}", which="both")
    phase.set_xlabel("spin speed Ω [rad/s]")
    phase.set_ylabel("phase angle(U), angle(V), unwrapped [deg]")
    phase.grid(alpha=0.3)
    return np.array([amp, phase])


def polar_diagram(response: ForcedResponse, *, station: int | None = None, ax=None,
                  labels: int = 8, title: str | None = None):
    """Polar (Nyquist) plot: the complex amplitudes ``U`` and ``V`` of one station over speed.

    ``Re`` against ``Im`` [µm], ``U`` solid, ``V`` dashed, about ``labels`` speeds [rad/s]
    annotated along ``U`` (spread along the curve); the station defaults to the one with
    the largest orbit.
    """
    ax = _axes(ax)
    if station is None:
        j = int(np.unravel_index(np.argmax(response.major_semi_axis_m),
                                 response.major_semi_axis_m.shape)[1])
    else:
        j = _stations(response, [station])[0]
    speed = response.speed_rad_s
    colour, solid, dashed = curve_style(0)
    for k, (name, ls) in enumerate((("U", solid), ("V", dashed))):
        x = response.amplitude[:, j, k] * _UM
        ax.plot(x.real, x.imag, ls=ls, color=colour, lw=1.4, marker=".", ms=3,
                label=f"{name} (station {int(response.stations[j])})")
    u = response.amplitude[:, j, 0] * _UM
    arc = np.r_[0.0, np.cumsum(np.abs(np.diff(u)))]
    if arc[-1] > 0:
        picks = np.unique(np.searchsorted(arc, np.linspace(0.0, arc[-1], max(labels, 2))))
        big = 0.05 * np.max(np.abs(u))  # no labels piled up at the origin
        for i in np.minimum(picks, speed.size - 1):
            if abs(u[i]) >= big:
                ax.annotate(f"{speed[i]:.1f}", (u[i].real, u[i].imag), fontsize=7, alpha=0.8,
                            xytext=(3, 3), textcoords="offset points")
    ax.plot([0.0], [0.0], ls="none", marker="+", ms=8, color="k", label="origin")
    ax.set_aspect("equal", adjustable="datalim")
    return _finish(ax, _labelled(ax), xlabel="real part [µm]", ylabel="imaginary part [µm]",
                   title=title or f"polar plot: {_excitation_label(response)}; labels: spin "
                   "speed [rad/s]")


def orbit_diagram(response: ForcedResponse, *, stations: Sequence[int] | None = None, ax=None,
                  title: str | None = None):
    """Orbits ``(Re(U e^{iwt}), Re(V e^{iwt}))`` of the stations at each speed of ``response``.

    In µm; one colour per station, one line style per speed; a dot marks ``t = 0`` and an
    arrow the sense of the whirl.
    """
    ax = _axes(ax)
    theta = np.linspace(0.0, 2.0 * np.pi, 181)
    chosen = _stations(response, stations)
    for k, speed in enumerate(response.speed_rad_s):
        for c, j in enumerate(chosen):
            colour, solid, dashed = curve_style(c + len(CURVE_COLOURS) * (k // 2))
            ls = solid if k % 2 == 0 else dashed
            u, v = response.amplitude[k, j, 0] * _UM, response.amplitude[k, j, 1] * _UM
            x, y = (u * np.exp(1j * theta)).real, (v * np.exp(1j * theta)).real
            ax.plot(x, y, ls=ls, color=colour, lw=1.4,
                    label=f"station {int(response.stations[j])} at {speed:.1f} rad/s "
                    f"({response.whirl[k, j]})")
            ax.plot(x[0], y[0], ls="none", marker="o", color=colour, ms=4)
            ax.annotate("", xy=(x[12], y[12]), xytext=(x[6], y[6]),
                        arrowprops={"arrowstyle": "->", "color": colour, "lw": 1.2})
    ax.plot([0.0], [0.0], ls="none", marker="+", ms=8, color="k", label="centre")
    ax.set_aspect("equal", adjustable="datalim")
    return _finish(ax, _labelled(ax), xlabel="X displacement u [µm]",
                   ylabel="Y displacement v [µm]",
                   title=title or f"orbits: {_excitation_label(response)}; dot: t = 0")


def spool_response_diagram(responses, stations: Sequence[tuple[str, int]], *,
                           station_names: Mapping[tuple[str, int], str] | None = None,
                           ax=None, operating_range_rad_s=None, title: str | None = None):
    """Several shafts: each shaft's unbalance response against the reference speed.

    The orbit's major semi-axis [µm] (log scale) at each ``(shaft, station)`` for the
    unbalances of each shaft (:class:`~bladeshaft.response.spools.SpoolUnbalanceResponse`,
    one line style per unbalanced shaft, one colour per station; at most
    :data:`MAX_SPOOL_CURVES` stations).
    """
    ax = _axes(ax, top_axis=True)
    names = station_names or {}
    entries = _range_entries(ax, operating_range_rad_s)
    chosen = list(stations)[:MAX_SPOOL_CURVES]
    for k, r in enumerate(responses):
        for c, (shaft, station) in enumerate(chosen):
            colour, solid, dashed = curve_style(c)
            major = r.orbit(shaft, station)[0] * _UM
            ax.plot(r.speed_rad_s, _positive(major), color=colour, lw=_CURVE_LW,
                    ls=(solid, dashed, ":", "-.")[k % 4],
                    label=f"{r.shaft} unbalance ({abs(r.speed_ratio):g}x): {shaft} station "
                    f"{station}" + (f" ({names[shaft, station]})" if (shaft, station) in names
                                    else ""))
    ax.set_yscale("log")
    ax.set_xlim(min(float(r.speed_rad_s[0]) for r in responses),
                max(float(r.speed_rad_s[-1]) for r in responses))
    _rpm_axis(ax)
    return _finish(ax, entries + _labelled(ax), xlabel="reference speed Ω [rad/s]",
                   ylabel="orbit major semi-axis [µm]",
                   title=title or "unbalance response of each shaft (each at its own speed)",
                   which="both")


def _crossing_lines(ax, response: ForcedResponse, resonances, entries: list) -> None:
    """The Campbell crossings of the response's order as thin vertical lines."""
    speed = response.speed_rad_s
    order = response.excitation.order
    marked = sorted({c.speed_rad_s for c in resonances if order is not None
                     and c.order == order and speed[0] <= c.speed_rad_s <= speed[-1]})
    if marked:  # one artist for every crossing (x in data, y across the axes)
        xs, ys = _with_gaps([[x, x] for x in marked], [[0.0, 1.0]] * len(marked))
        line, = ax.plot(xs, ys, color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.5, ls=":",
                        transform=ax.get_xaxis_transform())
        entries.append((line, f"Campbell crossings of {order:g}x"))


def blade_amplitude_diagram(response: ForcedResponse, *, resonances: Sequence[Resonance] = (),
                            operating_range_rad_s: tuple[float, float] | None = None, ax=None,
                            rpm_axis: bool = True, log: bool = False,
                            disk_names: Mapping[int, str] | None = None,
                            title: str | None = None):
    """Blade amplitude bounds of every flexible disk against spin speed [µm].

    Tip solid, largest point dashed and drawn on top (where the tip is the largest point
    the two coincide), one colour per disk; the crossings of the response's order
    (``resonances``) as thin vertical lines, the operating range shaded; ``log`` a
    logarithmic amplitude axis (default linear from zero); ``disk_names`` (disk index to
    its model-file name) names the disks in the legend.
    """
    ax = _axes(ax, top_axis=rpm_axis)
    speed = response.speed_rad_s
    entries = _range_entries(ax, operating_range_rad_s)
    for c, blade in enumerate(response.blades):
        colour, solid, dashed = curve_style(c)
        label = _blade_label(blade, disk_names)
        for values, ls, what, z in ((blade.tip_amplitude_m, solid, "tip", 2),
                                    (blade.max_amplitude_m, dashed, "largest point", 3)):
            shown = np.asarray(values) * _UM
            line, = ax.plot(speed, _positive(shown) if log else shown, ls=ls, color=colour,
                            lw=_CURVE_LW, zorder=z)
            entries.append((line, f"{label}: {what}"))
    _crossing_lines(ax, response, resonances, entries)
    if log:
        ax.set_yscale("log")
    else:
        ax.set_ylim(bottom=0.0)
    ax.set_xlim(speed[0], speed[-1])
    if rpm_axis:
        _rpm_axis(ax)
    return _finish(ax, entries, xlabel="spin speed Ω [rad/s]",
                   ylabel="blade displacement amplitude (peak bound, disk frame) [µm]",
                   title=title or f"blade amplitudes: {_excitation_label(response)}",
                   which="both")


def blade_stress_diagram(response: ForcedResponse, *, resonances: Sequence[Resonance] = (),
                         operating_range_rad_s: tuple[float, float] | None = None, ax=None,
                         rpm_axis: bool = True, disk_names: Mapping[int, str] | None = None,
                         title: str | None = None):
    """Alternating von Mises stress of every FE disk's blades against spin speed [MPa].

    The bound of the peak over time at the most stressed point (``BladeResponse.
    max_stress_pa``), one colour per disk (disks without a mesh have none and are left
    out); crossings of the response's order and the operating range as in
    :func:`blade_amplitude_diagram`, the disks named as there.
    """
    ax = _axes(ax, top_axis=rpm_axis)
    speed = response.speed_rad_s
    entries = _range_entries(ax, operating_range_rad_s)
    for c, blade in enumerate(response.blades):
        if blade.max_stress_pa is None:
            continue
        colour, solid, _ = curve_style(c)
        line, = ax.plot(speed, np.asarray(blade.max_stress_pa) * 1e-6, ls=solid, color=colour,
                        lw=_CURVE_LW)
        entries.append((line, f"{_blade_label(blade, disk_names)}: largest von Mises"))
    _crossing_lines(ax, response, resonances, entries)
    ax.set_ylim(bottom=0.0)
    ax.set_xlim(speed[0], speed[-1])
    if rpm_axis:
        _rpm_axis(ax)
    return _finish(ax, entries, xlabel="spin speed Ω [rad/s]",
                   ylabel="alternating von Mises stress (peak bound) [MPa]",
                   title=title or f"blade stress: {_excitation_label(response)}")


_PER_UNIT = {"kg m": "m per kg m (unbalance)", "N": "m per N (force)",
             "N m": "m per N m (moment)"}


def crossing_diagram(crossings: Sequence[CrossingPeak], *, ax=None,
                     disk_names: Mapping[int, str] | None = None, title: str | None = None):
    """The crossing table as bars: each crossing's peak largest-point amplitude per disk.

    One bar per crossing and disk (log scale), labelled with mode, order, speed, whirl and
    the excitation; hatched where the crossing is not resonant (the value is the flank of
    a neighbouring resonance). Amplitudes per unit unbalance [m per kg m] and per unit
    force [m per N] are different quantities: each unit has its own panel and axis, in
    the order the crossings first use them.

    Parameters
    ----------
    crossings : sequence of CrossingPeak
    ax : Axes or sequence of Axes, optional
        One per unit among the crossings.
    disk_names : mapping of disk index to name, optional
        The model file's disk names, for the legend (``fan (disk 0)``).

    Returns
    -------
    tuple of Axes
        One per unit, top to bottom (the legend on the first).
    """
    units = list(dict.fromkeys(c.unit for c in crossings)) or ["N"]
    groups = [[c for c in crossings if c.unit == u] for u in units]
    if ax is None:
        import matplotlib.pyplot as plt

        rows = [max(len(g), 1) for g in groups]
        height = max(4.0, 1.0 + 0.42 * sum(rows) + 0.9 * len(rows))
        fig, axes = plt.subplots(len(groups), 1, figsize=(10.5, height), squeeze=False,
                                 gridspec_kw={"height_ratios": rows})
        axes = list(axes[:, 0])
        fig.subplots_adjust(left=0.3, right=0.76, bottom=0.7 / height, top=1 - 0.45 / height,
                            hspace=1.4 / max(sum(rows) / len(rows), 1.0))
    else:
        axes = list(np.ravel(np.array(ax, dtype=object)))  # one Axes, a list or an array
        if len(axes) != len(groups):
            raise ValueError(f"crossing_diagram draws {len(groups)} panel(s), one per unit "
                             f"({', '.join(units)}); got {len(axes)} axes")
    disks = sorted({d.index for c in crossings for d in c.disks})
    width = 0.8 / max(len(disks), 1)
    entries = []
    for k, index in enumerate(disks):
        entries.append((_proxy(color=curve_style(k)[0], lw=6), _disk_name(index, disk_names)))
    if any(not d.resonant for c in crossings for d in c.disks):
        from matplotlib.patches import Patch

        entries.append((Patch(facecolor="w", hatch="//", edgecolor="k"),
                        "not resonant (a neighbour's flank)"))
    for panel, (a, unit, group) in enumerate(zip(axes, units, groups, strict=True)):
        for k, index in enumerate(disks):
            colour = curve_style(k)[0]
            for i, c in enumerate(group):
                for d in c.disks:
                    if d.index == index:
                        a.barh(i + (k - 0.5 * (len(disks) - 1)) * width, d.max_amplitude,
                               height=width, color=colour, hatch=None if d.resonant else "//",
                               edgecolor="k" if not d.resonant else colour, lw=0.3)
        a.set_yticks(range(len(group)),
                     [f"mode {c.mode}, {c.order}x, {c.speed_rad_s:.0f} rad/s, {c.whirl}: "
                      f"{c.excitation}" for c in group], fontsize=7)
        a.set_ylim(len(group) - 0.5, -0.5)
        a.set_xscale("log")
        per = _PER_UNIT.get(unit, f"m per {unit}")
        _finish(a, entries if panel == 0 else [],
                xlabel=f"peak blade amplitude (largest point) per unit excitation [{per}]",
                ylabel="", title=(title or "Campbell crossings: peak blade amplitude")
                if panel == 0 else "", which="both")
        if panel:
            a.get_legend().remove()
    return tuple(axes)


def frf_diagram(frf: FrequencyResponse, *, ax=None, decades: float = 5.0,
                title: str | None = None):
    """Receptance magnitudes ``|u| / F`` and ``|v| / F`` against frequency (log ordinate).

    One colour per output station and spin speed, ``u`` solid and ``v`` dashed. The axis
    spans ``decades`` decades below the largest receptance: a cross receptance of an
    isotropic rotor at rest is zero but for round-off (1e-22 m/N beside 1e-6), which
    would stretch the axis over twenty decades. A curve wholly below the axis is not
    drawn and is named in the legend as such.
    """
    ax = _axes(ax)
    magnitude = np.abs(np.asarray(frf.receptance))
    largest = float(np.nanmax(magnitude, initial=0.0))
    bottom = largest * 10.0 ** (-float(decades)) if largest > 0 else None
    below = []
    for p, speed in enumerate(frf.speed_rad_s):
        for j, s in enumerate(frf.stations):
            colour, solid, dashed = curve_style(p * frf.stations.size + j)
            for k, (name, ls) in enumerate((("u", solid), ("v", dashed))):
                label = f"{name} at station {int(s)}, {speed:g} rad/s"
                values = magnitude[p, :, j, k]
                if bottom is not None and not np.any(values >= bottom):
                    below.append(label)
                    continue
                ax.plot(frf.frequency_hz, _positive(values), ls=ls, color=colour, lw=1.2,
                        label=label)
    ax.set_yscale("log")
    ax.set_xlim(frf.frequency_hz[0], frf.frequency_hz[-1])
    if bottom is not None:
        ax.set_ylim(bottom, 2.0 * largest)
    entries = _labelled(ax)
    if below:
        entries.append((_proxy(ls="none"), f"not drawn, below {10.0 ** -decades:g} of the "
                        f"largest: {'; '.join(below)}"))
    return _finish(ax, entries, xlabel="excitation frequency [Hz]",
                   ylabel=f"receptance [m/{frf.input_unit}]",
                   title=title or f"frequency response: unit {frf.input_coordinate} load at "
                   f"station {frf.input_station}", which="both")


MAX_TORSIONAL_CURVES = 8
"""Most stations per panel of :func:`torsional_axial_response_diagram`."""


def _loaded_stations(response) -> list[int]:
    """The loaded stations, those of the flexible disks, then the others that move.

    At most :data:`MAX_TORSIONAL_CURVES` of them.
    """
    chosen = sorted({ld.station for ld in response.loads} | {b.station for b in response.blades})
    moving = [int(s) for s in response.stations
              if np.any(np.abs(response.twist_rad[:, s]) + np.abs(response.axial_m[:, s]) > 0)]
    extra = [s for s in moving if s not in chosen]
    return (chosen + extra)[:MAX_TORSIONAL_CURVES]


def _unstable_spans(speed: np.ndarray, unstable: np.ndarray) -> list[tuple[float, float]]:
    """Speed intervals to shade for the flagged speeds.

    Each run of them, widened to the midpoints with its unflagged neighbours (a single
    flagged speed gets a visible band).
    """
    spans = []
    flagged = np.flatnonzero(unstable)
    if not flagged.size:
        return spans
    breaks = np.flatnonzero(np.diff(flagged) > 1)
    for lo, hi in zip(np.r_[flagged[0], flagged[breaks + 1]], np.r_[flagged[breaks],
                                                                     flagged[-1]], strict=True):
        a = speed[lo] if lo == 0 else 0.5 * (speed[lo - 1] + speed[lo])
        b = speed[hi] if hi == speed.size - 1 else 0.5 * (speed[hi] + speed[hi + 1])
        spans.append((float(a), float(b)))
    return spans


def torsional_axial_response_diagram(response, *, ax=None, operating_range_rad_s=None,
                                     title: str | None = None, unstable=None,
                                     coupling_names=None):
    """Axial/torsional forced response against spin speed, one panel per quantity (log).

    The panels that have something to show: the twist amplitude ``|theta_z|`` [mrad] and
    the axial amplitude ``|w|`` [µm] at the loaded stations and those of the flexible
    disks (at most :data:`MAX_TORSIONAL_CURVES`), the shaft's largest span torque and each
    torsional coupling's torque [N m], and each flexible disk's ND = 0 blade tip amplitude
    [µm] (the peak of the elastic displacement relative to the hub frame).

    Parameters
    ----------
    response : bladeshaft.response.TorsionalAxialResponse
    ax : sequence of Axes, optional
        One per panel drawn (a new figure when ``None``).
    operating_range_rad_s : (float, float), optional
        Shaded on every panel.
    unstable : (K,) bool array, optional
        The speeds where the rotor's torsional/axial family is unstable
        (:meth:`bladeshaft.analysis.TorsionalAxialResult.unstable_at`), shaded in the
        unstable colour on every panel: a steady state there means nothing.
    coupling_names : sequence of str, optional
        The torsional couplings' names in the legend (``Rotor.torsional_couplings``'
        labels); ``coupling 0, 1, ...`` without.

    Returns
    -------
    numpy.ndarray of Axes
        The panels, top first.
    """
    stations = _loaded_stations(response)
    spans = ([] if unstable is None
             else _unstable_spans(response.speed_rad_s, np.asarray(unstable, dtype=bool)))
    speed = response.speed_rad_s
    panels = []
    if np.any(response.twist_rad != 0):
        panels.append(("twist |θz| [mrad]",
                       [(f"station {s}", np.abs(response.twist_rad[:, s]) * 1e3)
                        for s in stations]))
    if np.any(response.axial_m != 0):
        panels.append(("axial |w| [µm]", [(f"station {s}", np.abs(response.axial_m[:, s]) * _UM)
                                           for s in stations]))
    torques = []
    if response.span_torque_n_m.shape[1] and np.any(response.span_torque_n_m != 0):
        torques.append(("shaft, largest span", np.abs(response.span_torque_n_m).max(axis=1)))
    for j, c in enumerate(response.coupling_torque_n_m.T):
        name = coupling_names[j] if coupling_names is not None else f"coupling {j}"
        torques.append((name, np.abs(c)))
    if torques:
        panels.append(("torque amplitude [N m]", torques))
    if response.blades:
        panels.append(("ND 0 blade tip [µm]",
                       [(f"{b.name}, station {b.station}", b.tip_amplitude_m * _UM)
                        for b in response.blades]))
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(len(panels), 1, figsize=(10.5, 2.2 + 2.0 * len(panels)),
                               sharex=True, squeeze=False)
        ax = ax[:, 0]
        fig.subplots_adjust(left=0.1, right=0.72, bottom=0.08, top=0.9, hspace=0.12)
    ax = np.atleast_1d(ax)
    ok = response.verified
    for a, (ylabel, curves) in zip(ax, panels, strict=True):
        entries = _range_entries(a, operating_range_rad_s)
        shades = [a.axvspan(lo, hi, color=UNSTABLE_COLOUR, alpha=0.18, lw=0, zorder=0)
                  for lo, hi in spans]
        if shades:
            entries.append((shades[0], "unstable: no steady state"))
        for c, (label, values) in enumerate(curves):
            colour, solid, _ = curve_style(c)
            shown = np.where(ok, values, np.nan)  # a failed solve shows no number
            a.plot(speed, _positive(shown), color=colour, ls=solid, lw=_CURVE_LW, label=label)
        a.set_yscale("log")
        a.set_xlim(speed[0], speed[-1])
        _finish(a, entries + _labelled(a), xlabel="", ylabel=ylabel, title="", which="both")
    ax[-1].set_xlabel("spin speed Ω [rad/s]")
    _rpm_axis(ax[0])
    loads = ", ".join(f"station {ld.station}: " + " and ".join(
        p for p in (f"{ld.axial_force_n:g} N axial" if ld.axial_force_n else "",
                    f"{ld.torque_n_m:g} N m torque" if ld.torque_n_m else "") if p)
        for ld in response.loads)
    line = (f"{response.order:g}x the speed" if response.order is not None
            else f"fixed {response.fixed_frequency_hz:g} Hz")
    ax[0].set_title(title or f"axial/torsional response, {line}: {loads}")
    return ax

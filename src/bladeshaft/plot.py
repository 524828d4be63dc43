"""Every figure of bladeshaft; the only module that imports matplotlib.

Each function takes ``ax=`` (a new figure when ``None``), labels its axes with quantity
and unit, rejects unknown keywords (``TypeError``, Python's own) and returns the axes.
Forward whirl is drawn solid, backward dashed; uncoupled curves thin grey; unstable
stretches of a curve (growth beyond the solve's error bound) overdrawn thick red.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .symmetry import engine_order_nodal_diameter

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from .analysis import AnalysisResult, StiffnessCase, StripConvergence
    from .fe import InterferenceDiagram
    from .resonance import CriticalSpeed, Resonance
    from .response import CrossingPeak, ForcedResponse, FrequencyResponse
    from .shapes import ShaftLineShape
    from .sweep import CriticalSpeedMap, ModalConvergence, Sweep

__all__ = ["campbell_diagram", "stiffness_diagram", "convergence_diagram", "interference_diagram",
           "strip_convergence_diagram", "stiffness_case_diagram", "critical_speed_map_diagram",
           "shaft_line_diagram", "bode_diagram", "polar_diagram", "orbit_diagram",
           "blade_amplitude_diagram", "crossing_diagram", "frf_diagram", "response_figures",
           "main_job_figures", "save_main_job_figures"]


def _axes(ax):
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(8, 6))
        # fixed margins: constrained layout costs about a second per figure
        fig.subplots_adjust(left=0.1, right=0.97, bottom=0.09, top=0.94)
    return ax


def _finish(ax, *, xlabel: str, ylabel: str, title: str, ncol: int = 1, which: str = "major"):
    """Labels with units, title, grid and legend: the last step of every figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3, which=which)
    ax.legend(fontsize=7, ncol=ncol, loc="upper left")
    return ax


def _whirl_segments(x, y, forward):
    """Split a curve into runs of constant whirl (each run keeps one end point shared)."""
    runs, start = [], 0
    for i in range(1, len(x) + 1):
        if i == len(x) or forward[i] != forward[start]:
            stop = min(i + 1, len(x))
            runs.append((x[start:stop], y[start:stop], bool(forward[start])))
            start = i
    return runs


def _curves(ax, x, sweep: Sweep, *, color=None, lw=1.6, labels=True):
    unstable = sweep.unstable
    for j in range(sweep.n_modes):
        c = color or f"C{j % 10}"
        fw = sweep.forward_fraction[:, j] >= 0.5
        for k, (xs, ys, is_fw) in enumerate(_whirl_segments(x, sweep.frequency_hz[:, j], fw)):
            ax.plot(xs, ys, color=c, lw=lw, ls="-" if is_fw else "--",
                    label=f"mode {j + 1}" if labels and k == 0 else None)
        if np.any(unstable[:, j]):
            ys = np.where(unstable[:, j], sweep.frequency_hz[:, j], np.nan)
            ax.plot(x, ys, color="red", lw=lw + 2.5, alpha=0.45, solid_capstyle="round")
    return bool(np.any(unstable))


def campbell_diagram(
    sweep: Sweep,
    *,
    ax=None,
    engine_orders: Sequence[int] = (),
    resonances: Sequence[Resonance] = (),
    critical_speeds: Sequence[CriticalSpeed] = (),
    uncoupled: Mapping[str, Sweep] | None = None,
    max_frequency_hz: float | None = None,
    operating_range_rad_s: tuple[float, float] | None = None,
    title: str | None = None,
):
    """Frequencies against spin speed, with engine-order lines ``k Omega``.

    Parameters
    ----------
    sweep : Sweep
        A speed sweep (coupled modes).
    engine_orders : sequence of int
        Orders k of the excitation lines ``f = k Omega / 2 pi``.
    resonances : sequence of Resonance
        Marked as points.
    critical_speeds : sequence of CriticalSpeed
        Marked as crosses on the 1x line (drawn if order 1 is not among ``engine_orders``).
    uncoupled : mapping of name to Sweep, optional
        Drawn thin grey for comparison (paper Fig. 14).
    operating_range_rad_s : (low, high), optional
        Shaded speed band [rad/s].
    """
    ax = _axes(ax)
    speed = sweep.speed_rad_s
    if operating_range_rad_s is not None:
        ax.axvspan(*operating_range_rad_s, color="C1", alpha=0.08, lw=0,
                   label="operating range")
    for name, other in (uncoupled or {}).items():
        _curves(ax, other.speed_rad_s, other, color="0.6", lw=0.9, labels=False)
        ax.plot([], [], color="0.6", lw=0.9, label=f"uncoupled: {name}")
    if _curves(ax, speed, sweep):
        ax.plot([], [], color="red", lw=4, alpha=0.45, label="unstable")
    top = max_frequency_hz or 1.05 * float(np.nanmax(sweep.frequency_hz, initial=1.0))
    for k in engine_orders:
        ax.plot(speed, k * speed / (2 * np.pi), color="k", lw=0.6, alpha=0.5)
        s_end = min(speed[-1], top * 2 * np.pi / k)
        ax.annotate(f"{k}EO", (s_end, k * s_end / (2 * np.pi)), fontsize=7, alpha=0.7,
                    xytext=(2, 2), textcoords="offset points")
    if resonances:
        ax.plot([r.speed_rad_s for r in resonances], [r.frequency_hz for r in resonances],
                "o", ms=4, mfc="none", mec="k", label="resonance")
    if critical_speeds:
        if 1 not in engine_orders:
            ax.plot(speed, speed / (2 * np.pi), color="k", lw=0.6, alpha=0.5)
        ax.plot([c.speed_rad_s for c in critical_speeds],
                [c.frequency_hz for c in critical_speeds], "x", ms=7, mew=1.6, color="k",
                label="critical speed (1x)")
    ax.plot([], [], "k-", lw=1.2, label="forward whirl")
    ax.plot([], [], "k--", lw=1.2, label="backward whirl")
    ax.set_xlim(speed[0], speed[-1])
    ax.set_ylim(0, top)
    return _finish(ax, xlabel="spin speed $\\Omega$ [rad/s]",
                   ylabel=f"natural frequency [Hz] ({sweep.frame} frame)",
                   title=title or "Campbell diagram", ncol=2)


def stiffness_diagram(
    sweep: Sweep,
    *,
    ax=None,
    uncoupled: Mapping[str, Sweep] | None = None,
    ei_n_m2: float | None = None,
    max_frequency_hz: float | None = None,
    title: str | None = None,
):
    """Frequencies against shaft stiffness at one speed (paper Figs. 5-12).

    With ``ei_n_m2`` (the cantilever's nominal EI) the abscissa is ``EI`` [N m^2],
    otherwise the dimensionless factor on the shaft stiffness matrix.
    """
    ax = _axes(ax)
    scale = 1.0 if ei_n_m2 is None else ei_n_m2
    for name, other in (uncoupled or {}).items():
        _curves(ax, other.parameter * scale, other, color="0.6", lw=0.9, labels=False)
        ax.plot([], [], color="0.6", lw=0.9, label=f"uncoupled: {name}")
    if _curves(ax, sweep.parameter * scale, sweep):
        ax.plot([], [], color="red", lw=4, alpha=0.45, label="unstable")
    ax.set_xscale("log")
    if max_frequency_hz:
        ax.set_ylim(0, max_frequency_hz)
    else:
        ax.set_ylim(bottom=0)
    ax.plot([], [], "k-", lw=1.2, label="forward whirl")
    ax.plot([], [], "k--", lw=1.2, label="backward whirl")
    return _finish(ax, xlabel="shaft bending stiffness EI [N m$^2$]" if ei_n_m2 is not None
                   else "shaft stiffness scale [-]",
                   ylabel=f"natural frequency [Hz] ({sweep.frame} frame)",
                   title=title or f"frequency vs shaft stiffness, $\\Omega$ = "
                   f"{sweep.speed_rad_s[0]:g} rad/s", ncol=2, which="both")


def convergence_diagram(convergence: Sequence[ModalConvergence], *, ax=None,
                        title: str | None = None):
    """Fixed-hub rotating frequencies against the number of disk pairs (paper Fig. 4).

    Parameters
    ----------
    convergence : sequence of ModalConvergence
        From :func:`bladeshaft.sweep.modal_convergence`, one per stiffening source; the
        first is drawn solid with markers, the others dashed (e.g. geometric stiffness
        against strips).
    """
    ax = _axes(ax)
    for k, conv in enumerate(convergence):
        table = conv.frequency_hz
        n = np.arange(1, table.shape[0] + 1)
        for j in range(table.shape[1]):
            ax.plot(n, table[:, j], color=f"C{(j // 2) % 10}", ls="-" if k == 0 else "--",
                    marker="o" if k == 0 else None, ms=3, lw=1.2)
        ax.plot([], [], "k-" if k == 0 else "k--", marker="o" if k == 0 else None, ms=3,
                label=f"stiffening: {conv.stiffening_source.replace('_', ' ')}")
    speed = convergence[0].speed_rad_s
    return _finish(ax, xlabel="number of nonrotating ND = 1 mode pairs b [-]",
                   ylabel="fixed-hub rotating frequency [Hz] (rotating frame)",
                   title=title or f"convergence in disk modes, $\\Omega$ = {speed:g} rad/s")


def interference_diagram(diagram: InterferenceDiagram, *, speed_index: int = 0,
                         engine_orders: Sequence[int] = (), ax=None, title: str | None = None):
    """ZZENF (SAFE) interference diagram at one speed of ``diagram``.

    Parameters
    ----------
    diagram : InterferenceDiagram
        Rotating-frame, hub-clamped frequencies per speed and nodal diameter.
    speed_index : int
        Which of its speeds to draw; the excitation of order k lies at ``k Omega / 2 pi``
        and excites nodal diameter ``min(k mod N, N - k mod N)``.
    engine_orders : sequence of int
        Orders drawn on the zigzag excitation line.
    """
    ax = _axes(ax)
    nd = np.asarray(diagram.nodal_diameters)
    frequency_hz = diagram.frequency_hz[speed_index]
    speed_rad_s = float(diagram.speeds_rad_s[speed_index])
    for j in range(frequency_hz.shape[1]):
        ax.plot(nd, frequency_hz[:, j], "o-", ms=3, lw=1.0, color=f"C{j % 10}",
                label=f"family {j + 1}")
    orders = np.arange(0, max(engine_orders, default=0) + 1)
    zig_x = [engine_order_nodal_diameter(k, diagram.n_blades) for k in orders]
    zig_y = orders * speed_rad_s / (2 * np.pi)
    ax.plot(zig_x, zig_y, "k-", lw=0.8, alpha=0.7, label="engine-order excitation")
    for k in engine_orders:
        ax.annotate(f"{k}EO", (zig_x[k], zig_y[k]), fontsize=7, xytext=(3, -3),
                    textcoords="offset points")
    ax.set_xticks(nd)
    ax.set_ylim(0, 1.1 * max(float(np.nanmax(frequency_hz)), float(zig_y.max())))
    return _finish(ax, xlabel="nodal diameter [-]",
                   ylabel="natural frequency [Hz] (rotating frame, hub clamped)",
                   title=title or f"interference (ZZENF) diagram, $\\Omega$ = "
                   f"{speed_rad_s:g} rad/s")


def strip_convergence_diagram(strips: StripConvergence, *,
                              reference: ModalConvergence | None = None, ax=None,
                              title: str | None = None):
    """Fixed-hub rotating frequencies against the strip breakdown (paper Fig. 3).

    Parameters
    ----------
    strips : StripConvergence
        Frequencies with each coarse breakdown.
    reference : ModalConvergence, optional
        The same disk with the FE geometric stiffness: its all-pairs row drawn dashed.
    """
    ax = _axes(ax)
    table = strips.frequency_hz
    reference_hz = None if reference is None else reference.frequency_hz[-1]
    x = np.arange(len(strips.counts))
    for j in range(table.shape[1]):
        ax.plot(x, table[:, j], "o-", ms=3, lw=1.2, color=f"C{(j // 2) % 10}")
        if reference_hz is not None:
            ax.axhline(reference_hz[j], color=f"C{(j // 2) % 10}", ls="--", lw=0.8)
    ax.plot([], [], "ko-", ms=3, label="strip method")
    if reference_hz is not None:
        ax.plot([], [], "k--", lw=0.8, label="FE geometric stiffness")
    ax.set_xticks(x, [f"{r} x {t}" for r, t in strips.counts])
    return _finish(ax, xlabel="strips per blade: radial x tangential [-]",
                   ylabel="fixed-hub rotating frequency [Hz] (rotating frame)",
                   title=title or f"convergence in strips, $\\Omega$ = "
                   f"{strips.speed_rad_s:g} rad/s")


def stiffness_case_diagram(case: StiffnessCase, *, ei_n_m2: float | None = None, ax=None):
    """One case of the stiffness study: coupled and uncoupled curves (paper Figs. 5-12)."""
    flexible = case.uncoupled.flexible_disk
    unc = {}
    if flexible is not None:
        unc["flexible disk, rigid shaft"] = flexible.repeated_over(case.coupled)
    if case.uncoupled.rigid_disk is not None:
        unc["rigid disk, flexible shaft"] = case.uncoupled.rigid_disk
    top = 1.3 * float(np.max((flexible or case.coupled).frequency_hz[0]))
    pairs = f"{case.n_modes} disk mode pair{'s' if case.n_modes != 1 else ''}"
    title = (f"frequency vs shaft stiffness, $\\Omega$ = {case.speed_rad_s:g} rad/s, {pairs}"
             f"{'' if case.coriolis else ', Coriolis neglected'}")
    return stiffness_diagram(case.coupled, uncoupled=unc, ei_n_m2=ei_n_m2,
                             max_frequency_hz=top, title=title, ax=ax)


def critical_speed_map_diagram(cmap: CriticalSpeedMap, *, ax=None, title: str | None = None):
    """Undamped critical speeds against a common bearing stiffness (log-log).

    Forward whirl solid, backward dashed; each bearing's own ``kxx`` and ``kyy`` are drawn
    thin (a vertical line if constant, a curve against speed if tabulated): where they
    cross a branch the rotor has (undamped, isotropic-equivalent) critical speeds.
    """
    ax = _axes(ax)
    k = cmap.stiffness_n_m
    for j in range(cmap.forward_rad_s.shape[1]):
        ax.plot(k, cmap.forward_rad_s[:, j], "-", color=f"C{j % 10}", lw=1.5,
                label=f"forward {j + 1}")
    for j in range(cmap.backward_rad_s.shape[1]):
        ax.plot(k, cmap.backward_rad_s[:, j], "--", color=f"C{j % 10}", lw=1.2,
                label=f"backward {j + 1}")
    for b in cmap.bearings:
        if b.clamped:
            continue
        for name, ls in (("kxx", ":"), ("kyy", "-.")):
            value = getattr(b, name)
            if b.is_tabulated:
                ax.plot(np.broadcast_to(value, b.speeds_rad_s.shape), b.speeds_rad_s, ls,
                        color="0.35", lw=0.9,
                        label=f"bearing at station {b.station}: {name}")
            elif value > 0:
                ax.axvline(value, ls=ls, color="0.35", lw=0.9,
                           label=f"bearing at station {b.station}: {name}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(k[0], k[-1])
    finite = np.concatenate([cmap.forward_rad_s.ravel(), cmap.backward_rad_s.ravel()])
    finite = finite[np.isfinite(finite)]
    if finite.size:
        ax.set_ylim(0.8 * finite.min(), cmap.max_speed_rad_s)
    return _finish(ax, xlabel="common bearing stiffness k [N/m] (isotropic, undamped)",
                   ylabel="critical speed $\\Omega$ [rad/s]",
                   title=title or "undamped critical speed map", ncol=2, which="both")


def shaft_line_diagram(shapes: Sequence[ShaftLineShape], *, ax=None, title: str | None = None):
    """Deflected shaft lines ``Re(u)`` (solid) and ``Re(v)`` (dashed) along ``Z``.

    The snapshot at the instant the largest station translation is real (a circular
    forward whirl shows ``v = 0`` there), each mode scaled to a largest amplitude of 1;
    bladed disks marked by diamonds, rigid disks by squares, bearings by triangles,
    stations by ticks.
    """
    ax = _axes(ax)
    for j, shape in enumerate(shapes):
        color = f"C{j % 10}"
        label = (f"mode {shape.mode}: {shape.frequency_hz:.4g} Hz at {shape.speed_rad_s:.4g} "
                 f"rad/s, {shape.whirl}")
        ax.plot(shape.z_m, shape.u.real, "-", color=color, lw=1.5, label=f"{label}, u")
        ax.plot(shape.z_m, shape.v.real, "--", color=color, lw=1.2, label=f"{label}, v")
    if shapes:
        first = shapes[0]
        ax.axhline(0.0, color="k", lw=0.6)
        ax.plot(first.station_z_m, np.zeros_like(first.station_z_m), "|", color="k", ms=8)
        flexible = first.disk_flexible
        for mask, marker, name in ((flexible, "D", "bladed disk"), (~flexible, "s", "rigid disk")):
            if np.any(mask):
                ax.plot(first.disk_z_m[mask], np.zeros(int(mask.sum())), marker, ms=9,
                        mfc="none", mec="k", mew=1.4, label=name)
        if first.bearing_z_m.size:
            ax.plot(first.bearing_z_m, np.full(first.bearing_z_m.size, -1.1), "^", ms=9,
                    color="0.3", label="bearing")
    ax.set_ylim(-1.25, 1.25)
    return _finish(ax, xlabel="axial position Z [m]",
                   ylabel="deflection Re(u), Re(v) (largest amplitude 1) [-]",
                   title=title or "deflected shaft line", ncol=1)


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
                 title: str | None = None):
    """Amplitude (log) and phase of ``u`` (solid) and ``v`` (dashed) against spin speed.

    Parameters
    ----------
    response : ForcedResponse
    stations : sequence of int, optional
        Stations drawn (default all of the response), one colour each.
    ax : pair of Axes, optional
        Amplitude and phase axes (a new two-panel figure when ``None``).

    Returns
    -------
    numpy.ndarray of two Axes
    """
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True,
                               gridspec_kw={"height_ratios": [3, 2]})
        fig.subplots_adjust(left=0.11, right=0.97, bottom=0.08, top=0.94, hspace=0.08)
    amp, phase = ax
    speed = response.speed_rad_s
    for c, j in enumerate(_stations(response, stations)):
        s = int(response.stations[j])
        for k, (name, ls) in enumerate((("u", "-"), ("v", "--"))):
            x = response.amplitude[:, j, k]
            with np.errstate(divide="ignore"):
                amp.plot(speed, np.where(np.abs(x) > 0, np.abs(x), np.nan), ls=ls,
                         color=f"C{c % 10}", lw=1.4, label=f"station {s}: {name}")
            moving = np.abs(x) > 0
            angle = np.full(speed.shape, np.nan)
            angle[moving] = np.degrees(np.unwrap(np.angle(x[moving])))
            phase.plot(speed, angle, ls=ls, color=f"C{c % 10}", lw=1.0)
    amp.set_yscale("log")
    low, high = phase.get_ylim()
    phase.set_yticks(np.arange(90 * np.floor(low / 90), 90 * np.ceil(high / 90) + 1, 90))
    _finish(amp, xlabel="", ylabel="amplitude |U|, |V| [m]",
            title=title or f"Bode diagram: {_excitation_label(response)}", ncol=2,
            which="both")
    phase.set_xlim(speed[0], speed[-1])
    phase.set_xlabel("spin speed $\\Omega$ [rad/s]")
    phase.set_ylabel("phase angle(U), angle(V), unwrapped [deg]")
    phase.grid(alpha=0.3)
    return np.array([amp, phase])


def polar_diagram(response: ForcedResponse, *, station: int | None = None, ax=None,
                  labels: int = 8, title: str | None = None):
    """Polar (Nyquist) plot: the complex amplitudes ``U`` and ``V`` of one station over speed.

    ``Re`` against ``Im`` [m], ``U`` solid, ``V`` dashed, about ``labels`` speeds annotated
    [rad/s] along ``U``; the station defaults to the one with the largest orbit.
    """
    ax = _axes(ax)
    if station is None:
        j = int(np.unravel_index(np.argmax(response.major_semi_axis_m),
                                 response.major_semi_axis_m.shape)[1])
    else:
        j = _stations(response, [station])[0]
    speed = response.speed_rad_s
    for k, (name, ls) in enumerate((("U", "-"), ("V", "--"))):
        x = response.amplitude[:, j, k]
        ax.plot(x.real, x.imag, ls=ls, color=f"C{k}", lw=1.4, marker=".", ms=3,
                label=f"{name} (station {int(response.stations[j])})")
    u = response.amplitude[:, j, 0]
    arc = np.r_[0.0, np.cumsum(np.abs(np.diff(u)))]  # labels spread along the curve
    if arc[-1] > 0:
        picks = np.unique(np.searchsorted(arc, np.linspace(0.0, arc[-1], max(labels, 2))))
        for i in np.minimum(picks, speed.size - 1):
            ax.annotate(f"{speed[i]:g}", (u[i].real, u[i].imag), fontsize=7, alpha=0.8,
                        xytext=(3, 3), textcoords="offset points")
    ax.plot([0.0], [0.0], "k+", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    return _finish(ax, xlabel="real part [m]", ylabel="imaginary part [m]",
                   title=title or f"polar plot: {_excitation_label(response)}; labels: "
                   "spin speed [rad/s]")


def orbit_diagram(response: ForcedResponse, *, stations: Sequence[int] | None = None, ax=None,
                  title: str | None = None):
    """Orbits ``(Re(U e^{iwt}), Re(V e^{iwt}))`` of the stations at each speed of ``response``.

    One colour per station, one line style per speed; a dot marks ``t = 0`` and an arrow the
    sense of the whirl.
    """
    ax = _axes(ax)
    theta = np.linspace(0.0, 2.0 * np.pi, 181)
    styles = ("-", "--", ":", "-.")
    for k, speed in enumerate(response.speed_rad_s):
        for c, j in enumerate(_stations(response, stations)):
            u, v = response.amplitude[k, j, 0], response.amplitude[k, j, 1]
            x, y = (u * np.exp(1j * theta)).real, (v * np.exp(1j * theta)).real
            color = f"C{c % 10}"
            ax.plot(x, y, ls=styles[k % len(styles)], color=color, lw=1.4,
                    label=f"station {int(response.stations[j])} at {speed:g} rad/s "
                    f"({response.whirl[k, j]})")
            ax.plot(x[0], y[0], "o", color=color, ms=4)
            ax.annotate("", xy=(x[12], y[12]), xytext=(x[6], y[6]),
                        arrowprops={"arrowstyle": "->", "color": color, "lw": 1.2})
    ax.plot([0.0], [0.0], "k+", ms=8)
    ax.set_aspect("equal", adjustable="datalim")
    return _finish(ax, xlabel="X displacement u [m]", ylabel="Y displacement v [m]",
                   title=title or f"orbits: {_excitation_label(response)}; dot: t = 0")


def blade_amplitude_diagram(response: ForcedResponse, *, resonances: Sequence[Resonance] = (),
                            operating_range_rad_s: tuple[float, float] | None = None, ax=None,
                            title: str | None = None):
    """Blade amplitude bounds of every flexible disk against spin speed (log).

    Tip solid, largest point dashed, one colour per disk; the crossings of the response's
    order (``resonances``, or rows of the crossing table) as thin vertical lines, the
    operating range shaded.
    """
    ax = _axes(ax)
    speed = response.speed_rad_s
    if operating_range_rad_s is not None:
        ax.axvspan(*operating_range_rad_s, color="C1", alpha=0.08, lw=0,
                   label="operating range")
    for c, blade in enumerate(response.blades):
        color = f"C{c % 10}"
        label = f"disk {blade.index} (station {blade.station}, {blade.n_blades} blades)"
        for values, ls, what in ((blade.tip_amplitude_m, "-", "tip"),
                                 (blade.max_amplitude_m, "--", "largest point")):
            ax.plot(speed, np.where(values > 0, values, np.nan), ls=ls, color=color, lw=1.4,
                    label=f"{label}: {what}")
    order = response.excitation.order
    marked = sorted({c.speed_rad_s for c in resonances if order is not None
                     and c.order == order and speed[0] <= c.speed_rad_s <= speed[-1]})
    for i, x in enumerate(marked):
        ax.axvline(x, color="0.5", lw=0.7, ls=":",
                   label="Campbell crossings of this order" if i == 0 else None)
    ax.set_yscale("log")
    ax.set_xlim(speed[0], speed[-1])
    _finish(ax, xlabel="spin speed $\\Omega$ [rad/s]",
            ylabel="blade displacement amplitude (peak bound, disk frame) [m]",
            title=title or f"blade amplitudes: {_excitation_label(response)}", which="both")
    ax.legend(fontsize=7, loc="lower right")
    return ax


def crossing_diagram(crossings: Sequence[CrossingPeak], *, ax=None, title: str | None = None):
    """The crossing table as bars: each crossing's peak largest-point amplitude per disk.

    One bar per crossing and disk (log scale), labelled with mode, order, speed and the
    excitation's unit; hatched where the crossing is not resonant (the value is the flank
    of a neighbouring resonance).
    """
    ax = _axes(ax)
    disks = sorted({d.index for c in crossings for d in c.disks})
    width = 0.8 / max(len(disks), 1)
    for i, c in enumerate(crossings):
        for d in c.disks:
            k = disks.index(d.index)
            ax.barh(i + (k - 0.5 * (len(disks) - 1)) * width, d.max_amplitude, height=width,
                    color=f"C{k % 10}", hatch=None if d.resonant else "//",
                    edgecolor="k" if not d.resonant else None, lw=0.3)
    for k, index in enumerate(disks):
        ax.barh([np.nan], [np.nan], color=f"C{k % 10}", label=f"disk {index}")
    ax.barh([np.nan], [np.nan], color="w", hatch="//", edgecolor="k",
            label="not resonant (flank)")
    ax.set_yticks(range(len(crossings)),
                  [f"mode {c.mode}, {c.order}x, {c.speed_rad_s:.0f} rad/s, {c.whirl[:3]}. "
                   f"[m per {c.unit}]" for c in crossings], fontsize=7)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.figure.subplots_adjust(left=0.36)
    _finish(ax, xlabel="peak blade amplitude (largest point) per unit excitation [m per unit]",
            ylabel="", title=title or "Campbell crossings: peak blade amplitude", which="both")
    ax.legend(fontsize=7, loc="lower right")
    return ax


def frf_diagram(frf: FrequencyResponse, *, ax=None, title: str | None = None):
    """Receptance magnitudes ``|u| / F`` (solid) and ``|v| / F`` (dashed) against frequency.

    One colour per output station, one line width per spin speed (log ordinate).
    """
    ax = _axes(ax)
    for p, speed in enumerate(frf.speed_rad_s):
        for j, s in enumerate(frf.stations):
            for k, (name, ls) in enumerate((("u", "-"), ("v", "--"))):
                h = np.abs(frf.receptance[p, :, j, k])
                ax.plot(frf.frequency_hz, np.where(h > 0, h, np.nan), ls=ls,
                        color=f"C{j % 10}", lw=0.8 + 0.8 * p, alpha=0.9,
                        label=f"{name}_{int(s)} at {speed:g} rad/s")
    ax.set_yscale("log")
    ax.set_xlim(frf.frequency_hz[0], frf.frequency_hz[-1])
    return _finish(ax, xlabel="excitation frequency [Hz]",
                   ylabel=f"receptance [m/{frf.input_unit}]",
                   title=title or f"frequency response: unit {frf.input_coordinate} load at "
                   f"station {frf.input_station}", ncol=2, which="both")


def _slug(name: str) -> str:
    return "".join(ch if ch.isalnum() else "_" for ch in name.lower()).strip("_")


def response_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """The forced-response figures of an analysis as ``(file name, axes)``.

    Per excitation a Bode diagram, the orbits and the blade amplitudes, and for the
    unbalance a polar plot (``response_<excitation>_<kind>.png``); the crossing table
    (``crossings.png``); the frequency responses (``frf.png``).
    """
    response = result.response
    for r, orbits in zip(response.responses, response.orbits, strict=True):
        slug = _slug(r.excitation.name)
        yield f"response_{slug}_bode.png", bode_diagram(r)[0]
        if r.excitation.is_unbalance:  # one critical at a time: the rotordynamic polar plot
            yield f"response_{slug}_polar.png", polar_diagram(r)
        yield f"response_{slug}_orbits.png", orbit_diagram(orbits)
        if r.blades:
            yield f"response_{slug}_blades.png", blade_amplitude_diagram(
                r, resonances=result.resonances,
                operating_range_rad_s=result.spec.analysis.operating_range_rad_s)
    if response.crossings:
        yield "crossings.png", crossing_diagram(response.crossings)
    if response.frf is not None:
        yield "frf.png", frf_diagram(response.frf)


def main_job_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """Every figure of the main job as ``(file name, axes)``, drawn one at a time."""
    an = result.spec.analysis
    yield "campbell.png", campbell_diagram(
        result.reported, engine_orders=an.engine_orders, resonances=result.resonances,
        critical_speeds=result.critical_speeds, uncoupled=dict(result.uncoupled.items()),
        operating_range_rad_s=an.operating_range_rad_s)
    if result.critical_speed_map is not None:
        yield "critical_speed_map.png", critical_speed_map_diagram(result.critical_speed_map)
    for i, shape in enumerate(result.shapes):
        yield f"shaft_line_{i + 1}.png", shaft_line_diagram(
            [shape], title=f"deflected shaft line, mode {shape.mode} at {shape.speed_rad_s:g} "
            "rad/s")
    for case in result.stiffness_cases:
        name = (f"stiffness_{case.speed_rad_s:g}rad_s_b{case.n_modes}"
                f"{'' if case.coriolis else '_no_coriolis'}.png")
        yield name, stiffness_case_diagram(case, ei_n_m2=result.spec.rotor.shaft.ei_n_m2)
    if result.convergence:
        yield "convergence_modes.png", convergence_diagram(result.convergence)
    if result.strip_convergence is not None:
        geometric = [c for c in result.convergence if c.stiffening_source == "geometric_stiffness"]
        yield "convergence_strips.png", strip_convergence_diagram(
            result.strip_convergence, reference=geometric[0] if geometric else None)
    if result.interference is not None:
        for i, speed in enumerate(result.interference.speeds_rad_s):
            yield f"interference_{float(speed):g}rad_s.png", interference_diagram(
                result.interference, speed_index=i, engine_orders=an.engine_orders)
    if result.response is not None:
        yield from response_figures(result)


def save_main_job_figures(result: AnalysisResult, out_dir) -> list[Path]:
    """Write :func:`main_job_figures` as PNG files (130 dpi) into ``out_dir``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for name, ax in main_job_figures(result):
        path = Path(out_dir) / name
        ax.figure.savefig(path, dpi=130)
        plt.close(ax.figure)
        written.append(path)
    return written

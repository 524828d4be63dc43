"""Modes against a parameter: Campbell, stiffness, critical-speed, stability diagrams."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..styles import (
    ENGINE_ORDER_COLOUR,
    UNSTABLE_COLOUR,
    campbell_top_hz,
    curve_style,
    legend_style,
    resonance_groups,
    uncoupled_style,
    whirl_masks,
)
from ..symmetry import engine_order_nodal_diameter
from ..units import is_forward
from ._common import (
    _CURVE_LW,
    _UNCOUPLED_LW,
    _axes,
    _finish,
    _labelled,
    _proxy,
    _range_entries,
    _readable_log_axis,
    _rpm_axis,
    _shade_range,
    _top,
    _whirl_entries,
    _with_gaps,
)

if TYPE_CHECKING:
    from ..analysis import StiffnessCase
    from ..fe import InterferenceDiagram
    from ..resonance import CriticalSpeed, Resonance
    from ..solve import ModalSolution
    from ..sweep import CriticalSpeedMap, Sweep

__all__ = ["campbell_diagram", "stiffness_diagram", "interference_diagram",
           "stiffness_case_diagram", "critical_speed_map_diagram", "critical_speed_diagram",
           "stability_diagram", "eigenvalue_diagram", "torsional_axial_campbell_diagram"]


def _tracked_curves(ax, x, sweep: Sweep, top: float, *, labels: bool = True,
                    at_rest: bool = False) -> list:
    """Each tracked curve in its colour, whirl by line style; returns its legend entries.

    ``at_rest``: every point at zero speed, where whirl is undefined (the forward and
    backward members of a pair are one double root): every curve solid.
    """
    entries = []
    names = sweep.curve_labels() if labels and sweep.mass is not None else None
    unstable_x, unstable_y = [], []
    for j in range(sweep.n_modes):
        y = sweep.frequency_hz[:, j]
        if np.nanmin(y) > top:
            continue  # wholly above the frequency cap
        colour, fw_style, bw_style = curve_style(j)
        ff = sweep.forward_fraction[:, j]
        if at_rest:
            ax.plot(x, y, color=colour, ls=fw_style, lw=_CURVE_LW)
            main = fw_style
        else:
            for mask, style in zip(whirl_masks(ff), (fw_style, bw_style), strict=True):
                if np.count_nonzero(mask) >= 2 or (mask.all() and mask.size == 1):
                    ax.plot(x, np.where(mask, y, np.nan), color=colour, ls=style,
                            lw=_CURVE_LW)
            main = legend_style(ff, fw_style, bw_style)
        name = f"{j + 1}" + (f": {names[j]}" if names is not None else "")
        entries.append((_proxy(color=colour, ls=main, lw=_CURVE_LW), name))
        if np.any(sweep.unstable[:, j]):
            unstable_x.append(x)
            unstable_y.append(np.where(sweep.unstable[:, j], y, np.nan))
    if unstable_x:
        ax.plot(*_with_gaps(unstable_x, unstable_y), color=UNSTABLE_COLOUR, lw=_CURVE_LW + 2.5,
                alpha=0.45, solid_capstyle="round")
        entries.append((_proxy(color=UNSTABLE_COLOUR, lw=4, alpha=0.45), "unstable"))
    return entries


def _uncoupled(ax, x_of, uncoupled: Mapping[str, Sweep] | None) -> list:
    """Each uncoupled system as one thin grey line (all its curves, NaN-separated)."""
    entries = []
    flexible = others = 0
    for name, other in (uncoupled or {}).items():
        disk = name.startswith("flexible disk")
        # a second dash-dot system (each spool of several alone) takes the next grey
        colour, style = uncoupled_style(name, flexible if disk else flexible + others)
        flexible += disk
        others += not disk
        x = x_of(other)
        ax.plot(*_with_gaps([x] * other.n_modes, list(other.frequency_hz.T)), color=colour,
                ls=style, lw=_UNCOUPLED_LW)
        entries.append((_proxy(color=colour, ls=style, lw=_UNCOUPLED_LW),
                        f"uncoupled: {name}"))
    return entries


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
    rpm_axis: bool = True,
    title: str | None = None,
    engine_order_lines: Sequence[tuple[float, str]] | None = None,
):
    """Frequencies against spin speed, with engine-order lines ``k Omega``.

    Parameters
    ----------
    sweep : Sweep
        A speed sweep (coupled modes).
    engine_orders : sequence of int
        Orders k of the excitation lines ``f = k Omega / 2 pi``.
    resonances : sequence of Resonance
        Marked as open circles.
    critical_speeds : sequence of CriticalSpeed
        Marked as crosses on the 1x line (drawn if order 1 is not among ``engine_orders``).
    uncoupled : mapping of name to Sweep, optional
        Drawn thin grey for comparison (paper Fig. 14).
    max_frequency_hz : float, optional
        Cap of the frequency axis [Hz]. Default: 5 % over the highest frequency, but with
        engine orders at most 15 % over the highest order's line at the top speed (a mode
        above it crosses no line in the speed range: a whole rotor's hundred modes up to
        kHz would squash the ones that matter at the bottom).
    operating_range_rad_s : (low, high), optional
        Shaded speed band [rad/s]; resonances inside it are drawn black, the others
        small and grey.
    rpm_axis : bool
        A second speed axis in rpm on top.
    engine_order_lines : sequence of (float, str), optional
        Several shafts: each line's slope over the speed axis (``k |speed_ratio|``) and
        label (``"lp 1EO"``), drawn instead of ``engine_orders``
        (:func:`bladeshaft.plot.figures.spool_order_lines`).
    """
    ax = _axes(ax, top_axis=rpm_axis)
    speed = sweep.speed_rad_s
    lines = ([(float(k), f"{k}EO") for k in engine_orders] if engine_order_lines is None
             else [(float(k), label) for k, label in engine_order_lines])
    top = campbell_top_hz(sweep.frequency_hz, speed, [k for k, _ in lines], max_frequency_hz)
    entries = _range_entries(ax, operating_range_rad_s)
    entries += _uncoupled(ax, lambda sw: sw.speed_rad_s, uncoupled)
    curves = _tracked_curves(ax, speed, sweep, top)
    xs, ys = [], []
    for k, label in lines:
        s_end = min(speed[-1], top * 2 * np.pi / k)
        xs.append([speed[0], s_end])
        ys.append([k * speed[0] / (2 * np.pi), k * s_end / (2 * np.pi)])
        # the label inside the axes, just left of where the line leaves them: above the
        # top it would collide with the rpm axis
        at_top = s_end < speed[-1]
        ax.annotate(label, (s_end, k * s_end / (2 * np.pi)), fontsize=7, ha="right",
                    va="top" if at_top else "bottom",
                    xytext=(-3, -2) if at_top else (-3, 2), textcoords="offset points")
    if xs:
        ax.plot(*_with_gaps(xs, ys), color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6)
        entries.append((_proxy(color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6),
                        "engine orders kΩ (kEO)" if engine_order_lines is None else
                        "engine orders k r Ω of each shaft (shaft kEO)"))
    _mark_resonances(ax, entries, resonances, top, operating_range_rad_s)
    if critical_speeds:
        if engine_order_lines is None and 1 not in engine_orders:
            ax.plot(speed, speed / (2 * np.pi), color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6)
        ax.plot([c.speed_rad_s for c in critical_speeds],
                [c.frequency_hz for c in critical_speeds], ls="none", marker="x", ms=7,
                mew=1.6, color="k")
        entries.append((_proxy(ls="none", marker="x", ms=7, mew=1.6, color="k"),
                        "critical speed (1x)"))
    entries += _whirl_entries() + curves
    ax.set_xlim(speed[0], speed[-1])
    ax.set_ylim(0, top)
    if rpm_axis:
        _rpm_axis(ax, "spin speed [rpm]" if engine_order_lines is None
                  else "reference speed [rpm]")
    # several shafts: the axis is the reference shaft's speed, each shaft spins at r Omega
    xlabel = ("spin speed Ω [rad/s]" if engine_order_lines is None
              else "reference speed Ω [rad/s] (each shaft at its speed_ratio r × Ω)")
    return _finish(ax, entries, xlabel=xlabel,
                   ylabel=f"natural frequency [Hz] ({sweep.frame} frame)",
                   title=title or "Campbell diagram")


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
    otherwise the dimensionless factor on the shaft stiffness matrix. ``max_frequency_hz``
    caps the frequency axis [Hz]. At rest whirl is undefined: every curve is solid, the
    legend has no whirl entries (the two curves of a pair are one double root).
    """
    ax = _axes(ax)
    scale = 1.0 if ei_n_m2 is None else ei_n_m2
    top = _top(sweep.frequency_hz, max_frequency_hz)
    at_rest = bool(np.all(np.asarray(sweep.speed_rad_s) == 0.0))
    entries = _uncoupled(ax, lambda sw: sw.parameter * scale, uncoupled)
    curves = _tracked_curves(ax, sweep.parameter * scale, sweep, top, at_rest=at_rest)
    ax.set_xscale("log")
    ax.set_ylim(0, top)
    if at_rest:
        entries.append((_proxy(color="0.25", lw=_CURVE_LW),
                        "at rest: no whirl, each pair a double root (its two curves coincide)"))
    else:
        entries += _whirl_entries()
    entries += curves
    return _finish(ax, entries,
                   xlabel="shaft bending stiffness EI [N m²]" if ei_n_m2 is not None
                   else "shaft stiffness scale [-]",
                   ylabel=f"natural frequency [Hz] ({sweep.frame} frame)",
                   title=title or f"frequency vs shaft stiffness, Ω = "
                   f"{sweep.speed_rad_s[0]:g} rad/s", which="both")


def interference_diagram(diagram: InterferenceDiagram, *, speed_index: int = 0,
                         engine_orders: Sequence[int] = (), ax=None,
                         max_frequency_hz: float | None = None, title: str | None = None):
    """ZZENF (SAFE) interference diagram at one speed of ``diagram``.

    Parameters
    ----------
    diagram : InterferenceDiagram
        Rotating-frame, hub-clamped frequencies per speed and nodal diameter.
    speed_index : int
        Which of its speeds to draw; the excitation of order k lies at ``k Omega / 2 pi``
        and excites nodal diameter ``min(k mod N, N - k mod N)``.
    engine_orders : sequence of int
        Orders drawn on the zigzag excitation line (none at rest, where all excite 0 Hz).
    max_frequency_hz : float, optional
        Cap of the frequency axis [Hz].
    """
    ax = _axes(ax)
    nd = np.asarray(diagram.nodal_diameters)
    frequency_hz = diagram.frequency_hz[speed_index]
    speed_rad_s = float(diagram.speeds_rad_s[speed_index])
    entries = []
    for j in range(frequency_hz.shape[1]):
        colour, style, _ = curve_style(j)
        ax.plot(nd, frequency_hz[:, j], marker="o", ls=style, ms=3, lw=1.0, color=colour)
        entries.append((_proxy(color=colour, ls=style, marker="o", ms=3), f"family {j + 1}"))
    # at rest every engine order excites at 0 Hz: no zigzag to draw, only the modes
    drawn = list(engine_orders) if speed_rad_s > 0 else []
    orders = np.arange(0, max(drawn, default=0) + 1)
    zig_x = [engine_order_nodal_diameter(k, diagram.n_blades) for k in orders]
    zig_y = orders * speed_rad_s / (2 * np.pi)
    if drawn:
        ax.plot(zig_x, zig_y, color=ENGINE_ORDER_COLOUR, lw=0.8, alpha=0.7)
        entries.append((_proxy(color=ENGINE_ORDER_COLOUR, lw=0.8, alpha=0.7),
                        "engine-order excitation"))
    top = _top([float(np.nanmax(frequency_hz)), float(zig_y.max())], max_frequency_hz,
               margin=1.1)
    for k in drawn:
        if zig_y[k] <= top:
            ax.annotate(f"{k}EO", (zig_x[k], zig_y[k]), fontsize=7, xytext=(3, -3),
                        textcoords="offset points")
    ax.set_xticks(nd)
    ax.set_ylim(0, top)
    return _finish(ax, entries, xlabel="nodal diameter [-]",
                   ylabel="natural frequency [Hz] (rotating frame, hub clamped)",
                   title=title or f"interference (ZZENF) diagram, Ω = "
                   f"{speed_rad_s:g} rad/s")


def stiffness_case_diagram(case: StiffnessCase, *, ei_n_m2: float | None = None, ax=None,
                           max_frequency_hz: float | None = None):
    """One case of the stiffness study: coupled and uncoupled curves (paper Figs. 5-12).

    The frequency axis ends 30 % above the highest flexible-disk frequency (or at
    ``max_frequency_hz`` [Hz] if lower).
    """
    # a disk on a rigid shaft is one point (it does not depend on the shaft stiffness)
    unc = {name: sw.repeated_over(case.coupled) if sw.parameter.size == 1 else sw
           for name, sw in case.uncoupled.items()}
    flexible = [sw for _, sw in case.uncoupled.hub_clamped]
    top = 1.3 * float(max(np.nanmax(sw.frequency_hz[0]) for sw in flexible or [case.coupled]))
    if max_frequency_hz is not None:
        top = min(top, float(max_frequency_hz))
    pairs = f"{case.n_modes} disk mode pair{'s' if case.n_modes != 1 else ''}"
    title = (f"frequency vs shaft stiffness, Ω = {case.speed_rad_s:g} rad/s, {pairs}"
             f"{'' if case.coriolis else ', Coriolis neglected'}")
    return stiffness_diagram(case.coupled, uncoupled=unc, ei_n_m2=ei_n_m2,
                             max_frequency_hz=top, title=title, ax=ax)


_BEARING_STYLES = ((0, (1, 1.5)), "-.", (0, (6, 2)), (0, (3, 1, 1, 1, 1, 1)),
                   (0, (8, 2, 1, 2)), (0, (1, 3)))
"""Line styles of the bearings on the critical speed map, one per bearing (the branches
are solid and dashed)."""


_KXX_COLOUR, _KYY_COLOUR = "#303030", "#a0a0a0"


def critical_speed_map_diagram(cmap: CriticalSpeedMap, *, ax=None,
                               operating_range_rad_s: tuple[float, float] | None = None,
                               critical_speeds: Sequence[CriticalSpeed] = (),
                               title: str | None = None):
    """Undamped synchronous (1x) critical speeds against a common bearing stiffness (log-log).

    Forward whirl solid, backward dashed; each bearing's own stiffness is drawn thin in
    its own line style, ``kxx`` dark and ``kyy`` light (one line ``kxx = kyy`` when they
    are equal): a vertical line if constant, a curve against speed if tabulated. Where
    they cross a branch the rotor has (undamped, isotropic-equivalent) critical speeds.
    Speed ticks are plain numbers at 1, 2, 5 per decade.

    Parameters
    ----------
    cmap : CriticalSpeedMap
    operating_range_rad_s : (low, high), optional
        Shaded speed band [rad/s].
    critical_speeds : sequence of CriticalSpeed, optional
        The rotor's own critical speeds (crossings of the 1x line on its Campbell diagram,
        with its actual, damped bearings), drawn as thin horizontal lines labelled with
        their whirl.
    """
    ax = _axes(ax)
    k = cmap.stiffness_n_m
    entries = []
    if operating_range_rad_s is not None:
        patch = _shade_range(ax, operating_range_rad_s, along="y")
        entries.append((patch, f"operating range {operating_range_rad_s[0]:g}-"
                        f"{operating_range_rad_s[1]:g} rad/s"))
    for j in range(cmap.forward_rad_s.shape[1]):
        ax.plot(k, cmap.forward_rad_s[:, j], "-", color=f"C{j % 10}", lw=1.5)
        entries.append((_proxy(color=f"C{j % 10}", lw=1.5), f"forward {j + 1}"))
    for j in range(cmap.backward_rad_s.shape[1]):
        ax.plot(k, cmap.backward_rad_s[:, j], "--", color=f"C{j % 10}", lw=1.2)
        entries.append((_proxy(color=f"C{j % 10}", ls="--", lw=1.2), f"backward {j + 1}"))
    finite = np.concatenate([cmap.forward_rad_s.ravel(), cmap.backward_rad_s.ravel()])
    finite = finite[np.isfinite(finite)]
    low = 0.8 * finite.min() if finite.size else 1.0
    for i, b in enumerate(c for c in cmap.bearings if not c.clamped):
        style = _BEARING_STYLES[i % len(_BEARING_STYLES)]
        same = np.array_equal(np.asarray(b.kxx), np.asarray(b.kyy))
        for key, colour in (("kxx", _KXX_COLOUR), ("kyy", _KYY_COLOUR)):
            if same and key == "kyy":
                continue
            value = np.asarray(getattr(b, key), dtype=float)
            if b.is_frequency_dependent and value.ndim:
                continue  # against frequency: no single line against speed to draw
            who = b.name or f"bearing at station {b.station}"
            name = f"{who}: {'kxx = kyy' if same else key}"
            if b.is_tabulated:
                ax.plot(np.broadcast_to(value, b.speeds_rad_s.shape), b.speeds_rad_s,
                        ls=style, color=colour, lw=1.0)
            elif value.ndim == 0 and float(value) > 0:
                ax.axvline(float(value), ls=style, color=colour, lw=1.0)
            else:
                continue
            entries.append((_proxy(ls=style, color=colour, lw=1.0), name))
    shown = [c for c in critical_speeds if low <= c.speed_rad_s <= cmap.max_speed_rad_s]
    for c in shown:
        ax.axhline(c.speed_rad_s, color="k", lw=0.5, alpha=0.6)
        ax.annotate(f"{c.speed_rad_s:.1f} rad/s {'FW' if c.whirl == 'forward' else 'BW'}",
                    (1.0, c.speed_rad_s), xycoords=("axes fraction", "data"), fontsize=7,
                    ha="right", va="bottom", xytext=(-2, 1), textcoords="offset points")
    if shown:
        entries.append((_proxy(color="k", lw=0.5, alpha=0.6),
                        "critical speed with the actual bearings (1x crossing)"))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(k[0], k[-1])
    ax.set_ylim(low, cmap.max_speed_rad_s)
    _readable_log_axis(ax.xaxis, plain=False)
    _readable_log_axis(ax.yaxis, plain=True)
    return _finish(ax, entries,
                   xlabel="common bearing stiffness k [N/m] (isotropic, undamped)",
                   ylabel="synchronous critical speed Ω [rad/s]",
                   title=title or "undamped critical speed map", which="both")


def critical_speed_diagram(criticals: Sequence[CriticalSpeed], *, ax=None, rpm_axis: bool = True,
                           title: str | None = None):
    """Critical speeds and their damping: log decrement against the critical speed.

    Each critical speed (:func:`bladeshaft.resonance.critical_speeds`) is a marker at its
    speed [rad/s] and log decrement [-], filled for forward whirl, open for backward, and
    labelled with its mode; the line at zero separates damped (above) from growing
    (below). A critical speed without a log decrement (a root that does not oscillate) is
    left out.

    Parameters
    ----------
    criticals : sequence of CriticalSpeed
    rpm_axis : bool
        A second speed axis in rpm on top.
    """
    ax = _axes(ax, top_axis=rpm_axis)
    shown = [c for c in criticals if np.isfinite(c.log_decrement)]
    colour = curve_style(0)[0]
    for forward, name in ((True, "forward whirl"), (False, "backward whirl")):
        these = [c for c in shown if (c.whirl == "forward") == forward]
        if these:
            ax.plot([c.speed_rad_s for c in these], [c.log_decrement for c in these],
                    ls="none", marker="o", ms=7, mec=colour,
                    mfc=colour if forward else "none", label=name)
    for c in shown:
        ax.annotate(f"mode {c.mode}", (c.speed_rad_s, c.log_decrement), fontsize=7,
                    xytext=(5, 3), textcoords="offset points")
    ax.axhline(0.0, color="k", lw=0.6)
    if rpm_axis:
        _rpm_axis(ax)
    return _finish(ax, _labelled(ax), xlabel="critical speed Ω [rad/s]",
                   ylabel="logarithmic decrement [-]",
                   title=title or "critical speeds (crossings of 1x) and their damping")


def stability_diagram(screening, *, ax=None, title: str | None = None):
    """API level I screening: log decrement of the first forward mode against ``Q``.

    The applied cross-coupled stiffness [N/m] on the abscissa; the threshold ``Q_0``
    (log decrement zero), the anticipated ``Q_A`` and ``2 Q_A`` (level I needs ``Q_0``
    beyond it) and the 0.1 log decrement level marked.

    Parameters
    ----------
    screening : bladeshaft.stability.StabilityScreening
    """
    from matplotlib.ticker import FuncFormatter

    from ..stability import LEVEL_I_LOG_DECREMENT, LEVEL_I_RATIO

    def eng(value: float) -> str:  # three significant digits, an SI prefix: "4.24 MN/m"
        if value == 0 or not np.isfinite(value):
            return f"{value:g} N/m"
        e = min(max(int(np.floor(np.log10(abs(value)) / 3)), -4), 4)
        prefix = {-4: "p", -3: "n", -2: "µ", -1: "m", 0: "", 1: "k", 2: "M", 3: "G", 4: "T"}[e]
        return f"{value / 10.0 ** (3 * e):.3g} {prefix}N/m"

    ax = _axes(ax)
    colour = curve_style(0)[0]
    ax.plot(screening.cross_coupling_n_m, screening.log_decrement, color=colour, lw=_CURVE_LW,
            marker=".", label="first forward mode")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.axhline(LEVEL_I_LOG_DECREMENT, color="0.4", lw=0.8, ls=":",
               label=f"log decrement {LEVEL_I_LOG_DECREMENT:g}")
    if np.isfinite(screening.threshold_n_m):
        ax.axvline(screening.threshold_n_m, color=UNSTABLE_COLOUR, lw=1.0,
                   label=f"Q_0 = {eng(screening.threshold_n_m)} (log decrement 0)")
    if screening.anticipated_n_m is not None:
        qa = screening.anticipated_n_m
        ax.axvline(qa, color="0.2", lw=1.0, ls="--", label=f"Q_A = {eng(qa)}")
        ax.axvline(LEVEL_I_RATIO * qa, color="0.2", lw=0.8, ls="-.",
                   label=f"{LEVEL_I_RATIO:g} Q_A (level I: Q_0 beyond it)")
    # ticks in the unit of the axis' largest value (kN/m, MN/m): a plain axis showed
    # 0.25 ... 2.00 with a detached "1e7"; the data stay in N/m
    largest = float(np.nanmax(np.abs(ax.get_xlim())))
    e = min(max(int(np.floor(np.log10(largest) / 3)), 0), 3) if largest > 0 else 0
    unit = ("", "k", "M", "G")[e] + "N/m"
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v / 10.0 ** (3 * e):g}"))
    return _finish(ax, _labelled(ax), xlabel=f"applied cross-coupled stiffness Q [{unit}]",
                   ylabel="logarithmic decrement [-]",
                   title=title or "API level I stability screening at "
                   f"{screening.speed_rad_s:g} rad/s")


def eigenvalue_diagram(solution: ModalSolution, *, ax=None,
                       max_frequency_hz: float | None = None, title: str | None = None):
    """The modes of one speed in the complex plane: frequency against growth rate.

    Each mode ``lambda = Re(lambda) + i omega`` is a marker at its growth rate [1/s] and
    frequency [Hz], filled for forward whirl, open for backward, numbered (1 = lowest
    frequency); modes that grow by more than the solve's error bound are ringed red. The
    line at zero growth separates decaying (left) from growing (right) modes. A number
    that would land on an earlier (lower) mode's, within 3 % of the axes, is left out: a
    whole rotor's dozens of modes pile up near the origin.

    Parameters
    ----------
    solution : ModalSolution
        From :func:`bladeshaft.solve.natural_modes`.
    max_frequency_hz : float, optional
        Modes above it [Hz] are left out (the axis ends there).
    """
    ax = _axes(ax)
    keep = (np.ones(solution.frequency_hz.size, bool) if max_frequency_hz is None
            else np.asarray(solution.frequency_hz) <= max_frequency_hz)
    growth = np.where(keep, solution.growth_rate_1_s, np.nan)
    frequency = np.where(keep, solution.frequency_hz, np.nan)
    forward = is_forward(solution.forward_fraction) & keep
    colour = curve_style(0)[0]
    for mask, filled, name in ((forward, True, "forward whirl"),
                               (~forward, False, "backward whirl")):
        if np.any(mask):
            ax.plot(growth[mask], frequency[mask], ls="none", marker="o", ms=6, mec=colour,
                    mfc=colour if filled else "none", label=name)
    unstable = solution.unstable & keep
    if np.any(unstable):
        ax.plot(growth[unstable], frequency[unstable], ls="none", marker="o", ms=12,
                mfc="none", mec=UNSTABLE_COLOUR, mew=1.6, label="unstable")
    if max_frequency_hz is not None:
        ax.set_ylim(top=max_frequency_hz)
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    labelled: list[tuple[float, float]] = []
    for i in np.flatnonzero(keep):
        x, y = (growth[i] - x0) / (x1 - x0), (frequency[i] - y0) / (y1 - y0)
        if any(abs(x - a) < 0.03 and abs(y - b) < 0.03 for a, b in labelled):
            continue
        labelled.append((x, y))
        ax.annotate(str(i + 1), (growth[i], frequency[i]), fontsize=7, xytext=(4, 3),
                    textcoords="offset points")
    ax.axvline(0.0, color="k", lw=0.6)
    return _finish(ax, _labelled(ax), xlabel="growth rate Re(λ) [1/s]",
                   ylabel=f"damped natural frequency [Hz] ({solution.frame} frame)",
                   title=title or f"modes at Ω = {solution.speed_rad_s:g} rad/s")


_LATERAL_COLOUR = "#7f9fbf"
"""The lateral family in a diagram of both families: one thin steel blue for every curve
(whirl by line style), so the torsional/axial curves keep the colours."""

_MAX_RESONANCE_NOTES = 12
"""Resonances of a torsional/axial diagram annotated with their line and mode label (the
1x and fixed-frequency ones first); past it they are only marked."""


def torsional_axial_campbell_diagram(
    sweep,
    *,
    ax=None,
    engine_orders: Sequence[int] = (),
    fixed_frequencies_hz: Sequence[float] = (),
    resonances: Sequence = (),
    critical_speeds: Sequence = (),
    lateral: Sweep | None = None,
    max_frequency_hz: float | None = None,
    operating_range_rad_s: tuple[float, float] | None = None,
    rpm_axis: bool = True,
    title: str | None = None,
):
    """The torsional/axial Campbell diagram: frequencies [Hz] against spin speed.

    Parameters
    ----------
    sweep : bladeshaft.torsional_axial.TorsionalAxialSweep
        The tracked axial/torsional curves: each its own colour, solid (these modes do
        not whirl), legend ``"T3: fan ND0 + shaft torsion"``.
    engine_orders : sequence of int
        Lines ``f = k Omega / 2 pi``, thin black, labelled ``kEO``.
    fixed_frequencies_hz : sequence of float
        Horizontal lines ``f = f_0`` [Hz], dashed black, labelled ``"100 Hz"``.
    resonances : sequence of TorsionalAxialResonance
        Marked as open circles, the first :data:`_MAX_RESONANCE_NOTES` annotated with
        their line and mode label.
    critical_speeds : sequence of TorsionalAxialResonance
        The crossings of the 1x line, marked as crosses (the 1x line drawn if order 1 is
        not among ``engine_orders``).
    lateral : Sweep, optional
        The lateral family of the same rotor (``motion = "all"``), drawn in one thin
        steel blue, forward whirl solid and backward dashed, so the legend tells the two
        families apart.
    max_frequency_hz : float, optional
        Cap of the frequency axis [Hz] (default as :func:`campbell_diagram`, with the fixed
        frequencies shown).
    operating_range_rad_s : (low, high), optional
        Shaded speed band [rad/s].
    rpm_axis : bool
        A second speed axis in rpm on top.
    title : str, optional
    """
    ax = _axes(ax, top_axis=rpm_axis)
    speed = np.asarray(sweep.speed_rad_s, dtype=float)
    fixed = [float(f) for f in fixed_frequencies_hz]
    everything = (sweep.frequency_hz if lateral is None else
                  np.concatenate([sweep.frequency_hz, lateral.frequency_hz], axis=1))
    top = campbell_top_hz(everything, speed, list(engine_orders), max_frequency_hz)
    if fixed and max_frequency_hz is None:  # a fixed line above the curves is still shown
        top = max(top, 1.1 * max(fixed))
    entries = _range_entries(ax, operating_range_rad_s)
    if lateral is not None:
        xs_f, ys_f, xs_b, ys_b = [], [], [], []
        for j in range(lateral.n_modes):
            y = lateral.frequency_hz[:, j]
            if np.nanmin(y, initial=np.inf) > top:
                continue
            fw, bw = whirl_masks(lateral.forward_fraction[:, j])
            xs_f.append(lateral.speed_rad_s)
            ys_f.append(np.where(fw, y, np.nan))
            xs_b.append(lateral.speed_rad_s)
            ys_b.append(np.where(bw, y, np.nan))
        ax.plot(*_with_gaps(xs_f, ys_f), color=_LATERAL_COLOUR, lw=_UNCOUPLED_LW, ls="-")
        ax.plot(*_with_gaps(xs_b, ys_b), color=_LATERAL_COLOUR, lw=_UNCOUPLED_LW, ls="--")
        entries.append((_proxy(color=_LATERAL_COLOUR, lw=_UNCOUPLED_LW),
                        f"lateral family ({lateral.n_modes} curves): forward whirl solid"))
        entries.append((_proxy(color=_LATERAL_COLOUR, lw=_UNCOUPLED_LW, ls="--"),
                        "lateral family: backward whirl dashed"))
    xs, ys = [], []
    for k in engine_orders:
        s_end = min(speed[-1], top * 2 * np.pi / k)
        xs.append([speed[0], s_end])
        ys.append([k * speed[0] / (2 * np.pi), k * s_end / (2 * np.pi)])
        at_top = s_end < speed[-1]
        ax.annotate(f"{k}EO", (s_end, k * s_end / (2 * np.pi)), fontsize=7, ha="right",
                    va="top" if at_top else "bottom",
                    xytext=(-3, -2) if at_top else (-3, 2), textcoords="offset points")
    if xs:
        ax.plot(*_with_gaps(xs, ys), color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6)
        entries.append((_proxy(color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6),
                        "engine orders kΩ (kEO)"))
    if critical_speeds and 1 not in engine_orders:
        ax.plot(speed, speed / (2 * np.pi), color=ENGINE_ORDER_COLOUR, lw=0.6, alpha=0.6)
    shown_fixed = [f for f in fixed if f <= top]
    for f in shown_fixed:
        ax.axhline(f, color=ENGINE_ORDER_COLOUR, lw=0.8, ls=(0, (6, 3)), alpha=0.8)
        ax.annotate(f"{f:g} Hz", (speed[0], f), fontsize=7, ha="left", va="bottom",
                    xytext=(3, 2), textcoords="offset points")
    if shown_fixed:
        entries.append((_proxy(color=ENGINE_ORDER_COLOUR, lw=0.8, ls=(0, (6, 3)), alpha=0.8),
                        "fixed frequencies (e.g. twice the grid's)"))
    names = sweep.curve_labels
    unstable = sweep.unstable
    unstable_x, unstable_y = [], []
    for j in range(sweep.n_modes):
        y = sweep.frequency_hz[:, j]
        if np.nanmin(y, initial=np.inf) > top or np.nanmax(y, initial=0.0) <= 0.0:
            continue  # above the cap, or a free twist / translation at 0 Hz
        colour, style, _ = curve_style(j)
        ax.plot(speed, y, color=colour, ls=style, lw=_CURVE_LW)
        entries.append((_proxy(color=colour, ls=style, lw=_CURVE_LW), f"T{j + 1}: {names[j]}"))
        if np.any(unstable[:, j]):
            unstable_x.append(speed)
            unstable_y.append(np.where(unstable[:, j], y, np.nan))
    if unstable_x:
        ax.plot(*_with_gaps(unstable_x, unstable_y), color=UNSTABLE_COLOUR,
                lw=_CURVE_LW + 2.5, alpha=0.45, solid_capstyle="round")
        entries.append((_proxy(color=UNSTABLE_COLOUR, lw=4, alpha=0.45),
                        "unstable (growth rate > 0)"))
    _mark_resonances(ax, entries, resonances, top, operating_range_rad_s)
    # the crossings that matter most first: the critical speeds and the fixed lines
    noted = sorted((r for r in resonances if r.frequency_hz <= top),
                   key=lambda r: (r.order not in (None, 1), r.speed_rad_s))
    for r in noted[:_MAX_RESONANCE_NOTES]:
        ax.annotate(f"{r.line}: T{r.mode} {r.label}", (r.speed_rad_s, r.frequency_hz),
                    fontsize=6, xytext=(4, 4), textcoords="offset points", color="0.15")
    if critical_speeds:
        ax.plot([c.speed_rad_s for c in critical_speeds],
                [c.frequency_hz for c in critical_speeds], ls="none", marker="x", ms=7,
                mew=1.6, color="k")
        entries.append((_proxy(ls="none", marker="x", ms=7, mew=1.6, color="k"),
                        "torsional/axial critical speed (1x)"))
    ax.set_xlim(speed[0], speed[-1])
    ax.set_ylim(0, top)
    if rpm_axis:
        _rpm_axis(ax)
    default = ("Campbell diagram: torsional/axial (T) and lateral families" if lateral
               is not None else "Campbell diagram: torsional/axial family")
    return _finish(ax, entries, xlabel="spin speed Ω [rad/s]",
                   ylabel="natural frequency [Hz] (fixed frame)", title=title or default)


def _mark_resonances(ax, entries: list, resonances, top: float, operating_range_rad_s) -> None:
    """Circle the crossings below ``top`` [Hz], one legend entry per group.

    Outside the operating range the crossings are many (high orders over the lowest modes
    at low speed) and matter less: small and grey, so those inside stand out.
    """
    for group, inside, name in resonance_groups(resonances, top, operating_range_rad_s):
        size, colour = (5, "k") if inside else (3, "0.55")
        if group:
            ax.plot([r.speed_rad_s for r in group], [r.frequency_hz for r in group],
                    ls="none", marker="o", ms=size, mfc="none", mec=colour)
            entries.append((_proxy(ls="none", marker="o", ms=size, mfc="none", mec=colour),
                            name))

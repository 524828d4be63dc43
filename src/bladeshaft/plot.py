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
    from .resonance import Resonance
    from .sweep import ModalConvergence, Sweep

__all__ = ["campbell_diagram", "stiffness_diagram", "convergence_diagram", "interference_diagram",
           "strip_convergence_diagram", "stiffness_case_diagram", "main_job_figures",
           "save_main_job_figures"]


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


def _whirl_lines(x, y, forward) -> dict:
    """``{is_forward: (x, y)}``: the runs of each whirl as one NaN-separated polyline."""
    parts: dict = {}
    for xs, ys, is_fw in _whirl_segments(x, y, forward):
        xl, yl = parts.setdefault(is_fw, ([], []))
        if xl:
            xl.append([np.nan])
            yl.append([np.nan])
        xl.append(xs)
        yl.append(ys)
    return {k: (np.concatenate(xl), np.concatenate(yl)) for k, (xl, yl) in parts.items()}


def _curves(ax, x, sweep: Sweep, *, color=None, lw=1.6, labels=True):
    unstable = sweep.unstable
    for j in range(sweep.n_modes):
        c = color or f"C{j % 10}"
        fw = sweep.forward_fraction[:, j] >= 0.5
        # one artist per whirl direction, its runs separated by NaN: the same picture as
        # one line per run with far fewer artists to draw
        lines = _whirl_lines(x, sweep.frequency_hz[:, j], fw)
        for k, is_fw in enumerate(sorted(lines, key=lambda f: f != bool(fw[0]))):
            ax.plot(*lines[is_fw], color=c, lw=lw, ls="-" if is_fw else "--",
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
    ax.plot([], [], "k-", lw=1.2, label="forward whirl")
    ax.plot([], [], "k--", lw=1.2, label="backward whirl")
    ax.set_xlim(speed[0], speed[-1])
    ax.set_ylim(0, top)
    return _finish(ax, xlabel="spin speed Ω [rad/s]",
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
    return _finish(ax, xlabel="shaft bending stiffness EI [N m²]" if ei_n_m2 is not None
                   else "shaft stiffness scale [-]",
                   ylabel=f"natural frequency [Hz] ({sweep.frame} frame)",
                   title=title or f"frequency vs shaft stiffness, Ω = "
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
                   title=title or f"convergence in disk modes, Ω = {speed:g} rad/s")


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
                   title=title or f"interference (ZZENF) diagram, Ω = "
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
                   title=title or f"convergence in strips, Ω = "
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
    title = (f"frequency vs shaft stiffness, Ω = {case.speed_rad_s:g} rad/s, {pairs}"
             f"{'' if case.coriolis else ', Coriolis neglected'}")
    return stiffness_diagram(case.coupled, uncoupled=unc, ei_n_m2=ei_n_m2,
                             max_frequency_hz=top, title=title, ax=ax)


def main_job_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """Every figure of the main job as ``(file name, axes)``, drawn one at a time."""
    an = result.spec.analysis
    yield "campbell.png", campbell_diagram(
        result.campbell, engine_orders=an.engine_orders, resonances=result.resonances,
        uncoupled=dict(result.uncoupled.items()), operating_range_rad_s=an.operating_range_rad_s)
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


def save_main_job_figures(result: AnalysisResult, out_dir) -> list[Path]:
    """Write :func:`main_job_figures` as PNG files (130 dpi) into ``out_dir``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    written = []
    for name, ax in main_job_figures(result):
        path = Path(out_dir) / name
        # zlib level 1: a third of the encoding time of the default level 6 for files
        # about 15 % larger; the pixels are the same
        ax.figure.savefig(path, dpi=130, pil_kwargs={"compress_level": 1})
        plt.close(ax.figure)
        written.append(path)
    return written

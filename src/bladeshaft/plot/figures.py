"""The main job's figure set: its file names, drawing and saving them, in worker processes."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..styles import engine_order_lines
from ._common import _slug
from .campbell import (
    campbell_diagram,
    critical_speed_map_diagram,
    interference_diagram,
    stiffness_case_diagram,
    torsional_axial_campbell_diagram,
)
from .convergence import convergence_diagram, strip_convergence_diagram
from .response import (
    blade_amplitude_diagram,
    blade_stress_diagram,
    bode_diagram,
    crossing_diagram,
    frf_diagram,
    orbit_diagram,
    polar_diagram,
    spool_response_diagram,
    torsional_axial_response_diagram,
)
from .rotor import shaft_line_diagram

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..analysis import AnalysisResult

__all__ = ["figure_names", "response_figure_names", "response_figures", "main_job_figures",
           "save_main_job_figures", "BackgroundFigures"]


def figure_names(result: AnalysisResult) -> list[str]:
    """File names of :func:`main_job_figures`, in order, without drawing anything."""
    if result.campbell is None:  # motion = "torsional_axial": the family alone
        return torsional_axial_figure_names(result) + torsional_axial_response_names(result)
    names = ["campbell.png", *torsional_axial_figure_names(result)]
    if result.critical_speed_map is not None:
        names.append("critical_speed_map.png")
    names += [f"shaft_line_{i + 1}.png" for i in range(len(result.shapes))]
    names += [f"stiffness_{c.speed_rad_s:g}rad_s_b{c.n_modes}"
              f"{'' if c.coriolis else '_no_coriolis'}.png" for c in result.stiffness_cases]
    if result.convergence:
        names.append("convergence_modes.png")
    if result.strip_convergence is not None:
        names.append("convergence_strips.png")
    if result.interference is not None:
        names += [f"interference_{float(s):g}rad_s.png"
                  for s in result.interference.speeds_rad_s]
    if getattr(result, "spool_responses", ()):
        names.append("spool_response.png")
    return names + response_figure_names(result) + torsional_axial_response_names(result)


def torsional_axial_response_names(result: AnalysisResult) -> list[str]:
    """``torsional_axial_response_<line>.png`` per order / fixed frequency (issue 18)."""
    return [f"torsional_axial_response_{_slug(r.line)}.png"
            for r in getattr(result, "torsional_axial_responses", ())]


def torsional_axial_figure_names(result: AnalysisResult) -> list[str]:
    """The torsional/axial figures' names: none for the lateral motion.

    ``torsional_axial_campbell.png`` (motion not lateral), and with ``motion = "all"``
    ``campbell_all.png`` (both families in one diagram).
    """
    if getattr(result, "torsional_axial", None) is None:
        return []
    return ["torsional_axial_campbell.png"] + (["campbell_all.png"]
                                               if result.campbell is not None else [])


def torsional_axial_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """The torsional/axial Campbell diagram and (``motion = "all"``) the one of both."""
    family = result.torsional_axial
    an = result.spec.analysis
    common = dict(engine_orders=family.engine_orders,
                  fixed_frequencies_hz=family.fixed_frequencies_hz,
                  resonances=family.resonances, critical_speeds=family.critical_speeds,
                  operating_range_rad_s=an.operating_range_rad_s,
                  max_frequency_hz=getattr(an, "max_frequency_hz", None))
    names = iter(torsional_axial_figure_names(result))
    yield next(names), torsional_axial_campbell_diagram(family.reported, **common)
    if result.campbell is not None:
        yield next(names), torsional_axial_campbell_diagram(family.reported,
                                                            lateral=result.reported, **common)


def _spool_response_stations(result: AnalysisResult):
    """The reported ``(shaft, station)`` pairs carrying a disk (named), else all of them."""
    reported = result.spec.spool_response.stations
    names = {}
    for s in result.spec.rotor.spools:
        for i, d in enumerate(s.rotor.disks):
            names.setdefault((s.name, d.station), getattr(d, "name", None) or f"disk {i}")
    chosen = [p for p in reported if p in names]
    return chosen or list(reported), names


def response_figure_names(result: AnalysisResult) -> list[str]:
    """File names of :func:`response_figures`, in order, without drawing anything."""
    response = result.response
    if response is None:
        return []
    names = []
    for r in response.responses:
        slug = _slug(r.excitation.name)
        names.append(f"response_{slug}_bode.png")
        if r.excitation.is_unbalance:
            names.append(f"response_{slug}_polar.png")
        names.append(f"response_{slug}_orbits.png")
        if r.blades:
            names.append(f"response_{slug}_blades.png")
        if any(b.max_stress_pa is not None for b in r.blades):
            names.append(f"response_{slug}_stress.png")
    if response.crossings:
        names.append("crossings.png")
    if response.frf is not None:
        names.append("frf.png")
    return names


def response_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """The forced-response figures of an analysis as ``(file name, axes)``.

    Per excitation a Bode diagram, the orbits, the blade amplitudes and (FE disks) the
    blade stress, and for the unbalance a polar plot (``response_<excitation>_<kind>.png``);
    the crossing table (``crossings.png``); the frequency responses (``frf.png``).
    """
    response = result.response
    names = iter(response_figure_names(result))
    disk_names = {i: d.name for i, d in enumerate(result.spec.rotor.disks)
                  if getattr(d, "name", None)}
    for r, orbits in zip(response.responses, response.orbits, strict=True):
        yield next(names), bode_diagram(r)[0]
        if r.excitation.is_unbalance:  # one critical at a time: the rotordynamic polar plot
            yield next(names), polar_diagram(r)
        yield next(names), orbit_diagram(orbits)
        if r.blades:
            yield next(names), blade_amplitude_diagram(
                r, resonances=result.resonances, disk_names=disk_names,
                operating_range_rad_s=result.spec.analysis.operating_range_rad_s)
        if any(b.max_stress_pa is not None for b in r.blades):
            yield next(names), blade_stress_diagram(
                r, resonances=result.resonances, disk_names=disk_names,
                operating_range_rad_s=result.spec.analysis.operating_range_rad_s)
    if response.crossings:
        yield next(names), crossing_diagram(response.crossings, disk_names=disk_names)[0]
    if response.frf is not None:
        yield next(names), frf_diagram(response.frf)


def _of_shaft(shape) -> str:
    """`` of shaft lp`` for a spool's line of a coupled rotor's mode, else nothing."""
    shaft = getattr(shape, "shaft", None)
    return "" if shaft is None else f" of shaft {shaft}"


def _shares(shapes) -> list[str]:
    """Several shafts: each line's largest orbit against its mode's largest on any shaft.

    The diagram scales every line to a largest orbit of 1; the title keeps the ratio, so a
    mode of one shaft shows the other's line as the small share it is.
    """
    from ..response import orbit_axes

    top = {}
    size = []
    for shape in shapes:
        major = orbit_axes(np.asarray(shape.u), np.asarray(shape.v))[0]
        size.append(float(np.max(major)) if major.size else 0.0)
        key = (shape.mode, shape.speed_rad_s)
        top[key] = max(top.get(key, 0.0), size[-1])
    out = []
    for shape, a in zip(shapes, size, strict=True):
        whole = top[(shape.mode, shape.speed_rad_s)]
        out.append("" if getattr(shape, "shaft", None) is None or whole == 0.0
                   else f"\n(its largest orbit {a / whole:.2g} of the mode's largest on any shaft)")
    return out


def main_job_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """Every figure of the main job as ``(file name, axes)``, drawn one at a time."""
    an = result.spec.analysis
    cap = getattr(an, "max_frequency_hz", None)
    if result.campbell is None:  # motion = "torsional_axial"
        yield from torsional_axial_figures(result)
        yield from _torsional_axial_response_figures(result)
        return
    names = iter(figure_names(result))
    yield next(names), campbell_diagram(
        result.reported, engine_orders=an.engine_orders, resonances=result.resonances,
        critical_speeds=result.critical_speeds, uncoupled=dict(result.uncoupled.items()),
        operating_range_rad_s=an.operating_range_rad_s, max_frequency_hz=cap,
        engine_order_lines=engine_order_lines(an))
    for _ in torsional_axial_figure_names(result):
        next(names)
    if getattr(result, "torsional_axial", None) is not None:  # motion = "all"
        yield from torsional_axial_figures(result)
    if result.critical_speed_map is not None:
        yield next(names), critical_speed_map_diagram(
            result.critical_speed_map, operating_range_rad_s=an.operating_range_rad_s,
            critical_speeds=result.critical_speeds)
    share = _shares(result.shapes)
    for shape, part in zip(result.shapes, share, strict=True):
        yield next(names), shaft_line_diagram(
            [shape], title=(f"shaft line{_of_shaft(shape)}, mode {shape.mode} at "
                            f"{shape.speed_rad_s:g} rad/s: amplitude envelope{part}"))
    for case in result.stiffness_cases:
        # several shafts: the abscissa is the factor on the named spool's shaft
        ei = (None if getattr(case, "shaft", None) is not None
              else result.spec.rotor.shaft.ei_n_m2)
        yield next(names), stiffness_case_diagram(case, ei_n_m2=ei,
                                                  max_frequency_hz=cap)
    if result.convergence:
        yield next(names), convergence_diagram(result.convergence, max_frequency_hz=cap)
    if result.strip_convergence is not None:
        geometric = [c for c in result.convergence if c.stiffening_source == "geometric_stiffness"]
        yield next(names), strip_convergence_diagram(
            result.strip_convergence, reference=geometric[0] if geometric else None,
            max_frequency_hz=cap)
    if result.interference is not None:
        for i in range(len(result.interference.speeds_rad_s)):
            yield next(names), interference_diagram(
                result.interference, speed_index=i, engine_orders=an.engine_orders,
                max_frequency_hz=cap)
    if getattr(result, "spool_responses", ()):
        stations, station_names = _spool_response_stations(result)
        yield next(names), spool_response_diagram(
            result.spool_responses, stations, station_names=station_names,
            operating_range_rad_s=an.operating_range_rad_s)
    if result.response is not None:
        yield from response_figures(result)
    yield from _torsional_axial_response_figures(result)


def _torsional_axial_response_figures(result: AnalysisResult) -> Iterator[tuple[str, Axes]]:
    """One amplitude-against-speed figure per line of the axial forces and torques."""
    family = getattr(result, "torsional_axial", None)
    for name, r in zip(torsional_axial_response_names(result),
                       getattr(result, "torsional_axial_responses", ()), strict=True):
        yield name, torsional_axial_response_diagram(
            r, operating_range_rad_s=result.spec.analysis.operating_range_rad_s,
            coupling_names=[c.label for c in result.spec.rotor.torsional_couplings],
            unstable=None if family is None else family.unstable_at(r.speed_rad_s))[0]


def save_main_job_figures(result: AnalysisResult, out_dir, *,
                          progress: Callable[[int, int], None] | None = None,
                          share: tuple[int, int] = (0, 1)) -> list[Path]:
    """Write :func:`main_job_figures` as PNG files (130 dpi) into ``out_dir``.

    ``progress(done, total)`` is called after each figure. ``share = (k, n)`` writes only
    every ``n``-th figure from the ``k``-th (the others are set up but never rendered,
    which is where the time goes): :class:`BackgroundFigures` splits the figures so.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    k, n = share
    total = len(figure_names(result))
    written = []
    for i, (name, ax) in enumerate(main_job_figures(result)):
        if i % n == k:
            path = Path(out_dir) / name
            # zlib level 1: a third of the encoding time of the default level 6 for files
            # about 15 % larger; the pixels are the same
            ax.figure.savefig(path, dpi=130, pil_kwargs={"compress_level": 1})
            written.append(path)
            if progress is not None:
                progress(len(written), total)
        plt.close(ax.figure)
    return written


_BACKGROUND_JOB = None  # (result, out_dir) for the forked workers of BackgroundFigures


def _background_share(k: int, n: int) -> list[str]:
    result, out_dir = _BACKGROUND_JOB
    return [str(p) for p in save_main_job_figures(result, out_dir, share=(k, n))]


def _die_with_parent(parent_pid: int) -> None:
    """A figure worker's initializer: be killed when the main process dies (Linux).

    A worker forked from the main job holds what the main process held, the output
    folder's lock among them: one outliving a killed main process would keep that lock,
    and refuse the next run, until it finished on its own.
    """
    import ctypes
    import os
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        pass
    if os.getppid() != parent_pid:  # the main process died before the line above
        os._exit(1)


def _fork_is_safe() -> bool:
    """True when no thread runs but the main one, or tqdm's monitor.

    A fork copies only the calling thread: a lock another thread holds at that moment (a
    notebook's, a Dask worker's) would stay locked in the child forever. tqdm's monitor
    only sleeps, and the workers never touch tqdm.
    """
    import threading

    return all(t is threading.main_thread() or type(t).__name__ == "TMonitor"
               for t in threading.enumerate())


class BackgroundFigures:
    """The main job's figures drawn by worker processes while the caller writes the rest.

    Rendering the PNG files is most of a cached rerun's time and needs nothing but the
    result: ``workers`` processes forked from this one (they inherit the result, nothing is
    pickled) each render a share (:func:`save_main_job_figures`), and :meth:`wait` gives
    the paths in :func:`figure_names` order, raising a worker's error as its own. Where
    processes cannot be forked safely (not Linux, or other threads running), or with
    ``workers = 0``, :meth:`wait` draws them in this process.

    Parameters
    ----------
    result : AnalysisResult
    out_dir : path
        The folder the PNG files go to.
    workers : int
        Worker processes (default 2).
    """

    def __init__(self, result: AnalysisResult, out_dir, *, workers: int = 2) -> None:
        import multiprocessing
        import os
        import sys

        global _BACKGROUND_JOB
        self._result, self._out_dir = result, Path(out_dir)
        self._pool, self._futures = None, []
        self._names = figure_names(result)
        workers = min(workers, len(self._names))
        if workers < 1 or sys.platform != "linux" or not _fork_is_safe():
            return
        import warnings
        from concurrent.futures import ProcessPoolExecutor

        _BACKGROUND_JOB = (result, self._out_dir)
        self._pool = ProcessPoolExecutor(workers,
                                         mp_context=multiprocessing.get_context("fork"),
                                         initializer=_die_with_parent,
                                         initargs=(os.getpid(),))
        with warnings.catch_warnings():  # Python >= 3.12 warns of any thread: see above
            warnings.filterwarnings("ignore", message=".*multi-threaded.*fork",
                                    category=DeprecationWarning)
            self._futures = [self._pool.submit(_background_share, k, workers)
                             for k in range(workers)]

    def wait(self, progress: Callable[[int, int], None] | None = None) -> list[Path]:
        """The written figures, once every worker is done (``progress`` per share)."""
        global _BACKGROUND_JOB
        if self._pool is None:
            return save_main_job_figures(self._result, self._out_dir, progress=progress)
        try:
            for done, future in enumerate(self._futures, start=1):
                future.result()
                if progress is not None:
                    progress(done, len(self._futures))
        finally:
            self._pool.shutdown(cancel_futures=True)
            _BACKGROUND_JOB = None
        return [self._out_dir / name for name in self._names]

"""The main job as named steps, each returning a frozen result object.

``run(spec)`` computes everything a model file asks for, in this order::

    campbell_step        Sweep                 coupled modes over speed
    uncoupled_step       UncoupledSweeps       flexible disk on a rigid shaft, rigid disk
                                               on the flexible shaft (paper Fig. 14)
    resonances           list of Resonance     engine-order crossings
    stiffness_step       StiffnessCase, ...    frequencies against shaft stiffness (Figs. 5-12)
    convergence_step     ModalConvergence, ... rotating frequencies against pairs (Fig. 4)
    strip_step           StripConvergence      ... against strip breakdowns (Fig. 3)
    interference_step    InterferenceDiagram   every nodal diameter (ZZENF), and margins

and returns an :class:`AnalysisResult`; :func:`analyze` writes it to a folder:
:mod:`bladeshaft.io.results` serializes it, :mod:`bladeshaft.plot` draws it. This is the
application layer; the physics core knows nothing of it.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .model import Rotor
from .resonance import InterferenceMargin, Resonance, interference_margins, resonances
from .sweep import ModalConvergence, Sweep, campbell, modal_convergence, stiffness_sweep

__all__ = ["AnalysisResult", "StiffnessCase", "StripConvergence", "UncoupledSweeps", "analyze",
           "run"]

Log = Callable[[str], None]

FLEXIBLE_DISK = "flexible disk, rigid shaft"
RIGID_DISK = "rigid disk, flexible shaft"


@dataclass(frozen=True, eq=False)
class UncoupledSweeps:
    """The two uncoupled systems the paper compares with (either may be absent).

    Attributes
    ----------
    flexible_disk : Sweep or None
        The flexible disk on a rigid shaft (hub clamped), fixed frame.
    rigid_disk : Sweep or None
        The disk as a rigid body on the flexible shaft.
    """

    flexible_disk: Sweep | None = None
    rigid_disk: Sweep | None = None

    def items(self) -> list[tuple[str, Sweep]]:
        """``(name, sweep)`` of the systems present, named as in ``results.json``."""
        return [(name, sw) for name, sw in ((FLEXIBLE_DISK, self.flexible_disk),
                                            (RIGID_DISK, self.rigid_disk)) if sw is not None]


@dataclass(frozen=True, eq=False)
class StiffnessCase:
    """Frequencies against shaft stiffness at one speed, pair count and Coriolis switch.

    Attributes
    ----------
    speed_rad_s : float
    n_modes : int
        Disk pairs kept.
    coriolis : bool
    coupled : Sweep
        The coupled rotor over the stiffness scale.
    uncoupled : UncoupledSweeps
        The rigid disk over the same scale; the flexible disk on a rigid shaft (which does
        not depend on the shaft) as a one-point sweep.
    """

    speed_rad_s: float
    n_modes: int
    coriolis: bool
    coupled: Sweep
    uncoupled: UncoupledSweeps


@dataclass(frozen=True, eq=False)
class StripConvergence:
    """Fixed-hub rotating frequencies against coarse strip breakdowns (paper Fig. 3).

    Attributes
    ----------
    speed_rad_s : float
    counts : tuple of (n_radial, n_tangential)
        Strips per blade of each breakdown.
    frequency_hz : (n_breakdowns, 2b) array
        Ascending rotating-frame frequencies [Hz] with each breakdown (all pairs kept).
    """

    speed_rad_s: float
    counts: tuple[tuple[int, int], ...]
    frequency_hz: np.ndarray

    def __post_init__(self) -> None:
        self.frequency_hz.setflags(write=False)


@dataclass(frozen=True, eq=False)
class AnalysisResult:
    """Everything the main job computed for one model file.

    Attributes
    ----------
    spec : bladeshaft.io.ModelFile
        The model file it came from.
    campbell : Sweep
    uncoupled : UncoupledSweeps
    resonances : tuple of Resonance
    stiffness_cases : tuple of StiffnessCase
    convergence : tuple of ModalConvergence
        One per stiffening source the disk has.
    strip_convergence : StripConvergence or None
    interference : bladeshaft.fe.InterferenceDiagram or None
    margins : tuple of InterferenceMargin
        Nearest mode to each engine order at every positive interference speed.
    """

    spec: object
    campbell: Sweep
    uncoupled: UncoupledSweeps
    resonances: tuple[Resonance, ...]
    stiffness_cases: tuple[StiffnessCase, ...] = ()
    convergence: tuple[ModalConvergence, ...] = ()
    strip_convergence: StripConvergence | None = None
    interference: object | None = None
    margins: tuple[InterferenceMargin, ...] = ()


def campbell_step(spec) -> Sweep:
    """The coupled Campbell sweep of the model file."""
    return campbell(spec.rotor, spec.analysis.speeds_rad_s, **spec.analysis.assembly_options)


def uncoupled_step(spec) -> UncoupledSweeps:
    """The uncoupled sweeps, in the fixed frame on a flexible shaft only."""
    rotor, an = spec.rotor, spec.analysis
    if an.frame != "fixed" or rotor.shaft.is_rigid:
        return UncoupledSweeps()
    flexible, rigid = rotor.uncoupled()
    opts = an.assembly_options
    return UncoupledSweeps(
        flexible_disk=None if flexible is None else campbell(flexible, an.speeds_rad_s, **opts),
        rigid_disk=campbell(rigid, an.speeds_rad_s, **opts))


def stiffness_case(rotor: Rotor, scale: np.ndarray, speed_rad_s: float, n_modes: int,
                   options: dict) -> StiffnessCase:
    """Coupled and uncoupled sweeps over shaft stiffness for one (speed, b, Coriolis)."""
    rotor = Rotor(rotor.disk.truncated(n_modes), rotor.shaft)
    coupled = stiffness_sweep(rotor, scale, speed_rad_s, **options)
    flexible, rigid = rotor.uncoupled()
    return StiffnessCase(
        speed_rad_s=float(speed_rad_s), n_modes=n_modes, coriolis=options["coriolis"],
        coupled=coupled,
        uncoupled=UncoupledSweeps(
            # the flexible disk on a rigid shaft does not depend on the shaft stiffness
            flexible_disk=None if flexible is None else campbell(flexible, [speed_rad_s],
                                                                 **options),
            rigid_disk=stiffness_sweep(rigid, scale, speed_rad_s, **options)))


def stiffness_step(spec) -> tuple[StiffnessCase, ...]:
    """Every case of ``[stiffness_sweep]``: speeds x pair counts x Coriolis switch."""
    st, an = spec.stiffness_sweep, spec.analysis
    if st is None:
        return ()
    cases = []
    for speed in st.speeds_rad_s:
        for n_modes in st.n_modes:
            for coriolis in st.coriolis:
                if speed == 0.0 and coriolis != an.coriolis and an.coriolis in st.coriolis:
                    continue  # at rest the Coriolis switch changes nothing
                cases.append(stiffness_case(spec.rotor, st.scale, speed, n_modes,
                                            {**an.assembly_options, "coriolis": coriolis}))
    return tuple(cases)


def convergence_step(spec) -> tuple[ModalConvergence, ...]:
    """Rotating frequencies against pairs kept, with each stiffening source of the disk."""
    if spec.convergence is None:
        return ()
    ints = spec.rotor.disk.integrals
    sources = [s for s, m in (("geometric_stiffness", ints.geometric),
                              ("strips", ints.strips)) if m is not None] or ["none"]
    return tuple(modal_convergence(spec.rotor.disk, spec.convergence.speed_rad_s,
                                   coriolis=spec.analysis.coriolis, stiffening_source=source)
                 for source in sources)


def strip_step(spec) -> StripConvergence | None:
    """Rotating frequencies against coarse strip breakdowns of the FE blades."""
    if spec.convergence is None or not spec.convergence.strips:
        return None
    from .io.fe_products import strip_breakdowns

    conv = spec.convergence
    rows = []
    for breakdown in strip_breakdowns(spec.fe_params, conv.strips,
                                      cache=getattr(spec, "fe_cache", None)):
        coarse = spec.rotor.disk.with_strips(**breakdown)
        rows.append(modal_convergence(coarse, conv.speed_rad_s, coriolis=spec.analysis.coriolis,
                                      stiffening_source="strips").frequency_hz[-1])
    return StripConvergence(speed_rad_s=conv.speed_rad_s, counts=conv.strips,
                            frequency_hz=np.array(rows))


def interference_step(spec, log: Log | None = None):
    """The ZZENF data of every nodal diameter and the engine-order margins."""
    if spec.interference is None:
        return None, ()
    from .io.fe_products import interference_diagram

    it = spec.interference
    if log is not None:
        log(f"interference: every nodal diameter at {len(it.speeds_rad_s)} speed(s) "
            "(FE sector solves) ...")
    diagram = interference_diagram(spec.fe_params, it.speeds_rad_s, it.n_modes,
                                   cache=getattr(spec, "fe_cache", None))
    margins = tuple(
        m for i, speed in enumerate(diagram.speeds_rad_s) if speed > 0
        for m in interference_margins(diagram.frequency_hz[i], diagram.nodal_diameters,
                                      diagram.n_blades, float(speed),
                                      spec.analysis.engine_orders))
    return diagram, margins


def run(spec, *, log: Log | None = None) -> AnalysisResult:
    """Every step the model file asks for (module docstring), timed in ``log``."""
    def step(label: str, fn, *args):
        start = time.perf_counter()
        out = fn(*args)
        if log is not None and time.perf_counter() - start > 1.0:
            log(f"  {label}: {time.perf_counter() - start:.1f} s")
        return out

    coupled = step("campbell", campbell_step, spec)
    uncoupled = step("uncoupled", uncoupled_step, spec)
    diagram, margins = step("interference", interference_step, spec, log)
    return AnalysisResult(
        spec=spec,
        campbell=coupled,
        uncoupled=uncoupled,
        resonances=tuple(resonances(coupled, spec.analysis.engine_orders)),
        stiffness_cases=step("stiffness sweeps", stiffness_step, spec),
        convergence=step("convergence in pairs", convergence_step, spec),
        strip_convergence=step("convergence in strips", strip_step, spec),
        interference=diagram,
        margins=margins,
    )


def analyze(model, out_dir: str | Path, *, overwrite: bool = False, plots: bool = True,
            log: Log | None = None, cache_dir: str | Path | None = None,
            command: str | None = None) -> AnalysisResult:
    """Run everything the model file asks for and write it to ``out_dir``.

    Writes ``results.json`` and ``resonances.csv``, and with ``plots`` ``campbell.png``,
    ``stiffness_<speed>rad_s_b<n>[_no_coriolis].png``, ``convergence_modes.png``,
    ``convergence_strips.png`` and ``interference_<speed>rad_s.png``. The folder is written
    whole or not at all (:class:`bladeshaft.io.output.OutputFolder`): checked before any
    work, locked against a concurrent run, built beside the target and renamed into place
    at the end; ``results.json`` records ``status = "complete"`` and the run's provenance.

    Parameters
    ----------
    model : str, Path or bladeshaft.io.ModelFile
        The model file, or one already loaded.
    out_dir : str or Path
        Output folder.
    overwrite : bool
        Replace an existing folder of bladeshaft outputs.
    plots : bool
        Write the figures.
    log : callable, optional
        Receives progress messages; ``None`` is silent.
    cache_dir : str or Path, optional
        FE disk cache folder (see :func:`bladeshaft.io.load_model`).
    command : str, optional
        The command line, recorded in the provenance.

    Raises
    ------
    bladeshaft.io.output.OutputError
        If ``out_dir`` cannot or must not be written (before any work is done).
    """
    from .io import ModelFile, load_model, write_analysis
    from .io.output import OutputFolder

    with OutputFolder(out_dir, overwrite=overwrite) as folder:
        spec = model if isinstance(model, ModelFile) else load_model(model, log=log,
                                                                       cache_dir=cache_dir)
        result = run(spec, log=log)
        write_analysis(folder.path, result, command=command)
        if plots:
            from .plot import save_main_job_figures

            start = time.perf_counter()
            save_main_job_figures(result, folder.path)
            if log is not None and time.perf_counter() - start > 1.0:
                log(f"  figures: {time.perf_counter() - start:.1f} s")
        folder.commit()
    return result

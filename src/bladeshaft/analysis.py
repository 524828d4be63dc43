"""The main job as named steps, each returning a frozen result object.

``run(spec)`` computes everything a model file asks for, in this order::

    campbell_step        Sweep                 coupled modes over speed
    uncoupled_step       UncoupledSweeps       flexible disk on a rigid shaft, rigid disk
                                               on the flexible shaft (paper Fig. 14); for a
                                               whole rotor each bladed disk hub-clamped, and
                                               the rotor with every disk rigid
    resonances           list of Resonance     engine-order crossings
    critical_speeds      list of CriticalSpeed forward/backward crossings of 1x (fixed frame)
    critical_map_step    CriticalSpeedMap      whole rotors: undamped critical speeds
                                               against a common bearing stiffness
    shapes_step          ShaftLineShape, ...   whole rotors: shaft lines of the modes at the
                                               critical speeds
    stiffness_step       StiffnessCase, ...    frequencies against shaft stiffness (Figs. 5-12)
    convergence_step     ModalConvergence, ... rotating frequencies against pairs (Fig. 4)
    strip_step           StripConvergence      ... against strip breakdowns (Fig. 3)
    interference_step    InterferenceDiagram   every nodal diameter (ZZENF), and margins
    response_step        ResponseResult        forced response to each excitation, orbits,
                                               the crossing table, frequency responses
    torsional_axial_step TorsionalAxialResult  ``[analysis] motion`` not lateral: the
                                               torsional/axial sweep, its resonances with
                                               engine orders and fixed frequencies, its
                                               critical speeds (with ``"torsional_axial"``
                                               it is the only step: the lateral ones do
                                               not apply)

A model of several shafts (``[[shaft]]`` tables, a :class:`CoupledRotor`) runs
:func:`_run_coupled` instead: the Campbell sweep, every shaft's resonances and critical
speeds, :func:`coupled_uncoupled_step` (each shaft alone, each bladed disk alone),
:func:`coupled_shapes_step` (every shaft's lines), :func:`stiffness_step` with ``shaft``
(:func:`coupled_stiffness_case`), :func:`spool_response_step`, :func:`spool_harmonic_step` and
:func:`spool_frf_step`.

and returns an :class:`AnalysisResult`; :func:`analyze` writes it to a folder:
(with ``[analysis] n_modes`` the results and figures hold the lowest ``n_modes`` modes of
each speed, :meth:`Sweep.lowest`, and the resonances and critical speeds are theirs; a
rotor of order :data:`~bladeshaft.sweep.BAND_MIN_ORDER` or more computes only a band,
:meth:`~bladeshaft.inputs.model_file.Analysis.band_options`)
:mod:`bladeshaft.outputs.results` serializes it (``results.json``, ``resonances.csv``), with
:mod:`bladeshaft.outputs.labelled` (``campbell.nc``, ``campbell.csv``); :mod:`bladeshaft.plot`
draws it; :mod:`bladeshaft.outputs.vtk` writes the ``[mode_shapes]`` for ParaView and
:mod:`bladeshaft.outputs.report` the self-contained ``report.html``. This is the application
layer; the physics core knows nothing of it.

Progress: every step takes an optional ``progress(done, total)`` callback (the core's
sweeps and the FE solves call it); :func:`run` and :func:`analyze` take one
``progress(stage, done, total)`` and hand each step its stage name (:data:`STAGES`).
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from functools import partial
from pathlib import Path

import numpy as np

from .model import Rotor
from .model.spools import CoupledRotor
from .resonance import (
    CriticalSpeed,
    InterferenceMargin,
    Resonance,
    critical_speeds,
    interference_margins,
    resonances,
)
from .response import (
    CrossingPeak,
    ForcedResponse,
    FrequencyResponse,
    ModalStress,
    crossing_peaks,
    forced_response,
    frequency_response,
)
from .response.criteria import (
    CriticalAssessment,
    assess_criticals,
    find_peaks,
    refinement_speeds,
)
from .response.system import ResponseSystem
from .shapes import ShaftLineShape, shaft_line_shapes
from .sweep import (
    CriticalSpeedMap,
    ModalConvergence,
    Sweep,
    campbell,
    critical_speed_map,
    modal_convergence,
    stiffness_sweep,
)

__all__ = ["AnalysisResult", "ResponseResult", "StiffnessCase", "StripConvergence",
           "TorsionalAxialResult", "UncoupledSweeps", "analyze", "run", "STAGES",
           "torsional_axial_step"]

Log = Callable[[str], None]
Progress = Callable[[str, int, int], None]
"""``progress(stage, done, total)``: ``done`` of ``total`` units of the named stage."""
StepProgress = Callable[[int, int], None]

STAGES = ("FE disk", "Campbell sweep", "uncoupled sweeps", "interference",
          "stiffness sweeps", "convergence", "strip breakdowns", "torsional/axial sweep",
          "mode shapes", "figures", "report")
"""Stage names passed to a :data:`Progress` callback, in the order they run (the figures
are rendered by worker processes while the data files and mode shapes are written, and
reported when they are done: :class:`bladeshaft.plot.BackgroundFigures`)."""


def _stage(progress: Progress | None, name: str) -> StepProgress | None:
    """The step callback of one stage: announces the stage (0 done), then forwards."""
    if progress is None:
        return None

    def report(done: int, total: int) -> None:
        progress(name, done, total)

    return report


def _counted(progress: StepProgress | None, total: int):
    """A ``tick()`` that reports one more unit of ``total`` (announcing 0 first)."""
    done = 0
    if progress is not None:
        progress(0, total)

    def tick() -> None:
        nonlocal done
        done += 1
        if progress is not None:
            progress(done, total)

    return tick

FLEXIBLE_DISK = "flexible disk, rigid shaft"
RIGID_DISK = "rigid disk, flexible shaft"
RIGID_DISKS = "rigid disks, flexible shaft"

MAP_POINTS = 41
"""Bearing stiffnesses of the main job's critical speed map: 41, log-spaced over four
decades centred on the geometric mean of the bearings' own ``kxx``, ``kyy``."""

MAX_SHAPES = 4
"""Shaft-line shapes drawn by the main job: the modes at the first four critical speeds."""


def flexible_disk_name(rotor: Rotor, index: int) -> str:
    """Name of bladed disk ``index`` alone, hub clamped, in ``results.json``.

    The seed paper's name on a rotor of one station; the disk's index and station on a
    shaft of stations.
    """
    if rotor.n_stations == 1:
        return FLEXIBLE_DISK
    station = rotor.disks[index].station
    return f"flexible disk {index} (station {station}), rigid shaft"


def rigid_disks_name(rotor: Rotor) -> str:
    """Name of the rotor with every bladed disk rigid, in ``results.json``."""
    return RIGID_DISK if rotor.n_stations == 1 else RIGID_DISKS


@dataclass(frozen=True, eq=False)
class UncoupledSweeps:
    """The uncoupled systems the paper compares with (any may be absent).

    Attributes
    ----------
    hub_clamped : tuple of (str, Sweep)
        Each bladed disk alone on a rigid shaft (hub clamped), fixed frame, by name.
    rigid : (str, Sweep) or None
        The rotor with every bladed disk as a rigid body, by name.
    spools : tuple of (str, Sweep)
        Several shafts: each spool alone on its own bearings (no intershaft bearing), at
        its own speed, by name (:func:`spool_alone_name`); empty for one shaft.
    """

    hub_clamped: tuple[tuple[str, Sweep], ...] = ()
    rigid: tuple[str, Sweep] | None = None
    spools: tuple[tuple[str, Sweep], ...] = ()

    @property
    def flexible_disk(self) -> Sweep | None:
        """The one bladed disk on a rigid shaft (``None`` unless there is exactly one)."""
        return self.hub_clamped[0][1] if len(self.hub_clamped) == 1 else None

    @property
    def rigid_disk(self) -> Sweep | None:
        """The rotor with its disks rigid (``None`` if absent)."""
        return None if self.rigid is None else self.rigid[1]

    def items(self) -> list[tuple[str, Sweep]]:
        """``(name, sweep)`` of the systems present, named as in ``results.json``."""
        return [*self.hub_clamped, *self.spools,
                *([self.rigid] if self.rigid is not None else [])]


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
    shaft: str | None = None
    """Several shafts: the spool whose shaft is scaled (``None``: the one shaft)."""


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
class ResponseResult:
    """The forced response of a model file (:mod:`bladeshaft.response`).

    Attributes
    ----------
    responses : tuple of ForcedResponse
        One per excitation (``ModelFile.excitations``), over ``[response] speeds_rad_s``.
    orbits : tuple of ForcedResponse
        The same excitations at the orbit speeds (default: where each one's largest orbit
        is).
    crossings : tuple of CrossingPeak
        The crossing table: every engine-order crossing of the reported modes in
        ``crossing_range_rad_s``, with the peak blade amplitudes per unit excitation.
    crossing_range_rad_s : (low, high)
        The operating range, else the response speeds' range.
    frf : FrequencyResponse or None
        ``[frf]``.
    criticals : tuple of CriticalAssessment
        Every critical speed against API 617 / API RP 684 from the unbalance response
        (:mod:`bladeshaft.response.criteria`); empty without an unbalance.
    peaks : tuple of tuple of tuple of StationPeak
        Per excitation (``responses``), per resonance of its order in the response speeds'
        range (``peak_speeds_rad_s``), each reported station's peak and half-power points.
    peak_centres_rad_s : tuple of tuple of float
        Per excitation, the Campbell resonance speeds ``peaks`` were searched around.
    """

    responses: tuple[ForcedResponse, ...] = ()
    orbits: tuple[ForcedResponse, ...] = ()
    crossings: tuple[CrossingPeak, ...] = ()
    crossing_range_rad_s: tuple[float, float] | None = None
    frf: FrequencyResponse | None = None
    criticals: tuple[CriticalAssessment, ...] = ()
    peaks: tuple = ()
    peak_centres_rad_s: tuple[tuple[float, ...], ...] = ()


@dataclass(frozen=True, eq=False)
class AnalysisResult:
    """Everything the main job computed for one model file.

    Attributes
    ----------
    spec : bladeshaft.inputs.ModelFile
        The model file it came from.
    campbell : Sweep or None
        The lateral family's sweep; ``None`` with ``motion = "torsional_axial"``.
    uncoupled : UncoupledSweeps
    resonances : tuple of Resonance
    stiffness_cases : tuple of StiffnessCase
    convergence : tuple of ModalConvergence
        One per stiffening source the disk has.
    strip_convergence : StripConvergence or None
    interference : bladeshaft.fe.InterferenceDiagram or None
    margins : tuple of InterferenceMargin
        Nearest mode to each engine order at every positive interference speed.
    critical_speeds : tuple of CriticalSpeed
        Crossings of the reported modes with the 1x line (fixed frame).
    critical_speed_map : CriticalSpeedMap or None
        Whole rotors on bearings: undamped critical speeds against bearing stiffness.
    shapes : tuple of ShaftLineShape
        Whole rotors: the shaft lines of the modes at the first critical speeds.
    response : ResponseResult or None
        The forced response, when the model file has an excitation or ``[frf]``.
    """

    spec: object
    campbell: Sweep | None
    uncoupled: UncoupledSweeps
    resonances: tuple[Resonance, ...]
    stiffness_cases: tuple[StiffnessCase, ...] = ()
    convergence: tuple[ModalConvergence, ...] = ()
    strip_convergence: StripConvergence | None = None
    interference: object | None = None
    margins: tuple[InterferenceMargin, ...] = ()
    critical_speeds: tuple[CriticalSpeed, ...] = ()
    critical_speed_map: CriticalSpeedMap | None = None
    shapes: tuple[ShaftLineShape, ...] = ()
    response: ResponseResult | None = None
    spool_responses: tuple = ()
    """Several shafts: one :class:`~bladeshaft.response.spools.SpoolUnbalanceResponse` per
    shaft with ``[[unbalance]]`` tables (its unbalances at its own speed)."""
    spool_harmonic_responses: tuple = ()
    """Several shafts: one :class:`~bladeshaft.response.spools.SpoolHarmonicResponse` per
    shaft and order (or fixed frequency) of its ``[[harmonic_load]]`` tables."""
    torsional_axial_responses: tuple = ()
    """``analysis.motion`` not lateral: one :class:`~bladeshaft.response.
    TorsionalAxialResponse` per order (or fixed frequency) of the ``[[harmonic_load]]``
    tables of direction ``"axial"`` / ``"torsion"`` (:func:`torsional_axial_response_step`)."""
    spool_frf: object | None = None
    """Several shafts: the ``[frf]`` receptances
    (:class:`~bladeshaft.response.spools.SpoolFrequencyResponse`), or ``None``."""
    torsional_axial: TorsionalAxialResult | None = None
    """``[analysis] motion = "torsional_axial"`` or ``"all"``: the torsional/axial family
    (:class:`TorsionalAxialResult`); ``None`` for the lateral motion. With
    ``"torsional_axial"`` the lateral family is not solved: ``campbell`` is ``None`` and
    the lateral steps' fields are empty."""

    @property
    def reported(self) -> Sweep | None:
        """The Campbell sweep restricted to ``[analysis] n_modes`` (all if not given).

        ``None`` when the lateral family is not solved (``motion = "torsional_axial"``).
        """
        if self.campbell is None:
            return None
        return self.campbell.lowest(self.spec.analysis.n_modes)

    @property
    def unverified(self) -> tuple[str, ...]:
        """What failed its check, one phrase each (empty: every solve verified).

        The sweeps' eigenpairs against :data:`bladeshaft.solve.band.BACKWARD_ERROR_BOUND`,
        the forced-response solves against
        :data:`bladeshaft.response.system.RESIDUAL_BOUND`; ``results.json`` (and
        ``response.json``) then record status ``"unverified"`` instead of ``"complete"``.
        """
        from .outputs.response_file import response_failures
        from .outputs.results import spool_response_failures, unverified_sweeps

        out = unverified_sweeps(self) + spool_response_failures(self)
        if self.response is not None:
            out += response_failures(self.response)
        return tuple(out)


def verified_only(sweep: Sweep) -> Sweep:
    """``sweep`` without the numbers of its unverified points (NaN there, curves kept).

    A point whose eigenpair's backward error exceeds its bound (:attr:`Sweep.verified`)
    is not a result: every output and figure of the main job leaves it out, and
    ``results.json`` names it (status ``"unverified"``). Its residual is kept.
    """
    ok = sweep.verified
    if ok.all():
        return sweep

    def keep(a):
        return np.where(ok, a, np.nan)

    return replace(sweep, parameter=sweep.parameter.copy(),
                   speed_rad_s=sweep.speed_rad_s.copy(),
                   frequency_hz=keep(sweep.frequency_hz),
                   growth_rate_1_s=keep(sweep.growth_rate_1_s),
                   forward_fraction=keep(sweep.forward_fraction),
                   growth_rate_tolerance_1_s=keep(sweep.growth_rate_tolerance_1_s))


def campbell_step(spec, *, progress: StepProgress | None = None) -> Sweep:
    """The coupled Campbell sweep of the model file, its band from ``Analysis.band_options``."""
    if progress is not None:
        progress(0, len(spec.analysis.speeds_rad_s))
    return campbell(spec.rotor, spec.analysis.speeds_rad_s, progress=progress,
                    **spec.analysis.band_options(spec.rotor),
                    **spec.analysis.eigen_options, **spec.analysis.assembly_options)


def uncoupled_systems(rotor: Rotor, sweep_of, *, progress: StepProgress | None = None
                      ) -> UncoupledSweeps:
    """Each bladed disk alone (hub clamped) and the rotor with its disks rigid.

    ``sweep_of(rotor)`` gives the sweep of one system; a system without coordinates
    (every disk rigid on a rigid shaft) is left out.
    """
    clamped = rotor.hub_clamped_disks()
    rigid = rotor.with_rigid_disks() if clamped else None
    tick = _counted(progress, len(clamped) + (rigid is not None))
    hub_clamped = []
    for index, alone in clamped:
        hub_clamped.append((flexible_disk_name(rotor, index), sweep_of(alone)))
        tick()
    rigid_sweep = None
    if rigid is not None:
        rigid_sweep = (rigid_disks_name(rotor), sweep_of(rigid))
        tick()
    return UncoupledSweeps(hub_clamped=tuple(hub_clamped), rigid=rigid_sweep)


def uncoupled_step(spec, *, progress: StepProgress | None = None) -> UncoupledSweeps:
    """The uncoupled sweeps, in the fixed frame on a flexible shaft only."""
    rotor, an = spec.rotor, spec.analysis
    if an.frame != "fixed" or not rotor.has_shaft_coordinates:
        return UncoupledSweeps()
    opts = an.assembly_options

    def sweep_of(system: Rotor) -> Sweep:
        sweep = campbell(system, an.speeds_rad_s, **an.band_options(system),
                         **an.eigen_options, **opts)
        return verified_only(sweep.lowest(an.n_modes))

    return uncoupled_systems(rotor, sweep_of, progress=progress)


def stiffness_case(rotor: Rotor, scale: np.ndarray, speed_rad_s: float, n_modes: int,
                   options: dict) -> StiffnessCase:
    """Coupled and uncoupled sweeps over shaft stiffness for one (speed, b, Coriolis)."""
    rotor = rotor.truncated(n_modes)

    def sweep_of(system: Rotor) -> Sweep:
        if not system.has_shaft_coordinates:
            # a disk on a rigid shaft does not depend on the shaft stiffness
            return verified_only(campbell(system, [speed_rad_s], **options))
        return verified_only(stiffness_sweep(system, scale, speed_rad_s, **options))

    return StiffnessCase(speed_rad_s=float(speed_rad_s), n_modes=n_modes,
                         coriolis=options["coriolis"],
                         coupled=verified_only(stiffness_sweep(rotor, scale, speed_rad_s,
                                                               **options)),
                         uncoupled=uncoupled_systems(rotor, sweep_of))


def stiffness_step(spec, *, progress: StepProgress | None = None) -> tuple[StiffnessCase, ...]:
    """Every case of ``[stiffness_sweep]``: speeds x pair counts x Coriolis switch."""
    st, an = spec.stiffness_sweep, spec.analysis
    if st is None:
        return ()
    todo = [(speed, n_modes, coriolis) for speed in st.speeds_rad_s for n_modes in st.n_modes
            for coriolis in st.coriolis
            # at rest the Coriolis switch changes nothing
            if not (speed == 0.0 and coriolis != an.coriolis and an.coriolis in st.coriolis)]
    tick = _counted(progress, len(todo))
    cases = []
    case = stiffness_case if st.shaft is None else partial(coupled_stiffness_case,
                                                            shaft=st.shaft)
    for speed, n_modes, coriolis in todo:
        cases.append(case(spec.rotor, st.scale, speed, n_modes,
                          {**an.assembly_options, **an.eigen_options, "coriolis": coriolis}))
        tick()
    return tuple(cases)


def coupled_stiffness_case(coupled: CoupledRotor, scale: np.ndarray, speed_rad_s: float,
                           n_modes: int, options: dict, *, shaft: str) -> StiffnessCase:
    """Several shafts: one case of ``[stiffness_sweep]`` scaling spool ``shaft``'s shaft.

    The coupled rotor over the scale at the reference speed ``speed_rad_s``; uncoupled,
    that spool alone on its bearings over the same scale and each of its bladed disks
    alone (hub clamped, at its speed: a one-point sweep), named as
    :func:`coupled_uncoupled_step` names them.
    """
    from .model.spools import Spool

    coupled = coupled.truncated(n_modes)
    spool = coupled.spool(shaft)
    options = {k: v for k, v in options.items() if k != "frame"}
    disks = [(spool_disk_name(spool, index),
              verified_only(campbell(CoupledRotor([Spool(shaft, alone, spool.speed_ratio)]),
                                     [speed_rad_s], **options)))
             for index, alone in spool.rotor.hub_clamped_disks()]
    alone = (spool_alone_name(shaft),
             verified_only(stiffness_sweep(CoupledRotor([spool]), scale, speed_rad_s,
                                           shaft=shaft, **options)))
    return StiffnessCase(speed_rad_s=float(speed_rad_s), n_modes=n_modes,
                         coriolis=options["coriolis"],
                         coupled=verified_only(stiffness_sweep(coupled, scale, speed_rad_s,
                                                               shaft=shaft, **options)),
                         uncoupled=UncoupledSweeps(hub_clamped=tuple(disks), spools=(alone,)),
                         shaft=shaft)


def convergence_step(spec, *, progress: StepProgress | None = None
                     ) -> tuple[ModalConvergence, ...]:
    """Rotating frequencies against pairs kept, with each stiffening source of the disk."""
    if spec.convergence is None:
        return ()
    _, disk = spec.rotor.bladed_disk("[convergence]")
    ints = disk.integrals
    sources = [s for s, m in (("geometric_stiffness", ints.geometric),
                              ("strips", ints.strips)) if m is not None] or ["none"]
    tick = _counted(progress, len(sources))
    out = []
    for source in sources:
        out.append(modal_convergence(disk, spec.convergence.speed_rad_s,
                                     coriolis=spec.analysis.coriolis, stiffening_source=source))
        tick()
    return tuple(out)


def strip_step(spec, *, progress: StepProgress | None = None) -> StripConvergence | None:
    """Rotating frequencies against coarse strip breakdowns of the FE blades."""
    if spec.convergence is None or not spec.convergence.strips:
        return None
    from .inputs.fe_products import strip_breakdowns

    conv = spec.convergence
    _, disk = spec.rotor.bladed_disk("[convergence] strips")
    tick = _counted(progress, len(conv.strips) + 1)
    breakdowns = strip_breakdowns(spec.fe_params, conv.strips,
                                  cache=getattr(spec, "fe_cache", None))
    tick()
    rows = []
    for breakdown in breakdowns:
        coarse = disk.with_strips(**breakdown)
        rows.append(modal_convergence(coarse, conv.speed_rad_s, coriolis=spec.analysis.coriolis,
                                      stiffening_source="strips").frequency_hz[-1])
        tick()
    return StripConvergence(speed_rad_s=conv.speed_rad_s, counts=conv.strips,
                            frequency_hz=np.array(rows))


def interference_step(spec, log: Log | None = None, *, progress: StepProgress | None = None):
    """The ZZENF data of every nodal diameter and the engine-order margins."""
    if spec.interference is None:
        return None, ()
    from .inputs.fe_products import interference_diagram

    it = spec.interference
    if log is not None and progress is None:
        log(f"interference: every nodal diameter at {len(it.speeds_rad_s)} speed(s) "
            "(FE sector solves) ...")
    if progress is not None:
        progress(0, 1 + (spec.fe_params.n_blades // 2 + 1) * len(it.speeds_rad_s))
    diagram = interference_diagram(spec.fe_params, it.speeds_rad_s, it.n_modes,
                                   cache=getattr(spec, "fe_cache", None), progress=progress)
    margins = tuple(
        m for i, speed in enumerate(diagram.speeds_rad_s) if speed > 0
        for m in interference_margins(diagram.frequency_hz[i], diagram.nodal_diameters,
                                      diagram.n_blades, float(speed),
                                      spec.analysis.engine_orders))
    return diagram, margins


def critical_map_step(spec) -> CriticalSpeedMap | None:
    """Whole rotors on bearings: the undamped critical speed map (:data:`MAP_POINTS`)."""
    rotor, an = spec.rotor, spec.analysis
    bearings = rotor.active_bearings
    if not bearings or an.frame != "fixed":
        return None
    nominal = np.concatenate([np.ravel(b.coefficients(s, f)[0])[[0, 3]] for b in bearings
                              for s, f in b.table_points])
    nominal = nominal[nominal > 0]
    centre = float(np.exp(np.mean(np.log(nominal)))) if nominal.size else 1e8
    options = {k: v for k, v in an.assembly_options.items() if k != "frame"}
    return critical_speed_map(rotor, centre * np.logspace(-2.0, 2.0, MAP_POINTS),
                              1.5 * float(np.max(an.speeds_rad_s)), **options)


def shapes_step(spec, sweep: Sweep, criticals) -> tuple[ShaftLineShape, ...]:
    """Shaft lines of a whole rotor's modes.

    The modes at the first critical speeds (at the nearest sweep point), else the four
    lowest modes at the top speed.
    """
    rotor = spec.rotor
    if rotor.n_stations < 2:  # one station: no shaft line to draw
        return ()
    speeds = sweep.speed_rad_s
    opts = spec.analysis.assembly_options
    if not criticals:
        return shaft_line_shapes(rotor, sweep, speeds.size - 1, **opts)
    out = []
    for c in list(criticals)[:MAX_SHAPES]:
        k = int(np.argmin(np.abs(speeds - c.speed_rad_s)))
        out.extend(shaft_line_shapes(rotor, sweep, k, [c.mode], **opts))
    return tuple(out)


def modal_stresses(spec) -> dict[int, ModalStress]:
    """The modal stress of every FE disk (index in ``Rotor.disks``), for the stress amplitude.

    Recovered on one sector of each FE disk (:func:`bladeshaft.fe.stress.
    sector_modal_stress`); disks read from a file have no mesh, hence no stress.
    """
    from .fe.stress import sector_modal_stress

    rotor = spec.rotor
    out = {}
    for (index, _, disk), params in zip(rotor.flexible_disks, _fe_params_of(spec), strict=True):
        if params is None or disk.n_modes == 0:
            continue
        stress, points = sector_modal_stress(params, disk.nodes, disk.modes)
        out[index] = ModalStress(stress, points)
    return out


def _fe_params_of(spec) -> list:
    """The FE parameters of each flexible disk, in the order of ``Rotor.flexible_disks``."""
    rotor = spec.rotor
    params = spec.disk_fe_params or (None,) * rotor.n_disks
    return [params[i] for i, _, _ in rotor.flexible_disks]


def _centres(excitation, found, criticals, low: float, high: float) -> tuple[float, ...]:
    """The Campbell resonances of an excitation's order inside ``[low, high]``.

    The critical speeds for the unbalance; none for a fixed frequency.
    """
    if excitation.order is None:
        return ()
    if excitation.order == 1.0:
        speeds = [c.speed_rad_s for c in criticals]
    else:
        speeds = [r.speed_rad_s for r in found if r.order == excitation.order]
    return tuple(sorted(float(v) for v in speeds if low <= v <= high))


def _assess(spec, criticals, centres, peaks, span):
    """:func:`assess_criticals` of the unbalance's peaks found around ``centres``."""
    inside = {v: group for v, group in zip(centres, peaks, strict=True)}
    # a critical outside the response speeds has no peaks: assessed as such
    groups = [inside.get(float(x.speed_rad_s), ()) for x in criticals]
    return assess_criticals(criticals, groups,
                            operating_range_rad_s=spec.analysis.operating_range_rad_s,
                            speed_range_rad_s=span)


def criteria_step(spec, criticals: tuple[CriticalSpeed, ...]) -> tuple:
    """The API 617 / API RP 684 assessment of every critical, without the response itself.

    What :func:`response_step` finds for the unbalance (the same peak search at the same
    centres on the same speed range, so the same numbers), for a study case that needs
    the criteria and not the response curves, orbits and crossing table: ``()`` without a
    ``[response]`` table or an unbalance.
    """
    unbalances = [e for e in spec.excitations if e.is_unbalance]
    if spec.response is None or not unbalances or not criticals:
        return ()
    rs = spec.response
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    speeds = np.asarray(rs.speeds_rad_s, dtype=float)
    span = (float(np.min(speeds)), float(np.max(speeds)))
    # station amplitudes only: the blades' modal stresses change nothing in them
    system = ResponseSystem(spec.rotor, rs.stations, None, options)
    e = unbalances[-1]  # as response_step: the last unbalance excitation's assessment
    centres = _centres(e, (), criticals, *span)
    peaks = tuple(find_peaks(system, e, centres, speed_range_rad_s=span)) if centres else ()
    return _assess(spec, criticals, centres, peaks, span)


def response_step(spec, reported: Sweep, found: tuple[Resonance, ...],
                  criticals: tuple[CriticalSpeed, ...] = ()) -> ResponseResult | None:
    """The forced response of every excitation, its orbits, the crossing table, the FRFs.

    Around every Campbell resonance of each excitation's order inside the response speeds
    (the critical speeds for the unbalance) the peak and its half-power points are found
    on the direct solve (:func:`bladeshaft.response.criteria.find_peaks`) and, with
    ``[response] refine`` (the default), speeds around them added to the response; the
    unbalance's peaks give every critical's API 617 / API RP 684 assessment.
    """
    if spec.response is None and spec.frf is None:
        return None
    rotor = spec.rotor
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    stresses = modal_stresses(spec)
    out = {}
    if spec.response is not None:
        rs = spec.response
        common = dict(stations=rs.stations, stresses=stresses, truncation=rs.truncation,
                      **options)
        speeds = np.asarray(rs.speeds_rad_s, dtype=float)
        span = (float(np.min(speeds)), float(np.max(speeds)))
        system = ResponseSystem(rotor, rs.stations, stresses, options)
        centres = tuple(_centres(e, found, criticals, *span) for e in spec.excitations)
        peaks = tuple(tuple(find_peaks(system, e, c, speed_range_rad_s=span)) if c else ()
                      for e, c in zip(spec.excitations, centres, strict=True))
        responses = tuple(
            forced_response(rotor, e, np.union1d(speeds, refinement_speeds(p, span))
                            if rs.refine and p else speeds, **common)
            for e, p in zip(spec.excitations, peaks, strict=True))
        assessed = ()
        for e, c, p in zip(spec.excitations, centres, peaks, strict=True):
            if e.is_unbalance:
                assessed = _assess(spec, criticals, c, p, span)
        orbits = []
        for r in responses:
            speeds = rs.orbit_speeds_rad_s
            if not speeds:
                k = int(np.unravel_index(np.argmax(r.major_semi_axis_m),
                                         r.major_semi_axis_m.shape)[0])
                speeds = (float(r.speed_rad_s[k]),)
            orbits.append(forced_response(rotor, r.excitation, speeds, **common))
        low, high = spec.analysis.operating_range_rad_s or (float(np.min(rs.speeds_rad_s)),
                                                           float(np.max(rs.speeds_rad_s)))
        crossings = crossing_peaks(rotor, reported, found, spec.excitations,
                                   speed_range_rad_s=(low, high),
                                   reference_station=rs.reference_station, stresses=stresses,
                                   **options) if reported.frame == "fixed" else ()
        out.update(responses=responses, orbits=tuple(orbits), crossings=crossings,
                   crossing_range_rad_s=(low, high), criticals=assessed, peaks=peaks,
                   peak_centres_rad_s=centres)
    if spec.frf is not None:
        f = spec.frf
        out["frf"] = frequency_response(rotor, f.speeds_rad_s, f.frequencies_hz,
                                        input_station=f.input_station,
                                        input_coordinate=f.input_coordinate,
                                        stations=f.stations, **options)
    return ResponseResult(**out)


def coupled_criticals(reported: Sweep, coupled) -> tuple:
    """A coupled rotor's critical speeds: each spool's 1x line, by reference speed.

    :func:`~bladeshaft.resonance.spool_critical_speeds` as one tuple of
    :class:`~bladeshaft.resonance.SpoolCriticalSpeed` (its ``shaft`` named), sorted by
    reference speed, then spool order.
    """
    from dataclasses import asdict

    from .resonance import SpoolCriticalSpeed, spool_critical_speeds

    rank = {name: i for i, name in enumerate(coupled.names)}
    out = [SpoolCriticalSpeed(**asdict(c), shaft=name)
           for name, found in spool_critical_speeds(reported, coupled).items() for c in found]
    return tuple(sorted(out, key=lambda c: (c.speed_rad_s, rank[c.shaft])))


def _run_coupled(spec, step) -> AnalysisResult:
    """The main job of several shafts: the Campbell sweep, each spool's orders and criticals.

    With the uncoupled curves (each spool alone, each bladed disk alone) and every
    spool's shaft lines. The other steps are refused at the model file, or not computed
    for a coupled rotor yet: the critical speed map (the README's two-spool section).
    """
    from .resonance import spool_resonances

    coupled = verified_only(step("campbell", "Campbell sweep", campbell_step, spec))
    reported = coupled.lowest(spec.analysis.n_modes)
    orders = dict(spec.analysis.spool_engine_orders)
    criticals = coupled_criticals(reported, spec.rotor)
    return AnalysisResult(
        spec=spec, campbell=coupled,
        uncoupled=step("uncoupled", "uncoupled sweeps", coupled_uncoupled_step, spec),
        resonances=tuple(spool_resonances(reported, spec.rotor, orders)),
        critical_speeds=criticals,
        shapes=step("shaft-line shapes", None, coupled_shapes_step, spec, reported, criticals),
        stiffness_cases=step("stiffness sweeps", "stiffness sweeps", stiffness_step, spec),
        spool_responses=step("forced response", None, spool_response_step, spec),
        spool_harmonic_responses=step("harmonic response", None, spool_harmonic_step, spec),
        spool_frf=step("frequency response", None, spool_frf_step, spec))


def spool_frf_step(spec):
    """Several shafts: the ``[frf]`` receptances, ``None`` without ``[frf]``.

    :func:`~bladeshaft.response.spools.spool_frequency_response` of the unit load at
    ``input_station`` of ``shaft``, at the ``(shaft, station)`` outputs.
    """
    from .response.spools import spool_frequency_response

    f = getattr(spec, "spool_frf", None)
    if f is None:
        return None
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    return spool_frequency_response(spec.rotor, f.speeds_rad_s, f.frequencies_hz,
                                    input_shaft=f.shaft, input_station=f.input_station,
                                    input_coordinate=f.input_coordinate,
                                    stations=f.stations, **options)


def spool_alone_name(name: str) -> str:
    """Name of spool ``name`` alone on its own bearings (no intershaft bearing)."""
    return f"shaft {name} alone on its bearings"


def spool_disk_name(spool, index: int) -> str:
    """Name of bladed disk ``index`` of ``spool`` alone, hub clamped, in ``results.json``."""
    station = spool.rotor.disks[index].station
    return f"flexible disk {index} (station {station}) of shaft {spool.name}, rigid shaft"


def coupled_uncoupled_step(spec, *, progress: StepProgress | None = None) -> UncoupledSweeps:
    """Several shafts: each spool alone and each bladed disk alone, at its own speed.

    Against the reference speed, as the coupled sweep: each spool on its own bearings to
    ground with its disks, turning at its ``speed_ratio`` times the speed, without the
    intershaft bearings (:func:`spool_alone_name`); each bladed disk with modes alone on
    a rigid shaft, hub clamped, at its spool's speed (:func:`spool_disk_name`). A spool
    whose stations are all clamped has no line alone (its disks are drawn). Every sweep
    is a one-spool :class:`CoupledRotor`, so its tables stay against the reference speed.
    """
    from .model.spools import Spool

    coupled, an = spec.rotor, spec.analysis
    systems = []
    for spool in coupled.spools:
        if spool.rotor.has_shaft_coordinates:
            systems.append((spool_alone_name(spool.name), CoupledRotor([spool])))
        for index, alone in spool.rotor.hub_clamped_disks():
            systems.append((spool_disk_name(spool, index),
                            CoupledRotor([Spool(spool.name, alone, spool.speed_ratio)])))
    tick = _counted(progress, len(systems))
    opts = an.assembly_options
    disks, alone = [], []
    for name, system in systems:
        sweep = campbell(system, an.speeds_rad_s, **an.band_options(system),
                         **an.eigen_options, **opts)
        (disks if name.startswith("flexible disk") else alone).append(
            (name, verified_only(sweep.lowest(an.n_modes))))
        tick()
    return UncoupledSweeps(hub_clamped=tuple(disks), spools=tuple(alone))


def coupled_shapes_step(spec, sweep: Sweep, criticals) -> tuple[ShaftLineShape, ...]:
    """Several shafts: every spool's line of the modes at the first critical speeds.

    As :func:`shapes_step`: the modes at the first :data:`MAX_SHAPES` critical speeds (of
    any shaft's 1x line, at the nearest sweep point), else the four lowest at the top
    speed; each mode drawn on every spool of two or more stations
    (:func:`~bladeshaft.shapes.coupled_shaft_line_shapes`).
    """
    from .shapes import coupled_shaft_line_shapes

    coupled = spec.rotor
    if not any(s.rotor.n_stations >= 2 for s in coupled.spools):
        return ()
    speeds = sweep.speed_rad_s
    opts = spec.analysis.assembly_options
    if not criticals:
        return coupled_shaft_line_shapes(coupled, sweep, speeds.size - 1, **opts)
    out = []
    for c in list(criticals)[:MAX_SHAPES]:
        k = int(np.argmin(np.abs(speeds - c.speed_rad_s)))
        out.extend(coupled_shaft_line_shapes(coupled, sweep, k, [c.mode], **opts))
    return tuple(out)


def spool_response_step(spec) -> tuple:
    """Several shafts: the steady state of each shaft's ``[[unbalance]]`` tables.

    :func:`~bladeshaft.response.spools.spool_unbalance_response` over ``[response]
    speeds_rad_s`` (the reference speed): one response per shaft, its unbalances at its
    own frequency ``|speed_ratio| x speed``; ``()`` without unbalances.
    """
    from .response.spools import spool_unbalance_response

    given = getattr(spec, "spool_response", None)
    if given is None or not given.unbalances:
        return ()
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    return spool_unbalance_response(spec.rotor, dict(given.unbalances), given.speeds_rad_s,
                                    **options)


def spool_harmonic_step(spec) -> tuple:
    """Several shafts: the steady state of each shaft's ``[[harmonic_load]]`` tables.

    :func:`~bladeshaft.response.spools.spool_harmonic_response` over ``[response]
    speeds_rad_s`` (the reference speed): one response per shaft and order (times that
    shaft's speed) or fixed frequency; ``()`` without harmonic loads.
    """
    from .response.spools import spool_harmonic_response

    given = getattr(spec, "spool_response", None)
    if given is None or not given.loads:
        return ()
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    return tuple(spool_harmonic_response(spec.rotor, shaft, excitation, given.speeds_rad_s,
                                         **options) for shaft, excitation in given.loads)


def run(spec, *, log: Log | None = None, progress: Progress | None = None) -> AnalysisResult:
    """Every step the model file asks for (module docstring), timed in ``log``.

    Parameters
    ----------
    spec : bladeshaft.inputs.ModelFile
    log : callable, optional
        Receives the duration of each step longer than a second.
    progress : callable, optional
        ``progress(stage, done, total)`` through every step (:data:`STAGES`).
    """
    def step(label: str, stage: str | None, fn, *args):
        start = time.perf_counter()
        # without a callback, the step is called exactly as before progress existed
        out = (fn(*args) if progress is None or stage is None
               else fn(*args, progress=_stage(progress, stage)))
        if log is not None and time.perf_counter() - start > 1.0:
            log(f"  {label}: {time.perf_counter() - start:.1f} s")
        return out

    if isinstance(spec.rotor, CoupledRotor):  # [[shaft]] tables: several spools
        return _run_coupled(spec, step)
    motion = getattr(spec.analysis, "motion", "lateral")
    if motion == "torsional_axial":  # the lateral steps do not apply (model_file.md)
        return AnalysisResult(spec=spec, campbell=None, uncoupled=UncoupledSweeps(),
                              resonances=(), torsional_axial=step(
                                  "torsional/axial sweep", TORSIONAL_AXIAL_STAGE,
                                  torsional_axial_step, spec),
                              torsional_axial_responses=step(
                                  "torsional/axial response", None,
                                  torsional_axial_response_step, spec))
    coupled = verified_only(step("campbell", "Campbell sweep", campbell_step, spec))
    reported = coupled.lowest(spec.analysis.n_modes)
    uncoupled = step("uncoupled", "uncoupled sweeps", uncoupled_step, spec)
    diagram, margins = step("interference", "interference", interference_step, spec, log)
    criticals = tuple(critical_speeds(reported)) if reported.frame == "fixed" else ()
    found = tuple(resonances(reported, spec.analysis.engine_orders))
    return AnalysisResult(
        spec=spec,
        campbell=coupled,
        uncoupled=uncoupled,
        resonances=found,
        critical_speeds=criticals,
        critical_speed_map=step("critical speed map", None, critical_map_step, spec),
        shapes=step("shaft-line shapes", None, shapes_step, spec, reported, criticals),
        stiffness_cases=step("stiffness sweeps", "stiffness sweeps", stiffness_step, spec),
        convergence=step("convergence in pairs", "convergence", convergence_step, spec),
        strip_convergence=step("convergence in strips", "strip breakdowns", strip_step, spec),
        interference=diagram,
        margins=margins,
        response=step("forced response", None, response_step, spec, reported, found,
                      criticals),
        # motion = "all": the torsional/axial family besides (None for "lateral")
        torsional_axial=(None if motion == "lateral" else step(
            "torsional/axial sweep", TORSIONAL_AXIAL_STAGE, torsional_axial_step, spec)),
        torsional_axial_responses=step("torsional/axial response", None,
                                       torsional_axial_response_step, spec),
    )


TORSIONAL_AXIAL_STAGE = "torsional/axial sweep"
"""The :data:`STAGES` name of :func:`torsional_axial_step`."""


def torsional_axial_response_step(spec) -> tuple:
    """The steady state under the axial forces and torques of the model file (issue 18).

    One :class:`~bladeshaft.response.TorsionalAxialResponse` per order (or fixed
    frequency) of the ``[[harmonic_load]]`` tables of direction ``"axial"`` / ``"torsion"``
    (:attr:`~bladeshaft.inputs.ModelFile.torsional_axial_loads`), over their speeds
    (sorted, each once) with, unless ``[response] refine = false``, the speeds that resolve
    each peak (:func:`~bladeshaft.response.torsional_axial_peak_speeds`), with the
    analysis's ``coriolis`` and ``centrifugal_stiffening``; ``()`` without such loads
    (always with ``analysis.motion = "lateral"``, which refuses them).
    """
    from .response import torsional_axial_peak_speeds, torsional_axial_response

    loads = getattr(spec, "torsional_axial_loads", ())
    if not loads or getattr(spec.analysis, "motion", "lateral") == "lateral":
        return ()
    options = {"coriolis": spec.analysis.coriolis,
               "stiffening": spec.analysis.centrifugal_stiffening}
    speeds = np.unique(spec.torsional_axial_speeds_rad_s)
    out = []
    for group in loads:
        r = torsional_axial_response(spec.rotor, group, speeds, **options)
        if spec.torsional_axial_refine:  # every peak resolved on the direct solve
            extra = torsional_axial_peak_speeds(spec.rotor, r, **options)
            if extra.size:
                r = torsional_axial_response(spec.rotor, group, np.union1d(speeds, extra),
                                             **options)
        out.append(r)
    return tuple(out)


@dataclass(frozen=True, eq=False)
class TorsionalAxialResult:
    """The torsional/axial family of the main job (``[analysis] motion`` not lateral).

    Attributes
    ----------
    sweep : bladeshaft.torsional_axial.TorsionalAxialSweep
        Every tracked curve of the axial/torsional coordinates over ``[analysis]
        speeds_rad_s`` (dense solves, or the band with ``solver = "band"``; the speeds of
        the lateral sweep).
    n_modes : int or None
        ``[analysis] n_modes``: the results and figures hold the lowest ``n_modes`` curves
        (:attr:`reported`), as the lateral family's; ``None``: all.
    engine_orders : tuple of int
        ``[analysis] engine_orders``.
    fixed_frequencies_hz : tuple of float
        ``[analysis] fixed_frequencies_hz`` [Hz].
    resonances : tuple of TorsionalAxialResonance
        Crossings of the reported curves with the engine-order and fixed-frequency lines.
    critical_speeds : tuple of TorsionalAxialResonance
        Torsional (and axial) critical speeds: crossings of the reported curves with the
        ``1x`` line, whatever the engine orders.
    """

    sweep: object
    n_modes: int | None
    engine_orders: tuple[int, ...]
    fixed_frequencies_hz: tuple[float, ...]
    resonances: tuple
    critical_speeds: tuple

    @property
    def reported(self):
        """The sweep restricted to ``n_modes`` curves (all if not given)."""
        return self.sweep.lowest(self.n_modes)

    @property
    def any_unstable(self) -> bool:
        """A growth rate beyond its solve's error bound anywhere (every computed curve)."""
        return bool(self.sweep.unstable.any())

    def unstable_at(self, speeds_rad_s) -> np.ndarray:
        """Mask of the speeds [rad/s] where the family is unstable, from this sweep.

        A speed is unstable where, on some computed curve, the growth rate less its
        solve's error bound, interpolated linearly between the two sweep speeds around
        it, is above 0 (at a sweep speed exactly :attr:`~bladeshaft.torsional_axial.
        TorsionalAxialSweep.unstable`): there the steady-state forced response means
        nothing (free vibration grows). Speeds outside the sweep's range, and unverified
        points (NaN), are never flagged: not judged.
        """
        sweep = self.sweep
        speeds = np.asarray(speeds_rad_s, dtype=float)
        grid = sweep.speed_rad_s
        excess = sweep.growth_rate_1_s - (0.0 if sweep.growth_rate_tolerance_1_s is None
                                          else sweep.growth_rate_tolerance_1_s)
        inside = (speeds >= grid[0]) & (speeds <= grid[-1])
        out = np.zeros(speeds.shape, dtype=bool)
        if grid.size == 1:
            out[inside] = bool(np.any(excess[0] > 0))
            return out
        with np.errstate(invalid="ignore"):
            for column in excess.T:
                out |= inside & (np.interp(speeds, grid, column) > 0)
        return out

    def at_crossing(self, crossing) -> tuple[float, float]:
        """``(damping_ratio, log_decrement)`` of a crossing's curve, interpolated linearly.

        As the lateral critical speeds' (:func:`bladeshaft.resonance.critical_speeds`);
        NaN for a curve that does not oscillate there.
        """
        sweep = self.reported
        speeds = sweep.speed_rad_s
        j = crossing.mode - 1
        i = int(np.searchsorted(speeds, crossing.speed_rad_s, side="right") - 1)
        i = min(max(i, 0), speeds.size - 2)
        t = (crossing.speed_rad_s - speeds[i]) / (speeds[i + 1] - speeds[i])
        z, d = ((1 - t) * a[i, j] + t * a[i + 1, j]
                for a in (sweep.damping_ratio, sweep.log_decrement))
        return float(z) + 0.0, float(d) + 0.0


def _verified_family(sweep):
    """A torsional/axial sweep without the numbers of its unverified points (NaN there).

    As :func:`verified_only` for the lateral sweeps: a point whose backward error exceeds
    :data:`bladeshaft.solve.band.BACKWARD_ERROR_BOUND` is no result, so no figure, crossing
    or file shows it (``results.json`` names it); its residual is kept.
    """
    from .solve.band import BACKWARD_ERROR_BOUND

    ok = ~(sweep.residual > BACKWARD_ERROR_BOUND)
    if ok.all():
        return sweep
    return replace(sweep, frequency_hz=np.where(ok, sweep.frequency_hz, np.nan),
                   growth_rate_1_s=np.where(ok, sweep.growth_rate_1_s, np.nan))


def torsional_axial_band(analysis) -> dict:
    """The torsional/axial family's band with ``solver = "band"``.

    ``n_modes`` or ``max_frequency_hz`` if given, else every mode below
    :data:`~bladeshaft.inputs.model_file.DEFAULT_BAND_MARGIN` times the highest line: the
    steepest engine order at the top speed or the highest fixed frequency (the modes a
    line can cross), else the default number of modes.
    """
    from .inputs.model_file import DEFAULT_BAND_MARGIN

    band = analysis._band()  # the lateral family's rule: the engine orders at the top speed
    fixed = tuple(getattr(analysis, "fixed_frequencies_hz", ()))
    if analysis.n_modes is None and analysis.max_frequency_hz is None and fixed:
        top_hz = DEFAULT_BAND_MARGIN * max(fixed)
        if band.get("max_frequency_hz", 0.0) < top_hz:
            band = {"max_frequency_hz": top_hz}
    return band


def torsional_axial_step(spec, *, progress: StepProgress | None = None
                         ) -> TorsionalAxialResult | None:
    """The torsional/axial Campbell sweep, its resonances and critical speeds.

    :func:`~bladeshaft.torsional_axial.torsional_axial_campbell` over ``[analysis]
    speeds_rad_s`` with its ``coriolis`` and ``centrifugal_stiffening`` switches (every
    mode densely; with ``solver = "band"`` the band of :func:`torsional_axial_band`),
    the lowest ``n_modes`` curves reported, their crossings with the engine orders and
    ``fixed_frequencies_hz`` (:func:`~bladeshaft.torsional_axial.
    torsional_axial_resonances`) and with the ``1x`` line (critical speeds). ``None``
    for ``motion = "lateral"``.
    """
    from .torsional_axial import torsional_axial_campbell, torsional_axial_resonances

    an = spec.analysis
    if getattr(an, "motion", "lateral") == "lateral":
        return None
    tick = _counted(progress, 1)  # the sweep in one batch: one unit
    band = ({"solver": "band", **torsional_axial_band(an)} if an.solver == "band" else {})
    sweep = _verified_family(torsional_axial_campbell(
        spec.rotor, an.speeds_rad_s, coriolis=an.coriolis,
        stiffening=an.centrifugal_stiffening, **band))
    tick()
    reported = sweep.lowest(an.n_modes)
    fixed = tuple(getattr(an, "fixed_frequencies_hz", ()))
    return TorsionalAxialResult(
        sweep=sweep, n_modes=an.n_modes, engine_orders=tuple(an.engine_orders),
        fixed_frequencies_hz=fixed,
        resonances=tuple(torsional_axial_resonances(reported, an.engine_orders, fixed)),
        critical_speeds=tuple(torsional_axial_resonances(reported, (1,), ())))


def torsional_axial_summary_lines(spec) -> list[str]:
    """``bladeshaft check``'s lines of the axial/torsional model (``motion`` not lateral).

    The coordinates, each flexible disk's ND = 0 set, the thrust/torsional restraints and
    couplings, and what the main job computes of the family (:func:`torsional_axial_step`).
    """
    from .model import MountedDisk
    from .torsional_axial import assemble_torsional_axial

    rotor, motion = spec.rotor, getattr(spec.analysis, "motion", "lateral")
    if motion == "lateral":
        return []
    mats = assemble_torsional_axial(rotor, 0.0)
    lines = [f"motion: {motion}: {len(mats.coordinates)} axial/torsional coordinates (after "
             "clamps)"]
    for i, d in enumerate(rotor.disks):
        if isinstance(d, MountedDisk) and d.nd0 is not None:
            lines.append(f"disk {i}: {d.nd0.n_modes} ND = 0 mode(s) at "
                         + ", ".join(f"{f:.4g}" for f in d.nd0.frequencies_hz) + " Hz")
    for b in rotor.active_bearings:
        if any((b.kzz, b.czz, b.torsional_stiffness_n_m_rad, b.torsional_damping_n_m_s_rad)):
            lines.append(f"{b.label}: kzz {b.kzz:.4g} N/m, czz {b.czz:.4g} N s/m, "
                         f"torsional {b.torsional_stiffness_n_m_rad:.4g} N m/rad, "
                         f"{b.torsional_damping_n_m_s_rad:.4g} N m s/rad")
    for c in rotor.torsional_couplings:
        lines.append(f"{c.label}: stations {c.station_a}-{c.station_b}, "
                     f"{c.stiffness_n_m_rad:.4g} N m/rad, {c.damping_n_m_s_rad:.4g} N m s/rad")
    an = spec.analysis
    fixed = tuple(getattr(an, "fixed_frequencies_hz", ()))
    if an.solver == "band":
        band = torsional_axial_band(an)
        solver = ("band of " + (f"the lowest {band['n_modes']} modes" if "n_modes" in band
                                else f"the modes below {band['max_frequency_hz']:.4g} Hz"))
    else:
        solver = "dense (every mode)"
    lines.append(f"torsional/axial Campbell sweep: the same speeds, {solver}, engine orders "
                 + (", ".join(str(k) for k in an.engine_orders) or "none")
                 + ", fixed frequencies "
                 + (", ".join(f"{f:g}" for f in fixed) + " Hz" if fixed else "none")
                 + "; critical speeds on the 1x line")
    lines += _torsional_axial_load_lines(spec)
    if motion == "torsional_axial":
        lines.append("lateral family: not solved (motion = 'torsional_axial'); give motion = "
                     "'all' for both families")
    return lines


def _torsional_axial_load_lines(spec) -> list[str]:
    """``bladeshaft check``'s lines of the axial forces and torques.

    One line per load (its line, station, amplitude with its unit, phase), then the speeds
    their response is solved at (:func:`torsional_axial_response_step`).
    """
    groups = getattr(spec, "torsional_axial_loads", ())
    lines = []
    number = 0
    for group in groups:
        for load in group:
            number += 1
            parts = [p for p in (f"axial force {load.axial_force_n:.4g} N"
                                 if load.axial_force_n else "",
                                 f"torque {load.torque_n_m:.4g} N m" if load.torque_n_m else "")
                     if p]
            lines.append(f"torsional/axial load {number}: {load.line} line, station "
                         f"{load.station}, {' and '.join(parts)}, phase {load.phase_rad:g} rad")
    if groups:
        speeds = np.unique(spec.torsional_axial_speeds_rad_s)
        lines.append(f"torsional/axial response: {len(groups)} line(s) at {speeds.size} speeds "
                     f"from {speeds[0]:g} to {speeds[-1]:g} rad/s"
                     + (", every peak refined" if spec.torsional_axial_refine else ""))
    return lines


MAX_TIMED_SOLVE_SECONDS = 1.0
"""``bladeshaft check`` times one eigen solve for its estimate only if the cost model
(:func:`bladeshaft.limits.sweep_seconds`) puts it below this; past it the model's figure is
reported instead."""


def model_summary_lines(spec, *, estimate: bool = True) -> list[str]:
    """What a model file describes, as lines for ``bladeshaft check`` (nothing is solved).

    The rotor's stations, masses, coordinates, disks and bearings, the sweeps asked for,
    and (``estimate``) a rough time of the Campbell sweep: one eigen solve at the top
    speed, timed, times the number of speeds (the tracker's refinements, the uncoupled
    sweeps and the other steps come on top); for a rotor whose one solve the cost model
    puts past :data:`MAX_TIMED_SOLVE_SECONDS`, the cost model's figure. A sweep the main job
    would refuse (:func:`bladeshaft.limits.check_sweep`) is refused here with its message.
    """
    from .model import MountedDisk
    from .shaft import BeamShaft, ElementShaft

    if isinstance(spec.rotor, CoupledRotor):
        return _coupled_summary_lines(spec, estimate=estimate)
    rotor, an = spec.rotor, spec.analysis
    lines = [f"model file: {spec.path}"]
    shaft = rotor.shaft
    if rotor.n_stations == 1:
        lines.append(f"rotor: one station (the hub) on a {shaft.kind} support"
                     + (f", EI = {shaft.ei_n_m2:g} N m^2, length {shaft.length_m:g} m"
                        if getattr(shaft, "ei_n_m2", None) is not None else ""))
    else:
        z = rotor.positions_m
        elements = isinstance(shaft, BeamShaft | ElementShaft)
        mass = f", {shaft.total_mass_kg:.4g} kg" if elements else ""
        kind = ("beam" if isinstance(shaft, BeamShaft) else
                f"elements ({shaft.n_elements} on {shaft.n_spans} spans, materials "
                + ", ".join(m.name for m in shaft.materials) + ")"
                if isinstance(shaft, ElementShaft) else "matrices")
        lines.append(f"shaft: {kind}, "
                     f"{rotor.n_stations} stations from {z[0]:g} to {z[-1]:g} m{mass}")
    lines.append(f"coordinates: {rotor.layout.size} ({rotor.n_dof} after clamps and "
                 "condensation)")
    total = float(shaft.total_mass_kg) if isinstance(shaft, BeamShaft | ElementShaft) else 0.0
    for i, d in enumerate(rotor.disks):
        name = f" {d.name!r}" if getattr(d, "name", None) else ""
        if isinstance(d, MountedDisk):
            bd = d.disk
            total += bd.total_mass_kg
            lines.append(f"disk {i}{name}: flexible, station {d.station}, {bd.n_blades} "
                         f"blades, {bd.total_mass_kg:.4g} kg, {bd.n_modes} ND = 1 pair(s) at "
                         + ", ".join(f"{f:.4g}" for f in bd.frequency_hz) + " Hz")
        else:
            total += d.mass_kg
            lines.append(f"disk {i}{name}: rigid, station {d.station}, {d.mass_kg:.4g} kg, "
                         f"Ip {d.polar_inertia_kg_m2:.4g} kg m^2, Id "
                         f"{d.diametral_inertia_kg_m2:.4g} kg m^2")
    if rotor.n_stations > 1:
        lines.append(f"rotor mass: {total:.4g} kg")
    for b in rotor.bearings:
        name = f" {b.name!r}" if b.name else ""
        if b.clamped:
            lines.append(f"bearing{name}: station {b.station}, clamped")
            continue
        k = b.coefficients(*b.table_points[0])
        lines.append(f"bearing{name}: station {b.station}, kxx {k[0][0, 0]:.4g}, kyy "
                     f"{k[0][1, 1]:.4g} N/m, cxx {k[1][0, 0]:.4g}, cyy {k[1][1, 1]:.4g} N s/m"
                     + (" (tabulated)" if b.is_tabulated else "")
                     + (" (against whirl frequency: at its first table point)"
                        if b.is_frequency_dependent else "")
                     + (" (mass coefficients)" if b.has_mass else ""))
    if rotor.shaft_damping is not None:
        d = rotor.shaft_damping
        lines.append(f"shaft damping: alpha {d.alpha_1_s:g} 1/s, beta {d.beta_s:g} s "
                     f"({d.frame})")
    if rotor.rayleigh_damping is not None:
        d = rotor.rayleigh_damping
        lines.append(f"rotor damping: alpha {d.alpha_1_s:g} 1/s, beta {d.beta_s:g} s "
                     "(alpha M + beta K, every part but the bearings, stationary)")
    speeds = an.speeds_rad_s
    lines.append(f"Campbell sweep: {speeds.size} speeds from {speeds[0]:g} to {speeds[-1]:g} "
                 f"rad/s, {an.frame} frame, engine orders "
                 + (", ".join(str(k) for k in an.engine_orders) or "none"))
    if an.operating_range_rad_s is not None:
        lines.append("operating range: {:g}-{:g} rad/s".format(*an.operating_range_rad_s))
    lines += torsional_axial_summary_lines(spec)
    for section, present in (("[stiffness_sweep]", spec.stiffness_sweep),
                             ("[convergence]", spec.convergence),
                             ("[interference]", spec.interference),
                             ("[mode_shapes]", spec.mode_shapes),
                             ("[response]", spec.response), ("[frf]", spec.frf)):
        if present is not None:
            lines.append(f"{section}: asked for")
    for e in spec.excitations:
        lines.append(f"excitation: {e.name}")
    # motion = "torsional_axial" solves no lateral sweep: no lateral estimate
    if estimate and getattr(an, "motion", "lateral") != "torsional_axial":
        from .assembly import coefficients
        from .limits import check_sweep, sweep_seconds
        from .solve import natural_modes, single_threaded_blas

        band = an.band_options(rotor)
        if band and band.get("solver") != "dense":  # the band solver's cost model
            from .limits import band_sweep_seconds
            from .solve.band import guard_modes

            k = band.get("n_modes") or 24  # a max_frequency_hz band: its size is found later
            k += guard_modes(k)
            modelled = check_sweep(speeds.size, rotor.n_dof, name="speeds_rad_s",
                                   band_modes=k)
            lines.append(f"estimated Campbell sweep: about {modelled:.3g} s from the band "
                         f"solver's cost model (bladeshaft.limits.band_sweep_seconds: "
                         f"{band_sweep_seconds(1, rotor.n_dof, k):.3g} s per speed for about "
                         f"{k} modes at order {rotor.n_dof}; tracking refinements and the "
                         "other steps add to it)")
            return lines
        # the main job's own refusal first (a dense sweep past the limit), from the cost
        # model: timing a solve of a 12 000-coordinate rotor took hours and 12 GB
        modelled = check_sweep(speeds.size, rotor.n_dof, name="speeds_rad_s")
        if sweep_seconds(1, rotor.n_dof) > MAX_TIMED_SOLVE_SECONDS:
            lines.append(f"estimated Campbell sweep: about {modelled:.3g} s from the cost model "
                         f"(bladeshaft.limits.sweep_seconds: "
                         f"{sweep_seconds(1, rotor.n_dof):.3g} s per speed at order "
                         f"{rotor.n_dof}, too long to time here; tracking refinements and the "
                         "other steps add to it)")
            return lines
        poly = coefficients(rotor, **an.assembly_options)
        # timing only: a frequency-dependent bearing at a frequency its tables hold
        whirl = next((float(t.bearing.frequencies_rad_s[0]) for t in poly.tables
                      if t.is_frequency_dependent), None)
        with single_threaded_blas():
            natural_modes(poly.at(float(speeds[-1]), whirl))  # warm
            start = time.perf_counter()
            natural_modes(poly.at(float(speeds[-1]), whirl))
            one = time.perf_counter() - start
        matched = whirl is not None and an.bearing_frequency == "matched"
        lines.append(f"estimated Campbell sweep: about {max(one * speeds.size, 0.1):.1f} s "
                     f"({one * 1e3:.0f} ms per speed; tracking refinements and the other "
                     "steps add to it"
                     + ("; the matched whirl repeats the solve a few times per speed)"
                        if matched else ")"))
    return lines


def _coupled_summary_lines(spec, *, estimate: bool) -> list[str]:
    """:func:`model_summary_lines` of several shafts.

    Each spool's lines, prefixed by its name, the intershaft bearings, the engine orders
    of each shaft, and what is not computed.
    """
    coupled, an = spec.rotor, spec.analysis
    lines = [f"model file: {spec.path}",
             f"shafts: {coupled.n_spools} coaxial spools ({', '.join(coupled.names)}); the "
             "speeds are the reference speed, each spool spins at speed_ratio x speed"]
    for s in coupled.spools:
        sense = "co-rotating" if s.speed_ratio > 0 else "counter-rotating"
        lines.append(f"{s.name}: speed ratio {s.speed_ratio:g} ({sense})")
        own = model_summary_lines(replace(spec, rotor=s.rotor, analysis=replace(
            an, spool_engine_orders=None, spool_speed_ratios=())), estimate=False)
        end = next(i for i, line in enumerate(own) if line.startswith("Campbell sweep"))
        lines += [f"{s.name}: {line}" for line in own[1:end]]
    for ib in coupled.intershaft_bearings:
        k, c = ib.bearing.coefficients(*ib.bearing.table_points[0])[:2]
        (a, b), (i, j) = ib.shafts, ib.stations
        lines.append(f"intershaft bearing {ib.label!r}: {a} station {i} to {b} station {j}, "
                     f"kxx {k[0, 0]:.4g}, kyy {k[1, 1]:.4g} N/m, cxx {c[0, 0]:.4g}, cyy "
                     f"{c[1, 1]:.4g} N s/m" + (" (tabulated)" if ib.bearing.is_tabulated
                                               else ""))
    lines.append(f"coordinates: {coupled.n_dof} (after clamps and condensation)")
    speeds = an.speeds_rad_s
    orders = "; ".join(f"{name} " + (", ".join(map(str, ks)) or "none")
                       for name, ks in an.spool_engine_orders) or "none"
    lines.append(f"Campbell sweep: {speeds.size} reference speeds from {speeds[0]:g} to "
                 f"{speeds[-1]:g} rad/s, fixed frame, engine orders {orders} (lines k x "
                 "|speed_ratio| x speed)")
    if an.operating_range_rad_s is not None:
        lines.append("operating range: {:g}-{:g} rad/s".format(*an.operating_range_rad_s))
    given = getattr(spec, "spool_response", None)
    if given is not None:
        for name, unbalances in given.unbalances:
            lines.append(f"unbalance on {name}: " + ", ".join(
                f"{u.magnitude_kg_m:.4g} kg m at station {u.station}" for u in unbalances)
                + f" (at {abs(coupled.spool(name).speed_ratio):g} x the speed)")
        for name, excitation in given.loads:
            at = (f"order {excitation.order:g} x the speed of {name}"
                  if excitation.order is not None else f"{excitation.frequency_hz:g} Hz")
            lines.append(f"harmonic load on {name}: {len(excitation.loads)} load(s) at "
                         f"station(s) {', '.join(str(x.station) for x in excitation.loads)}"
                         f" ({at})")
        speeds_r = given.speeds_rad_s
        lines.append(f"[response]: {speeds_r.size} reference speeds from {speeds_r[0]:g} to "
                     f"{speeds_r[-1]:g} rad/s at {len(given.stations)} stations")
    frf = getattr(spec, "spool_frf", None)
    if frf is not None:
        lines.append(f"[frf]: unit {frf.input_coordinate} load at station "
                     f"{frf.input_station} of {frf.shaft}, {frf.speeds_rad_s.size} reference "
                     f"speed(s) x {frf.frequencies_hz.size} frequencies, "
                     f"{len(frf.stations)} output stations")
    st = spec.stiffness_sweep
    if st is not None:
        lines.append(f"[stiffness_sweep]: shaft {st.shaft}'s stiffness times {st.scale.size} "
                     f"factors from {st.scale[0]:g} to {st.scale[-1]:g}, at "
                     f"{len(st.speeds_rad_s)} reference speed(s), pairs {list(st.n_modes)}")
    lines.append("uncoupled curves: each shaft alone on its bearings, each bladed disk alone "
                 "(hub clamped), at its own speed; shaft lines: every shaft's")
    lines.append("not computed for several shafts yet: the critical speed map")
    if estimate:
        from .limits import band_sweep_seconds, check_sweep, sweep_seconds
        from .solve.band import guard_modes

        band = an.band_options(coupled)
        if band and band.get("solver") != "dense":
            k = band.get("n_modes") or 24
            k += guard_modes(k)
            modelled = check_sweep(speeds.size, coupled.n_dof, name="speeds_rad_s",
                                   band_modes=k)
            per = band_sweep_seconds(1, coupled.n_dof, k)
            lines.append(f"estimated Campbell sweep: about {modelled:.3g} s from the band "
                         f"solver's cost model ({per:.3g} s per speed for about {k} modes at "
                         f"order {coupled.n_dof}; tracking refinements add to it)")
        else:
            modelled = check_sweep(speeds.size, coupled.n_dof, name="speeds_rad_s")
            lines.append(f"estimated Campbell sweep: about {modelled:.3g} s from the cost "
                         f"model ({sweep_seconds(1, coupled.n_dof):.3g} s per speed at order "
                         f"{coupled.n_dof}, dense)")
    return lines


class _Recorded:
    """The warnings recorded so far, as ``"Category: message"`` lines (a live view)."""

    def __init__(self, records: list) -> None:
        self._records = records

    def __len__(self) -> int:
        return len(self._records)

    def __getitem__(self, index):
        if isinstance(index, slice):
            return [self[i] for i in range(len(self))[index]]
        w = self._records[index]
        return f"{w.category.__name__}: {w.message}"

    def __iter__(self):
        return (self[i] for i in range(len(self)))


@contextmanager
def recorded_warnings() -> Iterator[_Recorded]:
    """Record every warning issued while the block runs, then show each to the user.

    ``warnings.catch_warnings(record=True)``: the filters in force apply as usual (an
    ``error`` filter still raises, ``ignore`` still hides, a repeated warning is still
    shown once), nothing outside the block is changed, and the filters and
    ``warnings.showwarning`` are as before when it ends. Yields the live sequence of
    ``"Category: message"`` lines (for the report); when the block ends, normally or by
    an exception, each recorded warning is shown through ``warnings.showwarning``, as it
    would have been without the block (the command line's one-line ``warning:``).
    """
    records: list = []
    try:
        with warnings.catch_warnings(record=True) as records:
            yield _Recorded(records)
    finally:
        for w in records:
            warnings.showwarning(w.message, w.category, w.filename, w.lineno, w.file, w.line)


def analyze(model, out_dir: str | Path, *, overwrite: bool = False, plots: bool = True,
            log: Log | None = None, cache_dir: str | Path | None = None,
            command: str | None = None, progress: Progress | None = None) -> AnalysisResult:
    """Run everything the model file asks for and write it to ``out_dir``.

    Writes ``results.json``, ``resonances.csv``, ``campbell.nc``, ``campbell.csv`` and
    ``report.html`` (with an excitation also ``response.json``, ``response.nc`` and
    ``crossings.csv``); with ``plots`` the figures ``campbell.png``,
    ``stiffness_<speed>rad_s_b<n>[_no_coriolis].png``, ``convergence_modes.png``,
    ``convergence_strips.png`` and ``interference_<speed>rad_s.png``; with a
    ``[mode_shapes]`` table the folder ``mode_shapes/`` (VTU and PVD files for
    ParaView). With ``[analysis] motion`` not lateral also
    ``torsional_axial_campbell.csv``, ``torsional_axial_resonances.csv``,
    ``torsional_axial_campbell.png`` and (``"all"``) ``campbell_all.png``; with
    ``"torsional_axial"`` only those, ``results.json`` and ``report.html``.
    The folder is written whole or not at all
    (:class:`bladeshaft.outputs.folder.OutputFolder`): checked before any work, locked against
    a concurrent run, built beside the target and renamed into place at the end;
    ``results.json`` records ``status = "complete"`` and the run's provenance.

    Parameters
    ----------
    model : str, Path or bladeshaft.inputs.ModelFile
        The model file, or one already loaded.
    out_dir : str or Path
        Output folder.
    overwrite : bool
        Replace an existing folder of bladeshaft outputs.
    plots : bool
        Write the figures (the report then shows only its own Campbell diagram).
    log : callable, optional
        Receives progress messages; ``None`` is silent.
    cache_dir : str or Path, optional
        FE disk cache folder (see :func:`bladeshaft.inputs.load_model`).
    command : str, optional
        The command line, recorded in the provenance.
    progress : callable, optional
        ``progress(stage, done, total)`` through every stage (:data:`STAGES`).

    Raises
    ------
    bladeshaft.outputs.folder.OutputError
        If ``out_dir`` cannot or must not be written (before any work is done).
    """
    from .inputs import ModelFile, load_model
    from .outputs import write_analysis
    from .outputs.folder import OutputFolder
    from .outputs.report import write_report

    with OutputFolder(out_dir, overwrite=overwrite) as folder, recorded_warnings() as caught:
        spec = model if isinstance(model, ModelFile) else load_model(
            model, log=log, cache_dir=cache_dir, progress=_stage(progress, "FE disk"))
        result = run(spec, log=log, progress=progress)
        start = time.perf_counter()
        pending = None
        if plots:  # rendered by worker processes while this one writes the data files
            from .plot import BackgroundFigures

            pending = BackgroundFigures(result, folder.path)
        document = write_analysis(folder.path, result, command=command)
        if result.response is not None:
            from .outputs.response_file import write_response

            write_response(folder.path, result)
        mode_files = []
        if spec.mode_shapes is not None:
            from .outputs.vtk import write_mode_shapes

            mode_files = write_mode_shapes(folder.path, result,
                                           progress=_stage(progress, "mode shapes"))
        figures = [] if pending is None else pending.wait(_stage(progress, "figures"))
        if log is not None and time.perf_counter() - start > 1.0:
            log(f"  files and figures: {time.perf_counter() - start:.1f} s")
        tick = _counted(_stage(progress, "report"), 1)
        write_report(folder.path / "report.html", result, document, figures=figures,
                     mode_shape_files=mode_files, warnings=caught)
        tick()
        folder.commit()
    return result

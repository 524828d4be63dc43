"""bladeshaft: coupled dynamics of a flexible bladed disk on a flexible shaft.

The physics core reads like the problem::

    from bladeshaft import BladedDisk, Shaft, Rotor, campbell, load_disk_npz

    disk = load_disk_npz("disk.npz")                  # hub-fixed ND = 1 mode pairs
    rotor = Rotor(disk, Shaft.cantilever(ei_n_m2=5.6e6, length_m=0.889))
    sweep = campbell(rotor, speeds_rad_s=range(0, 601, 10))
    sweep.frequency_hz, sweep.whirl, sweep.growth_rate_1_s   # (speeds, modes)

A whole rotor is ``Rotor(shaft=BeamShaft(...), bearings=[Bearing(...)], disks=[
MountedDisk(station, disk), RigidDisk(...)])`` with the shaft types of
:mod:`bladeshaft.shaft` (``BeamShaft``, ``Bearing``, ``RigidDisk``, ``MatrixShaft``,
``RayleighDamping``, ``RotorRayleighDamping``, ``load_shaft_npz``, all exported here
too; a ROSS rotor file is read by ``bladeshaft.io.read_ross``). The main job of the
command line is ``analyze(model_file, out_dir)``.

Layers, each importing only those below it (SI units throughout):

- core: ``symmetry`` (rotations, sector shift, pair rotation, aliasing), ``integrals``
  (a disk's rotating-frame integrals), ``disk`` (the bladed disk's modal model), ``shaft``
  (beam elements, bearings, rigid disks, shafts as matrices), ``model`` (shaft support,
  rotor), ``assembly`` (M, C, K and their speed polynomials), ``solve`` (complex modes,
  whirl, stability), ``sweep`` (Campbell and stiffness sweeps, tracking, critical speed
  map), ``resonance`` (engine-order crossings, critical speeds, interference margins),
  ``shapes`` (shaft-line shapes), ``character`` (what a mode is: its energy split
  between shaft and disk pairs, a label such as "disk 2 FW"), ``response`` (forced
  response: unbalance, shaft-borne loads, FRFs, blade amplitudes, the crossing table),
  ``coupled`` (several coaxial spools at their own speeds joined by intershaft bearings:
  their matrices), ``units`` (rpm, the whirl rule, the name and unit of every output
  quantity),
  ``labelled`` (result objects as xarray Datasets and pandas tables);
- disk front ends: ``truss`` (lumped trusses), ``fe`` (the built-in FE bladed disk);
- application: ``inputs`` (files read into domain objects: model file, disk.npz, ANSYS
  .rst, generated FE disks), ``outputs`` (results written: results.json, labelled data as
  xarray / netCDF / CSV, ParaView mode shapes, the HTML report, the output folder),
  ``analysis`` (the main job's steps), ``study`` (parameter studies on Dask), ``styles``
  (how curves are told apart), ``plot`` (every figure), ``cli`` (command line, progress
  bars). ``io`` keeps the names of the former single module.
"""

from typing import TYPE_CHECKING

from ._version import __version__ as __version__

# The public names are imported when first used (PEP 562): ``import bladeshaft.cli`` (the
# command line's entry point) then loads only click before ``main`` runs, so a Ctrl-C while
# numpy and scipy load reaches ``main``'s handler instead of printing a traceback.
_PUBLIC = {
    "analyze": "analysis",
    "Matrices": "assembly", "assemble": "assembly",
    "BladeshaftError": "errors", "BladeshaftWarning": "errors", "ModelError": "errors",
    "SolverError": "errors",
    "load_disk_npz": "inputs", "load_model": "inputs", "save_disk_npz": "inputs",
    "HUB_DOFS": "model", "BladedDisk": "model", "MountedDisk": "model", "Rotor": "model",
    "Shaft": "model",
    "CriticalSpeed": "resonance", "CriticalSpeeds": "resonance", "Resonance": "resonance",
    "critical_speeds": "resonance", "resonances": "resonance",
    "Excitation": "response", "ForcedResponse": "response", "HarmonicLoad": "response",
    "Unbalance": "response", "crossing_peaks": "response", "forced_response": "response",
    "frequency_response": "response", "harmonic_response": "response",
    "unbalance_response": "response",
    "TorsionalAxialLoad": "response", "torsional_axial_response": "response",  # issue 18
    "BeamShaft": "shaft", "Bearing": "shaft", "MatrixShaft": "shaft",
    "RayleighDamping": "shaft", "RigidDisk": "shaft", "RotorRayleighDamping": "shaft",
    "load_shaft_npz": "shaft",
    "ModalSolution": "solve", "natural_modes": "solve",
    # several spools (issue 17)
    "CoupledRotor": "model.spools", "IntershaftBearing": "model.spools", "Spool": "model.spools",
    "spool_critical_speeds": "resonance", "spool_resonances": "resonance",
    "spool_harmonic_response": "response.spools",
    "spool_unbalance_response": "response.spools",
    "CriticalSpeedMap": "sweep", "Sweep": "sweep", "campbell": "sweep",
    "critical_speed_map": "sweep", "stiffness_sweep": "sweep",
    # axial and torsional motion, ND = 0 (issue 18)
    "TorsionalCoupling": "shaft", "ZeroNodalDiameterModes": "disk_nd0",
    "assemble_torsional_axial": "torsional_axial",
    "torsional_axial_campbell": "torsional_axial",
    "torsional_axial_resonances": "torsional_axial",
}

if TYPE_CHECKING:  # the same names, for type checkers and editors
    from .analysis import analyze
    from .assembly import Matrices, assemble
    from .disk_nd0 import ZeroNodalDiameterModes  # axial and torsional motion (issue 18)
    from .errors import BladeshaftError, BladeshaftWarning, ModelError, SolverError
    from .inputs import load_disk_npz, load_model, save_disk_npz
    from .model import HUB_DOFS, BladedDisk, MountedDisk, Rotor, Shaft

    # several spools (issue 17)
    from .model.spools import CoupledRotor, IntershaftBearing, Spool
    from .resonance import (
        CriticalSpeed,
        CriticalSpeeds,
        Resonance,
        critical_speeds,
        resonances,
        spool_critical_speeds,
        spool_resonances,
    )
    from .response import (
        Excitation,
        ForcedResponse,
        HarmonicLoad,
        TorsionalAxialLoad,  # axial/torsional forced response (issue 18)
        Unbalance,
        crossing_peaks,
        forced_response,
        frequency_response,
        harmonic_response,
        torsional_axial_response,
        unbalance_response,
    )
    from .response.spools import spool_harmonic_response, spool_unbalance_response
    from .shaft import (
        BeamShaft,
        Bearing,
        MatrixShaft,
        RayleighDamping,
        RigidDisk,
        RotorRayleighDamping,
        TorsionalCoupling,
        load_shaft_npz,
    )
    from .solve import ModalSolution, natural_modes
    from .sweep import CriticalSpeedMap, Sweep, campbell, critical_speed_map, stiffness_sweep
    from .torsional_axial import (
        assemble_torsional_axial,
        torsional_axial_campbell,
        torsional_axial_resonances,
    )


__all__ = [
    "HUB_DOFS",
    "BeamShaft",
    "Bearing",
    "BladedDisk",
    "BladeshaftError",
    "BladeshaftWarning",
    "CriticalSpeed",
    "CriticalSpeedMap",
    "CriticalSpeeds",
    "Excitation",
    "ForcedResponse",
    "HarmonicLoad",
    "Matrices",
    "MatrixShaft",
    "ModalSolution",
    "ModelError",
    "MountedDisk",
    "RayleighDamping",
    "Resonance",
    "RigidDisk",
    "Rotor",
    "RotorRayleighDamping",
    "Shaft",
    "SolverError",
    "Sweep",
    "Unbalance",
    "analyze",
    "assemble",
    "campbell",
    "critical_speed_map",
    "critical_speeds",
    "crossing_peaks",
    "forced_response",
    "frequency_response",
    "harmonic_response",
    "load_disk_npz",
    "load_model",
    "load_shaft_npz",
    "natural_modes",
    "resonances",
    "save_disk_npz",
    "stiffness_sweep",
    "unbalance_response",
    "TorsionalAxialLoad",  # axial/torsional forced response (issue 18)
    "torsional_axial_response",
    # several spools (issue 17)
    "CoupledRotor",
    "IntershaftBearing",
    "Spool",
    "spool_critical_speeds",
    "spool_resonances",
    "spool_harmonic_response",
    "spool_unbalance_response",
    # axial and torsional motion, ND = 0 (issue 18)
    "TorsionalCoupling",
    "ZeroNodalDiameterModes",
    "assemble_torsional_axial",
    "torsional_axial_campbell",
    "torsional_axial_resonances",
]


def __getattr__(name: str):
    """A public name (imported from its module on first use) or a submodule."""
    import importlib

    if name in _PUBLIC:
        value = getattr(importlib.import_module(f".{_PUBLIC[name]}", __name__), name)
        globals()[name] = value
        return value
    try:
        return importlib.import_module(f".{name}", __name__)
    except ModuleNotFoundError as error:
        if error.name != f"{__name__}.{name}":
            raise
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None


def __dir__() -> list[str]:
    return sorted({*globals(), *__all__})

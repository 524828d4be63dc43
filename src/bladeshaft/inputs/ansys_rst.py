"""ANSYS MAPDL cyclic-symmetry modal results (``.rst``) as a bladeshaft disk model.

A cyclic modal run (``CYCLIC``, ``ANTYPE,MODAL``) stores one sector: its mesh, and for
every harmonic index k the sector part of each mode. For 0 < k < N/2 every frequency is
written twice, as two result sets with harmonic index +k and -k whose sector fields
``a``, ``b`` are the real and imaginary parts of one complex sector mode ``c = a + i b``.
This module reads such a file through ``ansys-mapdl-reader`` (the optional ``ansys``
extra, imported only when a file is read) and turns its harmonic-index-1 modes into the
``disk.npz`` schema (:mod:`bladeshaft.inputs.disk_npz`):

1. the cyclic coordinate system of the file (``csCord`` of the result header) gives the
   cyclic axis; the disk frame is that system: ``+z`` along the cyclic axis, ``z``
   measured from the hub attachment point (option ``axial_origin_m``);
2. the sector's low/high edge nodes are found geometrically (a node whose rotation by
   ``+2 pi / N`` about the cyclic axis lands on another node of the sector);
3. the phase ``w`` of each pair across the sector, ``c_high = R(2 pi / N) c_low w``, is
   fitted on those edges (it is ``exp(+i 2 pi / N)`` or its conjugate) and checked;
4. sector ``j`` of the full annulus carries ``R(j beta) Re(c w^j)`` (cos member) and
   ``R(j beta) Im(c w^j)`` (sin member), ``beta = 2 pi / N``: the expansion is done here,
   in the cyclic frame of the file (the reader's own full-rotor expansion assumes the
   global Z axis). Points shared by adjacent sectors are merged, and the mismatch of the
   two sectors' values there is reported (``continuity_residual``);
5. the consistent scalar mass of the full annulus is built from the file's elements and
   densities with scikit-fem (:mod:`bladeshaft.fe.solid_mass`), and MAPDL's mass
   normalization is checked against it: each expanded member, scaled by
   ``1 / sqrt(N / 2)`` as MAPDL's expansion scales it, has ``phi^T M phi = 1``;
6. the hub (the clamped interface of the modal run) is a named node component, or the
   nodes at rest in every kept mode; the modes must vanish there.

With ``nd0=True`` (``[analysis] motion`` not lateral) the harmonic-index-0 result sets are
read too, every one of them: single real sector modes ``a`` that satisfy ``a_high =
R(2 pi / N) a_low``; sector ``j`` carries ``R(j beta) a``, scaled ``1 / sqrt(N)`` as
MAPDL's expansion scales harmonic index 0, checked against the same consistent mass and
to vanish on the hub found from the harmonic-index-1 modes. They become the ``nd0_*``
arrays of the schema (:func:`bladeshaft.inputs.disk_npz.nd0_from_arrays`). The file is a
modal run at rest: it holds no prestress, so the ND = 0 set carries no geometric
stiffness (no centrifugal stiffening of the ND = 0 modes; spin softening, Coriolis and
the hub coupling stay), as the ND = 1 pairs of such a file carry none.

Import options (:class:`RstImportOptions`; the ``[disk.import]`` table of a model file)
--------------------------------------------------------------------------------------
n_modes : int or None, default None
    Keep the first ``n_modes`` harmonic-index-1 pairs (ascending frequency); ``None``
    keeps every pair in the file.
hub_component : str or None, default None
    Name of the node component that is the clamped hub interface (case-insensitive, as
    MAPDL stores component names in upper case). ``None`` detects the hub: the nodes at
    rest (``hub_tolerance``) in both members of every kept pair.
hub_tolerance : float, default 1e-9
    A node is at rest when its displacement is at most this fraction of the largest
    displacement of the mode. MAPDL writes exact zeros at constrained DOFs.
axial_origin_m : float or None, default None
    Axial position along the cyclic axis (cyclic-system ``z`` of the file, in metres)
    taken as the hub attachment point ``z = 0`` of the disk frame. ``None``: the mean
    axial position of the hub nodes.
cyclic_axis : (3,) floats or None, default None
    Override of the cyclic axis direction in global coordinates, for a file whose
    cyclic coordinate system cannot be read (or to choose the other sense). Its sense is
    the disk frame's ``+z``: the shaft axis and the spin direction. The disk frame's
    ``x`` points from the axis to the sector's centroid. ``None``: the file's cyclic
    coordinate system (its local ``x``, ``y``, ``z``).
cyclic_axis_origin_m : (3,) floats, default (0, 0, 0)
    A point of the overriding axis, global coordinates in metres (only with
    ``cyclic_axis``).
units : str or None, default None
    Unit system of the file: one of :data:`UNIT_SYSTEMS` (MAPDL ``/UNITS`` labels).
    ``None`` takes it from the file; a file saying "User Defined" is read as SI.
mass_normalization_tolerance : float, default 1e-3
    Largest accepted ``|phi^T M phi - 1|`` (and ``|phic^T M phis|``) of the expanded
    pairs against the mass built here; past it a :class:`BladeshaftWarning` says so (a
    lumped-mass run, ``LUMPM,ON``, a wrong density, or modes not mass-normalized).
lumping : {"hrz", "row_sum"}, default "hrz"
    How the point masses ``mass`` (P,) of the schema are lumped from the consistent
    mass. Row sums of the 20-node serendipity brick are negative at its corners
    (-1/8 of the element mass each on a cube), which the schema refuses, hence the
    Hinton-Rock-Zienkiewicz diagonal scaling by default. Every inertia sum uses the
    consistent matrix anyway; the lumped masses serve the strip method only.
cyclic_tolerance : float, default 1e-6
    Relative tolerance of the geometric edge matching (times the sector's largest
    radius) and of the pair phase fit on the edges.

Every bad input -- missing file, not an .rst, not a cyclic modal result, no harmonic
index 1, a hub that moves, an invalid option -- raises a one-line
:class:`bladeshaft.errors.ModelError` naming it.
"""

from __future__ import annotations

import dataclasses
import warnings
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree
from threadpoolctl import threadpool_limits

from .._validate import as_array, as_choice, as_float, as_int
from ..disk import BladedDisk
from ..disk_nd0 import ZeroNodalDiameterModes
from ..errors import BladeshaftWarning, ModelError
from ..fe.solid_mass import scalar_mass
from ..symmetry import rotation_z
from .disk_npz import disk_from_arrays, nd0_from_arrays

__all__ = [
    "ELEMENT_FAMILIES",
    "UNIT_SYSTEMS",
    "CyclicSectorResult",
    "RstImport",
    "RstImportOptions",
    "disk_from_sector",
    "import_rst",
    "load_disk_rst",
    "load_disk_rst_nd0",
    "read_cyclic_rst",
    "rst_disk_arrays",
]

MAPDL_READER_MIN_VERSION = "0.56.0"
MAPDL_READER_VERSIONS = ">=0.56,<0.57"
"""The ansys-mapdl-reader versions this importer is verified with (the ``ansys`` extra's
pin): it reads two private attributes of the reader, for which the reader has no public
accessor (:func:`reader_header`)."""

UNIT_SYSTEMS = {
    # label: (metres per length unit, kilograms per mass unit); time is seconds in all
    "SI": (1.0, 1.0),
    "MKS": (1.0, 1.0),
    "CGS": (1e-2, 1e-3),
    "MPA": (1e-3, 1e3),          # mm, tonne
    "UMKS": (1e-6, 1.0),         # micrometre, kg
    "BFT": (0.3048, 14.5939029372),        # ft, slug
    "BIN": (0.0254, 175.126835246),        # in, lbf s^2 / in
}
"""Unit systems of MAPDL's ``/UNITS`` (label -> metres and kilograms per unit)."""

_READER_UNITS = {  # ansys-mapdl-reader's header strings -> /UNITS labels
    "User Defined": "SI", "SI": "SI", "CSG": "CGS", "CGS": "CGS", "MKS": "MKS",
    "MPA": "MPA", "uMKS": "UMKS", "U.S. Customary units (feet)": "BFT",
    "U.S. Customary units (inches)": "BIN",
}

ELEMENT_FAMILIES = {
    186: "brick20", 95: "brick20",   # 20-node bricks (and their degenerated forms)
    187: "tet10", 92: "tet10",       # 10-node tetrahedra
    185: "brick8", 45: "brick8",     # 8-node bricks
}
"""MAPDL element type number -> solid family of :mod:`bladeshaft.fe.solid_mass`."""

_MASSLESS_TYPES = frozenset({
    # contact, target and surface-effect elements: no structural mass
    152, 153, 154, 169, 170, 171, 172, 173, 174, 175, 176, 177, 178,
})


# -- options -------------------------------------------------------------------------------
def _vector(value, name: str) -> tuple[float, float, float]:
    return tuple(float(v) for v in as_array(value, name=name, shape=(3,)))


def _fraction(value, name: str) -> float:
    """A number strictly between 0 and 1."""
    out = as_float(value, name=name, positive=True)
    if out >= 1.0:
        raise ModelError(f"{name} must be a number in (0, 1); got {value!r}")
    return out


@dataclass(frozen=True)
class RstImportOptions:
    """Options of the .rst import, validated once (see the module docstring)."""

    n_modes: int | None = None
    hub_component: str | None = None
    hub_tolerance: float = 1e-9
    axial_origin_m: float | None = None
    cyclic_axis: tuple[float, float, float] | None = None
    cyclic_axis_origin_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    units: str | None = None
    mass_normalization_tolerance: float = 1e-3
    lumping: str = "hrz"
    cyclic_tolerance: float = 1e-6

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        if self.n_modes is not None:
            set_(self, "n_modes", as_int(self.n_modes, name="disk.import.n_modes", minimum=1))
        if self.hub_component is not None and (
            not isinstance(self.hub_component, str) or not self.hub_component.strip()
        ):
            raise ModelError("disk.import.hub_component must be a node component name; "
                             f"got {self.hub_component!r}")
        set_(self, "hub_tolerance", _fraction(self.hub_tolerance, "disk.import.hub_tolerance"))
        if self.axial_origin_m is not None:
            set_(self, "axial_origin_m",
                 as_float(self.axial_origin_m, name="disk.import.axial_origin_m [m]"))
        if self.cyclic_axis is not None:
            axis = _vector(self.cyclic_axis, "disk.import.cyclic_axis")
            if np.linalg.norm(axis) == 0.0:
                raise ModelError("disk.import.cyclic_axis must be a nonzero direction")
            set_(self, "cyclic_axis", axis)
        set_(self, "cyclic_axis_origin_m",
             _vector(self.cyclic_axis_origin_m, "disk.import.cyclic_axis_origin_m [m]"))
        if self.cyclic_axis is None and any(self.cyclic_axis_origin_m):
            # the origin belongs to the axis given here; the file's own axis has its origin
            raise ModelError("disk.import.cyclic_axis_origin_m applies only with "
                             "disk.import.cyclic_axis (the file's cyclic coordinate system "
                             "has its own origin); give both, or neither")
        if self.units is not None:
            if not isinstance(self.units, str):
                raise ModelError(f"disk.import.units must be one of {sorted(UNIT_SYSTEMS)}; "
                                 f"got {self.units!r}")
            set_(self, "units", as_choice(self.units.upper(), name="disk.import.units",
                                          choices=sorted(UNIT_SYSTEMS)))
        set_(self, "mass_normalization_tolerance",
             _fraction(self.mass_normalization_tolerance,
                       "disk.import.mass_normalization_tolerance"))
        set_(self, "lumping", as_choice(self.lumping, name="disk.import.lumping",
                                        choices=("hrz", "row_sum")))
        set_(self, "cyclic_tolerance",
             _fraction(self.cyclic_tolerance, "disk.import.cyclic_tolerance"))

    @classmethod
    def from_mapping(cls, options: dict) -> RstImportOptions:
        """From keyword options (a ``[disk.import]`` table); unknown keys are errors."""
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(options) - known)
        if unknown:
            raise ModelError(f"unknown disk.import option(s) {unknown}; allowed: "
                             f"{sorted(known)}")
        return cls(**options)


# -- the file's sector, as read ----------------------------------------------------------
@dataclass(frozen=True, eq=False)
class CyclicSectorResult:
    """The harmonic-index-1 content of a cyclic modal .rst, in the file's own units.

    Attributes
    ----------
    source : str
        The file (named in every message).
    n_sectors : int
        Number N of sectors of the full annulus.
    node_numbers : (n,) int
        MAPDL node numbers of the sector nodes kept (those of the massive elements).
    nodes : (n, 3) float
        Their positions, global Cartesian, file length unit.
    elements : dict
        Solid family -> ``(slots (E, k) node indexes, density (E,) file units)``.
    frequency_hz : (S,) float
        Frequency of every result set of the file.
    harmonic_index : (S,) int
        Signed harmonic index of every result set.
    sets : (K,) int
        The result sets (0-based) with harmonic index +-1, in file order.
    displacement : (K, n, 3) float
        Their sector displacements, global Cartesian components.
    components : dict
        Node component name (upper case) -> node indexes (into ``nodes``).
    cyclic_csys : (3, 3) float or None
        Rows: the cyclic coordinate system's x, y, z axes in global components
        (``z`` the cyclic axis); ``None`` if the file's system could not be read.
    cyclic_origin : (3,) float
        Its origin, global, file length unit.
    units : str
        Unit system label (:data:`UNIT_SYSTEMS`) the file states.
    spin_rad_s : float
        Largest rotational velocity of the modal run over the kept sets (0 at rest).
    nd0_sets : (K0,) int or None
        The result sets (0-based) of harmonic index 0, in file order (read with
        ``nd0=True`` only; ``None`` otherwise).
    nd0_displacement : (K0, n, 3) float or None
        Their sector displacements, global Cartesian components.
    """

    source: str
    n_sectors: int
    node_numbers: np.ndarray
    nodes: np.ndarray
    elements: dict
    frequency_hz: np.ndarray
    harmonic_index: np.ndarray
    sets: np.ndarray
    displacement: np.ndarray
    components: dict
    cyclic_csys: np.ndarray | None
    cyclic_origin: np.ndarray
    units: str
    spin_rad_s: float = 0.0
    nd0_sets: np.ndarray | None = None
    nd0_displacement: np.ndarray | None = None


def _import_reader(path: Path):
    try:
        import ansys.mapdl.reader as reader
    except ImportError as exc:
        raise ModelError(
            f"{path}: reading ANSYS .rst files needs the optional package "
            f"ansys-mapdl-reader{MAPDL_READER_VERSIONS}: pip install "
            f"'bladeshaft[ansys]' ({exc})"
        ) from None
    return reader


_HEADER_KEYS = ("kan", "csCord", "units")


def reader_header(result, source: str) -> dict:
    """What the importer needs of the reader's private state, or a ModelError saying so.

    ansys-mapdl-reader (0.56) parses the file's result header, the analysis type ``kan``,
    the cyclic coordinate system ``csCord`` and the unit system ``units``, into the private
    ``_resultheader`` and tells a file with a duplicate sector by the private
    ``_has_duplicate_sector``; it offers no public accessor for either. A reader that no
    longer has them is named here, never read with a silent default (a missing ``csCord``
    would put the cyclic axis on global Z). The ``ansys`` extra pins the versions verified
    (:data:`MAPDL_READER_VERSIONS`).

    Returns
    -------
    dict
        ``kan``, ``csCord``, ``units`` and ``duplicate_sector`` (bool).
    """
    try:
        header = result._resultheader
        out = {key: header[key] for key in _HEADER_KEYS}
        out["duplicate_sector"] = bool(result._has_duplicate_sector)
    except (AttributeError, KeyError, TypeError) as exc:
        from ansys.mapdl.reader import __version__

        raise ModelError(
            f"{source}: ansys-mapdl-reader {__version__} does not hold the result header "
            f"as the versions bladeshaft was verified with ({MAPDL_READER_VERSIONS}) do "
            f"({type(exc).__name__}: {exc}); pip install 'ansys-mapdl-reader"
            f"{MAPDL_READER_VERSIONS}'") from None
    return out


def _open_cyclic_modal(path: Path):
    """The reader's result object, or a ModelError saying why the file is not one."""
    if not path.is_file():
        raise ModelError(f"ANSYS result file not found: {path}")
    reader = _import_reader(path)
    try:
        result = reader.read_binary(str(path))
    except Exception as exc:  # the reader raises RuntimeError, OSError, ValueError...
        first = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ModelError(f"{path}: not a readable ANSYS result (.rst) file ({first})") \
            from None
    from ansys.mapdl.reader.cyclic_reader import CyclicResult
    from ansys.mapdl.reader.rst import Result

    if not isinstance(result, Result):
        raise ModelError(f"{path}: an ANSYS binary file but not a result (.rst) file "
                         f"({type(result).__name__})")
    if not isinstance(result, CyclicResult):
        raise ModelError(f"{path}: not a cyclic-symmetry result (no CYCLIC sectors in "
                         "the file); give the result of a cyclic modal analysis")
    header = reader_header(result, str(path))
    if header["kan"] != 2:
        raise ModelError(f"{path}: a cyclic result, but not of a modal analysis "
                         f"(analysis type code {header['kan']}, modal is 2)")
    if header["duplicate_sector"]:
        raise ModelError(f"{path}: written with a duplicate sector (MAPDL before 18.2); "
                         "only files that store mode pairs as harmonic index +k / -k are "
                         "supported")
    return result


def _element_groups(result, source: str) -> dict:
    """Solid family -> (slots as MAPDL node numbers, density) of the massive elements."""
    mesh = result.mesh
    materials = result.materials
    groups: dict[str, tuple[list, list]] = {}
    for k, (etype, mat, record) in enumerate(zip(mesh.etype, mesh.material_type, mesh.elem,
                                                 strict=True)):
        etype = int(etype)
        if etype in _MASSLESS_TYPES:
            continue
        family = ELEMENT_FAMILIES.get(etype)
        elnum = int(mesh.enum[k])
        if family is None:
            raise ModelError(f"{source}: element {elnum} is of type {etype}, not a supported "
                             f"solid {sorted(ELEMENT_FAMILIES)} (nor a massless contact or "
                             "surface element)")
        n_nodes = {"brick20": 20, "tet10": 10, "brick8": 8}[family]
        nodes = np.asarray(record[10:10 + n_nodes], dtype=np.int64)
        if nodes.size != n_nodes or np.any(nodes <= 0):
            raise ModelError(f"{source}: element {elnum} (type {etype}) lists {nodes.size} "
                             f"nodes, expected {n_nodes}")
        density = materials.get(int(mat), {}).get("DENS")
        if density is None or not np.isfinite(density) or density <= 0:
            raise ModelError(f"{source}: material {int(mat)} of element {elnum} has no "
                             "positive density (DENS)")
        slots, dens = groups.setdefault(family, ([], []))
        slots.append(nodes)
        dens.append(float(density))
    if not groups:
        raise ModelError(f"{source}: no solid element with mass in the file")
    return {name: (np.array(s), np.array(d)) for name, (s, d) in groups.items()}


def _cyclic_csys(result, source: str) -> tuple[np.ndarray | None, np.ndarray]:
    """Rows = the cyclic system's axes in global components, and its origin."""
    number = int(reader_header(result, source)["csCord"] or 0)
    systems = result.parse_coordinate_system() or {}
    if number == 0:
        return np.eye(3), np.zeros(3)  # CYCLIC in the global Cartesian system: axis Z
    csys = systems.get(number)
    if csys is None or int(csys.get("type", 1)) != 1:
        return None, np.zeros(3)  # not found, or not cylindrical: needs the override
    # the record's matrix maps global to local components: its rows are the local axes
    return np.array(csys["transformation matrix"], dtype=float), np.array(
        csys["origin"], dtype=float)


def _no_harmonic_one(source: str, harmonic) -> ModelError:
    present = sorted({int(abs(h)) for h in harmonic})
    return ModelError(f"{source}: no mode of harmonic index 1 in the file (harmonic indices "
                      f"present: {present}); only ND = 1 modes couple with the shaft")


def _sector_displacements(result, sets, used, source: str):
    """The sector displacements of result sets ``sets`` at nodes ``used``.

    Returns ``(K, n, 3)`` global components and the largest rotational velocity of those
    sets [rad/s].
    """
    from ansys.mapdl.reader.rst import Result

    displacement = np.empty((sets.size, used.size, 3))
    spin = 0.0
    for k, rnum in enumerate(sets):
        # the base class reads the sector as stored, without the reader's own expansion
        numbers, values = Result.nodal_solution(result, int(rnum))
        numbers = np.asarray(numbers, dtype=np.int64)
        by_number = np.argsort(numbers)
        numbers, values = numbers[by_number], np.asarray(values)[by_number]
        pos = np.searchsorted(numbers, used)
        pos = np.clip(pos, 0, numbers.size - 1)
        if np.any(numbers[pos] != used):
            missing = used[numbers[pos] != used][0]
            raise ModelError(f"{source}: result set {int(rnum) + 1} has no displacement at "
                             f"node {int(missing)}")
        displacement[k] = values[pos, :3]
        info = result.solution_info(int(rnum))
        spin = max(spin, float(np.linalg.norm([info.get(f"omega_v_{c}", 0.0) or 0.0
                                               for c in "xyz"])))
    return displacement, spin


def read_cyclic_rst(path: str | Path, *, nd0: bool = False) -> CyclicSectorResult:
    """Read the harmonic-index-1 content of a cyclic modal MAPDL result.

    ``nd0``: also read every result set of harmonic index 0 (``nd0_sets``,
    ``nd0_displacement``); a file without one is then refused by name.

    Raises
    ------
    ModelError
        Missing file, not an .rst, not a cyclic modal result, unsupported elements,
        no density, or no result set of harmonic index 1 (with ``nd0``: 0).
    """
    path = Path(path)
    source = str(path)
    result = _open_cyclic_modal(path)
    header = reader_header(result, source)
    harmonic = np.asarray(result.harmonic_indices, dtype=np.int64)
    freq = np.asarray(result.time_values, dtype=float)
    sets = np.flatnonzero(np.abs(harmonic) == 1)
    if sets.size == 0:
        raise _no_harmonic_one(source, harmonic)
    dof_names = list(result.result_dof(int(sets[0])))
    if dof_names[:3] != ["UX", "UY", "UZ"]:
        raise ModelError(f"{source}: the nodal solution holds {dof_names}, not UX, UY, UZ")

    all_numbers = np.asarray(result.mesh.nnum, dtype=np.int64)
    order = np.argsort(all_numbers)

    def index_of(numbers):
        numbers = np.asarray(numbers, dtype=np.int64)
        pos = np.searchsorted(all_numbers, numbers, sorter=order)
        pos = np.clip(pos, 0, all_numbers.size - 1)
        idx = order[pos]
        if np.any(all_numbers[idx] != numbers):
            bad = numbers[all_numbers[idx] != numbers][0]
            raise ModelError(f"{source}: node {int(bad)} is not in the file's node table")
        return idx

    groups = _element_groups(result, source)
    used = np.unique(np.concatenate([s.ravel() for s, _ in groups.values()]))
    keep = index_of(used)                                  # mesh rows of the used nodes
    # ``used`` is sorted and holds every element node: searchsorted renumbers exactly
    elements = {name: (np.searchsorted(used, s), d) for name, (s, d) in groups.items()}
    nodes = np.asarray(result.mesh.nodes, dtype=float)[keep, :3]

    displacement, spin = _sector_displacements(result, sets, used, source)
    nd0_sets = nd0_displacement = None
    if nd0:
        nd0_sets = np.flatnonzero(harmonic == 0)
        if nd0_sets.size == 0:
            present = sorted({int(abs(h)) for h in harmonic})
            raise ModelError(f"{source}: no mode of harmonic index 0 in the file (harmonic "
                             f"indices present: {present}); the torsional/axial model "
                             "(analysis.motion not lateral) needs the disk's ND = 0 modes")
        nd0_displacement, spin0 = _sector_displacements(result, nd0_sets, used, source)
        spin = max(spin, spin0)

    components = {}
    for name, numbers in (result.node_components or {}).items():
        numbers = np.asarray(numbers, dtype=np.int64)
        inside = np.isin(numbers, used)
        components[str(name).upper()] = np.searchsorted(used, numbers[inside])

    csys, origin = _cyclic_csys(result, source)
    units = _READER_UNITS.get(str(header["units"]), "SI")
    return CyclicSectorResult(
        source=source, n_sectors=int(result.n_sector), node_numbers=used, nodes=nodes,
        elements=elements, frequency_hz=freq, harmonic_index=harmonic, sets=sets,
        displacement=displacement, components=components, cyclic_csys=csys,
        cyclic_origin=origin, units=units, spin_rad_s=spin, nd0_sets=nd0_sets,
        nd0_displacement=nd0_displacement,
    )


# -- from the sector to the full annulus ---------------------------------------------------
@dataclass(frozen=True, eq=False)
class RstImport:
    """The imported disk and what the import measured.

    Attributes
    ----------
    arrays : dict
        The disk in the ``disk.npz`` schema (SI, disk frame).
    source : str
    frequency_hz : (b,) float
        The kept harmonic-index-1 frequencies, as in the file.
    pair_sets : (b, 2) int
        The file's result sets (1-based, as MAPDL counts) of each pair's cos and sin member.
    hub_nodes : (h,) int
        MAPDL node numbers of the hub (sector 0).
    hub_source : str
        ``"component NAME"`` or ``"detected: nodes at rest in every kept mode"``.
    cyclic_axis : (3,) float
        Unit cyclic axis in global coordinates.
    cyclic_axis_source : str
        ``"file coordinate system N"`` or ``"option cyclic_axis"``.
    axial_origin_m : float
        Cyclic-system ``z`` [m] of the hub attachment point.
    edge_nodes : (e, 2) int
        MAPDL numbers of matched (low, high) sector-edge nodes.
    continuity_residual : float
        Largest mismatch, at points shared by adjacent sectors, of the displacement each
        sector gives, relative to the pair's largest displacement.
    phase_residual : float
        Largest relative misfit of the cyclic edge condition of the file's sector modes.
    mass_normalization_error : float
        Largest ``|phi^T M phi - 1|`` or ``|phic^T M phis|`` of the expanded members
        (scaled ``1 / sqrt(N / 2)``) against the mass built here.
    total_mass_kg : float
    nd0_sets : (b0,) int or None
        With the harmonic-index-0 sets read (``read_cyclic_rst(..., nd0=True)``): the
        file's result set (1-based) of each ND = 0 mode kept, ascending frequency.
    nd0_phase_residual, nd0_continuity_residual, nd0_mass_normalization_error : float or None
        As ``phase_residual``, ``continuity_residual`` and ``mass_normalization_error``,
        for the ND = 0 modes (the last: largest entry of ``Psi^T M Psi - I``, the modes
        scaled ``1 / sqrt(N)``).
    """

    arrays: dict
    source: str
    frequency_hz: np.ndarray
    pair_sets: np.ndarray
    hub_nodes: np.ndarray
    hub_source: str
    cyclic_axis: np.ndarray
    cyclic_axis_source: str
    axial_origin_m: float
    edge_nodes: np.ndarray
    continuity_residual: float
    phase_residual: float
    mass_normalization_error: float
    total_mass_kg: float
    nd0_sets: np.ndarray | None = None
    nd0_phase_residual: float | None = None
    nd0_continuity_residual: float | None = None
    nd0_mass_normalization_error: float | None = None


def _disk_frame(sector: CyclicSectorResult, options: RstImportOptions, length_m: float):
    """Rotation (rows = disk-frame axes in global), origin (file units), and its source."""
    if options.cyclic_axis is not None:
        z = np.array(options.cyclic_axis) / np.linalg.norm(options.cyclic_axis)
        origin = np.array(options.cyclic_axis_origin_m) / length_m
        # x towards the sector's centroid: deterministic, and the sector sits at theta ~ 0
        radial = sector.nodes.mean(axis=0) - origin
        radial -= z * (radial @ z)
        if np.linalg.norm(radial) < 1e-12 * max(np.abs(sector.nodes).max(), 1e-300):
            radial = np.eye(3)[int(np.argmin(np.abs(z)))]
            radial -= z * (radial @ z)
        x = radial / np.linalg.norm(radial)
        return np.array([x, np.cross(z, x), z]), origin, "option cyclic_axis"
    if sector.cyclic_csys is None:
        raise ModelError(f"{sector.source}: the cyclic coordinate system of the file could "
                         "not be read (or is not cylindrical); give disk.import.cyclic_axis")
    rot = np.array(sector.cyclic_csys, dtype=float)
    # orthonormalize the stored axes (written to ~1e-16) so that rotations stay exact
    u, _, vt = np.linalg.svd(rot)
    return u @ vt, np.array(sector.cyclic_origin, dtype=float), "file cyclic coordinate system"


def _edge_pairs(local: np.ndarray, n_sectors: int, tol: float, source: str):
    """Matched (low, high) node indexes: ``R(beta) x_low = x_high``, and axis nodes."""
    size = float(np.max(np.linalg.norm(local[:, :2], axis=1)))
    beta = 2.0 * np.pi / n_sectors
    dist, image = cKDTree(local).query(local @ rotation_z(beta).T)
    matched = dist <= tol * size
    on_axis = matched & (image == np.arange(local.shape[0]))
    low = np.flatnonzero(matched & ~on_axis)
    if low.size == 0:
        raise ModelError(f"{source}: no node of the sector has an image under a rotation by "
                         f"360/{n_sectors} deg about the cyclic axis: a wrong cyclic axis "
                         "(disk.import.cyclic_axis), or a sector with unmatched edges (not "
                         "supported)")
    return low, image[low], np.flatnonzero(on_axis)


def _harmonic_pairs(sector: CyclicSectorResult, n_modes: int | None) -> list[tuple[int, int]]:
    """Rows of ``sector.displacement`` forming each HI-1 pair, ascending frequency."""
    if sector.sets.size == 0:
        raise _no_harmonic_one(sector.source, sector.harmonic_index)
    freq = sector.frequency_hz[sector.sets]
    pairs, k = [], 0
    while k < sector.sets.size:
        if k + 1 < sector.sets.size and np.isclose(freq[k], freq[k + 1], rtol=1e-8, atol=0):
            pairs.append((k, k + 1))
            k += 2
        else:
            raise ModelError(f"{sector.source}: result set {int(sector.sets[k]) + 1} "
                             f"(harmonic index 1, {freq[k]:.6g} Hz) has no partner set of "
                             "the same frequency; cannot form the cos/sin pair")
    pairs.sort(key=lambda p: freq[p[0]])
    if n_modes is not None:
        if n_modes > len(pairs):
            raise ModelError(f"disk.import.n_modes = {n_modes}, but {sector.source} holds "
                             f"only {len(pairs)} harmonic-index-1 pair(s)")
        pairs = pairs[:n_modes]
    return pairs


def _sector_phase(c: np.ndarray, low, high, n_sectors: int, tol: float, label: str,
                  harmonic_sign: int):
    """Fit ``c_high = R(beta) c_low w``; return ``c`` oriented so that ``w = e^{+i beta}``.

    With edges at rest nothing can be fitted; MAPDL's sign convention decides then: the
    set of harmonic index +1 taken as ``a`` gives ``w = e^{+i beta}`` (so on the test
    file, where the fit and the convention agree for every pair).
    """
    beta = 2.0 * np.pi / n_sectors
    rhs = (c[low] @ rotation_z(beta).T).ravel()
    lhs = c[high].ravel()
    scale = np.linalg.norm(lhs)
    if scale == 0.0:
        return (c if harmonic_sign > 0 else np.conj(c)), 0.0
    w = np.vdot(rhs, lhs) / np.vdot(rhs, rhs)
    residual = float(np.linalg.norm(lhs - w * rhs) / scale)
    target = np.exp(1j * beta)
    if abs(w - np.conj(target)) < abs(w - target):
        c, w = np.conj(c), np.conj(w)  # the pair's other sense: b -> -b
    if residual > tol or abs(w - target) > tol:
        raise ModelError(f"{label} does not satisfy the harmonic-index-1 edge condition of a "
                         f"{n_sectors}-sector model: fitted phase {np.degrees(np.angle(w)):.6g}"
                         f" deg (expected +-{360.0 / n_sectors:g}), relative residual "
                         f"{residual:.2e}")
    return c, residual


def _full_annulus_index(n: int, n_sectors: int, low, high, on_axis):
    """Point index of (sector j, node p) in the merged annulus, and the point count.

    Sector ``j + 1``'s low-edge node ``p`` sits on sector ``j``'s high-edge node
    ``high(p)``; nodes on the axis are shared by every sector. Owners come first.
    """
    shared = np.zeros(n, dtype=bool)
    shared[low] = True
    shared[on_axis] = True
    owned = np.flatnonzero(~shared)
    index = np.full((n_sectors, n), -1, dtype=np.int64)
    index[:, owned] = np.arange(n_sectors * owned.size).reshape(n_sectors, owned.size)
    count = n_sectors * owned.size
    index[:, on_axis] = count + np.arange(on_axis.size)[None, :]
    count += on_axis.size
    partner = dict(zip(low.tolist(), high.tolist(), strict=True))
    for p in low:
        q = partner[int(p)]
        hops = 1
        while q in partner:  # a high node that is also a low node (not on the axis)
            q, hops = partner[q], hops + 1
            if hops > n_sectors:
                raise ModelError("the sector's edge nodes form a cycle; cannot merge them")
        index[:, p] = np.roll(index[:, q], hops)
    return index, count


def _expand(c: np.ndarray, n_sectors: int) -> np.ndarray:
    """(N, n, 3, 2): sector j's cos and sin member ``R(j beta) [Re, Im](c e^{i j beta})``."""
    beta = 2.0 * np.pi / n_sectors
    out = np.empty((n_sectors, c.shape[0], 3, 2))
    for j in range(n_sectors):
        field = (c * np.exp(1j * j * beta)) @ rotation_z(j * beta).T
        out[j, :, :, 0] = field.real
        out[j, :, :, 1] = field.imag
    return out


def _hub_nodes(sector: CyclicSectorResult, modes, options: RstImportOptions):
    """Sector-node indexes of the hub, and how they were found (ModelError if it moves)."""
    amplitude = np.linalg.norm(modes, axis=-1)           # (m, n)
    peak = amplitude.max(axis=1, keepdims=True)
    at_rest = np.all(amplitude <= options.hub_tolerance * peak, axis=0)
    if options.hub_component is not None:
        name = options.hub_component.strip().upper()
        if name not in sector.components:
            raise ModelError(f"disk.import.hub_component {options.hub_component!r} is not a "
                             f"node component of {sector.source} (it has "
                             f"{sorted(sector.components) or 'none'})")
        hub = np.asarray(sector.components[name], dtype=np.int64)
        if hub.size == 0:
            raise ModelError(f"disk.import.hub_component {name!r} holds no node of the "
                             "sector's elements")
        moving = hub[~at_rest[hub]]
        if moving.size:
            p = int(moving[0])
            worst = float(np.max(amplitude[:, p] / peak[:, 0]))
            raise ModelError(f"{sector.source}: the modes are not hub-fixed: node "
                             f"{int(sector.node_numbers[p])} of hub component {name} moves by "
                             f"{worst:.2e} of the mode's peak ({moving.size} such nodes)")
        return hub, f"component {name}"
    hub = np.flatnonzero(at_rest)
    if hub.size == 0:
        raise ModelError(f"{sector.source}: the modes are not hub-fixed: no node is at rest "
                         "in every harmonic-index-1 mode (a free or elastically supported "
                         "modal run?); clamp the hub, or name it with "
                         "disk.import.hub_component")
    return hub, "detected: nodes at rest in every kept mode"


def _annulus_modes(sector_fields, index: np.ndarray, n_points: int):
    """(b, 2, P, 3) expanded members on the merged points, and the continuity residual.

    The residual compares every sector's copy of a shared point with the value kept
    (the last written), relative to the pair's largest displacement.
    """
    n_sectors = index.shape[0]
    modes = np.zeros((len(sector_fields), 2, n_points, 3))
    continuity = 0.0
    for n, c in enumerate(sector_fields):
        expanded = _expand(c, n_sectors)                      # (N, n, 3, 2)
        full = np.zeros((n_points, 3, 2))
        for j in range(n_sectors):
            full[index[j]] = expanded[j]
        mismatch = max(float(np.abs(full[index[j]] - expanded[j]).max())
                       for j in range(n_sectors))
        continuity = max(continuity, mismatch / float(np.abs(expanded).max()))
        modes[n] = full.transpose(2, 0, 1)
    return modes, continuity


def _annulus_mass(sector: CyclicSectorResult, index: np.ndarray, n_points: int):
    """Consistent scalar mass of the full annulus (file units): the sector's, N times.

    The scalar mass does not change under the sector rotation, so one sector matrix,
    scattered through each sector's point index, is the whole annulus.
    """
    with threadpool_limits(limits=1, user_api="blas"):
        sector_mass = scalar_mass(sector.nodes, sector.elements).tocoo()
    n_sectors = index.shape[0]
    rows = np.concatenate([index[j][sector_mass.row] for j in range(n_sectors)])
    cols = np.concatenate([index[j][sector_mass.col] for j in range(n_sectors)])
    vals = np.tile(sector_mass.data, n_sectors)
    mass = sp.csr_array(sp.coo_array((vals, (rows, cols)), shape=(n_points, n_points)))
    mass.sum_duplicates()
    return mass


def disk_from_sector(sector: CyclicSectorResult,
                     options: RstImportOptions | None = None) -> RstImport:
    """Expand the sector's harmonic-index-1 pairs to the full annulus (disk.npz schema).

    Pure numpy / scikit-fem: no file access, so it runs on a sector built in memory
    (the tests rotate the file's sector to put its cyclic axis elsewhere).
    """
    options = options or RstImportOptions()
    source = sector.source
    n_sectors = int(sector.n_sectors)
    if n_sectors < 3:
        raise ModelError(f"{source}: {n_sectors} sectors; a bladed disk needs >= 3")
    units = options.units or sector.units
    length_m, mass_kg = UNIT_SYSTEMS[units]
    if sector.spin_rad_s > 0.0:
        warnings.warn(f"{source}: the modal run spins at {sector.spin_rad_s:.6g} rad/s; "
                      "bladeshaft expects nonrotating hub-fixed modes (its frequencies then "
                      "include the run's stress stiffening and spin softening)",
                      BladeshaftWarning, stacklevel=2)

    rot, origin, axis_source = _disk_frame(sector, options, length_m)
    local = (sector.nodes - origin) @ rot.T               # cyclic frame, file units
    low, high, on_axis = _edge_pairs(local, n_sectors, options.cyclic_tolerance, source)
    pairs = _harmonic_pairs(sector, options.n_modes)

    # the hub first: a mode that is not hub-fixed is refused as such, whatever else is off
    kept = [k for pair in pairs for k in pair]
    hub, hub_source = _hub_nodes(sector, sector.displacement[kept], options)
    sector_fields, phase_residual = [], 0.0
    for a, b in pairs:
        label = (f"{source}: result sets {int(sector.sets[a]) + 1}/{int(sector.sets[b]) + 1} "
                 f"({sector.frequency_hz[sector.sets[a]]:.6g} Hz)")
        c = (sector.displacement[a] + 1j * sector.displacement[b]) @ rot.T
        c, res = _sector_phase(c, low, high, n_sectors, options.cyclic_tolerance, label,
                               int(sector.harmonic_index[sector.sets[a]]))
        sector_fields.append(c)
        phase_residual = max(phase_residual, res)
    z0_file = (float(np.mean(local[hub, 2])) if options.axial_origin_m is None
               else options.axial_origin_m / length_m)

    index, n_points = _full_annulus_index(local.shape[0], n_sectors, low, high, on_axis)
    beta = 2.0 * np.pi / n_sectors
    points = np.empty((n_points, 3))
    for j in range(n_sectors):
        points[index[j]] = local @ rotation_z(j * beta).T
    points[:, 2] -= z0_file

    modes, continuity = _annulus_modes(sector_fields, index, n_points)
    mass_file = _annulus_mass(sector, index, n_points)

    # MAPDL's expansion scale (1 / sqrt(N / 2) for 0 < k < N / 2): unit modal mass
    modes /= np.sqrt(n_sectors / 2.0)
    norm_error = _normalization_error(mass_file, modes)
    if norm_error > options.mass_normalization_tolerance:
        warnings.warn(f"{source}: the file's modes are mass-normalized against a different "
                      f"mass than the consistent mass built from its elements and densities: "
                      f"|phi^T M phi - 1| up to {norm_error:.2e} (tolerance "
                      f"{options.mass_normalization_tolerance:g}); a lumped-mass run "
                      "(LUMPM), another density, or modes not normalized to the mass?",
                      BladeshaftWarning, stacklevel=2)

    mass = sp.csr_array(mass_file * mass_kg)
    arrays = {
        "n_blades": np.int64(n_sectors),
        "nodes": points * length_m,
        "mass": _lumped(mass, options.lumping, source),
        "frequency_hz": np.array([sector.frequency_hz[sector.sets[a]] for a, _ in pairs]),
        # phi in L / sqrt(M) of the file -> m / sqrt(kg): still unit modal mass in SI
        "modes": modes * (length_m / np.sqrt(mass_kg)),
        "mass_matrix_data": mass.data,
        "mass_matrix_indices": mass.indices.astype(np.int64),
        "mass_matrix_indptr": mass.indptr.astype(np.int64),
    }
    nd0 = {}
    if sector.nd0_displacement is not None:
        nd0 = _nd0_modes(sector, rot, (low, high), hub, index, n_points, mass_file, options)
        arrays["nd0_frequency_hz"] = nd0.pop("frequency_hz")
        arrays["nd0_modes"] = nd0.pop("modes") * (length_m / np.sqrt(mass_kg))
    node_numbers = sector.node_numbers
    return RstImport(
        arrays=arrays, source=source, frequency_hz=arrays["frequency_hz"].copy(),
        pair_sets=np.array([[sector.sets[a] + 1, sector.sets[b_] + 1] for a, b_ in pairs]),
        hub_nodes=node_numbers[hub], hub_source=hub_source, cyclic_axis=rot[2].copy(),
        cyclic_axis_source=axis_source, axial_origin_m=z0_file * length_m,
        edge_nodes=np.stack([node_numbers[low], node_numbers[high]], axis=1),
        continuity_residual=continuity, phase_residual=phase_residual,
        mass_normalization_error=norm_error, total_mass_kg=float(mass.sum()), **nd0,
    )


def _nd0_modes(sector: CyclicSectorResult, rot: np.ndarray, edges, hub: np.ndarray,
               index: np.ndarray, n_points: int, mass_file: sp.csr_array,
               options: RstImportOptions) -> dict:
    """The harmonic-index-0 sets expanded to the full annulus (file units, disk frame).

    Each set is a real sector mode ``a``: checked to satisfy ``a_high = R(beta) a_low``
    (the ND = 0 edge condition) and to vanish on the hub; sector ``j`` carries
    ``R(j beta) a``; scaled ``1 / sqrt(N)`` (MAPDL's expansion of harmonic index 0) it has
    unit modal mass against ``mass_file``, which is checked (a warning past
    ``mass_normalization_tolerance``, as for the pairs).
    """
    source = sector.source
    n_sectors = index.shape[0]
    beta = 2.0 * np.pi / n_sectors
    low, high = edges
    freq = sector.frequency_hz[sector.nd0_sets]
    order = np.argsort(freq, kind="stable")
    modes = np.zeros((order.size, n_points, 3))
    phase = continuity = 0.0
    for n, k in enumerate(order):
        rnum = int(sector.nd0_sets[k])
        label = f"{source}: result set {rnum + 1} (harmonic index 0, {freq[k]:.6g} Hz)"
        c = sector.nd0_displacement[k] @ rot.T
        amplitude = np.linalg.norm(c, axis=1)
        peak = float(amplitude.max())
        if peak == 0.0:
            raise ModelError(f"{label} is zero at every node")
        moving = hub[amplitude[hub] > options.hub_tolerance * peak]
        if moving.size:
            raise ModelError(f"{label}: the mode is not hub-fixed: node "
                             f"{int(sector.node_numbers[moving[0]])} of the hub moves by "
                             f"{float(amplitude[moving].max() / peak):.2e} of its peak")
        lhs = c[high]
        scale = float(np.linalg.norm(lhs))
        if scale > 0.0:
            residual = float(np.linalg.norm(lhs - c[low] @ rotation_z(beta).T) / scale)
            if residual > options.cyclic_tolerance:
                raise ModelError(f"{label} does not satisfy the harmonic-index-0 edge "
                                 f"condition of a {n_sectors}-sector model (every sector "
                                 f"alike): relative residual {residual:.2e}")
            phase = max(phase, residual)
        full = np.zeros((n_points, 3))
        copies = [c @ rotation_z(j * beta).T for j in range(n_sectors)]
        for j in range(n_sectors):
            full[index[j]] = copies[j]
        mismatch = max(float(np.abs(full[index[j]] - copies[j]).max())
                       for j in range(n_sectors))
        continuity = max(continuity, mismatch / peak)
        modes[n] = full
    modes /= np.sqrt(n_sectors)
    m_psi = np.stack([mass_file @ psi for psi in modes])
    gram = np.einsum("npi,mpi->nm", modes, m_psi)
    norm_error = float(np.abs(gram - np.eye(order.size)).max())
    if norm_error > options.mass_normalization_tolerance:
        warnings.warn(f"{source}: the file's harmonic-index-0 modes are mass-normalized "
                      f"against a different mass than the consistent mass built from its "
                      f"elements and densities: |Psi^T M Psi - I| up to {norm_error:.2e} "
                      f"(tolerance {options.mass_normalization_tolerance:g})",
                      BladeshaftWarning, stacklevel=3)
    return {"frequency_hz": freq[order].copy(), "modes": modes,
            "nd0_sets": sector.nd0_sets[order] + 1, "nd0_phase_residual": phase,
            "nd0_continuity_residual": continuity, "nd0_mass_normalization_error": norm_error}


def _normalization_error(mass: sp.csr_array, modes: np.ndarray) -> float:
    """Largest deviation of each pair's 2 x 2 modal mass matrix from the identity."""
    worst = 0.0
    for pair in modes:                                       # (2, P, 3)
        m_phi = np.stack([mass @ member for member in pair])
        gram = np.einsum("api,bpi->ab", pair, m_phi)
        worst = max(worst, float(np.abs(gram - np.eye(2)).max()))
    return worst


def _lumped(mass: sp.csr_array, method: str, source: str) -> np.ndarray:
    """Point masses from the consistent mass (see the ``lumping`` option)."""
    if method == "row_sum":
        m = np.asarray(mass.sum(axis=1)).ravel()
        if np.any(m < 0):
            raise ModelError(f"{source}: disk.import.lumping = 'row_sum' gives "
                             f"{int(np.sum(m < 0))} negative point masses (corner nodes of "
                             "20-node bricks); use 'hrz'")
        return m
    diag = mass.diagonal()
    return diag * (mass.sum() / diag.sum())


# -- public entry points -------------------------------------------------------------------
def import_rst(path: str | Path, **import_options) -> RstImport:
    """Read a cyclic modal .rst and expand its harmonic-index-1 pairs (with diagnostics).

    ``import_options`` are the fields of :class:`RstImportOptions`.
    """
    options = RstImportOptions.from_mapping(import_options)
    return disk_from_sector(read_cyclic_rst(path), options)


def rst_disk_arrays(path: str | Path, **import_options) -> dict:
    """The disk of a cyclic modal .rst as a dict in the ``disk.npz`` schema."""
    return import_rst(path, **import_options).arrays


def load_disk_rst_nd0(path: str | Path, *, damping_ratio: float | Sequence[float] = 0.0,
                      **import_options) -> tuple[BladedDisk, ZeroNodalDiameterModes]:
    """The disk of a cyclic modal .rst and its ND = 0 set, from one reading of the file.

    As :func:`load_disk_rst`, the harmonic-index-0 result sets read too (every one of
    them, :func:`read_cyclic_rst` with ``nd0=True``): the set of
    :func:`bladeshaft.inputs.disk_npz.nd0_from_arrays` on the same points and consistent
    mass, without geometric stiffness (the modal run is at rest: no centrifugal
    stiffening of the ND = 0 modes).
    """
    options = RstImportOptions.from_mapping(import_options)
    arrays = disk_from_sector(read_cyclic_rst(path, nd0=True), options).arrays
    disk = disk_from_arrays(arrays, source=str(path), damping_ratio=damping_ratio)
    return disk, nd0_from_arrays(arrays, source=str(path))


def load_disk_rst(path: str | Path, *, damping_ratio: float | Sequence[float] = 0.0,
                  **import_options) -> BladedDisk:
    """A validated :class:`BladedDisk` from a cyclic modal .rst (hub-fixed, at rest).

    Parameters
    ----------
    path : str or Path
        The MAPDL result file.
    damping_ratio : float or sequence, optional
        Modal damping of the disk modes (:class:`BladedDisk`).
    **import_options
        :class:`RstImportOptions` fields (``n_modes``, ``hub_component``,
        ``axial_origin_m``, ``cyclic_axis``, ``mass_normalization_tolerance``, ...).
    """
    arrays = rst_disk_arrays(path, **import_options)
    return disk_from_arrays(arrays, source=str(path), damping_ratio=damping_ratio)

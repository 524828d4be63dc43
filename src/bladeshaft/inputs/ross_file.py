"""A rotor saved by ROSS 3.x (``rotor.save("rotor.toml")``), read without ROSS.

:func:`read_ross` reads the file with the standard library (``tomllib``, or ``json`` for a
``.json`` save) and builds a :class:`~bladeshaft.model.Rotor`; nothing in the file is
executed or imported (ROSS itself resolves each section's class by name; here only the
classes below are known, everything else is refused by name). What maps to what:

``ShaftElement_<tag>`` (``L, idl, odl, idr, odr, n, material``)
    A :class:`~bladeshaft.shaft.ShaftElement` on span ``n`` of an
    :class:`~bladeshaft.shaft.ElementShaft`. ROSS numbers its nodes by the elements'
    ``n`` (sorted; the file's order kept among equal ``n``); elements with the same ``n``
    are stacked on one span (a sleeve) and must have the same ``L``, since ROSS places
    the nodes from the first one's; node ``n`` is station ``n - n_first`` and the
    positions are the running sum of the spans' lengths from 0. The material
    (``rho, E, G_s``) becomes a :class:`~bladeshaft.shaft.Material`, ``nu = E / (2 G) -
    1`` as ROSS. ``shear_effects``, ``rotary_inertia``, ``gyroscopic`` must be the same on
    every element (they are the shaft's flags here); ``shear_method_calc = "cowper"``.
    The element's own ``alpha``, ``beta`` (``C_e = alpha M_e + beta K_e``, stationary) must
    be the same on every element: the shaft's
    :class:`~bladeshaft.shaft.RayleighDamping` with ``frame = "stationary"``.
``DiskElement_<tag>`` (``n, m, Id, Ip``)
    A :class:`~bladeshaft.shaft.RigidDisk` at that station, named from its tag
    (:func:`part_name`: ``"Disk 0"`` becomes ``Disk_0``).
``PointMass_<tag>`` (``n, m`` or ``mx, my, mz``)
    A :class:`~bladeshaft.shaft.RigidDisk` of that mass without inertias, on a shaft node
    only, with ``mx = my`` (``mz`` acts on ``z`` alone and is dropped).
``BearingElement_<tag>``, ``SealElement_<tag>``
    A :class:`~bladeshaft.shaft.Bearing` at that station with the eight lateral
    coefficients and the four lateral mass coefficients ``mxx, mxy, myx, myy``, constant or
    tabulated against ``speed``, ``frequency`` or both (a 2-D table), with ROSS's
    ``interpolation`` (``"pchip"`` or ``"linear"``) and ``outside = "extrapolate"``: ROSS
    extrapolates its tables linearly from the end slopes beyond their axes (it warns),
    and so does the rotor read here, so the two models agree everywhere. The axial
    coefficients ``kzz, czz`` (on ``z`` alone, decoupled from the lateral motion of these
    rotors) become the bearing's thrust stiffness and damping ``Bearing.kzz``, ``czz``,
    which only the torsional/axial family sees (:mod:`bladeshaft.torsional_axial`); they
    are constants there, so one that varies along the table's axes is dropped with a
    :class:`BladeshaftWarning`, as is a nonzero ``mzz`` (a bearing has no axial mass).
    A table against whirl frequency is evaluated as the analysis says: ROSS's ``run_modal``
    default (frequency = speed) is bladeshaft's ``bearing_frequency = "synchronous"``, its
    ``matched_whirl=True`` bladeshaft's default ``"matched"``.
    ``BallBearingElement`` and ``RollerBearingElement`` sections are read the same way,
    from the coefficients ROSS saved beside their own inputs (``n_balls``, ``fs``, ...,
    which made them).
``[parameters]`` ``alpha``, ``beta``
    The rotor's :class:`~bladeshaft.shaft.RotorRayleighDamping` (``alpha M + beta K`` of
    everything but the bearings, stationary). As in ROSS, when they are given the
    elements' own ``alpha``, ``beta`` are ignored (ROSS warns "more than one type of
    damping"; so does this reader).

Refused (:class:`~bladeshaft.errors.ModelError` naming the element's tag and what is not
supported): a file that is not a ROSS rotor (no ``ross_version`` / ``rotor_type``), a ROSS
version other than 3.x (3.x other than 3.2 is read with a warning: the format was
checked against 3.2), ``rotor_type`` other than ``"Rotor"`` (``MultiRotor`` and its
gears), modal damping (``modal_damping_ratio``), magnetic bearings, gears, motors, point
masses on linked nodes or with ``mx != my``, any other element class (a fault, a
coupling, a solver-based bearing saved by its own class), bearings on a linked node
(``n_link``), nonzero ``axial_force`` or ``torque``, shaft elements that leave a node
without an element (a gap in the numbering), stacked elements of different lengths,
unknown keys, values of the wrong type, negative or zero lengths.
Tapered elements (``odl != odr`` or ``idl != idr``) are ROSS 3.2's linear-taper element
(:func:`~bladeshaft.shaft.elements.tapered_element_matrices`).
"""

from __future__ import annotations

import json
import re
import tomllib
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import BladeshaftWarning, ModelError
from ..model import Rotor
from ..shaft import (
    Bearing,
    ElementShaft,
    Material,
    RayleighDamping,
    RigidDisk,
    RotorRayleighDamping,
    ShaftElement,
)

__all__ = ["RossRotor", "part_name", "read_ross", "read_ross_parts"]

_MAX_BYTES = 64 * 2**20  # a ROSS rotor of thousands of elements is a few MB
_TOP = {"ross_version", "rotor_type", "parameters", "_note"}
_PARAMETERS = {"tag", "alpha", "beta", "modal_damping_ratio", "default_damping_ratio",
               "min_w", "max_w", "rated_w"}
_SHAFT_KEYS = {"L", "idl", "odl", "idr", "odr", "n", "material", "axial_force", "torque",
               "shear_effects", "rotary_inertia", "gyroscopic", "shear_method_calc", "tag",
               "alpha", "beta"}
_MATERIAL_KEYS = {"name", "rho", "E", "G_s", "Poisson", "color", "specific_heat",
                  "thermal_conductivity"}
_DISK_KEYS = {"n", "m", "Id", "Ip", "tag", "scale_factor", "color"}
_POINT_MASS_KEYS = {"n", "m", "mx", "my", "mz", "tag", "scale_factor", "color"}
_LATERAL = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy", "mxx", "mxy", "myx", "myy")
_AXIAL = ("kzz", "czz", "mzz")
_BEARING_KEYS = {*_LATERAL, *_AXIAL, "n", "speed", "frequency", "tag", "n_link", "color",
                 "scale_factor", "interpolation", "radial_clearance", "seal_leakage"}
_BEARING_CLASSES = {  # class -> the keys of its own model, beside the saved coefficients
    "BearingElement": set(), "SealElement": set(),
    "BallBearingElement": {"n_balls", "d_balls", "fs", "alpha"},
    "RollerBearingElement": {"n_rollers", "l_rollers", "fs", "alpha"},
}
_REFUSED = {
    "MagneticBearingElement": "magnetic bearings (a controller in the loop) are not "
                              "supported; save a BearingElement of its coefficients",
    "GearElement": "gears (a MultiRotor) are not supported",
    "MotorElement": "motors are not supported",
}


@dataclass(frozen=True, eq=False)
class RossRotor:
    """The parts of a ROSS rotor file, before they make a :class:`Rotor` (read-only).

    Attributes
    ----------
    rotor : Rotor
        The rotor (as :func:`read_ross` returns it).
    disk_tags : tuple of str
        Each rigid disk's ROSS tag (its disks and point masses, in the file's order), in
        the order of ``rotor.disks`` (their names are :func:`part_name` of these).
    ross_version : str
        The ``ross_version`` that wrote the file.
    tag : str or None
        The rotor's own tag.
    node_offset : int
        ROSS's node number of station 0 (station ``s`` is node ``s + node_offset``).
    """

    rotor: Rotor
    disk_tags: tuple[str, ...]
    ross_version: str
    tag: str | None
    node_offset: int = 0


def part_name(tag: str, taken: set[str] | None = None) -> str:
    """A valid part name for a ROSS tag (:func:`~bladeshaft.shaft.check_part_name`).

    Characters other than letters, digits, ``_`` and ``-`` become ``_`` (``"Disk 0"`` ->
    ``Disk_0``), a leading non-letter gets ``p_`` before it, the result is cut to 40
    characters, and a name in ``taken`` (or one the coordinates use) gets ``_2``, ``_3``...
    """
    name = re.sub(r"[^A-Za-z0-9_-]", "_", str(tag)).strip("_") or "part"
    if not name[0].isalpha():
        name = "p_" + name
    name = name[:40]
    reserved = re.compile(r"^(disk\d+|u|v|phi_x|phi_y|q[cs]_\d+)$")
    taken = set() if taken is None else taken
    base, k = name, 1
    while name in taken or reserved.match(name):
        k += 1
        suffix = f"_{k}"
        name = base[:40 - len(suffix)] + suffix
    return name


def _load(path: Path) -> dict:
    if not path.is_file():
        raise ModelError(f"ROSS rotor file not found: {path}")
    if path.stat().st_size > _MAX_BYTES:
        raise ModelError(f"{path}: larger than {_MAX_BYTES // 2**20} MB, not a ROSS rotor file")
    try:
        text = path.read_bytes().decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ModelError(f"{path}: not UTF-8 text (byte {exc.start}); a ROSS rotor file is "
                         "TOML (or JSON) in UTF-8") from None
    except OSError as exc:
        raise ModelError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    try:
        doc = json.loads(text) if path.suffix.lower() == ".json" else tomllib.loads(text)
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as exc:
        raise ModelError(f"{path}: not a valid ROSS rotor file: invalid "
                         f"{'JSON' if path.suffix.lower() == '.json' else 'TOML'} ({exc}); "
                         "a truncated or edited file?") from None
    except RecursionError:
        raise ModelError(f"{path}: nested too deeply to be a ROSS rotor file") from None
    if not isinstance(doc, dict):
        raise ModelError(f"{path}: not a ROSS rotor file (a table of sections expected)")
    return doc


def _version(doc: dict, where: str) -> str:
    if "ross_version" not in doc or "rotor_type" not in doc:
        raise ModelError(f"{where}: not a ROSS rotor file: it has no ross_version and "
                         "rotor_type (write it with ROSS's Rotor.save)")
    version, kind = doc["ross_version"], doc["rotor_type"]
    if not isinstance(version, str) or not re.match(r"^\d+\.\d+", version):
        raise ModelError(f"{where}: ross_version must be a version string such as '3.2.0'; "
                         f"got {version!r}")
    major, minor = (int(x) for x in re.match(r"^(\d+)\.(\d+)", version).groups())
    if major != 3:
        raise ModelError(f"{where}: written by ROSS {version}; this reader reads the format "
                         "of ROSS 3.x (save the rotor again with ROSS 3)")
    if minor != 2:
        warnings.warn(f"{where}: written by ROSS {version}; read as the format of ROSS 3.2 "
                      "(the version it was checked against)", BladeshaftWarning, stacklevel=3)
    if kind != "Rotor":
        raise ModelError(f"{where}: rotor_type {kind!r} is not supported: only a single "
                         "'Rotor' (no MultiRotor, gears or coupled shafts)")
    return version


def _number(value, what: str, *, positive=False, nonnegative=False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ModelError(f"{what} must be a number; got {value!r}")
    value = float(value)
    if not np.isfinite(value):
        raise ModelError(f"{what} must be finite; got {value!r}")
    if positive and not value > 0:
        raise ModelError(f"{what} must be > 0; got {value:g}")
    if nonnegative and value < 0:
        raise ModelError(f"{what} must be >= 0; got {value:g}")
    return value


def _node(value, what: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise ModelError(f"{what} must be a node number (an integer >= 0); got {value!r}")
    return int(value)


def _flag(value, what: str) -> bool:
    if not isinstance(value, bool):
        raise ModelError(f"{what} must be true or false; got {value!r}")
    return value


def _keys(section: dict, allowed: set[str], what: str) -> None:
    unknown = sorted(set(section) - allowed)
    if unknown:
        raise ModelError(f"{what}: unknown key(s) {unknown}, which this reader does not "
                         f"know; allowed: {sorted(allowed)}")


def _material(data, what: str) -> Material:
    if not isinstance(data, dict):
        raise ModelError(f"{what}: material is missing (a [... .material] table with name, "
                         "rho, E, G_s)")
    _keys(data, _MATERIAL_KEYS, f"{what}: material")
    for key in ("rho", "E"):
        if key not in data:
            raise ModelError(f"{what}: material.{key} is missing")
    name = data.get("name", "material")
    if not isinstance(name, str) or not name.strip():
        raise ModelError(f"{what}: material.name must be a non-empty string; got {name!r}")
    shear = data.get("G_s")
    poisson = data.get("Poisson")
    if shear is None and poisson is None:
        raise ModelError(f"{what}: material needs G_s (or Poisson)")
    return Material(name.strip(), _number(data["E"], f"{what}: material.E", positive=True),
                    _number(data["rho"], f"{what}: material.rho", nonnegative=True),
                    shear_modulus_pa=(None if shear is None else
                                      _number(shear, f"{what}: material.G_s", positive=True)),
                    poisson_ratio=(None if shear is not None or poisson is None else
                                   _number(poisson, f"{what}: material.Poisson")))


@dataclass
class _Shaft:
    node: int
    length: float
    element: dict
    what: str


def _shaft_sections(items) -> tuple[list[_Shaft], dict]:
    """The shaft elements, sorted as ROSS sorts them (by ``n``, stable), and the flags."""
    out, flags = [], {}
    for key, data in items:
        what = f"ShaftElement {data.get('tag', key.partition('_')[2] or key)!r}"
        _keys(data, _SHAFT_KEYS, what)
        for k in ("L", "idl", "odl", "n"):
            if k not in data:
                raise ModelError(f"{what}: {k} is missing")
        for k in ("axial_force", "torque"):
            if _number(data.get(k, 0), f"{what}: {k}") != 0.0:
                raise ModelError(f"{what}: a nonzero {k} (its stiffening or coupling of "
                                 "lateral, axial and torsional motion) is not supported")
        method = data.get("shear_method_calc", "cowper")
        if method != "cowper":
            raise ModelError(f"{what}: shear_method_calc {method!r} is not supported; only "
                             "'cowper' (Cowper's shear coefficient)")
        for k, default in (("shear_effects", True), ("rotary_inertia", True),
                           ("gyroscopic", True)):
            value = _flag(data.get(k, default), f"{what}: {k}")
            if flags.setdefault(k, (value, what))[0] != value:
                raise ModelError(f"{what}: {k} = {str(value).lower()} differs from "
                                 f"{flags[k][1]}'s; every element must share it (here it is "
                                 "the shaft's flag)")
        out.append(_Shaft(_node(data["n"], f"{what}: n"),
                          _number(data["L"], f"{what}: L (length, m)", positive=True),
                          data, what))
    out.sort(key=lambda s: s.node)
    return out, {k: v for k, (v, _) in flags.items()}


def _shaft(sections: list[_Shaft], flags: dict) -> tuple[ElementShaft, int, dict]:
    """The :class:`ElementShaft`, ROSS's first node, and the elements' own damping."""
    first = sections[0].node
    lengths: dict[int, tuple[float, str]] = {}
    for s in sections:
        length, what = lengths.setdefault(s.node, (s.length, s.what))
        if abs(s.length - length) > 1e-12 * length:
            raise ModelError(f"{s.what}: L = {s.length:g} m differs from {what}'s {length:g} "
                             f"m on the same node {s.node}: stacked elements (a sleeve) need "
                             "the same length (ROSS places the nodes from the first one's)")
    nodes = sorted(lengths)
    gaps = sorted(set(range(first, nodes[-1] + 1)) - set(nodes))
    if gaps:
        raise ModelError(f"the shaft elements leave node {gaps[0]} without an element (their "
                         f"n jump from {max(n for n in nodes if n < gaps[0])} to "
                         f"{min(n for n in nodes if n > gaps[0])}): a gap in the shaft line")
    positions = np.concatenate([[0.0], np.cumsum([lengths[n][0] for n in nodes])])
    materials: dict[tuple, Material] = {}
    elements, damping = [], {}
    for s in sections:
        d, what = s.element, s.what
        material = _material(d.get("material"), what)
        material = materials.setdefault(
            (material.name, material.youngs_modulus_pa, material.density_kg_m3,
             material.shear_modulus_pa), material)
        odl = _number(d["odl"], f"{what}: odl (m)", positive=True)
        idl = _number(d["idl"], f"{what}: idl (m)", nonnegative=True)
        odr = _number(d.get("odr", odl), f"{what}: odr (m)", positive=True)
        idr = _number(d.get("idr", idl), f"{what}: idr (m)", nonnegative=True)
        tag = d.get("tag")
        try:
            elements.append(ShaftElement(s.node - first, material, odl, idl, odr, idr,
                                         name=str(tag) if tag is not None else None))
        except ModelError as exc:
            raise ModelError(f"{what}: {exc}") from None
        ab = (_number(d.get("alpha", 0.0), f"{what}: alpha", nonnegative=True),
              _number(d.get("beta", 0.0), f"{what}: beta", nonnegative=True))
        damping.setdefault(ab, what)
    try:
        shaft = ElementShaft(positions, elements, shear=flags.get("shear_effects", True),
                             rotary_inertia=flags.get("rotary_inertia", True),
                             gyroscopic=flags.get("gyroscopic", True))
    except ModelError as exc:
        raise ModelError(f"ROSS shaft line: {exc}") from None
    return shaft, first, damping


def _station(data: dict, what: str, first: int, n_stations: int) -> int:
    if "n" not in data:
        raise ModelError(f"{what}: n (its node) is missing")
    node = _node(data["n"], f"{what}: n")
    if not first <= node < first + n_stations:
        raise ModelError(f"{what}: node {node} is not on the shaft (nodes {first} to "
                         f"{first + n_stations - 1})")
    return node - first


def _disk(data: dict, what: str, first: int, n_stations: int, taken: set) -> RigidDisk:
    _keys(data, _DISK_KEYS, what)
    for k in ("m", "Id", "Ip"):
        if k not in data:
            raise ModelError(f"{what}: {k} is missing")
    name = part_name(data.get("tag", "disk"), taken)
    taken.add(name)
    return RigidDisk(_station(data, what, first, n_stations),
                     _number(data["m"], f"{what}: m (kg)", nonnegative=True),
                     _number(data["Ip"], f"{what}: Ip (kg m^2)", nonnegative=True),
                     _number(data["Id"], f"{what}: Id (kg m^2)", nonnegative=True), name=name)


def _point_mass(data: dict, what: str, first: int, n_stations: int, taken: set) -> RigidDisk:
    """A ``PointMass`` on a shaft node: a rigid disk of its mass, without inertias.

    ROSS's point mass adds ``diag(mx, my, mz)`` to a node's ``x, y, z``; the lateral model
    needs ``mx = my`` (a :class:`RigidDisk` is isotropic) and drops ``mz`` (axial). On a
    node that is not the shaft's (a linked node, the support structure of a bearing's
    ``n_link``) it is refused with those bearings.
    """
    _keys(data, _POINT_MASS_KEYS, what)
    if "n" not in data:
        raise ModelError(f"{what}: n (its node) is missing")
    node = _node(data["n"], f"{what}: n")
    if not first <= node < first + n_stations:
        raise ModelError(f"{what}: node {node} is not a shaft node (nodes {first} to "
                         f"{first + n_stations - 1}): a point mass on a linked node (a "
                         "support structure) is not supported")
    if all(data.get(k) is None for k in ("mx", "my")):
        if data.get("m") is None:
            raise ModelError(f"{what}: m (or mx, my) is missing")
        mx = my = _number(data["m"], f"{what}: m (kg)", nonnegative=True)
    else:
        mx = _number(data.get("mx", 0.0), f"{what}: mx (kg)", nonnegative=True)
        my = _number(data.get("my", 0.0), f"{what}: my (kg)", nonnegative=True)
    if mx != my:
        raise ModelError(f"{what}: mx = {mx:g} kg differs from my = {my:g} kg: an anisotropic "
                         "point mass is not supported (the rotor's disks are isotropic)")
    name = part_name(data.get("tag", "mass"), taken)
    taken.add(name)
    return RigidDisk(node - first, mx, 0.0, 0.0, name=name)


def _axis(value, what: str) -> np.ndarray | None:
    if value is None:
        return None
    axis = np.asarray(_table(value, what), dtype=float)
    if axis.ndim != 1 or axis.size == 0:
        raise ModelError(f"{what} must be a list of rad/s values; got shape {axis.shape}")
    return axis


def _table(value, what: str) -> np.ndarray:
    """A number or a (nested) list of numbers as an array, every entry checked."""
    try:
        a = np.asarray(value, dtype=object)
    except ValueError:  # ragged
        raise ModelError(f"{what} must be a number or a rectangular table of numbers") from None
    flat = a.ravel()
    if any(isinstance(x, bool) or not isinstance(x, int | float) for x in flat):
        raise ModelError(f"{what} must hold numbers only; got {value!r:.80}")
    out = a.astype(float)
    if not np.all(np.isfinite(out)):
        raise ModelError(f"{what} must be finite")
    return out


def _bearing(data: dict, what: str, first: int, n_stations: int, taken: set) -> Bearing:
    # a ball or roller bearing's own inputs made the coefficients saved beside them (ROSS
    # reads those back, not recomputed): the coefficients are the bearing
    _keys(data, _BEARING_KEYS | _BEARING_CLASSES[what.split(" ")[0]], what)
    if data.get("n_link") is not None:
        raise ModelError(f"{what}: n_link = {data['n_link']!r} (a bearing to another node, a "
                         "support structure) is not supported; only bearings to the ground")
    station = _station(data, what, first, n_stations)
    speeds = _axis(data.get("speed"), f"{what}: speed")
    frequencies = _axis(data.get("frequency"), f"{what}: frequency")
    shape = tuple(a.size for a in (speeds, frequencies) if a is not None)
    interpolation = data.get("interpolation", "pchip")
    if interpolation not in ("pchip", "linear"):
        raise ModelError(f"{what}: interpolation must be 'pchip' or 'linear'; got "
                         f"{interpolation!r}")
    values = {}
    for key in (*_LATERAL, *_AXIAL):
        if key in data:
            table = _table(data[key], f"{what}: {key}")
        else:  # ROSS's defaults: kyy = kxx, cyy = cxx, myy = mxx, the rest 0
            twin = {"kyy": "kxx", "cyy": "cxx", "myy": "mxx"}.get(key)
            if key in ("kxx", "cxx"):
                raise ModelError(f"{what}: {key} is missing")
            table = values.get(twin, np.zeros(1))
        if table.ndim == 0 or (key not in data and table.shape == (1,)):
            # a number broadcasts over the axes, as in ROSS's BearingCoefficient (a list
            # must match them: ROSS refuses [k] on an axis of several points too)
            table = np.full(shape or (1,), float(table.ravel()[0]))
        if table.shape != (shape or (1,)):
            raise ModelError(f"{what}: {key} has shape {table.shape}; its axes (speed, "
                             f"frequency) make {shape or (1,)}")
        values[key] = table
    # kzz, czz: the thrust bearing's constants (Bearing.kzz, czz); what they cannot carry,
    # a table that varies or an axial mass, is named (the axial model would miss it)
    thrust = {k: float(values[k].ravel()[0]) for k in ("kzz", "czz")
              if np.all(values[k] == values[k].ravel()[0])}
    dropped = [k for k in _AXIAL if np.any(values[k] != 0.0) and k not in thrust]
    if dropped:
        why = "; ".join(("a bearing has no axial mass" if k == "mzz" else
                         f"{k} varies along the table, a bearing's is a constant")
                        for k in dropped)
        warnings.warn(f"{what}: the axial coefficients {dropped} (on z alone, the "
                      f"torsional/axial model's) are dropped: {why}", BladeshaftWarning,
                      stacklevel=4)
    name = part_name(data.get("tag", "bearing"), taken)
    taken.add(name)
    # an axis of one point is no axis: ROSS holds its one value everywhere along it
    axes = [a for a in (speeds, frequencies) if a is not None]
    for i in reversed(range(len(axes))):
        if axes[i].size == 1:
            values = {k: np.take(v, 0, axis=i) for k, v in values.items()}
    speeds = speeds if speeds is not None and speeds.size > 1 else None
    frequencies = frequencies if frequencies is not None and frequencies.size > 1 else None
    tabulated = speeds is not None or frequencies is not None
    lateral = {}
    for key in _LATERAL:
        v = values[key]
        if key.startswith("m") and not np.any(v):
            continue  # no mass coefficients: nothing to add
        lateral[key] = v if tabulated else float(v.reshape(-1)[0])
    options = {}
    if speeds is not None:
        options["speeds_rad_s"] = speeds
    if frequencies is not None:
        options["frequencies_rad_s"] = frequencies
    if tabulated:
        options.update(interpolation=interpolation, outside="extrapolate")
    try:
        return Bearing(station, **lateral, **options, **thrust, name=name)
    except ModelError as exc:
        raise ModelError(f"{what}: {exc}") from None


def read_ross_parts(path: str | Path) -> RossRotor:
    """Read a ROSS 3.x rotor file into a :class:`RossRotor` (the rotor and its tags).

    Parameters
    ----------
    path : str or Path
        A ``.toml`` (or ``.json``) file written by ROSS's ``Rotor.save``.

    Raises
    ------
    ModelError
        For a file that is not a ROSS 3.x rotor, or an element or key this reader does not
        support (module docstring), naming the element's tag.
    """
    path = Path(path)
    doc = _load(path)
    version = _version(doc, str(path))
    params = doc.get("parameters", {})
    if not isinstance(params, dict):
        raise ModelError(f"{path}: [parameters] must be a table")
    _keys(params, _PARAMETERS, f"{path}: [parameters]")
    if params.get("modal_damping_ratio") not in (None, [], 0, 0.0):
        raise ModelError(f"{path}: [parameters] modal_damping_ratio (ROSS's modal damping) "
                         "is not supported; give alpha and beta (Rayleigh damping)")
    shafts, disks, bearings = [], [], []
    for key, data in doc.items():
        if key in _TOP:
            continue
        kind = key.split("_")[0]  # ROSS's rule: "<class name>_<tag>"
        if not isinstance(data, dict):
            raise ModelError(f"{path}: section {key!r} must be a table (an element)")
        what = f"{kind} {data.get('tag', key.partition('_')[2] or key)!r}"
        if kind == "ShaftElement":
            shafts.append((key, data))
        elif kind in ("DiskElement", "PointMass"):
            disks.append((what, data))
        elif kind in _BEARING_CLASSES:
            bearings.append((what, data))
        elif kind in _REFUSED:
            raise ModelError(f"{path}: {what}: {_REFUSED[kind]}")
        else:
            raise ModelError(f"{path}: {what}: unknown element kind {kind!r}; this reader "
                             "knows ShaftElement, DiskElement, PointMass, BearingElement, "
                             "SealElement, BallBearingElement and RollerBearingElement (save "
                             "a solver-based bearing as its coefficient table)")
    if not shafts:
        raise ModelError(f"{path}: the rotor has no ShaftElement")
    sections, flags = _shaft_sections(shafts)
    shaft, first, element_damping = _shaft(sections, flags)
    n = shaft.n_stations
    taken: set[str] = set()
    rigid = [(_point_mass if what.startswith("PointMass") else _disk)(d, what, first, n, taken)
             for what, d in disks]
    taken = set()
    supports = [_bearing(d, what, first, n, taken) for what, d in bearings]
    alpha = _number(params.get("alpha", 0.0), f"{path}: [parameters] alpha", nonnegative=True)
    beta = _number(params.get("beta", 0.0), f"{path}: [parameters] beta", nonnegative=True)
    rotor_damping = RotorRayleighDamping(alpha, beta) if alpha or beta else None
    shaft_damping = None
    elemental = {ab: what for ab, what in element_damping.items()}
    if any(a or b for a, b in elemental):
        if rotor_damping is not None:
            warnings.warn(f"{path}: the rotor's alpha, beta and the shaft elements' own are "
                          "both given: the elements' are ignored, as ROSS ignores them",
                          BladeshaftWarning, stacklevel=2)
        elif len(elemental) > 1:
            (a0, b0), (a1, b1) = list(elemental)[:2]
            raise ModelError(f"{path}: {list(elemental.values())[1]}: alpha, beta = {a1:g}, "
                             f"{b1:g} differ from {list(elemental.values())[0]}'s {a0:g}, "
                             f"{b0:g}; element damping must be the same on every element")
        else:
            (a, b), = elemental
            shaft_damping = RayleighDamping(a, b, frame="stationary")
    tag = params.get("tag")
    return RossRotor(
        rotor=Rotor(shaft=shaft, bearings=supports, disks=rigid, shaft_damping=shaft_damping,
                    rayleigh_damping=rotor_damping),
        disk_tags=tuple(str(d.get("tag", "disk")) for _, d in disks),
        ross_version=version, tag=None if tag is None else str(tag), node_offset=first)


def read_ross(path: str | Path) -> Rotor:
    """Read a rotor saved by ROSS 3.x (``Rotor.save``) as a :class:`~bladeshaft.model.Rotor`.

    ROSS need not be installed: the file is read as TOML (JSON for ``.json``), never
    executed. Shaft elements become an :class:`~bladeshaft.shaft.ElementShaft` (ROSS's
    node ``n`` is station ``n``), disks :class:`~bladeshaft.shaft.RigidDisk` named from
    their tags, bearings and seals :class:`~bladeshaft.shaft.Bearing` with their tables
    (interpolated and extrapolated as ROSS does), the rotor's ``alpha``, ``beta``
    :class:`~bladeshaft.shaft.RotorRayleighDamping`; see :mod:`bladeshaft.inputs.ross_file`
    for the mapping and what is refused.

    Parameters
    ----------
    path : str or Path
        The ``.toml`` (or ``.json``) file.

    Returns
    -------
    Rotor

    Raises
    ------
    ModelError
        For a file that is not a ROSS 3.x rotor, or an element or key not supported, named.
    """
    return read_ross_parts(path).rotor

"""Coupled mode shapes for ParaView: VTU files (through meshio) and PVD animations.

For each speed and tracked curve of ``[mode_shapes]`` the main job writes, in the
sub-folder ``mode_shapes/`` of the output folder::

    <speed>rad_s_mode<NN>_<label>.vtu        the complex mode
    <speed>rad_s_mode<NN>_<label>.pvd        an animation of one whirl period, with
    <speed>rad_s_mode<NN>_<label>_<kkk>.vtu  its frames k = 0 ... frames - 1
    index.csv                                one row per mode: files, speed, frequency,
                                             whirl, label, amplitude scale and phase

**Geometry.** The full annulus in the disk frame at its reference angle (``z`` along the
shaft from the hub attachment point, as ``disk.nodes``): for a disk built by the FE
generator, the linear hexahedra of its 27-node elements (their corner points, one VTK
hexahedron per element and sector); for any other disk (``disk.npz``, ANSYS) every point
as a vertex cell. Then the **shaft line** along the axis as line cells: for a cantilever,
from the clamp at ``z = -length`` to the hub, deflected as the massless Euler-Bernoulli
cantilever of the model deflects under its tip loads (the cubic Hermite shape through the
hub's ``u, v`` and slopes ``du/dz = phi_y``, ``dv/dz = -phi_x``); for a matrix support a
rigid stub a third of the disk's radius long moving with the hub station; on a rigid shaft
the same stub at rest.

**Fields.** With ``x`` the mode's coordinates (``Sweep.vectors``, unit mass norm) the
complex displacement of disk point ``p`` is ``A_p = c * disk.fields[p] @ x``, of the
shaft line ``c * H @ x_hub``; the one complex factor ``c = s exp(i phase)`` scales the
mode for display (the largest ``|A_p|`` is 10 % of the model's size: the disk's outer
radius or the shaft's length, whichever is larger) and turns its phase so that the
phase-0 deflection is the largest. Point data of the complex mode: ``displacement``
(``Re A``, the phase-0 deflection: use ParaView's *Warp By Vector*),
``displacement_real``, ``displacement_imag``, ``amplitude`` (``|A_p|``),
``disk_point_index`` (the row of ``disk.nodes``; -1 on the shaft line); cell data
``part`` (0 disk, 1 shaft). Frame ``k`` carries ``displacement = Re(A exp(2 pi i k /
frames))`` at ``timestep = k / (frames f)`` seconds in the PVD file, so ParaView plays one
period of the real motion ``Re(x exp(i omega t))`` (growth rates are not shown). Field
data of every file: ``mode``, ``speed_rad_s``, ``frequency_hz``, ``growth_rate_1_s``,
``forward_fraction``, ``amplitude_scale`` (``s``), ``phase_rad``, ``time_s``.

**Several shafts** (a coupled rotor, ``[mode_shapes]`` with an optional ``shaft``): each
drawn shaft's station line instead, as :func:`_write_spool_mode_shapes` says; the same
files, fields and factor ``c`` (on the coupled eigenvector).

In the fixed frame the disk-pair coordinates are fixed-frame (multiblade) coordinates:
the picture is the deflection seen from space with the blades at their reference
positions (exact for the ND = 1 content of the motion); in the rotating frame (rigid
shaft) it is the deflection seen on the disk.
"""

from __future__ import annotations

import csv
import re
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING
from xml.sax.saxutils import quoteattr

import numpy as np

from ..disk import HUB_DOFS
from ..errors import BladeshaftWarning
from ..symmetry import rotation_z

if TYPE_CHECKING:
    from ..analysis import AnalysisResult
    from ..model import BladedDisk, Shaft

__all__ = ["AnnulusMesh", "annulus_mesh", "shaft_line", "mode_displacement",
           "write_mode_shapes", "MODE_SHAPES_FOLDER", "DISPLAY_FRACTION", "VTK_HEX_ORDER"]

MODE_SHAPES_FOLDER = "mode_shapes"
"""Sub-folder of the output folder holding the mode-shape files."""

DISPLAY_FRACTION = 0.1
"""Largest displacement of a written mode, as a fraction of the model's size."""

VTK_HEX_ORDER = (0, 3, 6, 2, 1, 5, 7, 4)
"""Corner order of a VTK hexahedron in scikit-fem's hexahedron numbering (as
``skfem.io.meshio``)."""

SHAFT_POINTS = 21
"""Points of the shaft line of a cantilever."""


@dataclass(frozen=True, eq=False)
class AnnulusMesh:
    """Points and cells of the full annulus for VTK.

    Attributes
    ----------
    point_index : (Q,) int array
        Row of ``disk.nodes`` of each written point.
    cell_type : str
        ``"hexahedron"`` (FE disks) or ``"vertex"``.
    cells : (n_cells, 8 or 1) int array
        Connectivity in the written points' numbering.
    """

    point_index: np.ndarray
    cell_type: str
    cells: np.ndarray


def annulus_mesh(disk: BladedDisk, fe_params=None) -> AnnulusMesh:
    """The annulus as VTK cells: FE hexahedra when ``fe_params`` built it, else vertices.

    Parameters
    ----------
    disk : BladedDisk
    fe_params : bladeshaft.fe.BladedDiskParams, optional
        The parameters the disk was generated from: its sector mesh (cheap, no assembly)
        is rotated into each sector and its corners matched to ``disk.nodes``.
    """
    vertices = AnnulusMesh(point_index=np.arange(disk.n_points), cell_type="vertex",
                           cells=np.arange(disk.n_points)[:, None])
    if fe_params is None:
        return vertices
    from scipy.spatial import cKDTree

    from ..fe import sector_mesh

    mesh = sector_mesh(fe_params).mesh
    corners = mesh.p[:, mesh.t[list(VTK_HEX_ORDER)]]  # (3, 8, n_elements)
    beta = 2 * np.pi / disk.n_blades
    tree = cKDTree(disk.nodes)
    size = float(np.max(np.linalg.norm(disk.nodes, axis=1)))
    cells = []
    for j in range(disk.n_blades):
        xyz = np.einsum("ab,bce->eca", rotation_z(j * beta), corners)  # (n_el, 8, 3)
        dist, idx = tree.query(xyz.reshape(-1, 3))
        if dist.max() > 1e-7 * size:
            warnings.warn("mode shapes: the FE mesh does not match the disk's points "
                          f"(off by {dist.max():.3g} m); the annulus is written as points",
                          BladeshaftWarning, stacklevel=2)
            return vertices
        cells.append(idx.reshape(-1, 8))
    cells = np.concatenate(cells)
    used, local = np.unique(cells, return_inverse=True)
    return AnnulusMesh(point_index=used, cell_type="hexahedron",
                       cells=local.reshape(cells.shape))


def shaft_line(shaft: Shaft, disk_radius_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Points of the shaft line and the map from the hub coordinates to their displacement.

    Parameters
    ----------
    shaft : Shaft
    disk_radius_m : float
        Sets the length of the stub drawn for a matrix or rigid support.

    Returns
    -------
    points : (S, 3) array
        On the axis, from ``z = -length`` (the clamp) to the hub at ``z = 0``.
    hub_map : (S, 3, 4) array
        Displacement of each point per unit ``u, v, phi_x, phi_y`` (module docstring);
        zero for a rigid shaft.
    """
    if shaft.kind == "cantilever":
        length = float(shaft.length_m)
        xi = np.linspace(0.0, 1.0, SHAFT_POINTS)
        h_w = 3 * xi**2 - 2 * xi**3  # tip deflection
        h_t = length * (xi**3 - xi**2)  # tip slope
        z = -length + length * xi
        hub_map = np.zeros((xi.size, 3, 4))
        hub_map[:, 0, 0] = h_w
        hub_map[:, 0, 3] = h_t  # du/dz = phi_y
        hub_map[:, 1, 1] = h_w
        hub_map[:, 1, 2] = -h_t  # dv/dz = -phi_x
    else:
        z = np.linspace(-disk_radius_m / 3.0, 0.0, 5)
        hub_map = np.zeros((z.size, 3, 4))
        if not shaft.is_rigid:  # rigid body of the station: s + theta x (0, 0, z)
            hub_map[:, 0, 0] = 1.0
            hub_map[:, 1, 1] = 1.0
            hub_map[:, 0, 3] = z
            hub_map[:, 1, 2] = -z
    points = np.stack([np.zeros_like(z), np.zeros_like(z), z], axis=1)
    return points, hub_map


def mode_displacement(disk: BladedDisk, shaft: Shaft, coordinates, x: np.ndarray,
                      mesh: AnnulusMesh) -> tuple[np.ndarray, np.ndarray]:
    """Unscaled complex displacement of the written points: annulus, then shaft line.

    Returns
    -------
    points : (Q + S, 3) array
    displacement : (Q + S, 3) complex array
        ``disk.fields @ x`` on the annulus points, the shaft line's map on the hub part.
    """
    x = np.asarray(x)
    has_hub = tuple(coordinates[:4]) == HUB_DOFS
    fields = disk.fields[mesh.point_index]
    if not has_hub:
        fields = fields[:, :, 4:]
    disk_part = fields @ x
    radius = float(np.max(np.hypot(disk.nodes[:, 0], disk.nodes[:, 1])))
    line_points, hub_map = shaft_line(shaft, radius)
    hub_x = x[:4] if has_hub else np.zeros(4)
    points = np.concatenate([disk.nodes[mesh.point_index], line_points])
    return points, np.concatenate([disk_part, hub_map @ hub_x])


def _display_factor(displacement: np.ndarray, size: float) -> complex:
    """The display factor ``c = s exp(i phase)`` of a mode.

    The largest ``|A_p|`` becomes ``DISPLAY_FRACTION * size``, and the phase maximizes
    ``||Re(c A)||`` (the phase-0 frame is the largest deflection).
    """
    phase = -0.5 * np.angle(np.sum(displacement**2))
    largest = float(np.max(np.linalg.norm(displacement, axis=1)))
    scale = DISPLAY_FRACTION * size / largest if largest > 0 else 1.0
    return scale * np.exp(1j * phase)


def _mode_info(sweep, k: int, j: int, mode: int, factor: complex):
    """``(frequency_hz, label, info, stem)`` of curve ``j`` at speed ``k``.

    ``info``: the mode's numbers written beside its shape; ``stem``: its files' names.
    """
    frequency = float(sweep.frequency_hz[k, j])
    label = str(sweep.label[k, j])
    info = {"mode": mode, "speed_rad_s": sweep.speed_rad_s[k],
            "frequency_hz": frequency, "growth_rate_1_s": sweep.growth_rate_1_s[k, j],
            "forward_fraction": sweep.forward_fraction[k, j],
            "amplitude_scale": abs(factor), "phase_rad": np.angle(factor)}
    stem = f"{float(sweep.speed_rad_s[k]):g}rad_s_mode{mode:02d}_{_slug(label)}"
    return frequency, label, info, stem


def _slug(label: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", label).strip("_")


def _write_vtu(path: Path, mesh, field_data: dict[str, float]) -> None:
    """``meshio.write`` as VTU, then the field data (which meshio's VTU writer drops).

    Each value becomes a one-tuple ASCII ``Float64`` array of the grid's ``FieldData``,
    which ParaView shows and ``meshio.read`` reads back.
    """
    import meshio

    meshio.write(path, mesh, file_format="vtu")
    arrays = "".join(f'<DataArray type="Float64" Name={quoteattr(name)} NumberOfTuples="1" '
                     f'format="ascii">{float(value)!r}</DataArray>\n'
                     for name, value in field_data.items())
    text = path.read_text(encoding="utf-8")
    head, sep, tail = text.partition("<UnstructuredGrid>\n")
    if not sep:
        raise RuntimeError(f"{path}: no <UnstructuredGrid> element written by meshio")
    path.write_text(f"{head}{sep}<FieldData>\n{arrays}</FieldData>\n{tail}", encoding="utf-8")


def _animation(folder: Path, stem: str, points, cells, cell_data, amplitude, frequency: float,
               frames: int, info: dict, written: list) -> list[tuple[float, str]]:
    """One period of the mode as ``frames`` VTU files and their PVD.

    None at rest or for ``frames = 0``. Returns ``(time, file name)`` of each frame; the
    paths are appended to ``written``.
    """
    import meshio

    frame_files = []
    if not (frames and frequency > 0):
        return frame_files
    for f in range(frames):
        t = f / (frames * frequency)
        shape = (amplitude * np.exp(2j * np.pi * f / frames)).real
        frame = meshio.Mesh(points, cells, point_data={"displacement": shape},
                            cell_data=cell_data)
        name = f"{stem}_{f:03d}.vtu"
        _write_vtu(folder / name, frame, {**info, "time_s": t})
        written.append(folder / name)
        frame_files.append((t, name))
    _pvd(folder / f"{stem}.pvd", frame_files)
    written.append(folder / f"{stem}.pvd")
    return frame_files


def _write_index(folder: Path, rows: list[dict], written: list) -> None:
    """``index.csv``: one row per mode shape written."""
    with open(folder / "index.csv", "w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    written.append(folder / "index.csv")


def _pvd(path: Path, frames: list[tuple[float, str]]) -> None:
    rows = "\n".join(f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}/>'
                     for t, f in frames)
    path.write_text('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1" '
                    f'byte_order="LittleEndian">\n  <Collection>\n{rows}\n  </Collection>\n'
                    "</VTKFile>\n", encoding="utf-8")


def write_mode_shapes(out_dir: str | Path, result: AnalysisResult, *,
                      progress: Callable[[int, int], None] | None = None) -> list[Path]:
    """Write the ``[mode_shapes]`` of an analysis into ``out_dir/mode_shapes/``.

    Parameters
    ----------
    out_dir : str or Path
        The output folder (the sub-folder is created).
    result : AnalysisResult
        Its ``spec.mode_shapes`` says which speeds, curves and frames; the modes are those
        of its Campbell sweep.
    progress : callable, optional
        ``progress(done, total)`` after each mode.

    Returns
    -------
    list of Path
        Every file written.
    """
    import meshio

    from ..model.spools import CoupledRotor

    spec, sweep = result.spec, result.campbell
    request = spec.mode_shapes
    if isinstance(spec.rotor, CoupledRotor):
        return _write_spool_mode_shapes(Path(out_dir), result, progress)
    disk, shaft = spec.rotor.disk, spec.rotor.shaft
    folder = Path(out_dir) / MODE_SHAPES_FOLDER
    folder.mkdir(exist_ok=True)
    mesh = annulus_mesh(disk, spec.fe_params)
    radius = float(np.max(np.hypot(disk.nodes[:, 0], disk.nodes[:, 1])))
    size = max(radius, float(shaft.length_m or 0.0))
    n_disk = mesh.point_index.size
    written, rows = [], []
    total = len(request.speeds_rad_s) * len(request.modes)
    for speed in request.speeds_rad_s:
        k = int(np.argmin(np.abs(sweep.speed_rad_s - speed)))
        for mode in request.modes:
            j = mode - 1
            points, raw = mode_displacement(disk, shaft, sweep.coordinates,
                                            sweep.vectors[k, :, j], mesh)
            factor = _display_factor(raw, size)
            amplitude = factor * raw
            n_line = points.shape[0] - n_disk
            cells = [(mesh.cell_type, mesh.cells),
                     ("line", n_disk + np.stack([np.arange(n_line - 1),
                                                 np.arange(1, n_line)], axis=1))]
            part = [np.zeros(len(mesh.cells), dtype=np.int32),
                    np.ones(n_line - 1, dtype=np.int32)]
            frequency, label, info, stem = _mode_info(sweep, k, j, mode, factor)
            index = np.concatenate([mesh.point_index, np.full(n_line, -1)]).astype(np.int64)
            complex_mode = meshio.Mesh(
                points, cells,
                point_data={"displacement": amplitude.real, "displacement_real": amplitude.real,
                            "displacement_imag": amplitude.imag,
                            "amplitude": np.linalg.norm(amplitude, axis=1),
                            "disk_point_index": index},
                cell_data={"part": part})
            path = folder / f"{stem}.vtu"
            _write_vtu(path, complex_mode, {**info, "time_s": 0.0})
            written.append(path)
            frame_files = _animation(folder, stem, points, cells, {"part": part}, amplitude,
                                     frequency, request.frames, info, written)
            rows.append({"speed_rad_s": float(sweep.speed_rad_s[k]), "mode": mode,
                         "frequency_hz": frequency, "whirl": str(sweep.whirl[k, j]),
                         "label": label, "vtu": f"{stem}.vtu",
                         "pvd": f"{stem}.pvd" if frame_files else "",
                         "frames": len(frame_files), "amplitude_scale": abs(factor),
                         "phase_rad": float(np.angle(factor))})
            if progress is not None:
                progress(len(rows), total)
    _write_index(folder, rows, written)
    return written


def _line_scale(lines, sweep, k: int, j: int, station, raw) -> complex:
    """The factor of the lines on the mode's own (unit mass norm) eigenvector.

    The lines are scaled to their largest translation 1; dividing by this factor gives
    them the eigenvector's scale, so ``amplitude_scale`` keeps its one meaning.
    """
    x = sweep.vectors[k, :, j]
    index = {n: i for i, n in enumerate(sweep.coordinates)}
    best, start = (0.0, 1.0 + 0j), 0
    for line, at in zip(lines, station, strict=True):
        for p in np.flatnonzero(at >= 0):
            for d, dof in enumerate(("u", "v")):
                i = index.get(f"{line.shaft}.{dof}_{at[p]}")
                if i is not None and abs(x[i]) > best[0]:
                    best = (abs(x[i]), raw[start + p, d] / x[i])
        start += at.size
    return best[1]


def _write_spool_mode_shapes(out_dir: Path, result: AnalysisResult, progress) -> list[Path]:
    """Several shafts: each mode's station lines, one polyline per shaft (module docstring).

    The points are each drawn shaft's line samples on the axis (``x = y = 0``, ``z`` its
    own); ``displacement`` is ``(u, v, 0)`` of the coupled eigenvector mapped onto the
    stations (:func:`bladeshaft.shapes.coupled_shaft_line_shapes`, condensed stations
    recovered), every shaft of a mode under the one factor ``c`` on the eigenvector
    (their shares kept; the largest ``|A|`` 10 % of the longest shaft's span); point
    data ``shaft_index`` (the shaft's place among the spools) and ``station`` (-1 between
    stations), cell data ``part`` (1, shaft) and ``shaft_index``.
    """
    import meshio

    from ..shapes import coupled_shaft_line_shapes

    spec, sweep = result.spec, result.campbell
    request, coupled = spec.mode_shapes, spec.rotor
    options = {k: v for k, v in spec.analysis.assembly_options.items() if k != "frame"}
    folder = out_dir / MODE_SHAPES_FOLDER
    folder.mkdir(exist_ok=True)
    order = {name: i for i, name in enumerate(coupled.names)}
    written, rows = [], []
    total = len(request.speeds_rad_s) * len(request.modes)
    for speed in request.speeds_rad_s:
        k = int(np.argmin(np.abs(sweep.speed_rad_s - speed)))
        for mode in request.modes:
            lines = coupled_shaft_line_shapes(coupled, sweep, k, [mode],
                                              shaft=request.shaft, **options)
            points, raw, shaft_index, station, cells = [], [], [], [], []
            start = 0
            for line in lines:
                n = line.z_m.size
                points.append(np.column_stack([np.zeros(n), np.zeros(n), line.z_m]))
                raw.append(np.column_stack([line.u, line.v, np.zeros(n, dtype=complex)]))
                shaft_index.append(np.full(n, order[line.shaft], dtype=np.int64))
                at = np.full(n, -1, dtype=np.int64)
                for i, z in enumerate(line.station_z_m):
                    at[int(np.argmin(np.abs(line.z_m - z)))] = i
                station.append(at)
                cells.append(start + np.stack([np.arange(n - 1), np.arange(1, n)], axis=1))
                start += n
            points, raw = np.concatenate(points), np.concatenate(raw)
            raw = raw / _line_scale(lines, sweep, k, mode - 1, station, raw)
            size = max(float(np.ptp(points[:, 2])), 1e-300)
            factor = _display_factor(raw, size)
            amplitude = factor * raw
            cell_shaft = np.concatenate([np.full(len(c), order[line.shaft], dtype=np.int32)
                                         for c, line in zip(cells, lines, strict=True)])
            mesh_cells = [("line", np.concatenate(cells))]
            cell_data = {"part": [np.ones(len(cell_shaft), dtype=np.int32)],
                         "shaft_index": [cell_shaft]}
            j = mode - 1
            frequency, label, info, stem = _mode_info(sweep, k, j, mode, factor)
            complex_mode = meshio.Mesh(
                points, mesh_cells,
                point_data={"displacement": amplitude.real, "displacement_real": amplitude.real,
                            "displacement_imag": amplitude.imag,
                            "amplitude": np.linalg.norm(amplitude, axis=1),
                            "shaft_index": np.concatenate(shaft_index),
                            "station": np.concatenate(station)},
                cell_data=cell_data)
            path = folder / f"{stem}.vtu"
            _write_vtu(path, complex_mode, {**info, "time_s": 0.0})
            written.append(path)
            frame_files = _animation(folder, stem, points, mesh_cells, cell_data, amplitude,
                                     frequency, request.frames, info, written)
            rows.append({"speed_rad_s": float(sweep.speed_rad_s[k]), "mode": mode,
                         "frequency_hz": frequency, "whirl": str(sweep.whirl[k, j]),
                         "label": label, "vtu": f"{stem}.vtu",
                         "pvd": f"{stem}.pvd" if frame_files else "",
                         "frames": len(frame_files), "amplitude_scale": abs(factor),
                         "phase_rad": float(np.angle(factor)),
                         "shafts": " ".join(line.shaft for line in lines)})
            if progress is not None:
                progress(len(rows), total)
    _write_index(folder, rows, written)
    return written

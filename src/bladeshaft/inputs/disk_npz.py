"""The ``disk.npz`` format (a contract): the modal model of a bladed disk, SI units.

Keys
----
n_blades : int
    Number of sectors N >= 3.
nodes : (P, 3) float
    Point positions in the disk frame [m], z from the hub attachment point.
mass : (P,) float
    Lumped point masses [kg].
frequency_hz : (b,) float
    Hub-fixed, nonrotating ND = 1 frequencies [Hz].
modes : (b, 2, P, 3) float
    Cos and sin member of each pair, disk-frame Cartesian components, any normalization.
geometric_stiffness : (2b, 2b) float, optional
    Modal geometric stiffness per Omega^2, order c1, s1, c2, s2, ..., on the modes as given.
radial_strips, tangential_strips : (S, L) int, optional
    Strip point indexes root to tip, padded with -1.
radial_strip_mass, tangential_strip_mass : (S, L) float, optional
    Mass [kg] each strip point carries in the strip method (a coarse strip standing for a
    band of points); default the point's ``mass``.
mass_matrix_data, mass_matrix_indices, mass_matrix_indptr : optional
    CSR arrays of the (P, P) consistent scalar mass matrix [kg].
nd0_frequency_hz : (b0,) float, optional
    Hub-fixed, nonrotating ND = 0 frequencies [Hz] (single modes), for the torsional/axial
    model (:func:`load_disk_nd0`); the lateral model ignores them.
nd0_modes : (b0, P, 3) float, optional (with ``nd0_frequency_hz``)
    The ND = 0 mode shapes, disk-frame Cartesian components, any normalization.
nd0_geometric_stiffness : (b0, b0) float, optional
    Their geometric stiffness per Omega^2, on the modes as given.

Loading never unpickles, reads the array headers before inflating anything
(:func:`bladeshaft._npz.read_npz`) and checks the sparse structure fully before any
arithmetic touches it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.sparse as sp

from .._npz import read_npz, write_npz_atomic
from .._validate import as_array, as_int
from ..disk_nd0 import ZeroNodalDiameterModes
from ..errors import ModelError
from ..model import BladedDisk

REQUIRED = ("n_blades", "nodes", "mass", "frequency_hz", "modes")
ND0 = ("nd0_frequency_hz", "nd0_modes", "nd0_geometric_stiffness")
OPTIONAL = ("geometric_stiffness", "radial_strips", "tangential_strips", "radial_strip_mass",
            "tangential_strip_mass") + ND0
CSR = ("mass_matrix_data", "mass_matrix_indices", "mass_matrix_indptr")


def load_disk_npz(path: str | Path, **disk_options) -> BladedDisk:
    """Read a ``disk.npz`` file into a validated :class:`BladedDisk`.

    ``disk_options`` (``damping_ratio``, ``cyclic_tolerance``) pass to the constructor.
    """
    path = Path(path)
    if not path.exists():
        raise ModelError(f"disk modes file not found: {path}")
    return disk_from_arrays(read_npz(path), source=str(path), **disk_options)


def csr_mass_matrix(data, indices, indptr, n_points: int, *, source: str) -> sp.csr_array:
    """A ``P x P`` CSR matrix from its three arrays, its structure checked entry by entry.

    scipy trusts CSR arrays it is given: an index outside the matrix reads or writes out of
    bounds in compiled code. Every index, pointer and length is checked here first.
    """
    name = f"{source}: mass_matrix"
    indptr = as_array(indptr, name=f"{name}_indptr", shape=(n_points + 1,), dtype=np.int64)
    indices = as_array(indices, name=f"{name}_indices", shape=(None,), dtype=np.int64)
    data = as_array(data, name=f"{name}_data", shape=(indices.size,))
    if indptr[0] != 0 or np.any(np.diff(indptr) < 0) or indptr[-1] != indices.size:
        raise ModelError(f"{name}_indptr must start at 0, never decrease and end at the "
                         f"number of stored entries ({indices.size})")
    if indices.size and (indices.min() < 0 or indices.max() >= n_points):
        raise ModelError(f"{name}_indices must be point indexes 0 ... {n_points - 1}")
    return sp.csr_array((data.copy(), indices.copy(), indptr.copy()),
                        shape=(n_points, n_points))


def disk_from_arrays(arrays: dict, *, source: str = "disk", **disk_options) -> BladedDisk:
    """A validated :class:`BladedDisk` from a dict in the ``disk.npz`` schema."""
    path = source  # named in every message
    missing = [k for k in REQUIRED if k not in arrays]
    if missing:
        raise ModelError(f"{path}: missing required array(s) {missing}; a disk file holds "
                         f"{list(REQUIRED)} and optionally {list(OPTIONAL + CSR)}")
    unknown = sorted(set(arrays) - set(REQUIRED + OPTIONAL + CSR))
    if unknown:
        raise ModelError(f"{path}: unknown array(s) {unknown}; allowed: "
                         f"{list(REQUIRED + OPTIONAL + CSR)}")
    n_blades = np.asarray(arrays["n_blades"])
    if n_blades.shape != ():
        raise ModelError(f"{path}: n_blades must be a scalar integer; got shape "
                         f"{n_blades.shape}")
    n_blades = as_int(n_blades[()], name=f"{path}: n_blades")
    mass_matrix = None
    present = [k for k in CSR if k in arrays]
    if present and len(present) != len(CSR):
        raise ModelError(f"{path}: the consistent mass matrix needs all of {list(CSR)}")
    if present:
        nodes = np.shape(arrays["nodes"])
        n_points = nodes[0] if len(nodes) == 2 else 0
        mass_matrix = csr_mass_matrix(*(arrays[k] for k in CSR), n_points, source=path)
    return BladedDisk(
        n_blades=n_blades,
        nodes=arrays["nodes"],
        mass=arrays["mass"],
        frequency_hz=arrays["frequency_hz"],
        modes=arrays["modes"],
        geometric_stiffness=arrays.get("geometric_stiffness"),
        radial_strips=arrays.get("radial_strips"),
        tangential_strips=arrays.get("tangential_strips"),
        radial_strip_mass=arrays.get("radial_strip_mass"),
        tangential_strip_mass=arrays.get("tangential_strip_mass"),
        mass_matrix=mass_matrix,
        **disk_options,
    )


def save_disk_npz(path: str | Path, data: dict, *, overwrite: bool = False) -> Path:
    """Write a dict in the ``disk.npz`` schema (plain arrays, no pickles).

    A ``mass_matrix`` entry (scipy sparse) is stored as its CSR arrays.
    """
    path = Path(path)
    if path.exists() and not overwrite:
        raise FileExistsError(f"{path} exists; pass overwrite=True to replace it")
    out = {k: np.asarray(v) for k, v in data.items() if k != "mass_matrix"}
    if data.get("mass_matrix") is not None:
        csr = sp.csr_array(data["mass_matrix"])
        out.update(zip(CSR, (csr.data, csr.indices, csr.indptr), strict=True))
    unknown = sorted(set(out) - set(REQUIRED + OPTIONAL + CSR))
    if unknown:
        raise ModelError(f"unknown disk array(s) {unknown}")
    return write_npz_atomic(path, out)


def nd0_from_arrays(arrays: dict, *, source: str = "disk") -> ZeroNodalDiameterModes:
    """The ND = 0 set of a dict in the ``disk.npz`` schema, normalized to unit modal mass.

    With the ``mass_matrix_*`` arrays (an FE disk: the generator's, the ANSYS importer's)
    the modes are normalized against, and the set's integrals taken with, that consistent
    mass, as the file's ND = 1 pairs are.

    Raises
    ------
    ModelError
        When the set is absent or incomplete, its shapes do not match the points, or a mode
        has no mass.
    """
    if "nd0_frequency_hz" not in arrays and "nd0_modes" not in arrays:
        raise ModelError(f"{source}: no ND = 0 set (nd0_frequency_hz, nd0_modes); the "
                         "torsional/axial model needs the disk's ND = 0 modes")
    missing = [k for k in ND0[:2] if k not in arrays]
    if missing:
        raise ModelError(f"{source}: the ND = 0 set needs both nd0_frequency_hz and nd0_modes; "
                         f"missing {missing}")
    nodes = as_array(arrays["nodes"], name=f"{source}: nodes", shape=(None, 3))
    p = nodes.shape[0]
    mass = as_array(arrays["mass"], name=f"{source}: mass", shape=(p,), nonnegative=True)
    freqs = as_array(arrays["nd0_frequency_hz"], name=f"{source}: nd0_frequency_hz",
                     shape=(None,), nonnegative=True)
    b = freqs.size
    modes = as_array(arrays["nd0_modes"], name=f"{source}: nd0_modes", shape=(b, p, 3))
    mass_matrix = None
    present = [k for k in CSR if k in arrays]
    if present and len(present) != len(CSR):
        raise ModelError(f"{source}: the consistent mass matrix needs all of {list(CSR)}")
    if present:
        mass_matrix = csr_mass_matrix(*(arrays[k] for k in CSR), p, source=source)
        norms = np.einsum("npi,npi->n", modes,
                          (mass_matrix @ modes.transpose(1, 0, 2).reshape(p, -1))
                          .reshape(p, b, 3).transpose(1, 0, 2))
    else:
        norms = np.einsum("p,npi,npi->n", mass, modes, modes)
    if np.any(norms <= 0):
        bad = int(np.flatnonzero(norms <= 0)[0])
        raise ModelError(f"{source}: nd0_modes[{bad}] has no modal mass (zero on every "
                         "point with mass)")
    scale = 1.0 / np.sqrt(norms)
    geo = arrays.get("nd0_geometric_stiffness")
    if geo is not None:
        geo = as_array(geo, name=f"{source}: nd0_geometric_stiffness", shape=(b, b))
        geo = geo * np.outer(scale, scale)
    shapes = np.moveaxis(modes * scale[:, None, None], 0, -1)      # (P, 3, b)
    return ZeroNodalDiameterModes(nodes, mass, shapes, freqs, geo, mass_matrix)


def load_disk_nd0(path: str | Path) -> ZeroNodalDiameterModes:
    """Read the ND = 0 set of a ``disk.npz`` file (:func:`nd0_from_arrays`).

    For ``MountedDisk(station, load_disk_npz(path), nd0=load_disk_nd0(path))``.
    """
    path = Path(path)
    if not path.exists():
        raise ModelError(f"disk modes file not found: {path}")
    return nd0_from_arrays(read_npz(path), source=str(path))


def nd0_arrays(nd0: ZeroNodalDiameterModes) -> dict:
    """The ``nd0_*`` arrays of a set, to add to a ``disk.npz`` dict before saving."""
    out = {"nd0_frequency_hz": np.array(nd0.frequencies_hz),
           "nd0_modes": np.moveaxis(np.array(nd0.modes), -1, 0)}
    if nd0.geometric is not None:
        out["nd0_geometric_stiffness"] = np.array(nd0.geometric)
    return out

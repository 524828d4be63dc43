"""Built-in finite-element model of a cyclic-symmetric bladed disk (scikit-fem).

Modules: :mod:`~bladeshaft.fe.geometry` (parameters, sector mesh),
:mod:`~bladeshaft.fe.elasticity` (forms, DOF ordering), :mod:`~bladeshaft.fe.cyclic`
(sector solve, full-annulus expansion), :mod:`~bladeshaft.fe.prestress` (centrifugal
geometric stiffness), :mod:`~bladeshaft.fe.disk` (the core's modal input),
:mod:`~bladeshaft.fe.interference` (rotating-frame frequencies per nodal diameter),
:mod:`~bladeshaft.fe.generated` (the model file's generated disk: size check and build in
one call).
"""

from .disk import build_disk, build_nd0, nodal_diameter_frequencies, strip_breakdowns
from .generated import check_sector_size, generate_disk, sector_dofs
from .geometry import (
    TITANIUM_TI6AL4V,
    BladedDiskParams,
    BladeGeometry,
    DiskGeometry,
    Material,
    MeshResolution,
    sector_mesh,
)
from .interference import InterferenceDiagram, nodal_diameter_campbell

__all__ = [
    "build_disk",
    "build_nd0",
    "generate_disk",
    "check_sector_size",
    "sector_dofs",
    "strip_breakdowns",
    "nodal_diameter_frequencies",
    "nodal_diameter_campbell",
    "InterferenceDiagram",
    "BladedDiskParams",
    "BladeGeometry",
    "DiskGeometry",
    "Material",
    "MeshResolution",
    "TITANIUM_TI6AL4V",
    "sector_mesh",
]

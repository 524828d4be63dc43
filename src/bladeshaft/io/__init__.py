"""File formats: the model file (TOML, NPZ disk data) and results (JSON, CSV, netCDF, VTU)."""

from .disk_npz import load_disk_npz, save_disk_npz
from .model_file import (
    Analysis,
    ConvergenceSpec,
    InterferenceSpec,
    ModelFile,
    ModeShapesSpec,
    StiffnessSweepSpec,
    load_model,
    model_from_mapping,
)
from .results import results_document, sweep_dict, write_analysis, write_results

__all__ = [
    "Analysis",
    "ConvergenceSpec",
    "InterferenceSpec",
    "ModelFile",
    "ModeShapesSpec",
    "StiffnessSweepSpec",
    "load_disk_npz",
    "load_model",
    "model_from_mapping",
    "results_document",
    "save_disk_npz",
    "sweep_dict",
    "write_analysis",
    "write_results",
]

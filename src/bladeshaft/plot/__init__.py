"""Every figure of bladeshaft; the only package that imports matplotlib.

Each function takes ``ax=`` (a new figure when ``None``), labels its axes with quantity
and unit, rejects unknown keywords (``TypeError``, Python's own) and returns the axes.

What tells curves apart (:mod:`bladeshaft.styles`): each tracked curve has its own colour,
forward-whirl stretches solid, backward dashed (no (colour, line style) pair repeats in a
figure), and a legend entry ``"3: disk 1 FW"`` naming what it is
(:mod:`bladeshaft.character`); uncoupled curves are thin grey, dotted (flexible disk on a
rigid shaft) or dash-dot (rigid disk on the flexible shaft); engine-order lines thin black,
labelled ``kEO``; unstable stretches (growth beyond the solve's error bound) overdrawn
thick red. Legends sit outside the axes, to the right. Speed axes carry a second axis in
rpm on top. ``max_frequency_hz`` caps the frequency axis (curves wholly above it are left
out of the figure and its legend, never out of the data files).

Modules: :mod:`~bladeshaft.plot.campbell` (modes against a parameter),
:mod:`~bladeshaft.plot.response` (forced response), :mod:`~bladeshaft.plot.rotor` (shaft
lines), :mod:`~bladeshaft.plot.convergence` (convergence and studies),
:mod:`~bladeshaft.plot.figures` (the main job's figure set) and ``_common``.
"""

from .campbell import (
    campbell_diagram,
    critical_speed_diagram,
    critical_speed_map_diagram,
    eigenvalue_diagram,
    interference_diagram,
    stability_diagram,
    stiffness_case_diagram,
    stiffness_diagram,
    torsional_axial_campbell_diagram,
)
from .convergence import convergence_diagram, strip_convergence_diagram, study_summary_diagram
from .figures import (
    BackgroundFigures,
    figure_names,
    main_job_figures,
    response_figure_names,
    response_figures,
    save_main_job_figures,
)
from .response import (
    blade_amplitude_diagram,
    blade_stress_diagram,
    bode_diagram,
    crossing_diagram,
    frf_diagram,
    orbit_diagram,
    polar_diagram,
)
from .rotor import shaft_line_diagram, shaft_line_envelope

__all__ = [
    "campbell_diagram",
    "stiffness_diagram",
    "convergence_diagram",
    "interference_diagram",
    "strip_convergence_diagram",
    "stiffness_case_diagram",
    "critical_speed_map_diagram",
    "critical_speed_diagram",
    "eigenvalue_diagram",
    "shaft_line_diagram",
    "shaft_line_envelope",
    "bode_diagram",
    "polar_diagram",
    "orbit_diagram",
    "blade_amplitude_diagram",
    "crossing_diagram",
    "frf_diagram",
    "response_figures",
    "response_figure_names",
    "main_job_figures",
    "save_main_job_figures",
    "BackgroundFigures",
    "figure_names",
    "stability_diagram",
    "study_summary_diagram",
    "blade_stress_diagram",
    "torsional_axial_campbell_diagram",
]

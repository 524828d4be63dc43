"""Regenerate the figures the README shows (``docs/*.png``) from the shipped examples.

    python docs/make_figures.py            # from the repository root; about a minute

Each figure is the one ``bladeshaft analyze`` writes for an example (the E3-like fan, the
two-stage rotor, the two-spool engine, the drive train's torsional/axial family and its
torque responses), the study summary of the README's grid on the lumped fan (``bladeshaft
study``, two local Dask workers) or one of the README's Python snippets, saved with PNG
optimization (the pixels of the run's file, a smaller file). FE disks are cached in the
user cache folder as by any run.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"

# docs file -> (example, the file its main job writes)
FROM_RUNS = {
    "e3_fan_stiffness_400rad_s_b4.png": ("e3_fan", "stiffness_400rad_s_b4.png"),
    "e3_fan_convergence_modes.png": ("e3_fan", "convergence_modes.png"),
    "e3_fan_convergence_strips.png": ("e3_fan", "convergence_strips.png"),
    "e3_fan_interference_400rad_s.png": ("e3_fan", "interference_400rad_s.png"),
    "two_stage_campbell.png": ("two_stage", "campbell.png"),
    "two_stage_critical_speed_map.png": ("two_stage", "critical_speed_map.png"),
    "two_stage_shaft_line_2.png": ("two_stage", "shaft_line_2.png"),
    "two_stage_unbalance_bode.png": ("two_stage", "response_unbalance_bode.png"),
    "two_stage_unbalance_polar.png": ("two_stage", "response_unbalance_polar.png"),
    "two_stage_unbalance_orbits.png": ("two_stage", "response_unbalance_orbits.png"),
    "two_stage_blades_2x.png": ("two_stage", "response_order_2_blades.png"),
    "two_stage_stress_2x.png": ("two_stage", "response_order_2_stress.png"),
    "two_stage_crossings.png": ("two_stage", "crossings.png"),
    "two_stage_frf.png": ("two_stage", "frf.png"),
    "two_spool_campbell.png": ("two_spool", "campbell.png"),
    "two_spool_unbalance.png": ("two_spool", "spool_response.png"),
    "drive_train_torsional_campbell.png": ("drive_train", "torsional_axial_campbell.png"),
    "drive_train_campbell_all.png": ("drive_train", "campbell_all.png"),
    "drive_train_response_100_hz.png": ("drive_train", "torsional_axial_response_100_hz.png"),
    "drive_train_response_2x.png": ("drive_train", "torsional_axial_response_2x.png"),
}
STUDY = "lumped_fan_study_summary.png"
STABILITY = "two_stage_stability.png"
# the README's whole-rotor snippet: its axes by variable name
FROM_SNIPPET = {"rotor_critical_speeds.png": "damping", "rotor_modes_400rad_s.png": "modes"}
FIGURES = (*FROM_RUNS, STUDY, STABILITY, *FROM_SNIPPET)
"""Every docs figure this script makes (``tests/test_docs.py`` checks the README's)."""


def readme_block(after: str, language: str) -> str:
    """The first ``language`` code block of the README after the text ``after``."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.search(rf"```{language}\n(.*?)```", text[text.index(after):], re.S).group(1)


def _run_snippet(code: str) -> dict:
    """Run a README snippet from the repository root; its variables."""
    namespace: dict = {}
    here = Path.cwd()
    try:
        os.chdir(ROOT)
        exec(compile(code, "README.md", "exec"), namespace)
    finally:
        os.chdir(here)
    return namespace


def _save(source: Path, name: str) -> None:
    from PIL import Image

    Image.open(source).save(DOCS / name, optimize=True)
    print(f"docs/{name}")


def main() -> int:
    """Run the examples, the study and the snippet; write every figure of :data:`FIGURES`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bladeshaft.cli import main as cli

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for example in sorted({e for e, _ in FROM_RUNS.values()}):
            out = tmp / example
            if cli(["analyze", str(ROOT / "examples" / example / "model.toml"),
                    "--out", str(out), "--quiet"]) != 0:
                return 1
            for name, (e, produced) in FROM_RUNS.items():
                if e == example:
                    _save(out / produced, name)
        # the README's study grid, on a copy of the lumped fan
        for name in ("model.toml", "disk.npz"):
            shutil.copy(ROOT / "examples" / "lumped_fan" / name, tmp / name)
        (tmp / "study.toml").write_text(readme_block("## Parameter studies", "toml"))
        if cli(["study", str(tmp / "study.toml"), "--out", str(tmp / "study"),
                "--workers", "2"]) != 0:
            return 1
        _save(tmp / "study" / "study_summary.png", STUDY)
        # the README's snippets as written, their figures saved
        stability = _run_snippet(readme_block("stability_screening(rotor", "python"))
        snippet = _run_snippet(readme_block("\nFrom Python:", "python"))
        for name, ax in ((STABILITY, stability["ax"]),
                         *((n, snippet[v]) for n, v in FROM_SNIPPET.items())):
            ax.figure.savefig(tmp / name, dpi=130)
            plt.close(ax.figure)
            _save(tmp / name, name)
    return 0


if __name__ == "__main__":
    sys.exit(main())

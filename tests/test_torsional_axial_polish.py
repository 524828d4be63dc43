"""Polish of the torsional/axial main job (issue 18): ``bladeshaft check`` lists the axial
forces and torques; ``analysis.n_modes`` checked against the order of the family it
reports; the report's table of the torque/thrust response peaks; the response speeds
where the family is unstable flagged.

References: the loads as the model file writes them; the family's order counted by hand
(two coordinates per station plus the ND = 0 modes); the peaks of the report against
``results.json``'s arrays; a two-inertia train with a negative coupling damping whose
growth rate is the closed form ``-c / (2 j)`` (sign: unstable everywhere).
"""

import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

from bladeshaft.analysis import model_summary_lines
from bladeshaft.errors import ModelError
from bladeshaft.inputs import load_model, model_from_mapping

EXAMPLE = Path(__file__).parents[1] / "examples" / "drive_train"


def _example(tmp_path, **analysis):
    """The drive-train example's file with ``[analysis]`` keys replaced (disk.npz beside)."""
    text = (EXAMPLE / "model.toml").read_text()
    for key, value in analysis.items():
        text, n = re.subn(rf"(?m)^{key} = .*$", f"{key} = {value}", text)
        if not n:
            text = text.replace("[analysis]\n", f"[analysis]\n{key} = {value}\n")
    (tmp_path / "model.toml").write_text(text)
    (tmp_path / "disk.npz").write_bytes((EXAMPLE / "disk.npz").read_bytes())
    return tmp_path / "model.toml"


def test_check_lists_the_torques_and_the_fixed_frequencies():
    spec = load_model(EXAMPLE / "model.toml")
    lines = model_summary_lines(spec, estimate=False)
    tables = tomllib.loads((EXAMPLE / "model.toml").read_text())["harmonic_load"]
    loads = [line for line in lines if line.startswith("torsional/axial load ")]
    assert len(loads) == len(tables) == 2
    assert loads[0] == ("torsional/axial load 1: 100 Hz line, station 5, torque 300 N m, "
                        "phase 0 rad")
    assert loads[1] == "torsional/axial load 2: 2x line, station 2, torque 100 N m, phase 0 rad"
    assert any("fixed frequencies 100, 120 Hz" in line for line in lines)
    (speeds,) = [line for line in lines if line.startswith("torsional/axial response:")]
    assert speeds == ("torsional/axial response: 2 line(s) at 43 speeds from 31.4159 to "
                      "471.239 rad/s, every peak refined")


def test_check_names_an_axial_force_in_newtons(tmp_path):
    doc = {"shaft": {"kind": "beam", "positions_m": [0.0, 0.6], "outer_diameter_m": 0.05,
                     "inner_diameter_m": 0.0, "youngs_modulus_pa": 2e11,
                     "shear_modulus_pa": 8e10, "density_kg_m3": 7800.0},
           "analysis": {"speeds_rad_s": [0.0, 100.0], "motion": "torsional_axial"},
           "bearing": [{"station": 0, "kxx": 1e7, "kyy": 1e7, "kzz": 3e8,
                        "torsional_stiffness_n_m_rad": 2e5}],
           "harmonic_load": [{"station": 1, "direction": "axial", "force_n": 250.0,
                              "phase_rad": 0.5, "order": 3}]}
    spec = model_from_mapping(doc, path=tmp_path / "model.toml")
    lines = model_summary_lines(spec, estimate=False)
    assert ("torsional/axial load 1: 3x line, station 1, axial force 250 N, phase 0.5 rad"
            in lines)


# the drive train: 6 stations, none clamped, two coordinates each, and the fan's 6 ND = 0
# modes: the family's order 18; the lateral order 4 per station plus the fan's 4 ND = 1
# pairs (2 coordinates each): 32
FAMILY, LATERAL = 2 * 6 + 6, 4 * 6 + 2 * 4


def test_n_modes_of_the_torsional_axial_motion_is_checked_against_its_own_order(tmp_path):
    model = load_model(_example(tmp_path, motion='"torsional_axial"', n_modes=FAMILY))
    assert model.rotor.n_dof == LATERAL and model.analysis.n_modes == FAMILY
    # one more than the family has: refused by name, with the family's order (it used to
    # be held against the lateral order, 32, and reported all 18 curves in silence)
    with pytest.raises(ModelError, match=r"analysis.n_modes must be <= the torsional/axial "
                       rf"family's {FAMILY} modes .*; got {FAMILY + 1}"):
        load_model(_example(tmp_path, motion='"torsional_axial"', n_modes=FAMILY + 1))


def test_n_modes_of_all_is_the_lateral_order(tmp_path):
    model = load_model(_example(tmp_path, n_modes=LATERAL))
    assert model.analysis.motion == "all" and model.analysis.n_modes == LATERAL
    with pytest.raises(ModelError, match=rf"analysis.n_modes must be <= the rotor's {LATERAL} "
                       rf"modes; got {LATERAL + 1}"):
        load_model(_example(tmp_path, n_modes=LATERAL + 1))


def _two_inertias_with_torque(tmp_path, response_speeds):
    from tests.test_nd0_main_job import two_inertias

    doc = two_inertias()
    doc["harmonic_load"] = [{"station": 1, "direction": "torsion", "moment_n_m": 100.0,
                             "order": 1}]
    doc["response"] = {"speeds_rad_s": list(response_speeds), "refine": False}
    return model_from_mapping(doc, path=tmp_path / "model.toml")


@pytest.fixture(scope="module")
def destabilized(tmp_path_factory):
    """The two-inertia train's run, its family's curve 3 made to grow above 1000 rad/s.

    The growth rate less its bound is set to ``1e-3 (Omega - 1000)`` [1/s]: linear in the
    speed, so the interpolation between sweep speeds is exact and the unstable speeds are
    known by hand: every response speed above 1000 rad/s up to the sweep's top (2000).
    """
    from dataclasses import replace

    from bladeshaft.analysis import run

    response_speeds = np.r_[np.linspace(10.0, 2000.0, 21), 1000.5, 2500.0]
    result = run(_two_inertias_with_torque(tmp_path_factory.mktemp("unstable"),
                                           response_speeds))
    family = result.torsional_axial
    sweep = family.sweep
    assert not family.any_unstable  # stable as built
    growth = np.array(sweep.growth_rate_1_s)
    growth[:, 2] = sweep.growth_rate_tolerance_1_s[:, 2] + 1e-3 * (sweep.speed_rad_s - 1000.0)
    family = replace(family, sweep=replace(sweep, growth_rate_1_s=growth))
    return replace(result, torsional_axial=family), np.unique(response_speeds)


def test_unstable_response_speeds_are_where_the_family_grows(destabilized):
    result, speeds = destabilized
    (r,) = result.torsional_axial_responses
    np.testing.assert_array_equal(r.speed_rad_s, speeds)
    expected = (speeds > 1000.0) & (speeds <= 2000.0)  # 2500: beyond the sweep, not judged
    mask = result.torsional_axial.unstable_at(r.speed_rad_s)
    np.testing.assert_array_equal(mask, expected)
    assert mask[list(speeds).index(1000.5)]  # between sweep speeds: interpolated
    # at the sweep's own speeds the mask is the sweep's
    sweep = result.torsional_axial.sweep
    np.testing.assert_array_equal(result.torsional_axial.unstable_at(sweep.speed_rad_s),
                                  sweep.unstable.any(axis=1))


def test_results_json_and_the_figure_flag_the_unstable_speeds(destabilized):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_rgba

    from bladeshaft.outputs.torsional_axial_response import torsional_axial_response_summary
    from bladeshaft.plot.figures import main_job_figures
    from bladeshaft.styles import UNSTABLE_COLOUR

    result, speeds = destabilized
    (entry,) = torsional_axial_response_summary(result)
    expected = speeds[(speeds > 1000.0) & (speeds <= 2000.0)]
    assert entry["unstable_speeds_rad_s"] == list(expected)
    figures = dict(main_job_figures(result))
    ax = figures["torsional_axial_response_1x.png"]
    panels = [a for a in ax.figure.axes if a.lines]  # not the rpm axis on top
    assert len(panels) == 2  # twist, torque (span and coupling): no axial, no blades
    for a in panels:
        shades = [p for p in a.patches if p.get_facecolor()[:3] == to_rgba(UNSTABLE_COLOUR)[:3]]
        assert len(shades) == 1  # one run of flagged speeds
        x = np.array([shades[0].get_x(), shades[0].get_x() + shades[0].get_width()])
        # from midway between 910.5 and 1000.5 to midway between 2000 and 2500
        i = list(speeds).index(1000.5)
        assert np.isclose(x.min(), 0.5 * (speeds[i - 1] + speeds[i]))
        assert np.isclose(x.max(), 0.5 * (2000.0 + 2500.0))
    plt.close("all")


def test_a_stable_family_flags_no_response_speed(tmp_path):
    from bladeshaft.analysis import run
    from bladeshaft.outputs.torsional_axial_response import torsional_axial_response_summary

    result = run(_two_inertias_with_torque(tmp_path, np.linspace(10.0, 2000.0, 5)))
    (entry,) = torsional_axial_response_summary(result)
    assert entry["unstable_speeds_rad_s"] == []


def test_the_report_counts_the_unstable_response_speeds(destabilized):
    from bladeshaft.outputs.report import _torsional_axial_response_table

    result, speeds = destabilized
    html = _torsional_axial_response_table(result)
    flagged = speeds[(speeds > 1000.0) & (speeds <= 2000.0)]
    cells = re.findall(r"<td[^>]*>(.*?)</td>", html)
    assert cells[0] == "1x" and cells[1] == "station 1: 100 N m torque"
    assert cells[-1] == f"{flagged.size} ({flagged.min():.1f} to {flagged.max():.1f})"
    assert cells[8:11] == ["", "", ""]  # rigid disks: no blades

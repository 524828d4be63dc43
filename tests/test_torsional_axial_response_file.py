"""Axial forces and torques from the model file: ``[[harmonic_load]] direction = "axial" |
"torsion"`` (issue 18), the main job's step, ``torsional_axial_response.csv``,
``results.json``'s ``torsional_axial_response`` and the figure.

Reference: the closed form of a rigid disk on a bar clamped at one end, on a damped thrust
and torsional bearing at the other (one degree of freedom each: ``X = F / (k - w^2 m +
i w c)``); and the lateral model's loads unchanged when the new directions are added.
"""

import copy
import csv
import json
import math
from types import SimpleNamespace

import numpy as np
import pytest

from bladeshaft.analysis import torsional_axial_response_step
from bladeshaft.errors import ModelError
from bladeshaft.outputs.torsional_axial_response import (
    torsional_axial_response_summary,
    write_torsional_axial_response_table,
)
from bladeshaft.units import rpm
from tests.test_nd0_model_file import A, E, G, J, L, doc_of, load

M, IP, KZ, CZ, KT, CT = 40.0, 0.9, 3.0e8, 2.0e3, 2.0e5, 15.0
K_AXIAL, K_TWIST = E * A / L + KZ, G * J / L + KT


def damped_doc(**extra):
    doc = doc_of(**extra)
    doc["bearing"][1].update(czz=CZ, torsional_damping_n_m_s_rad=CT)
    doc["disk"][0].update(mass=M, polar_inertia=IP)
    return doc


LOADS = [{"station": 1, "direction": "torsion", "moment_n_m": 120.0, "phase_rad": 0.25,
          "order": 2},
         {"station": 1, "direction": "axial", "force_n": 900.0, "order": 2},
         {"station": 1, "direction": "torsion", "moment_n_m": 50.0, "frequency_hz": 100.0}]


def sdof(amplitude, mass, k, c, w):
    return amplitude / (k - w**2 * mass + 1j * w * c)


def test_axial_and_torsion_loads_from_the_file_in_closed_form(tmp_path):
    doc = damped_doc(harmonic_load=copy.deepcopy(LOADS),
                     response={"speeds_rad_s": {"start": 0.0, "stop": 600.0, "num": 61}})
    model = load(doc, tmp_path)
    assert model.excitations == () and model.response is None   # the lateral model: nothing
    assert [[ld.line for ld in g] for g in model.torsional_axial_loads] == [["2x", "2x"],
                                                                            ["100 Hz"]]
    np.testing.assert_array_equal(model.torsional_axial_speeds_rad_s,
                                  np.linspace(0.0, 600.0, 61))
    order2, fixed = torsional_axial_response_step(model)
    speeds = order2.speed_rad_s
    # the grid, and speeds added across the 2x peak (the fixed line has none: a flat response)
    assert np.isin(np.linspace(0.0, 600.0, 61), speeds).all() and speeds.size > 61
    np.testing.assert_array_equal(fixed.speed_rad_s, np.linspace(0.0, 600.0, 61))
    # the undamped crossing of 2x with the twist, sqrt(k / I) / 2, lies among the speeds
    top = speeds[np.argmax(np.abs(order2.twist_rad[:, 1]))]
    np.testing.assert_allclose(top, np.sqrt(K_TWIST / IP) / 2, rtol=1e-3)
    w = 2 * speeds
    twist = sdof(120.0 * np.exp(0.25j), IP, K_TWIST, CT, w)
    axial = sdof(900.0, M, K_AXIAL, CZ, w)
    np.testing.assert_allclose(order2.twist_rad[:, 1], twist, rtol=1e-12)
    np.testing.assert_allclose(order2.axial_m[:, 1], axial, rtol=1e-12)
    w100 = 2 * np.pi * 100.0
    np.testing.assert_allclose(fixed.twist_rad[:, 1], sdof(50.0, IP, K_TWIST, CT, w100),
                               rtol=1e-12)
    assert np.all(fixed.axial_m == 0)

    # results.json's key and the CSV hold the same numbers, with their units
    result = SimpleNamespace(spec=model, torsional_axial_responses=(order2, fixed))
    summary = json.loads(json.dumps(torsional_axial_response_summary(result)))
    first = summary[0]
    assert (first["line"], first["order"], first["fixed_frequency_hz"]) == ("2x", 2.0, None)
    assert summary[1]["fixed_frequency_hz"] == 100.0
    np.testing.assert_allclose([row[1] for row in first["theta_z_amplitude_rad"]],
                               np.abs(twist), rtol=1e-12)
    np.testing.assert_allclose([row[1] for row in first["theta_z_phase_rad"]],
                               np.angle(twist), atol=1e-12)
    np.testing.assert_allclose([row[0] for row in first["span_torque_amplitude_n_m"]],
                               G * J / L * np.abs(twist), rtol=1e-12)
    assert first["verification"]["verified"] is True
    k = int(np.argmax(np.abs(twist)))
    assert first["peak"]["theta_z_rad"] == {"amplitude": pytest.approx(abs(twist[k]),
                                                                       rel=1e-12),
                                            "speed_rad_s": speeds[k], "station": 1}
    path = write_torsional_axial_response_table(tmp_path / "torsional_axial_response.csv",
                                                result)
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == speeds.size + 61
    assert set(rows[0]) >= {"line", "speed_rad_s", "speed_rpm", "frequency_hz",
                            "theta_z_1_amplitude_rad", "w_1_amplitude_m",
                            "span_0_torque_amplitude_n_m", "relative_residual"}
    row = rows[speeds.size + 7]
    assert row["line"] == "100 Hz"
    assert float(row["speed_rpm"]) == pytest.approx(rpm(speeds[7]), rel=1e-6)
    assert float(row["theta_z_1_amplitude_rad"]) == pytest.approx(
        abs(sdof(50.0, IP, K_TWIST, CT, w100)), rel=1e-6)
    assert float(rows[7]["w_1_phase_rad"]) == pytest.approx(np.angle(axial[7]), abs=1e-6)
    assert float(row["speed_rad_s"]) == pytest.approx(fixed.speed_rad_s[7], rel=1e-6)


def test_the_figure_draws_each_quantity_with_units(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bladeshaft.plot.response import torsional_axial_response_diagram

    model = load(damped_doc(harmonic_load=copy.deepcopy(LOADS[:2])), tmp_path)
    (response,) = torsional_axial_response_step(model)
    ax = torsional_axial_response_diagram(response)
    labels = [a.get_ylabel() for a in ax]
    assert labels == ["twist |θz| [mrad]", "axial |w| [µm]", "torque amplitude [N m]"]
    line = ax[0].get_lines()[0]
    np.testing.assert_allclose(line.get_ydata()[1:],
                               np.abs(response.twist_rad[1:, 1]) * 1e3, rtol=1e-12)
    assert ax[-1].get_xlabel() == "spin speed Ω [rad/s]"
    ax[0].figure.savefig(tmp_path / "figure.png")
    plt.close(ax[0].figure)


def test_the_lateral_loads_keep_their_meaning_and_numbers(tmp_path):
    lateral = [{"station": 1, "direction": "x", "force_n": 10.0, "order": 1},
               {"station": 1, "direction": "y", "moment_n_m": 2.0, "frequency_hz": 30.0}]
    def both(loads):  # lateral loads need the lateral family: motion "all"
        doc = doc_of(harmonic_load=loads)
        doc["analysis"]["motion"] = "all"
        return doc

    alone = load(both(copy.deepcopy(lateral)), tmp_path)
    mixed = load(both([copy.deepcopy(LOADS[0]), *copy.deepcopy(lateral)]), tmp_path)
    assert len(alone.excitations) == len(mixed.excitations) == 2
    for a, b in zip(alone.excitations, mixed.excitations, strict=True):
        assert (a.name, a.order, a.frequency_hz) == (b.name, b.order, b.frequency_hz)
        assert a.loads == b.loads
    assert alone.torsional_axial_loads == ()
    assert len(mixed.torsional_axial_loads) == 1
    # a lateral table's error keeps its number in the file
    bad = [copy.deepcopy(LOADS[0]), {"station": 1, "direction": "x", "order": 1}]
    with pytest.raises(ModelError, match=r"\[\[harmonic_load\]\] #2: give a nonzero force_n"):
        load(both(bad), tmp_path)


def _with(table):
    return damped_doc(harmonic_load=[table])


@pytest.mark.parametrize("table, match", [
    ({"station": 0, "direction": "torsion", "moment_n_m": 1.0, "order": 1},
     r"#1: station 0 is clamped"),
    ({"station": 7, "direction": "torsion", "moment_n_m": 1.0, "order": 1},
     r"#1.station must be an integer in 0 ... 1"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "frequency_hz": 0.0},
     r"#1: frequency_hz must be > 0"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "frequency_hz": -3.0},
     r"#1: frequency_hz must be > 0"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "frequency_hz": math.nan},
     r"#1: frequency_hz must be a finite number"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "order": 0},
     r"#1: order must be > 0"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "order": 2,
      "frequency_hz": 50.0}, r"#1: give exactly one of order"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0},
     r"#1: give exactly one of order"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1.0, "order": 5000},
     r"#1: order must be <= 1000"),
    ({"station": 1, "direction": "torsion", "moment_n_m": "big", "order": 1},
     r"#1.moment_n_m must be a number"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 0.0, "order": 1},
     r"#1: moment_n_m is 0"),
    ({"station": 1, "direction": "torsion", "order": 1}, r"#1.moment_n_m is required"),
    ({"station": 1, "direction": "torsion", "force_n": 3.0, "order": 1},
     r"#1: direction = 'torsion' takes moment_n_m \(a torque, N m\), not force_n"),
    ({"station": 1, "direction": "axial", "moment_n_m": 3.0, "order": 1},
     r"#1: direction = 'axial' takes force_n \(an axial force, N\), not moment_n_m"),
    ({"station": 1, "direction": "torsion", "moment_n_m": 1e30, "order": 1},
     r"#1.moment_n_m = 1e\+30 N m exceeds the shaft's stiffness times the rotor's size"),
    ({"station": 1, "direction": "twist", "moment_n_m": 1.0, "order": 1},
     r"#1.direction must be one of"),
])
def test_hostile_tables_are_refused_by_name(table, match, tmp_path):
    with pytest.raises(ModelError, match=match):
        load(_with(table), tmp_path)


def test_the_new_directions_need_the_axial_torsional_motion(tmp_path):
    doc = damped_doc(harmonic_load=[copy.deepcopy(LOADS[0])])
    del doc["analysis"]["motion"]
    doc["bearing"][1] = {"station": 1, "kxx": 1e7, "kyy": 1e7}  # its axial keys refused too
    with pytest.raises(ModelError, match=r"#1: direction = 'torsion' loads the axial/torsional "
                                         r"coordinates, which analysis.motion = 'lateral'"):
        load(doc, tmp_path)


def test_response_without_a_lateral_excitation_takes_only_its_speeds(tmp_path):
    doc = damped_doc(harmonic_load=[copy.deepcopy(LOADS[0])],
                     response={"speeds_rad_s": [10.0, 20.0], "stations": [1]})
    with pytest.raises(ModelError, match=r"response.stations describes the lateral forced "
                                         r"response"):
        load(doc, tmp_path)
    model = load(damped_doc(harmonic_load=[copy.deepcopy(LOADS[0])]), tmp_path)
    np.testing.assert_array_equal(model.torsional_axial_speeds_rad_s,
                                  model.analysis.speeds_rad_s)       # the default
    assert model.torsional_axial_refine is True
    grid = {"start": 0.0, "stop": 600.0, "num": 31}
    plain = load(damped_doc(harmonic_load=[copy.deepcopy(LOADS[0])],
                            response={"speeds_rad_s": grid, "refine": False}), tmp_path)
    (r,) = torsional_axial_response_step(plain)
    np.testing.assert_array_equal(r.speed_rad_s, np.linspace(0.0, 600.0, 31))


def test_results_json_csv_and_figure_of_the_main_job(tmp_path):
    # the main job's writers on a result carrying the responses (analysis.run of a motion
    # other than lateral is part A's path: its lateral twin runs here, the responses added)
    import dataclasses

    from bladeshaft.analysis import run
    from bladeshaft.outputs.results import results_document, write_analysis
    from bladeshaft.plot.figures import figure_names, main_job_figures

    model = load(damped_doc(harmonic_load=copy.deepcopy(LOADS)), tmp_path)
    lateral_doc = damped_doc()
    del lateral_doc["analysis"]["motion"]
    lateral_doc["bearing"][1] = {"station": 1, "kxx": 1e7, "kyy": 1e7}  # lateral keys only
    lateral = run(load(lateral_doc, tmp_path))
    assert lateral.torsional_axial_responses == ()          # the step's guard
    assert "torsional_axial_response" not in results_document(lateral)
    result = dataclasses.replace(lateral, spec=model,
                                 torsional_axial_responses=torsional_axial_response_step(model))
    out = tmp_path / "out"
    out.mkdir()
    document = write_analysis(out, result)
    assert [e["line"] for e in document["torsional_axial_response"]] == ["2x", "100 Hz"]
    assert document["status"] == "complete"
    stored = json.loads((out / "results.json").read_text())
    assert stored["torsional_axial_response"][1]["fixed_frequency_hz"] == 100.0
    assert (out / "torsional_axial_response.csv").is_file()
    names = figure_names(result)
    assert names[-2:] == ["torsional_axial_response_2x.png",
                          "torsional_axial_response_100_hz.png"]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    drawn = list(main_job_figures(result))
    assert [n for n, _ in drawn] == names
    for _, ax in drawn:
        plt.close(ax.figure)

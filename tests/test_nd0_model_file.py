"""Axial and torsional motion from the model file (issue 18): ``analysis.motion``, the
bearings' thrust and torsional restraint, ``[[torsional_coupling]]`` and a flexible
``[[disk]]``'s ND = 0 set from its ``disk.npz``.

References: closed forms of one- and two-inertia systems (a rigid disk on a bar clamped at
one end with a thrust/torsional bearing at the other; two rigid disks joined by a shaft and
a coupling in parallel), and the same rotor built by hand in Python (a flexible disk with
the truss's ND = 0 set, the file's set read from ``disk.npz``: equal to round-off, as the
reading normalizes the modes anew). The default (no ``motion``) keeps the lateral model
bit for bit, whatever thrust/torsional keys are added.
"""

import copy

import numpy as np
import pytest

from bladeshaft import truss as lumped
from bladeshaft.analysis import model_summary_lines, run
from bladeshaft.assembly import assemble
from bladeshaft.errors import ModelError
from bladeshaft.inputs import model_from_mapping, save_disk_npz
from bladeshaft.inputs.disk_npz import nd0_arrays
from bladeshaft.model import BladedDisk, MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing
from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes
from tests.disks import tiny_truss

E, G, RHO = 2.0e11, 8.0e10, 7800.0
L, D = 0.6, 0.05
A, J = np.pi * D**2 / 4, np.pi * D**4 / 32


def beam(density=0.0, n=2):
    return {"kind": "beam", "positions_m": list(np.linspace(0.0, L, n)),
            "outer_diameter_m": D, "inner_diameter_m": 0.0, "youngs_modulus_pa": E,
            "shear_modulus_pa": G, "density_kg_m3": density}


def doc_of(**extra):
    doc = {"shaft": beam(),
           "analysis": {"speeds_rad_s": [0.0, 100.0], "motion": "torsional_axial"},
           "bearing": [{"station": 0, "clamped": True},
                       {"station": 1, "kxx": 1e7, "kyy": 1e7, "kzz": 3.0e8, "czz": 0.0,
                        "torsional_stiffness_n_m_rad": 2.0e5,
                        "torsional_damping_n_m_s_rad": 0.0}],
           "disk": [{"station": 1, "mass": 40.0, "polar_inertia": 0.9,
                     "diametral_inertia": 0.5}]}
    doc.update(extra)
    return doc


def load(doc, tmp_path):
    return model_from_mapping(doc, path=tmp_path / "model.toml")


def elastic_frequencies_hz(rotor):
    modes = torsional_axial_modes(assemble_torsional_axial(rotor, 0.0))
    f = np.sort(modes.frequencies_hz)
    return f[f > 1e-6 * f.max()]


def test_one_inertia_on_a_clamped_bar_with_thrust_and_torsional_bearing(tmp_path):
    model = load(doc_of(), tmp_path)
    assert model.analysis.motion == "torsional_axial"
    b = model.rotor.bearings[1]
    assert (b.kzz, b.torsional_stiffness_n_m_rad) == (3.0e8, 2.0e5)
    axial = np.sqrt((E * A / L + 3.0e8) / 40.0) / (2 * np.pi)
    twist = np.sqrt((G * J / L + 2.0e5) / 0.9) / (2 * np.pi)
    np.testing.assert_allclose(elastic_frequencies_hz(model.rotor), sorted([axial, twist]),
                               rtol=1e-12)


def test_two_inertias_joined_by_the_shaft_and_a_coupling(tmp_path):
    kc, (m1, j1), (m2, j2) = 4.0e5, (30.0, 0.6), (55.0, 1.7)
    doc = doc_of(bearing=[],
                 disk=[{"station": 0, "mass": m1, "polar_inertia": j1},
                       {"station": 1, "mass": m2, "polar_inertia": j2}],
                 torsional_coupling=[{"station_a": 0, "station_b": 1, "stiffness_n_m_rad": kc,
                                      "damping_n_m_s_rad": 0.0, "name": "coupling"}])
    model = load(doc, tmp_path)
    (c,) = model.rotor.torsional_couplings
    assert (c.station_a, c.station_b, c.stiffness_n_m_rad, c.name) == (0, 1, kc, "coupling")
    # free-free: the rigid-body translation and twist deflated, one elastic mode each
    axial = np.sqrt(E * A / L * (1 / m1 + 1 / m2)) / (2 * np.pi)
    twist = np.sqrt((G * J / L + kc) * (1 / j1 + 1 / j2)) / (2 * np.pi)
    np.testing.assert_allclose(elastic_frequencies_hz(model.rotor), sorted([axial, twist]),
                               rtol=1e-12)


def test_the_default_and_the_new_keys_leave_the_lateral_model_bit_for_bit(tmp_path):
    plain = copy.deepcopy(doc_of())
    del plain["analysis"]["motion"]
    for b in plain["bearing"]:
        for k in ("kzz", "czz", "torsional_stiffness_n_m_rad", "torsional_damping_n_m_s_rad"):
            b.pop(k, None)
    plain["shaft"] = beam(RHO, 5)
    base = load(plain, tmp_path)
    assert base.analysis.motion == "lateral"
    # the new keys are refused with the lateral motion (below): the rotor that carries
    # them, read for the axial/torsional motion, assembles the same lateral matrices
    extended = copy.deepcopy(doc_of(shaft=beam(RHO, 5)))
    extended["torsional_coupling"] = [{"station_a": 0, "station_b": 4,
                                       "stiffness_n_m_rad": 1e5}]
    other = load(extended, tmp_path)
    assert other.rotor.torsional_couplings and other.rotor.bearings[1].kzz == 3.0e8
    for s in (0.0, 100.0):
        a, b = assemble(base.rotor, s), assemble(other.rotor, s)
        for key in ("mass", "damping", "stiffness"):
            assert np.array_equal(getattr(a, key), getattr(b, key))


@pytest.mark.parametrize("motion", [None, "lateral"])
def test_the_lateral_motion_refuses_the_axial_torsional_keys_by_name(motion, tmp_path):
    """Ignored in silence by the lateral model, they can only mean the axial/torsional
    model was meant: each refused naming its table, key and the motion to set."""
    def lateral(doc):
        if motion is None:
            del doc["analysis"]["motion"]
        else:
            doc["analysis"]["motion"] = motion
        return doc

    fix = r"analysis.motion = 'lateral' \(the default\) does not solve: set analysis.motion"
    coupling = lateral(copy.deepcopy(doc_of(shaft=beam(RHO, 5)))) | {
        "torsional_coupling": [{"station_a": 0, "station_b": 4, "stiffness_n_m_rad": 1e5}]}
    for b in coupling["bearing"]:
        for k in ("kzz", "czz", "torsional_stiffness_n_m_rad", "torsional_damping_n_m_s_rad"):
            b.pop(k, None)
    with pytest.raises(ModelError, match=r"\[\[torsional_coupling\]\] tables act on the "
                                         r"axial and torsional motion only, which " + fix):
        load(coupling, tmp_path)
    for key in ("kzz", "czz", "torsional_stiffness_n_m_rad", "torsional_damping_n_m_s_rad"):
        doc = lateral(copy.deepcopy(doc_of()))
        doc["bearing"][1] = {"station": 1, "kxx": 1e7, "kyy": 1e7, key: 1.0}
        with pytest.raises(ModelError, match=rf"\[\[bearing\]\] #2: \['{key}'\] act on .*"
                                             + fix):
            load(doc, tmp_path)


@pytest.mark.parametrize("motion", ["torsional_axial", "all"])
def test_the_band_solver_loads_with_the_axial_torsional_motion(motion, tmp_path):
    """The family has a band path now (torsional_axial_campbell(solver="band"),
    tests/test_torsional_axial_band.py): "band" loads as "dense" and "auto" do."""
    doc = doc_of()
    doc["analysis"] |= {"motion": motion, "n_modes": 2}
    for solver in ("band", "dense", "auto"):
        doc["analysis"]["solver"] = solver
        assert load(doc, tmp_path).analysis.solver == solver


def _flexible(tmp_path, with_nd0=True):
    truss = tiny_truss(5, 3)
    data = lumped.hub_fixed_modes(truss, 1)
    nd0 = lumped.hub_fixed_nd0_modes(truss)
    save_disk_npz(tmp_path / "disk.npz", {**data, **(nd0_arrays(nd0) if with_nd0 else {})},
                  overwrite=True)
    disk = BladedDisk(**{k: v for k, v in data.items()
                         if k not in ("radial_strips", "tangential_strips")})
    return disk, nd0


def test_a_flexible_disk_takes_its_nd0_set_from_disk_npz(tmp_path):
    disk, nd0 = _flexible(tmp_path)
    doc = doc_of(shaft=beam(RHO, 3), disk=[{"station": 2, "modes": "disk.npz", "name": "fan"}],
                 bearing=[{"station": 0, "clamped": True},
                          {"station": 2, "kxx": 1e7, "kyy": 1e7, "kzz": 3.0e5,
                           "torsional_stiffness_n_m_rad": 40.0}])
    model = load(doc, tmp_path)
    by_hand = Rotor(shaft=BeamShaft(positions_m=np.linspace(0.0, L, 3), outer_diameter_m=D,
                                    inner_diameter_m=0.0, youngs_modulus_pa=E,
                                    shear_modulus_pa=G, density_kg_m3=RHO),
                    bearings=[Bearing(0, clamped=True),
                              Bearing(2, kxx=1e7, kyy=1e7, kzz=3.0e5,
                                      torsional_stiffness_n_m_rad=40.0)],
                    disks=[MountedDisk(2, disk, "fan", nd0=nd0)])
    for speed in (0.0, 300.0):
        a = assemble_torsional_axial(model.rotor, speed)
        b = assemble_torsional_axial(by_hand, speed)
        assert a.coordinates == b.coordinates
        assert "fan.q0_1" in a.coordinates
        for key in ("mass", "damping", "stiffness"):
            x, y = getattr(a, key), getattr(b, key)
            np.testing.assert_allclose(x, y, rtol=0, atol=1e-12 * np.abs(y).max())
    lines = model_summary_lines(model, estimate=False)
    assert any(line.startswith("motion: torsional_axial") for line in lines)
    assert any("ND = 0 mode(s)" in line for line in lines)
    # the lateral family of the same file is the disk without the set
    lateral = copy.deepcopy(doc)
    lateral["analysis"]["motion"] = "lateral"
    for b in lateral["bearing"]:  # refused with the lateral motion
        for k in ("kzz", "torsional_stiffness_n_m_rad"):
            b.pop(k, None)
    assert load(lateral, tmp_path).rotor.disks[0].nd0 is None


def test_the_main_job_solves_both_families_with_motion_all(tmp_path):
    # the one-inertia closed forms of the first test, now from the main job
    model = load(doc_of(analysis={"speeds_rad_s": [0.0, 100.0], "motion": "all"}), tmp_path)
    result = run(model)
    assert result.campbell is not None and result.torsional_axial is not None
    axial = np.sqrt((E * A / L + 3.0e8) / 40.0) / (2 * np.pi)
    twist = np.sqrt((G * J / L + 2.0e5) / 0.9) / (2 * np.pi)
    for row in result.torsional_axial.reported.frequency_hz:
        np.testing.assert_allclose(np.sort(row), sorted([axial, twist]), rtol=1e-12)


def _bearing(**keys):
    return doc_of(bearing=[{"station": 0, "clamped": True},
                           {"station": 1, "kxx": 1e7, "kyy": 1e7, **keys}])


def _coupling(**keys):
    return doc_of(torsional_coupling=[{"station_a": 0, "station_b": 1,
                                       "stiffness_n_m_rad": 1e5, **keys}])


@pytest.mark.parametrize("doc, match", [
    (doc_of(analysis={"speeds_rad_s": [0.0], "motion": "twist"}),
     r"analysis.motion must be one of"),
    (_bearing(kzz=-1.0), r"\[\[bearing\]\] #2.kzz must be >= 0"),
    (_bearing(czz="stiff"), r"\[\[bearing\]\] #2.czz must be a number"),
    (_bearing(torsional_stiffness_n_m_rad=float("inf")),
     r"torsional_stiffness_n_m_rad must be a finite number"),
    (_bearing(torsional_damping_n_m_s_rad=-2.0), r"torsional_damping_n_m_s_rad must be >= 0"),
    (_coupling(station_b=0), r"\[\[torsional_coupling\]\] #1: .*must differ"),
    (_coupling(station_b=7),
     r"\[\[torsional_coupling\]\] #1.station_b must be an integer in 0 ... 1"),
    (_coupling(stiffness_n_m_rad=-1.0),
     r"\[\[torsional_coupling\]\] #1.stiffness_n_m_rad must be >= 0"),
    (_coupling(damping_n_m_s_rad=True), r"damping_n_m_s_rad must be a number"),
    (_coupling(gear_ratio=2.0), r"unknown key\(s\) \['gear_ratio'\] in \[\[torsional_coupl"),
    (doc_of(torsional_coupling=[{"station_a": 0, "stiffness_n_m_rad": 1.0}]),
     r"#1: station_b is required"),
    (doc_of(torsional_coupling={"station_a": 0, "station_b": 1, "stiffness_n_m_rad": 1.0}),
     r"written \[\[torsional_coupling\]\]"),
    (doc_of(disk=[{"station": 1, "mass": 0.0, "polar_inertia": 0.0}],
            bearing=[{"station": 0, "clamped": True}]),
     r"analysis.motion = 'torsional_axial': .*carry no mass"),
])
def test_bad_values_are_refused_by_name(doc, match, tmp_path):
    with pytest.raises(ModelError, match=match):
        load(doc, tmp_path)


def test_a_disk_npz_without_nd0_is_refused_by_name(tmp_path):
    _flexible(tmp_path, with_nd0=False)
    with pytest.raises(ModelError, match=r"\[\[disk\]\] #1: modes: .*no ND = 0 set.*nd0_modes"):
        load(doc_of(disk=[{"station": 1, "modes": "disk.npz"}]), tmp_path)


def test_a_single_station_support_is_refused_with_the_motion(tmp_path):
    _flexible(tmp_path)
    doc = {"shaft": {"kind": "rigid"}, "disk": {"modes": "disk.npz"},
           "analysis": {"speeds_rad_s": [0.0], "motion": "torsional_axial"}}
    with pytest.raises(ModelError, match=r"need a shaft of stations of elements"):
        load(doc, tmp_path)


def test_several_shafts_refuse_the_axial_torsional_keys(tmp_path):
    import tomllib
    from pathlib import Path

    path = Path(__file__).parents[1] / "examples" / "two_spool" / "model.toml"
    doc = tomllib.loads(path.read_text())
    moved = copy.deepcopy(doc)
    moved["analysis"]["motion"] = "torsional_axial"
    with pytest.raises(ModelError, match=r"with \[\[shaft\]\] tables .*not built yet"):
        model_from_mapping(moved, path=path)
    thrust = copy.deepcopy(doc)
    thrust["bearing"][0]["kzz"] = 1e8
    with pytest.raises(ModelError, match=r"\[\[bearing\]\] #1: \['kzz'\]"):
        model_from_mapping(thrust, path=path)


# -- crossings with engine-order and fixed-frequency lines (Python) -------------------------
def test_crossings_of_constant_frequencies_are_at_their_closed_form_speeds(tmp_path):
    from bladeshaft.torsional_axial import torsional_axial_campbell, torsional_axial_resonances

    kc, (m1, j1), (m2, j2) = 4.0e5, (30.0, 0.6), (55.0, 1.7)
    doc = doc_of(bearing=[], disk=[{"station": 0, "mass": m1, "polar_inertia": j1},
                                   {"station": 1, "mass": m2, "polar_inertia": j2}],
                 torsional_coupling=[{"station_a": 0, "station_b": 1,
                                      "stiffness_n_m_rad": kc}])
    rotor = load(doc, tmp_path).rotor
    sweep = torsional_axial_campbell(rotor, np.linspace(0.0, 7000.0, 71))
    axial = np.sqrt(E * A / L * (1 / m1 + 1 / m2)) / (2 * np.pi)
    twist = np.sqrt((G * J / L + kc) * (1 / j1 + 1 / j2)) / (2 * np.pi)
    found = torsional_axial_resonances(sweep, [1, 2], [100.0, 150.0])
    # a rigid-disk rotor's frequencies do not move with speed: the k x crossings are at
    # 2 pi f / k exactly (the gap is linear in speed), a fixed line is never crossed
    expected = sorted([(2 * np.pi * f / k, k) for f in (axial, twist) for k in (1, 2)])
    assert [(r.order, r.fixed_frequency_hz) for r in found] == [(k, None) for _, k in expected]
    np.testing.assert_allclose([r.speed_rad_s for r in found], [s for s, _ in expected],
                               rtol=1e-12)
    assert [r.line for r in found[:2]] == ["2x", "1x"]
    # the twist (166 Hz) lies below the axial mode (922 Hz) on this stiff short bar
    assert found[0].label == "shaft torsion" and found[-1].label == "shaft axial"


def test_a_fixed_frequency_line_crossing_lies_on_a_natural_frequency(tmp_path):
    from bladeshaft.torsional_axial import torsional_axial_campbell, torsional_axial_resonances

    _flexible(tmp_path)
    doc = doc_of(shaft=beam(RHO, 3), disk=[{"station": 2, "modes": "disk.npz", "name": "fan"}],
                 bearing=[{"station": 0, "clamped": True},
                          {"station": 2, "kxx": 1e7, "kyy": 1e7, "kzz": 3.0e5,
                           "torsional_stiffness_n_m_rad": 40.0}])
    rotor = load(doc, tmp_path).rotor
    errors = []
    for n in (151, 301):                        # steps of 2 and 1 rad/s
        sweep = torsional_axial_campbell(rotor, np.linspace(0.0, 300.0, n))
        f0, f1 = sweep.frequency_hz[0, 0], sweep.frequency_hz[-1, 0]
        assert f1 > 1.2 * f0                    # the lowest ND = 0 curve is stiffened
        line = 0.5 * (f0 + f1)
        (hit,) = [r for r in torsional_axial_resonances(sweep, [], [line]) if r.mode == 1]
        assert hit.line == f"{line:g} Hz" and hit.frequency_hz == line
        assert hit.label == "fan ND0"
        # reference: a direct solve at the crossing speed has a natural frequency on the
        # line, up to the linear interpolation's error, second order in the speed step
        direct = torsional_axial_modes(assemble_torsional_axial(rotor, hit.speed_rad_s))
        errors.append(np.min(np.abs(direct.frequencies_hz - line)) / line)
    # measured 9.0e-6 at 2 rad/s, 2.9e-6 at 1 rad/s (ratio 3.1: second order, the crossing's
    # place inside its step differing between the grids)
    assert errors[0] < 2e-5 and errors[1] < 1e-5 and errors[1] < errors[0] / 2
    with pytest.raises(ModelError, match=r"fixed_frequencies_hz\[0\] must be > 0"):
        torsional_axial_resonances(sweep, [1], [0.0])
    with pytest.raises(ModelError, match=r"engine_orders\[0\] must be"):
        torsional_axial_resonances(sweep, [0])

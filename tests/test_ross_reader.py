"""ROSS rotor files read by :func:`bladeshaft.io.read_ross`, against ROSS's own results.

``tests/data/ross/`` holds six rotors saved by ROSS 3.2 (``Rotor.save``) and ROSS's
results for them (``ross_results.json``), both written by ``make_ross_files.py`` in the
ROSS venv (its docstring says how; ROSS is never imported here): the examples
``rotor_example``, ``rotor_example_6dof`` (no shear, no rotary inertia, axial bearing
stiffness), ``rotor_example_with_damping`` (rotor-level ``alpha M + beta K``),
``compressor_example`` (91 elements stacked on 55 spans, 7 disks, 12 seals tabulated
against speed with PCHIP, analysed also outside the tables, where ROSS extrapolates) and
``shaftline_example`` (a tapered element, steel and aluminium, a sleeve stacked on a span,
cross-coupled bearings, one tabulated against speed with linear interpolation, a seal
tabulated against speed and whirl frequency, PCHIP, with mass coefficients, a point mass)
and ``rolling_bearings_example`` (``rotor_example`` on ROSS's ball and roller bearings, read
from the coefficients ROSS saved beside their inputs).

Each rotor read from its file is solved here (dense, every mode: ``natural_modes`` at three
speeds; the unbalance response at the disks', bearings' and unbalance's nodes, 41 speeds)
and compared with ROSS's numbers: the 12 lateral modes of smallest ``|lambda|`` matched one
to one, ``wd = Im(lambda)`` relative and the logarithmic decrement ``-2 pi Re / Im``
absolute (relative to a log decrement near zero, the undamped examples' 1e-13 of round-off,
it means nothing); the unbalance response as a complex difference over the peak.

Measured (this machine, one BLAS thread): MEASURED below, 2e-14 to 4.1e-11 for four of
the rotors (the compressor's extrapolated speeds, 0 and 1400 rad/s outside its seals'
209-1257 rad/s tables, and the shaft-line rotor's 2-D seal table, reached outside both its
axes, included). The damping example's 2.5e-10 (frequencies) and 6e-10 (log decrements)
are its eigenvalues' conditioning, not a modelling difference: both codes' eigenvalues have
backward errors of 2e-17 to 5e-17 on the same matrices, the differences are 0.3 to 4 times
the first-order bound ``kappa * 1.1e-16`` (``kappa`` each eigenvalue's condition number, up
to 1.5e6 with its ``beta K``: one unit in the last place in forming the matrices moves the
eigenvalue that much), and ROSS itself moves them by 1.2e-10 between two runs (it sums
its elements in a hash-randomized order; ``make_ross_files.py`` pins the seed). The
log decrement's absolute error is ``2 pi |d lambda| / wd``, so it follows. Tolerances are
10 times MEASURED: room for another LAPACK's round-off, none for a physics or convention
difference (a sign of a cross-coupled or gyroscopic term, a disk on the wrong node, the
disks' ``alpha M`` left out (4.4 times the damping example's first unbalance peak), a table read
linearly instead of PCHIP or clipped instead of extrapolated each move these by far more).
"""

from __future__ import annotations

import json
import re
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

from bladeshaft.assembly import assemble, coefficients
from bladeshaft.errors import BladeshaftWarning, ModelError
from bladeshaft.io import read_ross
from bladeshaft.model import Rotor
from bladeshaft.response import Unbalance, unbalance_response
from bladeshaft.shaft import ElementShaft, RayleighDamping, RotorRayleighDamping, load_shaft_npz
from bladeshaft.solve import natural_modes, single_threaded_blas

DATA = Path(__file__).parent / "data" / "ross"
REF = json.loads((DATA / "ross_results.json").read_text())
N_MODES = 12

# rotor: (max |wd / wd_ROSS - 1|, max |log dec - ROSS's|, max |X - X_ROSS| / peak)
MEASURED = {
    "rotor_example": (1.0e-12, 1.5e-12, 2.1e-14),
    "rotor_example_6dof": (9.2e-13, 6.9e-13, 2.7e-13),
    "rotor_example_with_damping": (2.5e-10, 6.0e-10, 3.1e-11),
    "compressor_example": (6.3e-12, 4.1e-11, 2.7e-12),
    "shaftline_example": (3.7e-13, 6.6e-13, 4.5e-12),
    "rolling_bearings_example": (1.2e-12, 6.1e-13, 8.8e-15),
}
TOLERANCE = {k: tuple(10 * x for x in v) for k, v in MEASURED.items()}
MATRICES_MEASURED = {"rotor_example_with_damping": 4e-16, "compressor_example": 1.7e-14}


def read(name: str):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", BladeshaftWarning)  # e.g. ROSS's extrapolation
        return read_ross(DATA / f"{name}.toml")


def lowest_modes(rotor, speed):
    with single_threaded_blas():
        lam = natural_modes(assemble(rotor, speed), method="general").eigenvalues
    lam = lam[lam.imag > 0]
    return lam[np.argsort(np.abs(lam), kind="stable")][:N_MODES]


def test_provenance():
    assert REF["ross_version"] == "3.2.0"
    assert REF["n_modes"] >= N_MODES
    for name in MEASURED:
        assert (DATA / f"{name}.toml").is_file()
        assert 'ross_version = "3.2.0"' in (DATA / f"{name}.toml").read_text()
    assert "Apache License" in (DATA / "LICENSE").read_text()


@pytest.mark.parametrize("name", list(MEASURED))
def test_lateral_modes_match_ross(name):
    rotor = read(name)
    ref = REF["rotors"][name]
    assert isinstance(rotor.shaft, ElementShaft)
    np.testing.assert_allclose(rotor.positions_m, ref["nodes_pos_m"], rtol=1e-14, atol=1e-15)
    worst_wd = worst_log_dec = 0.0
    for record in ref["modes"]:
        ours = lowest_modes(rotor, record["speed_rad_s"])
        ross = np.array(record["real_1_s"]) + 1j * np.array(record["wd_rad_s"])
        assert set(record["ross_mode_type"]) == {"Lateral"}  # ROSS agrees they are lateral
        nearest = np.argmin(np.abs(ours[:, None] - ross[None, :]), axis=1)
        assert np.unique(nearest).size == N_MODES  # one to one: no mode missed or doubled
        worst_wd = max(worst_wd, float(np.max(np.abs(ours.imag / ross[nearest].imag - 1))))
        log_dec = -2 * np.pi * ours.real / ours.imag
        worst_log_dec = max(worst_log_dec, float(np.max(np.abs(
            log_dec - np.array(record["log_dec"])[nearest]))))
    assert worst_wd < TOLERANCE[name][0], worst_wd  # measured: MEASURED[name][0]
    assert worst_log_dec < TOLERANCE[name][1], worst_log_dec  # measured: MEASURED[name][1]


@pytest.mark.parametrize("name", list(MEASURED))
def test_unbalance_response_matches_ross(name):
    rotor = read(name)
    ref = REF["rotors"][name]
    ub = REF["unbalance"]
    with single_threaded_blas():
        r = unbalance_response(rotor, Unbalance(ub["magnitude_kg_m"], ub["phase_rad"],
                                                station=ref["unbalance_node"]),
                               np.array(ref["response_speeds_rad_s"]),
                               stations=ref["response_nodes"])
    x = np.array(ref["x_real_m"]) + 1j * np.array(ref["x_imag_m"])
    y = np.array(ref["y_real_m"]) + 1j * np.array(ref["y_imag_m"])
    ross = np.stack([x.T, y.T], axis=-1)  # (speeds, nodes, 2)
    peak = float(np.max(np.abs(ross)))
    worst = float(np.max(np.abs(r.amplitude[:, :, :2] - ross))) / peak
    assert worst < TOLERANCE[name][2], worst  # measured: MEASURED[name][2]


@pytest.mark.parametrize("name", ["rotor_example_with_damping", "compressor_example"])
def test_matrices_match_the_exported_ross_matrices(name):
    """The rotor read from the file against ROSS's own lateral ``M0, K0, G0, C0`` (bearings
    excluded, disks and ``alpha M0 + beta K0`` included), exported by
    ``benchmarks/vs_ross_scale.py`` as ``<name>_shaft.npz``: round-off apart, the same.

    Measured: the damping example 4e-16 of each matrix's largest entry; the compressor's
    mass 8.2e-16, gyroscopic 1.7e-15 and stiffness 1.7e-14: its short thick elements (shear
    parameter ``Phi`` up to 3051) carry the same closed forms written in another order, whose
    round-off grows with ``Phi`` (element 72 alone, 5 mm long: 2.2e-14 of its largest entry
    against ROSS's own ``ShaftElement.K()``, measured once in the ROSS venv).
    """
    rotor = read(name)
    exported = load_shaft_npz(DATA / f"{name}_shaft.npz")
    tolerance = 10 * MATRICES_MEASURED[name]
    plain = rotor.with_bearings([])
    poly = coefficients(plain, condense=False)
    for ours, theirs in ((poly.mass, exported.mass), (poly.stiffness[0], exported.stiffness),
                         (poly.damping[1], exported.gyroscopic),
                         (poly.damping[0], exported.damping)):
        theirs = np.asarray(theirs)
        scale = np.max(np.abs(theirs))
        if scale == 0.0:
            assert np.max(np.abs(ours.toarray())) == 0.0
            continue
        assert np.max(np.abs(ours.toarray() - theirs)) < tolerance * scale


def test_rotor_damping_is_the_file_s_alpha_beta_and_reaches_the_disks():
    rotor = read("rotor_example_with_damping")
    assert rotor.rayleigh_damping == RotorRayleighDamping(8.0501, 1e-5)
    assert rotor.shaft_damping is None
    assert [d.name for d in rotor.disks] == ["Disk_0", "Disk_1"]
    # without the disks' alpha M (the shaft's own damping only) the first critical's peak
    # (181.2 rad/s) is 4.4 times higher: 1.95e-3 m against 4.40e-4 m at the disk
    speeds = np.linspace(150.0, 230.0, 801)
    ub = Unbalance(1e-4, 0.0, station=12)
    full = unbalance_response(rotor, ub, speeds, stations=[12])
    shaft_only = Rotor(shaft=rotor.shaft, bearings=rotor.bearings, disks=rotor.disks,
                       shaft_damping=RayleighDamping(8.0501, 1e-5, "stationary"))
    partial = unbalance_response(shaft_only, ub, speeds, stations=[12])
    peak = float(np.max(np.abs(full.amplitude[:, 0, :2])))
    assert peak == pytest.approx(4.40e-4, rel=1e-3)
    assert np.max(np.abs(partial.amplitude[:, 0, :2])) > 4 * peak


def test_axial_bearing_coefficients_are_carried_into_the_bearings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # kzz is carried now: nothing dropped, no warning
        rotor = read_ross(DATA / "rotor_example_6dof.toml")
    assert not rotor.shaft.shear and not rotor.shaft.rotary_inertia
    assert rotor.shaft.gyroscopic_effects
    # the file's kzz = [100000.0] on both bearings, czz = [0.0]
    assert [(b.kzz, b.czz) for b in rotor.bearings] == [(1e5, 0.0), (1e5, 0.0)]


def test_what_a_bearing_cannot_carry_is_dropped_with_a_warning(tmp_path):
    path = edited(tmp_path, "mzz = [ 0.0,]", "mzz = [ 2.5,]", name="rotor_example_6dof")
    with pytest.warns(BladeshaftWarning, match=r"Bearing 0'.*axial coefficients \['mzz'\] .*"
                                               r"dropped: a bearing has no axial mass"):
        rotor = read_ross(path)
    assert rotor.bearings[0].kzz == 1e5  # the rest is carried
    # a thrust coefficient that varies along the bearing's speed table (the others
    # numbers: ROSS broadcasts them over the axis)
    text = (DATA / "rotor_example_6dof.toml").read_text()
    cut = text.index('["BearingElement_Bearing 1"]')
    head = re.sub(r"(\n[kcm][xyz]{2}) = \[ (\S+),\]", r"\1 = \2", text[:cut])
    head = head.replace("kzz = 100000.0", "kzz = [ 100000.0, 200000.0,]\n"
                                          "speed = [ 0.0, 1000.0,]")
    table = tmp_path / "table.toml"
    table.write_text(head + text[cut:])
    with pytest.warns(BladeshaftWarning, match=r"axial coefficients \['kzz'\] .*dropped: kzz "
                                               r"varies along the table, a bearing's is a "
                                               r"constant"):
        rotor = read_ross(table)
    assert rotor.bearings[0].kzz == 0.0 and rotor.bearings[1].kzz == 1e5


AXIAL_TORSION = json.loads((DATA / "axial_torsion.json").read_text())


def ross_axial_torsional(speed_index: int) -> np.ndarray:
    """ROSS's axial and torsional eigenvalues (Im > 0) at one speed, by frequency."""
    lam = np.concatenate([np.array(ref[speed_index]["real"])
                          + 1j * np.array(ref[speed_index]["imag"])
                          for ref in (AXIAL_TORSION["axial_eigenvalues"],
                                      AXIAL_TORSION["torsional_eigenvalues"])])
    return lam[np.argsort(lam.imag)]


def test_a_read_rotor_s_axial_and_torsional_modes_are_ross_s():
    """The shaft line with ROSS's thrust bearing (kzz = 5e8 N/m, czz = 2e3 N s/m), saved by
    ROSS (``axial_torsion_rotor.toml``) and read here: its torsional/axial matrices and
    modes are ROSS's own (``axial_torsion.json``, the same rotor's ``z, theta`` blocks and
    ``run_modal`` eigenvalues); the reader used to drop kzz, czz, and the lowest axial mode
    (2780 rad/s, the shaft line on the thrust bearing) was a free translation."""
    from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rotor = read_ross(DATA / "axial_torsion_rotor.toml")
    assert [(b.kzz, b.czz) for b in rotor.bearings] == [(5e8, 2e3), (0.0, 0.0)]
    for k, speed in enumerate(AXIAL_TORSION["speeds_rad_s"]):
        mat = assemble_torsional_axial(rotor, speed)
        for key, mine in (("mass", mat.mass), ("stiffness", mat.stiffness),
                          ("damping", mat.damping)):
            theirs = np.array(AXIAL_TORSION[key])
            # measured 1.9e-16 (mass), 1.3e-16 (stiffness), 0 (damping) of the largest
            assert np.abs(mine - theirs).max() <= 1e-14 * np.abs(theirs).max(), key
        lam = torsional_axial_modes(mat).eigenvalues
        lam = lam[lam.imag > 1e-6]
        lam = lam[np.argsort(lam.imag)]
        expected = ross_axial_torsional(k)
        assert lam.size == expected.size == 13  # 7 axial, 6 torsional (the free twist out)
        # measured 9.9e-14 of the lowest |lambda| (undamped twists: compare |difference|)
        assert np.abs(lam - expected).max() <= 1e-11 * np.abs(expected).min()


def test_a_ross_model_file_solves_the_ross_thrust_bearing_or_warns_it_is_unused(tmp_path):
    from bladeshaft.inputs import load_model
    from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes

    shutil.copy(DATA / "axial_torsion_rotor.toml", tmp_path / "rotor.toml")
    path = tmp_path / "model.toml"
    text = ('[shaft]\nkind = "ross"\nfile = "rotor.toml"\n\n[analysis]\n'
            "speeds_rad_s = [0.0, 500.0]\n")
    path.write_text(text)
    with pytest.warns(BladeshaftWarning, match=r"thrust coefficients bearing 'Bearing_0' "
                                               r"\(kzz, czz\) act on the axial motion only: "
                                               r"unused with analysis.motion = 'lateral'"):
        load_model(path)
    path.write_text(text + 'motion = "torsional_axial"\n')
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rotor = load_model(path).rotor
    lam = torsional_axial_modes(assemble_torsional_axial(rotor, 500.0)).eigenvalues
    lam = lam[lam.imag > 1e-6]
    expected = ross_axial_torsional(1)
    assert np.abs(lam[np.argsort(lam.imag)] - expected).max() <= 1e-11 * np.abs(expected).min()


# -- hostile files ------------------------------------------------------------------------
def edited(tmp_path, old: str, new: str, name="rotor_example", count=1) -> Path:
    text = (DATA / f"{name}.toml").read_text()
    assert old in text
    path = tmp_path / "rotor.toml"
    path.write_text(text.replace(old, new, count))
    return path


def test_a_truncated_file(tmp_path):
    text = (DATA / "rotor_example.toml").read_text()
    path = tmp_path / "rotor.toml"
    path.write_text(text[: len(text) // 2 - 7])
    with pytest.raises(ModelError, match="invalid TOML.*truncated"):
        read_ross(path)


def test_not_a_ross_file(tmp_path):
    path = tmp_path / "model.toml"
    path.write_text('[shaft]\nkind = "beam"\n')
    with pytest.raises(ModelError, match="not a ROSS rotor file: it has no ross_version"):
        read_ross(path)
    with pytest.raises(ModelError, match="not found"):
        read_ross(tmp_path / "missing.toml")
    path.write_bytes(b"\xff\xfe\x00")
    with pytest.raises(ModelError, match="not UTF-8"):
        read_ross(path)


def test_a_wrong_type(tmp_path):
    path = edited(tmp_path, "L = 0.25", 'L = "0.25"')
    with pytest.raises(ModelError, match=r"ShaftElement 'Shaft Element 0': L \(length, m\) "
                                         "must be a number"):
        read_ross(path)
    path = edited(tmp_path, "m = 32.58972765304033", "m = true")
    with pytest.raises(ModelError, match="DiskElement 'Disk 0': m .* must be a number"):
        read_ross(path)
    path = edited(tmp_path, "kxx = [ 1000000.0,]", 'kxx = [ "stiff",]')
    with pytest.raises(ModelError, match="BearingElement 'Bearing 0': kxx must hold numbers"):
        read_ross(path)


def test_a_missing_material(tmp_path):
    text = (DATA / "rotor_example.toml").read_text()
    start = text.index('["ShaftElement_Shaft Element 3".material]')
    end = text.index("[", start + 10)
    path = tmp_path / "rotor.toml"
    path.write_text(text[:start] + text[end:])
    with pytest.raises(ModelError, match="ShaftElement 'Shaft Element 3': material is missing"):
        read_ross(path)


def test_a_negative_length(tmp_path):
    path = edited(tmp_path, "L = 0.25", "L = -0.25")
    with pytest.raises(ModelError, match=r"'Shaft Element 0': L \(length, m\) must be > 0"):
        read_ross(path)


def test_an_element_gap(tmp_path):
    path = edited(tmp_path, 'n = 3\naxial_force', 'n = 9\naxial_force')
    with pytest.raises(ModelError, match="leave node 3 without an element"):
        read_ross(path)


def test_stacked_elements_of_different_lengths(tmp_path):
    path = edited(tmp_path, 'L = 0.25\nidl = 0.0\nodl = 0.05\nidr = 0.0\nodr = 0.05\nn = 3',
                  'L = 0.3\nidl = 0.0\nodl = 0.05\nidr = 0.0\nodr = 0.05\nn = 2')
    with pytest.raises(ModelError, match="'Shaft Element 3': L = 0.3 m differs"):
        read_ross(path)


def test_unknown_and_refused_elements(tmp_path):
    extra = '\n["CrackElement_Crack 0"]\nn = 2\ndepth = 0.1\n'
    path = tmp_path / "rotor.toml"
    path.write_text((DATA / "rotor_example.toml").read_text() + extra)
    with pytest.raises(ModelError, match="CrackElement 'Crack 0': unknown element kind"):
        read_ross(path)
    for kind, match in (("MagneticBearingElement", "magnetic bearings"),
                        ("GearElement", "gears"), ("MotorElement", "motors")):
        path.write_text((DATA / "rotor_example.toml").read_text()
                        + f'\n["{kind}_X 0"]\nn = 2\ntag = "X 0"\n')
        with pytest.raises(ModelError, match=f"{kind} 'X 0': {match}"):
            read_ross(path)


def test_point_masses(tmp_path):
    """On a shaft node with ``mx = my``: a rigid disk of that mass (the shaft-line rotor's
    collar, checked against ROSS above); on a linked node or anisotropic: refused."""
    rotor = read("shaftline_example")
    collar = [d for d in rotor.disks if d.name == "Collar"]
    assert len(collar) == 1
    assert (collar[0].station, collar[0].mass_kg, collar[0].polar_inertia_kg_m2,
            collar[0].diametral_inertia_kg_m2) == (7, 3.0, 0.0, 0.0)
    path = tmp_path / "rotor.toml"
    base = (DATA / "rotor_example.toml").read_text()
    for section, match in (('n = 9\nm = 1.0\ntag = "P"', "node 9 is not a shaft node"),
                           ('n = 2\nmx = 1.0\nmy = 2.0\ntag = "P"', "mx = 1 kg differs")):
        path.write_text(base + "\n[PointMass_P]\n" + section + "\n")
        with pytest.raises(ModelError, match=f"PointMass 'P': {match}"):
            read_ross(path)


@pytest.mark.parametrize("old, new, match", [
    ('rotor_type = "Rotor"', 'rotor_type = "MultiRotor"', "rotor_type 'MultiRotor'"),
    ('ross_version = "3.2.0"', 'ross_version = "1.5.0"', "ROSS 1.5.0; this reader reads"),
    ("axial_force = 0", "axial_force = 100.0", "'Shaft Element 0': a nonzero axial_force"),
    ("torque = 0", "torque = 5", "'Shaft Element 0': a nonzero torque"),
    ('shear_method_calc = "cowper"', 'shear_method_calc = "hutchinson"',
     "shear_method_calc 'hutchinson'"),
    ("shear_effects = true", "shear_effects = false",
     "'Shaft Element 1': shear_effects = true differs"),
    ('tag = "Bearing 0"', 'tag = "Bearing 0"\nn_link = 7', "'Bearing 0': n_link = 7"),
    ("n = 2\nm = 32", "n = 12\nm = 32", "DiskElement 'Disk 0': node 12 is not on the shaft"),
    ("idl = 0.0", "idl = 0.06", "'Shaft Element 0'.*inner_diameter_m must be smaller"),
    ("default_damping_ratio = 0.0", "modal_damping_ratio = [0.01]", "modal_damping_ratio"),
    ("scale_factor = 1.0", "scale_factor = 1.0\nwobble = 3", "'Disk 0': unknown key"),
    ('tag = "Bearing 0"', 'tag = "Bearing 0"\nspeed = [0.0, 100.0]',
     r"'Bearing 0': kxx has shape \(1,\); its axes \(speed, frequency\) make \(2,\)"),
])
def test_refused_by_name(tmp_path, old, new, match):
    with pytest.raises(ModelError, match=match):
        read_ross(edited(tmp_path, old, new))


def test_another_3x_version_is_read_with_a_warning(tmp_path):
    path = edited(tmp_path, 'ross_version = "3.2.0"', 'ross_version = "3.1.0"')
    with pytest.warns(BladeshaftWarning, match="ROSS 3.1.0; read as the format of ROSS 3.2"):
        rotor = read_ross(path)
    assert rotor.n_stations == 7


def test_element_damping_becomes_stationary_shaft_damping(tmp_path):
    path = edited(tmp_path, "alpha = 0.0\nbeta = 0.0\n\n[", "alpha = 2.0\nbeta = 1e-6\n\n[",
                  count=-1)
    text = path.read_text()
    # the [parameters] table's alpha, beta stay 0: the six elements' are the damping
    assert text.count("alpha = 2.0") == 6
    rotor = read_ross(path)
    assert rotor.rayleigh_damping is None
    d = rotor.shaft_damping
    assert (d.alpha_1_s, d.beta_s, d.frame) == (2.0, 1e-6, "stationary")
    path.write_text(text.replace("alpha = 2.0", "alpha = 3.0", 1))
    with pytest.raises(ModelError, match="element damping must be the same on every element"):
        read_ross(path)


def test_the_file_is_never_executed(tmp_path):
    """A section naming a Python object is an unknown element, not a call."""
    path = tmp_path / "rotor.toml"
    path.write_text((DATA / "rotor_example.toml").read_text()
                    + '\n["os.system_x"]\nn = 0\ntag = "x"\n')
    with pytest.raises(ModelError, match="unknown element kind 'os.system'"):
        read_ross(path)


def test_a_json_save_reads_the_same(tmp_path):
    import tomllib

    doc = tomllib.loads((DATA / "rotor_example.toml").read_text())
    path = tmp_path / "rotor.json"
    path.write_text(json.dumps({"_note": "written by ROSS", **doc}))
    a, b = read_ross(path), read_ross(DATA / "rotor_example.toml")
    np.testing.assert_array_equal(a.shaft.mass, b.shaft.mass)
    shutil.copy(DATA / "rotor_example.toml", tmp_path / "copy.toml")
    assert read_ross(tmp_path / "copy.toml").n_stations == 7


# -- the model file: [shaft] kind = "ross" ------------------------------------------------
EXAMPLE = Path(__file__).parents[1] / "examples" / "ross_fan"


def ross_model(tmp_path, extra: str = "", disk: str | None = None) -> Path:
    shutil.copy(EXAMPLE / "rotor.toml", tmp_path / "rotor.toml")
    disk = disk if disk is not None else (
        f'[[disk]]\nreplaces = "Disk 1"\nmodes = "{EXAMPLE.parent / "lumped_fan" / "disk.npz"}"'
        '\nname = "fan"\n')
    path = tmp_path / "model.toml"
    path.write_text('[shaft]\nkind = "ross"\nfile = "rotor.toml"\n\n' + disk + extra
                    + '\n[analysis]\nspeeds_rad_s = {start = 0.0, stop = 600.0, num = 13}\n'
                    'engine_orders = 2\n')
    return path


def test_the_example_replaces_a_ross_disk_by_the_bladed_fan():
    from bladeshaft.inputs import load_disk_npz, load_model
    from bladeshaft.model import MountedDisk
    from bladeshaft.shaft import RigidDisk

    rotor = load_model(EXAMPLE / "model.toml").rotor
    ross = read_ross(EXAMPLE / "rotor.toml")
    np.testing.assert_array_equal(rotor.shaft.stiffness, ross.shaft.stiffness)
    assert [type(d) for d in rotor.disks] == [RigidDisk, MountedDisk]
    assert rotor.disks[0] is not None and rotor.disks[0].name == "Disk_0"
    fan = rotor.disks[1]
    assert (fan.station, fan.name) == (ross.disks[1].station, "fan") == (4, "fan")
    assert fan.disk.total_mass_kg == pytest.approx(
        load_disk_npz(EXAMPLE.parent / "lumped_fan" / "disk.npz").total_mass_kg, rel=1e-15)
    assert len(rotor.bearings) == 2 and rotor.rayleigh_damping is None


def test_check_and_the_main_job_on_a_ross_model(tmp_path, capsys):
    from bladeshaft.cli import main

    path = ross_model(tmp_path)
    assert main(["check", str(path)]) == 0
    printed = capsys.readouterr().out
    assert "disk 1 'fan': flexible, station 4, 24 blades" in printed
    assert "disk 0 'Disk_0': rigid, station 2, 32.59 kg" in printed
    assert main(["analyze", str(path), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    doc = json.loads((tmp_path / "out" / "results.json").read_text())
    assert [(d["station"], d["kind"]) for d in doc["model"]["disks"]] == [(2, "rigid"),
                                                                           (4, "flexible")]
    assert doc["model"]["rotor_rayleigh_damping"] is None
    # rigid shaft line at rest: the ROSS rotor's first pair (14.61, 15.32 Hz, ROSS's own
    # 91.80 and 96.29 rad/s) drops to 9.31, 9.76 Hz under the 156 kg fan (32.6 kg before)
    ross_hz = np.array(REF["rotors"]["rotor_example"]["modes"][0]["wd_rad_s"][:2]) / (2 * np.pi)
    np.testing.assert_allclose(ross_hz, [14.61, 15.32], atol=0.005)
    # the README's numbers ("From a ROSS rotor"): the tilt pair of the fan at 15.19/15.97 Hz,
    # the fan's first pair (80.15 Hz hub clamped) at 107.3/107.6 Hz; backward tilt 1.4 Hz
    # at 600 rad/s (guards: the physics is checked against ROSS above)
    np.testing.assert_allclose(np.sort(doc["frequency_hz"][0])[:8],
                               [9.31, 9.76, 15.19, 15.97, 51.93, 54.23, 107.34, 107.58],
                               atol=0.005)
    assert np.sort(doc["frequency_hz"][-1])[0] == pytest.approx(1.4, abs=0.05)


@pytest.mark.parametrize("extra, disk, match", [
    ("", '[[disk]]\nreplaces = "Disk 9"\nmass = 1.0\n', r"one of \['Disk 0', 'Disk 1'\]"),
    ("", '[[disk]]\nreplaces = "Disk 1"\nstation = 3\nmass = 1.0\n', "not both"),
    ("", '[[disk]]\nreplaces = "Disk 1"\nmass = 1.0\n[[disk]]\nreplaces = "Disk_1"\n'
         'mass = 2.0\n', "replaced twice"),
    ("\n[rotor]\nrayleigh_damping = {alpha_1_s = 1.0, frame = 'rotating'}\n", "",
     r"unknown key\(s\) \['frame'\] in rotor.rayleigh_damping"),
])
def test_ross_model_file_refusals(tmp_path, extra, disk, match):
    from bladeshaft.inputs import load_model

    with pytest.raises(ModelError, match=match):
        load_model(ross_model(tmp_path, extra, disk))


def test_ross_model_file_extra_keys_and_damping(tmp_path):
    from bladeshaft.inputs import load_model

    path = ross_model(tmp_path, disk="")
    path.write_text(path.read_text().replace('file = "rotor.toml"',
                                             'file = "rotor.toml"\nshear = true'))
    with pytest.raises(ModelError, match=r"shaft key\(s\) \['shear'\] do not apply to kind "
                                         "= 'ross'"):
        load_model(path)
    # rotor damping from the model file when the ROSS file has none; bearings added
    path = ross_model(tmp_path, disk="", extra="\n[rotor]\nrayleigh_damping = {alpha_1_s = "
                      "2.0, beta_s = 1e-5}\n\n[[bearing]]\nstation = 3\nkxx = 1e5\n")
    rotor = load_model(path).rotor
    assert rotor.rayleigh_damping == RotorRayleighDamping(2.0, 1e-5)
    assert [b.name for b in rotor.bearings] == ["Bearing_0", "Bearing_1", None]
    damped = tmp_path / "damped"
    damped.mkdir()
    shutil.copy(DATA / "rotor_example_with_damping.toml", damped / "rotor.toml")
    text = path.read_text()
    (damped / "model.toml").write_text(text.replace("[[bearing]]\nstation = 3", "[[bearing]]\n"
                                                    "station = 30"))
    with pytest.raises(ModelError, match="the ROSS file gives the rotor's alpha, beta"):
        load_model(damped / "model.toml")


def test_check_prints_the_ross_file_s_rotor_damping(tmp_path, capsys):
    from bladeshaft.cli import main

    shutil.copy(DATA / "rotor_example_with_damping.toml", tmp_path / "rotor.toml")
    path = tmp_path / "model.toml"
    path.write_text('[shaft]\nkind = "ross"\nfile = "rotor.toml"\n\n[analysis]\n'
                    "speeds_rad_s = [0.0, 500.0]\n")
    assert main(["check", str(path)]) == 0
    printed = capsys.readouterr().out
    assert "rotor damping: alpha 8.0501 1/s, beta 1e-05 s" in printed
    assert "disk 0 'Disk_0': rigid, station 12, 2.638 kg" in printed


def test_the_band_solver_sees_the_rotor_damping_as_the_dense_one():
    """The band solver (``campbell`` with ``n_modes`` on a rotor of 136 coordinates, its
    sparse shift-invert path) gets ROSS's modes of the damping example too (measured 2.9e-10,
    the dense solve's 2.5e-10: the same conditioning); the forced response above already
    takes its sparse path there (136 >= SPARSE_MIN_ORDER)."""
    from bladeshaft.sweep import campbell

    rotor = read("rotor_example_with_damping")
    ref = REF["rotors"]["rotor_example_with_damping"]["modes"]
    speeds = np.array([r["speed_rad_s"] for r in ref])
    with single_threaded_blas():
        sweep = campbell(rotor, speeds, n_modes=16, solver="band")
    lam = sweep.growth_rate_1_s + 2j * np.pi * sweep.frequency_hz
    for ours, record in zip(lam, ref, strict=True):
        ours = ours[np.isfinite(ours) & (ours.imag > 0)]
        ours = ours[np.argsort(np.abs(ours), kind="stable")[:N_MODES]]
        ross = np.array(record["real_1_s"]) + 1j * np.array(record["wd_rad_s"])
        nearest = np.argmin(np.abs(ours[:, None] - ross[None, :]), axis=1)
        assert np.unique(nearest).size == N_MODES
        assert np.max(np.abs(ours.imag / ross[nearest].imag - 1)) < TOLERANCE[
            "rotor_example_with_damping"][0]


@pytest.mark.slow  # about 24 s (two tracked sweeps, one matched); the same ROSS modes are
# checked by test_lateral_modes_match_ross[shaftline_example], campbell's matched and
# synchronous whirl against ROSS by tests/test_matched_whirl.py
def test_campbell_of_a_ross_rotor_with_a_whirl_frequency_table():
    """The shaft-line rotor's seal is tabulated against whirl frequency: ROSS's ``run_modal``
    default (stored) evaluates it at the speed, which is ``campbell(...,
    bearing_frequency="synchronous")`` (the default ``"matched"`` is ROSS's
    ``matched_whirl=True`` instead, and differs). Measured: synchronous 3.7e-13 (the 6 lowest
    at each speed), matched 1.4e-2 away from ROSS's synchronous modes."""
    from bladeshaft.sweep import campbell

    rotor = read("shaftline_example")
    ref = REF["rotors"]["shaftline_example"]["modes"]
    speeds = np.array([r["speed_rad_s"] for r in ref])
    lam = {}
    for how in ("synchronous", "matched"):
        with single_threaded_blas(), warnings.catch_warnings():
            # the curves' tracking between the three speeds is not what is compared here
            warnings.filterwarnings("ignore", "mode tracking", BladeshaftWarning)
            sweep = campbell(rotor, speeds, n_modes=N_MODES, bearing_frequency=how)
        lam[how] = sweep.growth_rate_1_s + 2j * np.pi * sweep.frequency_hz
    worst = {how: 0.0 for how in lam}
    for i, record in enumerate(ref):
        ross = np.array(record["real_1_s"]) + 1j * np.array(record["wd_rad_s"])
        for how, values in lam.items():
            ours = values[i][np.isfinite(values[i]) & (values[i].imag > 0)]
            ours = ours[np.argsort(np.abs(ours), kind="stable")][:N_MODES // 2]
            nearest = np.argmin(np.abs(ours[:, None] - ross[None, :]), axis=1)
            worst[how] = max(worst[how], float(np.max(np.abs(ours.imag / ross[nearest].imag
                                                              - 1))))
    assert worst["synchronous"] < TOLERANCE["shaftline_example"][0], worst
    assert worst["matched"] > 1e-3, worst  # the seal's table does depend on the frequency

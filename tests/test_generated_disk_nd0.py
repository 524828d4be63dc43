"""``generator = "fe"`` with ``[analysis] motion`` not lateral: the FE disk's ND = 0 set.

The set itself is validated in ``tests/fe/test_fe_nd0.py`` (full-annulus and full-order
references); here: the model file brings it (``nd0_n_modes``, default ``n_modes``), the
rotor equals the one built by hand in Python from :func:`bladeshaft.fe.build_nd0`, the
cache holds the set under its own key (a rerun reads it; another ``nd0_n_modes``, other
parameters or ``cache = false`` rebuild it; a lateral run neither builds nor reads it),
and ``check`` lists its frequencies.
"""

import copy

import numpy as np
import pytest

from bladeshaft import fe
from bladeshaft.analysis import model_summary_lines
from bladeshaft.disk_nd0 import ZeroNodalDiameterModes
from bladeshaft.errors import ModelError
from bladeshaft.inputs import model_from_mapping
from bladeshaft.inputs.disk_npz import disk_from_arrays
from bladeshaft.inputs.generated_disk import fe_params
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.torsional_axial import assemble_torsional_axial

FE_DISK = {"station": 1, "name": "fan", "generator": "fe", "n_blades": 3, "n_modes": 2,
           "nd0_n_modes": 3,
           "geometry": {"hub_radius_m": 0.05, "rim_radius_m": 0.2, "thickness_m": 0.08,
                        "axial_offset_m": 0.02},
           "blade": {"span_m": 0.25, "chord_m": 0.06, "thickness_m": 0.006,
                     "stagger_rad": 0.4},
           "mesh": {"n_radial": 1, "n_span": 2, "n_chord": 1}}


def doc_of(disk=None, motion="torsional_axial"):
    # the thrust and torsional restraints only where the motion solves them (the lateral
    # motion refuses those keys)
    axial = {} if motion == "lateral" else {"kzz": 3.0e5, "torsional_stiffness_n_m_rad": 40.0}
    return {"shaft": {"kind": "beam", "positions_m": [0.0, 0.5], "outer_diameter_m": 0.02,
                      "inner_diameter_m": 0.0, "youngs_modulus_pa": 2.0e9,
                      "shear_modulus_pa": 0.8e9, "density_kg_m3": 0.0},
            "bearing": [{"station": 0, "clamped": True},
                        {"station": 1, "kxx": 1e6, "kyy": 1e6, **axial}],
            "disk": [copy.deepcopy(FE_DISK if disk is None else disk)],
            "analysis": {"speeds_rad_s": [0.0, 300.0], "motion": motion}}


@pytest.fixture()
def counted(monkeypatch, tmp_path):
    """The FE builds counted; the cache in a fresh folder."""
    monkeypatch.setenv("BLADESHAFT_CACHE_DIR", str(tmp_path / "cache"))
    calls = []
    real = fe.build_nd0

    def build_nd0(params, n_modes, **options):
        calls.append(n_modes)
        return real(params, n_modes, **options)

    monkeypatch.setattr(fe, "build_nd0", build_nd0)
    return calls


def load(doc, tmp_path):
    return model_from_mapping(doc, path=tmp_path / "model.toml")


def test_the_file_brings_the_generators_nd0_set(counted, tmp_path):
    model = load(doc_of(), tmp_path)
    mounted = model.rotor.disks[0]
    assert mounted.nd0.n_modes == 3 and mounted.disk.n_modes == 2
    # normalized against the disk's own consistent mass
    assert (mounted.nd0.mass_matrix != mounted.disk.mass_matrix).nnz == 0
    params = fe_params({k: v for k, v in FE_DISK.items() if k not in ("station", "name")})
    disk = disk_from_arrays(fe.build_disk(params, 2))
    data = fe.build_nd0(params, 3)
    nd0 = ZeroNodalDiameterModes(disk.nodes, disk.mass, np.moveaxis(data["nd0_modes"], 0, -1),
                                 data["nd0_frequency_hz"], data["nd0_geometric_stiffness"],
                                 disk.mass_matrix)
    by_hand = Rotor(shaft=model.rotor.shaft, bearings=model.rotor.bearings,
                    disks=[MountedDisk(1, disk, "fan", nd0=nd0)])
    for speed in (0.0, 300.0):
        a = assemble_torsional_axial(model.rotor, speed)
        b = assemble_torsional_axial(by_hand, speed)
        assert a.coordinates == b.coordinates and "fan.q0_3" in a.coordinates
        for key in ("mass", "damping", "stiffness"):
            # ARPACK's random start: two builds of the same modes agree to ~1e-10
            x, y = getattr(a, key), getattr(b, key)
            np.testing.assert_allclose(x, y, rtol=0, atol=1e-8 * np.abs(y).max())
    lines = model_summary_lines(model, estimate=False)
    expected = ", ".join(f"{f:.4g}" for f in mounted.nd0.frequencies_hz)
    assert any(f"3 ND = 0 mode(s) at {expected} Hz" in line for line in lines), lines


def test_the_set_is_cached_under_its_own_key(counted, tmp_path):
    first = load(doc_of(), tmp_path).rotor.disks[0].nd0
    assert counted == [3]
    again = load(doc_of(), tmp_path).rotor.disks[0].nd0          # read from the cache
    assert counted == [3]
    np.testing.assert_array_equal(again.modes, first.modes)
    np.testing.assert_array_equal(again.geometric, first.geometric)
    np.testing.assert_array_equal(again.frequencies_hz, first.frequencies_hz)
    more = load(doc_of({**FE_DISK, "nd0_n_modes": 4}), tmp_path).rotor.disks[0].nd0
    assert counted == [3, 4] and more.n_modes == 4
    np.testing.assert_allclose(more.frequencies_hz[:3], first.frequencies_hz, rtol=1e-9)
    other = {**FE_DISK, "blade": {**FE_DISK["blade"], "stagger_rad": 0.5}}
    assert load(doc_of(other), tmp_path).rotor.disks[0].nd0.n_modes == 3
    assert counted == [3, 4, 3]
    # a lateral run neither builds nor reads the set
    assert load(doc_of(motion="lateral"), tmp_path).rotor.disks[0].nd0 is None
    assert counted == [3, 4, 3]
    uncached = {**FE_DISK, "cache": False}
    load(doc_of(uncached), tmp_path)
    load(doc_of(uncached), tmp_path)
    assert counted == [3, 4, 3, 3, 3]


def test_nd0_n_modes_defaults_to_n_modes_and_is_checked(counted, tmp_path):
    plain = {k: v for k, v in FE_DISK.items() if k != "nd0_n_modes"}
    assert load(doc_of(plain), tmp_path).rotor.disks[0].nd0.n_modes == 2
    for motion in ("torsional_axial", "lateral"):   # checked whatever the motion
        with pytest.raises(ModelError, match=r"\[\[disk\]\] #1: disk.nd0_n_modes must be an "
                                             r"integer in 1 \.\.\. 1000; got 0"):
            load(doc_of({**FE_DISK, "nd0_n_modes": 0}, motion), tmp_path)

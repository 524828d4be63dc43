"""``[disk] generator = "fe"``: the FE disk built from the model file, and its cache."""

import json

import numpy as np
import pytest

from bladeshaft.cli import main
from bladeshaft.errors import ModelError
from bladeshaft.io import load_model

MODEL = """
[disk]
generator = "fe"
n_blades = 3
n_modes = 2
[disk.geometry]
hub_radius_m = 0.05
rim_radius_m = 0.2
thickness_m = 0.08
axial_offset_m = 0.02
[disk.blade]
span_m = 0.25
chord_m = 0.06
thickness_m = 0.006
stagger_rad = 0.4
[disk.mesh]
n_radial = 1
n_span = 2
n_chord = 1
[shaft]
kind = "cantilever"
EI = 2.0e4
length = 0.5
[analysis]
speeds_rad_s = [0.0, 150.0, 300.0]
[convergence]
speed_rad_s = 300.0
[interference]
speeds_rad_s = [300.0]
n_modes = 2
"""


@pytest.fixture()
def model_path(tmp_path):
    path = tmp_path / "model.toml"
    path.write_text(MODEL)
    return path


def test_generated_disk_runs_like_a_file_disk_and_is_cached(model_path, tmp_path, monkeypatch):
    out = tmp_path / "out"
    assert main(["analyze", str(model_path), "--out", str(out), "--quiet"]) == 0
    doc = json.loads((out / "results.json").read_text())
    assert np.shape(doc["frequency_hz"]) == (3, 8)
    assert np.shape(doc["interference"]["frequency_hz"]) == (1, 2, 2)  # speed, ND 0..1, mode
    assert (out / "interference_300rad_s.png").exists()
    assert (out / "convergence_modes.png").exists()
    cached = list((tmp_path / ".bladeshaft_cache").glob("fe-*.npz"))
    assert len(cached) == 1

    from bladeshaft import fe

    def no_build(*args, **kwargs):
        raise AssertionError("the FE model was rebuilt although it is cached")

    monkeypatch.setattr(fe, "build_disk", no_build)
    spec = load_model(model_path)
    assert spec.rotor.disk.n_modes == 2
    # a change of geometry is a new cache entry, not a stale hit
    model_path.write_text(MODEL.replace("span_m = 0.25", "span_m = 0.24"))
    with pytest.raises(AssertionError, match="rebuilt"):
        load_model(model_path)


@pytest.mark.parametrize("old, new, message", [
    ("span_m = 0.25", "span = 0.25", r"unknown key\(s\) \['span'\] in \[disk.blade\]"),
    ('generator = "fe"', 'generator = "ansys"', r"disk.generator must be 'fe'"),
    ("n_blades = 3", "n_blades = 2", r"n_blades"),
    ("chord_m = 0.06", "chord_m = 0.6", r"blade root footprint must fit"),
    ("stagger_rad = 0.4", "stagger_rad = true", r"disk.blade.stagger_rad must be a number"),
])
def test_bad_generator_input(model_path, old, new, message):
    model_path.write_text(MODEL.replace(old, new))
    with pytest.raises(ModelError, match=message):
        load_model(model_path)


def test_interference_needs_the_fe_generator(tmp_path):
    from bladeshaft.io import save_disk_npz
    from tests.disks import beam_rotor_disk

    d = beam_rotor_disk(n_blades=3, n_elements=4, n_modes=1, hub_radius=0.2)
    save_disk_npz(tmp_path / "disk.npz", dict(n_blades=3, nodes=d.nodes, mass=d.mass,
                                              frequency_hz=d.frequency_hz, modes=d.modes))
    (tmp_path / "m.toml").write_text(
        '[disk]\nmodes = "disk.npz"\n[shaft]\nkind = "rigid"\n[analysis]\nspeeds_rad_s = [0.0]\n'
        "[interference]\nspeeds_rad_s = [0.0]\n")
    with pytest.raises(ModelError, match=r"\[interference\] needs the built-in FE disk"):
        load_model(tmp_path / "m.toml")

"""The main job's band (issue 15, item 5): a whole rotor of order >= 120 computes only a
band, by default the modes an engine-order line can cross, and says so in results.json.

The reference is the full-order dense spectrum of the same rotor at each speed
(``tests/test_band.py``'s :func:`full_spectrum`), independent of the band solver.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from bladeshaft.analysis import analyze
from bladeshaft.errors import ModelError
from bladeshaft.inputs import load_model
from bladeshaft.inputs.model_file import DEFAULT_BAND_MARGIN
from tests.test_band import full_spectrum

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"
N_EL = 30
TOP_RAD_S = 400.0
ORDERS = (1, 2)


def write_model(folder: Path, extra: str = "") -> Path:
    """Three identical fans (3 pairs each) on a 30-element shaft: order 142."""
    positions = ", ".join(f"{x:.6f}" for x in np.linspace(0.0, 1.5, N_EL + 1))
    disks = "".join(f"""
[[disk]]
station = {s}
modes = "{FAN.as_posix()}"
n_modes = 3
""" for s in (9, 15, 21))
    text = f"""
[shaft]
kind = "beam"
positions_m = [{positions}]
outer_diameter_m = 0.12
inner_diameter_m = 0.08
youngs_modulus_pa = 211e9
shear_modulus_pa = 81.2e9
density_kg_m3 = 7810.0
shear = true

[[bearing]]
station = 0
kxx = 1.5e8
kyy = 2.5e8
cxx = 3.0e3
cyy = 4.0e3

[[bearing]]
station = {N_EL}
kxx = 2.0e8
kyy = 2.0e8
{disks}
[analysis]
speeds_rad_s = [{', '.join(f'{x:g}' for x in np.linspace(0.0, TOP_RAD_S, 9))}]
engine_orders = {list(ORDERS)}
{extra}
"""
    path = folder / "model.toml"
    path.write_text(text)
    return path


def reported(out: Path) -> dict:
    return json.loads((out / "results.json").read_text())


def test_default_band_is_every_mode_an_engine_order_line_can_cross(tmp_path):
    model = write_model(tmp_path)
    spec = load_model(model)
    assert spec.rotor.n_dof == 142
    analyze(model, tmp_path / "out", plots=False)
    doc = reported(tmp_path / "out")
    top_hz = DEFAULT_BAND_MARGIN * max(ORDERS) * TOP_RAD_S / (2 * np.pi)
    assert doc["status"] == "complete"
    assert doc["band"] == {"solver": "band", "n_modes": None,
                           "max_frequency_hz": pytest.approx(top_hz), "default": True}
    for i, speed in enumerate(doc["speed_rad_s"]):
        full = full_spectrum(spec.rotor, speed)
        want = np.sort(full.imag[np.abs(full) <= 2 * np.pi * top_hz]) / (2 * np.pi)
        # rows are as wide as the widest (null where a speed's band holds fewer modes)
        got = np.array([f for f in doc["frequency_hz"][i] if f is not None])
        assert got.size == want.size, speed
        assert np.max(np.abs(got - want) / want) <= 1e-8
    methods = doc["verification"]["count_method"]
    assert methods[0] == methods[-1] == "argument principle"


@pytest.mark.slow  # two main jobs, about 12 s: the band = dense physics is
# tests/test_band.py's (test_band_is_the_lowest_modes_of_the_full_model), the main job's
# band path test_default_band_is_every_mode_an_engine_order_line_can_cross
def test_n_modes_band_and_dense_solver_in_the_model_file(tmp_path):
    banded = write_model(tmp_path, "n_modes = 10")
    analyze(banded, tmp_path / "band", plots=False)
    doc = reported(tmp_path / "band")
    assert doc["band"] == {"solver": "band", "n_modes": 10, "max_frequency_hz": None,
                           "default": False}
    assert {len(row) for row in doc["frequency_hz"]} == {10}
    dense_folder = tmp_path / "dense"
    dense_folder.mkdir()
    dense = write_model(dense_folder, 'n_modes = 10\nsolver = "dense"')
    analyze(dense, tmp_path / "dense_out", plots=False)
    ref = reported(tmp_path / "dense_out")
    assert ref["band"]["solver"] == "dense"
    assert set(ref["verification"]["count_method"]) == {"every mode solved"}
    np.testing.assert_allclose(np.array(doc["frequency_hz"]), np.array(ref["frequency_hz"]),
                               rtol=1e-8)


def test_solver_key_is_validated(tmp_path):
    model = write_model(tmp_path, 'solver = "sparse"')
    with pytest.raises(ModelError, match=r"analysis\.solver"):
        load_model(model)

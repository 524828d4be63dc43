"""The optional ND = 0 set of ``disk.npz`` (``nd0_frequency_hz``, ``nd0_modes``, ...).

A file written with the truss's ND = 0 set reads back into the same set (any normalization:
scaled modes give the same integrals to round-off), the lateral disk of the same file is the
one without the set, bit for bit, and incomplete or inconsistent sets are refused by name.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from bladeshaft import truss as lumped
from bladeshaft.errors import ModelError
from bladeshaft.inputs import load_disk_npz, save_disk_npz
from bladeshaft.inputs.disk_npz import load_disk_nd0, nd0_arrays
from tests.disks import tiny_truss


def test_the_nd0_set_round_trips_through_disk_npz(tmp_path):
    truss = tiny_truss(5, 3)
    data = lumped.hub_fixed_modes(truss, 2)
    nd0 = lumped.hub_fixed_nd0_modes(truss)
    extra = nd0_arrays(nd0)
    scale = np.linspace(0.5, 3.0, nd0.n_modes)          # any normalization
    extra["nd0_modes"] = extra["nd0_modes"] * scale[:, None, None]
    extra["nd0_geometric_stiffness"] = (extra["nd0_geometric_stiffness"]
                                        * np.outer(scale, scale))
    plain = save_disk_npz(tmp_path / "plain.npz", data)
    both = save_disk_npz(tmp_path / "both.npz", {**data, **extra})
    read = load_disk_nd0(both)
    for key in ("mass", "gyroscopic", "softening"):
        np.testing.assert_allclose(read.integrals[key], nd0.integrals[key], rtol=0,
                                   atol=1e-13 * np.abs(nd0.integrals[key]).max())
    np.testing.assert_allclose(read.geometric, nd0.geometric, rtol=1e-13,
                               atol=1e-13 * np.abs(nd0.geometric).max())
    np.testing.assert_array_equal(read.frequencies_hz, nd0.frequencies_hz)
    a, b = load_disk_npz(plain), load_disk_npz(both)
    for key in ("mass", "gyroscopic", "softening", "elastic"):
        assert np.array_equal(getattr(a.integrals, key), getattr(b.integrals, key))


def test_bad_nd0_sets_are_refused_by_name(tmp_path):
    truss = tiny_truss(4, 3)
    data = lumped.hub_fixed_modes(truss, 1)
    extra = nd0_arrays(lumped.hub_fixed_nd0_modes(truss))
    path = save_disk_npz(tmp_path / "none.npz", data)
    with pytest.raises(ModelError, match="no ND = 0 set"):
        load_disk_nd0(path)
    path = save_disk_npz(tmp_path / "half.npz", {**data, "nd0_modes": extra["nd0_modes"]})
    with pytest.raises(ModelError, match=r"needs both nd0_frequency_hz and nd0_modes"):
        load_disk_nd0(path)
    bad = {**data, **extra, "nd0_modes": extra["nd0_modes"][:, :-1]}
    path = save_disk_npz(tmp_path / "shape.npz", bad)
    with pytest.raises(ModelError, match="nd0_modes"):
        load_disk_nd0(path)


def test_a_consistent_mass_matrix_normalizes_the_set(tmp_path):
    """An FE file's set is normalized against its consistent mass (here the lumped masses'
    own diagonal, so the same integrals to round-off)."""
    truss = tiny_truss(4, 3)
    data = lumped.hub_fixed_modes(truss, 1)
    nd0 = lumped.hub_fixed_nd0_modes(truss)
    extra = nd0_arrays(nd0)
    extra["nd0_modes"] = 2.5 * extra["nd0_modes"]          # any normalization
    consistent = {**data, **extra, "mass_matrix": sp.diags(np.asarray(truss.mass)).tocsr()}
    read = load_disk_nd0(save_disk_npz(tmp_path / "consistent.npz", consistent))
    assert read.mass_matrix is not None
    for key, value in nd0.integrals.items():
        np.testing.assert_allclose(read.integrals[key], value, rtol=0,
                                   atol=1e-12 * np.abs(value).max())

"""Result and model objects are immutable as documented: read-only arrays, no == traps."""

from pathlib import Path

import numpy as np
import pytest

from bladeshaft import Rotor, Shaft, assemble, campbell, load_disk_npz, natural_modes

FAN = Path(__file__).parents[1] / "examples" / "lumped_fan" / "disk.npz"


@pytest.fixture(scope="module")
def objects():
    disk = load_disk_npz(FAN).truncated(2)
    rotor = Rotor(disk, Shaft.cantilever(5.6e6, 0.889))
    mats = assemble(rotor, 200.0)
    return {"disk": disk, "rotor": rotor, "matrices": mats, "solution": natural_modes(mats),
            "sweep": campbell(rotor, [0.0, 100.0]), "integrals": disk.integrals}


@pytest.mark.parametrize("name", ["disk", "rotor", "matrices", "solution", "sweep",
                                  "integrals"])
def test_arrays_are_read_only_and_equality_is_identity(objects, name):
    obj = objects[name]
    arrays = [v for v in vars(obj).values() if isinstance(v, np.ndarray)]
    assert arrays or name == "rotor"
    for a in arrays:
        assert not a.flags.writeable
        with pytest.raises(ValueError):
            a[...] = 0
    assert obj == obj and obj != object()  # no "truth value of an array" error
    with pytest.raises(AttributeError):
        obj.frame = "changed"  # frozen


def test_truncation_is_explicit_and_shares_the_parents_integrals(objects):
    disk = objects["disk"]
    parent = disk.truncated_from
    assert parent is not None and parent.n_modes > disk.n_modes
    n = 4 + 2 * disk.n_modes
    np.testing.assert_array_equal(disk.integrals.mass, parent.integrals.mass[:n, :n])
    assert np.shares_memory(disk.integrals.mass, parent.integrals.mass)

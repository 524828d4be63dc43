"""The ANSYS importer's ND = 0 modes: the harmonic-index-0 sets of the real MAPDL file.

The file (``tests/data/ansys/file_cyclic.rst``, see ``test_ansys.py``) holds six
harmonic-index-0 modes (670386 ... 1347919 Hz). References: the file's own frequencies,
ansys-mapdl-reader's own full-rotor expansion of each set, MAPDL's mass normalization
against the consistent mass built here, and (as the ND = 1 import is tested on a stiff
shaft) the limit of stiff axial/torsional springs: the coupled disk's frequencies approach
the file's hub-clamped ones, the error falling as 1 / k.
"""

import dataclasses
import shutil
from pathlib import Path

import ansys.mapdl.reader as mapdl_reader  # the ``ansys`` extra: CI installs it, no skip
import numpy as np
import pytest
from ansys.mapdl.reader.rst import Result
from scipy.spatial import cKDTree

from bladeshaft.analysis import model_summary_lines
from bladeshaft.errors import ModelError
from bladeshaft.inputs import load_model
from bladeshaft.inputs.ansys_rst import disk_from_sector, load_disk_rst_nd0, read_cyclic_rst
from bladeshaft.inputs.disk_npz import disk_from_arrays, nd0_from_arrays
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.shaft import BeamShaft, Bearing
from bladeshaft.symmetry import rotation_z
from bladeshaft.torsional_axial import assemble_torsional_axial, torsional_axial_modes

RST = Path(__file__).parents[1] / "data" / "ansys" / "file_cyclic.rst"
N_SECTORS = 8


@pytest.fixture(scope="module")
def sector():
    return read_cyclic_rst(RST, nd0=True)


@pytest.fixture(scope="module")
def imported(sector):
    return disk_from_sector(sector)


@pytest.fixture(scope="module")
def nd0(imported):
    return nd0_from_arrays(imported.arrays, source=str(RST))


@pytest.fixture(scope="module")
def reader():
    return mapdl_reader.read_binary(str(RST))


def test_frequencies_are_the_files_harmonic_index_0_frequencies(reader, imported, nd0):
    hi = np.asarray(reader.harmonic_indices)
    freq = np.asarray(reader.time_values)
    np.testing.assert_allclose(nd0.frequencies_hz, np.sort(freq[hi == 0]), rtol=1e-14)
    assert nd0.n_modes == 6 and imported.nd0_sets.tolist() == [1, 2, 3, 4, 5, 6]
    # at rest, no prestress: the set has no geometric stiffness (docs: no stiffening)
    assert nd0.geometric is None


def test_lateral_import_is_unchanged_by_reading_the_nd0_sets(imported):
    plain = disk_from_sector(read_cyclic_rst(RST))
    assert set(imported.arrays) - set(plain.arrays) == {"nd0_frequency_hz", "nd0_modes"}
    for key, value in plain.arrays.items():
        assert np.array_equal(imported.arrays[key], value), key
    assert plain.nd0_sets is None


def test_expansion_matches_the_readers_own_and_is_sector_invariant(imported, reader, nd0):
    csys = reader.parse_coordinate_system()[reader._resultheader["csCord"]]["transformation matrix"]
    nodes_local = reader.mesh.nodes @ csys.T
    disk = disk_from_arrays(imported.arrays)
    tree = cKDTree(disk.nodes)
    modes = np.moveaxis(nd0.modes, -1, 0)                        # (b, P, 3), unit modal mass
    for n, rnum in enumerate(imported.nd0_sets - 1):
        _, a = Result.nodal_solution(reader, int(rnum))
        ref = reader._expand_cyclic_modal(a @ csys.T, 0 * a, 0, 0.0, False, True)   # (N, n, 3)
        scale = np.abs(ref).max()
        assert np.abs(ref.imag).max() == 0.0
        for j in range(N_SECTORS):
            pts = nodes_local @ rotation_z(j * 2 * np.pi / N_SECTORS).T
            pts[:, 2] -= imported.axial_origin_m
            dist, idx = tree.query(pts)
            assert dist.max() < 1e-9 * 4e-3
            assert np.abs(modes[n, idx] - ref[j].real).max() < 1e-9 * scale
    # every sector alike: the field at R(beta) x is R(beta) times the field at x
    beta = 2 * np.pi / N_SECTORS
    dist, image = tree.query(disk.nodes @ rotation_z(beta).T)
    assert dist.max() < 1e-9 * 4e-3
    np.testing.assert_allclose(modes[:, image], modes @ rotation_z(beta).T,
                               atol=1e-10 * np.abs(modes).max())
    assert imported.nd0_phase_residual < 1e-11
    assert imported.nd0_continuity_residual < 1e-11


def test_mass_normalization_and_hub(imported, nd0):
    # MAPDL's harmonic-0 modes, scaled 1 / sqrt(N), are orthonormal against the mass here
    assert imported.nd0_mass_normalization_error < 1e-9
    disk = disk_from_arrays(imported.arrays)
    gram = np.einsum("pin,pim->nm", nd0.modes,
                     (disk.mass_matrix @ nd0.modes.reshape(disk.n_points, -1))
                     .reshape(nd0.modes.shape))
    np.testing.assert_allclose(gram, np.eye(6), atol=1e-9)
    # zero on the hub (the clamped face found from the harmonic-index-1 modes)
    at_rest = np.abs(disk.modes).max(axis=(0, 1, 3)) == 0.0
    assert np.abs(nd0.modes[at_rest]).max() == 0.0
    # the hub block: the disk's mass axially, its polar moment (consistent mass) in twist
    pq = disk.nodes.copy()
    pq[:, 2] = 0.0
    np.testing.assert_allclose(np.diag(nd0.integrals["mass"])[:2],
                               [disk.total_mass_kg, np.sum(pq * (disk.mass_matrix @ pq))],
                               rtol=1e-12)


def _spring_rotor(disk, nd0, k_axial, k_twist):
    shaft = BeamShaft(positions_m=[0.0, 0.01], outer_diameter_m=1e-3, inner_diameter_m=0.0,
                      youngs_modulus_pa=1.0, shear_modulus_pa=1.0, density_kg_m3=0.0)
    return Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True),
                                        Bearing(1, kxx=1e9, kyy=1e9, kzz=k_axial,
                                                torsional_stiffness_n_m_rad=k_twist)],
                 disks=[MountedDisk(1, disk, "ring", nd0=nd0)])


def test_stiff_springs_approach_the_files_clamped_frequencies(imported, nd0):
    """At rest on axial/torsional springs k: the disk modes tend to the file's as 1 / k."""
    disk = disk_from_arrays(imported.arrays)
    w0 = 2 * np.pi * nd0.frequencies_hz
    m_hub = np.diag(nd0.integrals["mass"])[:2]
    base = m_hub * w0[0] ** 2            # the springs where a hub mode meets the first mode
    errors = []
    for factor in (1e2, 1e3, 1e4):
        rotor = _spring_rotor(disk, nd0, *(factor * base))
        f = np.sort(torsional_axial_modes(assemble_torsional_axial(rotor)).frequencies_hz)
        w = 2 * np.pi * f[:6]                                  # below the two hub modes
        errors.append(float(np.max(np.abs(w / w0 - 1))))
    assert errors[-1] < 1e-4, errors
    slope = np.polyfit(np.log([1e2, 1e3, 1e4]), np.log(errors), 1)[0]
    assert -1.1 < slope < -0.9, errors


def test_no_stiffening_is_exactly_no_geometric_term(imported, nd0):
    disk = disk_from_arrays(imported.arrays)
    rotor = _spring_rotor(disk, nd0, 1e10, 1e5)
    a = assemble_torsional_axial(rotor, 2e5, stiffening=True)
    b = assemble_torsional_axial(rotor, 2e5, stiffening=False)
    assert np.array_equal(a.stiffness, b.stiffness)


def test_a_mode_that_moves_on_the_hub_or_breaks_the_edge_condition_is_refused(sector):
    hub_node = int(np.flatnonzero(np.abs(sector.displacement).max(axis=(0, 2)) == 0.0)[0])
    moved = sector.nd0_displacement.copy()
    moved[2, hub_node] = 0.1 * np.abs(moved[2]).max()
    with pytest.raises(ModelError, match=r"result set 3 \(harmonic index 0.*not hub-fixed"):
        disk_from_sector(dataclasses.replace(sector, nd0_displacement=moved))
    imported = disk_from_sector(sector)
    low = np.isin(sector.node_numbers, imported.edge_nodes[:, 0])
    broken = sector.nd0_displacement.copy()
    broken[0, low] *= -1.0
    with pytest.raises(ModelError, match=r"harmonic-index-0 edge condition"):
        disk_from_sector(dataclasses.replace(sector, nd0_displacement=broken))


def test_model_file_brings_the_nd0_set_with_the_motion(tmp_path):
    shutil.copy(RST, tmp_path / "file_cyclic.rst")
    text = ('[shaft]\nkind = "beam"\npositions_m = [0.0, 0.01]\nouter_diameter_m = 1e-3\n'
            'inner_diameter_m = 0.0\nyoungs_modulus_pa = 2e11\nshear_modulus_pa = 8e10\n'
            'density_kg_m3 = 0.0\n'
            '[[bearing]]\nstation = 0\nclamped = true\n'
            '[[bearing]]\nstation = 1\nkxx = 1e9\nkyy = 1e9\nkzz = 1e10\n'
            'torsional_stiffness_n_m_rad = 1e5\n'
            '[[disk]]\nstation = 1\nname = "ring"\nmodes = "file_cyclic.rst"\n'
            '[disk.import]\nn_modes = 2\n'
            '[analysis]\nspeeds_rad_s = [0.0]\nmotion = "torsional_axial"\n')
    (tmp_path / "model.toml").write_text(text)
    model = load_model(tmp_path / "model.toml")
    mounted = model.rotor.disks[0]
    disk, nd0 = load_disk_rst_nd0(RST, n_modes=2)
    assert mounted.disk.n_modes == 2              # n_modes: the ND = 1 pairs only
    np.testing.assert_array_equal(mounted.nd0.frequencies_hz, nd0.frequencies_hz)
    by_hand = Rotor(shaft=model.rotor.shaft, bearings=model.rotor.bearings,
                    disks=[MountedDisk(1, disk, "ring", nd0=nd0)])
    for key in ("mass", "damping", "stiffness"):
        np.testing.assert_array_equal(getattr(assemble_torsional_axial(model.rotor, 1e5), key),
                                      getattr(assemble_torsional_axial(by_hand, 1e5), key))
    lines = model_summary_lines(model, estimate=False)
    assert any("6 ND = 0 mode(s) at 6.704e+05" in line for line in lines), lines
    # the lateral motion (which refuses the thrust and torsional keys) reads no ND = 0 set
    lateral = text.replace('motion = "torsional_axial"', 'motion = "lateral"').replace(
        'kzz = 1e10\ntorsional_stiffness_n_m_rad = 1e5\n', '')
    (tmp_path / "model.toml").write_text(lateral)
    assert load_model(tmp_path / "model.toml").rotor.disks[0].nd0 is None

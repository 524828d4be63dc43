"""Whole rotors: a shaft of stations on bearings carrying several disks.

Each check has an independent reference:

* a massless Euler-Bernoulli beam shaft clamped at station 0, the disk at its last station,
  against the ``cantilever`` kind (paper Eq. 8b): the same coupled modes to round-off
  (measured 1.5e-15 of the largest root with 1, 4 and 7 elements; the condensed tip
  stiffness 7.2e-16);
* rigid disks, against ROSS 3.1.0 (the stored ``tests/data/ross_reference.json``, same mesh,
  two anisotropic cross-coupled damped bearings, one tabulated), through the whole rotor
  pipeline (``Rotor`` -> ``campbell``): damped frequencies ``wd`` and log decrements of the
  13+ lowest lateral modes at 0-3000 rad/s. Measured: Euler-Bernoulli elements ``wd``
  and ``wn`` 8.5e-13, log decrement 9.3e-11 relative; Timoshenko 1.2e-12 and 1.4e-10.
  Tolerances 1e-10 and 1e-8, about 80 times those (another LAPACK's round-off);
* a free-free rotor: exact zeros for the rigid-body modes, the flexible modes as the
  symmetric solve at rest and the companion solve spinning (within 1e-11 of the largest
  root: the precision of a dense solve of this stiff system);
* the undamped critical speed map: the closed form of a Jeffcott rotor (rigid disk at
  midspan of a massless shaft on two springs: translation and forward / backward tilt,
  3.2e-13), and the Campbell diagram's 1x crossings of the same undamped rotor (6 critical
  speeds, forward and backward: 4.8e-7 with 76 speeds, 9.1e-8 with 151, the error of the
  crossing's linear interpolation, falling as the square of the speed step);
* shaft-line shapes: the first mode of a pinned-pinned uniform beam, ``sin(pi z / L)``
  (1.6e-6 with 20 elements).
"""

import json
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg as sla

from bladeshaft.assembly import assemble, coefficients
from bladeshaft.errors import ModelError
from bladeshaft.model import MountedDisk, Rotor, Shaft
from bladeshaft.outputs import sweep_dict
from bladeshaft.resonance import critical_speeds
from bladeshaft.shaft import BeamShaft, Bearing, MatrixShaft, RigidDisk
from bladeshaft.shapes import shaft_line_shapes
from bladeshaft.solve import natural_modes
from bladeshaft.sweep import campbell, critical_speed_map
from tests.disks import beam_rotor_disk
from tests.shaft.shaft_helpers import STEEL, complex_modes

DATA = json.loads((Path(__file__).parent / "data" / "ross_reference.json").read_text())
ROTOR_A = DATA["rotor_a"]["definition"]


@pytest.fixture(scope="module")
def disk():
    return beam_rotor_disk(n_blades=3, n_elements=12, n_modes=2, hub_radius=0.3,
                           z_offset=0.25, hub_mass=3.0)


def ross_rotor(shear: bool, **changes) -> Rotor:
    mat = ROTOR_A["material"]
    shaft = BeamShaft(ROTOR_A["positions_m"], ROTOR_A["outer_diameter_m"],
                      ROTOR_A["inner_diameter_m"], mat["youngs_modulus_pa"],
                      mat["shear_modulus_pa"], mat["density_kg_m3"], shear=shear)
    parts = dict(shaft=shaft, bearings=[Bearing(**b) for b in ROTOR_A["bearings"]],
                 disks=[RigidDisk(**d) for d in ROTOR_A["rigid_disks"]])
    return Rotor(**{**parts, **changes})


# -- the single-station kinds as a special case -------------------------------------------
@pytest.mark.parametrize("n_elements", [1, 4, 7])
def test_massless_euler_bernoulli_shaft_is_the_cantilever_kind(disk, n_elements):
    e, d, length = 2.0e8, 0.02, 0.889
    ei = e * np.pi * d**4 / 64
    shaft = BeamShaft(np.linspace(0.0, length, n_elements + 1), d, 0.0, e, e / 2.6, 0.0,
                      shear=False)
    whole = coefficients(Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True)],
                               disks=[MountedDisk(n_elements, disk)]))
    single = coefficients(Rotor(disk, Shaft.cantilever(ei, length)))
    assert whole.n_dof == single.n_dof == 8  # the tip station and two pairs are left
    assert whole.coordinates[:4] == tuple(f"{c}_{n_elements}"
                                          for c in ("u", "v", "phi_x", "phi_y"))
    k_whole, k_single = whole.stiffness[0], single.stiffness[0]
    assert np.max(np.abs(k_whole - k_single)) < 1e-12 * np.max(np.abs(k_single))
    for speed in (0.0, 7.0, 30.0):  # coupled modes 0.7, 2.8, 10, 28 rad/s at rest
        a = natural_modes(whole.at(speed))
        b = natural_modes(single.at(speed))
        scale = np.max(np.abs(b.eigenvalues))
        np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=0, atol=1e-12 * scale)
        np.testing.assert_allclose(a.forward_fraction, b.forward_fraction, atol=1e-9)


def test_cantilever_stations_are_recovered_statically(disk):
    """The condensed stations of a massless cantilever follow the tip as the beam's static
    deflection: a tip force's cubic ``u(z) = u_tip (3 z^2 L - z^3) / (2 L^3)``."""
    shaft = BeamShaft(np.linspace(0.0, 1.0, 5), 0.02, 0.0, 2e6, 2e6 / 2.6, 0.0, shear=False)
    poly = coefficients(Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True)],
                              disks=[MountedDisk(4, disk)]))
    tip = np.zeros(poly.n_dof)
    tip[0] = 1.0  # u at the tip, slope left free: the slope of a tip force is 3/(2L)
    tip[3] = 1.5
    full = poly.expansion @ tip
    z = np.linspace(0.0, 1.0, 5)
    np.testing.assert_allclose(full[0:20:4], (3 * z**2 - z**3) / 2, atol=1e-12)


# -- rigid disks against ROSS, through the rotor pipeline ---------------------------------
@pytest.mark.parametrize("variant", ["euler_bernoulli", "timoshenko"])
def test_rigid_disks_match_ross(variant):
    ref = DATA["rotor_a"]["variants"][variant]
    rotor = ross_rotor(ref["shear"])
    speeds = [r["speed_rad_s"] for r in ref["modal"]]
    sweep = campbell(rotor, speeds)
    order = sweep.ascending()
    lam = np.take_along_axis(sweep.growth_rate_1_s + 2j * np.pi * sweep.frequency_hz, order,
                             axis=1)
    log_dec = np.take_along_axis(sweep.log_decrement, order, axis=1)
    for i, record in enumerate(ref["modal"]):
        lateral = [j for j, t in enumerate(record["mode_type"]) if t == "Lateral"]
        assert len(lateral) >= 12
        k = len(lateral)
        np.testing.assert_allclose(lam[i, :k].imag, np.array(record["wd"])[lateral],
                                   rtol=1e-10, atol=0)
        np.testing.assert_allclose(np.abs(lam[i, :k]), np.array(record["wn"])[lateral],
                                   rtol=1e-10, atol=0)
        np.testing.assert_allclose(log_dec[i, :k], np.array(record["log_dec"])[lateral],
                                   rtol=1e-8, atol=0)
        # the cross-coupled bearings destabilize some modes at speed; ROSS agrees
        unstable = np.take_along_axis(sweep.unstable, order, axis=1)[i, :k]
        np.testing.assert_array_equal(unstable, np.array(record["log_dec"])[lateral] < 0)


# -- supports ------------------------------------------------------------------------------
def test_free_free_rotor_has_exact_rigid_body_modes(disk):
    rotor = ross_rotor(False, bearings=[],
                       disks=[*(RigidDisk(**d) for d in ROTOR_A["rigid_disks"]),
                              MountedDisk(11, disk)])
    poly = coefficients(rotor)
    assert poly.rigid_body_modes.shape == (poly.n_dof, 4)  # two translations, two tilts
    for speed in (0.0, 800.0):
        m = poly.at(speed)
        sol = natural_modes(m)
        zero = sol.eigenvalues == 0
        # at rest each rigid motion is a double root (a mode); spinning, one tilt pair
        # becomes the nutation mode and the two tilts leave one zero mode (precession)
        assert zero.sum() == (4 if speed == 0 else 3)
        assert not sol.unstable.any()
        flexible = sol.eigenvalues[~zero]
        if speed == 0:  # undamped, no gyroscopic term: the symmetric problem K x = w^2 M x
            ref = np.sqrt(np.abs(sla.eigh(m.stiffness, m.mass, eigvals_only=True)))[4:]
        else:  # the plain companion solve
            ref, _ = complex_modes(m.mass, m.damping, m.stiffness)
            ref = ref[np.abs(ref) > 1e-3 * np.abs(flexible).min()].imag[:flexible.size]
        # relative to the largest root: the precision of any dense solve of a stiff system
        np.testing.assert_allclose(flexible.imag, ref, rtol=0, atol=1e-11 * ref.max())
    sweep = campbell(rotor, np.linspace(0.0, 1000.0, 11))
    assert not sweep.unstable.any()
    assert np.sum(sweep.frequency_hz[-1] == 0) == 3


@pytest.mark.parametrize("positions, station", [
    (np.array([0.0, 0.2, 0.45, 0.7]), 3),   # the fan at the free end of a short shaft
    # the same defective double zero on a longer shaft: 12 s and 22 s, CI's slow pass
    pytest.param(np.linspace(0.0, 1.2, 9), 4, marks=pytest.mark.slow),  # midspan
    pytest.param(np.linspace(0.0, 1.2, 9), 0, marks=pytest.mark.slow),  # the other end
])
def test_free_free_rotor_with_a_rigid_fan_is_tracked(positions, station):
    """Class 2 of issue 19: the main job's uncoupled 'every disk rigid' rotor of a beam shaft
    with no bearing ended in ``LinAlgError: Singular matrix``. At rest its tilt is a
    defective double zero (one eigenvector, a Jordan chain of two), which the tracker's
    repeated-block projection solved against a singular Gram matrix."""
    from bladeshaft import load_disk_npz  # the shipped fan: its inertia made the block defective

    fan = load_disk_npz(Path(__file__).parents[1] / "examples/lumped_fan/disk.npz")
    shaft = BeamShaft(positions, 0.08 if positions.size == 4 else 0.16,
                      0.0 if positions.size == 4 else 0.12, 211e9, 81.2e9, 7810.0)
    rotor = Rotor(shaft=shaft, bearings=[], disks=[MountedDisk(station, fan)]).with_rigid_disks()
    speeds = np.linspace(0.0, 600.0, 7)
    sweep = campbell(rotor, speeds)
    assert not sweep.unstable.any()
    zeros = (sweep.frequency_hz == 0).sum(axis=1)
    np.testing.assert_array_equal(zeros, [4, 3, 3, 3, 3, 3, 3])  # rigid motions, as above
    for i, speed in enumerate(speeds):
        m = assemble(rotor, speed)
        ref, _ = complex_modes(m.mass, m.damping, m.stiffness)
        got = np.sort(sweep.frequency_hz[i][sweep.frequency_hz[i] > 0]) * 2 * np.pi
        ref = ref[np.abs(ref) > 1e-3 * got.min()].imag[:got.size]
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-11 * ref.max())


def test_one_bearing_leaves_the_pivot_modes():
    rotor = ross_rotor(True, bearings=[Bearing(1, kxx=1e8, kyy=1e8, cxx=100.0, cyy=100.0)])
    assert coefficients(rotor).rigid_body_modes.shape[1] == 2  # tilts about the bearing
    sol = natural_modes(assemble(rotor, 500.0))
    assert not sol.unstable.any()
    assert coefficients(ross_rotor(True)).rigid_body_modes is None


def test_clamped_station_is_removed():
    rotor = ross_rotor(True, bearings=[Bearing(0, clamped=True),
                                       Bearing(10, kxx=1e8, kyy=1e8)])
    poly = coefficients(rotor)
    assert poly.n_dof == 44 and "u_0" not in poly.coordinates
    assert poly.rigid_body_modes is None


def test_tabulated_bearing_interpolates_and_refuses_outside():
    rotor = ross_rotor(True)
    poly = coefficients(rotor)
    table = DATA["rotor_a"]["definition"]["bearings"][1]
    k = poly.at(900.0).stiffness
    u, v = poly.coordinates.index("u_10"), poly.coordinates.index("v_10")
    kxx = np.interp(900.0, table["speeds_rad_s"], table["kxx"])
    k0 = coefficients(ross_rotor(True, bearings=[Bearing(**ROTOR_A["bearings"][0])]))
    assert k[u, u] - k0.at(900.0).stiffness[u, u] == pytest.approx(kxx, rel=1e-12)
    assert k[u, v] - k0.at(900.0).stiffness[u, v] == pytest.approx(
        np.interp(900.0, table["speeds_rad_s"], table["kxy"]), rel=1e-12)
    with pytest.raises(ModelError, match=r"bearing at station 10: speed 3100 rad/s is "
                                         r"outside its coefficient table"):
        campbell(rotor, [0.0, 3100.0])


# -- static condensation: what it refuses ----------------------------------------------------
def massless_shaft(n=4):
    return BeamShaft(np.linspace(0.0, 1.0, n), 0.02, 0.0, 2e9, 0.8e9, 0.0, shear=False)


def test_massless_coordinate_with_damping_is_refused(disk):
    rotor = Rotor(shaft=massless_shaft(), bearings=[Bearing(0, kxx=1e5, kyy=1e5, cxx=10.0),
                                                    Bearing(3, kxx=1e5, kyy=1e5)],
                  disks=[MountedDisk(2, disk)])
    with pytest.raises(ModelError, match=r"coordinate u_0 has no mass but damping"):
        coefficients(rotor)


def test_massless_tilt_with_polar_inertia_is_refused():
    rotor = Rotor(shaft=massless_shaft(), bearings=[Bearing(0, kxx=1e5, kyy=1e5),
                                                    Bearing(3, kxx=1e5, kyy=1e5)],
                  disks=[RigidDisk(1, 5.0, 0.1, 0.0)])  # Ip without Id: no tilt inertia
    with pytest.raises(ModelError, match=r"phi_x_1 has no mass but a speed-dependent "
                                         r"velocity term"):
        coefficients(rotor)


def test_massless_free_end_is_condensed(disk):
    """A massless overhang beyond a bearing just follows statically: condensed, not refused."""
    rotor = Rotor(shaft=massless_shaft(), bearings=[Bearing(1, kxx=1e5, kyy=1e5)],
                  disks=[MountedDisk(2, disk)])
    assert coefficients(rotor).coordinates[:4] == ("u_2", "v_2", "phi_x_2", "phi_y_2")


def test_massless_station_without_stiffness_is_refused(disk):
    beam = massless_shaft(3)
    stiffness = np.zeros((12, 12))
    stiffness[:8, :8] = BeamShaft([0.0, 0.5], 0.02, 0.0, 2e9, 0.8e9, 0.0).stiffness
    shaft = MatrixShaft(beam.positions_m, np.zeros((12, 12)), stiffness)
    rotor = Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True)],
                  disks=[MountedDisk(1, disk)])
    with pytest.raises(ModelError, match=r"\(u_2, v_2, phi_x_2, phi_y_2\) have no \(or "
                                         r"singular\) stiffness"):
        coefficients(rotor)


def test_tabulated_bearing_on_massless_station_is_refused(disk):
    tab = Bearing(0, kxx=[1e5, 2e5], kyy=[1e5, 2e5], speeds_rad_s=[0.0, 100.0])
    rotor = Rotor(shaft=massless_shaft(), bearings=[tab, Bearing(3, kxx=1e5, kyy=1e5)],
                  disks=[MountedDisk(2, disk)])
    with pytest.raises(ModelError, match=r"tabulated against speed at a station whose "
                                         r"coordinates have no mass"):
        coefficients(rotor)


@pytest.mark.parametrize("kwargs, match", [
    (dict(disks=[RigidDisk(12, 1.0, 0.0, 0.0)]), r"rotor.disks\[0\].station must be a "
                                                  r"station index 0..11; got 12"),
    (dict(bearings=[Bearing(20, kxx=1.0)]), r"rotor.bearings\[0\].station must be"),
    (dict(disks=["disk"]), r"rotor.disks\[0\] must be a MountedDisk or RigidDisk"),
    (dict(disk=object()), r"carries its disks as disks="),
])
def test_rotor_refuses(kwargs, match):
    with pytest.raises(ModelError, match=match):
        ross_rotor(True, **kwargs)


def test_supports_at_the_station_of_a_one_station_shaft(disk):
    """A bearing at the hub of a 4 x 4 support adds its 2 x 2 stiffness and damping to the
    support, and a rigid disk there its inertia: the same rotor as the support given with
    them already added (Shaft.matrix, lumped inertia)."""
    k_b = np.array([[3e4, 1e3], [-1e3, 5e4]])
    c_b = np.array([[20.0, 0.0], [0.0, 30.0]])
    base = Shaft.cantilever(2e4, 0.5)
    k, c = np.array(base.stiffness), np.zeros((4, 4))
    k[:2, :2] += k_b
    c[:2, :2] += c_b
    merged = Rotor(disk, Shaft.matrix(k, c, mass_kg=2.0, diametral_inertia_kg_m2=0.1,
                                      polar_inertia_kg_m2=0.3))
    parts = Rotor(disk, base, bearings=[Bearing(0, kxx=3e4, kxy=1e3, kyx=-1e3, kyy=5e4,
                                                cxx=20.0, cyy=30.0)],
                  disks=[RigidDisk(0, 2.0, 0.3, 0.1)])
    for speed in (0.0, 150.0, 300.0):
        a, b = assemble(merged, speed), assemble(parts, speed)
        assert a.coordinates == b.coordinates
        for x, y in ((a.mass, b.mass), (a.damping, b.damping), (a.stiffness, b.stiffness)):
            np.testing.assert_allclose(y, x, rtol=0, atol=1e-12 * np.max(np.abs(x)))
        la = np.sort_complex(natural_modes(a).eigenvalues)
        lb = np.sort_complex(natural_modes(b).eigenvalues)
        np.testing.assert_allclose(lb, la, rtol=1e-10)
    with pytest.raises(ModelError, match=r"MountedDisk.disk must be a BladedDisk"):
        MountedDisk(0, "fan.npz")


# -- critical speeds ----------------------------------------------------------------------
def jeffcott(k_bearing, m=40.0, ip=0.6, i_d=1.0, ei=4.0e5, length=1.0):
    e = 2.0e9
    d = (64 * ei / (np.pi * e)) ** 0.25
    shaft = BeamShaft(np.linspace(0.0, length, 5), d, 0.0, e, e / 2.6, 0.0, shear=False)
    bearings = [Bearing(0, kxx=k_bearing, kyy=k_bearing), Bearing(4, kxx=k_bearing,
                                                                  kyy=k_bearing)]
    return Rotor(shaft=shaft, bearings=bearings, disks=[RigidDisk(2, m, ip, i_d)])


def test_critical_speed_map_of_a_jeffcott_rotor():
    """Rigid disk at midspan of a massless shaft on two springs k: translation and tilt
    decouple, ``Omega_t^2 = k_u / m`` with ``1/k_u = 1/(2k) + L^3/(48 EI)``, and the
    synchronous tilt ``k_t - Omega^2 (Id -/+ Ip) = 0`` (forward / backward) with
    ``1/k_t = L/(12 EI) + 2/(k L^2)``."""
    m, ip, i_d, ei, length = 40.0, 0.6, 1.0, 4.0e5, 1.0
    ks = np.array([1e5, 1e6, 1e7])
    cmap = critical_speed_map(jeffcott(1.0), ks, 1e5)
    for i, k in enumerate(ks):
        k_u = 1 / (1 / (2 * k) + length**3 / (48 * ei))
        k_t = 1 / (length / (12 * ei) + 2 / (k * length**2))
        forward = cmap.forward_rad_s[i][np.isfinite(cmap.forward_rad_s[i])]
        backward = cmap.backward_rad_s[i][np.isfinite(cmap.backward_rad_s[i])]
        both = np.sort(np.r_[forward, backward])
        # the translation is a double root: forward and backward at once
        assert np.min(np.abs(both / np.sqrt(k_u / m) - 1)) < 1e-12
        assert np.min(np.abs(forward / np.sqrt(k_t / (i_d - ip)) - 1)) < 1e-12
        assert np.min(np.abs(backward / np.sqrt(k_t / (i_d + ip)) - 1)) < 1e-12
        assert both.size == 4


def test_critical_speeds_of_the_campbell_agree_with_the_map():
    """Two computations of the same undamped criticals: the tracked curves' crossings with
    1x (interpolated between speeds) and the synchronous eigenproblem of the map."""
    k = 1e7
    rotor = ross_rotor(True, bearings=[Bearing(1, kxx=k, kyy=k), Bearing(10, kxx=k, kyy=k)])
    sweep = campbell(rotor, np.linspace(0.0, 3000.0, 76))
    found = critical_speeds(sweep)
    cmap = critical_speed_map(rotor, [k], 3000.0)
    for whirl, row in (("forward", cmap.forward_rad_s[0]), ("backward", cmap.backward_rad_s[0])):
        expected = np.sort(row[np.isfinite(row)])
        got = np.sort([c.speed_rad_s for c in found if c.whirl == whirl])
        assert got.size == expected.size >= 1
        np.testing.assert_allclose(got, expected, rtol=2e-6)  # measured 4.8e-7
    assert all(np.isfinite(c.log_decrement) and abs(c.log_decrement) < 1e-9 for c in found)


# -- shapes and reported modes ----------------------------------------------------------------
def test_shaft_line_shape_of_a_pinned_beam():
    length = 1.2
    shaft = BeamShaft(np.linspace(0.0, length, 21), 0.05, 0.0, **STEEL, shear=False,
                      rotary_inertia=False)
    rotor = Rotor(shaft=shaft, bearings=[Bearing(0, kxx=1e14, kyy=1e14),
                                         Bearing(20, kxx=1e14, kyy=1e14)])
    sweep = campbell(rotor, [0.0, 10.0])
    shape = shaft_line_shapes(rotor, sweep, 1, [1])[0]
    amplitude = np.hypot(np.abs(shape.u), np.abs(shape.v))
    amplitude /= amplitude.max()
    np.testing.assert_allclose(amplitude, np.sin(np.pi * shape.z_m / length), atol=1e-5)
    assert shape.z_m.size == 20 * 12 + 1 and shape.bearing_z_m.tolist() == [0.0, length]


def test_lowest_modes_of_a_sweep():
    sweep = campbell(ross_rotor(True), np.linspace(0.0, 3000.0, 31))
    low = sweep.lowest(6)
    np.testing.assert_array_equal(np.sort(sweep.frequency_hz, axis=1)[:, :6],
                                  np.sort(low.frequency_hz, axis=1)[:, :6])
    assert np.all(np.sum(np.isfinite(low.frequency_hz), axis=1) == 6)
    doc = sweep_dict(low)
    assert np.shape(doc["frequency_hz"]) == (31, 6) == np.shape(doc["log_decrement"])
    assert sweep.lowest(None) is sweep

"""Forced response to harmonic torque and axial force, and the ND = 0 blade amplitudes.

References, each independent of the code under test:

- rigid inertias on massless shafts in closed form: an inertia / a mass on a damped
  ground spring (the one-degree-of-freedom receptance ``1 / (k - w^2 m + i w c)``), two
  inertias on a shaft with a damper in parallel (the 2 x 2 inverse by hand) and three
  inertias, free-free, undamped (the modal sum with the closed-form frequencies and mode
  shapes of the chain, the rigid-body twist included), amplitude and phase, and the torque
  in each span;
- the resonance of a two-inertia chain at the ``1x`` and ``2x`` crossings
  (:func:`torsional_axial_resonances` at ``omega_n / k``) against the response's peak;
- a flexible bladed disk against the full-order rotating-frame reference of
  ``tests/reference/nd0_full_order.py`` (every DOF of the lumped cyclic truss, the hub on
  damped axial and torsional springs), solved directly: the hub's ``w, theta_z`` and the
  blade tip's physical displacement, with and without Coriolis and stiffening.
"""

import numpy as np
import pytest

from bladeshaft.errors import ModelError, SolverError
from bladeshaft.model import MountedDisk, Rotor
from bladeshaft.response import (
    TorsionalAxialLoad,
    torsional_axial_peak_speeds,
    torsional_axial_response,
)
from bladeshaft.shaft import BeamShaft, Bearing, RigidDisk, TorsionalCoupling
from bladeshaft.torsional_axial import (
    assemble_torsional_axial,
    torsional_axial_campbell,
    torsional_axial_resonances,
)
from tests.disks import tiny_truss
from tests.reference.nd0_full_order import nd0_full_order_matrices, sector_invariant_basis
from tests.test_nd0_full_order import LENGTH, D, disk_and_nd0
from tests.test_nd0_full_order import E as E_SOFT
from tests.test_nd0_full_order import G as G_SOFT

E, G = 211e9, 81.2e9


def massless(positions, d=0.05):
    return BeamShaft(positions_m=positions, outer_diameter_m=d, inner_diameter_m=0.0,
                     youngs_modulus_pa=E, shear_modulus_pa=G, density_kg_m3=0.0)


def gj_l(d, length):
    return G * np.pi * d**4 / 32 / length


# -- rigid inertias in closed form ----------------------------------------------------------

def test_mass_and_inertia_on_damped_ground_springs():
    shaft = massless([0.0, 0.3])
    m, ip, kz, cz, kt, ct = 12.0, 0.25, 3e7, 4e3, 2e5, 30.0
    rotor = Rotor(shaft=shaft, bearings=[
        Bearing(0, clamped=True),
        Bearing(1, kxx=1e7, kyy=1e7, kzz=kz, czz=cz, torsional_stiffness_n_m_rad=kt,
                torsional_damping_n_m_s_rad=ct)],
        disks=[RigidDisk(1, m, ip, 0.1)])
    ka = kz + E * np.pi * 0.05**2 / 4 / 0.3
    kg = kt + gj_l(0.05, 0.3)
    f, t, phase = 250.0, 40.0, 0.3
    speeds = np.linspace(0.0, 3000.0, 61)
    for load in (TorsionalAxialLoad(1, axial_force_n=f, torque_n_m=t, phase_rad=phase,
                                    order=2.0),
                 TorsionalAxialLoad(1, axial_force_n=f, torque_n_m=t, phase_rad=phase,
                                    frequency_hz=377.0)):
        out = torsional_axial_response(rotor, load, speeds)
        w = load.frequency_rad_s(speeds)
        for got, amp, mass, k, c in ((out.axial_m[:, 1], f, m, ka, cz),
                                     (out.twist_rad[:, 1], t, ip, kg, ct)):
            # |X| = F / sqrt((k - m w^2)^2 + (c w)^2), lagging the force by atan2(c w, k - m w^2)
            magnitude = amp / np.hypot(k - mass * w**2, c * w)
            lag = np.arctan2(c * w, k - mass * w**2)
            np.testing.assert_allclose(np.abs(got), magnitude, rtol=1e-12)
            np.testing.assert_allclose(np.angle(got * np.exp(1j * (lag - phase))), 0.0,
                                       atol=1e-12)
        assert np.all(out.axial_m[:, 0] == 0) and np.all(out.twist_rad[:, 0] == 0)  # clamp
        assert out.verified.all()
        # the clamped span carries the whole elastic shaft torque: G J / L (theta_1 - 0)
        np.testing.assert_allclose(out.span_torque_n_m[:, 0],
                                   gj_l(0.05, 0.3) * out.twist_rad[:, 1], rtol=1e-12)


def two_inertias(c=25.0):
    length, d = 0.8, 0.05
    i1, i2 = 0.4, 1.3
    rotor = Rotor(shaft=massless([0.0, length], d),
                  disks=[RigidDisk(0, 20.0, i1, 0.2), RigidDisk(1, 45.0, i2, 0.6)],
                  torsional_couplings=[TorsionalCoupling(0, 1, 0.0, c, name="damper")])
    return rotor, i1, i2, gj_l(d, length), c


def test_two_inertias_under_harmonic_torque_closed_form():
    rotor, i1, i2, k, c = two_inertias()
    speeds = np.linspace(10.0, 900.0, 90)
    torque, phase = 150.0, -0.7
    out = torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=torque,
                                                             phase_rad=phase, order=1),
                                   speeds)
    w = speeds
    kc = k + 1j * w * c
    # [[kc - w^2 i1, -kc], [-kc, kc - w^2 i2]] theta = [T, 0]: det = w^4 i1 i2 - w^2 kc (i1 + i2)
    det = w**4 * i1 * i2 - w**2 * kc * (i1 + i2)
    load = torque * np.exp(1j * phase)
    theta1 = load * (kc - w**2 * i2) / det
    theta2 = load * kc / det
    np.testing.assert_allclose(out.twist_rad[:, 0], theta1, rtol=1e-11)
    np.testing.assert_allclose(out.twist_rad[:, 1], theta2, rtol=1e-11)
    # amplitude and phase as a torsional engineer reads them
    np.testing.assert_allclose(np.abs(out.twist_rad[:, 1]), np.abs(theta2), rtol=1e-11)
    np.testing.assert_allclose(np.angle(out.twist_rad[:, 1] / theta2), 0.0, atol=1e-11)
    # the shaft's elastic torque k (theta2 - theta1); the damper's i w c (theta2 - theta1);
    # together they accelerate the second inertia: -w^2 i2 theta2 = -(kc)(theta2 - theta1)
    np.testing.assert_allclose(out.span_torque_n_m[:, 0], k * (theta2 - theta1), rtol=1e-11)
    np.testing.assert_allclose(out.coupling_torque_n_m[:, 0], 1j * w * c * (theta2 - theta1),
                               rtol=1e-11)
    np.testing.assert_allclose(out.span_torque_n_m[:, 0] + out.coupling_torque_n_m[:, 0],
                               w**2 * i2 * theta2, rtol=1e-10)
    assert np.all(out.axial_m == 0)                 # a torque moves nothing axially


def test_three_inertias_free_free_modal_closed_form():
    d = 0.04
    shaft = massless([0.0, 0.5, 1.2], d)
    inertias = np.array([0.3, 0.8, 2.5])
    rotor = Rotor(shaft=shaft, disks=[RigidDisk(s, 1.0, i, 0.0)
                                      for s, i in enumerate(inertias)])
    k1, k2 = gj_l(d, 0.5), gj_l(d, 0.7)
    i1, i2, i3 = inertias
    b = k1 / i1 + k1 / i2 + k2 / i2 + k2 / i3
    c = k1 * k2 * (i1 + i2 + i3) / (i1 * i2 * i3)
    w2 = np.array([(b - np.sqrt(b * b - 4 * c)) / 2, (b + np.sqrt(b * b - 4 * c)) / 2])
    freq = np.array([15.0, 50.0, 120.0])      # away from both (30.1 and 71.1 Hz)
    assert np.all(np.abs(2 * np.pi * freq[:, None] - np.sqrt(w2)[None]) > 50)
    torque = 80.0
    for f in freq:
        out = torsional_axial_response(rotor, TorsionalAxialLoad(2, torque_n_m=torque,
                                                                 frequency_hz=f), [0.0, 500.0])
        w = 2 * np.pi * f
        # rigid-body twist: -T / (w^2 sum I) on every inertia; each elastic mode
        # phi = (1, 1 - i1 w_r^2 / k1, phi_2 k2 / (k2 - i3 w_r^2)) adds
        # phi_3 T phi / (m_r (w_r^2 - w^2)), m_r = phi . I phi
        expected = -torque / (w**2 * inertias.sum()) * np.ones(3)
        for wr2 in w2:
            p2 = 1 - i1 * wr2 / k1
            phi = np.array([1.0, p2, p2 * k2 / (k2 - i3 * wr2)])
            expected = expected + phi * phi[2] * torque / (phi @ (inertias * phi) * (wr2 - w**2))
        for k in range(2):               # the same at every speed: nothing depends on it
            np.testing.assert_allclose(out.twist_rad[k], expected, rtol=1e-10)
        assert np.array_equal(out.twist_rad[0], out.twist_rad[1])
        np.testing.assert_allclose(out.span_torque_n_m[0], [k1 * (expected[1] - expected[0]),
                                                            k2 * (expected[2] - expected[1])],
                                   rtol=1e-9)


@pytest.mark.parametrize("order", [1, 2])
def test_the_response_peaks_at_the_crossing_found_by_the_resonances(order):
    rotor, i1, i2, k, c = two_inertias(c=0.2)
    omega_n = np.sqrt(k * (1 / i1 + 1 / i2))
    zeta = c / (2 * (i1 * i2 / (i1 + i2)) * omega_n)   # 7.2e-4
    omega_d = omega_n * np.sqrt(1 - zeta**2)
    top = 1.3 * omega_n / order
    sweep = torsional_axial_campbell(rotor, np.linspace(0.0, top, 40))
    found = [r for r in torsional_axial_resonances(sweep, engine_orders=(order,))
             if "torsion" in r.label]
    assert len(found) == 1
    # the crossing of a flat curve with k Omega: exactly omega_d / k
    np.testing.assert_allclose(found[0].speed_rad_s, omega_d / order, rtol=1e-12)
    speeds = found[0].speed_rad_s * np.linspace(0.99, 1.01, 4001)
    out = torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=10.0,
                                                             order=order), speeds)
    peak = speeds[np.argmax(np.abs(out.twist_rad[:, 1]))]
    # light damping puts the peak O(zeta^2) ~ 5e-7 off omega_d; the grid step is 5e-6
    np.testing.assert_allclose(peak, found[0].speed_rad_s, rtol=1e-5)


def test_the_peak_speeds_resolve_the_closed_form_peak_from_a_coarse_grid():
    from scipy.optimize import minimize_scalar

    rotor, i1, i2, k, c = two_inertias(c=0.2)
    torque = 10.0

    def closed_form(speed):                     # |theta_2| of the 2 x 2 inverse, order 1
        w = speed
        kc = k + 1j * w * c
        return abs(torque * kc / (w**4 * i1 * i2 - w**2 * kc * (i1 + i2)))

    omega_n = np.sqrt(k * (1 / i1 + 1 / i2))
    best = minimize_scalar(lambda x: -closed_form(x), bracket=(0.999 * omega_n, omega_n,
                                                               1.001 * omega_n),
                           tol=1e-12)
    load = TorsionalAxialLoad(0, torque_n_m=torque, order=1)
    coarse = torsional_axial_response(rotor, load, np.linspace(10.0, 1.5 * omega_n, 23))
    near = np.abs(coarse.speed_rad_s / omega_n - 1) < 0.2    # the free twist aside (1/w^2)
    assert np.abs(coarse.twist_rad[near, 1]).max() < 0.3 * closed_form(best.x)   # missed
    extra = torsional_axial_peak_speeds(rotor, coarse)
    assert not np.isin(extra, coarse.speed_rad_s).any()
    fine = torsional_axial_response(rotor, load, np.union1d(coarse.speed_rad_s, extra))
    near = np.abs(fine.speed_rad_s / omega_n - 1) < 0.2
    top = np.flatnonzero(near)[np.argmax(np.abs(fine.twist_rad[near, 1]))]
    # the zoom stops at a bracket of 1e-7 of the speed; the top amplitude is flat there
    np.testing.assert_allclose(fine.speed_rad_s[top], best.x, rtol=2e-7)
    np.testing.assert_allclose(np.abs(fine.twist_rad[top, 1]), closed_form(best.x), rtol=1e-9)
    assert extra.size <= 11 * 20                     # one peak, at most 20 zooms


def test_fixed_frequency_on_rigid_disks_is_the_same_at_every_speed():
    rotor, *_ = two_inertias()
    speeds = np.linspace(0.0, 2000.0, 7)
    out = torsional_axial_response(rotor, TorsionalAxialLoad(1, torque_n_m=5.0,
                                                             axial_force_n=30.0,
                                                             frequency_hz=100.0), speeds)
    assert np.all(out.frequency_hz == 100.0)
    for k in range(1, speeds.size):
        assert np.array_equal(out.vector[k], out.vector[0])


# -- a flexible bladed disk against the full-order reference --------------------------------

K_AXIAL = E_SOFT * np.pi * D**2 / 4 / LENGTH + 3.0e5
K_TWIST = G_SOFT * np.pi * D**4 / 32 / LENGTH + 40.0
C_AXIAL, C_TWIST = 60.0, 0.05


def flexible_rotor(truss):
    disk, nd0 = disk_and_nd0(truss)
    shaft = BeamShaft(positions_m=[0.0, LENGTH], outer_diameter_m=D, inner_diameter_m=0.0,
                      youngs_modulus_pa=E_SOFT, shear_modulus_pa=G_SOFT, density_kg_m3=0.0)
    return Rotor(shaft=shaft, bearings=[Bearing(0, clamped=True),
                                        Bearing(1, kxx=1e6, kyy=1e6, kzz=3.0e5, czz=C_AXIAL,
                                                torsional_stiffness_n_m_rad=40.0,
                                                torsional_damping_n_m_s_rad=C_TWIST)],
                 disks=[MountedDisk(1, disk, "fan", nd0=nd0)])


def full_order_response(truss, speed, w, force_w, torque, coriolis, stiffening):
    """Hub ``(w, theta)`` and every free point's ``d`` of the full-order direct solve."""
    from bladeshaft import truss as lumped

    ks = lumped.geometric_stiffness_matrix(truss) if stiffening else None
    m, g, k = nd0_full_order_matrices(truss, speed, np.diag([K_AXIAL, K_TWIST]), ks, coriolis)
    c = g.copy()
    c[0, 0] += C_AXIAL
    c[1, 1] += C_TWIST
    f = np.zeros(m.shape[0], dtype=complex)
    f[0], f[1] = force_w, torque
    z = sector_invariant_basis(truss)          # exact: the load is sector-invariant
    dyn = z.T @ (k + 1j * w * c - w * w * m) @ z
    return z @ np.linalg.solve(dyn, z.T @ f)


@pytest.mark.parametrize("coriolis", [True, False], ids=["coriolis", "no coriolis"])
@pytest.mark.parametrize("stiffening", [True, False], ids=["stiffening", "no stiffening"])
def test_nd0_blade_amplitudes_equal_the_full_order_response(coriolis, stiffening):
    truss = tiny_truss(5, 3)
    rotor = flexible_rotor(truss)
    force, torque, phase = 20.0, 3.0, 0.4
    speeds = np.array([0.0, 150.0, 400.0])
    free = np.flatnonzero(~np.asarray(truss.clamped))
    col = {int(p): 2 + 3 * i for i, p in enumerate(free)}
    radius = np.hypot(truss.nodes[:, 0], truss.nodes[:, 1])
    worst = 0.0
    for load in (TorsionalAxialLoad(1, axial_force_n=force, torque_n_m=torque,
                                    phase_rad=phase, order=3.0),
                 TorsionalAxialLoad(1, axial_force_n=force, torque_n_m=torque,
                                    phase_rad=phase, frequency_hz=80.0)):
        out = torsional_axial_response(rotor, load, speeds, coriolis=coriolis,
                                       stiffening=stiffening)
        (blades,) = out.blades
        assert blades.name == "fan" and blades.modal_amplitude.shape == (3, 9)
        tip = blades.tip_point
        assert radius[tip] == radius.max()
        for k, speed in enumerate(speeds):
            w = float(load.frequency_rad_s(speed))
            if w == 0.0:
                continue
            turn = np.exp(1j * phase)
            ref = full_order_response(truss, speed, w, force * turn, torque * turn,
                                      coriolis, stiffening)
            got = np.r_[out.axial_m[k, 1], out.twist_rad[k, 1],
                        blades.tip_displacement_m[k]]
            want = np.r_[ref[0], ref[1], ref[col[tip]:col[tip] + 3]]
            worst = max(worst, np.abs(got - want).max() / np.abs(want).max())
            # every point's peak: brute force over one period of the reference's field
            field = ref[2:].reshape(-1, 3)
            t = np.linspace(0.0, 2 * np.pi, 2001)
            motion = np.real(field[:, :, None] * np.exp(1j * t))
            brute = np.sqrt(np.sum(motion**2, axis=1)).max(axis=1)
            np.testing.assert_allclose(blades.tip_amplitude_m[k],
                                       brute[list(free).index(tip)], rtol=1e-5)
            np.testing.assert_allclose(blades.max_amplitude_m[k], brute.max(), rtol=1e-5)
    assert worst < 1e-8, worst


# -- hostile input ----------------------------------------------------------------------------

def test_bad_loads_are_refused_by_name():
    rotor, *_ = two_inertias()
    clamped = Rotor(shaft=massless([0.0, 0.3]), bearings=[Bearing(0, clamped=True)],
                    disks=[RigidDisk(1, 1.0, 0.1, 0.0)])
    cases = [
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0), "exactly one of order"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, order=1, frequency_hz=50.0),
         "exactly one of order"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, order=0), r"order must be > 0"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, order=-2), r"order must be > 0"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, order=1e9), r"order must be <="),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, frequency_hz=0.0),
         r"frequency_hz must be > 0"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, frequency_hz=-5.0),
         r"frequency_hz must be > 0"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=1.0, frequency_hz=float("nan")),
         r"frequency_hz must be a finite number"),
        (lambda: TorsionalAxialLoad(0, torque_n_m=float("inf"), order=1),
         r"torque_n_m must be a finite number"),
        (lambda: TorsionalAxialLoad(0, order=1), "nonzero axial_force_n"),
        (lambda: TorsionalAxialLoad(-1, torque_n_m=1.0, order=1),
         r"station must be an integer >= 0"),
        (lambda: torsional_axial_response(rotor, TorsionalAxialLoad(5, torque_n_m=1.0,
                                                                    order=1), [100.0]),
         r"station 5 is not a station index 0\.\.1"),
        (lambda: torsional_axial_response(clamped, TorsionalAxialLoad(0, torque_n_m=1.0,
                                                                      order=1), [100.0]),
         r"station 0 is clamped"),
        (lambda: torsional_axial_response(rotor, [TorsionalAxialLoad(0, torque_n_m=1.0,
                                                                     order=1),
                                                  TorsionalAxialLoad(1, torque_n_m=1.0,
                                                                     order=2)], [100.0]),
         r"load 2 is on the 2x line, load 1 on 1x"),
        (lambda: torsional_axial_response(rotor, [], [100.0]), "at least one"),
        (lambda: torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=1.0,
                                                                    order=1), [-1.0]),
         r"speeds_rad_s must be >= 0"),
        (lambda: torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=1.0,
                                                                    frequency_hz=1e300),
                                          [100.0]),
         "beyond floating-point range"),
    ]
    for make, message in cases:
        with pytest.raises(ModelError, match=message):
            make()


def test_a_huge_load_stays_finite_and_verified():
    rotor, *_ = two_inertias()
    small = torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=1.0, order=1),
                                     [100.0, 300.0])
    huge = torsional_axial_response(rotor, TorsionalAxialLoad(0, torque_n_m=1e300, order=1),
                                    [100.0, 300.0])
    assert huge.verified.all()
    np.testing.assert_allclose(huge.twist_rad, 1e300 * small.twist_rad, rtol=1e-12)


def test_exactly_at_an_undamped_resonance_is_a_named_solver_error():
    # an inertia of 1 kg m^2 on a torsional stiffness of exactly 1e4 N m/rad (the shaft's
    # G J / L plus a ground spring, nudged until the sum is 1e4 in floating point): at
    # w = 100 rad/s the twist's dynamic stiffness k - w^2 I is exactly zero
    def rotor_with(ground):
        return Rotor(shaft=massless([0.0, 0.3]),
                     bearings=[Bearing(0, clamped=True),
                               Bearing(1, kxx=1e7, kyy=1e7, torsional_stiffness_n_m_rad=ground)],
                     disks=[RigidDisk(1, 1.0, 1.0, 0.0)])

    def twist_stiffness(ground):         # the sum as the assembly forms it
        return assemble_torsional_axial(rotor_with(ground)).stiffness[1, 1]

    ground = 1e4 - gj_l(0.05, 0.3)
    for _ in range(64):
        if twist_stiffness(ground) == 1e4:
            break
        ground = np.nextafter(ground, 0.0 if twist_stiffness(ground) > 1e4 else 1e4)
    assert twist_stiffness(ground) == 1e4
    rotor = rotor_with(ground)
    with pytest.raises(SolverError, match=r"singular at 100 rad/s.*undamped natural frequency"):
        torsional_axial_response(rotor, TorsionalAxialLoad(1, torque_n_m=1.0, order=1),
                                 [100.0])


def test_the_peak_zoom_of_an_undamped_train_stays_finite():
    rotor, i1, i2, k, _ = two_inertias(c=0.0)
    omega_n = np.sqrt(k * (1 / i1 + 1 / i2))
    load = TorsionalAxialLoad(0, torque_n_m=1.0, order=1)
    coarse = torsional_axial_response(rotor, load, np.linspace(10.0, 1.5 * omega_n, 23))
    extra = torsional_axial_peak_speeds(rotor, coarse)
    assert extra.size and np.all(np.isfinite(extra))
    fine = torsional_axial_response(rotor, load, np.union1d(coarse.speed_rad_s, extra))
    # the largest amplitude sits at the undamped natural frequency, to the zoom's bracket
    near = np.abs(fine.speed_rad_s / omega_n - 1) < 0.2
    top = np.flatnonzero(near)[np.argmax(np.abs(fine.twist_rad[near, 1]))]
    np.testing.assert_allclose(fine.speed_rad_s[top], omega_n, rtol=1e-6)


def test_a_static_load_on_a_train_free_in_twist():
    """An engine order at rest is a static load: on a train free in twist a net torque has
    no steady state (refused by name, not a round-off twist of 1e10 rad marked verified);
    a self-equilibrated pair twists the span by T / k, the train's mean twist zero."""
    rotor, i1, i2, k, _ = two_inertias()
    net = TorsionalAxialLoad(1, torque_n_m=100.0, order=2)
    with pytest.raises(SolverError, match=r"static \(0 Hz\) and has a net torque"):
        torsional_axial_response(rotor, net, [0.0, 50.0])
    pair = (TorsionalAxialLoad(0, torque_n_m=-100.0, order=2),
            TorsionalAxialLoad(1, torque_n_m=100.0, order=2))
    out = torsional_axial_response(rotor, pair, [0.0, 50.0])
    theta = out.twist_rad[0]
    np.testing.assert_allclose(theta[1] - theta[0], 100.0 / k, rtol=1e-12)
    assert abs(i1 * theta[0] + i2 * theta[1]) < 1e-12 * i2 * abs(theta[1])
    assert out.relative_residual[0] < 1e-14

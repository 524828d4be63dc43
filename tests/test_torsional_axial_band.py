"""The band path of the torsional/axial family equals the dense sweep, and misses nothing.

``torsional_axial_campbell(..., solver="band")`` (sparse coefficients,
:mod:`bladeshaft.torsional_axial_band`; the lateral family's shift-invert band solver)
against the dense sweep of every mode (``solver="dense"``, the default, an independent
solve: a dense QZ/Hermitian eigensolver on dense matrices) on rotors of rigid disks, of a
flexible fan (its ND = 0 modes, Coriolis and spin softening on), with dampers and Rayleigh
damping (``beta K`` of a flexible hub: a damping term in ``Omega^2``), a torsional
coupling, and free ones (rigid-body zero modes, deflated):

- the sparse coefficients are the dense assembly's at every speed (to round-off);
- with ``n_modes = k`` every band point is the point of a dense tracked curve, the curves
  matched in the same order (a subsequence: the dense sweep has every mode): measured
  <= 4e-13 of ``|lambda|`` undamped, 2e-12 damped, 2e-11 on the damped free fan
  (tolerance 1e-10; its real root near ``-alpha``, condition number 3e10, differs by about
  1e-9: within ten times its first-order bound), the band at each speed the ``k`` dense
  modes of smallest ``|lambda|``;
- with ``max_frequency_hz`` the band at each speed is exactly the dense modes of
  ``|lambda| <= 2 pi f``;
- the count check: conservative points are counted at every speed (Sylvester), damped
  ones at the ends (argument principle; a free one with its rigid-body roots divided
  out), a free undamped rotor of rigid disks by the inertia of ``K - omega^2 M`` here; a
  free gyroscopic one is reported "not counted" where it spins; a mode left out of a band
  is refused by each count of a free rotor.
"""

import numpy as np
import pytest

from bladeshaft import campbell
from bladeshaft import truss as lumped
from bladeshaft.errors import ModelError
from bladeshaft.model import BladedDisk, MountedDisk, Rotor
from bladeshaft.shaft import (
    BeamShaft,
    Bearing,
    RayleighDamping,
    RigidDisk,
    RotorRayleighDamping,
    TorsionalCoupling,
)
from bladeshaft.torsional_axial import (
    assemble_torsional_axial,
    torsional_axial_campbell,
    torsional_axial_polynomial,
)

N_STATIONS = 25
SPEEDS = np.linspace(0.0, 600.0, 7)


def _fan():
    truss = lumped.fan_truss(12, n_radial=3, n_chord=2, n_disk_rings=2)
    data = lumped.hub_fixed_modes(truss, 2)
    disk = BladedDisk(**{k: v for k, v in data.items()
                         if k not in ("radial_strips", "tangential_strips")})
    return disk, lumped.hub_fixed_nd0_modes(truss, 6)


def _shaft():
    return BeamShaft(positions_m=np.linspace(0.0, 1.2, N_STATIONS), outer_diameter_m=0.16,
                     inner_diameter_m=0.12, youngs_modulus_pa=211e9, shear_modulus_pa=81.2e9,
                     density_kg_m3=7810.0)


def rotor_of(kind: str) -> Rotor:
    last = N_STATIONS - 1
    twist = 0.0 if kind.startswith("free") else 4e5
    thrust = 0.0 if kind.startswith("free") else 1e9
    damped = "damped" in kind
    bearings = [Bearing(0, kxx=2e8, kyy=2e8, kzz=thrust, czz=3e4 if damped else 0.0,
                        torsional_stiffness_n_m_rad=twist,
                        torsional_damping_n_m_s_rad=20.0 if damped else 0.0),
                Bearing(2 * last // 3, kxx=1e8, kyy=1e8)]
    disks = [RigidDisk(0, 20.0, 30.0, 0.0, name="turbine"),
             RigidDisk(last // 3, 40.0, 1.5, 0.8, name="wheel")]
    if "fan" in kind:
        disk, nd0 = _fan()
        disks.append(MountedDisk(last, disk, "fan", nd0=nd0))
    else:
        disks.append(RigidDisk(last, 60.0, 4.0, 2.0, name="fan"))
    options = {}
    if damped:
        options = {"shaft_damping": RayleighDamping(2.0, 1e-5),
                   "rayleigh_damping": RotorRayleighDamping(1.0, 2e-5),
                   "torsional_couplings": [TorsionalCoupling(0, 1, 2e6, 50.0)]}
    else:
        options = {"torsional_couplings": [TorsionalCoupling(0, 1, 2e6)]}
    return Rotor(shaft=_shaft(), bearings=bearings, disks=disks, **options)


KINDS = ["rigid", "rigid damped", "fan", "fan damped", "free rigid", "free fan",
         "free fan damped"]


@pytest.mark.parametrize("kind", KINDS)
def test_sparse_coefficients_are_the_dense_assembly(kind):
    rotor = rotor_of(kind)
    poly = torsional_axial_polynomial(rotor)
    for speed in (0.0, 250.0, 600.0):
        dense = assemble_torsional_axial(rotor, speed)
        assert poly.coordinates == dense.coordinates
        for sparse, full in zip(poly.sparse_at(speed),
                                (dense.mass, dense.damping, dense.stiffness), strict=True):
            scale = max(np.abs(full).max(), 1e-300)
            assert np.abs(sparse.toarray() - full).max() <= 1e-14 * scale
    rigid = assemble_torsional_axial(rotor, 0.0).rigid_body_modes
    if rigid is None:
        assert poly.rigid_body_modes is None
    else:
        np.testing.assert_array_equal(poly.rigid_body_modes, rigid)


def _condition(rotor, speed, lam, x):
    """Relative condition number of the eigenvalue ``lam`` (Tisseur 2000).

    ``kappa = (|l|^2 ||M|| + |l| ||C|| + ||K||) ||x|| ||y|| / (|l| |y^H Q'(l) x|)``, the
    left vector ``y`` the smallest left singular vector of ``Q(l)`` (dense, small order).
    """
    mat = assemble_torsional_axial(rotor, speed)
    m, c, k = mat.mass, mat.damping, mat.stiffness
    y = np.linalg.svd(k + lam * c + lam * lam * m)[0][:, -1]
    nm, nc, nk = (np.abs(a).sum(axis=0).max() for a in (m, c, k))
    scale = (abs(lam) ** 2 * nm + abs(lam) * nc + nk) * np.linalg.norm(x) * np.linalg.norm(y)
    return scale / (abs(lam) * abs(np.vdot(y, (2 * lam) * (m @ x) + c @ x)))


def _compare(dense, band, rotor):
    """Every band curve is a dense curve, at every point of the band, in the same order.

    The band's curves are a subsequence of the dense ones (the dense sweep has every mode,
    overdamped real roots of large ``|lambda|`` too): each band curve's points equal, to
    1e-10 of ``|lambda|``, those of the dense curve nearest it, the dense curves so
    matched are distinct and in rising column order (each after the previous one's).

    An ill-conditioned root is known to neither solver beyond first-order perturbation
    theory, ``|d lambda| / |lambda| <= kappa eta``: a damped free rotor's twist partner
    (a real root near ``-alpha``, ``kappa`` about 3e10 against a bar's ``||K||``) is
    compared within ten times ``kappa`` times the larger backward error of the two.
    """
    assert band.coordinates == dense.coordinates
    finite = np.isfinite(band.frequency_hz)
    lam_d = 2 * np.pi * 1j * dense.frequency_hz + dense.growth_rate_1_s
    lam_b = 2 * np.pi * 1j * band.frequency_hz + band.growth_rate_1_s
    scale = np.maximum(np.abs(lam_d), 1.0)  # the rigid-body zeros: absolutely
    match, worst = [], 0.0
    for j in range(band.n_modes):
        here = finite[:, j]
        error = np.abs(lam_b[here, j][:, None] - lam_d[here]) / scale[here]
        after = match[-1] + 1 if match else 0   # the same order: after the previous match
        best = after + int(np.argmin(error[:, after:].max(axis=0)))
        match.append(best)
        for i in np.flatnonzero(here):
            e = abs(lam_b[i, j] - lam_d[i, best]) / scale[i, best]
            if e > 1e-10:
                eta = max(band.residual[i, j], dense.residual[i, best])
                kappa = _condition(rotor, band.speed_rad_s[i], lam_b[i, j],
                                   band.vectors[i, :, j])
                assert e <= 10.0 * kappa * eta, (i, j, e, kappa, eta)
                e = 0.0                           # within its own conditioning
            worst = max(worst, e)
    assert worst <= 1e-10, worst
    return finite, lam_d, match


@pytest.mark.parametrize("kind", KINDS)
def test_band_with_n_modes_equals_the_dense_sweep(kind):
    rotor = rotor_of(kind)
    k = 9
    dense = torsional_axial_campbell(rotor, SPEEDS)
    band = torsional_axial_campbell(rotor, SPEEDS, solver="band", n_modes=k)
    finite = _compare(dense, band, rotor)[0]
    # at each speed the band is the k dense modes of smallest |lambda|
    lam_all = 2 * np.pi * 1j * dense.frequency_hz + dense.growth_rate_1_s
    for i in range(SPEEDS.size):
        assert finite[i].sum() == k
        lowest = np.sort(np.abs(lam_all[i]))[:k]
        lam_b = 2 * np.pi * 1j * band.frequency_hz[i] + band.growth_rate_1_s[i]
        np.testing.assert_allclose(np.sort(np.abs(lam_b[finite[i]])), lowest, rtol=1e-10,
                                   atol=1e-8)
    # residuals verified; the shares (energy groups) the dense sweep's
    assert np.all(band.residual[finite] <= 1e-8)
    match = _compare(dense, band, rotor)[2]
    np.testing.assert_allclose(np.where(finite[:, None, :], band.shares, 0.0),
                               np.where(finite[:, None, :], dense.shares[:, :, match], 0.0),
                               atol=1e-8)
    expected = {"rigid": "Sylvester inertia", "fan": "Sylvester inertia",
                "free rigid": "Sylvester inertia"}.get(kind)
    ends = [0, SPEEDS.size // 2, SPEEDS.size - 1]
    if expected is not None:       # conservative, or free and undamped: every speed
        assert set(band.count_method) == {expected}
    elif kind == "free fan":       # free and gyroscopic: its twist's partner stays at zero
        # but Coriolis touches it: counted at rest only (where C = 0)
        assert list(band.count_method) == ["argument principle"] + ["not counted"] * 6
    else:                          # damped (free ones too): the argument principle at the ends
        assert all(band.count_method[i] == "argument principle" for i in ends)
        assert set(np.delete(band.count_method, ends)) == {"not counted"}


@pytest.mark.parametrize("kind", ["rigid damped", "fan", "free fan"])
def test_band_to_a_frequency_bound_is_every_dense_mode_below_it(kind):
    rotor = rotor_of(kind)
    top_hz = 900.0
    dense = torsional_axial_campbell(rotor, SPEEDS)
    band = torsional_axial_campbell(rotor, SPEEDS, solver="band", max_frequency_hz=top_hz)
    finite = _compare(dense, band, rotor)[0]
    lam_all = 2 * np.pi * 1j * dense.frequency_hz + dense.growth_rate_1_s
    for i in range(SPEEDS.size):
        below = np.abs(lam_all[i]) <= 2 * np.pi * top_hz
        assert finite[i].sum() == below.sum() > 3
        lam_b = 2 * np.pi * 1j * band.frequency_hz[i] + band.growth_rate_1_s[i]
        np.testing.assert_allclose(np.sort(np.abs(lam_b[finite[i]])),
                                   np.sort(np.abs(lam_all[i][below])), rtol=1e-10, atol=1e-8)


def test_the_band_keeps_the_dense_default_and_refuses_what_it_cannot_do():
    rotor = rotor_of("fan")
    dense = torsional_axial_campbell(rotor, SPEEDS)
    assert dense.count_method is None
    with pytest.raises(ModelError, match="exactly one of n_modes and max_frequency_hz"):
        torsional_axial_campbell(rotor, SPEEDS, solver="band")
    with pytest.raises(ModelError, match="exactly one of n_modes and max_frequency_hz"):
        torsional_axial_campbell(rotor, SPEEDS, solver="band", n_modes=3,
                                 max_frequency_hz=100.0)
    with pytest.raises(ModelError, match="choose the band of solver 'band'"):
        torsional_axial_campbell(rotor, SPEEDS, n_modes=3)
    with pytest.raises(ModelError, match="solver must be one of"):
        torsional_axial_campbell(rotor, SPEEDS, solver="sparse", n_modes=3)
    with pytest.raises(ModelError, match="n_modes must be <="):
        torsional_axial_campbell(rotor, SPEEDS, solver="band", n_modes=10_000)


def test_campbell_motion_takes_the_band():
    rotor = rotor_of("rigid damped")
    direct = torsional_axial_campbell(rotor, SPEEDS, solver="band", n_modes=6)
    family = campbell(rotor, SPEEDS, motion="torsional_axial", solver="band", n_modes=6)
    # ARPACK starts from a random vector: the same modes to round-off, not bit for bit
    np.testing.assert_allclose(family.frequency_hz, direct.frequency_hz, rtol=1e-12)
    both = campbell(rotor, SPEEDS, motion="all", solver="band", n_modes=6)
    np.testing.assert_allclose(both.torsional_axial.frequency_hz, direct.frequency_hz,
                               rtol=1e-12)
    lateral = campbell(rotor, SPEEDS, solver="band", n_modes=6)   # and the lateral band
    np.testing.assert_allclose(both.lateral.frequency_hz, lateral.frequency_hz, rtol=1e-12)


def test_the_free_rotor_count_sees_a_missed_mode():
    """The inertia count of a free undamped rotor refuses a band with a mode left out."""
    from bladeshaft.errors import SolverError
    from bladeshaft.solve.count import sylvester_count
    from bladeshaft.torsional_axial_band import _count_free

    rotor = rotor_of("free rigid")
    poly = torsional_axial_polynomial(rotor)
    band = torsional_axial_campbell(rotor, [300.0], solver="band", n_modes=7)
    lam = 2j * np.pi * band.frequency_hz[0] + band.growth_rate_1_s[0]
    in_band = np.arange(lam.size) < 6        # the seventh as a guard: the count's gap
    assert _count_free(poly, 300.0, lam, in_band, sylvester_count) == "Sylvester inertia"
    missed = np.delete(lam, 3)                # the fourth mode stepped over
    with pytest.raises(SolverError, match="a mode was missed"):
        _count_free(poly, 300.0, missed, np.arange(missed.size) < 5, sylvester_count)


def test_the_free_damped_count_sees_a_missed_mode():
    """The argument principle on the deflated free rotor refuses a band with a mode out."""
    from bladeshaft.errors import SolverError
    from bladeshaft.torsional_axial_band import _count_free_contour

    rotor = rotor_of("free fan damped")
    poly = torsional_axial_polynomial(rotor)
    band = torsional_axial_campbell(rotor, [300.0], solver="band", n_modes=8)
    lam = 2j * np.pi * band.frequency_hz[0] + band.growth_rate_1_s[0]
    in_band = np.arange(lam.size) < 7        # the eighth as a guard: the count's gap
    assert _count_free_contour(poly, 300.0, lam, in_band) == "argument principle"
    for j in (2, 4):                          # a real root (near -alpha), a frequency
        missed = np.delete(lam, j)
        with pytest.raises(SolverError, match="a mode was missed"):
            _count_free_contour(poly, 300.0, missed, np.arange(missed.size) < 6)


def test_a_long_shaft_with_near_degenerate_modes_to_round_off():
    """The benchmark's drive train on 80 stations (order 160): torsional and axial modes
    within 1 % of each other mix in the Ritz vectors, which give them to only 1.2e-6
    (measured without the refinement); refined, every band point is the dense one to
    7e-13 of ``|lambda|`` (tolerance 1e-10)."""
    n = 80
    shaft = BeamShaft(np.linspace(0.0, 1.5, n), 0.06, 0.0, 211e9, 81.2e9, 7810.0)
    rotor = Rotor(shaft=shaft,
                  bearings=[Bearing(0, kxx=1e8, kyy=1e8, kzz=5e8, czz=2e3),
                            Bearing(n - 1, kxx=1e8, kyy=1e8)],
                  disks=[RigidDisk(k, 20.0, 0.3, 0.15) for k in (19, 39, 59)])
    speeds = np.linspace(0.0, 1000.0, 3)
    dense = torsional_axial_campbell(rotor, speeds)
    band = torsional_axial_campbell(rotor, speeds, solver="band", n_modes=12)
    finite = _compare(dense, band, rotor)[0]
    assert np.all(finite.sum(axis=1) == 12)


def test_crossings_of_a_band_sweep_are_the_dense_ones():
    """``torsional_axial_resonances`` reads a band sweep as it reads the dense one: the
    1x and 100 Hz crossings of the band's curves (a rigid-disk train: flat curves, the
    crossing speed ``2 pi f_n / k`` exact) are the dense sweep's of the same curves."""
    from bladeshaft.torsional_axial import torsional_axial_resonances

    rotor = rotor_of("rigid damped")
    speeds = np.linspace(0.0, 3000.0, 13)
    dense = torsional_axial_campbell(rotor, speeds)
    band = torsional_axial_campbell(rotor, speeds, solver="band", n_modes=4)
    top = np.nanmax(band.frequency_hz)

    def crossings(sweep):
        found = torsional_axial_resonances(sweep, engine_orders=[1], fixed_frequencies_hz=[100.0])
        return [(r.line, r.speed_rad_s, r.frequency_hz) for r in found
                if r.frequency_hz <= top * (1 + 1e-9)]

    from_band, from_dense = crossings(band), crossings(dense)
    assert len(from_band) == len(from_dense) >= 2
    for (line_b, speed_b, f_b), (line_d, speed_d, f_d) in zip(from_band, from_dense,
                                                              strict=True):
        assert line_b == line_d
        assert abs(speed_b - speed_d) <= 1e-10 * speed_d
        assert abs(f_b - f_d) <= 1e-10 * f_d
    assert all(isinstance(x, str) for x in band.curve_labels)

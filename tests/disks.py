"""Small cyclic disks for the tests, built from closed-form pieces (test-only)."""

from __future__ import annotations

import numpy as np

from bladeshaft.errors import ModelError
from bladeshaft.model import BladedDisk
from bladeshaft.symmetry import rotation_z
from bladeshaft.truss import TrussDisk

from .reference.beam import lumped_beam_modes


def beam_rotor_disk(n_blades=3, n_elements=60, n_modes=6, hub_radius=0.0, z_offset=0.0,
                    length=1.0, ei=1.0, rho_a=1.0, hub_mass=0.0, strips=True, **kwargs):
    """``n_blades`` identical radial cantilever beams, flapwise (z) bending only.

    Blade j lies along azimuth ``2 pi j / N`` from radius ``hub_radius``; its root point
    is clamped. The ND = 1 pairs are the beam modes weighted by ``cos`` / ``sin`` of the
    azimuth. One radial strip per blade. Optional ``hub_mass`` at 3 points on the axis
    ring (radius 0.1 L) adds rigid inertia.
    """
    x, m, omega, shapes = lumped_beam_modes(n_elements, length, ei, rho_a)
    shapes = shapes[:n_modes]
    theta = 2 * np.pi * np.arange(n_blades) / n_blades
    # with hub_radius 0 the blades share one root point (index 0, clamped)
    shared = hub_radius == 0
    nodes = [[0.0, 0.0, z_offset]] if shared else []
    mass = [n_blades * m[0]] if shared else []
    strips_idx, blade_points = [], []
    for th in theta:
        pts = [0] if shared else []
        for xi, mi in list(zip(x, m, strict=True))[1 if shared else 0:]:
            r = hub_radius + xi
            pts.append(len(nodes))
            nodes.append([r * np.cos(th), r * np.sin(th), z_offset])
            mass.append(mi)
        strips_idx.append(pts)
        blade_points.append(pts)
    n_pts = len(nodes)
    modes = np.zeros((n_modes, 2, n_pts, 3))
    for pts, th in zip(blade_points, theta, strict=True):
        modes[:, 0, pts, 2] = np.cos(th) * shapes
        modes[:, 1, pts, 2] = np.sin(th) * shapes
    if hub_mass:
        for th in theta:
            nodes.append([0.1 * length * np.cos(th), 0.1 * length * np.sin(th), 0.0])
            mass.append(hub_mass / n_blades)
        modes = np.concatenate([modes, np.zeros((n_modes, 2, n_blades, 3))], axis=2)
    return BladedDisk(
        n_blades=n_blades,
        nodes=np.array(nodes),
        mass=np.array(mass),
        frequency_hz=omega[:n_modes] / (2 * np.pi),
        modes=modes,
        radial_strips=np.array(strips_idx) if strips else None,
        **kwargs,
    )


def tiny_truss(
    n_blades: int = 4,
    n_free: int = 3,
    *,
    spring_stiffness: float = 2.0e5,
    point_mass_kg: float = 0.5,
    hub_mass_kg: float = 1.5,
    hub_radius: float = 0.1,
    pitch: float = 0.08,
) -> TrussDisk:
    """A tiny cyclic truss for tests: ``n_blades`` sectors, ``n_free`` free points each.

    Sector 0 has two clamped hub points (radius ``hub_radius``, ``z = -/+ 0.02`` m, the
    second one slightly off the x axis) and ``n_free`` free points (``0 <= n_free``)
    stepping outward by ``pitch`` with alternating axial and tangential offsets (no
    mirror symmetry). Free point ``i`` is tied to the two previous points of its sector
    and to two points of the next sector, the springs' stiffnesses varying around
    ``spring_stiffness`` (N/m); masses vary around ``point_mass_kg`` (kg). The hub points
    carry ``hub_mass_kg`` and ``0.7 hub_mass_kg``. Point order: sector-major, local
    order hub 0, hub 1, free 1..n_free.
    """
    n = int(n_blades)
    if n < 3:
        raise ModelError(f"n_blades must be >= 3; got {n_blades!r}")
    if n_free < 0:
        raise ModelError(f"n_free must be >= 0; got {n_free!r}")
    template = [(hub_radius, 0.0, -0.02),
                (hub_radius * np.cos(0.15), hub_radius * np.sin(0.15), 0.02)]
    masses = [hub_mass_kg, 0.7 * hub_mass_kg]
    for i in range(1, n_free + 1):
        r = hub_radius + i * pitch
        template.append((r, (0.25 if i % 2 else -0.1) * pitch + 0.05 * pitch * i,
                         (0.3 if i % 2 else -0.25) * pitch + 0.1 * pitch))
        masses.append(point_mass_kg * (1.0 + 0.15 * i))
    template = np.array(template)
    ps = template.shape[0]
    springs, factors = [], []

    def idx(j, local):
        return (j % n) * ps + local

    for j in range(n):
        for i in range(1, n_free + 1):
            local = i + 1
            prev = [local - 1, local - 2]
            nxt = [local - 1, local]  # the previous point and the same point, next sector
            for q, fac in zip(prev, (1.0, 0.8), strict=True):
                springs.append((idx(j, local), idx(j, q)))
                factors.append(fac * (1.0 + 0.05 * i))
            for q, fac in zip(nxt, (0.6, 0.45), strict=True):
                springs.append((idx(j, local), idx(j + 1, q)))
                factors.append(fac * (1.0 + 0.03 * i))
    nodes = np.vstack([template @ rotation_z(2.0 * np.pi * j / n).T for j in range(n)])
    clamped = np.tile(np.arange(ps) < 2, n)
    return TrussDisk(
        n_blades=n,
        nodes=nodes,
        mass=np.tile(masses, n),
        springs=np.array(springs, dtype=np.int64).reshape(-1, 2),
        spring_stiffness=spring_stiffness * np.array(factors),
        clamped=clamped,
    )

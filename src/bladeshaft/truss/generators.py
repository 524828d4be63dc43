"""A fan-like truss disk, loosely sized after the E3 first-stage fan (surrogate values)."""

from __future__ import annotations

import numpy as np

from bladeshaft.errors import ModelError
from bladeshaft.symmetry import rotation_z

from .model import TrussDisk

__all__ = ["fan_truss"]

def _ring_grid_springs(index, n_a, n_b, periodic_b):
    """Springs of a two-layer grid: index(a, b, layer) -> point; a, b grid directions.

    Edges along a and b in each layer, through-thickness edges, both face diagonals of
    every in-layer face, both diagonals of every through-thickness side face and the four
    body diagonals of every cell.
    """
    out = []
    nb_cells = n_b if periodic_b else n_b - 1
    for a in range(n_a):
        for b in range(n_b):
            out.append((index(a, b, 0), index(a, b, 1)))  # thickness edge
    for a in range(n_a):
        for b in range(nb_cells):
            b1 = (b + 1) % n_b
            for layer in (0, 1):
                out.append((index(a, b, layer), index(a, b1, layer)))  # edge along b
            out.append((index(a, b, 0), index(a, b1, 1)))  # side-face diagonals
            out.append((index(a, b1, 0), index(a, b, 1)))
    for a in range(n_a - 1):
        for b in range(n_b):
            for layer in (0, 1):
                out.append((index(a, b, layer), index(a + 1, b, layer)))  # edge along a
            out.append((index(a, b, 0), index(a + 1, b, 1)))
            out.append((index(a + 1, b, 0), index(a, b, 1)))
    for a in range(n_a - 1):
        for b in range(nb_cells):
            b1 = (b + 1) % n_b
            for layer in (0, 1):
                out.append((index(a, b, layer), index(a + 1, b1, layer)))  # face diagonals
                out.append((index(a + 1, b, layer), index(a, b1, layer)))
            out.append((index(a, b, 0), index(a + 1, b1, 1)))  # body diagonals
            out.append((index(a + 1, b1, 0), index(a, b, 1)))
            out.append((index(a + 1, b, 0), index(a, b1, 1)))
            out.append((index(a, b1, 0), index(a + 1, b, 1)))
    return out


def fan_truss(
    n_blades: int = 24,
    *,
    hub_radius: float = 0.15,
    rim_radius: float = 0.357,
    tip_radius: float = 1.05,
    chord: float = 0.30,
    thickness: float = 0.03,
    stagger_deg: float = 45.0,
    disk_width: float = 0.16,
    axial_offset: float = 0.10,
    blade_mass_kg: float = 4.0,
    disk_mass_kg: float = 60.0,
    tip_mass_ratio: float = 0.5,
    n_radial: int = 6,
    n_chord: int = 4,
    n_disk_rings: int = 3,
    youngs_modulus: float = 114e9,
    blade_bar_area: float = 0.78e-4,
    disk_bar_area: float = 1.0e-3,
) -> TrussDisk:
    """A fan-like cyclic bladed disk as a two-layer truss (SI units).

    Loosely sized after the first-stage fan of the E3 engine: tip diameter 2.1 m,
    hub/tip ratio 0.34, 24 blades (the real fan has a different count and part-span
    shrouds), a few kg per blade, first ND = 1 blade-dominated (flapwise) frequency near
    80 Hz at rest. All values are **surrogate choices, not manufacturer data**; the bar
    areas were tuned by hand for the 80 Hz target.

    Geometry (sector 0 along +x; sector j rotated by ``j 2 pi / n_blades`` about +z):

    - disk: a two-layer truss ring, ``n_disk_rings`` radial stations from ``hub_radius``
      (the bore, attached to the shaft) to ``rim_radius``, one point per station per
      sector in each layer, layers at ``z = axial_offset -/+ disk_width / 2``; grid edges,
      face, side and body diagonals, also across the cyclic boundary. The innermost ring
      (both layers) is clamped. Disk mass ``disk_mass_kg`` spread over the disk points in
      proportion to ``r dr`` (a uniform annular plate).
    - blade: a flat staggered plate from ``rim_radius`` to ``tip_radius``, chord line at
      ``stagger_deg`` from the axis (chord direction ``cos(s) e_z + sin(s) e_t``),
      ``n_radial x n_chord`` grid on the pressure and suction surfaces (offset
      ``-/+ thickness / 2`` along the plate normal), connected like the disk grid. Mass
      ``blade_mass_kg`` per blade, tributary (trapezoidal) weights tapering linearly to
      ``tip_mass_ratio`` at the tip. The root row is tied to the rim and next-inner disk
      stations of its sector (both layers) by disk-area bars.
    - springs: ``k = youngs_modulus * area / length`` with ``blade_bar_area`` on blade
      bars and ``disk_bar_area`` on disk and root bars.

    Point order: sector-major (``sector * P_s + local``); local order: disk points
    ``(ring, layer)``, then blade points ``(radial, chord, layer)`` (layer 0 = pressure
    side, the ``-normal`` face). Strips: radial strips (root to tip) for every blade,
    chordwise station and layer; tangential strips (leading edge, the upstream ``-z``
    end, to trailing edge) for every blade, radial station and layer. Radial strips start
    at the blade root row (at ``rim_radius``; not clamped, it moves with the rim).
    """
    n = int(n_blades)
    if n < 3:
        raise ModelError(f"n_blades must be >= 3; got {n_blades!r}")
    if not 0 < hub_radius < rim_radius < tip_radius:
        raise ModelError("need 0 < hub_radius < rim_radius < tip_radius")
    for name, value in (("chord", chord), ("thickness", thickness),
                        ("disk_width", disk_width), ("blade_mass_kg", blade_mass_kg),
                        ("disk_mass_kg", disk_mass_kg), ("youngs_modulus", youngs_modulus),
                        ("blade_bar_area", blade_bar_area), ("disk_bar_area", disk_bar_area),
                        ("tip_mass_ratio", tip_mass_ratio)):
        if not value > 0:
            raise ModelError(f"{name} must be > 0; got {value!r}")
    if n_radial < 2 or n_chord < 2 or n_disk_rings < 2:
        raise ModelError("n_radial, n_chord and n_disk_rings must be >= 2")

    # --- sector template
    r_disk = np.linspace(hub_radius, rim_radius, n_disk_rings)
    disk_pts, disk_w = [], []
    dr = np.full(n_disk_rings, r_disk[1] - r_disk[0])  # trapezoidal tributary widths
    dr[[0, -1]] *= 0.5
    for i, r in enumerate(r_disk):
        for layer in (0, 1):
            disk_pts.append((r, 0.0, axial_offset + (layer - 0.5) * disk_width))
            disk_w.append(r * dr[i])
    disk_w = np.array(disk_w)
    disk_m = disk_mass_kg / n * disk_w / disk_w.sum()
    n_disk = len(disk_pts)

    stg = np.deg2rad(stagger_deg)
    e_c = np.array([0.0, np.sin(stg), np.cos(stg)])  # chord direction (e_t = y at sector 0)
    e_n = np.array([0.0, np.cos(stg), -np.sin(stg)])  # plate normal
    r_bl = np.linspace(rim_radius, tip_radius, n_radial)
    s_bl = np.linspace(-0.5 * chord, 0.5 * chord, n_chord)
    trap_r = np.full(n_radial, 1.0)
    trap_r[[0, -1]] = 0.5
    trap_c = np.full(n_chord, 1.0)
    trap_c[[0, -1]] = 0.5
    taper = 1.0 + (tip_mass_ratio - 1.0) * (r_bl - rim_radius) / (tip_radius - rim_radius)
    blade_pts, blade_w = [], []
    for i, r in enumerate(r_bl):
        for kc, s_ in enumerate(s_bl):
            for layer in (0, 1):
                q = np.array([r, 0.0, axial_offset]) + s_ * e_c + (layer - 0.5) * thickness * e_n
                blade_pts.append(q)
                blade_w.append(trap_r[i] * trap_c[kc] * taper[i])
    blade_w = np.array(blade_w)
    blade_m = blade_mass_kg * blade_w / blade_w.sum()
    template = np.vstack([np.array(disk_pts), np.array(blade_pts)])
    m_sector = np.concatenate([disk_m, blade_m])
    ps = template.shape[0]

    def disk_idx(j, ring, layer):
        return (j % n) * ps + 2 * ring + layer

    def blade_idx(j, i, kc, layer):
        return (j % n) * ps + n_disk + (i * n_chord + kc) * 2 + layer

    # --- springs
    springs_disk = _ring_grid_springs(lambda a, b, L: disk_idx(b, a, L), n_disk_rings, n,
                                      periodic_b=True)
    springs_blade = []
    springs_root = []
    for j in range(n):
        springs_blade += _ring_grid_springs(lambda a, b, L, j=j: blade_idx(j, a, b, L),
                                            n_radial, n_chord, periodic_b=False)
        for kc in range(n_chord):
            for layer in (0, 1):
                for ring in (n_disk_rings - 1, n_disk_rings - 2):
                    for dl in (0, 1):
                        springs_root.append((blade_idx(j, 0, kc, layer), disk_idx(j, ring, dl)))
    springs = np.array(springs_disk + springs_blade + springs_root, dtype=np.int64)
    area = np.concatenate([np.full(len(springs_disk), disk_bar_area),
                           np.full(len(springs_blade), blade_bar_area),
                           np.full(len(springs_root), disk_bar_area)])

    nodes = np.vstack([template @ rotation_z(2.0 * np.pi * j / n).T for j in range(n)])
    length = np.linalg.norm(nodes[springs[:, 1]] - nodes[springs[:, 0]], axis=1)
    stiffness = youngs_modulus * area / length
    mass = np.tile(m_sector, n)
    clamped = np.zeros(n * ps, dtype=bool)
    for j in range(n):
        clamped[[disk_idx(j, 0, 0), disk_idx(j, 0, 1)]] = True

    lead_first = np.argsort(s_bl * e_c[2])  # leading edge = upstream (-z) end first
    radial = [[blade_idx(j, i, kc, layer) for i in range(n_radial)]
              for j in range(n) for kc in range(n_chord) for layer in (0, 1)]
    tangential = [[blade_idx(j, i, kc, layer) for kc in lead_first]
                  for j in range(n) for i in range(n_radial) for layer in (0, 1)]
    return TrussDisk(
        n_blades=n,
        nodes=nodes,
        mass=mass,
        springs=springs,
        spring_stiffness=stiffness,
        clamped=clamped,
        radial_strips=np.array(radial, dtype=np.int64),
        tangential_strips=np.array(tangential, dtype=np.int64),
    )

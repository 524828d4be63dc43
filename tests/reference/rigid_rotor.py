"""Closed form of a rigid disk overhung on a uniform cantilever (validation ladder 1).

With complex coordinates ``r = u + i v`` and ``psi = phi_y - i phi_x`` ~ ``exp(i w t)``,
the isotropic 4-DOF rotor (mass ``m``, static moment ``G = sum m z``, diametral and polar
inertias ``Id``, ``Ip`` about the shaft tip, the cantilever's tip stiffness of paper
Eq. 8b) reduces to

    det [[k11 - m w^2,  k14 - G w^2], [k14 - G w^2,  k44 - Id w^2 + Ip Omega w]] = 0,

a quartic in ``w``: positive roots whirl forward, negative roots backward.
"""

from __future__ import annotations

import numpy as np


def overhung_rotor_whirl(ei_n_m2, length_m, mass_kg, static_moment_kg_m, diametral_kg_m2,
                         polar_kg_m2, speed_rad_s):
    """Signed whirl frequencies [rad/s] of the quartic, ascending (forward > 0)."""
    k11 = 12 * ei_n_m2 / length_m**3
    k14 = -6 * ei_n_m2 / length_m**2
    k44 = 4 * ei_n_m2 / length_m
    a = np.polynomial.Polynomial([k11, 0, -mass_kg])
    b = np.polynomial.Polynomial([k44, polar_kg_m2 * speed_rad_s, -diametral_kg_m2])
    c = np.polynomial.Polynomial([k14, 0, -static_moment_kg_m])
    roots = (a * b - c * c).roots()
    if np.any(np.abs(roots.imag) > 1e-9 * np.abs(roots).max()):
        raise ArithmeticError("the conservative rotor has complex whirl roots")
    return np.sort(roots.real)


def overhung_rotor_of_points(nodes, mass, ei_n_m2, length_m, speed_rad_s):
    """The quartic's roots for a rigid disk given as point masses (disk frame, hub at 0)."""
    x, y, z = np.asarray(nodes).T
    mass = np.asarray(mass)
    polar = np.sum(mass * (x**2 + y**2))
    diametral = np.sum(mass * z**2) + polar / 2  # cyclic (isotropic) disk
    return overhung_rotor_whirl(ei_n_m2, length_m, mass.sum(), np.sum(mass * z), diametral,
                                polar, speed_rad_s)

"""Forced response through the coupled modes: unbalance, shaft-borne loads, blade amplitudes.

The fixed-frame coefficients are constant, so the steady state under a harmonic excitation
is exact for any support. Convention (that of ROSS): every quantity is
``x(t) = Re(X e^{i w t})`` at the excitation frequency ``w`` [rad/s]; the phase reported is
``angle(X)`` (a lead, in ``(-pi, pi]``). At spin speed ``Omega``

* an **unbalance** ``m e`` [kg m] at angle ``phase`` loads its station's ``u, v`` with
  ``(F_u, F_v) = m e Omega^2 e^{i phase} (1, -i)``, ``w = Omega`` (a force turning with the
  rotor);
* a **harmonic load** (:class:`HarmonicLoad`, fixed in space) is a force along ``X`` or
  ``Y`` [N] or a moment about ``X`` or ``Y`` [N m] at a station, ``F e^{i phase}`` on ``u``,
  ``v``, ``phi_x`` or ``phi_y``, at ``w = k Omega`` (an engine-order line of the fixed-frame
  Campbell diagram) or at a fixed frequency;

and the steady state is the **direct solve** of the complex dynamic stiffness,

    X = (K(Omega) + i w C(Omega) - w^2 M)^-1 F,

batched over the speeds (dense; from 120 coordinates on, one sparse LU factorization per
speed: :data:`~bladeshaft.response.system.SPARSE_MIN_ORDER`), on every coordinate (clamped
stations removed; coordinates without mass kept, not condensed, so a load may act
anywhere); a truncated complex-mode superposition only if asked (``truncation``).

Outputs (:class:`ForcedResponse`): the complex amplitudes of ``u, v, phi_x, phi_y`` at
chosen stations; each orbit's semi-axes (with ``A = (U + i V) / 2`` and
``B = (U - i V) / 2``, the orbit ``x + i y = A e^{iwt} + conj(B) e^{-iwt}`` has semi-axes
``|A| + |B|`` and ``||A| - |B||`` and whirls forward when ``|A| > |B|``); the bearings'
forces on the shaft, ``-(K_b + i w C_b) X_uv``; and every flexible disk's blades
(:class:`BladeResponse`).

**Blades.** The disk's pair coordinates in the fixed frame are those of the disk frame
rotated by ``+Omega t``. A fixed-frame pair amplitude ``(Qc, Qs)`` splits into a forward part
``A = (Qc + i Qs) / 2`` and a backward part ``B = (Qc - i Qs) / 2``, which the disk frame sees
at ``w - Omega`` and ``w + Omega``:

    q_disk(t) = Re(A (1, -i) e^{i (w - Omega) t}) + Re(B (1, i) e^{i (w + Omega) t}),

so the elastic displacement of point ``p`` (relative to the hub frame) is
``d_p(t) = Re(D+_p e^{i (w - Omega) t}) + Re(D-_p e^{i (w + Omega) t})`` with
``D+_p = sum_n A_n (phic_n - i phis_n)``, ``D-_p = sum_n B_n (phic_n + i phis_n)``. Each
part traces an ellipse of major semi-axis ``a(D) = sqrt((|D|^2 + |D . D|) / 2)`` (``D . D``
without conjugation); the amplitude reported is the **peak bound**
``a(D+_p) + a(D-_p) >= max_t |d_p(t)|``, exact when the two ellipses' major axes are
parallel and their frequencies incommensurate. ``phic - i phis`` is a travelling wave of
the sector shift (eigenvalue ``e^{i 2 pi / N}``), so both ``a(D+)`` and ``a(D-)`` are the
same on every blade: the bound is evaluated on one sector's points and holds for each
blade. In a synchronous forward whirl (``w = Omega``) the forward part is static in the disk
frame (a fixed deflection, largest on the blade at the right angle). For a disk with a
:class:`ModalStress` the same bound is taken of the von Mises stress (its quadratic form
replaces ``|.|^2``): the largest stress amplitude, without the static centrifugal stress.

**Axial force and torque** (:mod:`bladeshaft.response.torsional_axial`): harmonic loads
on the stations' ``w`` and ``theta_z`` (:class:`TorsionalAxialLoad`), solved on the
axial/torsional system with its flexible disks' ND = 0 modes
(:func:`torsional_axial_response`).

All SI: m, rad, N, N m, kg m, Pa, rad/s, Hz.
"""

from __future__ import annotations

from .blades import BladeResponse, ModalStress, ellipse_peak, von_mises_components
from .crossings import CrossingPeak, DiskPeak, crossing_peaks
from .excitations import LOAD_DIRECTIONS, RESPONSE_DOFS, Excitation, HarmonicLoad, Unbalance
from .steady_state import (
    ForcedResponse,
    FrequencyResponse,
    forced_response,
    frequency_response,
    harmonic_response,
    orbit_axes,
    unbalance_response,
)
from .torsional_axial import (
    TORSIONAL_AXIAL_LOAD_DIRECTIONS,
    NodalDiameterZeroBlades,
    TorsionalAxialLoad,
    TorsionalAxialResponse,
    torsional_axial_peak_speeds,
    torsional_axial_response,
)

__all__ = ["LOAD_DIRECTIONS", "RESPONSE_DOFS", "Unbalance", "HarmonicLoad", "Excitation",
           "ModalStress", "BladeResponse", "ForcedResponse", "FrequencyResponse", "DiskPeak",
           "CrossingPeak", "forced_response", "unbalance_response", "harmonic_response",
           "frequency_response", "crossing_peaks", "orbit_axes", "ellipse_peak",
           "von_mises_components",
           # axial/torsional loads and the ND = 0 blades (issue 18; torsional_axial.py)
           "TORSIONAL_AXIAL_LOAD_DIRECTIONS", "TorsionalAxialLoad", "TorsionalAxialResponse",
           "NodalDiameterZeroBlades", "torsional_axial_response",
           "torsional_axial_peak_speeds"]

"""The published natural frequencies of a rotating uniform cantilever (hub radius 0).

Flapwise (out-of-plane) bending of a uniform Euler-Bernoulli cantilever spinning about an
axis through its root, nondimensional frequency ``omega / sqrt(EI / (rho A L^4))`` against
the nondimensional speed ``lambda = Omega sqrt(rho A L^4 / EI)``, modes 1 and 2:

    A. D. Wright, C. E. Smith, R. W. Thresher and J. L. C. Wang, "Vibration modes of
    centrifugally stiffened beams", Journal of Applied Mechanics 49 (1982) 197-202,
    Table 1;

which agrees with D. H. Hodges and M. J. Rutkowski, "Free-vibration analysis of rotating
beams by a variable-order finite-element method", AIAA Journal 19 (1981) 1459-1466, to all
printed digits. The tests of the strip method (lumped beams) and of the FE prestress
(solid beams) both read it from here.
"""

WRIGHT_1982_HUB0 = {
    0: (3.5160, 22.0345),
    1: (3.6817, 22.1810),
    2: (4.1373, 22.6149),
    4: (5.5850, 24.2733),
    6: (7.3604, 26.8091),
    8: (9.2568, 29.9954),
    10: (11.2023, 33.6404),
    12: (13.1702, 37.6031),
}
"""``lambda -> (mode 1, mode 2)`` nondimensional flapwise frequencies, hub radius 0."""

"""Slamming coefficient of a circular cylinder entering calm water at constant speed.

Cs is defined by F = (1/2) rho Cs D V^2, F the vertical force per unit length on a cylinder of
diameter D = 2R entering at constant speed V; s is the penetration of the keel below the
undisturbed surface. Both classical models take the added mass of the wetted part as that of a
flat plate of half-width c on the free surface, m_a = rho pi c^2 / 2, so that
F = d(m_a V)/dt = V^2 dm_a/ds:

- von Karman (1929), "The impact on seaplane floats during landing", NACA TN 321: c is the
  geometric half-width of the intersection with the undisturbed surface, c^2 = 2 R s - s^2,
  hence Cs = pi (1 - 2 s / D), pi at the first instant.
- Wagner (1932), "Ueber Stoss- und Gleitvorgaenge an der Oberflaeche von Fluessigkeiten", ZAMM
  12: the water piles up; for the locally parabolic body f(x) = x^2 / (2R), Wagner's condition
  int_0^{pi/2} f(c sin theta) d theta = (pi/2) s gives c^2 = 4 R s, hence Cs = 2 pi (at leading
  order in s/R; Faltinsen 1990, Sea Loads on Ships and Offshore Structures, sec. 9.2).
- Campbell & Weynberg (1980), "Measurement of parameters affecting slamming", Wolfson Unit for
  Marine Technology, Southampton, Report 440 (the fit quoted in DNV-RP-C205, sec. 8.3):
  Cs = 5.15 (D / (D + 19 s) + 0.107 s / D), an empirical fit to drop tests of cylinders.
- The modified Logvinovich model (MLM) of Korobkin (2004), "Analytical models of water impact",
  Eur. J. Appl. Math. 15, 821-838: Wagner's wetted half-width c(s) of the exact circle, the body
  potential expanded about the plate, phi_b = -V [sqrt(c^2 - x^2) + f(x) - s], and the full
  Bernoulli equation on the real surface with the exact body condition (the construction of
  ``theory.wagner``'s MLM for the wedge, there derived term by term; ``mlm_pressure`` here).
  It is a 2D potential-flow model without gravity, so it is the reference of a 2D run without
  gravity; Wagner's contact point reaches the equator (c = R) at s/D = (1 - 2/pi)/2 = 0.18,
  where the model ends (``MLM_LAST_S_OVER_D``).
- ``buoyancy_cs``: the weight of the water the cylinder displaces below the undisturbed surface,
  as a Cs, for reading a run with gravity against the gravity-free models above.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import optimize

PI = float(np.pi)


def von_karman(s_over_d):
    """Cs = pi (1 - 2 s/D) for 0 <= s/D <= 1/2 (von Karman 1929, geometric wetted width)."""
    s = np.asarray(s_over_d, float)
    return np.where((s >= 0) & (s <= 0.5), PI * (1.0 - 2.0 * s), np.nan)


def wagner(s_over_d):
    """Cs = 2 pi for s/D >= 0 (Wagner 1932, leading order in s/R)."""
    s = np.asarray(s_over_d, float)
    return np.where(s >= 0, 2.0 * PI, np.nan)


def campbell_weynberg(s_over_d):
    """Cs = 5.15 (1 / (1 + 19 s/D) + 0.107 s/D) (Campbell & Weynberg 1980)."""
    s = np.asarray(s_over_d, float)
    return np.where(s >= 0, 5.15 * (1.0 / (1.0 + 19.0 * s) + 0.107 * s), np.nan)


#: s/D at which Wagner's contact point reaches the cylinder's equator (c = R): the MLM's end
MLM_LAST_S_OVER_D = 0.5 * (1.0 - 2.0 / PI)
#: Gauss-Legendre nodes and weights on (0, 1) for the integrals over theta in (0, pi/2)
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(64)
_GL_X, _GL_W = 0.5 * (_GL_NODES + 1.0), 0.5 * _GL_WEIGHTS


def _circle(x, R):
    """(f, f') of the circle's lower half, keel at 0: f = R - sqrt(R^2 - x^2)."""
    r = np.sqrt(R * R - x * x)
    return R - r, x / r


def wagner_contact(s, R=1.0):
    """Wagner's wetted half-width c and dc/ds of a circle of radius R at keel depth s (s/D below
    ``MLM_LAST_S_OVER_D``): int_0^{pi/2} f(c sin t) dt = (pi/2) s (Wagner 1932), and by its
    derivative dc/ds = (pi/2) / int_0^{pi/2} f'(c sin t) sin t dt. Gauss-Legendre in t."""
    t = 0.5 * PI * _GL_X
    wetted = lambda c: 0.5 * PI * float(np.dot(_GL_W, _circle(c * np.sin(t), R)[0]))  # noqa: E731
    if not 0.0 < s < 2.0 * R * MLM_LAST_S_OVER_D:
        raise ValueError(f"s = {s!r}: Wagner's contact exists for 0 < s/D < {MLM_LAST_S_OVER_D:.4f}")
    c = optimize.brentq(lambda c: wetted(c) - 0.5 * PI * s, 0.0, R * (1.0 - 1e-12), xtol=1e-14 * R)
    slope_integral = 0.5 * PI * float(np.dot(_GL_W, _circle(c * np.sin(t), R)[1] * np.sin(t)))
    return c, 0.5 * PI / slope_integral


def mlm_pressure(x, s, R=1.0):
    """MLM pressure p / (rho V^2) on the circle at |x| < c, keel depth s, constant speed V
    (Korobkin 2004; the wedge's derivation in ``theory.wagner._mlm_cp`` with a curved body):

        p / (rho V^2) = c (dc/ds) / sqrt(c^2 - x^2) - 1/2 [1 + x^2 / ((c^2 - x^2)(1 + f'(x)^2))].
    """
    c, dc = wagner_contact(s, R)
    x = np.asarray(x, float)
    _, fx = _circle(np.minimum(np.abs(x), c), R)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = np.sqrt(c * c - x * x)
        p = c * dc / root - 0.5 * (1.0 + x * x / (root * root * (1.0 + fx * fx)))
    return np.where(np.abs(x) < c, p, np.nan)


def mlm_probe_pressure(arc, tau, *, radius, speed, rho=1000.0):
    """The MLM's pressure (Pa) at the point ``arc`` (m) along the circle from the keel, at
    ``tau`` (s, array) after the keel meets the water at constant ``speed``: ``mlm_pressure`` at
    x = R sin(arc / R) times rho V^2, where x < c; NaN where the model has no value (dry,
    tau <= 0, or s/D past ``MLM_LAST_S_OVER_D``). Negative near the contact point, where the
    model fails (its force leaves that part out)."""
    R = float(radius)
    x = R * math.sin(min(abs(float(arc)) / R, 0.5 * PI))
    out = []
    for t in np.atleast_1d(np.asarray(tau, float)):
        s = speed * t
        if not 0.0 < s < 2.0 * R * MLM_LAST_S_OVER_D:
            out.append(np.nan)
            continue
        out.append(rho * speed * speed * float(mlm_pressure(x / R, s / R)))  # lengths in R
    return np.array(out)


def mlm(s_over_d):
    """Cs = F / (0.5 rho V^2 D) of the MLM (Korobkin 2004) at constant speed: the pressure
    ``mlm_pressure`` integrated over the wetted part where it is positive (Korobkin's cut; it
    falls to -inf at the contact point), in x = c sin t, which removes the inverse square root.
    NaN outside 0 < s/D < ``MLM_LAST_S_OVER_D``. Tends to Wagner's 2 pi as s/D -> 0."""
    out = []
    for sd in np.atleast_1d(np.asarray(s_over_d, float)):
        if not 0.0 < sd < MLM_LAST_S_OVER_D:
            out.append(np.nan)
            continue
        c, dc = wagner_contact(2.0 * sd)   # R = 1, D = 2, s = 2 s/D

        def p_dx(t):  # p / (rho V^2) dx/dt at x = c sin t: c dc - c/2 [cos t + sin t tan t / (1 + f'^2)]
            _, fx = _circle(c * np.sin(t), 1.0)
            return c * dc - 0.5 * c * (np.cos(t) + np.sin(t) * np.tan(t) / (1.0 + fx * fx))

        if p_dx(0.0) <= 0.0:   # near c = R: dc/ds -> 0 and no pressure is left positive
            out.append(0.0)
            continue
        t_star = optimize.brentq(p_dx, 0.0, 0.5 * PI * (1.0 - 1e-12), xtol=1e-14)
        force = 2.0 * t_star * float(np.dot(_GL_W, p_dx(t_star * _GL_X)))  # F / (rho V^2 R), both sides
        out.append(force)                                                  # = F / (0.5 rho V^2 D)
    out = np.array(out)
    return out if np.ndim(s_over_d) else float(out[0])


def buoyancy_cs(s_over_d, *, diameter, speed, gravity=9.81):
    """The weight of the water displaced below the undisturbed surface, rho g A(s), as a Cs:
    2 g A / (V^2 D), A the circular segment of depth s, R^2 acos(1 - s/R) - (R - s) sqrt(2 R s - s^2).
    At D = 0.2 m, 2 m/s it is 0.07 at s/D = 0.15 and 0.29 at s/D = 0.4."""
    R = 0.5 * diameter
    s = np.clip(np.asarray(s_over_d, float), 0.0, 1.0) * diameter
    area = R * R * np.arccos(1.0 - s / R) - (R - s) * np.sqrt(np.maximum(2.0 * R * s - s * s, 0.0))
    return 2.0 * gravity * area / (speed * speed * diameter)

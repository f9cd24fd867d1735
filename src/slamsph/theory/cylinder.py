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

import numpy as np

from . import mlm as mlm_model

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


def _circle_f(x):
    return 1.0 - np.sqrt(1.0 - x * x)


def _circle_fx(x):
    return x / np.sqrt(1.0 - x * x)


#: the unit circle's lower half, keel at 0: f = 1 - sqrt(1 - x^2) (lengths in R)
UNIT_CIRCLE = mlm_model.Profile(f=_circle_f, fx=_circle_fx, x_max=1.0)


def wagner_contact(s, R=1.0):
    """Wagner's wetted half-width c and dc/ds of a circle of radius R at keel depth s (s/D below
    ``MLM_LAST_S_OVER_D``; ``theory.mlm.wagner_contact``)."""
    c, dc = mlm_model.wagner_contact(UNIT_CIRCLE, s / R)
    return c * R, dc


def mlm_pressure(x, s, R=1.0):
    """MLM pressure p / (rho V^2) on the circle at |x| < c, keel depth s, constant speed V
    (Korobkin 2004; ``theory.mlm.pressure``):

        p / (rho V^2) = c (dc/ds) / sqrt(c^2 - x^2) - 1/2 [1 + x^2 / ((c^2 - x^2)(1 + f'(x)^2))].
    """
    return mlm_model.pressure(UNIT_CIRCLE, np.asarray(x, float) / R, s / R)


def profile(radius: float) -> mlm_model.Profile:
    """The circle of ``radius`` (m) as ``theory.mlm``'s profile, keel at 0."""
    R = float(radius)
    return mlm_model.Profile(f=lambda x: R * _circle_f(x / R), fx=lambda x: _circle_fx(x / R), x_max=R)


def mlm(s_over_d):
    """Cs = F / (0.5 rho V^2 D) of the MLM (Korobkin 2004) at constant speed: the pressure
    ``mlm_pressure`` integrated over the wetted part where it is positive
    (``theory.mlm.slamming_coefficient``). NaN outside 0 < s/D < ``MLM_LAST_S_OVER_D``. Tends to
    Wagner's 2 pi as s/D -> 0."""
    return mlm_model.slamming_coefficient(UNIT_CIRCLE, s_over_d, 2.0)


def buoyancy_cs(s_over_d, *, diameter, speed, gravity=9.81):
    """The weight of the water displaced below the undisturbed surface, rho g A(s), as a Cs:
    2 g A / (V^2 D), A the circular segment of depth s, R^2 acos(1 - s/R) - (R - s) sqrt(2 R s - s^2).
    At D = 0.2 m, 2 m/s it is 0.07 at s/D = 0.15 and 0.29 at s/D = 0.4."""
    R = 0.5 * diameter
    s = np.clip(np.asarray(s_over_d, float), 0.0, 1.0) * diameter
    area = R * R * np.arccos(1.0 - s / R) - (R - s) * np.sqrt(np.maximum(2.0 * R * s - s * s, 0.0))
    return 2.0 * gravity * area / (speed * speed * diameter)

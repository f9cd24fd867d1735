"""The modified Logvinovich model (MLM) of a symmetric 2D body entering calm water at constant
speed V, for any body shape y = f(|x|) above its keel (Korobkin 2004, "Analytical models of
water impact", Eur. J. Appl. Math. 15, 821-838).

- Wagner's condition fixes the half-width c of the wetted part at keel depth s (Wagner 1932,
  ZAMM 12): int_0^{pi/2} f(c sin t) dt = (pi/2) s; its derivative gives
  dc/ds = (pi/2) / int_0^{pi/2} f'(c sin t) sin t dt.
- The body potential is the expanding flat plate's, expanded about the plate:
  phi_b = -V [sqrt(c^2 - x^2) + f(x) - s]; the full Bernoulli equation on the real surface with
  the exact body condition gives (the derivation is ``theory.wagner._mlm_cp``'s, with f' a
  function of x):

      p / (rho V^2) = c (dc/ds) / sqrt(c^2 - x^2) - 1/2 [1 + x^2 / ((c^2 - x^2)(1 + f'(x)^2))].

- The force is that pressure integrated where it is positive (it falls to -inf at the contact
  point; Korobkin leaves that part out), in x = c sin t, which removes the inverse square root:
  F / (rho V^2) = 2 int_0^{t*} (c dc/ds - c/2 [cos t + sin t tan t / (1 + f'^2)]) dt.

2D potential flow without gravity, air or compressibility. The model ends where Wagner's contact
reaches the end of the profile (a circle's equator, a chine, a hull's widest point).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy import optimize

PI = math.pi
#: Gauss-Legendre nodes and weights on (0, 1) for the integrals over t in (0, pi/2) (128: a
#: polyline's kinks make the integrands' derivatives jump)
_GL_NODES, _GL_WEIGHTS = np.polynomial.legendre.leggauss(128)
_GL_X, _GL_W = 0.5 * (_GL_NODES + 1.0), 0.5 * _GL_WEIGHTS


@dataclass(frozen=True)
class Profile:
    """A symmetric body's shape y = f(x) >= 0 above its keel for 0 <= x < x_max, with its slope
    fx = f'(x) >= 0 (both vectorised callables)."""

    f: Callable
    fx: Callable
    x_max: float

    def wetted(self, c: float) -> float:
        """int_0^{pi/2} f(c sin t) dt."""
        return 0.5 * PI * float(np.dot(_GL_W, self.f(c * np.sin(0.5 * PI * _GL_X))))

    @property
    def last_depth(self) -> float:
        """The keel depth s at which Wagner's contact reaches x_max: the model's end."""
        return 2.0 / PI * self.wetted(self.x_max)


def polyline(x, y) -> Profile:
    """The profile of a polyline from the keel (x[0] = y[0] = 0) outwards, x increasing and y
    not decreasing (a section's starboard side up to its widest point)."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.ndim != 1 or x.size < 2 or x.shape != y.shape or x[0] != 0.0 or y[0] != 0.0:
        raise ValueError("a profile is a polyline from the keel at (0, 0) with at least 2 points")
    if np.any(np.diff(x) <= 0) or np.any(np.diff(y) < 0):
        raise ValueError("a profile's x must increase and its y must not decrease")
    slopes = np.diff(y) / np.diff(x)

    def fx(q):
        k = np.clip(np.searchsorted(x, np.asarray(q, float), side="right") - 1, 0, slopes.size - 1)
        return slopes[k]

    return Profile(f=lambda q: np.interp(q, x, y), fx=fx, x_max=float(x[-1]))


def wagner_contact(profile: Profile, s: float) -> tuple[float, float]:
    """Wagner's (c, dc/ds) at keel depth s, 0 < s < ``profile.last_depth``."""
    if not 0.0 < s < profile.last_depth:
        raise ValueError(f"s = {s!r}: Wagner's contact exists for 0 < s < {profile.last_depth:.6g}")
    c = optimize.brentq(lambda c: profile.wetted(c) - 0.5 * PI * s, 0.0, profile.x_max,
                        xtol=1e-14 * profile.x_max)
    t = 0.5 * PI * _GL_X
    slope_integral = 0.5 * PI * float(np.dot(_GL_W, profile.fx(c * np.sin(t)) * np.sin(t)))
    return c, 0.5 * PI / slope_integral


def pressure(profile: Profile, x, s: float):
    """p / (rho V^2) at |x| < c (NaN elsewhere), keel depth s."""
    c, dc = wagner_contact(profile, s)
    x = np.asarray(x, float)
    fx = profile.fx(np.minimum(np.abs(x), c))
    with np.errstate(divide="ignore", invalid="ignore"):
        root2 = c * c - x * x
        p = c * dc / np.sqrt(root2) - 0.5 * (1.0 + x * x / (root2 * (1.0 + fx * fx)))
    return np.where(np.abs(x) < c, p, np.nan)


def force(profile: Profile, s: float) -> float:
    """F / (rho V^2), both sides, at keel depth s: the positive pressure's integral; 0 where no
    pressure is left positive (near the model's end, where dc/ds falls towards 0)."""
    c, dc = wagner_contact(profile, s)

    def p_dx(t):
        fx = profile.fx(c * np.sin(t))
        return c * dc - 0.5 * c * (np.cos(t) + np.sin(t) * np.tan(t) / (1.0 + fx * fx))

    if p_dx(0.0) <= 0.0:
        return 0.0
    t_star = optimize.brentq(p_dx, 0.0, 0.5 * PI * (1.0 - 1e-12), xtol=1e-14)
    return 2.0 * t_star * float(np.dot(_GL_W, p_dx(t_star * _GL_X)))


def slamming_coefficient(profile: Profile, s_over_d, breadth: float):
    """Cs = F / (0.5 rho V^2 D) by s/D, D = ``breadth`` (m, the profile in m too); NaN outside
    0 < s < ``profile.last_depth``."""
    out = np.array([2.0 * force(profile, sd * breadth) / breadth if 0.0 < sd * breadth < profile.last_depth
                    else np.nan for sd in np.atleast_1d(np.asarray(s_over_d, float))])
    return out if np.ndim(s_over_d) else float(out[0])


def probe_pressure(profile: Profile, x: float, tau, *, speed: float, rho: float = 1000.0):
    """The pressure (Pa) at the body's point at |x| (m) at times ``tau`` (s) after the keel meets
    the water at constant ``speed``: rho V^2 ``pressure`` while Wagner's contact covers x; NaN
    where the model has no value (dry, tau <= 0, past the model's end). Negative near the
    contact point, where the model fails (its force leaves that part out)."""
    out = []
    for t in np.atleast_1d(np.asarray(tau, float)):
        s = speed * t
        ok = 0.0 < s < profile.last_depth
        out.append(rho * speed * speed * float(pressure(profile, abs(float(x)), s)) if ok else np.nan)
    return np.array(out)

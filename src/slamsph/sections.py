"""2D body sections (closed polygons) and their boundary particles.

A ``Section`` is a closed polygon traversed counter-clockwise, in coordinates relative to its
keel: vertex 0 is the keel point (the lowest point, on the section's axis for symmetric
sections), at (0, 0). Arc length ``s`` runs from the keel along the starboard side (the
counter-clockwise direction: +x first), so probes are placed "s metres from the keel".

Boundary particles: ``layers`` closed layers parallel to the surface, the k-th a distance
(k + 1/2) dx inside it (so the geometric surface lies half a spacing outside the particles, as
for the tank walls and the wedge), each resampled uniformly at a spacing close to dx, starting
half a spacing from the keel. A symmetric section therefore gets a mirror-symmetric lattice with
no particle on the axis (what a half-domain run with a mirror plane needs). The inside stays
hollow: the closed layers keep the fluid out.

Sources of shapes: ``cylinder(radius)``; ``from_offsets(z, half_breadth)``, the usual ship-section
offsets table (half-breadths at heights above the keel, closed by a flat deck); ``from_points(x, y)``
any closed polygon; ``load_csv(path)`` reads either form from a CSV with a header row.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .config import ConfigError
from .geometry import Lattice, nearest_surface_normals, segment_offsets


@dataclass(frozen=True)
class Section:
    x: np.ndarray   # vertices, counter-clockwise, vertex 0 = keel at (0, 0)
    y: np.ndarray
    name: str = "section"

    def __post_init__(self):
        if self.x.size < 3:
            raise ConfigError(f"{self.name}: a section needs at least 3 vertices")

    # -- basic geometry -------------------------------------------------------------------
    def _closed(self):
        return np.append(self.x, self.x[0]), np.append(self.y, self.y[0])

    @property
    def perimeter(self) -> float:
        xc, yc = self._closed()
        return float(np.sum(np.hypot(np.diff(xc), np.diff(yc))))

    @property
    def breadth(self) -> float:
        return float(self.x.max() - self.x.min())

    @property
    def height(self) -> float:
        return float(self.y.max() - self.y.min())

    @property
    def area(self) -> float:
        xc, yc = self._closed()
        return 0.5 * float(np.sum(xc[:-1] * yc[1:] - xc[1:] * yc[:-1]))

    @property
    def centroid(self) -> tuple[float, float]:
        """Centroid (x, y) of the polygon's area."""
        xc, yc = self._closed()
        cross = xc[:-1] * yc[1:] - xc[1:] * yc[:-1]
        a6 = 3.0 * float(np.sum(cross))
        return (float(np.sum((xc[:-1] + xc[1:]) * cross)) / a6,
                float(np.sum((yc[:-1] + yc[1:]) * cross)) / a6)

    def symmetric(self, tol: float = 1e-9) -> bool:
        """Mirror-symmetric about x = 0 (the vertex set maps onto itself)."""
        pts = np.column_stack([self.x, self.y])
        mirrored = np.column_stack([-self.x, self.y])
        scale = max(self.breadth, self.height)
        d = np.min(np.hypot(mirrored[:, None, 0] - pts[None, :, 0], mirrored[:, None, 1] - pts[None, :, 1]), axis=1)
        return bool(np.all(d < tol * scale))

    def starboard_profile(self) -> tuple[np.ndarray, np.ndarray]:
        """(x, y) of the vertices from the keel along the starboard side while x increases and y
        does not fall (to the widest point, or a vertical side's foot): the shape y = f(x) a
        Wagner-type model of an upright entry needs."""
        k = 0
        while k + 1 < self.x.size and self.x[k + 1] > self.x[k] and self.y[k + 1] >= self.y[k]:
            k += 1
        return self.x[:k + 1].copy(), self.y[:k + 1].copy()

    def at(self, s) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(x, y, nx, ny) at arc lengths s from the keel (starboard first); n the outward normal
        of the edge the point lies on."""
        xc, yc = self._closed()
        seg = np.hypot(np.diff(xc), np.diff(yc))
        cum = np.concatenate([[0.0], np.cumsum(seg)])
        s = np.mod(np.asarray(s, float), cum[-1])
        k = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, seg.size - 1)
        f = (s - cum[k]) / np.where(seg[k] > 0, seg[k], 1.0)
        tx = np.diff(xc)[k] / np.where(seg[k] > 0, seg[k], 1.0)
        ty = np.diff(yc)[k] / np.where(seg[k] > 0, seg[k], 1.0)
        return xc[k] + f * (xc[k + 1] - xc[k]), yc[k] + f * (yc[k + 1] - yc[k]), ty, -tx

    def distance_to_surface(self, px, py) -> np.ndarray:
        xc, yc = self._closed()
        return np.min(np.hypot(*segment_offsets(px, py, xc[:-1], yc[:-1], xc[1:], yc[1:])), axis=1)

    def contains(self, px, py) -> np.ndarray:
        from matplotlib.path import Path as MplPath

        return MplPath(np.column_stack([self.x, self.y])).contains_points(np.column_stack([px, py]))

    # -- boundary particles ---------------------------------------------------------------
    def _offset_vertices(self, d: float):
        """Vertices moved a distance d inwards along the mitred vertex normals."""
        x, y = self.x, self.y
        xp, yp = np.roll(x, 1), np.roll(y, 1)
        xn, yn = np.roll(x, -1), np.roll(y, -1)

        def unit_normal(ax, ay, bx, by):
            ex, ey = bx - ax, by - ay
            L = np.hypot(ex, ey)
            L = np.where(L > 0, L, 1.0)
            return ey / L, -ex / L          # outward for a counter-clockwise polygon

        n1x, n1y = unit_normal(xp, yp, x, y)
        n2x, n2y = unit_normal(x, y, xn, yn)
        mx, my = n1x + n2x, n1y + n2y
        mlen = np.hypot(mx, my)
        mx, my = np.where(mlen > 1e-12, mx / np.where(mlen > 1e-12, mlen, 1), n2x), np.where(
            mlen > 1e-12, my / np.where(mlen > 1e-12, mlen, 1), n2y)
        cos_half = np.clip(mx * n2x + my * n2y, 0.2, 1.0)  # limit the mitre at sharp corners
        return x - d * mx / cos_half, y - d * my / cos_half

    def boundary_particles(self, dx: float, layers: int) -> Lattice:
        xs, ys = [], []
        for k in range(layers):
            d = (k + 0.5) * dx
            ox, oy = self._offset_vertices(d)
            layer = Section(ox, oy, self.name)
            n = max(4, int(round(layer.perimeter / dx)))
            n += n % 2                       # even: no particle on the axis of a symmetric section
            s = (np.arange(n) + 0.5) * layer.perimeter / n
            px, py, _, _ = layer.at(s)
            # drop points of a self-intersecting offset (narrow parts): outside, or too close
            keep = self.contains(px, py) & (self.distance_to_surface(px, py) > d - 0.3 * dx)
            xs.append(px[keep])
            ys.append(py[keep])
        x = np.concatenate(xs)
        y = np.concatenate(ys)
        nx, ny = nearest_surface_normals(x, y, self.x, self.y, np.roll(self.x, -1), np.roll(self.y, -1))
        return Lattice(x, y, np.full(x.size, dx * dx), nx, ny)


def _from_keel(x: np.ndarray, y: np.ndarray, name: str) -> Section:
    """A counter-clockwise polygon starting at its keel point, translated to put it at (0, 0)."""
    x = np.asarray(x, float)
    y = np.asarray(y, float)
    if x.shape != y.shape or x.ndim != 1:
        raise ConfigError(f"{name}: x and y must be lists of equal length")
    if np.hypot(x[0] - x[-1], y[0] - y[-1]) < 1e-12:
        x, y = x[:-1], y[:-1]
    if x.size < 3:
        raise ConfigError(f"{name}: a section needs at least 3 distinct points")
    area = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    if abs(area) < 1e-14:
        raise ConfigError(f"{name}: the polygon has no area")
    if area < 0:
        x, y = x[::-1], y[::-1]
    k = int(np.argmin(y + 1e-9 * np.abs(x)))   # the lowest vertex (the one nearest the axis)
    x, y = np.roll(x, -k), np.roll(y, -k)
    return Section(x - x[0], y - y[0], name)


def cylinder(radius: float, *, vertices_per_dx: int = 4, dx: float | None = None) -> Section:
    """A circle of ``radius``, keel at (0, 0), centre at (0, radius)."""
    if not radius > 0:
        raise ConfigError(f"radius = {radius} m must be > 0")
    n = 720 if dx is None else max(64, int(math.ceil(2 * math.pi * radius / dx * vertices_per_dx)))
    n += (-n) % 4      # a multiple of 4: vertices at the keel, the top and both sides
    th = -0.5 * math.pi + 2 * math.pi * np.arange(n) / n
    return Section(radius * np.cos(th), radius + radius * np.sin(th), "cylinder")


def from_offsets(z, half_breadth, *, name: str = "section") -> Section:
    """A symmetric section from offsets: half-breadths (m) at heights z (m) above the keel,
    z increasing, closed by a flat deck at the top height."""
    z = np.asarray(z, float)
    hb = np.asarray(half_breadth, float)
    if z.ndim != 1 or z.size < 2 or z.shape != hb.shape:
        raise ConfigError(f"{name}: offsets need at least two (z, half_breadth) rows")
    if np.any(np.diff(z) <= 0):
        raise ConfigError(f"{name}: offsets' z must be strictly increasing")
    if np.any(hb < 0) or hb[-1] <= 0:
        raise ConfigError(f"{name}: half-breadths must be >= 0 and the top one > 0")
    z = z - z[0]
    right_x = list(hb)
    right_y = list(z)
    if hb[0] > 0:  # flat bottom: start on the axis
        right_x = [0.0] + right_x
        right_y = [0.0] + right_y
    x = right_x + [0.0] + [-v for v in right_x[::-1] if v > 0]
    y = right_y + [z[-1]] + [yy for v, yy in zip(right_x[::-1], right_y[::-1]) if v > 0]
    return _from_keel(np.array(x), np.array(y), name)


def from_points(x, y, *, name: str = "section") -> Section:
    return _from_keel(x, y, name)


def load_csv(path) -> Section:
    """A section from a CSV with a header: columns ``z, half_breadth`` (offsets, symmetric) or
    ``x, y`` (a closed polygon, in either direction); lengths in m."""
    path = Path(path)
    try:
        lines = [ln.strip() for ln in path.read_text(encoding="utf-8").splitlines()]
    except FileNotFoundError:
        raise ConfigError(f"section file {path} does not exist") from None
    lines = [ln for ln in lines if ln and not ln.startswith("#")]
    if len(lines) < 3:
        raise ConfigError(f"section file {path}: expected a header and at least 2 rows")
    header = [h.strip().lower() for h in lines[0].split(",")]
    try:
        rows = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    except ValueError as exc:
        raise ConfigError(f"section file {path}: {exc}") from None
    if rows.ndim != 2 or rows.shape[1] != len(header):
        raise ConfigError(f"section file {path}: every row needs {len(header)} values")
    cols = {h: rows[:, i] for i, h in enumerate(header)}
    if {"z", "half_breadth"} <= set(cols):
        return from_offsets(cols["z"], cols["half_breadth"], name=path.stem)
    if {"x", "y"} <= set(cols):
        return from_points(cols["x"], cols["y"], name=path.stem)
    raise ConfigError(f"section file {path}: the header must name z,half_breadth or x,y (got {header})")

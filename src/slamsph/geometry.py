"""Particle lattices for fluid blocks and tank walls, and the wall normals of boundary lattices."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Lattice:
    """Points of a lattice and the area each represents (m^2 per unit width); for boundary
    particles also the unit wall normal into the fluid (nx, ny; None for a fluid lattice)."""

    x: np.ndarray
    y: np.ndarray
    area: np.ndarray
    nx: np.ndarray | None = None
    ny: np.ndarray | None = None

    @property
    def n(self) -> int:
        return int(self.x.size)

    def subset(self, keep: np.ndarray) -> "Lattice":
        """The points where ``keep`` is true, with their normals."""
        pick = (lambda a: None if a is None else a[keep])  # noqa: E731
        return Lattice(self.x[keep], self.y[keep], self.area[keep], pick(self.nx), pick(self.ny))


def nearest_surface_normals(px, py, ax, ay, bx, by, *, tie: float = 1e-6, block: int = 2_000_000):
    """(nx, ny): for each point p, the unit vector from p to its nearest point q on the segments
    a_k -> b_k, the wall normal into the fluid at a boundary particle that lies inside a solid
    (segments: the solid's surface) or outside a container (segments: its walls). Where several
    segments are nearest within ``tie`` x the distance (a particle on a wedge's centre line, a
    tank's corner), the mean of their directions (the bisector). Points on a segment: (0, 0).
    The points go in chunks of about ``block`` / (number of segments): a fine section's outline
    has thousands of segments."""
    px = np.asarray(px, float).ravel()
    py = np.asarray(py, float).ravel()
    step = max(1, block // max(1, np.size(ax)))
    if px.size > step:
        parts = [_nearest_normals(px[k:k + step], py[k:k + step], ax, ay, bx, by, tie)
                 for k in range(0, px.size, step)]
        return np.concatenate([p[0] for p in parts]), np.concatenate([p[1] for p in parts])
    return _nearest_normals(px, py, ax, ay, bx, by, tie)


def segment_offsets(px, py, ax, ay, bx, by) -> tuple[np.ndarray, np.ndarray]:
    """(ox, oy)[k, m]: point k minus its nearest point on the segment a_m -> b_m (a segment of
    length 0 is its point a), arrays of shape (points, segments)."""
    ax, ay, bx, by = (np.asarray(a, float) for a in (ax, ay, bx, by))
    ex, ey = bx - ax, by - ay
    L2 = np.where(ex * ex + ey * ey > 0, ex * ex + ey * ey, 1.0)
    px = np.asarray(px, float)[:, None]
    py = np.asarray(py, float)[:, None]
    t = np.clip(((px - ax) * ex + (py - ay) * ey) / L2, 0.0, 1.0)
    return px - ax - t * ex, py - ay - t * ey


def _nearest_normals(px, py, ax, ay, bx, by, tie):
    """``nearest_surface_normals`` of one chunk of points."""
    ox, oy = segment_offsets(px, py, ax, ay, bx, by)
    qx, qy = -ox, -oy
    d = np.hypot(qx, qy)
    dmin = d.min(axis=1, keepdims=True)
    near = d <= dmin * (1.0 + tie)
    safe = np.where(d > 0, d, 1.0)
    sx = np.where(near, qx / safe, 0.0).sum(axis=1)
    sy = np.where(near, qy / safe, 0.0).sum(axis=1)
    norm = np.hypot(sx, sy)
    ok = (norm > 1e-12) & (dmin[:, 0] > 0)
    return np.where(ok, sx / np.where(ok, norm, 1.0), 0.0), np.where(ok, sy / np.where(ok, norm, 1.0), 0.0)


def block(x0: float, x1: float, y0: float, y1: float, dx: float) -> Lattice:
    """Cell-centred lattice filling [x0, x1] x [y0, y1]: n = round(width / dx) points across,
    spaced width / n (within half a percent of dx for the usual sizes), so the block's edges
    lie half a spacing from the outer points on every side."""
    if x1 <= x0 or y1 <= y0:
        return Lattice(np.empty(0), np.empty(0), np.empty(0))
    nx = max(1, int(round((x1 - x0) / dx)))
    ny = max(1, int(round((y1 - y0) / dx)))
    sx = (x1 - x0) / nx
    sy = (y1 - y0) / ny
    xs = x0 + (np.arange(nx) + 0.5) * sx
    ys = y0 + (np.arange(ny) + 0.5) * sy
    xx, yy = np.meshgrid(xs, ys, indexing="xy")
    return Lattice(xx.ravel(), yy.ravel(), np.full(nx * ny, sx * sy))


def join(*parts: Lattice) -> Lattice:
    """One lattice of several (normals where every part has them)."""
    normals = all(p.nx is not None for p in parts)
    return Lattice(
        np.concatenate([p.x for p in parts]),
        np.concatenate([p.y for p in parts]),
        np.concatenate([p.area for p in parts]),
        np.concatenate([p.nx for p in parts]) if normals else None,
        np.concatenate([p.ny for p in parts]) if normals else None,
    )


def wall_layers(h_factor: float, support: float = 2.0) -> int:
    """Number of boundary layers that fill the kernel support: ceil(support * h / dx)."""
    return int(math.ceil(support * h_factor - 1e-9))


def tank_walls(length: float, height: float, dx: float, layers: int) -> Lattice:
    """Boundary particles of an open-top tank [0, length] x [0, height]: ``layers`` layers of a
    Cartesian lattice below the floor and outside both side walls (corners filled), each layer
    dx thick, so the first wall layer lies half a spacing outside the wall line; each with the
    normal toward its nearest wall point (diagonal in the corners)."""
    t = layers * dx
    left = block(-t, 0.0, -t, height, dx)
    right = block(length, length + t, -t, height, dx)
    floor = block(0.0, length, -t, 0.0, dx)
    walls = join(left, right, floor)
    nx, ny = nearest_surface_normals(walls.x, walls.y, [0.0, 0.0, length], [height, 0.0, 0.0],
                                     [0.0, length, length], [0.0, 0.0, height])
    return Lattice(walls.x, walls.y, walls.area, nx, ny)


def wedge_body(deadrise_deg: float, breadth: float, dx: float, layers: int, *, centreline: bool = True,
               inset: float = 0.0) -> Lattice:
    """Boundary particles of a symmetric wedge, in coordinates relative to its apex (0, 0).

    Each face (from the apex to the knuckle at half-breadth, height (b/2) tan(beta)) carries
    ``layers`` layers of particles parallel to it, spaced dx along the face and dx apart in
    depth, the first layer dx/2 inside the face (so the geometric face lies half a spacing
    outside the particles, as the tank walls do); odd layers are shifted by dx/2 along the face
    (staggered). Each face's layers stop at the centre line, where the two faces share one
    particle per unstaggered layer, so they do not overlap. With ``centreline=False`` no
    particle lies on the centre line (every layer starts half a spacing from it, unstaggered):
    the lattice is then symmetric by mirroring, as a half-domain run with a symmetry plane needs.
    A closed lid of ``layers`` horizontal rows under the top keeps fluid out of the hollow.
    ``inset`` (in dx, >= 0) moves every face layer that much further inside the face: the first
    then lies (0.5 + inset) dx inside it (``WedgeEntry.face_inset``)."""
    beta = math.radians(deadrise_deg)
    half = 0.5 * breadth
    top = half * math.tan(beta)
    face_len = half / math.cos(beta)
    cb, sb = math.cos(beta), math.sin(beta)
    xs, ys = [], []
    for k in range(layers):
        d = (k + 0.5 + inset) * dx
        shift = 0.5 * dx if (k % 2 == 1 or not centreline) else 0.0
        s_c = d * math.tan(beta)  # where this layer's line crosses the centre line
        s = s_c + shift + np.arange(0.0, face_len, dx)
        # right face: point = s (cos b, sin b) + d (-sin b, cos b); x = (s - s_c) cos b
        x = s * cb - d * sb
        y = s * sb + d * cb
        keep = (y <= top - 0.5 * dx + 1e-12) & (s <= face_len + 1e-12)
        x, y = x[keep], y[keep]
        side = x > 1e-9 * dx
        xs += [x, -x[side]]
        ys += [y, y[side]]
    xr = np.concatenate(xs)
    yr = np.concatenate(ys)
    # lid: rows below the top, inside the wedge and clear of the face layers
    lid_x, lid_y = [], []
    for k in range(layers):
        y = top - (k + 0.5) * dx
        if y <= 0:
            break
        xmax = y / math.tan(beta)  # face at this height
        half_row = np.arange(0.0 if centreline else 0.5 * dx, xmax + 1e-12, dx)
        xl = np.concatenate([-half_row[half_row > 0][::-1], half_row])
        dist = (xmax - np.abs(xl)) * sb  # distance to the nearest face
        keep = dist >= (layers + inset) * dx - 1e-12
        lid_x.append(xl[keep])
        lid_y.append(np.full(int(keep.sum()), y))
    if lid_x:
        xr = np.concatenate([xr] + lid_x)
        yr = np.concatenate([yr] + lid_y)
    # normals toward the nearest of the faces and the top (a centre-line particle: straight down)
    nx, ny = nearest_surface_normals(xr, yr, [0.0, 0.0, half], [0.0, 0.0, top], [half, -half, -half],
                                     [top, top, top])
    return Lattice(xr, yr, np.full(xr.size, dx * dx), nx, ny)

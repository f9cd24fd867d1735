"""Every reading of a body's straight faces in one compiled call a step (issue 23): the reaction
pressure at the probes' sensors and along each face (``surface.reaction_pressure``), the face's
force and moment from it (``surface.integrate_face_load``), the spray root by thickness and by
the turnover point (``spray_root``) and whether the face is wet next to the apex. The answers
are those of the separate read-outs bit for bit (``backends.cpu_faces``). The caller keeps the
readings for the step, so that the measurements of one sample (probes, force, wetted length)
share them (the wedge's ``WedgeNow``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .backends.cpu_faces import make_face_reader
from .spray_root import (TURNOVER_NEAREST, TURNOVER_REFINE, root_at_column, thin_scan_points,
                         turnover_found, turnover_in_reach, turnover_unscanned)
from .surface import (REACTION_SMOOTHING, WET_REACH, WET_SPAN, Face, FaceLoad, body_loads, contact_grid,
                      sensor_points, surface_grid)


@dataclass(frozen=True)
class FaceReadings:
    """The readings of the faces (in the order given) at one step of a simulation."""

    #: (faces, sensors): the pressure (Pa) of each sensor, NaN while it is all dry
    sensors: np.ndarray
    #: (faces, points): the pressure (Pa) at the profile's arc lengths, NaN where dry
    profile: np.ndarray
    #: the force and moment (about the point given) of each face's profile
    loads: tuple[FaceLoad, ...]
    #: the spray root by thickness of each face (m along it; 0 while the apex is above the water)
    roots: tuple[float, ...]
    #: (s, n) of each face's turnover point (``spray_root.spray_root_turnover``)
    turnovers: tuple[tuple[float, float], ...]
    #: whether each face is wet next to the apex (``wedge_outputs.APEX_WET_S``)
    apex_wet: tuple[bool, ...]


@dataclass(frozen=True)
class FaceReadout:
    """What to read on the faces: the sensors' centres (m along each face) and footprint (m),
    the profile's arc lengths, the thickness rule's offset and root thickness (m) and the arc
    length of the apex's wet test (m)."""

    sensor_s: tuple[float, ...]
    footprint: float
    profile_s: tuple[float, ...]
    offset: float
    root_thickness: float
    apex_s: float


def face_readings(sim, faces: tuple[Face, ...], readout: FaceReadout, *, about: tuple[float, float],
                  depth: float) -> FaceReadings:
    """The readings of straight ``faces`` of one length (module docstring), the moments about
    ``about``, the spray roots for the apex ``depth`` (m) below the calm water."""
    length = faces[0].length
    if any(f.length != length for f in faces):
        raise ValueError("face_readings reads faces of one length")
    dx = sim.dx
    kern = sim.scheme.kernel
    geometry = _geometry(readout, length, len(faces), dx, sim.h, kern.support) + (float(about[0]), float(about[1]))
    thin_s, n_depths = thin_scan_points(dx, length, readout.root_thickness)
    scans = (depth > 0.0, thin_s, readout.offset, 0.5 * dx, n_depths, readout.root_thickness,
             turnover_in_reach(dx, depth), TURNOVER_NEAREST * dx, depth, dx, 2.0 * dx, TURNOVER_REFINE)
    loads = body_loads(sim)
    p, g, c = sim.particles, sim.grid, sim.cells
    particles = (p.x, p.y, p.m, p.rho, p.kind, c.cell_start, c.order, g.xmin, g.ymin, 1.0 / g.cell_size,
                 g.ncx, g.ncy, sim.h)
    rows = np.array([[f.x0, f.y0, f.tx, f.ty, f.nx, f.ny, f.length] for f in faces])
    reader = make_face_reader(kern.w, kern.support, len(faces) > 1)  # two faces: one a thread
    sensors, profile, face_loads, columns, turnover, apex_wet = reader(
        rows, (loads.x, loads.y, loads.fx, loads.fy), geometry, scans, particles)
    roots = tuple(root_at_column(int(k), thin_s, length) if depth > 0.0 else 0.0 for k in columns)
    if turnover_in_reach(dx, depth):
        turnovers = tuple(turnover_found(s, n, depth) for s, n in turnover)
    else:
        turnovers = (turnover_unscanned(depth),) * len(faces)
    return FaceReadings(sensors, profile, tuple(FaceLoad(*map(float, r)) for r in face_loads), roots,
                        turnovers, tuple(bool(w) for w in apex_wet))


@lru_cache(maxsize=64)
def _geometry(readout: FaceReadout, length: float, n_faces: int, dx: float, h: float, support: float):
    """The reader's arguments that depend on the read-out and the resolution only."""
    grid = surface_grid(length, dx / 8.0)
    load_grid = np.concatenate([grid] * n_faces)
    load_start = np.arange(n_faces + 1, dtype=np.int64) * grid.size
    sensor_s, n_sub = sensor_points(np.array(readout.sensor_s), readout.footprint, dx, length)
    profile_s, _ = sensor_points(np.array(readout.profile_s), 0.0, dx, length)
    reach = support * h + dx
    return (load_grid, load_start, reach * reach, contact_grid(length, 0.5 * dx), WET_REACH * dx,
            sensor_s, n_sub, profile_s, REACTION_SMOOTHING * h, dx, WET_SPAN[0], WET_SPAN[1],
            readout.apex_s)

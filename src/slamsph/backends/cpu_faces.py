"""CPU backend, every reading of a body's straight faces in one compiled call a step
(``slamsph.faces``): the reaction pressure at the probes' sensor points and along each face, the
face's force and moment from it, the spray root by thickness and by the turnover point, and
whether the face is wet next to the apex. It composes the loops the separate read-outs use
(``cpu_readout``, ``cpu_cells``, ``cpu_scans``), in their order and with their inputs, so its
answers are theirs bit for bit; one call rather than tens of Python calls between them (right
after a step those cost more than the loops: issue 23). Two or more faces are read in parallel, a
face a thread: each writes only its own rows, so the answers do not depend on the threads (the
two faces of a 5 mm wedge: 0.54 ms of measurements a step against 0.71, interleaved, 2 threads).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from numba import njit, prange

from .cpu_cells import make_face_contact_count
from .cpu_readout import face_load, loads_on_faces, reaction_sensors, wet_at
from .cpu_scans import make_thin_scan, make_turnover_scan
from .jit_cache import cached


@lru_cache(maxsize=None)
def make_face_reader(w_fn, support, parallel: bool = False):
    """``read(faces, loads, geometry, scans, particles)`` of straight faces, each argument a
    tuple (numba unpacks it); ``parallel``: the faces on the threads (for two or more: a region
    costs more than one face's reading saves):

    - faces: (n, 7) array, a row (x0, y0, tx, ty, nx, ny, length) a face (origin, unit tangent,
      unit outward normal, length);
    - loads: (x, y, fx, fy) of the body loads (``surface.body_loads``);
    - geometry: (load_grid, load_start, reach2, contact_grid, wet_reach, sensor_s, n_sub,
      profile_s, h_smooth, dx, span_before, span_beyond, apex_s, cx, cy): the faces' points for
      the loads (``surface.surface_grid``, concatenated, face k from load_start[k]), the
      contact test's points (``surface.contact_grid``, the faces being of one length), the
      sensor points (n_sub a sensor) and the profile's, the smoothing length, the wet span,
      the arc length of the apex's wet test and the point the moment is taken about;
    - scans: (scan_roots, thin_s, thin_offset, thin_step, n_depths, thin, scan_turnover, n_lo,
      n_hi, dn, ds, refine): ``cpu_scans.make_thin_scan``'s and ``make_turnover_scan``'s
      arguments (each scan run where its flag is set);
    - particles: (x, y, m, rho, kind, cell_start, order, grid_x0, grid_y0, inv_cell, ncx, ncy, h).

    Returns (sensors (n, n_sensors), profile (n, profile_s.size), loads (n, 3): Fx, Fy, Mz of
    the profile, root column (n,), turnover (n, 2), apex wet (n,))."""
    thin_scan = make_thin_scan(w_fn, support)
    turnover_scan = make_turnover_scan(w_fn, support)
    contact_count = make_face_contact_count()

    def read(faces, loads, geometry, scans, particles):
        lx, ly, lfx, lfy = loads
        (load_grid, load_start, reach2, contact_grid, wet_reach, sensor_s, n_sub, profile_s,
         h_smooth, dx, span_before, span_beyond, apex_s, cx, cy) = geometry
        (scan_roots, thin_s, thin_offset, thin_step, n_depths, thin, scan_turnover, n_lo, n_hi,
         dn, ds, refine) = scans
        x, y, m, rho, kind, cell_start, order, grid_x0, grid_y0, inv_cell, ncx, ncy, h = particles
        n = faces.shape[0]
        side, s_load, q_load = loads_on_faces(lx, ly, lfx, lfy, faces, load_grid, load_start, reach2)
        sensors = np.empty((n, sensor_s.size // n_sub))
        profile = np.empty((n, profile_s.size))
        face_loads = np.empty((n, 3))
        root_column = np.full(n, -2, np.int64)
        turnover = np.full((n, 2), np.nan)
        apex_wet = np.empty(n, np.bool_)
        apex = np.full(1, apex_s)
        for k in prange(n):  # the faces in parallel: each writes its own rows
            x0, y0, tx, ty, nx, ny, length = faces[k, 0], faces[k, 1], faces[k, 2], faces[k, 3], \
                faces[k, 4], faces[k, 5], faces[k, 6]
            count = contact_count(x0, y0, tx, ty, nx, ny, contact_grid, x, y, kind,
                                  cell_start, order, grid_x0, grid_y0, inv_cell, ncx, ncy,
                                  wet_reach, 0.5 * dx)
            sensors[k] = reaction_sensors(sensor_s, n_sub, s_load, q_load, side, k, h_smooth, length,
                                          wet_at(sensor_s, count, dx, length, span_before, span_beyond))
            profile[k] = reaction_sensors(profile_s, 1, s_load, q_load, side, k, h_smooth, length,
                                          wet_at(profile_s, count, dx, length, span_before, span_beyond))
            fx, fy, mz = face_load(profile_s, profile[k], x0, y0, tx, ty, nx, ny, cx, cy)
            face_loads[k, 0] = fx
            face_loads[k, 1] = fy
            face_loads[k, 2] = mz
            apex_wet[k] = wet_at(apex, count, dx, length, span_before, span_beyond)[0]
            if scan_roots:
                root_column[k] = thin_scan(x0 + thin_s * tx, y0 + thin_s * ty, nx, ny, thin_offset,
                                           thin_step, n_depths, thin, x, y, m, rho, kind, cell_start,
                                           order, grid_x0, grid_y0, inv_cell, ncx, ncy, h)
            if scan_turnover:
                ts, tn = turnover_scan(x0, y0, tx, ty, nx, ny, n_lo, n_hi, dn, ds, refine, length,
                                       x, y, m, rho, kind, cell_start, order, grid_x0, grid_y0,
                                       inv_cell, ncx, ncy, h)
                turnover[k, 0] = ts
                turnover[k, 1] = tn
        return sensors, profile, face_loads, root_column, turnover, apex_wet

    # prange is range where compiled without parallel=True
    return cached(njit(parallel=True)(read) if parallel else njit(read))

"""Cell-linked neighbour search with particles stored in cell order.

The domain is covered by square cells of side ``2h / CELLS_PER_SUPPORT`` (h with the
default 2), numbered column-major (``cell = cx * nz + cz``). Each step the particles are
counting-sorted by cell and every per-particle array is permuted into that order, so the
particles of vertically adjacent cells are one contiguous slice: a particle's neighbours
are the ``2 W + 1`` slices ``cell_start[col * nz + cz - W] : cell_start[col * nz + cz + W +
1]``, one per column, with W = CELLS_PER_SUPPORT. Column-major rather than row-major
because a sweep up a column then reads each neighbouring column as one stream that only
moves forward: in a deep tank (bench, 10^6 particles, 362 rows of cells) the symmetric
pass ran 1.42 times faster than with rows (same call, 2 threads; 1.15 at 10^5 particles).
Cells of side h with a 5 x 5 window test 50
candidates per particle at h = 1.414 dp where cells of side 2h with 3 x 3 test 72, for the
same ~25 neighbours; at 10^5 particles the pair pass went from 20.2 to 12.7 ms per step
(2 threads, this machine).

Particles outside the grid are clamped into its edge cells: that keeps every pair within
``2h`` in adjacent cells (so the search stays exact) and only costs speed.
"""
from __future__ import annotations

import math

import numpy as np

from .._numba import njit, njit_parallel, prange
from .cpu import F64
from .physics import CELLS_PER_SUPPORT  # cells across 2h; the window half-width


class Grid:
    """A cell grid over the box [x0, x0 + nx s] x [z0, z0 + nz s] with cell side s [m].

    ``period`` > 0: the domain is periodic in x with that length, from x0; the cells are
    widened to a whole number across it (at least ``s``), and at least 2 W + 1 columns are
    needed so that no pair is met twice."""

    def __init__(self, x0: float, z0: float, x1: float, z1: float, s: float,
                 period: float = 0.0):
        self.period = float(period)
        if self.period > 0.0:
            ncol = int(math.floor(self.period / s + 1e-9))
            if ncol < 2 * CELLS_PER_SUPPORT + 1:
                raise ValueError(f"a periodic domain needs at least {2 * CELLS_PER_SUPPORT + 1}"
                                 f" cells of {s:g} m across it, got {self.period:g} m")
            s = self.period / ncol
            x1 = x0 + self.period
        self.s = float(s)
        self.x0 = float(x0)
        self.z0 = float(z0)
        self.nx = max(1, int(round((x1 - x0) / s))) if self.period > 0.0 else \
            max(1, int(math.ceil((x1 - x0) / s)))
        self.nz = max(1, int(math.ceil((z1 - z0) / s)))
        self.ncell = self.nx * self.nz
        self.cell_start = np.zeros(self.ncell + 1, dtype=np.int64)

    def args(self):
        return self.x0, self.z0, 1.0 / self.s, self.nx, self.nz


# the cell layout, written down once in the one source (sph/core/physics.py): the
# (2 W + 1)^2 window of a cell clipped to the grid (columns xa..xb, rows za..zb-1), the
# contiguous slice of a column's rows, and the cell of a point clamped into the grid
cell_window = F64.cell_window
column_slice = F64.column_slice
column_wrap = F64.column_wrap
point_cell = F64.point_cell


@njit_parallel
def compute_cells(x, z, x0, z0, inv_s, nx, nz, cell):
    """Cell index of every particle, clamped into the grid."""
    for i in prange(x.shape[0]):
        cell[i] = point_cell(x[i], z[i], x0, z0, inv_s, nx, nz)


@njit
def counting_sort(cell, ncell, perm, cell_start, count):
    """Stable counting sort: perm[k] is the old index of the k-th particle in cell order.

    On return ``cell_start[c]:cell_start[c+1]`` are the sorted indices in cell c and
    ``cell`` itself is left unsorted (the caller permutes it with the rest).
    """
    n = cell.shape[0]
    for c in range(ncell + 1):
        count[c] = 0
    for i in range(n):
        count[cell[i] + 1] += 1
    cell_start[0] = 0
    for c in range(ncell):
        cell_start[c + 1] = cell_start[c] + count[c + 1]
        count[c + 1] = cell_start[c]
    for i in range(n):
        c = cell[i]
        k = count[c + 1]
        perm[k] = i
        count[c + 1] = k + 1


@njit_parallel
def gather_rows(src, perm, dst):
    """dst[f, k] = src[f, perm[k]] for every row f (float state in structure-of-arrays)."""
    nf = src.shape[0]
    n = perm.shape[0]
    for k in prange(n):
        j = perm[k]
        for f in range(nf):
            dst[f, k] = src[f, j]


@njit_parallel
def gather_int(src, perm, dst):
    n = perm.shape[0]
    for k in prange(n):
        dst[k] = src[perm[k]]


def neighbour_lists(x, z, grid: Grid, radius):
    """Python-level neighbour sets (for tests): sorts a copy and maps back to input order."""
    n = x.shape[0]
    cell = np.empty(n, dtype=np.int64)
    compute_cells(x, z, *grid.args(), cell)
    perm = np.empty(n, dtype=np.int64)
    count = np.empty(grid.ncell + 1, dtype=np.int64)
    counting_sort(cell, grid.ncell, perm, grid.cell_start, count)
    xs, zs, cs = x[perm], z[perm], cell[perm]
    out = [set() for _ in range(n)]
    nx, nz, period = grid.nx, grid.nz, grid.period
    for k in range(n):
        xa, xb, za, zb = cell_window(cs[k], nx, nz, period)
        for rx in range(xa, xb + 1):
            col, sh = column_wrap(rx, nx, period)
            a, b = column_slice(grid.cell_start, col, za, zb, nz)
            for j in range(a, b):
                if j != k and (xs[k] - xs[j] - sh) ** 2 + (zs[k] - zs[j]) ** 2 < radius * radius:
                    out[perm[k]].add(int(perm[j]))
    return out

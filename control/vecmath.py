"""Small vectors and matrices on flat float buffers, in one fixed order of operations.

The control cycle's numerics work on 3- to 6-element vectors and 3x3 to 6x6
matrices. numpy spends more on each call than on the arithmetic, and its BLAS
kernels sum in an order of their own (with fused multiply-adds), so the cycle
uses these loops instead: compiled (vecmath.pxd) they are C loops, in pure
Python the same loops on Python floats, and both give the same bits because the
order below is the definition.

Conventions: a buffer is any 1-D float64 buffer (array('d') for state, numpy
views where they come from elsewhere); a matrix is row-major in a flat buffer
(element (i, j) of an r x c matrix at i * c + j); `at` arguments are offsets into
a buffer. Sums run left to right from the first term.
"""

from __future__ import annotations

import math
from array import array

import numpy as np


def zeros(n: int) -> array:
    """A buffer of n zeros (the state buffers of the cycle's classes)."""
    return array("d", bytes(8 * n))


def to_numpy(buf, at: int, n: int) -> np.ndarray:
    """A new float64 array holding buf[at:at + n]."""
    out = np.empty(n)
    view = out
    for i in range(n):
        view[i] = buf[at + i]
    return out


def matrix_to_numpy(buf, rows: int, cols: int) -> np.ndarray:
    """A new rows x cols float64 array from a row-major buffer."""
    return to_numpy(buf, 0, rows * cols).reshape(rows, cols)


def read_vector(src, buf, n: int) -> bool:
    """Copy a vector of n floats into buf; False (buf untouched) if src is not of shape (n,)."""
    arr = np.asarray(src, dtype=float)
    if arr.shape != (n,):
        return False
    v = arr
    for i in range(n):
        buf[i] = v[i]
    return True


def read_matrix(src, buf, rows: int, cols: int) -> None:
    """Copy a rows x cols matrix (any array-like) into a row-major buffer."""
    arr = np.asarray(src, dtype=float)
    if arr.shape != (rows, cols):
        raise ValueError(f"expected a {rows} x {cols} matrix, got shape {arr.shape}")
    m = arr
    for i in range(rows):
        for j in range(cols):
            buf[i * cols + j] = m[i, j]


def copy(src, at: int, dst, to: int, n: int) -> None:
    for i in range(n):
        dst[to + i] = src[at + i]


def dot(a, at_a: int, b, at_b: int, n: int) -> float:
    """sum of a[at_a + k] * b[at_b + k], k = 0..n-1, left to right (np.dot's order up to n = 6)."""
    s = a[at_a] * b[at_b]
    for k in range(1, n):
        s += a[at_a + k] * b[at_b + k]
    return s


def norm3(a, at: int) -> float:
    """Euclidean norm of a[at:at + 3]."""
    return math.sqrt(dot(a, at, a, at, 3))


def limit_norm3(v, at: int, limit: float) -> None:
    """v[at:at + 3] scaled, in place, to a norm of at most `limit` (keeping its direction)."""
    norm = norm3(v, at)
    if norm > limit:
        k = limit / norm
        for i in range(at, at + 3):
            v[i] = v[i] * k


def clip(x: float, lo: float, hi: float) -> float:
    """np.minimum(np.maximum(x, lo), hi): a NaN stays NaN."""
    if x < lo:
        x = lo
    if x > hi:
        x = hi
    return x


def cross(a0: float, a1: float, a2: float, b0: float, b1: float, b2: float) -> tuple[float, float, float]:
    return a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0


def matvec3(r, at_r: int, x, at_x: int, out, at_out: int) -> None:
    """out[at_out:at_out + 3] = R x[at_x:at_x + 3], R the 3x3 row-major at r[at_r:at_r + 9]."""
    x0, x1, x2 = x[at_x], x[at_x + 1], x[at_x + 2]
    for i in range(3):
        k = at_r + 3 * i
        out[at_out + i] = r[k] * x0 + r[k + 1] * x1 + r[k + 2] * x2


def matmul3(a, b, out) -> None:
    """out = A B (3x3 row-major; out distinct from A and B)."""
    for i in range(3):
        for j in range(3):
            out[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j]


def matmul3_transposed(a, b, out) -> None:
    """out = A B^T (3x3 row-major; out distinct from A and B)."""
    for i in range(3):
        for j in range(3):
            out[3 * i + j] = a[3 * i] * b[3 * j] + a[3 * i + 1] * b[3 * j + 1] + a[3 * i + 2] * b[3 * j + 2]


def matvec(m, x, out, rows: int, cols: int) -> None:
    """out = M x (M rows x cols row-major; out not overlapping x)."""
    for i in range(rows):
        out[i] = dot(m, i * cols, x, 0, cols)


def invert(a, inv, work, n: int) -> bool:
    """inv = A^-1 (n x n) by Gauss-Jordan elimination with partial pivoting; False if a pivot
    is zero or not a number (A singular, or holding NaN). work: n * n scratch."""
    for k in range(n * n):
        work[k] = a[k]
        inv[k] = 0.0
    for i in range(n):
        inv[i * n + i] = 1.0
    for col in range(n):
        pivot, best = col, abs(work[col * n + col])
        for r in range(col + 1, n):  # the largest magnitude in the column, the first of equals
            v = abs(work[r * n + col])
            if v > best:
                pivot, best = r, v
        if not best > 0.0:
            return False
        if pivot != col:
            for j in range(n):
                work[col * n + j], work[pivot * n + j] = work[pivot * n + j], work[col * n + j]
                inv[col * n + j], inv[pivot * n + j] = inv[pivot * n + j], inv[col * n + j]
        d = work[col * n + col]
        for j in range(n):
            work[col * n + j] /= d
            inv[col * n + j] /= d
        for r in range(n):
            if r != col:
                f = work[r * n + col]
                for j in range(n):
                    work[r * n + j] -= f * work[col * n + j]
                    inv[r * n + j] -= f * inv[col * n + j]
    return True

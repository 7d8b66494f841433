"""Compiled residual and Jacobian of the shooting problem of :mod:`solver.boundaries.continuation`.

The same arithmetic as :func:`solver.boundaries.continuation.residual` and
:func:`~solver.boundaries.continuation.jacobian` (the numpy reference, kept and cross-checked in
tests/test_continuation.py::test_compiled_shooting_equals_numpy_reference), one scalar loop over
the flights of the period, so that one corrector iteration costs microseconds.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from ..orbits.flight_scan import _phi2

TWO_PI = 2.0 * np.pi


@nb.njit(cache=True)
def shoot_blocks(eta, lam_x, lam_y, w0x, eps, beta, faces, m, x, want_jac):
    """(residual (3N,), blocks (N, 2, 3, 3)): flight i's residual R_i(x_i, x_{i+1}) and, with
    ``want_jac``, its Jacobian blocks A_i = dR_i/dx_i and B_i = dR_i/dx_{i+1}, so the impact map
    of flight i has the Jacobian -B_i^-1 A_i (implicit function theorem; :func:`monodromy`)."""
    n = x.shape[0]
    res = np.empty(3 * n)
    blk = np.zeros((n, 2, 3, 3)) if want_jac else np.zeros((1, 2, 3, 3))
    pw, qw = 0.5 * (1.0 - eta), -0.5 * (1.0 + eta)
    for i in range(n):
        j = (i + 1) % n
        tau, w, mom = x[i, 0], x[i, 1], x[i, 2]
        t1 = x[j, 0] + (m if j == 0 else 0.0)
        u = t1 - tau
        p = 0.5 * (mom + (1.0 - eta) * w)
        q = 0.5 * (mom - (1.0 + eta) * w)
        a = w0x - p
        zx, zy = lam_x * u, lam_y * u
        ex, ey = math.exp(-zx), math.exp(-zy)
        omx, omy = -math.expm1(-zx), -math.expm1(-zy)
        hx, hy = _phi2(zx), _phi2(zy)
        dth = w * u + (a * lam_x * hx + q * lam_y * hy) * u * u
        thd = w + a * omx + q * omy
        thdd = a * lam_x * ex + q * lam_y * ey
        mom_u = (1.0 + eta) * (w0x - a * ex) + (1.0 - eta) * q * ey
        ecc = -2.0 * eps * math.sin(math.pi * (t1 + tau)) * math.sin(math.pi * u)
        s1 = math.sin(TWO_PI * t1)
        res[3 * i] = (faces[i] - faces[j]) * beta + dth + ecc
        res[3 * i + 1] = x[j, 1] + thd - 2.0 * TWO_PI * eps * s1
        res[3 * i + 2] = x[j, 2] - mom_u
        if want_jac:
            A, B = blk[i, 0], blk[i, 1]
            A[0, 0] = -thd + TWO_PI * eps * math.sin(TWO_PI * tau)
            B[0, 0] = thd - TWO_PI * eps * s1
            A[0, 1] = u + (-pw * lam_x * hx + qw * lam_y * hy) * u * u
            A[0, 2] = (-0.5 * lam_x * hx + 0.5 * lam_y * hy) * u * u
            A[1, 0] = -thdd
            B[1, 0] = thdd - 2.0 * TWO_PI * TWO_PI * eps * math.cos(TWO_PI * t1)
            A[1, 1] = 1.0 - pw * omx + qw * omy
            A[1, 2] = -0.5 * omx + 0.5 * omy
            mu_u = (1.0 + eta) * a * lam_x * ex - (1.0 - eta) * q * lam_y * ey
            A[2, 0] = mu_u
            B[2, 0] = -mu_u
            A[2, 1] = -((1.0 + eta) * pw * ex + (1.0 - eta) * qw * ey)
            A[2, 2] = -((1.0 + eta) * 0.5 * ex + (1.0 - eta) * 0.5 * ey)
            B[1, 1] = 1.0
            B[2, 2] = 1.0
    return res, blk


@nb.njit(cache=True)
def shoot(eta, lam_x, lam_y, w0x, eps, beta, faces, m, x, want_jac):
    """(residual (3N,), Jacobian (3N, 3N)) of the orbit x (N, 3) = (tau, w, M) after each impact:
    the blocks of :func:`shoot_blocks` placed at (i, i) and (i, i + 1 mod N), summed where they
    meet (N = 1)."""
    n = x.shape[0]
    res, blk = shoot_blocks(eta, lam_x, lam_y, w0x, eps, beta, faces, m, x, want_jac)
    jac = np.zeros((3 * n, 3 * n)) if want_jac else np.zeros((1, 1))
    if want_jac:
        for i in range(n):
            j = (i + 1) % n
            for r in range(3):
                for c in range(3):
                    jac[3 * i + r, 3 * i + c] += blk[i, 0, r, c]
                for c in range(3):
                    jac[3 * i + r, 3 * j + c] += blk[i, 1, r, c]
    return res, jac


@nb.njit(cache=True)
def monodromy(eta, lam_x, lam_y, w0x, eps, beta, faces, m, x):
    """Product over one period of the impact maps' Jacobians -B_i^-1 A_i (state (tau, w, M)
    after impact 0), from :func:`shoot_blocks`: the numpy ``continuation.monodromy`` (from
    solver.orbits.flight.map_jacobian) in microseconds (tests/test_continuation.py)."""
    _, blk = shoot_blocks(eta, lam_x, lam_y, w0x, eps, beta, faces, m, x, True)
    out = np.eye(3)
    for i in range(x.shape[0]):
        out = -np.linalg.solve(blk[i, 1], blk[i, 0]) @ out
    return out


@nb.njit(cache=True)
def approach_speeds(eta, lam_x, lam_y, w0x, eps, faces, m, x):
    """face_j * Psi just before each impact j (> 0: the orbit really arrives at the face)."""
    n = x.shape[0]
    out = np.empty(n)
    for i in range(n):
        j = (i + 1) % n
        tau, w, mom = x[i, 0], x[i, 1], x[i, 2]
        t1 = x[j, 0] + (m if j == 0 else 0.0)
        u = t1 - tau
        p = 0.5 * (mom + (1.0 - eta) * w)
        q = 0.5 * (mom - (1.0 + eta) * w)
        a = w0x - p
        thd = w - a * math.expm1(-lam_x * u) - q * math.expm1(-lam_y * u)
        out[j] = faces[j] * (thd - TWO_PI * eps * math.sin(TWO_PI * t1))
    return out


@nb.njit(cache=True)
def bordered_solve(jx, jp, row, f, g):
    """Solve [[jx, jp], [row]] dy = [f, g] (the pseudo-arclength Newton step)."""
    n = jx.shape[0]
    a = np.empty((n + 1, n + 1))
    a[:n, :n] = jx
    a[:n, n] = jp
    a[n, :] = row
    b = np.empty(n + 1)
    b[:n] = f
    b[n] = g
    return np.linalg.solve(a, b)

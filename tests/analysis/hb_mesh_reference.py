#!/usr/bin/env python3
"""Independent reference for hb_mesh_test.cpp: oxDNA's f4 meshes written from ../shared/docs/hbond.md
("How oxDNA really evaluates f4"), in Python doubles with oxDNA's float constants. Prints the rows of
kReference (angle, cos(theta), mesh value). Run: python3 tests/analysis/hb_mesh_reference.py"""
import math
import struct


def f32(x):
    return struct.unpack('f', struct.pack('f', x))[0]


PI = f32(math.pi)
FLT_EPSILON = 2.0 ** -23
# name: (theta0, A, B, ts, tc, points)
TERMS = {
    'theta1': (0.0, f32(1.5), f32(4.16038), f32(0.7), f32(0.952381), 6),
    'theta4': (PI, f32(0.46), f32(0.133855), f32(0.7), f32(3.10559), 250),
    'theta7': (f32(PI * 0.5), f32(4.0), f32(17.0526), f32(0.45), f32(0.555556), 12),
}


def f4(theta, p):
    t0, a, b, ts, tc, _ = p
    tt = abs(theta - t0)
    if not tt < tc:
        return 0.0
    return b * (tc - tt) ** 2 if tt > ts else 1.0 - a * tt * tt


def g_prime(theta, p):  # -(f4'/sin theta), hbond.md's derivative rule
    t0, a, b, ts, tc, _ = p
    tt, m = (t0 - theta, -1.0) if theta < t0 else (theta - t0, 1.0)
    if not tt < tc:
        return 0.0
    s = math.sin(theta)
    if tt > ts:
        d = m * 2 * b * (tt - tc) / s
    elif s * s > 1e-8:
        d = -m * 2 * a * tt / s
    else:
        d = -m * 2 * a
    return -d


def acos(x):
    return math.acos(x) if -1.0 <= x <= 1.0 else float('nan')


def build(p):
    t0, _, _, _, tc, n = p
    x_low, x_upp = math.cos(min(PI, t0 + tc)), math.cos(max(0.0, t0 - tc))
    delta = (x_upp - x_low) / n
    rows = []
    for i in range(n + 1):
        x = x_low + i * delta
        g0, g1 = f4(acos(x), p), f4(acos(x + delta), p)
        d0, d1 = g_prime(acos(x), p), g_prime(acos(x + delta), p)
        dd = (2 * (g0 - g1) + (d0 + d1) * delta) / delta
        rows.append((g0, d0, g1 - g0 - (d0 + dd) * delta, dd))
    return x_low, x_upp, delta, rows


def query(mesh, x):
    x_low, x_upp, delta, rows = mesh
    if x <= x_low:
        return rows[0][0]
    if x >= x_upp:
        x = x_upp - FLT_EPSILON
    i = int((x - x_low) / delta)
    dx = x - x_low - i * delta
    a, b, c, d = rows[i]
    return a + dx * (b + dx * (c + dx * d) / (delta * delta))


THETAS = {
    'theta1': [0.0, 0.1, 0.35, 0.6, 0.72, 0.9, 0.95],
    # near pi the float PI decides the derivative's sign at the first point (hbond.md)
    'theta4': [math.pi, math.pi - 0.01, math.pi - 0.05, 2.5, 1.6, 0.5, 0.05],
    'theta7': [math.pi / 2, math.pi / 2 - 0.2, math.pi / 2 + 0.4, math.pi / 2 + 0.5, math.pi / 2 - 0.55],
}

if __name__ == '__main__':
    for name, thetas in THETAS.items():
        mesh = build(TERMS[name])
        for theta in thetas:
            x = math.cos(theta)
            print('    {HbAngle::%s, %.17g, %.17g},' % (name, x, query(mesh, x)))

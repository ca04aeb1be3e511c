#!/usr/bin/env python3
"""Fits the polynomial coefficients of firmware/src/trig.c and prints them.

The core's sine and cosine work on r in [-pi/4, pi/4] after a reduction by
multiples of pi/2; its arctangent on a in [0, 1] after folding by octant.
Each is fitted as a near-minimax polynomial (Lawson's iteratively reweighted
least squares on a dense grid) in z = r^2 (or a^2):

  sin(r) ~ r + r z (s1 + s2 z + s3 z^2)           relative error
  cos(r) ~ 1 - z/2 + z^2 (c2 + c3 z + c4 z^2)     absolute error
  atan(a) ~ a (t0 + t1 z + ... + t_{n-1} z^{n-1})  absolute error

then rounded to float32 and checked by evaluating the same Horner scheme in
float32 against float64. Run: .venv/bin/python tools/nsnt_trig_coeffs.py
"""
import argparse

import numpy as np


def lawson(basis, target, weight, iterations=60):
    """Returns coefficients c minimising max |weight * (basis @ c - target)|."""
    w = np.ones_like(target)
    c = None
    for _ in range(iterations):
        sw = np.sqrt(w)
        c, *_ = np.linalg.lstsq(basis * (sw * weight)[:, None], sw * weight * target, rcond=None)
        err = np.abs(weight * (basis @ c - target))
        w = w * err
        w = w / w.sum()
    return c


def horner32(coeffs, z):
    acc = np.float32(coeffs[-1])
    for k in reversed(coeffs[:-1]):
        acc = np.float32(acc * z + np.float32(k))
    return acc


def fit_sin():
    r = np.cos(np.linspace(0.0, np.pi / 2, 20001)) * (np.pi / 4)
    r = r[r > 1e-4]
    z = r * r
    basis = np.stack([r * z, r * z * z, r * z ** 3], axis=1)
    return lawson(basis, np.sin(r) - r, 1.0 / np.sin(r))


def fit_cos():
    r = np.cos(np.linspace(0.0, np.pi / 2, 20001)) * (np.pi / 4)
    z = r * r
    basis = np.stack([z * z, z ** 3, z ** 4], axis=1)
    return lawson(basis, np.cos(r) - 1.0 + 0.5 * z, np.ones_like(r))


def fit_atan(n):
    a = 0.5 + 0.5 * np.cos(np.linspace(0.0, np.pi, 40001))
    z = a * a
    basis = np.stack([a * z ** k for k in range(n)], axis=1)
    return lawson(basis, np.arctan(a), np.ones_like(a))


def check(name, coeffs, xs, evaluate, reference):
    c32 = [np.float32(c) for c in coeffs]
    got = np.array([evaluate(c32, np.float32(x)) for x in xs], dtype=np.float64)
    err = np.max(np.abs(got - reference(xs)))
    print(f"/* {name}: max |error| {err:.3g} over the fitting interval (float32 Horner) */")
    for k, c in enumerate(c32):
        print(f"#define {name.upper()}_{k} {float(c):.9e}f")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--atan-terms", type=int, default=9, help="odd terms of the arctangent (default 9)")
    args = parser.parse_args()
    xs = np.linspace(-np.pi / 4, np.pi / 4, 4001)

    def sin32(c, r):
        z = np.float32(r * r)
        return np.float32(r + np.float32(np.float32(r * z) * horner32(c, z)))

    def cos32(c, r):
        z = np.float32(r * r)
        return np.float32(np.float32(1.0 - np.float32(0.5 * z)) + np.float32(np.float32(z * z) * horner32(c, z)))

    def atan32(c, a):
        z = np.float32(a * a)
        return np.float32(a * horner32(c, z))

    check("sin_s", fit_sin(), xs, sin32, np.sin)
    check("cos_c", fit_cos(), xs, cos32, np.cos)
    check("atan_t", fit_atan(args.atan_terms), np.linspace(0.0, 1.0, 4001), atan32, np.arctan)


if __name__ == "__main__":
    main()

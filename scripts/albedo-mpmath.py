#!/usr/bin/env python3
"""Mallett and Yuksel's closed forms for the directional energy E(alpha) of the Phong lobes,
evaluated by mpmath: the independent reference for `brdfnorm albedo` (tests/albedo_reference.rs
holds the tool to these digits) and the peer of its timing in the README.

Usage: python3 scripts/albedo-mpmath.py [DIGITS]   (needs: python3 -m pip install mpmath gmpy2)
Prints one line per (lobe, n, angle): lobe n alpha_deg E(alpha), to DIGITS significant digits.
"""
import sys

from mpmath import mp, mpf, pi, sqrt, gamma, betainc, sin, cos, radians, nstr

CASES = [("phong", "2.5"), ("phong", "20.25"), ("phong-brdf", "7"), ("phong-brdf", "0.5")]
ANGLES = [10, 30, 60, 85]


def energy(lobe, n, alpha):
    h = n / 2
    s, c = sin(alpha), cos(alpha)
    x = s * s
    if lobe == "phong":
        b = betainc(h + mpf(1) / 2, mpf(1) / 2, 0, x)
        return (2 * pi - sqrt(pi) * gamma(h + 1) / gamma(h + mpf(1) / 2) * b) / (n + 1)
    b = betainc(h, mpf(1) / 2, 0, x)
    return (2 * pi * c + sqrt(pi) * gamma(h + mpf(1) / 2) / gamma(h + 1) * (s**n - c * h * b)) / (n + 2)


def main():
    digits = int(sys.argv[1]) if len(sys.argv) > 1 else 25
    mp.dps = digits + 20
    for lobe, n in CASES:
        for deg in ANGLES:
            e = energy(lobe, mpf(n), radians(mpf(deg)))
            print(lobe, n, deg, nstr(e, digits, strip_zeros=False))


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Evidence (f64, not a proof) for the open case of docs/math.md, § Where does the energy peak?

For the Blinn-Phong BRDF lobe, E(α) = ∫₀¹ uⁿ B_α(u) du over u = N·H, where
B_α(u) = ∫ 4x(2ux − cos α)·1[x ≥ cos α/(2u)] dφ and x = u cos α + √(1−u²) sin α cos φ, in closed
form through the arc |φ| ≤ φ₁; B₀(u) = 8πu(2u² − 1) for u ≥ 1/√2. If B_α − B₀ changes sign once,
from + to −, for every α, then C_α(t) = ∫₀ᵗ (B_α − B₀) ≥ 0 (C_α(1) = 0 from Lambert's n = 0), and
E(α) − E(0) = −n ∫ u^(n−1) C_α(u) du settles the assumption for every n. This script counts the
sign changes on a grid of u for α = 1°, …, 89° and prints the smallest C_α(t)/sin²α.

Usage: scripts/blinn-brdf-crossing.py [N]   (N points in u, default 4000)
"""
import math
import sys


def b_alpha(u, a):
    c, s = math.cos(a), math.sin(a)
    w = math.sqrt(max(0.0, 1 - u * u)) * s
    tau = c / (2 * u)
    k = (tau - u * c) / w
    if k >= 1:
        return 0.0
    p1 = math.pi if k <= -1 else math.acos(k)
    i1 = 2 * (u * c * p1 + w * math.sin(p1))
    i2 = 2 * (u * u * c * c * p1 + 2 * u * c * w * math.sin(p1) + w * w * (p1 / 2 + math.sin(2 * p1) / 4))
    return 4 * (2 * u * i2 - c * i1)


def b_zero(u):
    return 8 * math.pi * u * (2 * u * u - 1) if u * u >= 0.5 else 0.0


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 4000
    h = 1.0 / n
    worst, bad = math.inf, []
    for deg in range(1, 90):
        a = math.radians(deg)
        c_sum, changes, last = 0.0, 0, None
        for i in range(n):
            u = (i + 0.5) * h
            d = b_alpha(u, a) - b_zero(u)
            c_sum += d * h
            sign = 1 if d > 1e-12 else (-1 if d < -1e-12 else 0)
            if sign and last is not None and sign != last:
                changes += 1
            last = sign or last
            if 0.75 < u < 1 - 5 * h:
                worst = min(worst, c_sum / math.sin(a) ** 2)
        if changes != 1:
            bad.append((deg, changes))
    print(f"{n} points in u, α = 1°..89°: sign changes other than one at {bad or 'no angle'}")
    print(f"smallest C_α(t)/sin²α for 0.75 < t < 1 − 5/N: {worst:.6g}")


if __name__ == "__main__":
    main()

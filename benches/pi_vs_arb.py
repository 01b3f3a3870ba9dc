#!/usr/bin/env python3
"""F_B(1001) of blinn-phong-brdf to D digits: the whole `brdfnorm factor` process against Arb's
in-process time (python-flint: arb.pi(), the closed form, and the decimal string), alternating
runs on one machine, each Arb run in a fresh process so that its π cache starts empty.

    pip install python-flint
    cargo build --release
    python3 benches/pi_vs_arb.py          # D ∈ {10³, 10⁴, 10⁵, 10⁶}, 3 rounds

Prints one row per D: best time of each, the ratio brdfnorm / Arb, and whether the digits agree.

    PREVIOUS=/path/to/an/older/brdfnorm python3 benches/pi_vs_arb.py

adds a second table, this build against that one in alternating runs: F(1001) to 10⁵ and 10⁶
digits, `verify --n 0..=10000 --digits 100` and `derive blinn-phong-brdf`, each whole process,
with the ratio new / previous and whether the outputs agree (verify's own timings aside).
"""
import os, re, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "brdfnorm")
DS = [10**3, 10**4, 10**5, 10**6]
ROUNDS = int(os.environ.get("ROUNDS", "3"))

ARB = r'''
import sys, time
from flint import arb, ctx
d = int(sys.argv[1])
ctx.dps = d + 10
t0 = time.perf_counter()
pi = arb.pi()
n = 1001
x = arb(2).sqrt() * arb(2) ** (-501)  # 2^(-1001/2)
f = (n + 2) * (n + 4) / (8 * pi * (x + n))
s = f.str(d, radius=False)
t = time.perf_counter() - t0
print(t)
print(s)
'''


def ours(d):
    t0 = time.perf_counter()
    out = subprocess.run([BIN, "factor", "blinn-phong-brdf", "--n", "1001", "--digits", str(d)],
                         check=True, capture_output=True, text=True).stdout.strip()
    return time.perf_counter() - t0, out


def arb(d):
    out = subprocess.run([sys.executable, "-c", ARB, str(d)], check=True, capture_output=True,
                         text=True).stdout.split("\n")
    return float(out[0]), out[1].strip()


def same_digits(a, b, d):
    # Arb prints e.g. 8.63…e+3 or plain; compare the first d−1 significant digits.
    def digits(s):
        mant = s.split("e")[0].replace(".", "").replace("-", "").lstrip("0")
        return mant
    return digits(a)[: d - 1] == digits(b)[: d - 1]


def timed(cmd):
    t0 = time.perf_counter()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return time.perf_counter() - t0, out


def comparable(out):
    # verify prints its own timings (per lobe and in total): everything else must agree. Only
    # short lines can hold one; a million-digit line would make the pattern backtrack
    # quadratically.
    return "\n".join(re.sub(r"[0-9]+\.[0-9]+ s\b", "… s", l) if len(l) < 1000 else l
                     for l in out.split("\n"))


def against_previous(prev):
    rows = [
        ("F(1001), 10⁵ digits", ["factor", "blinn-phong-brdf", "--n", "1001", "--digits", "100000"]),
        ("F(1001), 10⁶ digits", ["factor", "blinn-phong-brdf", "--n", "1001", "--digits", "1000000"]),
        ("verify --n 0..=10000 --digits 100", ["verify", "--n", "0..=10000", "--digits", "100"]),
        ("derive blinn-phong-brdf", ["derive", "blinn-phong-brdf"]),
    ]
    print()
    print("| command | this build (s) | previous build (s) | ratio | outputs agree |")
    print("|---|---|---|---|---|")
    for name, args in rows:
        best_n, best_p, agree = float("inf"), float("inf"), True
        for _ in range(ROUNDS):
            t, a = timed([BIN] + args)
            best_n = min(best_n, t)
            t, b = timed([prev] + args)
            best_p = min(best_p, t)
            agree = agree and comparable(a) == comparable(b)
        print(f"| {name} | {best_n:.4f} | {best_p:.4f} | {best_n / best_p:.2f} | {agree} |",
              flush=True)


def main():
    print("| D | brdfnorm, whole process (s) | Arb in-process (s) | ratio | digits agree |")
    print("|---|---|---|---|---|")
    for d in DS:
        best_o, best_a, agree = float("inf"), float("inf"), True
        for _ in range(ROUNDS):
            t, s1 = ours(d)
            best_o = min(best_o, t)
            t, s2 = arb(d)
            best_a = min(best_a, t)
            agree = agree and same_digits(s1, s2, d)
        print(f"| {d} | {best_o:.4f} | {best_a:.4f} | {best_o / best_a:.2f} | {agree} |", flush=True)


if __name__ == "__main__":
    main()
    if os.environ.get("PREVIOUS"):
        against_previous(os.environ["PREVIOUS"])

#!/usr/bin/env python3
"""Big-integer products, FLINT (python-flint's fmpz, the integers under Arb) against GMP (gmpy2's
mpz, the integers under rug), at the operand sizes of F(1001) to 10⁴–10⁶ digits: is Arb's lead
over a GMP-based series its multiplication? Best of 5 runs of a batch, one process, the two
libraries alternating.

    pip install python-flint gmpy2
    python3 benches/products_vs_flint.py

Prints one row per size: the time of one product by each and the ratio FLINT / GMP.
"""
import random
import time

import flint
import gmpy2


def best(f, x, y, reps):
    t = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(reps):
            f(x, y)
        t = min(t, (time.perf_counter() - t0) / reps)
    return t


def main():
    print("| digits | FLINT fmpz (ms) | GMP mpz (ms) | FLINT / GMP |")
    print("|---|---|---|---|")
    rng = random.Random(1001)
    for digits in [10**4, 3 * 10**4, 10**5, 3 * 10**5, 10**6, 3 * 10**6]:
        bits = int(digits * 3.3219280948873623)
        a, b = rng.getrandbits(bits), rng.getrandbits(bits)
        reps = max(1, 3 * 10**6 // digits)
        mul = lambda x, y: x * y
        tf = best(mul, flint.fmpz(a), flint.fmpz(b), reps)
        tg = best(mul, gmpy2.mpz(a), gmpy2.mpz(b), reps)
        print(f"| {digits} | {tf * 1e3:.3f} | {tg * 1e3:.3f} | {tf / tg:.2f} |", flush=True)


if __name__ == "__main__":
    main()

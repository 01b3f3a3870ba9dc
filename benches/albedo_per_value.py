#!/usr/bin/env python3
"""`brdfnorm albedo` for the Blinn–Phong lobes at 25 digits, one value per process, over a grid of
exponents and light angles: the whole process's wall time, this build against a previous one,
each command run in turn (so both see the same load), the median of ROUNDS rounds.

    cargo build --release
    PREVIOUS=/path/to/an/older/brdfnorm python3 benches/albedo_per_value.py

Without PREVIOUS only this build is timed. Prints one row per (lobe, n, angle): the medians, the
ratio new / previous, and whether the printed values agree; then the slowest value of each build.
The grid holds the cases that cost most — grazing light (85° to 89.9°), a non-integer n, n = −1
and n = 10⁴ and 10⁵ — beside ordinary ones.
"""
import os, statistics, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "brdfnorm")
ROUNDS = int(os.environ.get("ROUNDS", "7"))
LOBES = ["blinn-phong-brdf", "blinn-phong"]
NS = ["-1", "0.1", "2.5", "37", "1000", "10000", "100000"]
ANGLES = ["30", "60", "85", "89", "89.9"]


def run(binary, lobe, n, angle):
    cmd = [binary, "albedo", lobe, "--n", n, "--angles", angle, "--digits", "25", "--json"]
    t0 = time.perf_counter()
    out = subprocess.run(cmd, capture_output=True, text=True)
    t = time.perf_counter() - t0
    if out.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {out.returncode}: {out.stderr.strip()}")
    return t, out.stdout


def main():
    previous = os.environ.get("PREVIOUS")
    builds = [("this", BIN)] + ([("previous", previous)] if previous else [])
    head = "| lobe | n | α | this build |" + (" previous | ratio | same output |" if previous else "")
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    worst = {name: (0.0, "") for name, _ in builds}
    for lobe in LOBES:
        for n in NS:
            for angle in ANGLES:
                times = {name: [] for name, _ in builds}
                outputs = {}
                for _ in range(ROUNDS):
                    for name, binary in builds:
                        t, out = run(binary, lobe, n, angle)
                        times[name].append(t)
                        outputs[name] = out
                med = {name: statistics.median(ts) for name, ts in times.items()}
                row = f"| {lobe} | {n} | {angle}° | {med['this'] * 1e3:.1f} ms |"
                if previous:
                    same = "yes" if outputs["this"] == outputs["previous"] else "NO"
                    row += (f" {med['previous'] * 1e3:.1f} ms | {med['this'] / med['previous']:.2f}"
                            f" | {same} |")
                print(row, flush=True)
                for name in med:
                    if med[name] > worst[name][0]:
                        worst[name] = (med[name], f"{lobe} --n {n} --angles {angle}")
    for name, (t, case) in worst.items():
        print(f"slowest value, {name} build: {t * 1e3:.1f} ms ({case})")


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Baseline for `catcheck-bench count`: the block model's exact counts with Python's integers.

    count_baseline.py [--impl math|gmpy2] [--min-time SECONDS] M B

does the same work as `catcheck count` with the exact method, minus printing:

    states      = C(B + M - 1, M - 1)
    transitions = states * 2 (M - 1) B // (B + M - 1)      (exact division)
    both converted to decimal strings

with `math.comb` (CPython) or `gmpy2.comb` (GMP). It repeats the whole until `--min-time` has
passed (at least once) and prints one JSON object: the implementation, its version, the best
time in seconds, the number of repetitions and both counts as decimal strings. Exit status 3
when the implementation is not installed (the caller prints that as the reason for skipping).
"""
import argparse
import json
import sys
import time


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--impl", choices=["math", "gmpy2"], default="math")
    ap.add_argument("--min-time", type=float, default=0.0)
    ap.add_argument("m", type=int)
    ap.add_argument("b", type=int)
    a = ap.parse_args()
    if a.m < 1 or a.b < 0:
        print("count_baseline.py: need M >= 1 and B >= 0", file=sys.stderr)
        return 2
    # Python 3.11 refuses int -> str beyond 4300 digits unless told otherwise.
    if hasattr(sys, "set_int_max_str_digits"):
        sys.set_int_max_str_digits(0)
    if a.impl == "math":
        import math

        comb, mk, version = math.comb, int, "CPython " + sys.version.split()[0]
    else:
        try:
            import gmpy2
        except ImportError:
            print("gmpy2 is not installed (pip install gmpy2)", file=sys.stderr)
            return 3
        comb, mk = gmpy2.comb, gmpy2.mpz
        version = "gmpy2 %s, %s" % (gmpy2.version(), gmpy2.mp_version())
    m, b = a.m, a.b
    best, reps, total = None, 0, 0.0
    while True:
        t0 = time.perf_counter()
        states = comb(mk(b + m - 1), mk(m - 1))
        if m == 1 or b == 0:
            transitions = mk(0)
        else:
            transitions = states * mk(2 * (m - 1) * b) // mk(b + m - 1)
        s, t = str(states), str(transitions)
        dt = time.perf_counter() - t0
        best = dt if best is None else min(best, dt)
        reps += 1
        total += dt
        if total >= a.min_time:
            break
    json.dump(
        {"impl": a.impl, "version": version, "seconds": best, "repetitions": reps,
         "states": s, "transitions": t},
        sys.stdout,
    )
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())

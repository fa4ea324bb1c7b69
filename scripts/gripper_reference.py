#!/usr/bin/env python3
"""A straightforward NumPy implementation of the gripper model of Section 3 (docs/semantics.md section 5),
batched over runs, used by `catcheck-bench gripper` as the speed baseline and as an independent
check of the statistics.

Same model and the same exact integer arithmetic as catcheck (gripper heights in units, the target
quantised to 1/65536 of a unit, the fitting measure compared as |D| * 2^(S_max - S)), an
independent random stream (NumPy's PCG64), so only the statistics can be compared, not the runs.

Prints one JSON object: parameters, seconds, cycles per second, and the mean R_a (and its standard
error) at a few cycles.
"""
import argparse
import json
import sys
import time

import numpy as np

Q = 1 << 16


def target(kind, n, waves):
    x = np.arange(n)
    if kind == "a":
        return np.sin(2 * np.pi * x * waves / n)
    return 0.8 * (np.sin(2 * np.pi * x * (waves / 2) / n) + np.sin(2 * np.pi * x * waves / n))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1024)
    ap.add_argument("--target", default="a")
    ap.add_argument("--waves", type=int, default=8)
    ap.add_argument("--smin", type=int, default=2)
    ap.add_argument("--smax", type=int, default=7)
    ap.add_argument("--unit", type=float, default=0.015625)
    ap.add_argument("--cycles", type=int, default=3000)
    ap.add_argument("--runs", type=int, default=32)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    n, smin, smax, runs = a.n, a.smin, a.smax, a.runs
    rng = np.random.default_rng(a.seed)
    t = np.round(target(a.target, n, a.waves) * Q / a.unit).astype(np.int64)
    g = np.zeros((runs, n), dtype=np.int64)
    scales = list(range(smin, smax + 1))
    offsets = np.cumsum([0] + [n >> s for s in scales])
    k_total = offsets[-1]
    rows = np.arange(runs)
    checkpoints = sorted({0, a.cycles // 4, a.cycles // 2, a.cycles})
    ra_at = {}

    def ra_stats():
        h = Q * g - t
        total = h.sum(axis=1, keepdims=True)
        ra = np.abs(n * h - total).sum(axis=1).astype(np.float64) / (n * n) * a.unit / Q
        sem = ra.std(ddof=1) / np.sqrt(runs) if runs > 1 else 0.0
        return float(ra.mean()), float(sem)

    start = time.perf_counter()
    cpu_start = time.process_time()
    ra_at[0] = ra_stats()
    for cycle in range(1, a.cycles + 1):
        h = Q * g - t
        keys = np.empty((runs, k_total), dtype=np.int64)
        dvals = np.empty((runs, k_total), dtype=np.int64)
        for i, s in enumerate(scales):
            m = n >> s
            hs = h.reshape(runs, m, 1 << s).sum(axis=2)
            d = np.empty_like(hs)
            d[:, 1:-1] = 2 * hs[:, 1:-1] - hs[:, :-2] - hs[:, 2:]
            d[:, 0] = 2 * (hs[:, 0] - hs[:, 1])
            d[:, -1] = 2 * (hs[:, -1] - hs[:, -2])
            dvals[:, offsets[i]:offsets[i + 1]] = d
            keys[:, offsets[i]:offsets[i + 1]] = np.abs(d) << (smax - s)
        best = keys.max(axis=1)
        ties = keys == best[:, None]
        # uniform choice among the tied maxima
        pick = np.argmax(rng.random((runs, k_total)) * ties, axis=1)
        moving = best > 0
        for i, s in enumerate(scales):
            sel = rows[moving & (pick >= offsets[i]) & (pick < offsets[i + 1])]
            if sel.size == 0:
                continue
            m, ln = n >> s, 1 << s
            p = pick[sel] - offsets[i]
            d = dvals[sel, pick[sel]]
            direc = np.where(d > 0, -1, 1)
            cols = p[:, None] * ln + np.arange(ln)[None, :]
            g[sel[:, None], cols] += direc[:, None]
            left_edge = p == 0
            right_edge = p == m - 1
            inner = ~(left_edge | right_edge)
            if left_edge.any():
                r = sel[left_edge]
                g[r[:, None], ln + np.arange(ln)[None, :]] -= direc[left_edge][:, None]
            if right_edge.any():
                r = sel[right_edge]
                c = (p[right_edge] - 1)[:, None] * ln + np.arange(ln)[None, :]
                g[r[:, None], c] -= direc[right_edge][:, None]
            if inner.any():
                r = sel[inner]
                k = r.size
                for side in (-1, 1):
                    chosen = np.argsort(rng.random((k, ln)), axis=1)[:, : ln // 2]
                    c = (p[inner] + side)[:, None] * ln + chosen
                    g[r[:, None], c] -= direc[inner][:, None]
        if cycle in checkpoints:
            ra_at[cycle] = ra_stats()
    secs = time.perf_counter() - start
    cpu = time.process_time() - cpu_start
    json.dump(
        {
            "n": n, "target": a.target, "smin": smin, "smax": smax, "unit": a.unit,
            "cycles": a.cycles, "runs": runs, "seconds": secs, "cpu_seconds": cpu,
            "cycles_per_second": runs * a.cycles / secs,
            "cycles_per_cpu_second": runs * a.cycles / cpu,
            "ra": {str(c): {"mean": m, "sem": e} for c, (m, e) in sorted(ra_at.items())},
        },
        sys.stdout,
    )
    print()


if __name__ == "__main__":
    main()

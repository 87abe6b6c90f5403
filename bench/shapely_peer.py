"""Shapely (GEOS) on the case set of bench/run: what a Python user would reach for.

    python shapely_peer.py CASES.csv OUT_DIR

For every case, the intersection of the three annuli, each `Point(c).buffer(R)` minus
`Point(c).buffer(r)`, and its area; at Shapely's default resolution (quad_segs=16: 64-gons)
and at a fine one (quad_segs=256: 1024-gons), each both ways a user might write it: a Python
loop over the cases, and Shapely 2's vectorised functions over all cases at once. Each run
writes OUT_DIR/shapely-<quad_segs>-<style>.tsv: a first line `name<TAB>median<TAB>best<TAB>
note` (seconds per evaluation), then one area per case, in the order of CASES.csv. Times are
taken with time.perf_counter in chunks of 100 cases, as in the Rust half: the median over the
repetitions of a whole pass, and the sum of each chunk's fastest repetition.
"""

import csv
import statistics
import sys
import time

import numpy as np
import shapely
from shapely.geometry import Point


def read_cases(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    centres = np.array(
        [[(float(r[f"c{k}x"]), float(r[f"c{k}y"])) for k in (1, 2, 3)] for r in rows]
    )
    outer = np.array([float(r["outer"]) for r in rows])
    inner = np.array([float(r["inner"]) for r in rows])
    return centres, outer, inner


def loop(centres, outer, inner, quad_segs):
    """The plain way: one case at a time, shapely.geometry objects."""
    areas = []
    for cs, big, small in zip(centres, outer, inner):
        region = None
        for cx, cy in cs:
            c = Point(cx, cy)
            annulus = c.buffer(big, quad_segs=quad_segs)
            if small > 0.0:
                annulus = annulus.difference(c.buffer(small, quad_segs=quad_segs))
            region = annulus if region is None else region.intersection(annulus)
        areas.append(region.area)
    return areas


def vectorised(centres, outer, inner, quad_segs):
    """Shapely 2's array functions: every case at once, the loops in C."""
    region = None
    for k in range(3):
        points = shapely.points(centres[:, k, :])
        annuli = shapely.difference(
            shapely.buffer(points, outer, quad_segs=quad_segs),
            # A zero radius buffers to an empty polygon: no hole.
            shapely.buffer(points, inner, quad_segs=quad_segs),
        )
        region = annuli if region is None else shapely.intersection(region, annuli)
    return list(shapely.area(region))


CHUNK = 100  # cases timed together, as in the Rust half (benches/peers.rs)


def timed(f, args, repeats):
    """Median over `repeats` of a whole pass, and the sum over chunks of cases of each chunk's
    fastest repetition (the pass undisturbed by other processes); seconds per pass."""
    centres, outer, inner, quad_segs = args
    n = len(outer)
    bounds = [(lo, min(lo + CHUNK, n)) for lo in range(0, n, CHUNK)]
    best = [float("inf")] * len(bounds)
    totals, areas = [], []
    for _ in range(repeats):
        total, areas = 0.0, []
        for k, (lo, hi) in enumerate(bounds):
            start = time.perf_counter()
            part = f(centres[lo:hi], outer[lo:hi], inner[lo:hi], quad_segs)
            t = time.perf_counter() - start
            areas.extend(part)
            best[k] = min(best[k], t)
            total += t
        totals.append(total)
    return statistics.median(totals), sum(best), areas


def main():
    cases, out = sys.argv[1], sys.argv[2]
    centres, outer, inner = read_cases(cases)
    n = len(outer)
    version = f"Shapely {shapely.__version__}, GEOS {shapely.geos_version_string}"
    print(f"shapely_peer: {n} cases, {version}", file=sys.stderr)
    for quad_segs, repeats in ((16, 5), (256, 3)):
        sides = 4 * quad_segs
        for style, f in (("loop", loop), ("vectorised", vectorised)):
            median, best, areas = timed(f, (centres, outer, inner, quad_segs), repeats)
            name = f"Shapely buffer, quad_segs={quad_segs} ({sides}-gons), {style}"
            note = f"{version}; {'default resolution' if quad_segs == 16 else 'fine'}"
            path = f"{out}/shapely-{quad_segs}-{style}.tsv"
            with open(path, "w") as f_out:
                f_out.write(f"{name}\t{median / n!r}\t{best / n!r}\t{note}\n")
                f_out.writelines(f"{float(a)!r}\n" for a in areas)
            print(
                f"shapely_peer: {name}: {median / n * 1e6:.1f} µs per evaluation, "
                f"{best / n * 1e6:.1f} undisturbed",
                file=sys.stderr,
            )


if __name__ == "__main__":
    main()

"""Cost per control cycle of a Python event (saen.Custom), against the same
run with only built-in events, measured in the same process.

    python crates/saen-py/bench/custom_event_cost.py [--until 10] [--repeat 5]

Task: right-hand, robot only (no objects), one State holding a position point
for `until` s; variants add one Custom event that returns None (never fires),
with 0 or 3 locations in `reads`, or a plain Python function that does the
100 of them (to resolve the cost of one above the noise of the physics).
Variants are interleaved round-robin and timed in process CPU time (the
run is single-threaded), so a loaded machine disturbs them alike. Prints
the median CPU time per cycle of each variant and, per Custom event, the
difference to the baseline.
"""

from __future__ import annotations

import argparse
import statistics
import time

import saen

READS = ["index.distal.front", "thumb.distal.front", "little.tip"]


def task(extra):
    b = saen.TaskBuilder("hold", "right-hand")
    a = b.state("a")
    done = b.terminal("done")
    b.position(a, "index.tip", by=(0.0, 0.0, 0.0), duration=0.5)
    for e in extra:
        b.on(a, e, done)
    b.on(a, saen.TimeUp(1e6), done)
    return b.build(a)


def never(c):
    return None


def reads_all(c):
    f = c.forces
    p = c.positions
    return None if f[0] is None or p[0] is None else None


def cpu_per_cycle(t, until):
    start = time.process_time()
    r = saen.run(t, until=until)
    return (time.process_time() - start) / r.summary["cycles"], r.summary["cycles"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--until", type=float, default=10.0)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    variants = {
        "built-in events only": (0, []),
        "+ 100 × Custom, reads=[]": (100, [saen.Custom(never) for _ in range(100)]),
        "+ 100 × Custom, reads=3": (100, [saen.Custom(reads_all, reads=READS) for _ in range(100)]),
    }
    tasks = {name: task(extra) for name, (_, extra) in variants.items()}
    samples = {name: [] for name in variants}
    cycles = 0
    for _ in range(a.repeat):
        for name, t in tasks.items():
            per, cycles = cpu_per_cycle(t, a.until)
            samples[name].append(per)
    base = statistics.median(samples["built-in events only"])
    for name, (n, _) in variants.items():
        med = statistics.median(samples[name])
        extra = f"  {(med - base) / n * 1e6:6.2f} µs per Custom event per cycle" if n else ""
        print(f"{name:<28} {med * 1e6:8.1f} µs/cycle ({med / base:5.2f}×){extra}"
              f"  [{cycles} cycles, median of {a.repeat}]")


if __name__ == "__main__":
    main()

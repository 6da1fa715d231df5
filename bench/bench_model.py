"""How many times faster than real time the scalar model integrates at 1 kHz physics.

Prints medians of repeated runs, measured side by side in one process: the numba-compiled kernel
called once per 1 ms step (as a 1 kHz plant loop would), the same kernel given 10 s at once, and
the pure-Python fallback. Run: ``.venv/bin/python bench/bench_model.py`` (or ``make bench``).
"""

from __future__ import annotations

import statistics
import time

from twbr_ros.model.dynamics import TWBRModel, initial_state


def per_step(model: TWBRModel, sim_seconds: float) -> float:
    s = initial_state(0.01)
    n = int(round(sim_seconds / model.physics_dt))
    t0 = time.perf_counter()
    for _ in range(n):
        s = model.step(s, model.physics_dt, 0.1, 0.1)
    return sim_seconds / (time.perf_counter() - t0)


def batch(model: TWBRModel, sim_seconds: float) -> float:
    s = initial_state(0.01)
    t0 = time.perf_counter()
    model.step(s, sim_seconds, 0.1, 0.1)
    return sim_seconds / (time.perf_counter() - t0)


def main(repeats: int = 5) -> list[tuple[str, float]]:
    fast = TWBRModel(physics_dt=1e-3, compiled=True)
    slow = TWBRModel(physics_dt=1e-3, compiled=False)
    fast.step(initial_state(0.0), 0.01)  # compile (or load the cache) outside the timing
    rows = {"compiled, one call per 1 ms step": [], "compiled, 10 s per call": [], "pure Python, 10 s per call": []}
    for _ in range(repeats):
        rows["compiled, one call per 1 ms step"].append(per_step(fast, 2.0))
        rows["compiled, 10 s per call"].append(batch(fast, 10.0))
        rows["pure Python, 10 s per call"].append(batch(slow, 1.0))
    out = [(k, statistics.median(v)) for k, v in rows.items()]
    print("scalar model at 1 kHz physics (RK4), x real time, median of", repeats)
    base = out[-1][1]
    for name, x in out:
        print(f"  {name:36s} {x:10.0f}x real time   ({x / base:6.1f}x pure Python)")
    print("  target: >= 300x real time")
    return out


if __name__ == "__main__":
    main()

"""Benchmarks: ``make bench`` (``python -m flexwing.bench``). Timings are wall-clock, best of
several repeats, on whatever machine runs them; targets are the issues' (2 cores)."""

from __future__ import annotations

import time

from . import designs, simulate


def best_of(fn, repeat: int = 7) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    wing = designs.control()
    H = simulate.release_height()
    ref = simulate.fly(wing, H=H, rtol=1e-11, atol=1e-13).range
    flight = simulate.fly(wing, H=H)
    t = best_of(lambda: simulate.fly(wing, H=H))
    print(f"control-wing flight (rigid model, rtol={simulate.RTOL:g}, H={H:.3f} m): "
          f"{t * 1e3:.1f} ms  [target <= 30 ms]")
    print(f"  range {flight.range:.4f} m; change against rtol=1e-11: "
          f"{abs(flight.range - ref) * 1e3:.2e} mm  [target <= 1 mm]")


if __name__ == "__main__":
    main()

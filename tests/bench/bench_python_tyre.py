#!/usr/bin/python3
"""offroad.tyre over 10^5 points of the extended model on a soft clay: the median of repeated timings.

Not a test (speed is measured in benchmarks): the Python side of issue 14's "within 1.2x of the C++
loop", whose C++ side is tests/bench/bench_tyre_points.cpp (bench_tyre
--benchmark_filter=evaluate_lines_extended_1e5) over the same points.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_python_tyre.py [--repeat 7]
"""
import argparse
import statistics
import time

import numpy as np

import offroad


def grid():
    # The same numbers, in the same operations, as bench_tyre_points.cpp: load outermost, slip
    # angle innermost (each line of slip angles a warm start).
    i, j, k = np.meshgrid(np.arange(5.0), np.arange(100.0), np.arange(200.0), indexing="ij")
    return 3000.0 + 1000.0 * i, -0.9 + 1.8 * j / 99.0, 0.6 * k / 199.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    load, slip, alpha = grid()
    offroad.tyre(model="extended", soil="lean-clay-32-wes", load=load[0, 0, :2], slip=slip[0, 0, :2], alpha=alpha[0, 0, :2])
    times, cpu = [], []
    for _ in range(args.repeat):
        start, start_cpu = time.perf_counter(), time.process_time()
        t = offroad.tyre(model="extended", soil="lean-clay-32-wes", load=load, slip=slip, alpha=alpha)
        times.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    assert t["Fy_N"].size == 100000 and (t["status"] == "ok").all()
    # Wall and CPU time, as Google Benchmark's Time and CPU columns.
    print(f"offroad.tyre, extended, 1e5 points, {args.repeat} runs: median {statistics.median(times) * 1e3:.1f} ms wall "
          f"(min {min(times) * 1e3:.1f}, max {max(times) * 1e3:.1f}), {statistics.median(cpu) * 1e3:.1f} ms CPU")


if __name__ == "__main__":
    main()

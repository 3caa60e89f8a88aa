"""Wall time of a run from Python, against the same library call from Rust
(criterion's `runs/adaptive-default/sa` in crates/offcrane/benches/dynamics.rs:
`simulate::run` on examples/lc2.toml, every sample kept).

Usage, with the package installed in release (pip install ./crates/offcrane-py):
    python crates/offcrane-py/benches/run_overhead.py [REPEATS]
Prints the median, the quartiles and the minimum of `offcrane.run` of LC-2,
with its time series (numpy arrays) and without, in ms.
"""

import statistics
import sys
import time
from pathlib import Path

import offcrane


def timings(f, n):
    f()  # warm up (the examples written, the caches filled)
    out = []
    for _ in range(n):
        start = time.perf_counter()
        f()
        out.append((time.perf_counter() - start) * 1e3)
    return out


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 40
    case = Path(__file__).parents[3] / "examples" / "lc2.toml"
    sc = offcrane.load(case)
    for label, keep in [("with its time series", True), ("summary alone", False)]:
        t = timings(lambda: offcrane.run(sc, timeseries=keep), n)
        q = statistics.quantiles(t, n=4)
        print(f"offcrane.run(LC-2), {label}: median {statistics.median(t):.2f} ms "
              f"(quartiles {q[0]:.2f}–{q[2]:.2f}, min {min(t):.2f}), {n} runs")


if __name__ == "__main__":
    main()

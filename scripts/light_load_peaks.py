"""The converged peaks of LC-2 with a light load (issue 24): the dynamic
factor and the hoist rope's peak of LC-2's first 6 s with 10 kg, 200 kg
and 1 t, by classical RK4 at decreasing fixed steps, beside the adaptive
default (Dormand-Prince). The summary's peaks are read from each run's
steps and their dense output (docs/model.md, Outputs), whatever the
output interval. A peak has settled when halving the step moves it by
less than the figure's last digit; the limit extrapolated from the finest
steps is the reference that the adaptive default's peaks must meet within
0.5 % (tests/integration/lift_off.rs holds the figures).

    python scripts/light_load_peaks.py [STEP_S ...]

Needs the Python package (pip install ./crates/offcrane-py), built in
release: the finest default step, 1e-5 s, makes 600 000 RK4 steps a run.
"""

import math
import sys
import time
from pathlib import Path

import offcrane

LC2 = Path(__file__).resolve().parents[1] / "examples" / "lc2.toml"
MASSES_KG = [10.0, 200.0, 1000.0]
T_END_S = 6.0


def case(mass_kg, step_s=None):
    """LC-2 for 6 s with the load's mass; with `step_s`, RK4 at that fixed
    step."""
    d = offcrane.load(LC2).to_dict()
    d["load"]["mass_kg"] = mass_kg
    run = d["run"]
    run["t_end_s"] = T_END_S
    if step_s is not None:
        run.pop("rtol", None), run.pop("atol", None)
        run.update(integrator="rk4", step_s=step_s)
    return offcrane.Scenario.from_dict(d, base_dir=LC2.parent)


def main():
    steps = [float(s) for s in sys.argv[1:]] or [4e-5, 2e-5, 1e-5]
    print(f"LC-2, first {T_END_S:g} s: dynamic factor and hoist rope peak [kN]")
    for m in MASSES_KG:
        s = offcrane.run(case(m), timeseries=False).summary
        print(f"  {m:7g} kg  adaptive                  DF {s.dynamic_factor:10.4f}   hoist {s.hoist_tension_max_N / 1e3:9.4f}")
        values = []
        for h in steps:
            start = time.perf_counter()
            s = offcrane.run(case(m, h), timeseries=False).summary
            took = time.perf_counter() - start
            values.append((s.dynamic_factor, s.hoist_tension_max_N / 1e3))
            print(f"  {m:7g} kg  RK4 h = {h:.2g} s          DF {s.dynamic_factor:10.4f}   "
                  f"hoist {s.hoist_tension_max_N / 1e3:9.4f}   ({took:.1f} s)")
        if len(values) >= 3 and all(b / a == 0.5 for a, b in zip(steps, steps[1:])):
            # Richardson: the observed order p from the last three (steps halving), and the
            # limit v2 + (v2 - v1)/(2^p - 1).
            out = []
            for k in range(2):
                v0, v1, v2 = (v[k] for v in values[-3:])
                if v2 == v1 or (v1 - v0) * (v2 - v1) <= 0:
                    out.append((v2, float("nan")))
                    continue
                p = math.log2((v1 - v0) / (v2 - v1))
                out.append((v2 + (v2 - v1) / (2**p - 1), p))
            print(f"  {m:7g} kg  extrapolated (Richardson)    DF {out[0][0]:10.4f}   hoist {out[1][0]:9.4f}   "
                  f"(observed order {out[0][1]:.2f}, {out[1][1]:.2f})")


if __name__ == "__main__":
    main()

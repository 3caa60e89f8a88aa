"""Convergence of the flexible crane with its element counts (issue 24,
point 4): LC-2's peaks and the five lowest natural frequencies of the
flexible crane at n elements in every member (pedestal, A-frame, boom),
n = 1, 2, 4, ..., 128, 200, and at the paper's 4/3/7, against the finest.

    python scripts/convergence.py [--bin target/release/offcrane] [--out out/convergence] [--t-end 12]
                                  [--counts 1,2,4,8,16,32,64,128,200]

Runs `offcrane run CASE --no-timeseries` and `offcrane modes CASE --count 5`
on examples/lc2-flexible.toml with its [structure] counts replaced, and
writes OUT/convergence.csv (one row per crane) and OUT/convergence.png and
.svg (needs matplotlib; the CSV is written without it). The figure in
docs/model.md is OUT/convergence.png copied to docs/figures/.
"""

import argparse
import csv
import json
import re
import shutil
import subprocess
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "examples" / "lc2-flexible.toml"
CRANE = ROOT / "examples" / "reference-crane.toml"
PAPER = (4, 3, 7)

# The summary's peaks: (column, JSON path, label, unit divisor, unit).
PEAKS = [
    ("hoist_kN", ("hoist_tension_max_N",), "hoist rope, one line", 1e3, "kN"),
    ("luffing_kN", ("luffing_tension_max_N",), "luffing rope, one line", 1e3, "kN"),
    ("hook_load_kN", ("hook_load_max_N",), "hook load", 1e3, "kN"),
    ("stroke_m", ("sa_stroke_max_m",), "shock absorber stroke", 1.0, "m"),
    ("slew_moment_kNm", ("slew_bearing", "tilting_moment_max_N_m"), "slew bearing tilting moment", 1e3, "kN·m"),
    ("foot_pin_kN", ("foot_pin", "force_max_N"), "boom foot pin force", 1e3, "kN"),
]
MODES = 5


def case_text(counts, t_end):
    text = CASE.read_text()
    for key, n in zip(("pedestal_elements", "a_frame_elements", "boom_elements"), counts):
        text, k = re.subn(rf"^{key} = \d+", f"{key} = {n}", text, flags=re.M)
        assert k == 1, key
    text, k = re.subn(r"^t_end_s = [0-9.]+", f"t_end_s = {t_end}", text, flags=re.M)
    assert k == 1
    return text


def run_one(binary, work, counts, t_end):
    name = "-".join(map(str, counts))
    case = work / f"lc2-{name}.toml"
    case.write_text(case_text(counts, t_end))
    out = work / name
    start = time.perf_counter()
    subprocess.run([binary, "run", case, "--out", out / "run", "--no-timeseries"], check=True,
                   stdout=subprocess.DEVNULL)
    wall = time.perf_counter() - start
    summary = json.loads((out / "run" / "summary.json").read_text())
    subprocess.run([binary, "modes", case, "--count", str(MODES), "--out", out / "modes", "--quiet"], check=True)
    with open(out / "modes" / "modes.csv") as f:
        freqs = [float(r["frequency_Hz"]) for r in csv.DictReader(f)][:MODES]
    row = {"pedestal": counts[0], "a_frame": counts[1], "boom": counts[2],
           "coordinates": None, "run_wall_s": round(wall, 2), "steps": summary["steps"]}
    for col, path, _, div, _ in PEAKS:
        v = summary
        for p in path:
            v = v[p]
        row[col] = v / div
    for i, fr in enumerate(freqs):
        row[f"f{i + 1}_Hz"] = fr
    # The coordinate count: three per pedestal and boom element, one per
    # A-frame element, ψ, the stroke and the load's three.
    row["coordinates"] = 3 * counts[0] + counts[1] + 3 * counts[2] + 5
    print(f"  {name:>12}: {wall:7.1f} s, {summary['steps']} steps, hoist {row['hoist_kN']:.3f} kN, "
          f"f = {', '.join(f'{f:.4f}' for f in freqs)} Hz", flush=True)
    return row


def figure(rows, out):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    uniform = [r for r in rows if r["pedestal"] == r["a_frame"] == r["boom"]]
    paper = [r for r in rows if (r["pedestal"], r["a_frame"], r["boom"]) == PAPER]
    ref = max(uniform, key=lambda r: r["boom"])
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for col, _, label, _, _ in PEAKS:
        xs = [r["boom"] for r in uniform if r is not ref]
        ys = [max(abs(r[col] / ref[col] - 1.0) * 100, 1e-5) for r in uniform if r is not ref]
        line, = ax1.plot(xs, ys, "o-", label=label)
        for r in paper:
            ax1.plot([7], [max(abs(r[col] / ref[col] - 1.0) * 100, 1e-5)], "*", ms=13, color=line.get_color(),
                     markeredgecolor="k")
    ax1.set_xscale("log")
    ax1.set_yscale("log")
    ax1.set_xlabel("elements per member n (pedestal = A-frame = boom) [–]")
    ax1.set_ylabel(f"|peak / peak at {ref['boom']} − 1| [%]")
    ax1.set_title(f"LC-2 peaks against {ref['boom']}/{ref['boom']}/{ref['boom']} (★: the paper's 4/3/7, at n = 7)")
    ax1.grid(True, which="both", alpha=0.3)
    ax1.legend(fontsize=8)
    for i in range(MODES):
        col = f"f{i + 1}_Hz"
        line, = ax2.plot([r["boom"] for r in uniform], [r[col] for r in uniform], "o-", label=f"mode {i + 1}")
        for r in paper:
            ax2.plot([7], [r[col]], "*", ms=13, color=line.get_color(), markeredgecolor="k")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    ax2.set_xlabel("elements per member n (pedestal = A-frame = boom) [–]")
    ax2.set_ylabel("natural frequency [Hz]")
    ax2.set_title("five lowest natural frequencies, load hanging (★: 4/3/7)")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "convergence.png", dpi=110)
    fig.savefig(out / "convergence.svg")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", default=str(ROOT / "target" / "release" / "offcrane"))
    ap.add_argument("--out", default=str(ROOT / "out" / "convergence"))
    ap.add_argument("--t-end", type=float, default=12.0)
    ap.add_argument("--counts", default="1,2,4,8,16,32,64,128,200")
    a = ap.parse_args()
    out = Path(a.out)
    work = out / "cases"
    work.mkdir(parents=True, exist_ok=True)
    shutil.copy(CRANE, work / CRANE.name)
    ladder = [(n, n, n) for n in map(int, a.counts.split(","))]
    cranes = sorted(set(ladder + [PAPER]), key=lambda c: (sum(c), c))
    print(f"LC-2, {a.t_end:g} s, and the modes, at {len(cranes)} cranes:")
    rows = [run_one(a.bin, work, c, a.t_end) for c in cranes]
    cols = list(rows[0].keys())
    with open(out / "convergence.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    print(f"written {out / 'convergence.csv'}")
    try:
        figure(rows, out)
        print(f"written {out / 'convergence.png'} and .svg")
    except ImportError:
        print("matplotlib not found: no figure")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Drafting, kissing and tumbling: runs dkt.in (defaults: D/dx = 8, box
6D x 40D x 6D, lower grain shifted by 0.1 D), checks the three phases and the
stability through contact (tests/coupling/wet_check_dkt.py's criteria, read
by tests/coupling/wet_dkt.py), and plots the trajectories.

Usage: run.py [--driver build/liggghts_plugin/gibm_liggghts] [--np 1]
              [--var NAME VALUE ...] [--out dkt_res8]
Writes <out>/dkt.dat (the time series), <out>/summary.txt, <out>/dkt.png.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tests", "coupling"))
import wet_dkt  # noqa: E402

import numpy as np  # noqa: E402


def plot(data, r, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    d = wet_dkt.D
    t = data[:, 0]
    p1, p2 = data[:, 1:4] / d, data[:, 4:7] / d
    gap = np.linalg.norm(p1 - p2, axis=1) - 1
    lateral = np.hypot(p1[:, 0] - p2[:, 0], p1[:, 2] - p2[:, 2])
    fig, ax = plt.subplots(1, 3, figsize=(11, 4.2))
    ax[0].plot(t, p1[:, 1], label="grain 1 (leading)")
    ax[0].plot(t, p2[:, 1], label="grain 2 (trailing)")
    ax[0].set_xlabel("t (s)")
    ax[0].set_ylabel("y / D")
    ax[0].legend(fontsize=8)
    ax[1].plot(p1[:, 0], p1[:, 1], label="grain 1")
    ax[1].plot(p2[:, 0], p2[:, 1], label="grain 2")
    ax[1].set_xlabel("x / D")
    ax[1].set_ylabel("y / D")
    ax[1].set_xlim(0, 6)  # dkt.in: box width 6 D
    ax[2].plot(t, gap, label="surface gap / D")
    ax[2].plot(t, lateral, label="horizontal separation / D")
    ax[2].plot(t, p2[:, 1] - p1[:, 1], label="(y2 - y1) / D")
    ax[2].axhline(0.125, color="0.6", ls=":", label="lubrication range D/8")
    if r.get("t_kiss") is not None:
        ax[2].axvline(r["t_kiss"], color="0.6", ls="--")
    ax[2].set_xlabel("t (s)")
    ax[2].legend(fontsize=7)
    fig.suptitle(re.sub(r"\d+\.\d{5,}", lambda m: f"{float(m.group()):.4g}", title), fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--driver", default=os.path.join(HERE, "..", "..", "build", "liggghts_plugin", "gibm_liggghts"))
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--var", nargs=2, action="append", default=[], metavar=("NAME", "VALUE"))
    p.add_argument("--out", default=os.path.join(HERE, "..", "..", "results", "drafting_kissing_tumbling", "dkt_res8"))
    p.add_argument("--replot", action="store_true", help="only redraw <out>/dkt.png from <out>/dkt.dat")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.replot:
        data = np.loadtxt(os.path.join(args.out, "dkt.dat"))
        setting = open(os.path.join(args.out, "summary.txt")).readline().strip()
        plot(data, wet_dkt.analyse(data), os.path.join(args.out, "dkt.png"), setting.replace("drafting: ", ""))
        return
    work = tempfile.mkdtemp(prefix="dkt_")
    try:
        data, wall, log = wet_dkt.run(args.driver, work, args.np, variables=args.var)
    finally:
        shutil.rmtree(work, ignore_errors=True)
    np.savetxt(os.path.join(args.out, "dkt.dat"), data, header="t x1 y1 z1 x2 y2 z2 vy1 vy2")
    r = wet_dkt.analyse(data)
    setting = next((l for l in log.splitlines() if l.startswith("drafting: D/dx")), "")
    lines = [setting, f"{args.np} rank(s), wall time {wall:.0f} s, simulated {r['t_end']:.3f} s"]
    lines += [f"{k} = {v}" for k, v in r.items()]
    ok = (r["min_gap"] > -0.01 and (r["draft_ratio"] or 0) > 1.1 and r["kiss"]
          and r["max_lateral_after"] > 0.5 and r["t_swap"] is not None)
    lines.append("phases: " + ("drafting, kissing, tumbling all seen, overlap below 1 % of D" if ok else "NOT all seen"))
    text = "\n".join(lines)
    print(text)
    open(os.path.join(args.out, "summary.txt"), "w").write(text + "\n")
    plot(data, r, os.path.join(args.out, "dkt.png"), setting.replace("drafting: ", ""))
    if not ok:
        sys.exit(1)


if __name__ == "__main__":
    main()

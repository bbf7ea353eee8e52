#!/usr/bin/python3
"""Lateral force Fy against slip angle for the default (spoke) model and the extended model on a soil.

Plots fy_alpha.png with matplotlib when it is installed, and writes fy_alpha.csv otherwise (or with
--csv). From the source tree, after building:

    PYTHONPATH=build/python /usr/bin/python3 examples/fy_alpha.py [--soil lean-clay-32-wes] [--out DIR]
"""
import argparse
import csv
import math
import pathlib

import numpy as np

import offroad

MODELS = ("spoke", "extended")  # offroad.tyre's default model first


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--soil", default="sandy-loam-table-4.1", help="soil name or file (default %(default)s)")
    parser.add_argument("--tyre", default="7.50x18-table-4.1", help="tyre name or file (default %(default)s)")
    parser.add_argument("--load", type=float, default=5200.0, help="vertical load, N (default %(default)s)")
    parser.add_argument("--slip", type=float, default=0.1, help="slip, -1..1 (default %(default)s)")
    parser.add_argument("--out", default=".", help="folder for fy_alpha.png or fy_alpha.csv")
    parser.add_argument("--csv", action="store_true", help="write the CSV even when matplotlib is installed")
    args = parser.parse_args()

    alpha_deg = np.arange(0.0, 30.5, 1.0)
    curves = {}
    for model in MODELS:
        t = offroad.tyre(model=model, tyre=args.tyre, soil=args.soil, load=args.load, slip=args.slip,
                         alpha=np.radians(alpha_deg))  # SI in: N, -, rad
        bad = int((t["status"] != "ok").sum())
        if bad:
            print(f"{model}: {bad} points did not solve cleanly (see the status column)")
        curves[model] = t["Fy_N"]
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    try:
        if args.csv:
            raise ImportError
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        path = out / "fy_alpha.csv"
        with open(path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["slip_angle_deg"] + [f"{m}_Fy_N" for m in MODELS])
            for i, a in enumerate(alpha_deg):
                w.writerow(["%.9g" % a] + ["" if math.isnan(curves[m][i]) else "%.9g" % curves[m][i] for m in MODELS])
        print(f"wrote {path}")
        return

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for model in MODELS:
        ax.plot(alpha_deg, curves[model] / 1e3, label=model)
    ax.set_xlabel("slip angle (deg)")
    ax.set_ylabel("lateral force Fy (kN)")
    ax.set_title(f"{args.tyre} on {args.soil}: W = {args.load / 1e3:.3g} kN, s = {args.slip:.3g}")
    ax.grid(True, alpha=0.3)
    ax.legend()
    path = out / "fy_alpha.png"
    fig.savefig(path, dpi=120, bbox_inches="tight")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()

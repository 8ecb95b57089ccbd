#!/usr/bin/python3
"""Figure of a sweep (radvio sweep DIR): DIR/sweep.png from DIR/sweep.csv.

Reads DIR/sweep.csv (header value,configuration,status,ape_m,rpe10_m,drift_cm_per_m,
radar_points_per_scan,radar_inliers_per_scan,reason; one row per value and configuration, in sweep
order; an empty cell cannot be computed). Draws, against the swept parameter (values evenly spaced
in sweep order, labelled as given):
  top     APE [m] per configuration (log scale), o for ok, x for a failed run (drawn at its APE,
          clipped to the top of the axis when larger or unknown)
  bottom  mean Doppler inliers per radar scan per configuration (and the mean radar points per
          scan, dotted), the radar's side of the story
Usage: plot_sweep.py DIR [PARAMETER_LABEL]. Exit 0 on success, 1 if the CSV is missing or malformed
or matplotlib is absent.
"""
import csv
import math
import os
import sys

ORDER = ["rio", "vio", "radvio", "rrxio", "imu"]
TITLES = {"rio": "RIO", "vio": "VIO", "radvio": "RadVIO", "rrxio": "RRxIO", "imu": "IMU"}
COLOURS = {"rio": "tab:blue", "vio": "tab:orange", "radvio": "tab:green", "rrxio": "tab:red",
           "imu": "tab:gray"}
COLUMNS = ["value", "configuration", "status", "ape_m", "rpe10_m", "drift_cm_per_m",
           "radar_points_per_scan", "radar_inliers_per_scan", "reason"]


def number(text):
    if text == "":
        return None
    x = float(text)
    return x if math.isfinite(x) else None


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 1
    folder = sys.argv[1]
    label = sys.argv[2] if len(sys.argv) > 2 else "swept parameter"
    path = os.path.join(folder, "sweep.csv")
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                print("plot_sweep: %s: header must be %s" % (path, ",".join(COLUMNS)))
                return 1
            rows = list(reader)
    except OSError as e:
        print("plot_sweep: %s" % e)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_sweep: matplotlib is not installed (apt-get install python3-matplotlib)")
        return 1
    values = []
    for r in rows:
        if r["value"] not in values:
            values.append(r["value"])
    configs = sorted({r["configuration"] for r in rows},
                     key=lambda c: ORDER.index(c) if c in ORDER else len(ORDER))
    x_of = {v: i for i, v in enumerate(values)}
    ok_apes = [number(r["ape_m"]) for r in rows if r["status"] == "ok" and number(r["ape_m"])]
    top = max(ok_apes) * 5 if ok_apes else 100.0
    bottom = min(ok_apes) / 2 if ok_apes else 0.01

    fig, (ax_ape, ax_radar) = plt.subplots(2, 1, figsize=(8, 7), sharex=True,
                                           gridspec_kw={"height_ratios": [3, 2]})
    for c in configs:
        mine = [r for r in rows if r["configuration"] == c]
        colour = COLOURS.get(c, None)
        xs, ys = [], []
        for r in mine:
            ape = number(r["ape_m"])
            if r["status"] == "ok" and ape is not None:
                xs.append(x_of[r["value"]])
                ys.append(ape)
        ax_ape.plot(xs, ys, "o-", color=colour, label=TITLES.get(c, c))
        fx = [x_of[r["value"]] for r in mine if r["status"] != "ok"]
        fy = [min(number(r["ape_m"]) or top, top) for r in mine if r["status"] != "ok"]
        if fx:
            ax_ape.plot(fx, fy, "x", color=colour, markersize=11, markeredgewidth=2.5,
                        label=TITLES.get(c, c) + " failed")
        inl = [(x_of[r["value"]], number(r["radar_inliers_per_scan"])) for r in mine
               if number(r["radar_inliers_per_scan"]) is not None]
        if inl:
            ax_radar.plot([p[0] for p in inl], [p[1] for p in inl], "o-", color=colour,
                          label=TITLES.get(c, c) + " Doppler inliers")
    pts = {}
    for r in rows:
        p = number(r["radar_points_per_scan"])
        if p is not None:
            pts.setdefault(x_of[r["value"]], p)
    if pts:
        ks = sorted(pts)
        ax_radar.plot(ks, [pts[k] for k in ks], "k:", label="radar points per scan")
    ax_ape.set_yscale("log")
    ax_ape.set_ylim(bottom, top * 1.5)
    ax_ape.set_ylabel("APE [m] (x: failed)")
    ax_ape.grid(True, which="both", alpha=0.3)
    ax_ape.legend(fontsize=8, ncol=2)
    ax_ape.set_title("sweep of %s (%s)" % (label, os.path.basename(os.path.normpath(folder))))
    ax_radar.set_ylabel("per radar scan (mean)")
    ax_radar.set_xlabel(label)
    ax_radar.grid(True, alpha=0.3)
    if pts or ax_radar.lines:
        ax_radar.legend(fontsize=8)
    ax_radar.set_xticks(range(len(values)))
    ax_radar.set_xticklabels(values)
    fig.tight_layout()
    out = os.path.join(folder, "sweep.png")
    fig.savefig(out, dpi=100)
    print("plot_sweep: wrote %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Figures of one run folder (radvio run DIR/<scenario>/), written as PNG to RUN_DIR/figures/.

Reads (every file optional; what is missing is skipped and reported):
  groundtruth.tum               ground truth, TUM 't tx ty tz qx qy qz qw'
  <config>.tum                  each configuration's estimate (rio, vio, radvio, rrxio, ...)
  metrics.json                  status per configuration (a failed one is labelled so)
  <config>_updates.csv          one row per radar update:
                                  t [s], radar_points (points in the scan), doppler_inliers
                                  (points the Doppler update accepted), speed [m/s] (true speed;
                                  optional column: derived from groundtruth.tum when absent)
  <config>_extrinsics.csv       radar extrinsic estimate over time:
                                  t [s], px, py, pz (p_BR_B [m]), qx, qy, qz, qw (q_BR, Hamilton)
  extrinsics_truth.csv          the true radar extrinsic, same columns, one row (t ignored)
Writes:
  figures/xy.png                XY trajectories, each estimate aligned by its initial pose as
                                for APE (axes follow the ground truth; a diverged
                                estimate is clipped, not allowed to squash the plot)
  figures/radar_updates.png     radar points per scan and Doppler inliers per update over time,
                                with the speed (as the paper's field figure)
  figures/radar_extrinsic.png   radar extrinsic estimate over time (translation, roll/pitch/yaw,
                                and the rotation error to the truth when known)
Exit code 0 (also when inputs are missing), 1 if RUN_DIR is not a folder or matplotlib is absent.
"""
import csv
import json
import math
import os
import sys

PAPER_ORDER = ["rio", "vio", "radvio", "rrxio"]
TITLES = {"rio": "RIO", "vio": "VIO", "radvio": "RadVIO", "rrxio": "RRxIO"}
COLOURS = {"rio": "tab:blue", "vio": "tab:orange", "radvio": "tab:green", "rrxio": "tab:red"}


def note(msg):
    print("plot_run: " + msg)


def read_tum(path):
    """Rows of 8 floats; malformed or non-finite rows are skipped."""
    rows = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            parts = line.split()
            if len(parts) != 8:
                continue
            try:
                v = [float(x) for x in parts]
            except ValueError:
                continue
            if all(math.isfinite(x) for x in v):
                rows.append(v)
    return rows


def quat_to_matrix(qx, qy, qz, qw):
    """Rotation matrix (rows) of a Hamilton quaternion."""
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw) or 1.0
    x, y, z, w = qx / n, qy / n, qz / n, qw / n
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def align_origin(rows, gt):
    """Positions of `rows` after evo's origin alignment T = Q0 P0^-1 (the metrics' APE frame):
    Q0 is the ground-truth pose nearest in time to the estimate's first pose."""
    if not rows or not gt:
        return [(r[1], r[2]) for r in rows]
    t0 = rows[0][0]
    q = min(gt, key=lambda g: abs(g[0] - t0))
    rq = quat_to_matrix(*q[4:8])
    rp = quat_to_matrix(*rows[0][4:8])
    # R = Rq Rp^T, t = q_pos - R p_pos
    r = [[sum(rq[i][k] * rp[j][k] for k in range(3)) for j in range(3)] for i in range(3)]
    p0 = rows[0][1:4]
    t = [q[1 + i] - sum(r[i][k] * p0[k] for k in range(3)) for i in range(3)]
    out = []
    for row in rows:
        x = [sum(r[i][k] * row[1 + k] for k in range(3)) + t[i] for i in range(3)]
        out.append((x[0], x[1]))
    return out


def read_csv(path, required):
    """Dict of column -> list of floats for the rows that parse; None if a column is missing."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        fields = [c.strip() for c in (reader.fieldnames or [])]
        missing = [c for c in required if c not in fields]
        if missing:
            note("%s: missing column(s) %s, skipped" % (path, ", ".join(missing)))
            return None
        cols = {c: [] for c in fields}
        for row in reader:
            row = {(k or "").strip(): v for k, v in row.items()}
            try:
                vals = {c: float(row[c]) for c in fields if row.get(c) not in (None, "")}
            except ValueError:
                continue
            if any(c not in vals for c in required):
                continue
            for c in fields:
                cols[c].append(vals.get(c, float("nan")))
    return cols


def load_series(run_dir, names, suffix, required):
    """(index, config, columns) for every <config><suffix> that exists and has data rows."""
    series = []
    for i, n in enumerate(names):
        path = os.path.join(run_dir, n + suffix)
        if not os.path.exists(path):
            continue
        cols = read_csv(path, required)
        if cols and cols["t"]:
            series.append((i, n, cols))
        elif cols is not None:
            note(path + ": no data rows, skipped")
    return series


def config_names(run_dir):
    names = [f[:-4] for f in os.listdir(run_dir) if f.endswith(".tum") and f != "groundtruth.tum"]
    for f in os.listdir(run_dir):
        for suffix in ("_updates.csv", "_extrinsics.csv"):
            if f.endswith(suffix) and f[: -len(suffix)] not in names:
                names.append(f[: -len(suffix)])
    known = [n for n in PAPER_ORDER if n in names]
    return known + sorted(n for n in names if n not in PAPER_ORDER)


def colour(name, i):
    return COLOURS.get(name, "C%d" % (4 + i % 6))


def statuses(run_dir):
    path = os.path.join(run_dir, "metrics.json")
    try:
        with open(path) as f:
            configs = json.load(f).get("configurations", {})
        return {k: v.get("status", "ok") for k, v in configs.items() if isinstance(v, dict)}
    except (OSError, ValueError, AttributeError):
        return {}


def label(name, status):
    text = TITLES.get(name, name)
    return text + " (failed)" if status.get(name) == "failed" else text


def plot_xy(plt, run_dir, out, names, status):
    gt_path = os.path.join(run_dir, "groundtruth.tum")
    gt = read_tum(gt_path) if os.path.exists(gt_path) else []
    estimates = []
    for i, n in enumerate(names):
        path = os.path.join(run_dir, n + ".tum")
        if os.path.exists(path):
            rows = read_tum(path)
            if rows:
                estimates.append((i, n, rows))
    if not gt and not estimates:
        note("no groundtruth.tum and no <config>.tum: xy.png skipped")
        return
    fig, ax = plt.subplots(figsize=(7, 6))
    if gt:
        ax.plot([r[1] for r in gt], [r[2] for r in gt], "-", color="0.35", lw=3.0, alpha=0.5,
                label="ground truth")
        ax.plot(gt[0][1], gt[0][2], "ko", ms=6)
    for i, n, rows in estimates:
        xy = align_origin(rows, gt)
        ax.plot([a for a, _ in xy], [b for _, b in xy], "-", lw=1.2, color=colour(n, i),
                label=label(n, status))
    if gt:
        xs, ys = [r[1] for r in gt], [r[2] for r in gt]
        span = max(max(xs) - min(xs), max(ys) - min(ys), 5.0)
        margin = 0.3 * span
        ax.set_xlim(min(xs) - margin, max(xs) + margin)
        ax.set_ylim(min(ys) - margin, max(ys) + margin)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("XY trajectories: " + os.path.basename(os.path.normpath(run_dir)))
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "xy.png"), dpi=120)
    plt.close(fig)
    note("wrote " + os.path.join(out, "xy.png"))


def gt_speed(run_dir):
    path = os.path.join(run_dir, "groundtruth.tum")
    if not os.path.exists(path):
        return [], []
    rows = read_tum(path)
    t, v = [], []
    for a, b in zip(rows, rows[1:]):
        dt = b[0] - a[0]
        if dt > 0:
            t.append(0.5 * (a[0] + b[0]))
            v.append(math.dist(a[1:4], b[1:4]) / dt)
    return t, v


def plot_updates(plt, run_dir, out, names, status):
    panels = load_series(run_dir, names, "_updates.csv", ["t", "radar_points", "doppler_inliers"])
    if not panels:
        note("no <config>_updates.csv: radar_updates.png skipped")
        return
    fallback_t, fallback_v = gt_speed(run_dir)
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 2.6 * len(panels) + 0.6), sharex=True,
                             squeeze=False)
    for ax, (i, n, cols) in zip(axes[:, 0], panels):
        ax.step(cols["t"], cols["radar_points"], where="post", color="0.6", lw=0.8,
                label="radar points per scan")
        ax.step(cols["t"], cols["doppler_inliers"], where="post", color=colour(n, i), lw=1.0,
                label="Doppler inliers per update")
        ax.set_ylabel("points")
        ax.set_ylim(bottom=0)
        ax.set_title(label(n, status), fontsize=9, loc="left")
        ax.grid(True, alpha=0.3)
        speed_t, speed = cols["t"], cols.get("speed")
        if not speed or all(math.isnan(s) for s in speed):
            speed_t, speed = fallback_t, fallback_v
        handles, labels = ax.get_legend_handles_labels()
        if speed:
            ax2 = ax.twinx()
            line, = ax2.plot(speed_t, speed, "k--", lw=1.0, label="speed")
            ax2.set_ylabel("speed [m/s]")
            ax2.set_ylim(bottom=0)
            handles.append(line)
            labels.append("speed")
        ax.legend(handles, labels, loc="upper left", fontsize=7)
    axes[-1, 0].set_xlabel("t [s]")
    fig.suptitle("Radar points, Doppler inliers and speed", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "radar_updates.png"), dpi=120)
    plt.close(fig)
    note("wrote " + os.path.join(out, "radar_updates.png"))


def rpy_deg(qx, qy, qz, qw):
    """Roll, pitch, yaw (Z-Y-X, degrees) of a Hamilton quaternion."""
    n = math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw) or 1.0
    qx, qy, qz, qw = qx / n, qy / n, qz / n, qw / n
    roll = math.atan2(2 * (qw * qx + qy * qz), 1 - 2 * (qx * qx + qy * qy))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (qw * qy - qz * qx))))
    yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return [math.degrees(a) for a in (roll, pitch, yaw)]


def angle_between_deg(a, b):
    """Angle of the rotation between unit quaternions a and b (x, y, z, w), degrees."""
    dot = abs(sum(x * y for x, y in zip(a, b)))
    na = math.sqrt(sum(x * x for x in a)) or 1.0
    nb = math.sqrt(sum(x * x for x in b)) or 1.0
    return math.degrees(2 * math.acos(max(-1.0, min(1.0, dot / (na * nb)))))


def read_truth(run_dir):
    path = os.path.join(run_dir, "extrinsics_truth.csv")
    if not os.path.exists(path):
        return None
    cols = read_csv(path, ["px", "py", "pz", "qx", "qy", "qz", "qw"])
    if not cols or not cols["px"]:
        return None
    return {k: v[0] for k, v in cols.items()}


def plot_extrinsics(plt, run_dir, out, names, status):
    series = load_series(run_dir, names, "_extrinsics.csv",
                         ["t", "px", "py", "pz", "qx", "qy", "qz", "qw"])
    if not series:
        note("no <config>_extrinsics.csv: radar_extrinsic.png skipped")
        return
    truth = read_truth(run_dir)
    rows = 3 if truth else 2
    fig, axes = plt.subplots(rows, 1, figsize=(9, 2.7 * rows + 0.5), sharex=True)
    styles = {"x": "-", "y": "--", "z": ":"}
    for i, n, c in series:
        col = colour(n, i)
        name = TITLES.get(n, n)
        for axis in "xyz":
            axes[0].plot(c["t"], c["p" + axis], styles[axis], color=col, lw=1.0,
                         label="%s p_%s" % (name, axis))
        angles = [rpy_deg(*q) for q in zip(c["qx"], c["qy"], c["qz"], c["qw"])]
        for k, axis in enumerate(("roll", "pitch", "yaw")):
            axes[1].plot(c["t"], [a[k] for a in angles], list(styles.values())[k], color=col,
                         lw=1.0, label="%s %s" % (name, axis))
        if truth:
            tq = (truth["qx"], truth["qy"], truth["qz"], truth["qw"])
            err = [angle_between_deg(q, tq) for q in zip(c["qx"], c["qy"], c["qz"], c["qw"])]
            axes[2].plot(c["t"], err, color=col, lw=1.0, label=label(n, status))
    if truth:
        for axis in "xyz":
            axes[0].axhline(truth["p" + axis], color="k", lw=0.6, ls=styles[axis])
        for k, a in enumerate(rpy_deg(truth["qx"], truth["qy"], truth["qz"], truth["qw"])):
            axes[1].axhline(a, color="k", lw=0.6, ls=list(styles.values())[k])
        axes[2].set_ylabel("rotation error [deg]")
        axes[2].set_ylim(bottom=0)
        axes[2].legend(fontsize=7, loc="upper right")
        axes[2].grid(True, alpha=0.3)
    axes[0].set_ylabel("p_BR_B [m]")
    axes[1].set_ylabel("q_BR roll/pitch/yaw [deg]")
    for ax in axes[:2]:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6, loc="upper right", ncol=len(series))
    axes[-1].set_xlabel("t [s]")
    fig.suptitle("Radar extrinsic estimate" + (" (truth: black)" if truth else ""), fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "radar_extrinsic.png"), dpi=120)
    plt.close(fig)
    note("wrote " + os.path.join(out, "radar_extrinsic.png"))


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        print("\nusage: plot_run.py RUN_DIR")
        return 0 if len(argv) == 2 else 2
    run_dir = argv[1]
    if not os.path.isdir(run_dir):
        print("plot_run: error: %s is not a folder" % run_dir, file=sys.stderr)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_run: error: matplotlib is missing (Debian: apt-get install python3-matplotlib;"
              " tools/setup installs it)", file=sys.stderr)
        return 1
    out = os.path.join(run_dir, "figures")
    os.makedirs(out, exist_ok=True)
    names = config_names(run_dir)
    status = statuses(run_dir)
    plot_xy(plt, run_dir, out, names, status)
    plot_updates(plt, run_dir, out, names, status)
    plot_extrinsics(plt, run_dir, out, names, status)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

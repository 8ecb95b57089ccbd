#!/usr/bin/python3
"""Figures of a campaign (radvio campaign / suite --seeds): DIR/figures/ from DIR/campaign.csv.

Reads DIR/campaign.csv (one row per run x configuration: index, scenario, variant, seed,
configuration, status, ape_m, rpe10_m, drift_cm_per_m, return_to_start_cm_per_m, drift_variant,
reason; docs/campaigns.md) and writes
  figures/campaign_boxplots.png  APE [m] (top) and RPE over 10 m [m] (bottom) per scenario (and
                                 variant) and configuration over the runs that did not fail: a box
                                 (quartiles, median line, whiskers to the extreme values) and
                                 every run as a dot; log scale. k/N under a box: k of N runs failed.
  figures/campaign_failures.png  the failure rate k/N per scenario and configuration.
  figures/campaign_nees.png      from DIR/campaign_nees.csv, when it exists: per scenario (row)
                                 and configuration (column), the average NEES of position,
                                 attitude and velocity over the runs against time, with the
                                 two-sided 95 % band of chi-square(3N)/N shaded (log scale).
Usage: plot_campaign.py DIR. Exit 0 on success, 1 if the CSV is missing or malformed or
matplotlib is absent.
"""
import csv
import math
import os
import sys

ORDER = ["rio", "vio", "radvio", "rrxio", "imu"]
PAPER = ["forest1", "forest2", "forest3", "forest4", "indoor_dark1", "indoor_dark2", "indoor_fog1",
         "indoor_fog2", "field1", "field2"]
TITLES = {"rio": "RIO", "vio": "VIO", "radvio": "RadVIO", "rrxio": "RRxIO", "imu": "IMU"}
COLOURS = {"rio": "tab:blue", "vio": "tab:orange", "radvio": "tab:green", "rrxio": "tab:red",
           "imu": "tab:gray"}
REQUIRED = ["index", "scenario", "variant", "seed", "configuration", "status", "ape_m", "rpe10_m"]


def number(text):
    if text == "":
        return None
    x = float(text)
    return x if math.isfinite(x) else None


def group_name(scenario, variant):
    return scenario if not variant else "%s\n%s" % (scenario, variant)


def read_rows(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in REQUIRED if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError("%s: the header lacks %s" % (path, ", ".join(missing)))
        rows = list(reader)
    for r in rows:
        if r["status"] not in ("ok", "failed", "missing"):
            raise ValueError("%s: status must be ok, failed or missing, got %r" % (path, r["status"]))
        r["ape_m"] = number(r["ape_m"])
        r["rpe10_m"] = number(r["rpe10_m"])
    return rows


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 1
    folder = sys.argv[1]
    path = os.path.join(folder, "campaign.csv")
    try:
        rows = read_rows(path)
    except (OSError, ValueError) as e:
        print("plot_campaign: %s" % e)
        return 1
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_campaign: matplotlib is not installed (apt-get install python3-matplotlib)")
        return 1
    if not rows:
        print("plot_campaign: %s has no rows" % path)
        return 1

    groups = []
    for r in rows:
        g = (r["scenario"], r["variant"])
        if g not in groups:
            groups.append(g)
    groups.sort(key=lambda g: PAPER.index(g[0]) if g[0] in PAPER else len(PAPER))  # campaign.md's
    configs = sorted({r["configuration"] for r in rows},
                     key=lambda c: ORDER.index(c) if c in ORDER else len(ORDER))
    cell = {}
    for r in rows:
        cell.setdefault((r["scenario"], r["variant"], r["configuration"]), []).append(r)
    n_runs = max(len(v) for v in cell.values())
    width = 0.8 / len(configs)
    figures = os.path.join(folder, "figures")
    os.makedirs(figures, exist_ok=True)
    title = os.path.basename(os.path.normpath(folder))

    # box plots of APE and RPE
    fig, axes = plt.subplots(2, 1, figsize=(max(8, 1.3 * len(groups) * max(1, len(configs) / 3)),
                                            8), sharex=True)
    for ax, metric, label in ((axes[0], "ape_m", "APE [m]"), (axes[1], "rpe10_m", "RPE 10 m [m]")):
        values_all = []
        for gi, (scenario, variant) in enumerate(groups):
            for ci, c in enumerate(configs):
                mine = cell.get((scenario, variant, c), [])
                x = gi - 0.4 + width * (ci + 0.5)
                values = [r[metric] for r in mine if r["status"] == "ok" and r[metric] is not None]
                values_all += values
                if values:
                    ax.boxplot([values], positions=[x], widths=width * 0.8, whis=(0, 100),
                               patch_artist=True, manage_ticks=False,
                               boxprops={"facecolor": COLOURS.get(c, "white"), "alpha": 0.45},
                               medianprops={"color": "black"})
                    offsets = [(k - (len(values) - 1) / 2) * width * 0.5 / max(1, len(values))
                               for k in range(len(values))]
                    ax.plot([x + o for o in offsets], values, ".", color=COLOURS.get(c, "black"),
                            markersize=4)
                failed = sum(1 for r in mine if r["status"] == "failed")
                completed = sum(1 for r in mine if r["status"] != "missing")
                if failed:
                    ax.annotate("%d/%d" % (failed, completed), (x, 0.0), xycoords=("data",
                                "axes fraction"), xytext=(0, 2), textcoords="offset points",
                                ha="center", va="bottom", fontsize=7, color="darkred")
        ax.set_yscale("log")
        if values_all:
            ax.set_ylim(min(values_all) / 2.0, max(values_all) * 2.0)
        ax.set_ylabel(label)
        ax.grid(True, axis="y", which="both", alpha=0.3)
        for gi in range(1, len(groups)):
            ax.axvline(gi - 0.5, color="0.85", linewidth=0.8)
    handles = [plt.Rectangle((0, 0), 1, 1, facecolor=COLOURS.get(c, "white"), alpha=0.45)
               for c in configs]
    axes[0].legend(handles, [TITLES.get(c, c) for c in configs], fontsize=8, ncol=len(configs),
                   loc="upper left")
    axes[0].set_title("%s: over up to %d runs each; boxes of the runs that did not fail, red k/N: "
                      "k of N failed" % (title, n_runs), fontsize=10)
    axes[1].set_xticks(range(len(groups)))
    axes[1].set_xticklabels([group_name(*g) for g in groups], fontsize=8,
                            rotation=30 if len(groups) > 6 else 0)
    axes[1].set_xlim(-0.5, len(groups) - 0.5)
    fig.tight_layout()
    out = os.path.join(figures, "campaign_boxplots.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print("plot_campaign: wrote %s" % out)

    # failure rates
    fig, ax = plt.subplots(figsize=(max(8, 1.1 * len(groups) * max(1, len(configs) / 3)), 4))
    for ci, c in enumerate(configs):
        xs, rates, labels = [], [], []
        for gi, (scenario, variant) in enumerate(groups):
            mine = cell.get((scenario, variant, c), [])
            completed = sum(1 for r in mine if r["status"] != "missing")
            if not completed:
                continue
            failed = sum(1 for r in mine if r["status"] == "failed")
            xs.append(gi - 0.4 + width * (ci + 0.5))
            rates.append(failed / completed)
            labels.append("%d/%d" % (failed, completed))
        bars = ax.bar(xs, rates, width * 0.9, color=COLOURS.get(c, None), label=TITLES.get(c, c))
        for bar, text in zip(bars, labels):
            ax.annotate(text, (bar.get_x() + bar.get_width() / 2, bar.get_height()),
                        xytext=(0, 2), textcoords="offset points", ha="center", va="bottom",
                        fontsize=7)
    ax.set_ylim(0, 1.15)
    ax.set_ylabel("failure rate (failed / completed runs)")
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels([group_name(*g) for g in groups], fontsize=8,
                       rotation=30 if len(groups) > 6 else 0)
    ax.set_xlim(-0.5, len(groups) - 0.5)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=8, ncol=len(configs), loc="upper left")
    ax.set_title("%s: failure rates" % title, fontsize=10)
    fig.tight_layout()
    out = os.path.join(figures, "campaign_failures.png")
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print("plot_campaign: wrote %s" % out)

    nees_path = os.path.join(folder, "campaign_nees.csv")
    if os.path.exists(nees_path):
        try:
            plot_nees(plt, nees_path, os.path.join(figures, "campaign_nees.png"), title)
        except (OSError, ValueError, KeyError) as e:
            print("plot_campaign: %s: %s" % (nees_path, e))
            return 1
    return 0


def plot_nees(plt, path, out, title):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    series = {}
    for r in rows:
        series.setdefault((r["scenario"], r["variant"]), {}).setdefault(r["configuration"],
                                                                        []).append(r)
    groups = sorted(series, key=lambda g: PAPER.index(g[0]) if g[0] in PAPER else len(PAPER))
    configs = sorted({c for g in series.values() for c in g},
                     key=lambda c: ORDER.index(c) if c in ORDER else len(ORDER))
    height = 2.4 * len(groups) + 1.0
    fig, axes = plt.subplots(len(groups), len(configs), squeeze=False, sharex=True,
                             figsize=(3.6 * len(configs), height))
    for gi, g in enumerate(groups):
        for ci, c in enumerate(configs):
            ax = axes[gi][ci]
            mine = series[g].get(c, [])
            if not mine:
                ax.set_visible(False)
                continue
            t = [float(r["t_s"]) for r in mine]
            ax.fill_between(t, [float(r["lower"]) for r in mine],
                            [float(r["upper"]) for r in mine], color="0.85", step="post",
                            label="95 % band")
            for key, label, colour in (("nees_pos", "position", "tab:blue"),
                                       ("nees_att", "attitude", "tab:orange"),
                                       ("nees_vel", "velocity", "tab:green")):
                ax.plot(t, [max(float(r[key]), 1e-3) for r in mine], color=colour, linewidth=1,
                        label=label, drawstyle="steps-post")
            ax.axhline(3.0, color="black", linewidth=0.6, linestyle=":")
            ax.set_yscale("log")
            ax.set_ylim(bottom=1e-2)
            ax.grid(True, which="both", alpha=0.25)
            runs = max(int(r["runs"]) for r in mine)
            ax.set_title("%s %s (%d runs)" % (group_name(*g).replace("\n", " "), TITLES.get(c, c),
                                              runs), fontsize=9)
            if ci == 0:
                ax.set_ylabel("average NEES")
            if gi == len(groups) - 1:
                ax.set_xlabel("t [s]")
    handles, labels = next(ax for row in axes for ax in row if ax.get_visible()).get_legend_handles_labels()
    fig.suptitle("%s: average NEES (3 expected, dotted) with the 95 %% band" % title, fontsize=10,
                 y=1 - 0.12 / height)
    fig.legend(handles, labels, loc="upper center", ncol=4, fontsize=8,
               bbox_to_anchor=(0.5, 1 - 0.32 / height))
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.75 / height))
    fig.savefig(out, dpi=90)
    plt.close(fig)
    print("plot_campaign: wrote %s" % out)


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""Recomputes a campaign's statistics from DIR/campaign.csv and compares them with DIR/campaign.json.

An independent check of `radvio campaign` (eval/src/campaign_results.cpp): this script shares no
code with it. It reads the long-form CSV (one row per run x configuration: index, scenario,
variant, seed, configuration, status, ape_m, rpe10_m, drift_cm_per_m, return_to_start_cm_per_m,
drift_variant, reason) and recomputes, per scenario x variant x configuration:
  completed (ok + failed), failed, missing, failure rate;
  per metric over the ok runs with a value: n, mean, sample std (n - 1), median, min, max and the
  95 % CI of the mean, mean +- t(0.975; n - 1) s / sqrt(n);
and per paired comparison in the JSON (reference minus other on the same run index, both ok):
  n, mean difference, its std and CI, wins, ties, losses, win rate.
The t quantile comes from the closed-form Student t distribution function for whole degrees of
freedom (Abramowitz & Stegun 26.7.3 and 26.7.4), inverted by bisection.

Usage: check_campaign_stats.py DIR. Prints each mismatch; exit 0 when everything matches to a
relative 1e-9, 1 on a mismatch, 2 on a missing or malformed file.
"""
import csv
import json
import math
import os
import sys

METRICS = ["ape_m", "rpe10_m", "drift_cm_per_m", "return_to_start_cm_per_m"]
TOLERANCE = 1e-9


def t_two_sided(t, df):
    """P(|T| <= t) for Student's t with a whole number df >= 1 of degrees of freedom."""
    theta = math.atan(t / math.sqrt(df))
    c2 = math.cos(theta) ** 2
    if df % 2 == 1:
        # (2/pi) (theta + sin(theta) cos(theta) (1 + 2/3 c2 + 2*4/(3*5) c2^2 + ...)), df - 3 terms
        total, term = 0.0, 1.0
        if df > 1:
            total = 1.0
            for k in range(1, (df - 1) // 2):
                term *= (2.0 * k) / (2.0 * k + 1.0) * c2
                total += term
            total *= math.cos(theta)
        return 2.0 / math.pi * (theta + math.sin(theta) * total)
    # sin(theta) (1 + 1/2 c2 + 1*3/(2*4) c2^2 + ...), df/2 terms
    total, term = 1.0, 1.0
    for k in range(1, df // 2):
        term *= (2.0 * k - 1.0) / (2.0 * k) * c2
        total += term
    return math.sin(theta) * total


def t_quantile_975(df):
    """The t with P(T <= t) = 0.975, i.e. P(|T| <= t) = 0.95."""
    lo, hi = 0.0, 1.0
    while t_two_sided(hi, df) < 0.95:
        lo, hi = hi, 2.0 * hi
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_two_sided(mid, df) < 0.95:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def mean_std_ci(values):
    n = len(values)
    mean = math.fsum(values) / n
    if n < 2:
        return mean, None, None, None
    std = math.sqrt(math.fsum((v - mean) ** 2 for v in values) / (n - 1))
    half = t_quantile_975(n - 1) * std / math.sqrt(n)
    return mean, std, mean - half, mean + half


def median(values):
    s = sorted(values)
    n = len(s)
    return s[n // 2] if n % 2 else 0.5 * (s[n // 2 - 1] + s[n // 2])


def number(text):
    return None if text == "" else float(text)


class Checker:
    def __init__(self):
        self.compared = 0
        self.mismatches = []

    def same(self, where, what, expected, got):
        self.compared += 1
        if expected is None or got is None:
            ok = expected is None and got is None
        elif isinstance(expected, float) or isinstance(got, float):
            ok = abs(expected - got) <= TOLERANCE * max(1.0, abs(expected))
        else:
            ok = expected == got
        if not ok:
            self.mismatches.append(f"{where}: {what}: recomputed {expected!r}, campaign.json {got!r}")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    folder = sys.argv[1]
    try:
        with open(os.path.join(folder, "campaign.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(folder, "campaign.json")) as f:
            results = json.load(f)
        for r in rows:
            r["index"] = int(r["index"])
            for m in METRICS:
                r[m] = number(r[m])
    except (OSError, ValueError, KeyError) as e:
        print(f"check_campaign_stats.py: {folder}: {e}", file=sys.stderr)
        return 2

    check = Checker()
    cells = {(c["scenario"], c["variant"], c["configuration"]): c for c in results["statistics"]}
    groups = {}
    for r in rows:
        groups.setdefault((r["scenario"], r["variant"], r["configuration"]), []).append(r)
    check.same("campaign", "scenario x variant x configuration cells", len(groups), len(cells))
    for key, group in groups.items():
        where = " / ".join(k for k in key if k)
        cell = cells.get(key)
        if cell is None:
            check.mismatches.append(f"{where}: not in campaign.json")
            continue
        completed = [r for r in group if r["status"] in ("ok", "failed")]
        failed = [r for r in group if r["status"] == "failed"]
        check.same(where, "completed", len(completed), cell["completed"])
        check.same(where, "failed", len(failed), cell["failed"])
        check.same(where, "missing", len(group) - len(completed), cell["missing"])
        check.same(where, "failure_rate",
                   len(failed) / len(completed) if completed else None, cell["failure_rate"])
        for m in METRICS:
            values = [r[m] for r in group if r["status"] == "ok" and r[m] is not None]
            got = cell["metrics"][m]
            if not values:
                check.same(where, m, None, got)
                continue
            if got is None:
                check.mismatches.append(f"{where}: {m}: {len(values)} values, campaign.json null")
                continue
            mean, std, lo, hi = mean_std_ci(values)
            for what, expected in (("n", len(values)), ("mean", mean), ("std", std),
                                   ("median", median(values)), ("min", min(values)),
                                   ("max", max(values)), ("ci95_low", lo), ("ci95_high", hi)):
                check.same(where, f"{m}.{what}", expected, got[what])

    by_run = {(r["index"], r["configuration"]): r for r in rows}
    for c in results["comparisons"]:
        where = " / ".join(k for k in (c["scenario"], c["variant"]) if k) + \
            f": {c['reference']} - {c['other']} {c['metric']}"
        d = []
        for r in rows:
            if (r["scenario"], r["variant"], r["configuration"]) != (c["scenario"], c["variant"],
                                                                    c["other"]):
                continue
            ref = by_run.get((r["index"], c["reference"]))
            if ref is None or ref["status"] != "ok" or r["status"] != "ok":
                continue
            if ref[c["metric"]] is None or r[c["metric"]] is None:
                continue
            d.append((ref[c["metric"]], r[c["metric"]]))
        check.same(where, "n", len(d), c["n"])
        if not d:
            continue
        mean, std, lo, hi = mean_std_ci([a - b for a, b in d])
        wins = sum(1 for a, b in d if a < b)
        ties = sum(1 for a, b in d if a == b)
        for what, expected in (("mean_difference", mean), ("std", std), ("ci95_low", lo),
                               ("ci95_high", hi), ("wins", wins), ("ties", ties),
                               ("losses", len(d) - wins - ties),
                               ("win_rate", (wins + 0.5 * ties) / len(d))):
            check.same(where, what, expected, c[what])

    for line in check.mismatches:
        print(line)
    print(f"check_campaign_stats.py: {check.compared} values compared, "
          f"{len(check.mismatches)} mismatches ({len(rows)} rows, {len(results['comparisons'])} "
          "comparisons)")
    return 1 if check.mismatches else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""PNG plots of a `vft surrogate report`: data against model and residuals, per coefficient.

Usage: surrogate_report.py POINTS.csv PREFIX
POINTS.csv (written by `vft surrogate report`): one row per data point, columns configuration,
alpha_deg, beta_deg, mach, then <C>_data and <C>_model for C in CX CY CZ Cl Cm Cn (empty where
a coefficient has no value). Writes PREFIX_data_vs_model.png (model against data, the diagonal
is a perfect fit) and PREFIX_residuals.png (model - data against alpha), one panel per
coefficient, one colour per configuration (the clean selection and each store increment's).
Run with Debian's /usr/bin/python3 (python3-matplotlib, scripts/install-deps).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")  # no display on CI or cluster nodes
import matplotlib.pyplot as plt  # noqa: E402

COEFFICIENTS = ["CX", "CY", "CZ", "Cl", "Cm", "Cn"]


def read_points(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no data points")
    missing = [k for k in ["configuration", "alpha_deg"] + [c + "_data" for c in COEFFICIENTS]
               + [c + "_model" for c in COEFFICIENTS] if k not in rows[0]]
    if missing:
        sys.exit(f"{path}: missing columns {', '.join(missing)}")
    return rows


def series(rows, coefficient):
    """{configuration: (alpha, data, model)} for the rows with a value of `coefficient`."""
    out = {}
    for r in rows:
        d, m = r[coefficient + "_data"], r[coefficient + "_model"]
        if d == "" or m == "":
            continue
        a, ds, ms = out.setdefault(r["configuration"], ([], [], []))
        a.append(float(r["alpha_deg"]))
        ds.append(float(d))
        ms.append(float(m))
    return out


def figure(rows, title, panel):
    fig, axes = plt.subplots(2, 3, figsize=(13, 8), constrained_layout=True)
    for ax, c in zip(axes.flat, COEFFICIENTS):
        panel(ax, c, series(rows, c))
        ax.set_title(c)
        ax.grid(True, alpha=0.3)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=min(4, len(labels)), fontsize=8,
                   bbox_to_anchor=(0.5, -0.04))
    fig.suptitle(title)
    return fig


def data_vs_model(ax, c, by_config):
    lo, hi = float("inf"), float("-inf")
    for name, (_, d, m) in sorted(by_config.items()):
        ax.plot(d, m, ".", markersize=4, label=name)
        lo, hi = min([lo] + d + m), max([hi] + d + m)
    if lo < hi:
        ax.plot([lo, hi], [lo, hi], "k-", linewidth=0.8)
    ax.set_xlabel(f"{c} data")
    ax.set_ylabel(f"{c} model")


def residuals(ax, c, by_config):
    for name, (a, d, m) in sorted(by_config.items()):
        ax.plot(a, [y - x for x, y in zip(d, m)], ".", markersize=4, label=name)
    ax.axhline(0.0, color="k", linewidth=0.8)
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel(f"{c} model - data")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    rows = read_points(sys.argv[1])
    prefix = sys.argv[2]
    for suffix, title, panel in [("data_vs_model", "surrogate model against data", data_vs_model),
                                 ("residuals", "residuals (model - data) against alpha",
                                  residuals)]:
        fig = figure(rows, title, panel)
        fig.savefig(f"{prefix}_{suffix}.png", dpi=90, bbox_inches="tight")
        plt.close(fig)


if __name__ == "__main__":
    main()

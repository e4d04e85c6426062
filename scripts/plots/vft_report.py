#!/usr/bin/env python3
"""The HTML report of the vft pipeline (what `vft report` runs; see docs/user-guide.md).

Usage: vft_report.py REPORT_DATA.json OUT_DIR
REPORT_DATA.json is written by `vft report` (format vft-report-data): the database's static
results, forced oscillations with their time histories and derivatives, coupled runs, the
surrogate's predictions at the stored points, and the screening folder. Writes OUT_DIR/index.html
and the PNG plots beside it (matplotlib, Agg). A section whose input is missing says so.
"""
import csv
import html
import json
import math
import os
import shutil
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # no display on CI or cluster nodes
import matplotlib.pyplot as plt  # noqa: E402

DEG = 180.0 / math.pi
BODY = ["CX", "CY", "CZ", "Cl", "Cm", "Cn"]


class Page:
    """The HTML of the report, section by section, and the plots it refers to."""

    def __init__(self, out):
        self.out = out
        self.parts = []
        self.toc = []

    def section(self, anchor, title):
        self.toc.append((anchor, title))
        self.parts.append(f"<h2 id='{anchor}'>{html.escape(title)}</h2>")

    def p(self, text, cls=""):
        c = f" class='{cls}'" if cls else ""
        self.parts.append(f"<p{c}>{text}</p>")

    def missing(self, text):
        self.p(html.escape(text), "missing")

    def figure(self, fig, name, caption, anchor=""):
        fig.tight_layout()
        fig.savefig(os.path.join(self.out, name), dpi=90)
        plt.close(fig)
        a = f" id='{anchor}'" if anchor else ""
        self.parts.append(f"<figure{a}><img src='{html.escape(name)}' alt='{html.escape(caption)}'>"
                          f"<figcaption>{html.escape(caption)}</figcaption></figure>")

    def table(self, header, rows, cls=""):
        """rows: lists of cells; a cell is text (escaped) or ('html', markup)."""
        def cell(v):
            if isinstance(v, tuple) and v and v[0] == "html":
                return v[1]
            if isinstance(v, float):
                return f"{v:.5g}"
            return html.escape(str(v))
        c = f" class='{cls}'" if cls else ""
        out = [f"<table{c}><thead><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in header)
               + "</tr></thead><tbody>"]
        for r in rows:
            out.append("<tr>" + "".join(f"<td>{cell(v)}</td>" for v in r) + "</tr>")
        out.append("</tbody></table>")
        self.parts.append("".join(out))

    def write(self, title, intro):
        toc = "".join(f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t in self.toc)
        doc = ["<!DOCTYPE html><html><head><meta charset='utf-8'>",
               f"<title>{html.escape(title)}</title>",
               "<style>body{font-family:sans-serif;margin:2em;max-width:75em}"
               "table{border-collapse:collapse;margin:0.5em 0}"
               "td,th{border:1px solid #bbb;padding:2px 6px;font-size:88%}"
               "th{background:#eee}.missing{color:#a40;font-style:italic}"
               "figure{margin:1em 0}img{max-width:100%}.flag{background:#fdd}</style>"
               "</head><body>", f"<h1>{html.escape(title)}</h1>", intro,
               f"<ul>{toc}</ul>"] + self.parts + ["</body></html>"]
        with open(os.path.join(self.out, "index.html"), "w") as f:
            f.write("\n".join(doc) + "\n")


def config_label(r):
    lo = f" / {r['loadout']}" if r.get("loadout") else ""
    return f"{r['configuration']}{lo}"


def slug(text):
    return "".join(ch if ch.isalnum() else "_" for ch in text)


# ---- database: sweeps ----------------------------------------------------------------------

def sweeps(page, db):
    page.section("sweeps", "Static sweeps (CL, CD, Cm against alpha)")
    rows = [r for r in db["static"] if r.get("ok") and "coefficients" in r]
    failed = [r for r in db["static"] if not r.get("ok")]
    if not rows:
        page.missing(f"The database {db['path']} holds no ok static results.")
        return
    by_config = defaultdict(list)
    for r in rows:
        by_config[config_label(r)].append(r)
    for config, pts in sorted(by_config.items()):
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
        groups = defaultdict(list)
        for r in pts:
            if abs(r["beta_deg"]) < 1e-9:
                groups[r["mach"]].append(r)
        for mach, g in sorted(groups.items()):
            g.sort(key=lambda r: r["alpha_deg"])
            a = [r["alpha_deg"] for r in g]
            for ax, c in zip(axes, ["CL", "CD", "Cm"]):
                ax.plot(a, [r["coefficients"][c] for r in g], "o-", label=f"M {mach:g}")
        for ax, c in zip(axes, ["CL", "CD", "Cm"]):
            ax.set_xlabel("alpha (deg)")
            ax.set_ylabel(c)
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=8)
        fig.suptitle(f"{config}: beta 0", fontsize=10)
        page.figure(fig, f"sweep_{slug(config)}.png", f"{config}: CL, CD, Cm against alpha")
    page.table(["configuration", "Mach", "alpha (deg)", "beta (deg)", "CL", "CD", "Cm", "CY",
                "Cl", "Cn"],
               [[config_label(r), r["mach"], r["alpha_deg"], r["beta_deg"]]
                + [r["coefficients"][c] for c in ["CL", "CD", "Cm", "CY", "Cl", "Cn"]]
                for r in sorted(rows, key=lambda r: (config_label(r), r["mach"], r["beta_deg"],
                                                      r["alpha_deg"]))])
    if failed:
        page.p(f"{len(failed)} failed static runs: " + html.escape(
            "; ".join(f"{config_label(r)} M {r['mach']:g} alpha {r['alpha_deg']:g}: "
                      f"{r['failure_reason']}" for r in failed[:10])))

    page.section("lateral", "Lateral coefficients against beta")
    groups = defaultdict(list)
    for r in rows:
        groups[(config_label(r), r["mach"], r["alpha_deg"])].append(r)
    lateral = {k: g for k, g in groups.items() if len({r["beta_deg"] for r in g}) > 1}
    if not lateral:
        page.missing("No sideslip sweep in the database (every configuration, Mach and alpha has "
                     "a single beta); run a static sweep with several beta_deg values.")
        return
    by_config = defaultdict(dict)
    for (config, mach, alpha), g in lateral.items():
        by_config[config][(mach, alpha)] = g
    for config, gs in sorted(by_config.items()):
        fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
        for (mach, alpha), g in sorted(gs.items()):
            g.sort(key=lambda r: r["beta_deg"])
            b = [r["beta_deg"] for r in g]
            for ax, c in zip(axes, ["CY", "Cl", "Cn"]):
                ax.plot(b, [r["coefficients"][c] for r in g], "o-",
                        label=f"M {mach:g}, alpha {alpha:g}")
        for ax, c in zip(axes, ["CY", "Cl", "Cn"]):
            ax.set_xlabel("beta (deg)")
            ax.set_ylabel(c)
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=7)
        page.figure(fig, f"lateral_{slug(config)}.png", f"{config}: CY, Cl, Cn against beta")


# ---- database: dynamic derivatives and loops -----------------------------------------------

def oscillations(page, db):
    page.section("derivatives", "Dynamic derivatives against alpha")
    osc = [o for o in db["oscillations"] if o.get("ok")]
    if not osc:
        page.missing(f"The database {db['path']} holds no ok forced-oscillation runs "
                     "(campaign sweeps of kind forced_oscillation).")
        return
    series = defaultdict(list)
    table = []
    for o in osc:
        for d in o["derivatives"]:
            series[(d["name"], config_label(o), o["mach"])].append((o["alpha_deg"], d["value"]))
            table.append([config_label(o), o["mach"], o["alpha_deg"], d["name"], d["value"],
                          d.get("reduced_frequency", ""), d.get("amplitude_deg", "")])
    names = sorted({k[0] for k in series})
    if names:
        cols = min(len(names), 4)
        nrows = math.ceil(len(names) / cols)
        fig, axes = plt.subplots(nrows, cols, figsize=(3.2 * cols, 3.0 * nrows), squeeze=False)
        for ax, name in zip(axes.flat, names):
            for (n, config, mach), pts in sorted(series.items()):
                if n != name:
                    continue
                pts.sort()
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-",
                        label=f"{config} M {mach:g}")
            ax.set_title(name, fontsize=9)
            ax.set_xlabel("mean alpha (deg)")
            ax.set_ylabel("per rad")
            ax.grid(True, alpha=0.3)
        for ax in list(axes.flat)[len(names):]:
            ax.axis("off")
        axes.flat[0].legend(fontsize=7)
        page.figure(fig, "derivatives_vs_alpha.png", "Dynamic derivatives against mean alpha")
    page.table(["configuration", "Mach", "mean alpha (deg)", "derivative", "value (per rad)",
                "reduced frequency", "amplitude (deg)"], table)

    page.section("loops", "Forced-oscillation loops")
    drawn = 0
    for k, o in enumerate(osc, start=1):
        h = o.get("history")
        if not h:
            page.missing(f"{config_label(o)} M {o['mach']:g} alpha {o['alpha_deg']:g}: no loop "
                         f"({o.get('history_missing', 'no history')}).")
            continue
        kind = (o.get("motion") or {}).get("axis") or (o.get("motion") or {}).get("kind") or ""
        pair = ["Cl", "Cn"] if kind in ("roll", "yaw") else ["CL", "Cm"]
        angle = [a * DEG for a in h["angle"]]
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
        for ax, c in zip(axes, pair):
            ax.plot(angle, h[c], lw=1.0, marker=".", ms=3)
            ax.set_xlabel(f"{kind or 'motion'} angle (deg)")
            ax.set_ylabel(c)
            ax.grid(True, alpha=0.3)
        fig.suptitle(f"{config_label(o)}, M {o['mach']:g}, mean alpha {o['alpha_deg']:g} deg: "
                     f"{len(angle)} samples", fontsize=10)
        page.figure(fig, f"loop_{k}.png", f"Loops of {config_label(o)} at M {o['mach']:g}, "
                    f"alpha {o['alpha_deg']:g} deg ({', '.join(pair)} against the angle)")
        drawn += 1
    if drawn == 0:
        page.missing("No forced-oscillation time history could be read.")


# ---- surrogate -----------------------------------------------------------------------------

def surrogate(page, data):
    page.section("surrogate", "Surrogate model errors")
    s = data.get("surrogate")
    rep = data.get("surrogate_report")
    if s is None and rep is None:
        page.missing("No surrogate given (--surrogate MODEL.json of `vft surrogate fit`).")
        return
    if s is not None:
        page.p(f"Model file {html.escape(s['path'])}.")
        fit = s.get("fit", {})
        if fit.get("parts"):
            page.p("Fit residuals per part (from the model file):")
            page.table(["part", "points", "parameters", "RMS", "range", "RMS % of range"],
                       [[n, p.get("points", ""), p.get("parameters", ""), p.get("rms", ""),
                         p.get("range", ""),
                         percent_of_range(p.get("rms"), p.get("range"), p.get("points"))]
                        for n, p in sorted(fit["parts"].items())])
        cv = fit.get("cross_validation")
        if cv:
            error_table(page, f"{cv.get('folds')}-fold cross-validation (model file)",
                        cv.get("errors", {}))
        pts = s.get("points")
        if pts is None:
            page.missing("No database given (--db): the model is not compared with the stored "
                         "CFD points.")
        elif not pts:
            page.missing("The database holds no ok static points to compare the model with.")
        else:
            fig, axes = plt.subplots(2, 6, figsize=(15, 5.2))
            rows = []
            for j, c in enumerate(BODY):
                cfd = [p["cfd"][c] for p in pts]
                mod = [p["model"][c] for p in pts]
                err = [m - f for m, f in zip(mod, cfd)]
                lo, hi = min(cfd + mod), max(cfd + mod)
                axes[0][j].plot(cfd, mod, "o", ms=4)
                axes[0][j].plot([lo, hi], [lo, hi], "k--", lw=0.8)
                axes[0][j].set_title(c, fontsize=9)
                axes[0][j].set_xlabel("CFD", fontsize=8)
                axes[0][j].set_ylabel("model", fontsize=8)
                axes[1][j].plot([p["alpha_deg"] for p in pts], err, "o", ms=4)
                axes[1][j].axhline(0, color="k", lw=0.8)
                axes[1][j].set_xlabel("alpha (deg)", fontsize=8)
                axes[1][j].set_ylabel(f"{c} model - CFD", fontsize=8)
                for ax in (axes[0][j], axes[1][j]):
                    ax.grid(True, alpha=0.3)
                    ax.tick_params(labelsize=7)
                rms = math.sqrt(sum(e * e for e in err) / len(err))
                rng = max(cfd) - min(cfd)
                rows.append([c, len(err), rms, max(abs(e) for e in err), rng,
                             percent_of_range(rms, rng, len(err))])
            page.figure(fig, "surrogate_errors.png",
                        "Surrogate against the stored CFD points: parity (top), error against "
                        "alpha (bottom), body axes")
            page.p("Model against every stored static point (body axes):")
            page.table(["coefficient", "points", "RMS", "max |error|", "range",
                        "RMS % of range"], rows)
    if rep is not None:
        content = rep["content"]
        page.p(f"Surrogate report {html.escape(rep['path'])}.")
        if content.get("errors_on_selection"):
            error_table(page, "Errors on the report's selection", content["errors_on_selection"])
        cv = content.get("cross_validation")
        if cv:
            error_table(page, f"{cv.get('folds')}-fold cross-validation (surrogate report)",
                        cv.get("errors", {}))
        # Plots the report may carry (PNG paths relative to the report file) are shown as they are.
        base = os.path.dirname(rep["path"])
        for k, png in enumerate(png_paths(content), start=1):
            src = png if os.path.isabs(png) else os.path.join(base, png)
            if os.path.isfile(src):
                name = f"surrogate_report_{k}.png"
                shutil.copyfile(src, os.path.join(page.out, name))
                page.parts.append(f"<figure><img src='{name}' alt='{html.escape(png)}'>"
                                  f"<figcaption>{html.escape(png)} (surrogate report)"
                                  "</figcaption></figure>")


def png_paths(node):
    if isinstance(node, str):
        return [node] if node.lower().endswith(".png") else []
    if isinstance(node, dict):
        return [p for v in node.values() for p in png_paths(v)]
    if isinstance(node, list):
        return [p for v in node for p in png_paths(v)]
    return []


def percent_of_range(rms, rng, points):
    """RMS as a percentage of the data's range; where there is no range to measure it by (a term
    fitted from one value, such as a rate derivative measured at one alpha, or data that do not
    vary) the cell says so instead of standing blank."""
    if rms is None or rng is None:
        return "n/a"
    if rng > 0:
        return 100 * rms / rng
    return "n/a: one value" if points is not None and points <= 1 else "n/a: no range"


def error_table(page, title, errors):
    if not errors:
        return
    page.p(html.escape(title) + ":")
    page.table(["coefficient", "points", "RMS", "max |error|", "range", "RMS % of range"],
               [[c, e.get("points", ""), e.get("rms", ""), e.get("max_abs", ""),
                 e.get("range", ""),
                 e["rms_percent_of_range"] if e.get("rms_percent_of_range") is not None
                 else percent_of_range(e.get("rms"), e.get("range"), e.get("points"))]
                for c, e in errors.items()])


# ---- screening -----------------------------------------------------------------------------

STRIP = [("alpha_rad", DEG, "alpha (deg)"), ("beta_rad", DEG, "beta (deg)"),
         ("p_rad_s", DEG, "p (deg/s)"), ("r_rad_s", DEG, "r (deg/s)"), ("nz_g", 1.0, "nz (g)"),
         ("airspeed_m_s", 1.0, "V (m/s)")]


def strip_chart(path_csv, title, page, name, anchor):
    with open(path_csv, newline="") as f:
        rows = list(csv.DictReader(f))
    t = [float(r["time_s"]) for r in rows]
    fig, axes = plt.subplots(len(STRIP), 1, figsize=(8, 8), sharex=True)
    for ax, (col, scale, label) in zip(axes, STRIP):
        if rows and col in rows[0]:
            ax.plot(t, [float(r[col]) * scale for r in rows], lw=1.1)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    axes[0].set_title(title, fontsize=9)
    page.figure(fig, name, "Strip chart: " + title, anchor)


def screening(page, data):
    page.section("screening", "Store-loadout screening: risk table")
    s = data.get("screening")
    if s is None:
        page.missing("No screening output given (--screening DIR of `vft screen FILE -o DIR`).")
        return
    d = s["path"]
    with open(os.path.join(d, "screening.json")) as f:
        rep = json.load(f)
    results = rep.get("results", [])
    page.p(f"{html.escape(rep.get('name', ''))}: {len(rep.get('loadouts', []))} loadouts, "
           f"{len(results)} loadout/condition results, "
           f"{sum(1 for r in results if r.get('flagged'))} flagged (folder {html.escape(d)}). "
           "Risk: clamp(1 - margin/scale, 0, 2) of the worst criterion (docs/screening.md).")
    if not results:
        page.missing("The screening output has no results.")
        return
    # Strip charts of the worst maneuvers the screening flew again (histories/worst_<k>.csv).
    charts = {}
    pending = []
    for k, w in enumerate(rep.get("worst_maneuvers", []), start=1):
        if w.get("history") and os.path.isfile(os.path.join(d, w["history"])):
            key = (w["loadout"], w["mach"], w["altitude_m"])
            charts.setdefault(key, []).append((k, w))
            pending.append((k, w))
    ranked = sorted(results, key=lambda r: -r["risk"])
    rows = []
    for r in ranked:
        w = r.get("worst") or {}
        key = (r["loadout"], r["mach"], r["altitude_m"])
        links = " ".join(f"<a href='#strip-{k}'>{html.escape(c['maneuver'])}</a>"
                         for k, c in charts.get(key, []))
        rows.append([r["loadout"], r.get("increment", ""), r["mach"], r["altitude_m"],
                     r["risk"], w.get("name", ""), w.get("maneuver", ""),
                     w.get("margin") if w.get("margin") is not None else "-inf",
                     "yes" if r.get("flagged") else "", r.get("flag_reason", ""),
                     ("html", links or "-")])
    page.table(["loadout", "increments", "Mach", "altitude (m)", "risk", "worst criterion",
                "maneuver", "margin", "flagged", "why", "strip charts"], rows, "risk")

    top = ranked[:25]
    fig, ax = plt.subplots(figsize=(8, 0.28 * len(top) + 1.4))
    ax.barh(range(len(top)), [r["risk"] for r in top],
            color=["tab:red" if r.get("flagged") else "tab:blue" for r in top])
    ax.set_yticks(range(len(top)))
    ax.set_yticklabels([f"{r['loadout']} M{r['mach']:g}" for r in top], fontsize=7)
    ax.invert_yaxis()
    ax.axvline(rep.get("flags", {}).get("risk_threshold", 1.0), color="k", ls="--", lw=0.8)
    ax.set_xlabel("risk (0 comfortable, 1 on a limit, 2 beyond)")
    page.figure(fig, "risk_ranking.png", f"The {len(top)} highest risks (red: flagged)")

    page.section("strip-charts", "Maneuver strip charts of the worst maneuvers")
    if not pending:
        page.missing("The screening output has no maneuver histories (vft screen "
                     "--strip-charts N writes histories/worst_<k>.csv).")
    for k, w in pending:
        title = (f"{w['loadout']}, {w['maneuver']} at Mach {w['mach']:g}, {w['altitude_m']:g} m "
                 f"(risk {w['risk']:.2f})")
        strip_chart(os.path.join(d, w["history"]), title, page, f"strip_{k}.png", f"strip-{k}")
    campaign = os.path.join(d, "rerun_campaign.toml")
    if os.path.isfile(campaign):
        page.p(f"Rerun campaign of coupled CFD cases for the flagged loadouts: "
               f"{html.escape(campaign)}.")


# ---- coupled -------------------------------------------------------------------------------

def coupled(page, data):
    page.section("coupled", "Coupled CFD against the fast simulation")
    runs = (data.get("database") or {}).get("coupled", [])
    cmp_dir = (data.get("coupled") or {}).get("path")
    if not runs and not cmp_dir:
        page.missing("Not run yet: no coupled CFD run in the database and no comparison given "
                     "(--coupled DIR of `vft compare RUN --spec FILE -o DIR`, docs/coupled.md).")
        return
    if cmp_dir:
        with open(os.path.join(cmp_dir, "compare.json")) as f:
            cmp = json.load(f)
        page.p(f"Comparison {html.escape(cmp_dir)}: the coupled run against the fast simulation "
               "of the same maneuver, trim, FLCS and duration.")
        rows = []
        for name, v in sorted(flat_numbers(cmp).items()):
            rows.append([name, v])
        if rows:
            page.table(["quantity", "value"], rows)
        png = os.path.join(cmp_dir, "compare.png")
        if os.path.isfile(png):
            shutil.copyfile(png, os.path.join(page.out, "coupled_compare.png"))
            page.parts.append("<figure><img src='coupled_compare.png' alt='coupled vs fast'>"
                              "<figcaption>Coupled CFD (solid) against the fast simulation: "
                              "compare.png of vft compare</figcaption></figure>")
        else:
            page.missing("compare.png is missing (vft compare --no-plot?).")
    if runs:
        page.p("Coupled runs in the database:")
        page.table(["configuration", "Mach", "alpha (deg)", "beta (deg)", "ok", "CL", "Cm"],
                   [[config_label(r), r["mach"], r["alpha_deg"], r["beta_deg"],
                     "yes" if r.get("ok") else r.get("failure_reason", "failed"),
                     r.get("coefficients", {}).get("CL", ""),
                     r.get("coefficients", {}).get("Cm", "")] for r in runs])


def flat_numbers(node, prefix=""):
    """The numbers of a JSON object as dotted names (compare.json's largest and RMS differences)."""
    out = {}
    if isinstance(node, dict):
        for k, v in node.items():
            out.update(flat_numbers(v, f"{prefix}.{k}" if prefix else k))
    elif isinstance(node, (int, float)) and not isinstance(node, bool):
        out[prefix] = float(node)
    return out


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out = sys.argv[2]
    os.makedirs(out, exist_ok=True)
    page = Page(out)
    db = data.get("database")
    if db is None:
        for anchor, title in [("sweeps", "Static sweeps"), ("derivatives", "Dynamic derivatives"
                                                                              " and loops")]:
            page.section(anchor, title)
            page.missing("No database given (--db DB of `vft campaign run` / `vft db ingest`).")
    else:
        sweeps(page, db)
        oscillations(page, db)
    surrogate(page, data)
    screening(page, data)
    coupled(page, data)
    inputs = [("database", (db or {}).get("path")),
              ("surrogate", (data.get("surrogate") or {}).get("path")),
              ("surrogate report", (data.get("surrogate_report") or {}).get("path")),
              ("screening", (data.get("screening") or {}).get("path")),
              ("coupled comparison", (data.get("coupled") or {}).get("path"))]
    intro = "<p>Inputs: " + "; ".join(
        f"{n}: {html.escape(p) if p else '<span class=missing>not given</span>'}"
        for n, p in inputs) + ".</p>"
    page.write("vft report: virtual flight test of the configurations", intro)
    print(f"vft_report.py: {len(page.toc)} sections, "
          f"{sum(1 for x in page.parts if x.startswith('<figure'))} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main())

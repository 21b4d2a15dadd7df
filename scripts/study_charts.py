#!/usr/bin/python3
"""Charts (PNG + SVG) and tables (TABLES.md) of the speed / accuracy study from facet_study's
output folder. Usage: study_charts.py DIR  (scripts/study.sh runs it on docs/study).
Needs Debian's python3-matplotlib (and python3-numpy)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

METHODS = ["flat", "gouraud", "phong"]
COLOURS = {"flat": "#d62728", "gouraud": "#1f77b4", "phong": "#2ca02c"}
TOLERANCE = 4.0  # the map's and the tables' tolerance, p99 in 1/255
FLOOR = 0.5  # p99 = 0 is drawn here on log axes

out = sys.argv[1]


def rows(name):
    with open(os.path.join(out, name)) as f:
        return list(csv.DictReader(f))


def num(r, k):
    return float(r[k])


def tess(r):
    return r["tessellation"].split(" ")[-1]


def save(fig, name):
    fig.tight_layout()
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=110)
    plt.close(fig)


points = rows("points.csv")
train = [r for r in points if r["set"] == "train"]
sizes = [r for r in points if r["set"] == "size"]


def panel_points(scene):
    if scene == "sphere":  # the lecture sphere at 512 x 512
        return [r for r in sizes if r["size"] == "512"], "lecture sphere, 512², lecture light, β 100"
    light = "spot" if scene == "plane" else "point-near"
    sel = [r for r in train if r["scene"] == scene and r["light"] == light and r["shininess"] == "40"]
    return sel, f"{scene}, 256², {light} light, β 40"


PANELS = ["sphere", "torus", "plane", "teapot"]


def pareto(sel):
    best = math.inf
    front = []
    for r in sorted(sel, key=lambda r: num(r, "ms")):
        e = max(num(r, "p99"), FLOOR)
        if e < best:
            best = e
            front.append((num(r, "ms"), e))
    return front


# 1. Error against time, Pareto front.
fig, axes = plt.subplots(2, 2, figsize=(12, 9))
for ax, scene in zip(axes.flat, PANELS):
    sel, title = panel_points(scene)
    for m in METHODS:
        ms = [r for r in sel if r["method"] == m]
        x = [num(r, "ms") for r in ms]
        y = [max(num(r, "p99"), FLOOR) for r in ms]
        ax.plot(x, y, "o-", color=COLOURS[m], label=m, ms=4)
        for r, xi, yi in zip(ms, x, y):
            ax.annotate(tess(r), (xi, yi), fontsize=7, xytext=(3, 3), textcoords="offset points")
    front = pareto(sel)
    ax.step([p[0] for p in front], [p[1] for p in front], "k--", where="post", lw=1, label="Pareto front")
    ax.axhline(TOLERANCE, color="grey", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("ms per frame (median, lavapipe)")
    ax.set_ylabel("p99 error, interior (1/255)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8)
save(fig, "error_vs_time")

# 2. Convergence: error against triangles.
fig, axes = plt.subplots(2, 2, figsize=(12, 9))
for ax, scene in zip(axes.flat, PANELS):
    sel, title = panel_points(scene)
    for m in METHODS:
        ms = [r for r in sel if r["method"] == m]
        x = [num(r, "triangles") for r in ms]
        ax.plot(x, [max(num(r, "p99"), FLOOR) for r in ms], "o-", color=COLOURS[m], label=f"{m} p99", ms=4)
        ax.plot(x, [max(num(r, "mean"), FLOOR / 10) for r in ms], "s--", color=COLOURS[m], label=f"{m} mean", ms=3, alpha=0.6)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("triangles")
    ax.set_ylabel("error, interior (1/255)")
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=7, ncol=2)
save(fig, "convergence")

# 3. The highlight region, per method, at three tessellations, beside the truth.
crops = os.path.join(out, "crops")
segs = [12, 24, 64]
fig, axes = plt.subplots(len(segs), 4, figsize=(10, 7.8))
for i, s in enumerate(segs):
    for j, name in enumerate(["truth"] + METHODS):
        ax = axes[i][j]
        path = os.path.join(crops, "truth.png" if name == "truth" else f"{name}-{s}.png")
        if os.path.exists(path):
            ax.imshow(mpimg.imread(path), interpolation="nearest")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title("ray cast (truth)" if name == "truth" else f"{name}, {s} segments", fontsize=9)
save(fig, "highlight_strip")

# 4. The stability map: the sphere, tessellation x shininess x light distance; within E outlined.
mp = rows("map.csv")
dists = sorted({r["light_distance"] for r in mp if r["light"] != "directional"}, key=float) + ["directional"]
segments = sorted({int(tess(r)) for r in mp})
shins = sorted({float(r["shininess"]) for r in mp})
fig, axes = plt.subplots(3, len(dists), figsize=(2.3 * len(dists) + 1, 7.5), squeeze=False)
for i, m in enumerate(METHODS):
    for j, d in enumerate(dists):
        ax = axes[i][j]
        grid = np.full((len(shins), len(segments)), np.nan)
        for r in mp:
            if r["method"] != m:
                continue
            key = "directional" if r["light"] == "directional" else r["light_distance"]
            if key != d:
                continue
            grid[shins.index(float(r["shininess"])), segments.index(int(tess(r)))] = num(r, "p99")
        im = ax.imshow(np.log10(np.maximum(grid, FLOOR)), origin="lower", cmap="magma_r", vmin=math.log10(FLOOR), vmax=math.log10(255), aspect="auto")
        ok = grid <= TOLERANCE
        for (a, b), v in np.ndenumerate(ok):
            if v:
                ax.add_patch(plt.Rectangle((b - 0.5, a - 0.5), 1, 1, fill=False, ec="#00d000", lw=1.2))
        ax.set_xticks(range(len(segments)))
        ax.set_xticklabels(segments, fontsize=6, rotation=90)
        ax.set_yticks(range(len(shins)))
        ax.set_yticklabels([f"{s:g}" for s in shins], fontsize=6)
        if i == 0:
            ax.set_title("directional" if d == "directional" else f"point light at {float(d):g} r", fontsize=8)
        if j == 0:
            ax.set_ylabel(f"{m}\nshininess", fontsize=9)
        if i == 2:
            ax.set_xlabel("segments", fontsize=8)
cb = fig.colorbar(im, ax=axes, shrink=0.6)
cb.set_label("log10 p99 error (1/255); green: within 4/255")
fig.savefig(os.path.join(out, "stability_map.png"), dpi=110)
fig.savefig(os.path.join(out, "stability_map.svg"))
plt.close(fig)

# 5. The auto model: measured p99 against z = 1 + the estimate, with the fitted step function, per
# shape kind.
model = json.load(open(os.path.join(out, "auto_model.json")))
KINDS = {"sphere": "#1f77b4", "torus": "#ff7f0e", "plane": "#2ca02c", "teapot": "#9467bd"}
fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
fitset = train + sizes
for ax, m in zip(axes, METHODS):
    t = model["methods"][m]
    for kind, colour in KINDS.items():
        sel = [r for r in fitset if r["method"] == m and r["scene"] == kind]
        ax.scatter([num(r, "z") for r in sel], [max(num(r, "p99"), FLOOR) for r in sel], s=4, alpha=0.3, color=colour)
        held = [r for r in points if r["set"] in ("heldout", "heldout-auto") and r["method"] == m and r["scene"] == kind]
        ax.scatter([num(r, "z") for r in held], [max(num(r, "p99"), FLOOR) for r in held], s=10, marker="x", color=colour, alpha=0.7)
        if kind in t["tables"]:
            table = t["tables"][kind]
            zs = [z for z in table["z_upper"][:-1]]
            if zs:
                ax.step([zs[0] / 1.155] + zs, [max(v, FLOOR) for v in table["p99"]], where="pre", color=colour, lw=1.3, label=f"{kind} (fit; x: held-out)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    diagonal = np.geomspace(1.5, 300, 50)
    ax.plot(diagonal, diagonal - 1, color="0.6", lw=0.8, ls=":", label="measured = estimate")
    ax.set_xlabel("z = 1 + the estimated p99 (CPU raster, 1/255)")
    ax.set_ylabel("measured p99 error (1/255)")
    ax.set_title(m)
    ax.legend(fontsize=7)
save(fig, "auto_model")

# 6. Auto on the held-out scenes.
au = [r for r in rows("auto.csv") if r["cheapest_method"]]
fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
ax = axes[0]
ax.scatter([num(r, "tolerance") for r in au], [max(num(r, "auto_p99"), FLOOR) for r in au], s=12, alpha=0.6)
e = np.array(sorted({num(r, "tolerance") for r in au}))
ax.plot(e, e, "k--", lw=1, label="E")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("tolerance E (p99, 1/255)")
ax.set_ylabel("measured p99 of auto's choice")
ax.legend()
ax = axes[1]
ratios = [num(r, "time_ratio") for r in au]
ax.hist(ratios, bins=30)
ax.axvline(1.15, color="k", ls="--", lw=1, label="1.15")
ax.set_xlabel("auto's ms / cheapest swept configuration within E (timed in alternation)")
ax.set_ylabel("cases")
ax.legend()
save(fig, "auto_heldout")

# Tables.
summary = json.load(open(os.path.join(out, "summary.json")))
lines = ["# Study tables", "", f"Generated by `scripts/study.sh` on {summary['device']}; {summary['points']} points "
         f"in {summary['study_s']:.0f} s (ray casts {summary['ray_cast_s']:.0f} s). Errors: interior, per pixel the largest "
         "channel difference, in 1/255.", ""]
lines += ["## The lecture sphere at 512 x 512 (lecture light, shininess 100)", "",
          "| method | segments | triangles | ms | p99 | mean | RMSE | max | share > 2/255 | silhouette p99 |",
          "|---|---|---|---|---|---|---|---|---|---|"]
for m in METHODS:
    for r in [r for r in sizes if r["size"] == "512" and r["method"] == m]:
        lines.append(f"| {m} | {tess(r)} | {r['triangles']} | {num(r,'ms'):.2f} | {num(r,'p99'):.0f} | {num(r,'mean'):.2f} | "
                     f"{num(r,'rmse'):.2f} | {num(r,'max'):.0f} | {100*num(r,'share_over_2'):.1f}% | {num(r,'silhouette_p99'):.0f} |")
lines += ["", "## Against the peer (lecture sphere, 64 segments, 512 x 512, same run)", "",
          "| method | peer ms | Facet ms | ratio | peer p99 | Facet p99 | peer mean | Facet mean |", "|---|---|---|---|---|---|---|---|"]
for p in summary["peer"]:
    lines.append(f"| {p['method']} | {p['peer_draw_ms']:.2f} | {p['facet_ms']:.2f} | {p['facet_ms']/p['peer_draw_ms']:.2f} | "
                 f"{p['peer_p99']:.0f} | {p['facet_p99']:.0f} | {p['peer_mean']:.2f} | {p['facet_mean']:.2f} |")
lines += ["", f"## Coarsest tessellation within {TOLERANCE:g}/255 (p99), training sweep at 256 x 256", "",
          "| scene | light | shininess | flat | gouraud | phong | cheapest within (ms) |", "|---|---|---|---|---|---|---|"]
keys = sorted({(r["scene"], r["light"], float(r["shininess"])) for r in train})
for scene, light, s in keys:
    sel = [r for r in train if r["scene"] == scene and r["light"] == light and float(r["shininess"]) == s]
    cells = []
    for m in METHODS:
        ok = [r for r in sel if r["method"] == m and num(r, "p99") <= TOLERANCE]
        cells.append(min(ok, key=lambda r: int(r["triangles"]))["tessellation"] if ok else "never")
    ok = [r for r in sel if num(r, "p99") <= TOLERANCE]
    cheap = min(ok, key=lambda r: num(r, "ms")) if ok else None
    cheap_text = f"{cheap['method']} {tess(cheap)} ({num(cheap,'ms'):.2f})" if cheap else "none"
    lines.append(f"| {scene} | {light} | {s:g} | " + " | ".join(cells) + f" | {cheap_text} |")
a = summary["auto"]
lines += ["", "## The automatic choice on held-out scenes", "",
          f"- cases (held-out scene x E in 2..16 where some swept configuration meets E): {a['cases']} ({a['infeasible']} more where none does)",
          f"- within E: {a['within_tolerance']} ({100*a['within_tolerance']/max(a['cases'],1):.1f}%)",
          f"- time within 15% of the cheapest swept configuration within E: {a['within_15_percent']} "
          f"({100*a['within_15_percent']/max(a['cases'],1):.1f}%); median ratio {a['median_time_ratio']:.2f}, "
          f"total {a['total_time_ratio']:.2f}, worst {a['max_time_ratio']:.2f}",
          f"- held-out scenes: {a['heldout_scenes']} (seed {a['heldout_seed']}); choices between the swept rungs (rendered and timed apart): {a['off_grid']}", ""]
with open(os.path.join(out, "TABLES.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"study_charts: wrote charts and TABLES.md in {out}")

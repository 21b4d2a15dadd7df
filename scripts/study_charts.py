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
clamped = [r for r in points if r["set"] == "clamp"]
# The lecture sphere's image size in the size sweep's panels: 512 (128 in a --quick run).
BIG = "512" if any(r["size"] == "512" for r in sizes) else max((r["size"] for r in sizes), key=int)
msaa = [r for r in points if r["set"] == "samples"]
VERTEX = "#17becf"  # Gouraud with the vertex clamp


def panel_points(scene):
    if scene == "sphere":  # the lecture sphere at 512 x 512
        return [r for r in sizes if r["size"] == BIG], f"lecture sphere, {BIG}², lecture light, β 100"
    light = "spot" if scene == "plane" else "point-near"
    shininess = "40" if any(r["shininess"] == "40" for r in train) else min((r["shininess"] for r in train), key=float)
    sel = [r for r in train if r["scene"] == scene and r["light"] == light and r["shininess"] == shininess]
    return sel, f"{scene}, {sel[0]['size'] if sel else 256}², {light} light, β {shininess}"


def panel_clamped(scene):
    """Gouraud with the vertex clamp in the panel's case (the clamp set has shininess 10 and 160,
    not 40: for the torus, plane and teapot panels the nearest, 10 and 160, are not the same
    case, so only the sphere panel shows it)."""
    if scene == "sphere":
        return [r for r in clamped if r["size"] == BIG and r["light"] == "lecture"]
    return []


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
    vc = panel_clamped(scene)
    if vc:
        ax.plot([num(r, "ms") for r in vc], [max(num(r, "p99"), FLOOR) for r in vc], "^:", color=VERTEX, ms=4, label="gouraud, vertex clamp")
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

# 4b. The outline: the measured gap between the polygonal and the true outline (max over 2048
# directions; the teapot 512) and auto's predicted bound, against triangles; and over the whole
# covered image (interior and outline together) the p99 error against the interior p99.
fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
ax = axes[0]
SHAPES = {"sphere": "#1f77b4", "torus": "#ff7f0e", "teapot": "#9467bd"}
for scene, colour in SHAPES.items():
    sel = [r for r in train if r["scene"] == scene and r["method"] == "phong" and r["light"] in ("point-near", "lecture") and r["shininess"] == train[0]["shininess"]]
    sel = sorted(sel, key=lambda r: int(r["triangles"]))
    x = [num(r, "triangles") for r in sel]
    ax.plot(x, [max(num(r, "outline_max_px"), 1e-3) for r in sel], "o-", color=colour, ms=4, label=f"{scene}: measured")
    ax.plot(x, [max(num(r, "outline_predicted_px"), 1e-3) for r in sel], "--", color=colour, lw=1, label=f"{scene}: predicted")
ax.axhline(0.5, color="grey", lw=0.8, ls=":")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("triangles")
ax.set_ylabel("outline gap, px (max along the outline)")
ax.set_title("the polygonal outline against the true one, 256²", fontsize=10)
ax.legend(fontsize=7, ncol=2)
ax = axes[1]
sel = [r for r in sizes if r["size"] == BIG]
for m in METHODS:
    ms = sorted([r for r in sel if r["method"] == m], key=lambda r: int(r["triangles"]))
    x = [num(r, "triangles") for r in ms]
    ax.plot(x, [max(num(r, "p99"), FLOOR) for r in ms], "o-", color=COLOURS[m], ms=4, label=f"{m}: interior")
    ax.plot(x, [max(num(r, "covered_p99"), FLOOR) for r in ms], "s--", color=COLOURS[m], ms=3, alpha=0.7, label=f"{m}: every covered pixel")
ax.axhline(TOLERANCE, color="grey", lw=0.8, ls=":")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel("triangles")
ax.set_ylabel("p99 error (1/255)")
ax.set_title("lecture sphere, 512²: interior against the whole covered image", fontsize=10)
ax.legend(fontsize=7, ncol=2)
save(fig, "outline")

# 4c. Multisampling: the error over the pixels the true outline crosses (against 8 x 8 rays a
# pixel), 1 and 4 samples, against ms per frame.
if msaa:
    scenes = [s for s in ("sphere", "torus", "teapot") if any(r["scene"] == s for r in msaa)]
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.2 * len(scenes), 4.6), squeeze=False)
    for ax, scene in zip(axes[0], scenes):
        for m in METHODS:
            for samples, style in (("1", "o-"), ("4", "s--")):
                ms = sorted([r for r in msaa if r["scene"] == scene and r["method"] == m and r["samples"] == samples], key=lambda r: int(r["triangles"]))
                ax.plot([num(r, "ms") for r in ms], [max(num(r, "edge_mean"), 0.1) for r in ms], style, color=COLOURS[m], ms=4,
                        alpha=1.0 if samples == "4" else 0.6, label=f"{m}, {samples} sample{'s' if samples == '4' else ''}")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ms per frame (median, lavapipe)")
        ax.set_ylabel("mean error on the outline's pixels (1/255)")
        ax.set_title(f"{scene}, 256²: the outline with and without MSAA", fontsize=10)
        ax.legend(fontsize=7, ncol=2)
    save(fig, "msaa")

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
au = [r for r in rows("auto.csv") if r["cheapest_method"] and r.get("outline_tolerance", "ignored") == "0.5"]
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
ax.set_xlabel("auto's ms / cheapest swept configuration within E and 0.5 px (timed in alternation)")
ax.set_ylabel("cases")
ax.legend()
save(fig, "auto_heldout")

# Tables.
summary = json.load(open(os.path.join(out, "summary.json")))
lines = ["# Study tables", "", f"Generated by `scripts/study.sh` on {summary['device']}; {summary['points']} points "
         f"in {summary['study_s']:.0f} s (ray casts {summary['ray_cast_s']:.0f} s). Errors: interior, per pixel the largest "
         "channel difference, in 1/255.", ""]
lines += ["## The lecture sphere at 512 x 512 (lecture light, shininess 100)", "",
          "Interior as above; *covered*: every pixel either image covers, against the one-ray truth; *outline*: the "
          "polygonal outline's largest gap to the true circle, px.", "",
          "| method | segments | triangles | ms | p99 | mean | RMSE | max | share > 2/255 | silhouette p99 | covered p99 | covered mean | outline px |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
for m in METHODS:
    for r in [r for r in sizes if r["size"] == "512" and r["method"] == m]:
        lines.append(f"| {m} | {tess(r)} | {r['triangles']} | {num(r,'ms'):.2f} | {num(r,'p99'):.0f} | {num(r,'mean'):.2f} | "
                     f"{num(r,'rmse'):.2f} | {num(r,'max'):.0f} | {100*num(r,'share_over_2'):.1f}% | {num(r,'silhouette_p99'):.0f} | "
                     f"{num(r,'covered_p99'):.0f} | {num(r,'covered_mean'):.2f} | {num(r,'outline_max_px'):.2f} |")
lines += ["", "## Against the peer (lecture sphere, 64 segments, same run)", "",
          "| method | size | peer ms | Facet ms | ratio | peer p99 | Facet p99 | peer max | Facet max | peer mean | Facet mean |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
for p in summary["peer"]:
    if "peer_draw_ms" not in p:
        continue
    lines.append(f"| {p['method']} | {p['size']} | {p['peer_draw_ms']:.2f} | {p['facet_ms']:.2f} | {p['facet_ms']/p['peer_draw_ms']:.2f} | "
                 f"{p['peer_p99']:.0f} | {p['facet_p99']:.0f} | {p['peer_max']:.0f} | {p['facet_max']:.0f} | {p['peer_mean']:.2f} | {p['facet_mean']:.2f} |")
for p in summary["peer"]:
    if p.get("gouraud_clamp") == "vertex":
        lines.append(f"| gouraud, vertex clamp | {p['size']} | | {p['facet_ms']:.2f} | | | {p['facet_p99']:.0f} | | {p['facet_max']:.0f} | | {p['facet_mean']:.2f} |")

# Gouraud both ways, per training case of the clamp set: at each rung, the two clamps' p99.
lines += ["", "## Gouraud, the two clamps (fragment: the default, the lecture's; vertex: the fixed-function pipeline's)", "",
          "Same case, same rung; interior p99 and max, 1/255. The lecture sphere at 512 x 512 first, then each scene's cases "
          "of the clamp set summed up: in how many (case x rung) pairs the fragment clamp is at least as close.", "",
          "| segments | fragment p99 | vertex p99 | fragment max | vertex max | fragment ms | vertex ms |", "|---|---|---|---|---|---|---|"]
frag = {tess(r): r for r in sizes if r["size"] == "512" and r["method"] == "gouraud"}
for r in [r for r in clamped if r["size"] == "512"]:
    f = frag.get(tess(r))
    if f:
        lines.append(f"| {tess(r)} | {num(f,'p99'):.0f} | {num(r,'p99'):.0f} | {num(f,'max'):.0f} | {num(r,'max'):.0f} | {num(f,'ms'):.2f} | {num(r,'ms'):.2f} |")
lines += ["", "| scene | pairs | fragment p99 <= vertex p99 | fragment max <= vertex max | median p99 fragment / vertex |", "|---|---|---|---|---|"]
key = lambda r: (r["scene"], r["light"], r["shininess"], r["size"], r["tessellation"])
trained = {key(r): r for r in train if r["method"] == "gouraud"}
for scene in ("sphere", "torus", "plane", "teapot"):
    pairs = [(trained[key(r)], r) for r in clamped if r["scene"] == scene and key(r) in trained]
    if not pairs:
        continue
    p99_ok = sum(num(f, "p99") <= num(v, "p99") for f, v in pairs)
    max_ok = sum(num(f, "max") <= num(v, "max") for f, v in pairs)
    ratios = sorted((num(f, "p99") + 0.5) / (num(v, "p99") + 0.5) for f, v in pairs)
    lines.append(f"| {scene} | {len(pairs)} | {p99_ok} | {max_ok} | {ratios[len(ratios)//2]:.2f} |")

# Multisampling.
if msaa:
    lines += ["", "## Multisampling: 1 and 4 samples a pixel (256 x 256)", "",
              "*edge*: the pixels the true outline crosses, against a ray cast of 8 x 8 rays a pixel (largest channel difference, "
              "1/255); *interior p99* against one ray a pixel centre, where the device shades with either sample count. "
              "*per ms*: how much of the 1-sample edge mean the 4 samples remove per extra millisecond.", "",
              "| scene | method | tessellation | ms 1 / 4 | edge mean 1 / 4 | edge p99 1 / 4 | interior p99 1 / 4 | outline px | edge mean removed per ms |",
              "|---|---|---|---|---|---|---|---|---|"]
    by = {}
    for r in msaa:
        by.setdefault((r["scene"], r["method"], r["tessellation"]), {})[r["samples"]] = r
    for (scene, m, t), pair in by.items():
        if "1" not in pair or "4" not in pair:
            continue
        a, b = pair["1"], pair["4"]
        extra = num(b, "ms") - num(a, "ms")
        gain = num(a, "edge_mean") - num(b, "edge_mean")
        per = f"{gain / extra:.2f}/255" if extra > 0.005 else "(no measurable cost)"
        lines.append(f"| {scene} | {m} | {t.split(' ')[-1]} | {num(a,'ms'):.2f} / {num(b,'ms'):.2f} | {num(a,'edge_mean'):.1f} / {num(b,'edge_mean'):.1f} | "
                     f"{num(a,'edge_p99'):.0f} / {num(b,'edge_p99'):.0f} | {num(a,'p99'):.0f} / {num(b,'p99'):.0f} | {num(a,'outline_max_px'):.2f} | {per} |")

# Meshes.
if os.path.exists(os.path.join(out, "meshes.csv")):
    mr = rows("meshes.csv")
    lines += ["", "## Meshes: each method against Phong on the same mesh (the mesh's own truth)", "",
              "Per object, the p99 over its pixels 2 or more from its outline; the worst object and the mean over objects.", "",
              "| mesh | size | method | objects | triangles | ms | worst object p99 | mean object p99 |", "|---|---|---|---|---|---|---|---|"]
    for r in mr:
        lines.append(f"| {r['case']} | {r['size']} | {r['method']} | {r['objects']} | {r['triangles']} | {num(r,'ms'):.2f} | {num(r,'worst_object_p99'):.0f} | {num(r,'mean_object_p99'):.1f} |")
    ma = rows("meshes_auto.csv")
    if ma:
        within = sum(int(r["within"]) for r in ma)
        lines += ["", f"`--method auto` on these meshes, E in {{2, 4, 8, 16}}: {within} of {len(ma)} object cases within E "
                  f"({100*within/len(ma):.1f}%); auto's total ms over the cheapest single method within E: "
                  f"{summary['meshes']['auto_ms']:.2f} / {summary['meshes']['cheapest_ms']:.2f} ms "
                  f"({summary['meshes']['auto_ms']/max(summary['meshes']['cheapest_ms'],1e-9):.3f})."]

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
lines += ["", "## The automatic choice on held-out scenes", "",
          f"Held-out scenes: {summary['heldout_scenes']} (seed {summary['heldout_seed']}); E in 2..16. A case counts where some "
          "swept configuration meets the figures asked; the time ratio is auto's ms over the cheapest such configuration, "
          "timed in alternation.", "",
          "| outline tolerance | cases | infeasible | interior p99 <= E | outline <= tolerance | both | within 15% of the cheapest | total time ratio | median | worst | between the rungs |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
for name in ("auto", "auto_outline"):
    a = summary[name]
    n = max(a["cases"], 1)
    tol = "ignored" if a["outline_tolerance"] is None else f"{a['outline_tolerance']:g} px"
    lines.append(f"| {tol} | {a['cases']} | {a['infeasible']} | {a['within_tolerance']} ({100*a['within_tolerance']/n:.1f}%) | "
                 f"{a['within_outline']} ({100*a['within_outline']/n:.1f}%) | {a['within_both']} ({100*a['within_both']/n:.1f}%) | "
                 f"{a['within_15_percent']} ({100*a['within_15_percent']/n:.1f}%) | {a['total_time_ratio']:.2f} | "
                 f"{a['median_time_ratio']:.2f} | {a['max_time_ratio']:.2f} | {a['off_grid']} |")
lines.append("")
with open(os.path.join(out, "TABLES.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print(f"study_charts: wrote charts and TABLES.md in {out}")

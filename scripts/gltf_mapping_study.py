#!/usr/bin/python3
"""Study of the glTF metallic-roughness -> Blinn-Phong mapping (docs/GLTF.md, "Materials").

A dev-time tool, not a test dependency: it needs Debian's python3-numpy and python3-matplotlib
(the same as scripts/study_charts.py) and nothing of the build.

It shades the MetalRoughSpheresNoTextures grid (7 x 7 spheres, metallic 0, 1/6 .. 1 across,
roughness 0, 1/6 .. 1 down, the file's gray and gold base colours, read from the .glb) the way
Facet shows a glTF file without lights: a headlight (a directional light attached to the camera,
from normalize(0.3, 0.5, 1) in eye space, I_d = I_s = 1, I_a = 0) and a global ambient A = 0.1.
Each sphere is a unit sphere seen by an orthographic camera (V = +Z everywhere), so every sphere
shows the whole range of N.V and N.H. All values are linear radiance.

Reference: the glTF 2.0 BRDF (spec Appendix B)
    f = (1 - F) (1 - m) base / pi + F D V
    F = F0 + (1 - F0) (1 - V.H)^5,  F0 = mix(0.04, base, m)
    D = GGX / Trowbridge-Reitz with alpha = roughness^2
    V = height-correlated Smith-GGX visibility.
Normalisation: a light of intensity I gives L_out = pi f (N.L) I, so a white Lambertian surface
(f = 1/pi) gives N.L I, the lecture's diffuse term (the light's irradiance at normal incidence is
pi I). Ambient: the uniform ambient radiance A is integrated against the same BRDF; only N.V
matters, so per roughness the script tabulates over N.V (64 values, Hammersley quadrature with
4096 points, exact for the roughness-0 mirror):
    diffuse part   (1 - m) base (1 - F0) * E[1 - Fc(V.H)]     (L cosine-distributed)
    specular part  F0 * E_a + E_b,  E_a = E[(1 - Fc) w], E_b = E[Fc w]   (H GGX-distributed,
                   w = 4 V (N.L)(V.H)/(N.H): the split-sum directional albedo)
with Fc = (1 - V.H)^5. At roughness 0 the direct highlight is a delta: it has no value at any
pixel centre but carries energy pi F(V.H) I / 4 (a mirror sphere maps projected area to
directions at dw/dA = 4); the energy figures include it, the images put it into the pixel that
holds it.

Candidates (Facet's equation, docs/SHADING_MODEL.md, with per-fragment k_a, k_d, k_s, beta):
    A  today's: k_d = base (1-m), k_a = k_d, k_s = F0, beta = 2/alpha^2 - 2 (cap 8192)
    B  A with the specular term times (beta + 8) / 8
    C  B with k_a = k_d + k_s
    D  k_d = base (1-m) (1 - F0) (glTF's 1 - F on the diffuse term), the specular term times
       (beta + 2) / 8 (the peak and the energy of the GGX lobe), k_a = k_d + k_s
    E  D with k_a = k_d + E_spec(N.V), E_spec the split-sum directional albedo of the GGX lobe
       in a 4-constant fit (e_spec_fit), evaluated per fragment from k_s, roughness and N.V
Per sphere it reports, over the visible disc: mean absolute and max error (per channel, before
and after clamping to [0, 1] as the renderer does), and the energy ratio candidate / reference
(integral of the radiance over the projected disc, RGB summed; before and after clamping).

Usage:
    scripts/gltf_mapping_study.py [--model FILE.glb] [--out docs/images] [--light X,Y,Z]
                                  [--table gray|gold] [--res 192]
writes OUT/gltf_mapping_grid.png and OUT/gltf_mapping_error.png and prints the tables
(Markdown) that docs/GLTF.md quotes.
"""
import argparse
import json
import math
import os
import struct
import sys

import numpy as np

PI = math.pi
CAP = 8192.0  # kGltfMaxShininess
AMBIENT = 0.1  # the global ambient loadGltf adds with the headlight
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_MODEL = os.path.join(
    HERE, "..", "..", "shared", "assets", "gltf", "sample-models",
    "MetalRoughSpheresNoTextures", "MetalRoughSpheresNoTextures.glb")


# ---------------------------------------------------------------------------------------------
# The grid, from the file


def load_grid(path):
    """{set name: (base rgb, sorted metallic values, sorted roughness values)} from the .glb."""
    with open(path, "rb") as f:
        data = f.read()
    magic, _, _ = struct.unpack("<III", data[:12])
    if magic != 0x46546C67:
        raise SystemExit(f"{path}: not a .glb")
    length, kind = struct.unpack("<II", data[12:20])
    doc = json.loads(data[20:20 + length])
    nodes, meshes, mats = doc["nodes"], doc["meshes"], doc["materials"]

    def materials_under(i):
        out = []
        n = nodes[i]
        if "mesh" in n:
            out += [p["material"] for p in meshes[n["mesh"]]["primitives"] if "material" in p]
        for c in n.get("children", []):
            out += materials_under(c)
        return out

    sets = {}
    for root in doc["scenes"][doc.get("scene", 0)]["nodes"]:
        ms = materials_under(root)
        if len(ms) < 4:
            continue  # the labels
        name = nodes[root].get("name", f"node{root}").split()[0].lower()
        name = {"golden": "gold"}.get(name, name)
        pbr = [mats[k].get("pbrMetallicRoughness", {}) for k in ms]
        base = np.array(pbr[0].get("baseColorFactor", [1, 1, 1, 1])[:3])
        metal = sorted({round(p.get("metallicFactor", 1.0), 6) for p in pbr})
        rough = sorted({round(p.get("roughnessFactor", 1.0), 6) for p in pbr})
        sets[name] = (base, metal, rough)
    return sets


def builtin_grid():
    steps = [i / 6 for i in range(7)]
    return {"gray": (np.array([0.603827] * 3), steps, steps),
            "gold": (np.array([0.603827, 0.439657, 0.012286]), steps, steps)}


# ---------------------------------------------------------------------------------------------
# The reference: glTF's BRDF


def fc(x):
    return np.clip(1.0 - x, 0.0, 1.0) ** 5


def ggx_d(nh, alpha):
    a2 = alpha * alpha
    d = nh * nh * (a2 - 1.0) + 1.0
    return a2 / (PI * d * d)


def smith_v(nl, nv, alpha):
    a2 = alpha * alpha
    den = nl * np.sqrt(nv * nv * (1 - a2) + a2) + nv * np.sqrt(nl * nl * (1 - a2) + a2)
    return np.where(den > 0, 0.5 / np.maximum(den, 1e-30), 0.0)


def hammersley(n):
    i = np.arange(n, dtype=np.uint32)
    b = i.copy()
    b = ((b << 16) | (b >> 16)) & 0xFFFFFFFF
    b = ((b & 0x55555555) << 1) | ((b & 0xAAAAAAAA) >> 1)
    b = ((b & 0x33333333) << 2) | ((b & 0xCCCCCCCC) >> 2)
    b = ((b & 0x0F0F0F0F) << 4) | ((b & 0xF0F0F0F0) >> 4)
    b = ((b & 0x00FF00FF) << 8) | ((b & 0xFF00FF00) >> 8)
    return (i + 0.5) / n, b.astype(np.float64) / 2.0 ** 32


class AmbientTable:
    """The reference's response to uniform ambient radiance, tabulated over N.V per alpha."""

    MU = np.linspace(0.0, 1.0, 65)[1:]  # N.V

    def __init__(self, n=4096):
        self.u1, self.u2 = hammersley(n)
        self.cache = {}

    def _tab(self, alpha):
        key = round(alpha, 9)
        if key in self.cache:
            return self.cache[key]
        mu = self.MU[:, None]
        v = np.concatenate([np.sqrt(1 - mu * mu), np.zeros_like(mu), mu], axis=-1)  # N = +Z
        v = v[:, None, :]
        phi = 2 * PI * self.u2
        # GGX-distributed H (alpha floored: alpha 0 is the mirror, H = N)
        a = max(alpha, 1e-5)
        cos_t = np.sqrt((1 - self.u1) / (1 + (a * a - 1) * self.u1))
        sin_t = np.sqrt(1 - cos_t * cos_t)
        h = np.stack([sin_t * np.cos(phi), sin_t * np.sin(phi), cos_t], axis=-1)[None]
        vh = np.sum(v * h, -1)
        l = 2 * vh[..., None] * h - v
        nl, nh, nv = l[..., 2], h[..., 2], v[..., 2]
        ok = (nl > 0) & (vh > 0)
        w = np.where(ok, 4 * smith_v(np.maximum(nl, 0), nv, a) * nl * vh / nh, 0.0)
        e_a = np.mean((1 - fc(vh)) * w, 1)
        e_b = np.mean(fc(vh) * w, 1)
        # cosine-distributed L for the diffuse part's 1 - Fc(V.H)
        r = np.sqrt(self.u1)
        lc = np.stack([r * np.cos(phi), r * np.sin(phi), np.sqrt(1 - self.u1)], -1)[None]
        hc = lc + v
        hc /= np.linalg.norm(hc, axis=-1, keepdims=True)
        e_d = np.mean(1 - fc(np.sum(v * hc, -1)), 1)
        self.cache[key] = (e_a, e_b, e_d)
        return self.cache[key]

    def __call__(self, nv, alpha):
        e_a, e_b, e_d = self._tab(alpha)
        x = np.clip(nv, self.MU[0], 1.0)
        return (np.interp(x, self.MU, e_a), np.interp(x, self.MU, e_b),
                np.interp(x, self.MU, e_d))


AMB = AmbientTable()


def reference(n, l, v, base, m, r, with_lobe=True, with_smooth=True):
    """Linear radiance (..., 3) of glTF's BRDF under the headlight and the ambient."""
    alpha = r * r
    f0 = 0.04 * (1 - m) + base * m
    cdiff = base * (1 - m)
    nl = np.sum(n * l, -1)[..., None]
    nv = np.sum(n * v, -1)[..., None]
    h = (l + v) / np.linalg.norm(l + v)
    nh = np.sum(n * h, -1)[..., None]
    vh = float(np.dot(v, h))
    fr = f0 + (1 - f0) * fc(vh)
    out = np.zeros(n.shape[:-1] + (3,))
    lit = nl > 0
    if with_smooth:
        out += np.where(lit, (1 - fr) * cdiff * nl, 0.0)
        e_a, e_b, e_d = AMB(nv[..., 0], alpha)
        out += AMBIENT * (cdiff * (1 - f0) * e_d[..., None] + f0 * e_a[..., None]
                          + e_b[..., None])
    if with_lobe and alpha > 0:
        spec = PI * ggx_d(nh, alpha) * smith_v(np.maximum(nl, 0), np.maximum(nv, 0), alpha) * nl
        out += np.where(lit, fr * spec, 0.0)
    return out


def delta_energy(l, v, base, m):
    """Energy of the roughness-0 highlight, pi F(V.H) I / 4 per channel."""
    h = (l + v) / np.linalg.norm(l + v)
    f0 = 0.04 * (1 - m) + base * m
    return PI * (f0 + (1 - f0) * fc(float(np.dot(v, h)))) / 4


# ---------------------------------------------------------------------------------------------
# Candidates: Facet's equation with per-fragment k_a, k_d, k_s, beta


def shininess(r):
    """facet::shininessFromRoughness."""
    a2 = (r * r) ** 2
    if a2 <= 2.0 / (CAP + 2.0):
        return CAP
    return max(2.0 / a2 - 2.0, 0.0)


# E_spec(mu, r) = F0 * E1 + (1 - F0) * Fr, fitted (least squares, weighted by the disc's
# area, mu) to the tabulated split-sum albedo of the height-correlated GGX lobe (AmbientTable):
#   E1 = 1 - 0.72 r^2.3 mu^0.31          the lobe's directional albedo for F0 = 1
#   Fr = (1 - mu)^5 (1 - r)^1.5          its Fresnel rim (the part that F0 does not scale)
E_FIT = (0.72, 2.3, 0.31, 1.5)


def e_spec_fit(f0, r, nv):
    """The per-fragment ambient reflectance of the specular lobe (the chosen mapping's)."""
    c, p, q, t = E_FIT
    nv = np.clip(nv, 0.0, 1.0)[..., None]
    e1 = 1.0 - c * r ** p * nv ** q
    fr = (1.0 - nv) ** 5 * (1.0 - r) ** t
    return f0 * e1 + (1.0 - f0) * fr


def e_spec_table(f0, r, nv):
    """The same from the numeric table (what the fit replaces)."""
    e_a, e_b, _ = AMB(nv, r * r)
    return f0 * e_a[..., None] + e_b[..., None]


def blinn(n, l, v, base, m, r, cand, with_lobe=True, with_smooth=True):
    ks = 0.04 * (1 - m) + base * m
    kd = base * (1 - m) * ((1 - ks) if cand in ("D", "E") else 1.0)
    beta = shininess(r)
    nl = np.sum(n * l, -1)[..., None]
    nv = np.clip(np.sum(n * v, -1), 0, 1)
    h = (l + v) / np.linalg.norm(l + v)
    nh = np.clip(np.sum(n * h, -1), 0, 1)[..., None]
    norm = {"A": 1.0, "B": (beta + 8) / 8, "C": (beta + 8) / 8,
            "D": (beta + 2) / 8, "E": (beta + 2) / 8}[cand]
    if cand in ("A", "B"):
        ka = kd + 0 * nv[..., None]
    elif cand in ("C", "D"):
        ka = kd + ks + 0 * nv[..., None]
    else:
        ka = kd + e_spec_fit(ks, r, nv)
    out = np.zeros(n.shape[:-1] + (3,))
    if with_smooth:
        out += AMBIENT * ka + np.maximum(nl, 0) * kd
    if with_lobe:
        out += np.where(nl > 0, nh ** beta * ks * norm, 0.0)
    return out


CANDIDATES = ["A", "B", "C", "D", "E"]
CHOSEN = "E"
LABELS = {
    "ref": "glTF reference",
    "A": "A: today",
    "B": "B: spec x (beta+8)/8",
    "C": "C: B + k_a = k_d + k_s",
    "D": "D: k_d(1-F0), spec x (beta+2)/8,\nk_a = k_d + k_s",
    "E": "E: D with k_a = k_d + E_spec(N.V)",
}


def radiance(kind, n, l, v, base, m, r, **kw):
    if kind == "ref":
        return reference(n, l, v, base, m, r, **kw)
    return blinn(n, l, v, base, m, r, kind, **kw)


# ---------------------------------------------------------------------------------------------
# Images and integrals


def disc(res):
    c = (np.arange(res) + 0.5) / res * 2 - 1
    x, y = np.meshgrid(c, -c)  # row 0 at the top (+Y)
    inside = x * x + y * y < 1
    z = np.sqrt(np.clip(1 - x * x - y * y, 0, 1))
    return np.stack([x, y, z], -1), inside


def image(kind, l, v, base, m, r, res):
    n, inside = disc(res)
    img = radiance(kind, n, l, v, base, m, r)
    if kind == "ref" and r == 0:
        # the mirror highlight, box-filtered into the pixel that holds it
        h = (l + v) / np.linalg.norm(l + v)
        col = int((h[0] + 1) / 2 * res)
        row = int((1 - h[1]) / 2 * res)
        img[row, col] += delta_energy(l, v, base, m) / (2.0 / res) ** 2
    img[~inside] = 0
    return img, inside


class Quadrature:
    """Nodes over the sphere of normals in polar coordinates around H, dense near H (any lobe
    width down to about 1e-4 rad); weights are dOmega * max(N.V, 0), so sum(L w) is the integral
    of L over the projected disc."""

    def __init__(self, l, v, n_theta=2400, n_phi=360, k=11.0):
        h = (l + v) / np.linalg.norm(l + v)
        t = np.cross(h, [0.0, 1.0, 0.0])
        t /= np.linalg.norm(t)
        b = np.cross(h, t)
        edges = PI * np.expm1(k * np.linspace(0, 1, n_theta + 1)) / np.expm1(k)
        th = 0.5 * (edges[1:] + edges[:-1])
        dth = np.diff(edges)
        ph = (np.arange(n_phi) + 0.5) / n_phi * 2 * PI
        th, ph = np.meshgrid(th, ph, indexing="ij")
        n = (np.cos(th)[..., None] * h + np.sin(th)[..., None]
             * (np.cos(ph)[..., None] * t + np.sin(ph)[..., None] * b))
        nv = np.sum(n * v, -1)
        w = np.sin(th) * dth[:, None] * (2 * PI / n_phi) * np.maximum(nv, 0)
        keep = w > 0
        self.n, self.w = n[keep], w[keep]


def energies(kind, q, l, v, base, m, r):
    """(unclamped, clamped) integral over the disc, RGB summed."""
    rad = radiance(kind, q.n, l, v, base, m, r)
    e = float(np.sum(rad * q.w[:, None]))
    ec = float(np.sum(np.clip(rad, 0, 1) * q.w[:, None]))
    if kind == "ref" and r == 0:
        e += float(np.sum(delta_energy(l, v, base, m)))  # a point: nothing survives clamping
    return e, ec


def study(sets, l, v, res):
    q = Quadrature(l, v)
    results = {}
    for name, (base, metal, rough) in sets.items():
        for ri, r in enumerate(rough):
            for mi, m in enumerate(metal):
                ref, inside = image("ref", l, v, base, m, r, res)
                e_ref, ec_ref = energies("ref", q, l, v, base, m, r)
                row = {"ref": ref}
                for c in CANDIDATES:
                    img, _ = image(c, l, v, base, m, r, res)
                    e, ec = energies(c, q, l, v, base, m, r)
                    d = np.abs(img - ref)[inside]
                    dc = np.abs(np.clip(img, 0, 1) - np.clip(ref, 0, 1))[inside]
                    row[c] = {"img": img, "mae": d.mean(), "max": d.max(),
                              "mae_c": dc.mean(), "max_c": dc.max(),
                              "energy": e / e_ref, "energy_c": ec / ec_ref}
                results[(name, ri, mi)] = row
    return results


# ---------------------------------------------------------------------------------------------
# Output


def srgb(x):
    x = np.clip(x, 0, 1)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)


def save_png(fig, path, dpi):
    """Saves a figure as a 256-colour PNG (the charts stay well under 300 KB)."""
    import io

    from PIL import Image

    buf = io.BytesIO()
    fig.savefig(buf, dpi=dpi, format="png")
    img = Image.open(io.BytesIO(buf.getvalue())).convert("RGB")
    img.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(
        path, optimize=True)


def grid_chart(sets, results, path, res_small):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kinds = ["ref"] + CANDIDATES
    names = list(sets)
    fig, axes = plt.subplots(len(names), len(kinds), figsize=(2.3 * len(kinds), 2.55 * len(names)),
                             squeeze=False)
    for si, name in enumerate(names):
        base, metal, rough = sets[name]
        for ki, kind in enumerate(kinds):
            tiles = []
            for ri in range(len(rough)):
                row = []
                for mi in range(len(metal)):
                    cell = results[(name, ri, mi)][kind]
                    img = cell if kind == "ref" else cell["img"]
                    # box-filter down to the chart's size (keeps the highlights' energy)
                    f = img.shape[0] // res_small
                    img = img[:f * res_small, :f * res_small]
                    img = np.clip(img, 0, 1).reshape(res_small, f, res_small, f, 3).mean((1, 3))
                    row.append(srgb(img))
                tiles.append(np.concatenate(row, 1))
            ax = axes[si][ki]
            ax.imshow(np.concatenate(tiles, 0), interpolation="nearest")
            ax.set_xticks([]), ax.set_yticks([])
            if si == 0:
                ax.set_title(LABELS[kind], fontsize=7)
            if ki == 0:
                ax.set_ylabel(f"{name}: roughness 0 (top) .. 1", fontsize=7)
            if si == len(names) - 1:
                ax.set_xlabel("metallic 0 (left) .. 1", fontsize=7)
    fig.suptitle("MetalRoughSpheres under Facet's headlight + ambient 0.1 (sRGB)", fontsize=9)
    fig.tight_layout()
    save_png(fig, path, 110)
    plt.close(fig)


def error_chart(sets, results, name, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    base, metal, rough = sets[name]
    fig, axes = plt.subplots(2, len(CANDIDATES), figsize=(3.0 * len(CANDIDATES), 5.6),
                             sharex=True, sharey="row")
    cmap = plt.get_cmap("viridis")
    for ci, c in enumerate(CANDIDATES):
        for mi, m in enumerate(metal):
            col = cmap(mi / max(len(metal) - 1, 1))
            e = [results[(name, ri, mi)][c]["energy"] for ri in range(len(rough))]
            err = [results[(name, ri, mi)][c]["mae_c"] for ri in range(len(rough))]
            axes[0][ci].plot(rough, e, "o-", color=col, ms=3, lw=1, label=f"m={m:.2f}")
            axes[1][ci].plot(rough, err, "o-", color=col, ms=3, lw=1)
        axes[0][ci].axhline(1.0, color="k", lw=0.6, ls=":")
        axes[0][ci].set_yscale("log")
        axes[0][ci].set_ylim(4e-4, 6)
        axes[0][ci].set_title(LABELS[c], fontsize=8)
        axes[1][ci].set_xlabel("roughness", fontsize=8)
        for a in (axes[0][ci], axes[1][ci]):
            a.tick_params(labelsize=7)
            a.grid(alpha=0.3)
    axes[0][0].set_ylabel("energy ratio cand / ref (unclamped)", fontsize=8)
    axes[1][0].set_ylabel("mean |error| after clamping (linear)", fontsize=8)
    axes[0][0].legend(fontsize=6, loc="best")
    fig.suptitle(f"{name} spheres: energy ratio and mean error against roughness", fontsize=9)
    fig.tight_layout()
    save_png(fig, path, 90)
    plt.close(fig)


def tables(sets, results, name, cands):
    base, metal, rough = sets[name]
    out = []
    for key, title in (("energy", "energy ratio candidate / reference (unclamped)"),
                       ("mae_c", "mean |error| over the disc after clamping (linear)")):
        out.append(f"{name}, {title}, cells {' / '.join(cands)}:\n")
        out.append("| roughness \\ metallic | " + " | ".join(f"{m:.2f}" for m in metal) + " |")
        out.append("| --- |" + " --- |" * len(metal))
        for ri, r in enumerate(rough):
            cells = []
            for mi in range(len(metal)):
                v = [results[(name, ri, mi)][c][key] for c in cands]
                fmt = "{:.2f}" if key == "energy" else "{:.3f}"
                cells.append(" / ".join(fmt.format(x) for x in v))
            out.append(f"| {r:.2f} | " + " | ".join(cells) + " |")
        out.append("")
    return "\n".join(out)


def fit_report():
    """How far e_spec_fit is from the numeric table, for three F0."""
    rs = np.linspace(0, 1, 11)
    mu = AmbientTable.MU
    out = []
    for f0 in (0.04, 0.6, 1.0):
        f = np.array([f0])
        d = np.array([e_spec_fit(f, r, mu)[:, 0] - e_spec_table(f, r, mu)[:, 0] for r in rs])
        w = mu / mu.sum()
        out.append(f"E_spec fit - table, F0 = {f0}: max |d| {np.abs(d).max():.3f}, "
                   f"disc-weighted mean |d| {np.mean(np.sum(np.abs(d) * w, 1)):.4f}")
    return "\n".join(out)


def summary(results):
    out = ["| candidate | mean abs error, clamped | max abs error, clamped "
           "| mean abs error, unclamped | energy ratio: median, min..max "
           "| clamped: median, min..max |",
           "| --- | --- | --- | --- | --- | --- |"]
    for c in CANDIDATES:
        rows = [row[c] for row in results.values()]
        e = np.array([x["energy"] for x in rows])
        ec = np.array([x["energy_c"] for x in rows])
        out.append(
            f"| {LABELS[c].replace(chr(10), ' ')} | {np.mean([x['mae_c'] for x in rows]):.4f} "
            f"| {np.max([x['max_c'] for x in rows]):.3f} "
            f"| {np.mean([x['mae'] for x in rows]):.4f} "
            f"| {np.median(e):.2f}, {e.min():.2f}..{e.max():.2f} "
            f"| {np.median(ec):.2f}, {ec.min():.2f}..{ec.max():.2f} |")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--model", default=DEFAULT_MODEL)
    ap.add_argument("--out", default=os.path.join(HERE, "..", "docs", "images"))
    ap.add_argument("--light", default="0.3,0.5,1", help="headlight direction in eye space")
    ap.add_argument("--table", default="gray", help="which sphere set the tables show")
    ap.add_argument("--res", type=int, default=192, help="pixels across one sphere")
    ap.add_argument("--no-charts", action="store_true")
    args = ap.parse_args()

    if os.path.exists(args.model):
        sets = load_grid(args.model)
    else:
        print(f"warning: {args.model} not found; using the sample's grid built in",
              file=sys.stderr)
        sets = builtin_grid()
    l = np.array([float(x) for x in args.light.split(",")])
    l /= np.linalg.norm(l)
    v = np.array([0.0, 0.0, 1.0])
    results = study(sets, l, v, args.res)

    print(fit_report())
    print()
    print(summary(results))
    print()
    print(tables(sets, results, args.table, ["A", CHOSEN]))
    if not args.no_charts:
        os.makedirs(args.out, exist_ok=True)
        grid_chart(sets, results, os.path.join(args.out, "gltf_mapping_grid.png"),
                   res_small=args.res // 6)
        error_chart(sets, results, args.table, os.path.join(args.out, "gltf_mapping_error.png"))


if __name__ == "__main__":
    main()

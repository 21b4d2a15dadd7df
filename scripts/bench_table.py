#!/usr/bin/env python3
"""Summarises a benchmark JSON-lines file: medians over rounds and Facet/peer ratios. A Facet row
is matched with the peer's row of the same method (without a "-nocull" or "-pull" suffix), size
and triangle count, measured in the same rounds."""
import json, statistics, sys
from collections import defaultdict

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
values = defaultdict(lambda: defaultdict(list))
for row in rows:
    key = (row["renderer"], row["method"], row["size"], row.get("triangles", 4096))
    for field in ("draw_ms", "draw_readback_ms", "first_frame_ms", "pipeline_ms"):
        if field in row:
            values[key][field].append(row[field])
med = {k: {f: statistics.median(v) for f, v in d.items()} for k, d in values.items()}
print("| method | size | triangles | Facet draw ms | peer draw ms | ratio | Facet draw+readback ms | peer draw+readback ms | ratio | Facet first frame ms (pipeline ms) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for (renderer, method, size, tris), m in sorted(med.items(), key=lambda kv: (kv[0][1], kv[0][3], kv[0][2])):
    if renderer != "facet":
        continue
    peer = med.get(("peer", method.split("-")[0], size, tris))
    def ratio(field):
        return f"{m[field] / peer[field]:.2f}" if peer else "n/a"
    pd = f"{peer['draw_ms']:.2f}" if peer else "n/a"
    pf = f"{peer['draw_readback_ms']:.2f}" if peer else "n/a"
    print(f"| {method} | {size} | {tris} | {m['draw_ms']:.2f} | {pd} | {ratio('draw_ms')} | {m['draw_readback_ms']:.2f} | {pf} | {ratio('draw_readback_ms')} | {m['first_frame_ms']:.1f} ({m['pipeline_ms']:.1f}) |")
print(f"\n{len(rows)} rows, medians over {max(r.get('round', 1) for r in rows)} rounds")

#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Runs `facet` over a glTF validation corpus and compares its verdicts with the validator's.

The corpus is a folder laid out as the Khronos glTF-Validator's test/ folder: every case is a
`.gltf` or `.glb` file with the validator's expected report beside it (`CASE.gltf.report.json`,
the validator's JSON report: `issues.numErrors` and `issues.messages[]` with `code`, `severity`
(0 error, 1 warning, 2 info, 3 hint) and `pointer`). A case without a report is not run; a case
whose external buffers or images (relative URIs) are missing is counted as incomplete, not run.

Each case is rendered once as it is (`facet CASE -o OUT -s 64x64`, one at a time, under a
timeout) and classified by Facet's outcome:

    refused          exit status 2 with `facet: error: ...`
    refused-empty    refused only because the scene has no triangles to draw: none of the
                     file's own errors was reported
    refused-nodata   refused because a buffer that a buffer view uses has no uri (the
                     validator's cases leave the data out; Facet reads no such buffer in a .gltf)
    noted            drawn, with `facet: note: ...` lines
    silent           drawn without a note (the note that a headlight was added, for a file
                     without lights, is no note about the file)
    crash / timeout  anything else (a signal, another status, a sanitizer report): a defect;
                     a timed-out run is tried once more before it counts

Most validator cases hold meshes that no node uses, or no mesh at all, so that as they are they
are refused as empty whatever their errors. With --adopt each case is also run a second time
with its unused meshes placed on new root nodes (and, when it has no mesh, with one extra
triangle of its own buffer), so that Facet reads what the validator read; the copy is written
beside the case (relative URIs keep working) and removed afterwards. The adopted run's verdict
counts only for a case that as written was refused as empty (what it adds can make a dangling
index resolve); where the added triangle fills the very array the validator calls empty, the
adopted verdict says nothing about that rule.

    scripts/gltf_corpus_probe.py CORPUS --facet build/rel/apps/facet/facet --adopt \\
        --tsv results.tsv --summary summary.md

Writes one row per case (TSV) and prints the totals: invalid files drawn without a word,
valid files refused, both per validator error code.
"""
import argparse
import base64
import collections
import csv
import json
import os
import pathlib
import struct
import subprocess
import sys
import tempfile

EMPTY_SCENE = "no triangles to draw"
HEADLIGHT = "the file has no lights: a headlight"
NO_URI = "].uri = (missing): a buffer needs a uri"


def read_report(path):
    report = json.loads(path.read_text(encoding="utf-8"))
    issues = report.get("issues", {})
    errors, warnings = [], []
    for message in issues.get("messages", []):
        (errors if message.get("severity") == 0 else
         warnings if message.get("severity") == 1 else []).append(message.get("code", "?"))
    count = issues.get("numErrors", len(errors))
    return count, sorted(set(errors)), sorted(set(warnings))


def load_json(case):
    data = case.read_bytes()
    if case.suffix == ".glb":
        if len(data) < 20 or data[:4] != b"glTF":
            return None
        length, kind = struct.unpack_from("<II", data, 12)
        if kind != 0x4E4F534A:
            return None
        data = data[20:20 + length]
    try:
        return json.loads(data.decode("utf-8-sig"))
    except (UnicodeDecodeError, ValueError, RecursionError):
        return None


def missing_resources(case, document):
    """Relative buffer and image URIs of the case that are not in the corpus."""
    if not isinstance(document, dict):
        return []
    missing = []
    for key in ("buffers", "images"):
        entries = document.get(key)
        if not isinstance(entries, list):
            continue
        for entry in entries:
            uri = entry.get("uri") if isinstance(entry, dict) else None
            if not isinstance(uri, str) or not uri or uri.startswith("data:") or ":" in uri:
                continue
            from urllib.parse import unquote
            target = case.parent / unquote(uri)
            if not target.exists():
                missing.append(uri)
    return missing


def adopted(document):
    """The document with every mesh that no node uses on a new root node of the drawn scene,
    or one extra triangle when it has no mesh; None when there is nothing to change."""
    if not isinstance(document, dict):
        return None
    doc = json.loads(json.dumps(document))
    meshes = doc.get("meshes") if isinstance(doc.get("meshes"), list) else []
    nodes = doc.get("nodes") if isinstance(doc.get("nodes"), list) else []
    if "nodes" in doc and not isinstance(doc["nodes"], list):
        return None
    used = {n.get("mesh") for n in nodes if isinstance(n, dict)}
    new_meshes = [i for i in range(len(meshes)) if i not in used]
    if not meshes:
        positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
        for key in ("buffers", "bufferViews", "accessors"):
            if key in doc and not isinstance(doc[key], list):
                return None
        doc.setdefault("buffers", []).append({
            "byteLength": len(positions),
            "uri": "data:application/octet-stream;base64," + base64.b64encode(positions).decode()})
        doc.setdefault("bufferViews", []).append(
            {"buffer": len(doc["buffers"]) - 1, "byteLength": len(positions)})
        doc.setdefault("accessors", []).append({
            "bufferView": len(doc["bufferViews"]) - 1, "componentType": 5126, "count": 3,
            "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]})
        doc["meshes"] = [{"primitives": [{"attributes": {"POSITION": len(doc["accessors"]) - 1}}]}]
        new_meshes = [0]
    if not new_meshes:
        return None
    doc["nodes"] = nodes
    first = len(nodes)
    for mesh in new_meshes:
        nodes.append({"mesh": mesh})
    scenes = doc.get("scenes")
    if isinstance(scenes, list) and scenes:
        chosen = doc.get("scene", 0)
        if not isinstance(chosen, int) or not 0 <= chosen < len(scenes) or \
                not isinstance(scenes[chosen], dict):
            return None
        scenes[chosen].setdefault("nodes", [])
        if not isinstance(scenes[chosen]["nodes"], list):
            return None
        scenes[chosen]["nodes"].extend(range(first, len(nodes)))
    return doc


def write_like(case, document, path):
    text = json.dumps(document).encode()
    if case.suffix != ".glb":
        # A byte order mark (which glTF forbids) stays, so that the copy keeps that error too.
        bom = b"\xef\xbb\xbf" if case.read_bytes().startswith(b"\xef\xbb\xbf") else b""
        path.write_bytes(bom + text)
        return
    data = case.read_bytes()
    length = struct.unpack_from("<I", data, 12)[0]
    rest = data[20 + length:]
    text += b" " * (-len(text) % 4)
    body = struct.pack("<II", len(text), 0x4E4F534A) + text + rest
    path.write_bytes(b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body)


def run(facet, case, timeout, size, image, retries=1):
    """Facet's outcome on CASE; a run that times out is tried again (a loaded machine)."""
    for _ in range(retries):
        result = run_once(facet, case, timeout, size, image)
        if result[0] != "timeout":
            return result
    return run_once(facet, case, timeout, size, image)


def run_once(facet, case, timeout, size, image):
    command = ["nice", "-n", "19", str(facet), str(case), "-o", str(image), "-s", size]
    try:
        done = subprocess.run(command, capture_output=True, text=True, errors="replace",
                              timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", None, "", 0
    lines = done.stderr.splitlines()
    errors = [l for l in lines if l.startswith("facet: error:")]
    # The headlight note says what Facet added, nothing about the file.
    notes = [l for l in lines if l.startswith("facet: note:") and HEADLIGHT not in l]
    sanitizer = any("Sanitizer" in l or "runtime error:" in l for l in lines)
    if sanitizer or done.returncode not in (0, 2):
        first = next((l for l in lines if "Sanitizer" in l or "runtime error" in l),
                     lines[-1] if lines else "")
        return "crash", done.returncode, first, len(notes)
    if done.returncode == 2:
        first = errors[0] if errors else (lines[-1] if lines else "")
        first = first.replace(str(case) + ": ", "")
        kind = ("refused-empty" if EMPTY_SCENE in first else
                "refused-nodata" if NO_URI in first else "refused")
        return kind, 2, first, len(notes)
    if notes:
        return "noted", 0, notes[0].replace(str(case) + ": ", ""), len(notes)
    return "silent", 0, "", 0


def clean(text):
    return text.replace("\t", " ").replace("\n", " ")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("corpus", type=pathlib.Path)
    parser.add_argument("--facet", type=pathlib.Path, default=pathlib.Path("facet"))
    parser.add_argument("--timeout", type=float, default=30)
    parser.add_argument("--size", default="64x64")
    parser.add_argument("--adopt", action="store_true",
                        help="also run each case with its unused meshes on nodes")
    parser.add_argument("--tsv", type=pathlib.Path, help="per-case table")
    parser.add_argument("--summary", type=pathlib.Path, help="totals as Markdown")
    parser.add_argument("--from-tsv", type=pathlib.Path,
                        help="summarise an earlier run's per-case table instead of running")
    args = parser.parse_args()

    if args.from_tsv:
        with args.from_tsv.open(encoding="utf-8") as table:
            rows = list(csv.DictReader(table, delimiter="\t"))
        text = summarise(rows, any(r["adopted_outcome"] for r in rows))
        print(text)
        if args.summary:
            args.summary.write_text(text, encoding="utf-8")
        return 0

    cases = sorted(p for p in args.corpus.rglob("*")
                   if p.suffix in (".gltf", ".glb") and not p.name.startswith(".probe-"))
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        image = pathlib.Path(scratch) / "out.png"
        for case in cases:
            name = str(case.relative_to(args.corpus))
            report = case.with_name(case.name + ".report.json")
            row = {"case": name, "validator": "", "errors": "", "error_codes": "",
                   "warning_codes": "", "status": "run", "outcome": "", "rc": "", "message": "",
                   "notes": "", "adopted_outcome": "", "adopted_message": ""}
            if not report.exists():
                row["status"] = "no-report"
                rows.append(row)
                continue
            count, errors, warnings = read_report(report)
            row.update(validator="invalid" if count > 0 else "valid", errors=str(count),
                       error_codes=",".join(errors), warning_codes=",".join(warnings))
            document = load_json(case)
            missing = missing_resources(case, document)
            if missing:
                row.update(status="incomplete", message="missing: " + " ".join(missing))
                rows.append(row)
                continue
            outcome, rc, first, notes = run(args.facet, case, args.timeout, args.size, image)
            row.update(outcome=outcome, rc="" if rc is None else str(rc), message=clean(first),
                       notes=str(notes))
            if args.adopt:
                changed = adopted(document)
                if changed is not None:
                    copy = case.with_name(".probe-" + case.name)
                    try:
                        write_like(case, changed, copy)
                        outcome, _, first, _ = run(args.facet, copy, args.timeout, args.size,
                                                   image)
                    finally:
                        copy.unlink(missing_ok=True)
                    row.update(adopted_outcome=outcome,
                               adopted_message=clean(first.replace(".probe-" + case.name,
                                                                   case.name)))
                else:
                    row.update(adopted_outcome="same", adopted_message="")
            rows.append(row)
            print(f"{row['outcome']:14} {row['adopted_outcome']:14} {name}", file=sys.stderr)

    if args.tsv:
        with args.tsv.open("w", encoding="utf-8") as out:
            out.write("\t".join(rows[0].keys()) + "\n" if rows else "")
            for row in rows:
                out.write("\t".join(row.values()) + "\n")
    text = summarise(rows, args.adopt)
    print(text)
    if args.summary:
        args.summary.write_text(text, encoding="utf-8")
    return 1 if any(r["outcome"] in ("crash", "timeout") or
                    r["adopted_outcome"] in ("crash", "timeout") for r in rows) else 0


def final(row, adopt):
    """The outcome that counts. The adopted run's only where the file as written was refused as
    empty: the nodes, buffer and accessor it adds can make a dangling index resolve, so a file
    refused by a rule as written must keep that verdict."""
    if adopt and row["outcome"] == "refused-empty" and row["adopted_outcome"] not in ("", "same"):
        return row["adopted_outcome"]
    return row["outcome"]


def summarise(rows, adopt):
    ran = [r for r in rows if r["status"] == "run"]
    lines = ["| | cases |", "| --- | ---: |"]
    status = collections.Counter(r["status"] for r in rows)
    for key in ("run", "incomplete", "no-report"):
        lines.append(f"| {key} | {status.get(key, 0)} |")
    lines.append("")
    for label, use_adopt in (("as written", False), ("meshes adopted", True)):
        if use_adopt and not adopt:
            continue
        table = collections.Counter((r["validator"], final(r, use_adopt)) for r in ran)
        outcomes = ["silent", "noted", "refused", "refused-nodata", "refused-empty", "crash",
                    "timeout"]
        lines.append(f"Outcomes, {label}:")
        lines.append("")
        lines.append("| validator | " + " | ".join(outcomes) + " |")
        lines.append("| --- |" + " ---: |" * len(outcomes))
        for verdict in ("invalid", "valid"):
            lines.append(f"| {verdict} | " +
                         " | ".join(str(table.get((verdict, o), 0)) for o in outcomes) + " |")
        lines.append("")
        per_code = collections.defaultdict(collections.Counter)
        for r in ran:
            if r["validator"] != "invalid":
                continue
            for code in r["error_codes"].split(","):
                per_code[code][final(r, use_adopt)] += 1
        lines.append(f"Invalid cases per validator error code, {label} (a case counts once "
                     "for each of its codes):")
        lines.append("")
        lines.append("| error code | " + " | ".join(outcomes) + " |")
        lines.append("| --- |" + " ---: |" * len(outcomes))
        for code in sorted(per_code):
            lines.append(f"| `{code}` | " +
                         " | ".join(str(per_code[code].get(o, 0)) for o in outcomes) + " |")
        lines.append("")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    sys.exit(main())

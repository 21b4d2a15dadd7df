#!/usr/bin/env python3
"""What llvmpipe's JIT made of Facet's shaders: extracts the machine code that Mesa's disk cache
holds (zstd-compressed ELF objects, one per compiled shader variant) and summarises each
fragment-shader object: instructions, and the loads that gather (vpgatherdd/vgatherdps, or the
scalar-load + vpinsrd sequences that emulate them).

usage: MESA_SHADER_CACHE_DIR=DIR <run one frame>; jit_dump.py DIR [--disassemble OUT_DIR]
Needs zstd and binutils (objdump).
"""
import glob
import os
import re
import subprocess
import sys


def objects(cache_dir):
    for path in sorted(glob.glob(os.path.join(cache_dir, "**", "*"), recursive=True)):
        if not os.path.isfile(path):
            continue
        data = open(path, "rb").read()
        start = data.find(b"\x28\xb5\x2f\xfd")  # zstd frame
        if start < 0:
            continue
        raw = subprocess.run(["zstd", "-d", "-c", "-q"], input=data[start:],
                             capture_output=True).stdout
        elf = raw.find(b"\x7fELF")
        if elf >= 0:
            yield path, raw[elf:]


def main():
    cache_dir = sys.argv[1]
    out_dir = sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "--disassemble" else None
    rows = []
    for path, elf in objects(cache_dir):
        tmp = "/tmp/facet-jit.o"
        open(tmp, "wb").write(elf)
        text = subprocess.run(["objdump", "-d", "--no-show-raw-insn", tmp],
                              capture_output=True, text=True).stdout
        names = re.findall(r"^[0-9a-f]+ <([^>]+)>:", text, re.M)
        if not names or not names[0].startswith("fs_"):
            continue
        lines = [l for l in text.splitlines() if re.match(r"^\s+[0-9a-f]+:\t", l)]
        gathers = sum(1 for l in lines if "gather" in l)
        inserts = sum(1 for l in lines if re.search(r"\tv?pinsrd|\tv?insertps", l))
        rows.append((len(lines), gathers, inserts, names[0], os.path.basename(path)))
        if out_dir:
            os.makedirs(out_dir, exist_ok=True)
            open(os.path.join(out_dir, os.path.basename(path) + ".s"), "w").write(text)
    print("| instructions | gathers | lane inserts | function | cache entry |")
    print("|---|---|---|---|---|")
    for row in sorted(rows, reverse=True):
        print("| %d | %d | %d | %s | %s |" % row)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""PNG's DEFLATE step, zlib against libdeflate at each level, on Facet's own renders.

For each image the rows are filtered once, the way Facet's encoder does by default (adaptive:
per row the cheapest of the five filters by libpng's heuristic), then the same filtered bytes are
compressed by zlib (Python's zlib module) and by libdeflate (libdeflate.so.0 through ctypes),
median of ROUNDS timings. Prints a table of ms per image and bytes, and writes JSON lines.

usage: bench_png.py OUT.jsonl IMAGE.png [IMAGE.png ...]
"""
import ctypes
import ctypes.util
import json
import statistics
import sys
import time
import zlib

import numpy as np
from PIL import Image

ROUNDS = 5


def adaptive_filter(pixels):
    """pixels: H x W x C uint8. Returns the filtered stream (a type byte per row)."""
    h, w, c = pixels.shape
    rows = pixels.reshape(h, w * c).astype(np.int16)
    prior = np.vstack([np.zeros((1, w * c), np.int16), rows[:-1]])
    left = np.hstack([np.zeros((h, c), np.int16), rows[:, :-c]])
    upleft = np.hstack([np.zeros((h, c), np.int16), prior[:, :-c]])
    p = left + prior - upleft
    pa, pb, pc = np.abs(p - left), np.abs(p - prior), np.abs(p - upleft)
    paeth = np.where((pa <= pb) & (pa <= pc), left, np.where(pb <= pc, prior, upleft))
    candidates = [rows, rows - left, rows - prior, rows - (left + prior) // 2, rows - paeth]
    candidates = [(x & 0xFF).astype(np.uint8) for x in candidates]
    costs = [np.where(x < 128, x, 256 - x.astype(np.int32)).sum(axis=1) for x in candidates]
    best = np.argmin(np.vstack(costs), axis=0)
    out = np.empty((h, w * c + 1), np.uint8)
    out[:, 0] = best
    for k in range(5):
        out[best == k, 1:] = candidates[k][best == k]
    return out.tobytes()


def libdeflate():
    lib = ctypes.CDLL(ctypes.util.find_library("deflate") or "libdeflate.so.0")
    lib.libdeflate_alloc_compressor.restype = ctypes.c_void_p
    lib.libdeflate_alloc_compressor.argtypes = [ctypes.c_int]
    lib.libdeflate_zlib_compress_bound.restype = ctypes.c_size_t
    lib.libdeflate_zlib_compress_bound.argtypes = [ctypes.c_void_p, ctypes.c_size_t]
    lib.libdeflate_zlib_compress.restype = ctypes.c_size_t
    lib.libdeflate_zlib_compress.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t,
                                             ctypes.c_void_p, ctypes.c_size_t]
    return lib


def timed(fn):
    times = []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        size = fn()
        times.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(times), size


def main():
    out_path, images = sys.argv[1], sys.argv[2:]
    lib = libdeflate()
    streams = []
    for path in images:
        image = Image.open(path)
        mode = "RGB" if image.mode == "RGB" else "RGBA"
        streams.append(adaptive_filter(np.asarray(image.convert(mode))))
    rows = []
    for codec, levels in (("zlib", range(1, 10)), ("libdeflate", range(1, 13))):
        for level in levels:
            total_ms, total_bytes = 0.0, 0
            for data in streams:
                if codec == "zlib":
                    ms, size = timed(lambda: len(zlib.compress(data, level)))
                else:
                    compressor = lib.libdeflate_alloc_compressor(level)
                    bound = lib.libdeflate_zlib_compress_bound(compressor, len(data))
                    buffer = ctypes.create_string_buffer(bound)
                    ms, size = timed(lambda: lib.libdeflate_zlib_compress(
                        compressor, data, len(data), buffer, bound))
                total_ms += ms
                total_bytes += size
            rows.append({"codec": codec, "level": level, "images": len(streams),
                         "ms_per_image": total_ms / len(streams),
                         "bytes_per_image": total_bytes / len(streams)})
    with open(out_path, "w") as out:
        for row in rows:
            out.write(json.dumps(row) + "\n")
    print("| codec | level | ms per image | KiB per image |")
    print("|---|---|---|---|")
    for row in rows:
        print(f"| {row['codec']} | {row['level']} | {row['ms_per_image']:.2f} | "
              f"{row['bytes_per_image'] / 1024:.1f} |")


if __name__ == "__main__":
    main()

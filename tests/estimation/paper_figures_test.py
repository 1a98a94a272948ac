#!/usr/bin/python3
"""Runs scripts/paper-figures on the benchmark's --quick run into an emptied folder and checks
that Figures 2, 7 and 13 are there, each a PNG whose signature, IHDR chunk (with its CRC) and
image size are valid, and that the CSV series they were drawn from are not empty.

  paper_figures_test.py SCRIPT BENCH OUT_DIR
"""

import os
import shutil
import struct
import subprocess
import sys
import zlib

FIGURES = ("fig2_heading_vs_speed.png", "fig7_road_scan.png", "fig13_path.png")
SERIES = ("heading_by_speed.csv", "track.csv", "gps.csv", "scan_grass.csv", "scan_curb.csv")
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def png_problem(path):
    """None for a valid PNG header, else what is wrong."""
    if not os.path.isfile(path):
        return "missing"
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 33:
        return f"only {len(data)} bytes"
    if data[:8] != PNG_SIGNATURE:
        return "no PNG signature"
    length, kind = struct.unpack(">I4s", data[8:16])
    if kind != b"IHDR" or length != 13:
        return "first chunk is not IHDR"
    width, height = struct.unpack(">II", data[16:24])
    if width == 0 or height == 0:
        return f"image is {width}x{height}"
    (crc,) = struct.unpack(">I", data[29:33])
    if crc != zlib.crc32(data[12:29]):
        return "IHDR CRC mismatch"
    if b"IEND" not in data[-12:]:
        return "no IEND chunk at the end"
    return None


def main():
    script, bench, out = sys.argv[1:4]
    shutil.rmtree(out, ignore_errors=True)  # a figure left from an earlier run must not pass
    subprocess.run([script, "--quick", "--bench", bench, "--out", out], check=True)
    failures = []
    for name in FIGURES:
        problem = png_problem(os.path.join(out, name))
        if problem:
            failures.append(f"{name}: {problem}")
    for name in SERIES:
        path = os.path.join(out, "csv", name)
        with open(path) as f:
            rows = sum(1 for _ in f) - 1
        if rows < 1:
            failures.append(f"csv/{name}: no rows")
    for f in failures:
        print("FAIL", f)
    if not failures:
        print("3 figures, valid PNGs:", ", ".join(FIGURES))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

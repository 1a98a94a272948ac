#!/usr/bin/env python3
"""Mutation check of the pure safety/ logic (opendbc's method, research/safety-supervisors.md §1.6).

Each mutant changes one place of one source file: a comparison flipped (< <=, > >=, == !=),
an integer constant shifted by one (+1 and -1), && and || swapped, a logical ! removed, or an
if-condition dropped (forced true and forced false). The mutant is compiled into safety_tests
and the suite is run; a mutant that still passes every test "survives". The source file is
always restored, even on Ctrl-C.

usage: tests/safety/mutation_check.py [--workdir DIR] [--files safety/supervisor.cpp ...]
       [--limit N] [--json FILE]
The sources are copied to the work dir (default /tmp/fsae-mutation) and mutated there, so the
checkout that others build from never holds a mutant. Runs one compile at a time.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time

SOURCE_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ROOT = SOURCE_ROOT  # replaced by the work dir in main()
DEFAULT_FILES = ["safety/supervisor.cpp", "safety/trip_reason.cpp", "safety/link_receiver.cpp",
                 "safety/link_peers.cpp", "safety/heartbeat_wire.cpp", "safety/safety_params.cpp"]
FLIPS = {" < ": " <= ", " <= ": " < ", " > ": " >= ", " >= ": " > ", " == ": " != ",
         " != ": " == ", " && ": " || ", " || ": " && "}


def code_spans(line):
    """Index ranges of `line` that are code: not a comment, string or char literal."""
    spans, start, i, quote = [], 0, 0, None
    while i < len(line):
        c = line[i]
        if quote:
            if c == "\\":
                i += 2
                continue
            if c == quote:
                quote, start = None, i + 1
        elif c in "\"'" and not (c == "'" and i > 0 and line[i - 1].isdigit()
                                 and i + 1 < len(line) and line[i + 1].isdigit()):
            spans.append((start, i))
            quote = c
        elif line.startswith("//", i):
            spans.append((start, i))
            return spans
        i += 1
    if not quote:
        spans.append((start, len(line)))
    return spans


def in_code(spans, a, b):
    return any(s <= a and b <= e for s, e in spans)


def matching_paren(text, open_index):
    depth = 0
    for j in range(open_index, len(text)):
        if text[j] == "(":
            depth += 1
        elif text[j] == ")":
            depth -= 1
            if depth == 0:
                return j
    return -1


def mutants(lines):
    out = []
    for n, line in enumerate(lines):
        s = line.strip()
        if not s or s.startswith("#") or s.startswith("//") or s.startswith("*"):
            continue
        spans = code_spans(line)
        for op, rep in FLIPS.items():
            for m in re.finditer(re.escape(op), line):
                if in_code(spans, m.start(), m.end()):
                    out.append((n, m.start(), m.end(), rep, f"'{op.strip()}' -> '{rep.strip()}'"))
        for m in re.finditer(r"(?<![\w.'])(\d+(?:'\d+)*)([uU]?[lL]{0,2})(?![\w.'])", line):
            if not in_code(spans, m.start(), m.end()):
                continue
            value = int(m.group(1).replace("'", ""))
            for delta in (1, -1):
                if value + delta < 0:
                    continue
                rep = f"{value + delta}{m.group(2)}"
                out.append((n, m.start(), m.end(), rep, f"{m.group(0)} -> {rep}"))
        for m in re.finditer(r"!(?!=)", line):
            if in_code(spans, m.start(), m.end() ):
                out.append((n, m.start(), m.end(), "", "drop '!'"))
        for m in re.finditer(r"\bif \(", line):
            o = m.end() - 1
            c = matching_paren(line, o)
            if c < 0 or not in_code(spans, m.start(), c + 1):
                continue
            for forced in ("true", "false"):
                out.append((n, o + 1, c, forced, f"if condition -> {forced}"))
    return out


def run(cmd, timeout=None):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=timeout).returncode


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workdir", default="/tmp/fsae-mutation")
    ap.add_argument("--files", nargs="*", default=DEFAULT_FILES)
    ap.add_argument("--limit", type=int, default=0, help="at most N mutants per file (0: all)")
    ap.add_argument("--json")
    args = ap.parse_args()
    global ROOT
    ROOT = os.path.abspath(args.workdir)
    os.makedirs(ROOT, exist_ok=True)
    def top_level_builds(directory, names):
        if os.path.abspath(directory) != SOURCE_ROOT:
            return []
        return [n for n in names if n.startswith("build") or n == ".git"]

    src = os.path.join(ROOT, "src")
    shutil.copytree(SOURCE_ROOT, src, ignore=top_level_builds, dirs_exist_ok=True)
    ROOT = src
    build = os.path.join(os.path.dirname(ROOT), "build")
    if not os.path.exists(os.path.join(build, "build.ninja")):
        if run(["cmake", "-S", ".", "-B", build, "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Debug"]) != 0:
            sys.exit("cmake configure failed")
    build_cmd = ["cmake", "--build", build, "-j1", "--target", "safety_tests"]
    test_bin = os.path.join(build, "tests", "safety_tests")
    if run(build_cmd) != 0 or run([test_bin]) != 0:
        sys.exit("the unmutated tests must build and pass first")
    report = {"files": []}
    total_survivors = 0
    for rel in args.files:
        path = os.path.join(ROOT, rel)
        original = open(path).read()
        lines = original.split("\n")
        ms = mutants(lines)
        if args.limit:
            ms = ms[: args.limit]
        killed, invalid, survivors = 0, 0, []
        t0 = time.time()
        try:
            for n, a, b, rep, what in ms:
                mutated = list(lines)
                mutated[n] = lines[n][:a] + rep + lines[n][b:]
                with open(path, "w") as f:
                    f.write("\n".join(mutated))
                if run(build_cmd) != 0:
                    invalid += 1
                    continue
                try:
                    rc = run([test_bin, "--gtest_brief=1"], timeout=60)
                except subprocess.TimeoutExpired:
                    rc = -1  # a hang is a detected mutant
                if rc != 0:
                    killed += 1
                else:
                    survivors.append({"line": n + 1, "mutation": what,
                                      "code": lines[n].strip()})
        finally:
            with open(path, "w") as f:
                f.write(original)
        run(build_cmd)
        valid = len(ms) - invalid
        print(f"{rel}: {len(ms)} mutants, {invalid} did not compile, {killed}/{valid} killed, "
              f"{len(survivors)} survived ({time.time() - t0:.0f} s)")
        for s in survivors:
            print(f"  SURVIVED {rel}:{s['line']}: {s['mutation']}   | {s['code']}")
        total_survivors += len(survivors)
        report["files"].append({"file": rel, "mutants": len(ms), "invalid": invalid,
                                "killed": killed, "survivors": survivors})
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    sys.exit(1 if total_survivors else 0)


if __name__ == "__main__":
    main()

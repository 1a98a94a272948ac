#!/usr/bin/env python3
"""Mutation check of the pure safety/ logic (opendbc's method, research/safety-supervisors.md §1.6).

Each mutant changes one place of one source file: a comparison flipped (< <=, > >=, == !=),
an integer constant shifted by one (+1 and -1), && and || swapped, a logical ! removed, or an
if-condition dropped (forced true and forced false). The mutant is compiled, linked into a
private copy of safety_tests and the suite is run; a mutant that still passes every test
"survives" and fails the check, unless tests/safety/mutation_equivalent.txt names it as
equivalent (same behaviour as the original) with a reason.

usage: tests/safety/mutation_check.py [--build-dir build] [--workdir DIR] [--jobs N]
       [--files safety/supervisor.cpp ...] [--limit N] [--json FILE]

No mutant is written into the checkout or the build directory: the build directory (any build
type configured by CMake with Ninja; safety_tests is brought up to date first) supplies
safety_tests' objects and the exact compile and link commands (tests/safety/safety_relink.py); each mutant is written, compiled and linked in its own folder under the work
dir, so mutants run in parallel (--jobs, default the core count). Speed (CI runs this): the
mutated file is compiled at -O0 against a precompiled header of its own #includes (header
parsing was 1.7 s of supervisor.cpp's 2.0 s), and the suite stops at its first failure.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import sys
import time

sys.dont_write_bytecode = True  # no __pycache__ left in the checkout by the import below
from safety_relink import SOURCE_ROOT, Toolchain, fresh_folder, sh  # noqa: E402

EQUIVALENT_FILE = os.path.join(SOURCE_ROOT, "tests", "safety", "mutation_equivalent.txt")
DEFAULT_FILES = ["safety/supervisor.cpp", "safety/trip_reason.cpp", "safety/link_receiver.cpp",
                 "safety/link_peers.cpp", "safety/heartbeat_wire.cpp", "safety/safety_params.cpp"]
FLIPS = {" < ": " <= ", " <= ": " < ", " > ": " >= ", " >= ": " > ", " == ": " != ",
         " != ": " == ", " && ": " || ", " || ": " && "}
# A mutant that loops forever is detected by this limit; the whole suite runs in about 50 ms.
TEST_TIMEOUT_S = 60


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
    """(line index, start, end, replacement, description) of every mutant of `lines`."""
    out = []
    for n, line in enumerate(lines):
        s = line.strip()
        if not s or s.startswith("#") or s.startswith("//") or s.startswith("*"):
            continue
        spans = code_spans(line)
        for op, rep in FLIPS.items():
            for m in re.finditer(re.escape(op), line):
                if in_code(spans, m.start(), m.end()):
                    out.append((n, m.start(), m.end(), rep,
                                f"col {m.start() + 2}: '{op.strip()}' -> '{rep.strip()}'"))
        for m in re.finditer(r"(?<![\w.'])(\d+(?:'\d+)*)([uU]?[lL]{0,2})(?![\w.'])", line):
            if not in_code(spans, m.start(), m.end()):
                continue
            value = int(m.group(1).replace("'", ""))
            for delta in (1, -1):
                if value + delta < 0:
                    continue
                rep = f"{value + delta}{m.group(2)}"
                out.append((n, m.start(), m.end(), rep, f"col {m.start() + 1}: {m.group(0)} -> {rep}"))
        for m in re.finditer(r"!(?!=)", line):
            if in_code(spans, m.start(), m.end()):
                out.append((n, m.start(), m.end(), "", f"col {m.start() + 1}: drop '!'"))
        for m in re.finditer(r"\bif \(", line):
            o = m.end() - 1
            c = matching_paren(line, o)
            if c < 0 or not in_code(spans, m.start(), c + 1):
                continue
            for forced in ("true", "false"):
                out.append((n, o + 1, c, forced, f"col {o + 2}: if condition -> {forced}"))
    return out


def load_equivalent(path):
    """{(file, code, mutation): reason} from the allow-list: `file | code | mutation | reason`."""
    allowed = {}
    if not os.path.exists(path):
        return allowed
    for number, raw in enumerate(open(path), 1):
        if not raw.strip() or raw.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in raw.rstrip("\n").split(" | ")]
        if len(fields) != 4 or not fields[3]:
            sys.exit(f"{path}:{number}: expected 'file | code | mutation | reason', got: {raw.strip()}")
        allowed[tuple(fields[:3])] = fields[3]
    return allowed


def build_and_run(tools, rel, source_text, folder, pch):
    """'invalid' (does not compile or link), 'killed' or 'survived', and the output."""
    os.makedirs(folder, exist_ok=True)
    src = os.path.join(folder, os.path.basename(rel))
    with open(src, "w") as f:
        f.write(source_text)
    obj, out = tools.compile_object(rel, src, folder, pch)
    if obj is None:
        return "invalid", out
    binary, out = tools.link([obj], folder)
    if binary is None:
        return "invalid", out
    rc, out = sh([binary, "--gtest_brief=1", "--gtest_fail_fast"], SOURCE_ROOT, TEST_TIMEOUT_S)
    return ("survived" if rc == 0 else "killed"), out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build-dir", default=os.path.join(SOURCE_ROOT, "build"))
    ap.add_argument("--workdir", default="/tmp/fsae-mutation")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--files", nargs="*", default=DEFAULT_FILES)
    ap.add_argument("--limit", type=int, default=0, help="at most N mutants per file (0: all)")
    ap.add_argument("--json")
    args = ap.parse_args()
    t_start = time.time()
    build = os.path.abspath(args.build_dir)
    workdir = fresh_folder(args.workdir)
    tools = Toolchain(build)
    missing = [f for f in args.files if f not in tools.compile]
    if missing:
        sys.exit(f"not sources of fsae_safety in {build}: {missing}")
    allowed = load_equivalent(EQUIVALENT_FILE)
    used_allowances = set()

    tasks, sources = [], {}
    for rel in args.files:
        original = open(os.path.join(SOURCE_ROOT, rel)).read()
        lines = original.split("\n")
        ms = mutants(lines)
        if args.limit:
            ms = ms[: args.limit]
        if ms:
            sources[rel] = original
        for n, a, b, rep, what in ms:
            mutated = list(lines)
            mutated[n] = lines[n][:a] + rep + lines[n][b:]
            tasks.append((rel, n, what, lines[n].strip(), "\n".join(mutated)))

    def prepare(rel):
        """The file's precompiled header, then the unmutated file through the same compile,
        archive and link, which must pass: a broken method would report every mutant killed."""
        pch = tools.precompile(rel, os.path.join(workdir, "pch"))
        folder = os.path.join(workdir, "unmutated_" + rel.replace("/", "_"))
        verdict, out = build_and_run(tools, rel, sources[rel], folder, pch)
        if verdict != "survived":
            sys.exit(f"{rel} unmutated: the rebuilt safety_tests must build and pass first:\n{out}")
        return pch

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        pchs = dict(zip(sources, pool.map(prepare, sources)))
    print(f"mutation check: {len(tasks)} mutants of {len(args.files)} files, {args.jobs} jobs "
          f"(prepared in {time.time() - t_start:.0f} s)")

    def one(i):
        rel, _, _, _, text = tasks[i]
        folder = os.path.join(workdir, f"m{i}")
        verdict, _ = build_and_run(tools, rel, text, folder, pchs[rel])
        shutil.rmtree(folder, ignore_errors=True)
        return verdict

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        verdicts = list(pool.map(one, range(len(tasks))))

    report, total_survivors = {"files": []}, 0
    for rel in args.files:
        idx = [i for i, t in enumerate(tasks) if t[0] == rel]
        counts = {v: sum(1 for i in idx if verdicts[i] == v) for v in ("invalid", "killed")}
        survivors, equivalent = [], []
        for i in idx:
            if verdicts[i] != "survived":
                continue
            _, n, what, code, _ = tasks[i]
            entry = {"line": n + 1, "mutation": what, "code": code}
            key = (rel, code, what)
            if key in allowed:
                used_allowances.add(key)
                equivalent.append(dict(entry, reason=allowed[key]))
            else:
                survivors.append(entry)
        valid = len(idx) - counts["invalid"]
        print(f"{rel}: {len(idx)} mutants, {counts['invalid']} did not compile, "
              f"{counts['killed']}/{valid} killed, {len(equivalent)} equivalent (allow-list), "
              f"{len(survivors)} survived")
        for s in survivors:
            print(f"  SURVIVED {rel}:{s['line']}: {s['mutation']}   | {s['code']}")
        total_survivors += len(survivors)
        report["files"].append({"file": rel, "mutants": len(idx), "invalid": counts["invalid"],
                                "killed": counts["killed"], "equivalent": equivalent,
                                "survivors": survivors})
    # An allowance that matches no surviving mutant is stale (the code or the tests changed):
    # it must be removed, so the list never excuses a mutant it was not written for.
    stale = [k for k in allowed if k[0] in args.files and k not in used_allowances and not args.limit]
    for k in stale:
        print(f"  STALE allow-list entry (no such surviving mutant): {' | '.join(k)}")
    elapsed = time.time() - t_start
    report["seconds"] = round(elapsed, 1)
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
    shutil.rmtree(workdir, ignore_errors=True)
    print(f"mutation check: {total_survivors} survivors, {len(stale)} stale allowances, "
          f"{elapsed:.0f} s")
    sys.exit(1 if total_survivors or stale else 0)


if __name__ == "__main__":
    main()

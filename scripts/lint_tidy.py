#!/usr/bin/env python3
"""clang-tidy over our non-test sources, with a result cache (scripts/lint runs it; docs/lint.md).

A translation unit is checked again only when what clang-tidy would see changed: the key is the
SHA-256 of clang-tidy's version, .clang-tidy, the compile command and the preprocessed source
(every header it includes, ours and Eigen's). One Eigen-heavy file costs clang-tidy ~10 s of
CPU, so a cold run over ~200 files takes minutes on 2 cores; after a one-file change only that
file and its includers run again. A unit that fails is never cached.

usage: lint_tidy.py BUILD_DIR JOBS CACHE_DIR [SOURCE...]   (SOURCE: only these units)
exit 0: every unit passed; 1: clang-tidy reported errors (printed); 2: bad usage or set-up.
"""

import concurrent.futures
import hashlib
import json
import os
import shlex
import subprocess
import sys
import time

# Folders whose sources are linted: ours, less tests/ (gtest's macros and fixtures follow their
# own naming; the tests are checked by the compiler warnings and the sanitizer builds).
LINTED = ("basestation", "car", "config", "control", "deploy", "drivers", "estimation", "ipc",
          "msg", "operator", "rt", "safety", "sim")


def tracked_files(root):
    out = subprocess.run(["git", "-C", root, "ls-files"], check=True, capture_output=True,
                         text=True).stdout
    return {os.path.join(root, p) for p in out.splitlines()}


def preprocess_key(entry, root, salt):
    """The cache key of one unit: salt + command + its preprocessed text (or None if it fails)."""
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    # Drop the output file and replace the compile step with preprocessing to stdout.
    pp, skip = [], False
    for a in args:
        if skip:
            skip = False
            continue
        if a == "-o":
            skip = True
            continue
        if a == "-c":
            continue
        pp.append(a)
    pp += ["-E", "-P"]
    r = subprocess.run(pp, cwd=entry["directory"], capture_output=True)
    if r.returncode != 0:
        return None
    # The checkout's own path (in the command, and in __FILE__'s expansions) is left out, so
    # another clone of the same tree finds its results in a shared cache, as ccache's
    # CCACHE_BASEDIR does for the objects.
    h = hashlib.sha256(salt)
    h.update(" ".join(args).replace(root, "<root>").encode())
    h.update(r.stdout.replace(root.encode(), b"<root>"))
    return h.hexdigest()


def run_one(entry, root, build_dir, header_filter, salt, cache_dir):
    src = entry["file"]
    key = preprocess_key(entry, root, salt)
    stamp = os.path.join(cache_dir, key) if key else None
    if stamp and os.path.exists(stamp):
        return src, True, "", True
    # -Wno-everything: compiler warnings are g++'s job (-Werror in every build); clang's differ
    # (its -Wconversion includes -Wsign-conversion) and would fail units g++ accepts. It can only
    # remove findings, so units cached before it stay valid; it is not part of the cache key.
    r = subprocess.run(["clang-tidy", "-p", build_dir, "--quiet", "--extra-arg=-Wno-everything",
                        "--header-filter=" + header_filter, src], capture_output=True, text=True)
    # clang-tidy prints "N warnings generated." for suppressed (third-party) diagnostics on stderr;
    # what matters is its exit code (WarningsAsErrors) and the diagnostics on stdout.
    ok = r.returncode == 0 and " error: " not in r.stdout
    if ok and stamp:
        with open(stamp, "w") as f:
            f.write(os.path.relpath(src, root) + "\n")
    return src, ok, r.stdout + ("" if ok else r.stderr), False


def main():
    if len(sys.argv) < 4 or not sys.argv[2].isdigit() or int(sys.argv[2]) < 1:
        print(__doc__, file=sys.stderr)
        return 2
    build_dir, jobs, cache_dir = os.path.abspath(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    only = {os.path.abspath(p) for p in sys.argv[4:]}
    root = subprocess.run(["git", "rev-parse", "--show-toplevel"], check=True, capture_output=True,
                          text=True).stdout.strip()
    db_path = os.path.join(build_dir, "compile_commands.json")
    try:
        with open(db_path) as f:
            db = json.load(f)
    except (OSError, ValueError) as e:
        print(f"lint: clang-tidy: cannot read {db_path}: {e}", file=sys.stderr)
        return 2
    tracked = tracked_files(root)
    entries, seen = [], set()
    for e in db:
        path = os.path.normpath(os.path.join(e["directory"], e["file"]))
        rel = os.path.relpath(path, root)
        if only and path not in only:
            continue
        if path in tracked and rel.split(os.sep)[0] in LINTED and path not in seen:
            seen.add(path)
            e["file"] = path
            entries.append(e)
    missing = only - seen
    if missing:
        print(f"lint: clang-tidy: not a non-test source of ours in {db_path}: "
              + ", ".join(sorted(os.path.relpath(p, root) for p in missing)), file=sys.stderr)
        return 2
    if not entries:
        print(f"lint: clang-tidy: no sources of ours in {db_path}", file=sys.stderr)
        return 2
    os.makedirs(cache_dir, exist_ok=True)
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True).stdout
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        salt = version + f.read()
    # Diagnostics in our headers count; Eigen's, the standard library's and the tests' do not.
    header_filter = "^" + root.replace(".", "\\.") + "/(" + "|".join(LINTED) + ")/"

    start = time.monotonic()
    failed, cached = [], 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_one, e, root, build_dir, header_filter, salt, cache_dir)
                   for e in entries]
        for fut in concurrent.futures.as_completed(futures):
            src, ok, text, hit = fut.result()
            cached += hit
            if not ok:
                failed.append(os.path.relpath(src, root))
                sys.stdout.write(text)
                sys.stdout.flush()
    took = time.monotonic() - start
    print(f"lint: clang-tidy: {len(entries)} units ({cached} unchanged since a pass, from the cache), "
          f"{len(failed)} failed, {took:.0f} s with {jobs} jobs")
    for f in sorted(failed):
        print(f"lint: clang-tidy: FAILED {f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""safety_tests rebuilt around recompiled safety/ objects, from an existing build directory.

The mutation check (each mutant) and the line coverage (--coverage objects) both need
safety_tests with some of fsae_safety's objects compiled differently. Both reuse the objects and
the exact compile and link commands of a CMake (Ninja) build directory that has built
safety_tests, e.g. scripts/test's Release tree: only safety/*.cpp is compiled again, into a
folder of its own, and nothing in the checkout or the build directory is written.

usage (coverage): tests/safety/safety_relink.py --build-dir build --out DIR --flags="--coverage"
  compiles every safety/*.cpp of fsae_safety at -O0 with FLAGS into DIR, links DIR/safety_tests
  with FLAGS, and prints its path.
"""
import argparse
import concurrent.futures
import json
import os
import re
import shlex
import shutil
import subprocess
import sys

SOURCE_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TEST_TARGET = "tests/safety_tests"
LIBRARY = "libfsae_safety.a"
COMPILE_TIMEOUT_S = 300


def sh(cmd, cwd, timeout=None):
    """(return code, output); a timeout is return code -1."""
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, text=True)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        return -1, f"timed out after {timeout} s"


class Toolchain:
    """safety_tests' compile and link commands from a CMake (Ninja) build directory."""

    def __init__(self, build):
        self.build = os.path.abspath(build)
        rc, out = sh(["cmake", "--build", self.build, "--target", "safety_tests"], SOURCE_ROOT)
        if rc != 0:
            sys.exit(f"cmake --build {self.build} --target safety_tests failed:\n{out}")
        entries = json.load(open(os.path.join(self.build, "compile_commands.json")))
        self.compile = {}  # rel source -> (argv without -o/-c/-O, object path)
        for e in entries:
            argv = shlex.split(e["command"]) if "command" in e else list(e["arguments"])
            obj = argv[argv.index("-o") + 1]
            if "/fsae_safety.dir/" not in obj:
                continue
            kept, skip = [], False
            for a in argv:
                if skip:
                    skip = False
                elif a in ("-o", "-c"):
                    skip = True
                elif not re.fullmatch(r"-O[0-3sgz]?", a):
                    kept.append(a)
            # -O0: each object is compiled for one run of a suite that takes milliseconds; the
            # file's own folder stays first for its quoted #includes wherever the copy lives.
            self.compile[os.path.relpath(e["file"], SOURCE_ROOT)] = (
                kept + ["-O0", "-iquote", os.path.dirname(e["file"])],
                os.path.join(e.get("directory", self.build), obj))
        if not self.compile:
            sys.exit(f"{self.build}/compile_commands.json has no fsae_safety object "
                     "(configured from this checkout?)")
        rc, out = sh(["ninja", "-C", self.build, "-t", "commands", TEST_TARGET], SOURCE_ROOT)
        if rc != 0:
            sys.exit(f"ninja -t commands {TEST_TARGET} failed in {self.build} (a Ninja build?):\n{out}")
        link = [part for part in out.strip().splitlines()[-1].split(" && ")
                if f"-o {TEST_TARGET}" in part]
        if not link:
            sys.exit(f"no link command for {TEST_TARGET} in {self.build}")
        self.link_argv = shlex.split(link[0])
        libs = [a for a in self.link_argv if a.endswith(LIBRARY)]
        if len(libs) != 1:
            sys.exit(f"the link of {TEST_TARGET} does not name {LIBRARY} once: {link[0]}")
        self.lib = libs[0]

    def precompile(self, rel, folder):
        """A precompiled header of `rel`'s #includes with its exact flags, as compile flags
        ([] when it cannot be built): header parsing was 1.7 s of supervisor.cpp's 2.0 s."""
        includes = [l for l in open(os.path.join(SOURCE_ROOT, rel)) if l.startswith("#include")]
        header = os.path.join(folder, rel.replace("/", "_") + ".hpp")
        os.makedirs(folder, exist_ok=True)
        with open(header, "w") as f:
            f.writelines(includes)
        flags, _ = self.compile[rel]
        rc, out = sh(flags + ["-x", "c++-header", header, "-o", header + ".gch"], self.build,
                     COMPILE_TIMEOUT_S)
        if rc != 0:
            print(f"  (no precompiled header for {rel}: {out.strip()[:200]})")
            return []
        return ["-include", header, "-Winvalid-pch"]

    def compile_object(self, rel, source, folder, extra=()):
        """`source` (a path) compiled as `rel`'s object into `folder`, named as the archive's
        member it replaces; (path or None, compiler output)."""
        flags, original = self.compile[rel]
        obj = os.path.join(folder, os.path.basename(original))
        rc, out = sh(flags + list(extra) + ["-o", obj, "-c", source], self.build, COMPILE_TIMEOUT_S)
        return (obj if rc == 0 else None), out

    def link(self, objects, folder, extra=()):
        """folder/safety_tests with `objects` in place of their members of the library;
        (path or None, linker output)."""
        lib = os.path.join(folder, LIBRARY)
        shutil.copyfile(os.path.join(self.build, self.lib), lib)
        rc, out = sh(["ar", "r", lib] + list(objects), folder)
        if rc != 0:
            sys.exit(f"ar failed: {out}")
        binary = os.path.join(folder, "safety_tests")
        argv = [lib if a == self.lib else binary if a == TEST_TARGET else a for a in self.link_argv]
        rc, out = sh(argv + list(extra), self.build, COMPILE_TIMEOUT_S)
        return (binary if rc == 0 else None), out


MARKER = ".safety_relink"  # in a folder this tool made, so only such a folder is ever emptied


def fresh_folder(path):
    """`path` created empty; an existing folder is emptied only when this tool made it (a
    mistyped --out naming a build tree or the checkout is refused, not deleted)."""
    path = os.path.abspath(path)
    if os.path.isdir(path) and os.listdir(path):
        if not os.path.exists(os.path.join(path, MARKER)):
            sys.exit(f"{path} exists and was not made by {os.path.basename(__file__)}: "
                     "name a new folder (or remove it by hand)")
        shutil.rmtree(path)
    os.makedirs(path, exist_ok=True)
    open(os.path.join(path, MARKER), "w").close()
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build-dir", default=os.path.join(SOURCE_ROOT, "build"))
    ap.add_argument("--out", required=True, help="folder for the objects and safety_tests")
    ap.add_argument("--flags", default="", help="extra compile and link flags, e.g. --coverage")
    args = ap.parse_args()
    tools = Toolchain(args.build_dir)
    out = fresh_folder(args.out)
    extra = shlex.split(args.flags)
    rels = sorted(tools.compile)
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        built = list(pool.map(
            lambda rel: tools.compile_object(rel, os.path.join(SOURCE_ROOT, rel), out, extra), rels))
    objects = []
    for rel, (obj, log) in zip(rels, built):
        if obj is None:
            sys.exit(f"{rel} does not compile with {args.flags}:\n{log}")
        objects.append(obj)
    binary, log = tools.link(objects, out, extra)
    if binary is None:
        sys.exit(f"safety_tests does not link with {args.flags}:\n{log}")
    print(binary)


if __name__ == "__main__":
    main()

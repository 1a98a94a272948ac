#!/usr/bin/env python3
"""Fails when a pure folder includes what its layer may not see (design.md §6, style.md §1).

Each rule names a folder (its subfolders included, minus the exceptions listed with it) and
the include prefixes its files may use; any other project include is a violation. Project
includes are the quoted ones whose first component is one of the project's top folders; system
and third-party headers (<...>) are not checked. The CMake half checks that the pure libraries'
DEPS name no I/O target.

  check_layering.py ROOT [--inject FILE=INCLUDE ...]
--inject pretends FILE (relative to ROOT) also includes INCLUDE: the self-test uses it to
prove that a violation is caught.
"""
import argparse
import pathlib
import re
import sys

TOP = ("config", "ipc", "msg", "rt", "drivers", "estimation", "control", "safety", "car",
       "operator", "basestation", "sim", "tests")

# The parsers' own top-level headers (drivers/CMakeLists.txt: fsae_drivers_parsers).
PARSER_COMMON = ("drivers/parse_error.hpp", "drivers/parser_counters.hpp",
                 "drivers/byte_order.hpp", "drivers/stream_decoder.hpp")
PARSERS = ("drivers/nmea/", "drivers/xsens/", "drivers/ibeo/", "drivers/lowlevel/")
# The records of msg/, without the segment layouts (which hold ipc's cells).
MSG_RECORDS = ("msg/actuator_command.hpp", "msg/car_mode.hpp", "msg/map.hpp",
               "msg/operator_command.hpp", "msg/safety_records.hpp", "msg/vehicle_state.hpp")

# (folder, exceptions, allowed include prefixes)
RULES = [
    ("msg/", (), ("msg/", "ipc/seqlock.hpp", "ipc/spsc_ring.hpp", "ipc/layout.hpp")),
    ("estimation/", (), ("estimation/", "config/")),
    ("control/", ("control/app/", "control/tools/"),
     ("control/", "estimation/", "config/") + MSG_RECORDS),
    ("safety/", ("safety/watchdog/", "safety/link/"), ("safety/", "config/") + MSG_RECORDS),
    ("car/adapt/", (), ("car/adapt/", "estimation/", "control/", "safety/", "config/")
     + MSG_RECORDS + PARSERS + PARSER_COMMON),
    ("car/cycle/", (), ("car/cycle/", "car/adapt/", "estimation/", "control/", "safety/",
                        "config/") + MSG_RECORDS + PARSERS + PARSER_COMMON),
    ("drivers/nmea/", (), ("drivers/nmea/", "config/") + PARSER_COMMON),
    ("drivers/xsens/", (), ("drivers/xsens/", "config/") + PARSER_COMMON),
    ("drivers/ibeo/", (), ("drivers/ibeo/", "config/") + PARSER_COMMON),
    ("drivers/lowlevel/", (), ("drivers/lowlevel/", "config/") + PARSER_COMMON),
]

# Pure libraries and the targets they may not link (their DEPS in fsae_library(...)).
IO_TARGETS = ("fsae_drivers", "fsae_ipc", "fsae_rt", "fsae_msg_segments", "fsae_watchdog_io",
              "fsae_safety_link", "fsae_car_app", "fsae_sim_app")
PURE_LIBRARIES = {"fsae_estimation": "estimation/CMakeLists.txt",
                  "fsae_control": "control/CMakeLists.txt",
                  "fsae_racing": "control/racing/CMakeLists.txt",
                  "fsae_safety": "safety/CMakeLists.txt",
                  "fsae_msg": "msg/CMakeLists.txt",
                  "fsae_car_adapt": "car/adapt/CMakeLists.txt",
                  "fsae_car_cycle": "car/cycle/CMakeLists.txt"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def project_includes(path: pathlib.Path):
    for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        m = INCLUDE.match(line)
        if m and m.group(1).split("/", 1)[0] in TOP:
            yield number, m.group(1)


def check_includes(root: pathlib.Path, injected):
    problems = []
    for folder, exceptions, allowed in RULES:
        base = root / folder
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            if path.suffix not in (".hpp", ".cpp", ".h") or not path.is_file():
                continue
            rel = path.relative_to(root).as_posix()
            if any(rel.startswith(e) for e in exceptions):
                continue
            includes = list(project_includes(path))
            includes += [(0, inc) for f, inc in injected if f == rel]
            for number, inc in includes:
                if not any(inc == a or (a.endswith("/") and inc.startswith(a)) for a in allowed):
                    problems.append(f"{rel}:{number}: includes \"{inc}\", which {folder} may not "
                                    f"see (allowed: {', '.join(allowed)})")
    return problems


def check_targets(root: pathlib.Path):
    problems = []
    for target, cmake in PURE_LIBRARIES.items():
        path = root / cmake
        if not path.is_file():
            continue
        text = path.read_text()
        m = re.search(r"fsae_library\(\s*" + target + r"\b(.*?)\)\s*$", text, re.S | re.M)
        if not m:
            problems.append(f"{cmake}: no fsae_library({target} ...) found")
            continue
        for dep in re.findall(r"fsae::(\w+)", m.group(1)):
            if dep in IO_TARGETS:
                problems.append(f"{cmake}: the pure library {target} links {dep}")
    return problems


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("root")
    parser.add_argument("--inject", action="append", default=[])
    args = parser.parse_args()
    root = pathlib.Path(args.root)
    injected = [tuple(i.split("=", 1)) for i in args.inject]
    problems = check_includes(root, injected) + check_targets(root)
    for p in problems:
        print(p)
    if problems:
        print(f"layering: {len(problems)} violation(s)")
        return 1
    print("layering: every pure folder includes only what its layer may see")
    return 0


if __name__ == "__main__":
    sys.exit(main())

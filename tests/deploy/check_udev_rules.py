#!/usr/bin/env python3
"""Syntax check of udev rules files, for systemd < 254 (no `udevadm verify`): every rule is
KEY[{attr}] OP "value" pairs joined by commas, with a known key, an operator the key allows and
a quoted value. Fails naming file, line and what is wrong. --plant-typo checks the checker: it
misspells one key and must then fail."""
import re
import sys

MATCH_ONLY = {"ACTION", "DEVPATH", "KERNEL", "KERNELS", "SUBSYSTEM", "SUBSYSTEMS", "DRIVER",
              "DRIVERS", "ATTRS", "TAGS", "TEST", "PROGRAM", "RESULT", "CONST", "SYSCTL"}
ASSIGN_OK = {"NAME", "SYMLINK", "OWNER", "GROUP", "MODE", "ATTR", "ENV", "TAG", "RUN", "LABEL",
             "GOTO", "IMPORT", "OPTIONS", "SECLABEL", "SYSCTL"}
BOTH = {"ATTR", "ENV", "TAG", "NAME", "SYMLINK", "SYSCTL"}
WITH_ATTR = {"ATTR", "ATTRS", "ENV", "TEST", "IMPORT", "RUN", "SYSCTL", "CONST", "SECLABEL"}
PAIR = re.compile(r'\s*([A-Z]+)(\{([^}]*)\})?\s*(==|!=|\+=|-=|:=|=)\s*"((?:[^"\\]|\\.)*)"\s*(,|$)')


def check_rule(text):
    pos = 0
    seen_assign = False
    while pos < len(text):
        m = PAIR.match(text, pos)
        if not m:
            return "cannot parse from '%s'" % text[pos:pos + 30]
        key, attr, op = m.group(1), m.group(3), m.group(4)
        if key not in MATCH_ONLY | ASSIGN_OK:
            return "unknown key '%s'" % key
        if key in WITH_ATTR and attr is None and key not in ("RUN", "IMPORT", "TEST"):
            return "key '%s' needs {attribute}" % key
        if key not in WITH_ATTR and attr is not None:
            return "key '%s' takes no {attribute}" % key
        is_match = op in ("==", "!=")
        if is_match and key in ASSIGN_OK - BOTH - {"OWNER", "GROUP", "MODE"}:
            return "key '%s' cannot be matched with %s" % (key, op)
        if not is_match and key in MATCH_ONLY:
            return "key '%s' is match-only, got '%s'" % (key, op)
        if key == "MODE" and not is_match and not re.fullmatch(r"0?[0-7]{3,4}", m.group(5)):
            return "MODE '%s' is not octal" % m.group(5)
        seen_assign = seen_assign or not is_match
        pos = m.end()
        if m.group(6) == "" and pos < len(text):
            return "missing ',' before '%s'" % text[pos:pos + 20]
    return None if seen_assign else "rule assigns nothing"


def main(argv):
    plant = "--plant-typo" in argv
    files = [a for a in argv if a != "--plant-typo"]
    errors = 0
    rules = 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        if plant:
            lines = [l.replace("SYMLINK+=", "SYMLNK+=", 1) for l in lines]
        for n, line in enumerate(lines, 1):
            s = line.strip()
            # A commented-out rule ("#SUBSYSTEM==...") is an example to fill in: checked too.
            if re.match(r"#[A-Z]+(\{[^}]*\})?\s*(==|!=|\+?=)", s):
                s = s[1:]
            elif not s or s.startswith("#"):
                continue
            rules += 1
            why = check_rule(s)
            if why:
                print("%s:%d: %s" % (path, n, why))
                errors += 1
    print("udev rules: %d rules, %d errors" % (rules, errors))
    return 1 if errors or rules == 0 else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

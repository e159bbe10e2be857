#!/usr/bin/env python3
"""Every DDS domain id the tests use belongs to one test.

ctest runs tests side by side (-j2 in CI), so two tests on one domain can
hear each other's samples (a CopiedStream test once took the other's ping).
This finds the domain ids written in the test sources, in the forms the
suite uses, and fails naming both tests when two tests share one. A new
form of writing a domain needs a line in FORMS.

usage: domains_check.py TESTS_DIR
"""
import bisect
import re
import sys
from pathlib import Path

BASE = 100  # tests/dds/dds_test_util.h: kDomainBase
# (pattern, what the captured number is offset by), matched across lines.
FORMS = [
    (r"kDomainBase\s*\+\s*(\d+)", BASE),
    (r"\b(?:const\s+int|constexpr\s+int|dds_domainid_t)\s+\w*[dD]omain\w*\s*=\s*(\d+)\s*;", 0),
    (r'"--domain",\s*"(\d+)"', 0),
    (r'"--domain (\d+) "', 0),
    (r'\brun_with\("[^"]*",\s*(\d+)\b', 0),
    (r"\brun_emulation\([^;]*?,\s*(\d+)\s*,\s*\w+\s*[,)]", 0),
    (r"\b(?:unsecured|run_across|none_left)\((\d+)\b", 0),
    (r"\bmake_tuple\(Case\{.*?\}\s*,\s*(\d+)\)", 0),
]
TEST_START = re.compile(r"^(?:TEST|TEST_F|TEST_P)\((\w+),\s*(\w+)\)|^INSTANTIATE_TEST_SUITE_P\((\w+),\s*(\w+)", re.M)


def uses(path):
    """(domain, owner, line): owner is the test whose body (or whose
    parameter, for a make_tuple case) holds the number; before a file's
    first test, the file."""
    text = path.read_text()
    tests = list(TEST_START.finditer(text))
    starts = [0] + [m.start() for m in tests]
    names = [path.name] + [f"{path.name}:{'.'.join(g for g in m.groups() if g)}" for m in tests]
    consts = {m.group(1): int(m.group(2)) for m in re.finditer(r"constexpr\s+int\s+(k\w*Domain\w*)\s*=\s*(\d+)\s*;", text)}
    forms = FORMS + [(re.escape(k) + r"\s*\+\s*(\d+)", v) for k, v in consts.items()]
    out = []
    for pattern, offset in forms:
        for m in re.finditer(pattern, text, re.S):
            line = text.count("\n", 0, m.start(1)) + 1
            owner = names[bisect.bisect_right(starts, m.start()) - 1]
            if "make_tuple" in pattern:
                owner += f"#{line}"  # each case is its own test
            out.append((int(m.group(1)) + offset, owner, line))
    return out


def main():
    if len(sys.argv) != 2 or not Path(sys.argv[1]).is_dir():
        print("usage: domains_check.py TESTS_DIR", file=sys.stderr)
        return 2
    seen = {}
    root = Path(sys.argv[1])
    for path in sorted(root.rglob("*.cc")):
        if "fixtures" in path.relative_to(root).parts:
            continue  # this check's own cases, run on their own
        for domain, owner, line in uses(path):
            seen.setdefault(domain, {}).setdefault(owner, line)
    bad = [(d, o) for d, o in sorted(seen.items()) if len(o) > 1]
    for domain, owners in bad:
        where = ", ".join(f"{o} (line {l})" for o, l in owners.items())
        print(f"domain {domain} is used by {len(owners)} tests: {where}")
    print(f"{len(seen)} domains, {len(bad)} shared by two tests or more")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

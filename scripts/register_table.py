#!/usr/bin/python3
"""The README's register table from the one register description.

Reads models/builder/register_table.def (the X-macro table the component's
decode and the firmware's header are made from) and writes its markdown
table: docs/generated/registers.md with --out docs/generated, the README's
section "Registers" holds a copy (scripts/readme_sections.py).

Usage: scripts/register_table.py [--def PATH] [--out DIR | --check]
  --check  exit 1 when docs/generated/registers.md is not the table's
           (the test docs.register_table).
"""
import argparse
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402
DEF = os.path.join(ROOT, "models", "builder", "register_table.def")
OUT = os.path.join(ROOT, "docs", "generated", "registers.md")
ACCESS = {"RO": "read only", "WO": "write only", "RW": "read, write"}
ENTRY = re.compile(r'^(BVH_REG|BVH_PAIR_REG|BVH_PAIRS)\((.*)\)\s*$')
ARGS = re.compile(r'\s*("(?:[^"\\]|\\.)*"|[^,]+)\s*(?:,|$)')


def entries(text, path=DEF):
    """(kind, [arguments]) of every table line, strings unquoted."""
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        m = ENTRY.match(line.strip())
        if not m:
            continue
        args = [a if not a.startswith('"') else a[1:-1].replace('\\"', '"') for a in ARGS.findall(m.group(2))]
        want = {"BVH_REG": 5, "BVH_PAIR_REG": 4, "BVH_PAIRS": 3}[m.group(1)]
        if len(args) != want:
            raise SystemExit(f"{path}:{n}: {m.group(1)} takes {want} arguments, got {len(args)}: {line.strip()}")
        out.append((m.group(1), args))
    return out


def table(text, path=DEF):
    rows = ["| offset | register | access | holds |", "|---|---|---|---|"]
    base = stride = None
    for kind, a in entries(text, path):
        if kind == "BVH_REG":
            name, off, words, access, what = a
            off, words = int(off, 0), int(words, 0)
            where = f"0x{off:03x}" if words == 1 else f"0x{off:03x}..0x{off + 4 * (words - 1):03x}"
            rows.append(f"| {where} | {name} | {ACCESS[access]} | {what} |")
        elif kind == "BVH_PAIRS":
            base, stride, what = int(a[0], 0), int(a[1], 0), a[2]
            rows.append(f"| 0x{base:03x} + 0x{stride:x} r | (RAM pair r) | | {what} |")
        else:
            name, off, access, what = a
            rows.append(f"| + 0x{int(off, 0):02x} | {name} | {ACCESS[access]} | {what} |")
    return "\n".join(rows) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--def", dest="definition", default=DEF)
    g = p.add_mutually_exclusive_group()
    g.add_argument("--out", help="write registers.md into this folder")
    g.add_argument("--check", action="store_true")
    a = p.parse_args()
    with open(a.definition) as f:
        text = table(f.read(), a.definition)
    return bvhsim_common.write_generated(
        text, OUT, a.out, a.check, f"is not the table of {a.definition}: run scripts/register_table.py --out docs/generated")


if __name__ == "__main__":
    sys.exit(main())

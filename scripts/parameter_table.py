#!/usr/bin/python3
"""The README's parameter table from the program's one description.

Runs bvhsim --print-parameters (made from models/parameters/parameters.def, the
table the reader, the CLI's help, the models' checks and calibrate.py read)
and writes every key's option, range and its reason, kind and source as
markdown: docs/generated/parameters.md with --out docs/generated; the README's
section "Configuration" holds a copy (scripts/readme_sections.py).

Usage: scripts/parameter_table.py [--build DIR | --from FILE] [--out DIR | --check]
  --from   read --print-parameters' JSON from FILE instead of running bvhsim
  --check  exit 1 when docs/generated/parameters.md is not the program's
           table (the test docs.parameter_table).
"""
import argparse
import json
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import bvhsim_common  # noqa: E402
OUT = os.path.join(ROOT, "docs", "generated", "parameters.md")


def rows_of(build, path):
    if path:
        try:
            with open(path) as f:
                return json.load(f)
        except (OSError, ValueError) as e:
            sys.exit(f"parameter_table: {path}: {e}")
    return bvhsim_common.print_parameters(build, "parameter_table")


def cell(text):
    return str(text).replace("|", "\\|")


def table(rows):
    out = ["| key | option | range | kind | source | why the range |", "|---|---|---|---|---|---|"]
    for r in rows:
        try:
            rng = "" if r["range"] is None else f"{r['range'][0]:g} to {r['range'][1]:g}" if r["type"] in (
                "real", "single") else f"{r['range'][0]} to {r['range'][1]}"
            out.append(f"| `{r['key']}` | {'`' + r['option'] + '`' if r['option'] else ''} | {rng} | {r['kind']} "
                       f"| {cell(r['source'])} | {cell(r['range_reason'])} |")
        except (KeyError, TypeError, IndexError) as e:
            sys.exit(f"parameter_table: a row without {e}: {json.dumps(r)[:200]}")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default=os.path.join(ROOT, "build"))
    p.add_argument("--from", dest="source", help="--print-parameters' JSON, instead of running bvhsim")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--out", help="write parameters.md into this folder")
    g.add_argument("--check", action="store_true")
    a = p.parse_args()
    text = table(rows_of(a.build, a.source))
    return bvhsim_common.write_generated(text, OUT, a.out, a.check,
                                         "is not the program's table: run scripts/parameter_table.py --out docs/generated")


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Checks that models/ is a stack: which folders each folder's files can see.

The build gives each folder of models/ an include root of its own
(models/CMakeLists.txt, bvhsim_model_folder), so a file sees its own folder's
headers and those of the folders its library links. This script asks the
compiler, not the CMake text: for every folder with sources it takes one of
its compile commands from compile_commands.json and preprocesses a line that
includes one header of each other folder. The folders a folder can see must
form a graph without a cycle (two folders that see each other fail), and the
text rules the compiler cannot catch hold: no include of "../", and no
<bvhsim/...> include inside models/ (the public copies would bypass the roots).

Prints the visibility table and the folders from the bottom of the stack up.
Exit 0 when it holds, 1 with each problem named when not, 2 for bad input.
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def folders_of(models):
    return sorted(d for d in os.listdir(models) if os.path.isdir(os.path.join(models, d)))


def probe_header(models, folder):
    headers = sorted(f for f in os.listdir(os.path.join(models, folder)) if f.endswith(".h"))
    return f"{folder}/{headers[0]}" if headers else None


def command_of(entries, models, folder):
    """One compile command of a source in models/<folder>/, as an argument list."""
    prefix = os.path.join(models, folder) + os.sep
    for e in entries:
        path = os.path.normpath(os.path.join(e["directory"], e["file"]))
        if path.startswith(prefix):
            args = e["arguments"] if "arguments" in e else shlex.split(e["command"])
            return e["directory"], args
    return None


def preprocess_args(args):
    """The command's flags without its input and output, to preprocess stdin."""
    out, skip = [], False
    for a in args[1:]:
        if skip:
            skip = False
            continue
        if a in ("-o", "-c", "-MF", "-MT", "-MQ"):
            skip = a != "-c"
            continue
        if a.endswith((".cpp", ".cc")) or a in ("-MD", "-MMD"):
            continue
        out.append(a)
    return [args[0]] + out + ["-E", "-x", "c++", "-", "-o", os.devnull]


def sees(directory, args, header):
    r = subprocess.run(preprocess_args(args), input=f'#include "{header}"\n', cwd=directory, text=True,
                       capture_output=True)
    return r.returncode == 0


def text_problems(root):
    problems = []
    bad_parent = re.compile(r'^\s*#\s*include\s*["<]\.\./', re.M)
    bad_public = re.compile(r'^\s*#\s*include\s*<bvhsim/', re.M)
    for top in ("models", "platform", "scenes"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith((".h", ".cpp", ".def")):
                    continue
                path = os.path.join(dirpath, f)
                text = open(path, encoding="utf-8", errors="replace").read()
                rel = os.path.relpath(path, root)
                if bad_parent.search(text):
                    problems.append(f"{rel}: includes a header by \"../\" (include it by its folder)")
                if top == "models" and bad_public.search(text):
                    problems.append(f"{rel}: includes a public <bvhsim/...> copy inside models/")
    return problems


def order(visible):
    """Folders from the bottom up (a folder after all it sees), or None for a cycle."""
    done, out = set(), []
    while len(out) < len(visible):
        ready = sorted(f for f in visible if f not in done and visible[f] - {f} <= done)
        if not ready:
            return None
        out += ready
        done |= set(ready)
    return out


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--source", required=True, help="the source tree (holds models/)")
    p.add_argument("--build", required=True, help="a build folder with compile_commands.json")
    a = p.parse_args()
    models = os.path.join(os.path.abspath(a.source), "models")
    db = os.path.join(a.build, "compile_commands.json")
    if not os.path.isdir(models):
        print(f"check_include_stack: {models}: no models/ folder", file=sys.stderr)
        return 2
    try:
        entries = json.load(open(db))
    except (OSError, ValueError) as e:
        print(f"check_include_stack: {db}: {e}", file=sys.stderr)
        return 2
    folders = folders_of(models)
    probes = {f: probe_header(models, f) for f in folders}
    commands = {f: command_of(entries, models, f) for f in folders}
    compiled = [f for f in folders if commands[f]]
    jobs = [(f, g) for f in compiled for g in folders if probes[g]]
    with ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        seen = list(pool.map(lambda fg: sees(*commands[fg[0]], probes[fg[1]]), jobs))
    visible = {f: set() for f in compiled}
    for (f, g), s in zip(jobs, seen):
        if s:
            visible[f].add(g)
    problems = text_problems(os.path.abspath(a.source))
    for f in compiled:
        if f not in visible[f]:
            problems.append(f"models/{f}/: its own header {probes[f]} is not found with its own flags")
        for g in visible[f]:
            if g != f and g in visible and f in visible[g]:
                if f < g:
                    problems.append(f"models/{f}/ and models/{g}/ see each other's headers: a cycle")
    width = max(len(f) for f in folders)
    print("check_include_stack: what each folder's files can include (x), from compile_commands.json")
    print(" " * (width + 1) + " ".join(g[:4].ljust(4) for g in folders))
    for f in compiled:
        print(f.ljust(width + 1) + " ".join(("x" if g in visible[f] else ".").ljust(4) for g in folders))
    # Header-only folders (no compile command) are checked through the folders that see them.
    stack = order({f: visible[f] & set(compiled) for f in compiled})
    if stack is None and not any("cycle" in p for p in problems):
        problems.append("the folders' visibility has a cycle")
    if stack:
        print("check_include_stack: bottom up: " + ", ".join(stack))
    for prob in problems:
        print("check_include_stack: " + prob, file=sys.stderr)
    if problems:
        return 1
    print(f"check_include_stack: {len(compiled)} folders with sources, {len(jobs)} probes, no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main())

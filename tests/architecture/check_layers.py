#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The layer rule of docs/architecture.md, checked on the sources and on an install.

  check_layers.py sources SOURCE_DIR
      every header and source of a layer includes only headers of layers its target may use; no
      installed header includes the tools library, runs a program, forks or prints; every folder
      of include/sinew and src is a layer of the table; no file refers to one outside the
      repository.
  check_layers.py install PREFIX SOURCE_DIR BUILD_DIR
      every exported target links only layers the table allows; the installed command and
      libraries link neither KDL, kdl_parser nor the benchmark library; no installed file names
      the source or the build tree.
Exit 0 when the rule holds, 1 with one line per violation otherwise.
"""
import os
import re
import subprocess
import sys

TABLE_ROW = re.compile(r"^\| `([a-z_]+)` \|([^|]*)\|")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
# what an installed header may not do: run a program, fork, exec, print to stdout
FORBIDDEN = [
    (re.compile(r"\bint\s+main\s*\("), "defines main"),
    (re.compile(r"\bfork\s*\(|\bexec[lv]p?e?\s*\(|\bposix_spawn"), "starts a process"),
    (re.compile(r"std::cout|(?<![fn])printf\s*\(|\bputs\s*\(|std::puts"), "prints to stdout"),
]


def read_table(source_dir):
    path = os.path.join(source_dir, "docs", "architecture.md")
    uses, inside = {}, False
    for line in open(path, encoding="utf-8"):
        if "sinew-layers: begin" in line:
            inside = True
        elif "sinew-layers: end" in line:
            inside = False
        elif inside:
            m = TABLE_ROW.match(line)
            if m:
                uses[m.group(1)] = re.findall(r"`([a-z_]+)`", m.group(2))
    if not uses:
        sys.exit(f"{path}: no layer table")
    return uses


def closure(uses, name):
    seen, pending = set(), list(uses[name])
    while pending:
        u = pending.pop()
        if u not in seen:
            seen.add(u)
            pending.extend(uses[u])
    return seen


def layer_of_include(inc):
    """Layer of an include "sinew/<layer>/..." ("sinew/error.hpp" and "sinew/detail/" are core)."""
    parts = inc.split("/")
    if parts[0] != "sinew":
        return None
    if len(parts) == 2 or parts[1] == "detail":
        return "core"
    return parts[1]


def check_sources(source_dir):
    uses = read_table(source_dir)
    errors = []
    roots = [("include/sinew", True), ("src", False)]
    for root, installed in roots:
        base = os.path.join(source_dir, root)
        for entry in sorted(os.listdir(base)):
            full = os.path.join(base, entry)
            if not os.path.isdir(full):
                continue
            layer = "core" if entry == "detail" else entry
            if layer not in uses:
                errors.append(f"{root}/{entry}: not a layer of docs/architecture.md")
                continue
            allowed = closure(uses, layer) | {layer, "core"}
            for dirpath, _, files in os.walk(full):
                for f in sorted(files):
                    if not f.endswith((".hpp", ".cpp", ".h")):
                        continue
                    rel = os.path.relpath(os.path.join(dirpath, f), source_dir)
                    text = open(os.path.join(dirpath, f), encoding="utf-8").read()
                    for inc in INCLUDE.findall(text):
                        if inc.startswith("tools/"):
                            errors.append(f"{rel}: includes the tools library ({inc})")
                            continue
                        other = layer_of_include(inc)
                        if other is not None and other not in allowed:
                            errors.append(f"{rel}: layer {layer} may not include {inc} (layer {other})")
                    if installed:
                        code = re.sub(r"//[^\n]*|/\*.*?\*/", "", text, flags=re.S)
                        for rx, what in FORBIDDEN:
                            if rx.search(code):
                                errors.append(f"{rel}: an installed header {what}")
    # no file of the repository points outside it (the project's notes and data are its own)
    outside = re.compile(r"\.\./shared\b|\b(DESIGN|LESSONS|SCENARIOS|STYLE)\.md\b|[a-z]+-anchors\.md")
    tracked = subprocess.run(["git", "ls-files"], cwd=source_dir, capture_output=True, text=True).stdout.split()
    for rel in tracked:
        if rel.startswith(("tests/architecture/", "models/", "fuzz/corpus/")) or not rel.endswith(
                (".cpp", ".hpp", ".h", ".py", ".sh", ".md", ".txt", ".cmake", ".mjs", ".js", ".json", ".in")):
            continue
        path = os.path.join(source_dir, rel)
        if not os.path.isfile(path):
            continue
        for n, line in enumerate(open(path, encoding="utf-8", errors="replace"), 1):
            if outside.search(line):
                errors.append(f"{rel}:{n}: refers to a file outside the repository")
    # top-level headers of include/sinew are core
    for f in sorted(os.listdir(os.path.join(source_dir, "include", "sinew"))):
        p = os.path.join(source_dir, "include", "sinew", f)
        if os.path.isfile(p):
            for inc in INCLUDE.findall(open(p, encoding="utf-8").read()):
                other = layer_of_include(inc)
                if other not in (None, "core"):
                    errors.append(f"include/sinew/{f}: a core header may not include {inc}")
    return errors


def exported_links(prefix):
    """{target: [linked sinew targets]} from the installed sinewTargets*.cmake."""
    links = {}
    cmake_dirs = [os.path.join(prefix, d, "cmake", "sinew") for d in ("lib", "lib64", "lib/x86_64-linux-gnu")]
    for d in cmake_dirs:
        if not os.path.isdir(d):
            continue
        for f in os.listdir(d):
            if not f.startswith("sinewTargets") or not f.endswith(".cmake"):
                continue
            text = open(os.path.join(d, f), encoding="utf-8").read()
            for m in re.finditer(r"set_target_properties\(sinew::(\w+) PROPERTIES(.*?)\n\)", text, re.S):
                lm = re.search(r'INTERFACE_LINK_LIBRARIES "([^"]*)"', m.group(2))
                items = lm.group(1).split(";") if lm else []
                links[m.group(1)] = [re.sub(r"^\$<LINK_ONLY:|>$", "", i) for i in items]
    return links


def check_install(prefix, source_dir, build_dir):
    uses = read_table(source_dir)
    errors = []
    links = exported_links(prefix)
    if not links:
        return [f"{prefix}: no exported sinew targets found"]
    for target, items in sorted(links.items()):
        if target == "sinew":
            continue
        m = re.match(r"sinew_(\w+)$", target)
        if not m or m.group(1) not in uses:
            errors.append(f"exported target sinew::{target} is not a layer")
            continue
        allowed = closure(uses, m.group(1))
        for item in items:
            dep = re.match(r"sinew::sinew_(\w+)$", item)
            if dep and dep.group(1) not in allowed:
                errors.append(f"sinew::{target} links sinew::sinew_{dep.group(1)}, which docs/architecture.md puts "
                              f"above or beside it")
            if "bench" in item or "kdl" in item.lower() or "tools" in item:
                errors.append(f"sinew::{target} links {item}")
    binaries = []
    for dirpath, _, files in os.walk(prefix):
        for f in files:
            p = os.path.join(dirpath, f)
            if os.path.islink(p):
                continue
            if ".so" in f or os.path.basename(dirpath) == "bin":
                binaries.append(p)
    banned = re.compile(r"libkdl|liborocos-kdl|libkdl_parser|libbenchmark")
    for b in binaries:
        out = subprocess.run(["ldd", b], capture_output=True, text=True).stdout
        for line in out.splitlines():
            if banned.search(line):
                errors.append(f"{os.path.relpath(b, prefix)} links {line.split()[0]}")
    needles = [os.path.realpath(source_dir).encode(), os.path.realpath(build_dir).encode()]
    for dirpath, _, files in os.walk(prefix):
        for f in files:
            p = os.path.join(dirpath, f)
            if os.path.islink(p):
                continue
            data = open(p, "rb").read()
            for n in needles:
                if n in data:
                    errors.append(f"{os.path.relpath(p, prefix)} names {n.decode()}")
    return errors


def main(argv):
    if len(argv) == 3 and argv[1] == "sources":
        errors = check_sources(argv[2])
    elif len(argv) == 5 and argv[1] == "install":
        errors = check_install(argv[2], argv[3], argv[4])
    else:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    for e in errors:
        print(e)
    print(f"check_layers {argv[1]}: {'ok' if not errors else str(len(errors)) + ' violations'}")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

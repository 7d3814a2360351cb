#!/usr/bin/env python3
"""layers.py - the folders of src/ must form layers.

A folder may include headers of, and call private functions (crpfb__*)
defined in, only itself and the folders listed below it in LAYERS. The
graph is read from the tree: `#include "folder/..."` lines, and calls of
crpfb__ names whose definition (a function body in a .c, or a static
inline in a .h) lives in another folder. Any edge upward or sideways, and
any folder missing from LAYERS, fails; so does a README source tree
that does not list the folders in this order.

    python3 tools/lint/layers.py          check (exit 1 on a violation)
    python3 tools/lint/layers.py --print  the folder graph, bottom to top
"""
import pathlib
import re
import sys

# bottom to top; the README's source tree lists them in this order
LAYERS = ["math", "rng", "kernels", "core", "model", "algo", "detector", "stats", "eval",
          "stream"]

SRC = pathlib.Path(__file__).resolve().parents[2] / "src"
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.M)
DEFN = re.compile(r'^(?:static\s+inline\s+)?[a-zA-Z_][\w\s\*]*?\b(crpfb__\w+)\s*\([^;]*?\)\s*\{',
                  re.M | re.S)
MACRO_DEFN = re.compile(r'^\s*#\s*define\s+(crpfb__\w+)\b', re.M)
CALL = re.compile(r'\b(crpfb__\w+)\s*\(')
COMMENT = re.compile(r'/\*.*?\*/|//[^\n]*', re.S)


def strip(text):
    return COMMENT.sub(" ", text)


def read_tree():
    files = {}
    for p in sorted(SRC.rglob("*.[ch]")):
        rel = p.relative_to(SRC)
        if len(rel.parts) != 2:
            raise SystemExit(f"layers: {rel} is not inside one folder of src/")
        files[rel] = strip(p.read_text())
    return files


def graph(files):
    owner = {}
    for rel, text in files.items():
        for name in DEFN.findall(text) + MACRO_DEFN.findall(text):
            owner.setdefault(name, rel.parts[0])
    edges = {}
    for rel, text in files.items():
        a = rel.parts[0]
        for b in INCLUDE.findall(text):
            if b != a and b != "crpfb":
                edges.setdefault((a, b), f"{rel} includes {b}/")
        for name in CALL.findall(text):
            b = owner.get(name)
            if b is not None and b != a:
                edges.setdefault((a, b), f"{rel} calls {name} ({b}/)")
    return edges


def main(argv):
    files = read_tree()
    folders = sorted({rel.parts[0] for rel in files})
    bad = [f"layers: src/{f}/ is not in LAYERS (tools/lint/layers.py)" for f in folders
           if f not in LAYERS]
    edges = graph(files)
    rank = {f: i for i, f in enumerate(LAYERS)}
    for (a, b), why in sorted(edges.items()):
        if a in rank and b in rank and rank[b] >= rank[a]:
            bad.append(f"layers: {a} -> {b} goes up or sideways: {why}")
    readme = SRC.parent / "README.md"
    listed = re.findall(r"^    src/([a-z_]+)/", readme.read_text(), re.M) if readme.exists() else []
    if listed != [f for f in LAYERS if f in folders]:
        bad.append(f"layers: README.md's source tree lists {listed}, not {LAYERS} (bottom to top)")
    if "--print" in argv:
        for f in LAYERS:
            if f in folders:
                below = sorted({b for (a, b) in edges if a == f}, key=lambda x: rank.get(x, 99))
                print(f"{f:9s} -> {', '.join(below) if below else '(nothing)'}")
    for line in bad:
        print(line, file=sys.stderr)
    if not bad:
        print(f"layers: {len(folders)} folders, {len(edges)} edges, all downward")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

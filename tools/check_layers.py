#!/usr/bin/env python3
"""Checks that engine/'s folders include each other in the order of engine/layers.txt and that
no cycle runs through its files.

A folder may include its own headers and those of folders listed before it. A file unit is a
header with its source (a.h + a.cpp); unit A depends on unit B when a file of A includes b.h. Any
cycle among units is reported with its path. Exit status 0 when all holds, 1 with one line per
problem (FILE:LINE: message), 2 when the tree cannot be read.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def read_layers(path):
    layers = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                layers.append(line)
    return layers


def sources(engine):
    for folder, _, files in os.walk(engine):
        for name in sorted(files):
            if name.endswith((".h", ".cpp")):
                full = os.path.join(folder, name)
                yield os.path.relpath(full, engine).replace(os.sep, "/")


def includes(engine, rel):
    with open(os.path.join(engine, rel), encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1)


def components(graph):
    """The strongly connected components of more than one node (Tarjan), each sorted."""
    index, low, on, stack, out = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def cycle_in(graph, comp):
    """A cycle through the component's first node, as a list whose first and last are that node."""
    members, start = set(comp), comp[0]
    paths = {start: [start]}
    frontier = [start]
    while frontier:
        nxt = []
        for v in frontier:
            for w in sorted(graph.get(v, ())):
                if w == start:
                    return paths[v] + [start]
                if w in members and w not in paths:
                    paths[w] = paths[v] + [w]
                    nxt.append(w)
        frontier = nxt
    return comp + [start]


def check(root):
    engine = os.path.join(root, "engine")
    layers = read_layers(os.path.join(engine, "layers.txt"))
    rank = {name: i for i, name in enumerate(layers)}
    problems = []
    units = {}
    files = list(sources(engine))
    known = set(files)
    for rel in files:
        parts = rel.split("/")
        if len(parts) < 2:
            continue
        folder = parts[0]
        if folder not in rank:
            problems.append(f"engine/{rel}:1: folder '{folder}' is not in engine/layers.txt")
            continue
        unit = rel.rsplit(".", 1)[0]
        deps = units.setdefault(unit, set())
        for number, target in includes(engine, rel):
            if target not in known:
                continue  # generated or outside the engine
            to = target.split("/")[0]
            if to not in rank:
                continue
            if rank[to] > rank[folder]:
                problems.append(f"engine/{rel}:{number}: {folder}/ includes {target}, but {to}/ lies above "
                                f"{folder}/ in engine/layers.txt")
            dep = target.rsplit(".", 1)[0]
            if dep != unit:
                deps.add(dep)
    sys.setrecursionlimit(max(1000, 4 * len(units)))
    for comp in components(units):
        cycle = cycle_in(units, comp)
        problems.append("engine/" + cycle[0] + ".h:1: include cycle: " + " -> ".join(cycle))
    return problems


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")
    try:
        problems = check(root)
    except OSError as e:
        print(f"check_layers: {e}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

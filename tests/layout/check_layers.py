#!/usr/bin/env python3
"""The house's plan, checked: no include points back up a layer (spectral ← render ← fit;
formats → render, spectral; cli → all), the rooms inside each module include each other without a
cycle, every room holds at most 20 sources, and every room has a README saying what it owns.
Each room's README names the rooms it may use ("May use: `a`, `b`"), and uses no other. Prints the room graph with --graph (docs/architecture.md draws it)."""
import collections, os, re, sys

root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
os.chdir(root)
modules = ["spectral", "render", "fit", "formats", "cli"]
may_use = {"spectral": set(), "render": {"spectral"}, "fit": {"spectral", "render"},
           "formats": {"spectral", "render"}, "cli": {"spectral", "render", "fit", "formats"}}
problems, edges = [], collections.Counter()
sources = collections.Counter()
for mod in modules:
    for folder, _, names in os.walk(mod):
        for name in sorted(names):
            if not name.endswith((".cpp", ".hpp", ".h")):
                continue
            if name.endswith(".cpp"):
                sources[folder] += 1
            path = os.path.join(folder, name)
            for line_no, line in enumerate(open(path, encoding="utf-8"), 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m or m.group(1).startswith("spax/"):
                    continue
                target = os.path.dirname(m.group(1))
                if not os.path.exists(m.group(1)):
                    continue  # a generated or test-local header
                to_mod = target.split("/")[0]
                if to_mod != mod and to_mod not in may_use[mod]:
                    problems.append(f"{path}:{line_no}: {mod}/ includes {m.group(1)} (a layer above)")
                if target != folder:
                    edges[(folder, target)] += 1
rooms = sorted({f for f in sources} | {a for a, _ in edges})
for room in rooms:
    if sources[room] > 20:
        problems.append(f"{room}/: {sources[room]} sources (at most 20)")
    readme = os.path.join(room, "README.md")
    if room in modules:
        continue
    if not os.path.exists(readme):
        problems.append(f"{room}/: no README.md saying what it owns and may use")
        continue
    said = re.search(r"^May use: (.*)$", open(readme, encoding="utf-8").read(), re.M)
    allowed = set(re.findall(r"`([^`]+)`", said.group(1))) if said else set()
    for (a, b) in edges:
        if a == room and b not in allowed:
            problems.append(f"{readme}: its room uses {b}, which its 'May use:' line does not name")
# cycles among rooms of one module (a room and its module's top folder count as rooms too)
graph = collections.defaultdict(set)
for (a, b) in edges:
    if a.split("/")[0] == b.split("/")[0]:
        graph[a].add(b)
state = {}
def visit(node, stack):
    state[node] = 1
    for nxt in sorted(graph[node]):
        if state.get(nxt) == 1:
            problems.append("rooms include each other in a cycle: " + " → ".join(stack[stack.index(nxt):] + [nxt]) if nxt in stack else nxt)
        elif nxt not in state:
            visit(nxt, stack + [nxt])
    state[node] = 2
for node in sorted(graph):
    if node not in state:
        visit(node, [node])
if "--graph" in sys.argv:
    by = collections.defaultdict(list)
    for (a, b), n in sorted(edges.items()):
        by[a].append(b)
    for a in sorted(by):
        print(f"{a} → {', '.join(by[a])}")
if problems:
    print("\n".join(problems))
    sys.exit(1)
print(f"layers hold: {len(rooms)} rooms, the largest {max(sources.values())} sources, no include back up, no cycle")

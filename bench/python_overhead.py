#!/usr/bin/python3
"""What a query costs in Python beyond the library's own search, on a large FOON.

  PYTHONPATH=build/python bench/python_overhead.py FOON KITCHEN GOALS [QUERIES]

For each goal of GOALS, QUERIES times (default 50): the wall time of Retriever.retrieve
against the seconds the library's search and checks took (TaskTree.seconds). Prints the
medians, in microseconds, and the module's share of the call. For the target (under 5%
on the 10^6-unit pack), make the FOON with bench/foon-synthetic 1000000 DIR and
foon-merge DIR/video-*.txt -o DIR/universal.foonpack, and pass DIR's kitchen.json and
goals.json.
"""

import statistics
import sys
import time
import warnings

import foon

path, kitchen, goals_path = sys.argv[1:4]
queries = int(sys.argv[4]) if len(sys.argv) > 4 else 50
with warnings.catch_warnings():
    warnings.simplefilter("ignore", foon.FoonWarning)
    f = foon.read(path, model="assignment")
r = foon.Retriever(f, kitchen)
goals = foon.read_objects(goals_path)
walls, searches = [], []
for goal in goals:
    r.retrieve(goal)  # once before, so that the pages of a mapped pack are in memory
    for _ in range(queries):
        start = time.perf_counter()
        tree = r.retrieve(goal)
        walls.append(time.perf_counter() - start)
        searches.append(tree.seconds)
wall, search = statistics.median(walls), statistics.median(searches)
print(f"{len(f)} units, {len(walls)} queries: a call {wall * 1e6:.0f} us, the library's search {search * 1e6:.0f} us, "
      f"the module {(wall - search) * 1e6:.0f} us ({(wall - search) / wall:.1%} of the call)")

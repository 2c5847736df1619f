#!/usr/bin/python3
"""Wall time of retrievals on one shared foon.Retriever, by one thread and by four.

  PYTHONPATH=build/python bench/python_threads.py [COURSE_DIR]

The course's FOON, kitchen, rates and utensils; its five goals by every method, 100 times
over (3,000 retrievals). The GIL is released in every search, so four threads on two cores
should take about half of one thread's time. Prints both times and the ratio; the trees
of the threads are checked against one thread's.
"""

import json
import sys
import threading
import time
import warnings
from pathlib import Path

import foon

course = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "shared/data/foon-assignment")
with warnings.catch_warnings():
    warnings.simplefilter("ignore", foon.FoonWarning)
    f = foon.read(course / "FOON.txt", model="assignment")
r = foon.Retriever(f, course / "kitchen.json", motions=course / "motion.txt", utensils=course / "utensils.txt")
work = [(goal, method) for goal in foon.read_objects(course / "goal_nodes.json") for method in foon.methods()] * 100


def tree_of(document):
    tree = json.loads(document)
    tree["statistics"].pop("seconds")
    return tree


def timed(threads):
    results = [None] * len(work)

    def run(part):
        for i in range(part, len(work), threads):
            goal, method = work[i]
            results[i] = r.retrieve(goal, method=method)

    start = time.perf_counter()
    pool = [threading.Thread(target=run, args=(part,)) for part in range(threads)]
    for t in pool:
        t.start()
    for t in pool:
        t.join()
    return time.perf_counter() - start, [tree_of(tree.to_json()) for tree in results]


one, alone = timed(1)
four, together = timed(4)
assert together == alone, "four threads gave other trees than one"
print(f"{len(work)} retrievals on one Retriever: 1 thread {one:.3f} s, 4 threads {four:.3f} s "
      f"({one / four:.2f}x)")

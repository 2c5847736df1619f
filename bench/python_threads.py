#!/usr/bin/python3
"""Wall time of retrievals on one shared foon.Retriever, by one thread and by several.

  PYTHONPATH=build/python bench/python_threads.py [COURSE_DIR]

The course's FOON, kitchen, rates and utensils; its five goals by every method, 300 times
over (9,000 retrievals), by 1, 2 and 4 threads (the best of three runs each), each thread calling retrieve() once a goal,
or retrieve_many() once a batch of goals (the GIL released once a batch). The GIL is
released in every search, so on two cores two threads should take about half of one
thread's time. Prints each time and the speedup over one thread; the trees of the threads
are checked against one thread's.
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
goals = foon.read_objects(course / "goal_nodes.json") * 300
methods = foon.methods()


def tree_of(document):
    tree = json.loads(document)
    tree["statistics"].pop("seconds")
    return tree


def timed(threads, batches):
    """The best of three runs' seconds, and the trees."""
    runs = [timed_once(threads, batches) for _ in range(3)]
    return min(seconds for seconds, _ in runs), runs[0][1]


def timed_once(threads, batches):
    """Seconds for every goal by every method, the goals dealt out to the threads."""
    results = {}

    def run(part):
        mine = goals[part::threads]
        for method in methods:
            trees = r.retrieve_many(mine, method=method) if batches else [r.retrieve(g, method=method) for g in mine]
            results[part, method] = trees

    start = time.perf_counter()
    pool = [threading.Thread(target=run, args=(part,)) for part in range(threads)]
    for t in pool:
        t.start()
    for t in pool:
        t.join()
    seconds = time.perf_counter() - start
    by_goal = {}
    for (part, method), trees in results.items():
        for i, tree in enumerate(trees):
            by_goal[part + i * threads, method] = tree_of(tree.to_json())
    return seconds, by_goal


print(f"{len(goals) * len(methods)} retrievals on one Retriever, on this machine's cores")
timed_once(2, False)  # once before, untimed: the first run pays for warming caches and the allocator
for batches in (False, True):
    one, alone = timed(1, batches)
    line = [f"{'retrieve_many' if batches else 'retrieve':13}  1 thread {one:.3f} s"]
    for threads in (2, 4):
        seconds, trees = timed(threads, batches)
        assert trees == alone, f"{threads} threads gave other trees than one"
        line.append(f"{threads} threads {seconds:.3f} s ({one / seconds:.2f}x)")
    print(", ".join(line))

#!/usr/bin/python3
"""The installed Python module against the installed foon-retrieve, on the course's data.

  python_agrees.py FOON_RETRIEVE COURSE_DIR MODULE_DIR

Reads the course's FOON and kitchen with `import foon` (from MODULE_DIR only), builds a
Retriever with its motion rates and utensils, retrieves every goal by every method, and
checks each tree's size and JSON against what FOON_RETRIEVE writes for the same inputs.
"""

import json
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

retrieve, course, module_dir = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
sys.path.insert(0, str(module_dir))
import foon  # noqa: E402

if not Path(foon.__file__).resolve().is_relative_to(module_dir.resolve()):
    sys.exit(f"python_agrees: foon was imported from {foon.__file__}, not from {module_dir}")


def without_seconds(document):
    tree = json.loads(document)
    tree.get("statistics", {}).pop("seconds", None)
    return tree


inputs = {"foon": course / "FOON.txt", "kitchen": course / "kitchen.json", "goals": course / "goal_nodes.json",
          "motions": course / "motion.txt", "utensils": course / "utensils.txt"}
with tempfile.TemporaryDirectory() as out:
    command = [retrieve, *(f"--{name}={path}" for name, path in inputs.items()), "-f", "json", "-q", "-o", out]
    if subprocess.run(command, stderr=subprocess.DEVNULL).returncode not in (0, 1):
        sys.exit("python_agrees: foon-retrieve failed")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", foon.FoonWarning)  # the course's FOON has a unit without outputs
        f = foon.read(inputs["foon"], model="assignment")
    r = foon.Retriever(f, inputs["kitchen"], motions=inputs["motions"], utensils=inputs["utensils"])
    trees = 0
    for goal in foon.read_objects(inputs["goals"]):
        for method in foon.methods():
            tree = r.retrieve(goal, method=method)
            written = Path(out) / f"output_{method.upper()}_{goal.label}.json"
            # Every goal asked has its file, one without a tree too (its verdict, what is lacking).
            if not written.exists():
                sys.exit(f"python_agrees: {goal.label} by {method}: foon-retrieve wrote no {written.name}")
            expected = written.read_text()
            if without_seconds(tree.to_json()) != without_seconds(expected):
                sys.exit(f"python_agrees: {goal.label} by {method}: the JSON differs from foon-retrieve's")
            if not tree.found:
                continue
            if len(tree) != len(json.loads(expected)["units"]):
                sys.exit(f"python_agrees: {goal.label} by {method}: {len(tree)} steps, foon-retrieve's differ")
            trees += 1
    if trees < 25:
        sys.exit(f"python_agrees: only {trees} trees compared")
print(f"python_agrees: {trees} trees, the same sizes and JSON as foon-retrieve")

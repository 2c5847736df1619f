#!/usr/bin/python3
"""What retrieve_tree.cc does, with the Python module: reads a FOON, a kitchen and goals,
and prints for each goal the shortest task tree that makes it, in an order a robot can
execute, in the course's task-tree layout.

  retrieve_tree.py FOON KITCHEN.json GOALS.json
  retrieve_tree.py tea/foon.txt tea/kitchen.json tea/goals.json
"""

import sys

import foon

if len(sys.argv) != 4:
    sys.exit("usage: retrieve_tree.py FOON KITCHEN.json GOALS.json")
try:
    network = foon.read(sys.argv[1], model="assignment")
    retriever = foon.Retriever(network, sys.argv[2])
    goals = foon.read_objects(sys.argv[3])
except foon.InputError as error:
    sys.exit(f"retrieve_tree.py: error: {error}")

status = 0
for goal in goals:
    print(f"# goal: {goal.label}")
    try:
        tree = retriever.retrieve(goal, method="optimal")
    except ValueError:
        print("# not in the FOON")
        status = 1
        continue
    if not tree.executable:
        print("# no executable task tree from this kitchen")
        status = 1
        continue
    print(f"# {len(tree)} steps, in the order a robot can do them")
    print(tree.to_text(order="execution"), end="")
sys.exit(status)

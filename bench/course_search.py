#!/usr/bin/env python3
"""The course's breadth-first task-tree search, written plainly in Python: the baseline
that bench/course_ratio.sh times foon-retrieve against. It reads FOON.txt, the kitchen,
the goals and the utensils, and writes output_BFS_<goal>.txt for each goal, byte for byte
the course's reference output.

    course_search.py FOON.txt kitchen.json goal_nodes.json utensils.txt OUT_DIR

An object is the course's: its label, its plain states, the ingredients of its last state
with some and the related object of its last state with one (its container). A unit's
explored inputs leave out a utensil holding one ingredient X when another input is X in
that utensil. The search: a FIFO queue from the goal; an object seen before or in the
kitchen is skipped; otherwise its first producer joins the tree and its inputs the queue.
"""
import json
import os
import sys
from collections import deque


class FoonObject:
    def __init__(self, label):
        self.label = label
        self.states = []
        self.ingredients = []
        self.container = None
        self.lines = []

    def key(self):
        return (self.label.rstrip().lower(), tuple(sorted(self.states)), tuple(sorted(self.ingredients)),
                self.container)


class FunctionalUnit:
    def __init__(self):
        self.inputs = []
        self.outputs = []
        self.motion = ""
        self.lines = []


def read_foon(path):
    units, unit, current, after_motion = [], FunctionalUnit(), None, False
    with open(path, encoding="utf-8") as f:
        for raw in f:
            line = raw.rstrip("\n")
            if line.startswith("#") or not line.strip():
                continue
            if line.startswith("//"):
                if unit.motion:
                    units.append(unit)
                unit, current, after_motion = FunctionalUnit(), None, False
                continue
            unit.lines.append(line)
            fields = line.split("\t")
            if fields[0] == "O":
                current = FoonObject(fields[1])
                (unit.outputs if after_motion else unit.inputs).append(current)
            elif fields[0] == "S":
                if len(fields) > 2 and fields[2].startswith("{"):
                    current.ingredients = fields[2][1:-1].split(",") if fields[2] != "{}" else []
                elif len(fields) > 2 and fields[2].startswith("["):
                    current.container = fields[2][1:-1]
                else:
                    current.states.append(fields[1].rstrip().lower())
            elif fields[0] == "M":
                unit.motion = fields[1]
                after_motion = True
    return units


def read_objects(path):
    objects = []
    with open(path, encoding="utf-8") as f:
        for item in json.load(f):
            obj = FoonObject(item["label"])
            obj.states = [s.rstrip().lower() for s in item["states"]]
            obj.ingredients = list(item["ingredients"])
            obj.container = item["container"]
            objects.append(obj)
    return objects


def distinct(objects):
    seen, result = set(), []
    for obj in objects:
        if obj.key() not in seen:
            seen.add(obj.key())
            result.append(obj)
    return result


def explored_inputs(unit, utensils):
    inputs = distinct(unit.inputs)
    kept = []
    for candidate in inputs:
        label = candidate.label.rstrip().lower()
        skipped = False
        if label in utensils and len(candidate.ingredients) == 1:
            for other in inputs:
                if other.label.rstrip().lower() == candidate.ingredients[0] and other.container == label:
                    skipped = True
        if not skipped:
            kept.append(candidate)
    return kept


def search(goal, units, producers, kitchen, utensils):
    queue, waiting, popped, tree = deque([goal]), {goal.key()}, set(), []
    while queue:
        obj = queue.popleft()
        waiting.discard(obj.key())
        if obj.key() in popped or obj.key() in kitchen:
            popped.add(obj.key())
            continue
        popped.add(obj.key())
        bare = not obj.states and not obj.ingredients and obj.container is None
        if bare or obj.key() not in producers:
            continue
        unit = units[producers[obj.key()][0]]
        if unit in tree:
            continue
        tree.append(unit)
        for inp in explored_inputs(unit, utensils):
            if inp.key() not in waiting:
                waiting.add(inp.key())
                queue.append(inp)
    return list(reversed(tree))


def main():
    foon_path, kitchen_path, goals_path, utensils_path, out = sys.argv[1:6]
    units = read_foon(foon_path)
    producers = {}
    for index, unit in enumerate(units):
        for obj in distinct(unit.outputs):
            producers.setdefault(obj.key(), []).append(index)
    kitchen = {obj.key() for obj in read_objects(kitchen_path)}
    with open(utensils_path, encoding="utf-8") as f:
        utensils = {line.strip() for line in f if line.strip()}
    os.makedirs(out, exist_ok=True)
    for goal in read_objects(goals_path):
        tree = search(goal, units, producers, kitchen, utensils)
        with open(os.path.join(out, "output_BFS_" + goal.label + ".txt"), "w", encoding="utf-8") as f:
            f.write("//\n")
            for unit in tree:
                f.write("\n".join(unit.lines) + "\n//\n")


if __name__ == "__main__":
    main()

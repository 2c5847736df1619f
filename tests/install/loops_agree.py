#!/usr/bin/env python3
"""Checks that every loop foon-retrieve names (a tree "not executable: A needs B needs A
(a loop)") lies inside one loop that examples/loops.cc, Boost.Graph's strong_components on
the installed library's network, finds.

    loops_agree.py LOOPS_OUTPUT RETRIEVE_STDERR
"""
import re
import sys


def components(path):
    parts, current = [], None
    for line in open(path, encoding="utf-8"):
        line = line.rstrip("\n")
        if line.startswith("# loop "):
            current = set()
            parts.append(current)
        elif current is not None:
            current.add(line)
    return parts


def named_loops(path):
    loops = []
    for line in open(path, encoding="utf-8"):
        found = re.search(r"not executable: (.*) \(a loop\)$", line.rstrip("\n"))
        if not found:
            continue
        text = found.group(1)
        single = " is needed by the only step in the tree that makes it"
        loops.append([text[: -len(single)]] if text.endswith(single) else text.split(" needs "))
    return loops


def main():
    parts = components(sys.argv[1])
    loops = named_loops(sys.argv[2])
    if not loops:
        sys.exit("loops_agree: foon-retrieve named no loop: nothing to compare")
    for loop in loops:
        if not any(set(loop) <= part for part in parts):
            sys.exit("loops_agree: no strongly connected part holds the loop " + " -> ".join(loop))
    print(f"loops_agree: {len(loops)} loops named by foon-retrieve, each inside one of {len(parts)} found by BGL")


main()

#!/usr/bin/env python3
"""Writes the bad-input cases too large to keep in the repository into OUT/<format>/.

Each has its expected diagnostic and exit code here, in <format>/<name>.expected, like
the cases that are kept. Usage: generate_large.py OUT
"""
import os
import random
import sys

out = sys.argv[1]
MIB = 1 << 20


def write(path, content):
    full = os.path.join(out, path)
    os.makedirs(os.path.dirname(full), exist_ok=True)
    with open(full, "wb") as f:
        f.write(content.encode() if isinstance(content, str) else content)


def text_unit(inputs, outputs, motion="slice"):
    return "//\n" + inputs + "M\t" + motion + "\t<0:01,0:02>\n" + outputs + "//\n"


# FOON text
write("text/huge-line.txt", text_unit("O\t" + "a" * (16 * MIB) + "\t1\nS\twhole\n", "O\tonion\t0\nS\tsliced\n"))
write("text/huge-garbage-line.txt", "Z" + "q" * (8 * MIB) + "\n" + text_unit("O\tonion\t1\n", "O\tonion\t0\n"))
write("text/many-ingredients.txt",
      text_unit("O\tbowl\t1\nS\tcontains\t{" + ",".join("spice %d" % i for i in range(100_000)) + "}\n",
                "O\tbowl\t0\nS\tmixed\n", "stir"))
write("text/many-inputs.txt",
      text_unit("".join("O\tpart %d\t0\n" % i for i in range(10_000)), "O\twhole\t0\n", "assemble"))

# FOON JSON
def json_unit(inputs, outputs, motion="slice"):
    return ('{"functional_units": [{"input_nodes": [%s], "motion_node": {"motion_label": "%s"}, '
            '"output_nodes": [%s]}]}\n' % (inputs, motion, outputs))


def json_object(label, states="[]"):
    return '{"object_label": "%s", "object_in_motion": 0, "object_states": %s}' % (label, states)


write("json/deep-nesting.json", "[" * 100_000 + "]" * 100_000 + "\n")
write("json/huge-string.json", json_unit(json_object("a" * (16 * MIB)), json_object("onion")))
write("json/many-ingredients.json",
      json_unit(json_object("bowl", '[{"state_label": "contains", "ingredients": [%s]}]' %
                            ",".join('"spice %d"' % i for i in range(100_000))), json_object("bowl"), "stir"))
write("json/many-inputs.json",
      json_unit(",".join(json_object("part %d" % i) for i in range(10_000)), json_object("whole"), "assemble"))

# Annotation YAML
HEAD = "video:\n  id: big\nunits:\n"


def yaml_unit(inputs, outputs, motion="slice"):
    return ("  - motion: %s\n    start: \"0:01\"\n    end: \"0:02\"\n    inputs:\n%s    outputs:\n%s" %
            (motion, inputs, outputs))


write("annotation/deep-nesting.yaml", HEAD + "  - motion: " + "[" * 100_000 + "]" * 100_000 + "\n")
write("annotation/huge-line.yaml",
      HEAD + yaml_unit("      - object: " + "a" * (16 * MIB) + "\n", "      - object: onion\n"))
write("annotation/many-ingredients.yaml",
      HEAD + yaml_unit("      - object: bowl\n        states: [{contains: [%s]}]\n" %
                       ", ".join("spice %d" % i for i in range(100_000)), "      - object: bowl\n", "stir"))
write("annotation/many-inputs.yaml",
      HEAD + yaml_unit("".join("      - object: part %d\n" % i for i in range(10_000)), "      - object: whole\n",
                       "assemble"))
rng = random.Random(20261213)
write("annotation/large-binary-garbage.yaml", bytes(rng.randrange(256) for _ in range(MIB)))

# Kitchens
write("kitchen/kitchen-deep.yaml", "[" * 100_000 + "]" * 100_000 + "\n")
write("kitchen/kitchen-deep.json", "[" * 100_000 + "]" * 100_000 + "\n")
# What the fixture's goal needs (kitchen-fixture/kitchen.yaml), so that these succeed.
TEA = ('{"label": "water", "states": ["cold"], "container": "kettle"}, {"label": "stove", "states": ["on"]}, '
       '{"label": "cup", "ingredients": ["tea bag"]}')
write("kitchen/kitchen-huge-label.json", '[%s, {"label": "%s"}]\n' % (TEA, "a" * (16 * MIB)))
write("kitchen/kitchen-many-objects.json",
      "[" + TEA + "," + ",".join('{"label": "thing %d", "states": ["clean"]}' % i for i in range(100_000)) + "]\n")

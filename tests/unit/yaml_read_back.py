"""Reads back what the YAML writers wrote, as other programs read YAML: PyYAML's safe_load
(YAML 1.1, in Python and, when built, on libyaml), and a loader of the YAML 1.2 core schema.
Each NAME.yaml in the folder must load as NAME.json holds it: every text a string.

Usage: yaml_read_back.py FOLDER   (exit 1, with a line per difference, when one differs)
"""
import json
import os
import re
import sys

import yaml


class Yaml12CoreLoader(yaml.SafeLoader):
    """The YAML 1.2 core schema: its nulls, booleans, integers and floats, and nothing else."""


Yaml12CoreLoader.yaml_implicit_resolvers = {}
for tag, pattern, first in [
        ("tag:yaml.org,2002:null", r"^(?:~|null|Null|NULL|)$", ["~", "n", "N", ""]),
        ("tag:yaml.org,2002:bool", r"^(?:true|True|TRUE|false|False|FALSE)$", list("tTfF")),
        ("tag:yaml.org,2002:int", r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$", list("-+0123456789")),
        ("tag:yaml.org,2002:float",
         r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$",
         list("-+.0123456789"))]:
    Yaml12CoreLoader.add_implicit_resolver(tag, re.compile(pattern), first)


def loaders():
    found = [("PyYAML safe_load", yaml.SafeLoader)]
    if hasattr(yaml, "CSafeLoader"):
        found.append(("PyYAML safe_load on libyaml", yaml.CSafeLoader))
    found.append(("YAML 1.2 core", Yaml12CoreLoader))
    return found


def differences(loaded, expected, where):
    """Where the loaded document differs from the expected one, a line each."""
    if isinstance(expected, dict):
        if not isinstance(loaded, dict):
            return [f"{where}: {loaded!r} is not a map"]
        lines = []
        for key in set(expected) | {k for k in loaded if isinstance(k, str)}:
            if key not in loaded:
                lines.append(f"{where}: the key {key!r} is missing")
            elif key not in expected:
                lines.append(f"{where}: an unexpected key {key!r}")
            else:
                lines += differences(loaded[key], expected[key], f"{where}/{key}")
        lines += [f"{where}: the key {key!r} is read as {type(key).__name__}" for key in loaded
                  if not isinstance(key, str)]
        return lines
    if isinstance(expected, list):
        if not isinstance(loaded, list) or len(loaded) != len(expected):
            return [f"{where}: {loaded!r} is not a list of {len(expected)}"]
        return [line for i, (a, b) in enumerate(zip(loaded, expected)) for line in differences(a, b, f"{where}/{i}")]
    if type(loaded) is not type(expected) or loaded != expected:
        return [f"{where}: {expected!r} is read as {loaded!r}"]
    return []


def main(folder):
    failures = []
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".yaml"):
            continue
        with open(os.path.join(folder, name), encoding="utf-8") as f:
            text = f.read()
        with open(os.path.join(folder, name[:-5] + ".json"), encoding="utf-8") as f:
            expected = json.load(f)
        for loader_name, loader in loaders():
            try:
                loaded = yaml.load(text, Loader=loader)
            except yaml.YAMLError as error:
                failures.append(f"{name}, {loader_name}: cannot be read: {str(error).splitlines()[0]}")
                continue
            except ValueError as error:  # a plain scalar taken for a number that is not one
                failures.append(f"{name}, {loader_name}: cannot be read: {error}")
                continue
            failures += [f"{name}, {loader_name}: {line}" for line in differences(loaded, expected, "")]
    for failure in failures:
        print(failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

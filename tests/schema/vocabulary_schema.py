"""The vocabulary schema foon-merge writes: a valid JSON Schema that lists the labels of
the FOON it was made from, and with which every valid annotation still validates.

Usage: vocabulary_schema.py FOON-MERGE ANNOTATION-SCHEMA FOON-FILE... -- ANNOTATION...
With FOON_ANNOTATE set to foon-annotate, the skeleton of foon-annotate --new is validated too.
Prints what is wrong; exits 1 on any.
"""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile

import jsonschema
import yaml


from yaml12 import Yaml12Loader


def index_labels(folder, kind):
    with open(os.path.join(folder, f"FOON-{kind}_index.txt"), encoding="utf-8") as f:
        return {line.rstrip("\n").split("\t")[1] for line in f if line.strip() and not line.startswith("//")}


def state_words(foons):
    """The states each FOON text file uses as a word alone, leaving out those it also uses
    with a related object ("on" of "on [plate]"): an editor offers those as keys."""
    alone, related = set(), set()
    for path in foons:
        with open(path, encoding="utf-8") as f:
            for line in f:
                fields = line.rstrip("\r\n").split("\t")
                if len(fields) < 2 or not fields[0].startswith("S"):
                    continue
                label = fields[1]
                if any(field.startswith("[") for field in fields[2:]):
                    related.add(label)
                elif not any(field.startswith("{") for field in fields[2:]):
                    alone.add(label)
    return alone - related


def consts(schema, definition):
    return schema["definitions"][definition]["anyOf"][0]["enum"]


def main(merge, annotation_schema, foons, annotations):
    problems = []
    work = tempfile.mkdtemp()
    try:
        vocabulary = os.path.join(work, "vocabulary.schema.json")
        index = os.path.join(work, "index")
        subprocess.run([merge, "-q", *foons, "--write-vocabulary-schema", vocabulary, "--write-index", index],
                       check=True, capture_output=True)
        with open(vocabulary, encoding="utf-8") as f:
            schema = json.load(f)
        jsonschema.Draft7Validator.check_schema(schema)
        for kind, definition in (("object", "object"), ("state", "state"), ("motion", "motion")):
            listed = consts(schema, definition)
            if len(listed) != len(set(listed)):
                problems.append(f"{definition}: a label listed twice")
            known = index_labels(index, kind) if kind != "state" else state_words(foons)
            # Objects include the related objects and ingredients, which the index leaves out.
            if (kind == "object" and not known <= set(listed)) or (kind != "object" and known != set(listed)):
                problems.append(f"{definition}: the labels differ from the FOON's: {sorted(known ^ set(listed))[:5]}")
        # The same state words as editor snippets, for flow lists (tests/editor checks them over LSP).
        snippets = [s["label"] for s in schema["definitions"]["state_words"]["defaultSnippets"]]
        states = consts(schema, "state")
        if snippets != [state for state in states if state in snippets] or len(snippets) < len(states) // 2:
            problems.append(f"state_words: {snippets[:5]}... are not the state labels in their order")
        known = schema["definitions"]["object"]["anyOf"][0]
        if len(known["enumDescriptions"]) != len(known["enum"]):
            problems.append("object labels: not one description each")
        counts = [int(use.split("used ")[1].split(" ")[0]) for use in known["enumDescriptions"]]
        if counts != sorted(counts, reverse=True):
            problems.append("object labels are not listed most used first")
        # Beside a copy of the annotation schema, as an editor finds it.
        shutil.copy(annotation_schema, os.path.join(work, "annotation.schema.json"))
        with open(os.path.join(work, "annotation.schema.json"), encoding="utf-8") as f:
            annotation = json.load(f)
        base = pathlib.Path(work, "annotation.schema.json").as_uri()
        validator = jsonschema.Draft7Validator(annotation, resolver=jsonschema.RefResolver(base, annotation))
        # A label the vocabulary lacks stays valid.
        unknown = {"video": {"id": "x"}, "units": [{"motion": "levitate", "inputs": [{"object": "no such thing"}],
                                                    "outputs": [{"object": "no such thing", "states": ["floating"]}]}]}
        for error in validator.iter_errors(unknown):
            problems.append(f"an unknown label is refused: {error.message}")
        if os.environ.get("FOON_ANNOTATE"):
            skeleton = os.path.join(work, "new.yaml")
            subprocess.run([os.environ["FOON_ANNOTATE"], "--new", "new", "--source", "https://example.org/v",
                            "--title", "New", "-o", skeleton], check=True)
            annotations = [*annotations, skeleton]
        for path in annotations:
            with open(path, encoding="utf-8") as f:
                document = yaml.load(f, Loader=Yaml12Loader)
            for error in validator.iter_errors(document):
                problems.append(f"{path}: /{'/'.join(map(str, error.absolute_path))}: {error.message}")
        print(f"vocabulary of {len(foons)} FOON file(s): {len(consts(schema, 'object'))} objects, "
              f"{len(consts(schema, 'state'))} states, {len(consts(schema, 'motion'))} motions; "
              f"{len(annotations)} annotations validated")
    finally:
        shutil.rmtree(work)
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    split = sys.argv.index("--")
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3:split], sys.argv[split + 1:]))

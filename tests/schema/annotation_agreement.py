"""foon-annotate and schemas/annotation.schema.json agree on which annotations are valid.

Reads each YAML file as YAML 1.2 would (only true and false are booleans), validates it
against the schema, runs foon-annotate --check on it, and compares. The few rules a JSON
Schema cannot state (duplicate keys, an end before its start, a YAML syntax error) are
checked by the tool alone: files that break only those are listed in TOOL_ONLY.

Usage: annotation_agreement.py FOON-ANNOTATE SCHEMA FILE...
"""
import json
import pathlib
import os
import subprocess
import sys

import jsonschema
import yaml

TOOL_ONLY = {"duplicate-key", "end-before-start", "yaml-syntax-error"}


from yaml12 import Yaml12Loader


def main(tool, schema_path, paths):
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    # A $ref to another file (vocabulary.schema.json) is found beside the schema, as an
    # editor finds it.
    resolver = jsonschema.RefResolver(base_uri=pathlib.Path(schema_path).resolve().as_uri(), referrer=schema)
    validator = jsonschema.Draft7Validator(schema, resolver=resolver)
    disagreements = 0
    for path in paths:
        # A golden case is its folder; a bad-input case its file name.
        case = os.path.basename(os.path.dirname(path))
        if case == "annotation":
            case = os.path.splitext(os.path.basename(path))[0]
        try:
            with open(path, encoding="utf-8") as f:
                document = yaml.load(f, Loader=Yaml12Loader)
            schema_valid = not list(validator.iter_errors(document))
        except (yaml.YAMLError, UnicodeDecodeError, RecursionError):
            schema_valid = False  # not YAML 1.2 a schema can be applied to (bad bytes, too deep)
        tool_valid = subprocess.run([tool, "--check", path], capture_output=True).returncode == 0
        if case in TOOL_ONLY:
            agree = not tool_valid  # the tool must catch what the schema cannot
        else:
            agree = schema_valid == tool_valid
        if not agree:
            disagreements += 1
            print(f"{path}: schema says {'valid' if schema_valid else 'invalid'}, "
                  f"foon-annotate says {'valid' if tool_valid else 'invalid'}")
    print(f"{len(paths)} files, {disagreements} disagreements between the schema and foon-annotate")
    return 1 if disagreements else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3:]))

"""Validates JSON files against a JSON Schema (draft-07); prints each failure, exits 1 on any.

Usage: validate.py SCHEMA FILE...
"""
import json
import pathlib
import sys

import jsonschema


def main(schema_path, paths):
    with open(schema_path, encoding="utf-8") as f:
        schema = json.load(f)
    # A $ref to another file (vocabulary.schema.json) is found beside the schema, as an
    # editor finds it.
    resolver = jsonschema.RefResolver(base_uri=pathlib.Path(schema_path).resolve().as_uri(), referrer=schema)
    validator = jsonschema.Draft7Validator(schema, resolver=resolver)
    failures = 0
    for path in paths:
        with open(path, encoding="utf-8") as f:
            document = json.load(f)
        for error in validator.iter_errors(document):
            failures += 1
            where = "/".join(str(p) for p in error.absolute_path)
            print(f"{path}: /{where}: {error.message}")
    print(f"{len(paths)} files checked, {failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))

#!/usr/bin/python3
"""Checks of the demonstrations a FOON keeps and a task tree shows (demonstrations.sh).

  demonstrations.py annotated ROOT TREE.json...   every step leads back to its annotation
  demonstrations.py clips TREE.json TREE.clips.csv  the CSV holds the JSON's rows
  demonstrations.py unit FOON.json MOTION EXPECTED.json  the unit's demonstrations, exactly
"""

import csv
import json
import re
import sys
from pathlib import Path

failures = []


def fail(message):
    failures.append(message)


def seconds(text):
    """A time as the annotations write it (m:ss, h:mm:ss, seconds), in seconds."""
    value = 0.0
    for part in text.split(":"):
        value = value * 60 + float(part)
    return value


def annotated(root, trees):
    """Each step lists each video it was annotated in, with the start and end seconds and the
    YAML line of the unit, as the annotation gives them."""
    steps = 0
    for tree_file in trees:
        tree = json.loads(Path(tree_file).read_text())
        for unit in tree["units"]:
            steps += 1
            if not unit["demonstrations"]:
                fail(f"{tree_file}: a step ({unit['motion_node']}) lists no demonstration")
            for seen in unit["demonstrations"]:
                match = re.fullmatch(r"(videos_annotations/([^/]+)\.yaml):(\d+)", seen["at"])
                if not match:
                    fail(f"{tree_file}: {seen['at']} is not an annotation's line")
                    continue
                yaml_lines = (Path(root) / match[1]).read_text().splitlines()
                line = int(match[3])
                if not yaml_lines[line - 1].lstrip().startswith("- motion:"):
                    fail(f"{seen['at']}: the line is not a unit's: {yaml_lines[line - 1]!r}")
                if seen["video_id"] != match[2]:
                    fail(f"{seen['at']}: video id {seen['video_id']}")
                source = next(l.split("source:", 1)[1].strip() for l in yaml_lines if l.strip().startswith("source:"))
                if seen["video"] != source:
                    fail(f"{seen['at']}: video {seen['video']}, the annotation says {source}")
                # The unit's own start and end, the lines after its motion.
                unit_lines = yaml_lines[line:line + 4]
                for key in ("start", "end"):
                    written = next((l.split(":", 1)[1].strip().strip('"') for l in unit_lines
                                    if l.strip().startswith(key + ":")), None)
                    if seen[key] != written or seen[key + "_s"] != seconds(written):
                        fail(f"{seen['at']}: {key} {seen[key]} ({seen[key + '_s']}), the annotation says {written}")
    if steps == 0:
        fail("no step was checked")
    print(f"{steps} steps of {len(trees)} trees each lead back to their annotation")


def json_rows(tree):
    units = tree["units"]
    order = tree["execution_order"] if tree["executable"] else range(len(units))
    rows = []
    for step, index in enumerate(order, 1):
        unit = units[index]
        for seen in unit["demonstrations"]:
            rows.append({"step": str(step), "motion": unit["motion_node"], "video": seen["video"],
                         "video_id": seen["video_id"], "start": seen["start"] or "", "end": seen["end"] or "",
                         "start_s": "" if seen["start_s"] is None else float(seen["start_s"]),
                         "end_s": "" if seen["end_s"] is None else float(seen["end_s"]), "at": seen["at"]})
    return rows


def clips(tree_file, clips_file):
    """The CSV parses (Python's csv module) to the JSON's rows, in execution order."""
    tree = json.loads(Path(tree_file).read_text())
    with open(clips_file, newline="") as f:
        rows = list(csv.DictReader(f))
    header = ["step", "motion", "inputs", "outputs", "video", "video_id", "start", "end", "start_s", "end_s", "at"]
    if rows and list(rows[0].keys()) != header:
        fail(f"{clips_file}: header {list(rows[0].keys())}")
    got = [{k: (float(v) if k.endswith("_s") and v else v) for k, v in row.items() if k not in ("inputs", "outputs")}
           for row in rows]
    if got != json_rows(tree):
        fail(f"{clips_file}: rows differ from {tree_file}:\n{got}\n{json_rows(tree)}")
    print(f"{clips_file}: {len(rows)} rows, the JSON's")
    return rows


def unit(foon_file, motion, expected_file):
    """The unit of this motion lists exactly these demonstrations."""
    foon = json.loads(Path(foon_file).read_text())
    units = [u for u in foon["functional_units"] if u["motion_node"]["motion_label"] == motion]
    expected = json.loads(Path(expected_file).read_text())
    if len(units) != 1 or units[0]["demonstrations"] != expected:
        fail(f"{foon_file}: the {motion} unit(s): {[u['demonstrations'] for u in units]}")
    else:
        print(f"{foon_file}: the {motion} unit lists its {len(expected)} demonstrations")


mode = sys.argv[1]
if mode == "annotated":
    annotated(sys.argv[2], sys.argv[3:])
elif mode == "clips":
    clips(sys.argv[2], sys.argv[3])
elif mode == "unit":
    unit(sys.argv[2], sys.argv[3], sys.argv[4])
for message in failures:
    print(message)
sys.exit(1 if failures else 0)

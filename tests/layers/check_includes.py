#!/usr/bin/env python3
"""The layers are kept by a test, not by convention: every #include "..." of the library,
the tools and python/ must be one the table of docs/architecture.md ("Includes allowed")
allows, and each library's or tool's CMake target must link (itself or through what it
links) every layer it includes. A planted upward include must fail, so the check is run on
one as well.

Usage: check_includes.py SOURCE_ROOT"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
CHECKED = ("foon", "cli", "annotator", "merger", "retriever", "python")


def folder_of(path):
    """The layer a file (or an included path) is in: foon/X/ for the library, else its
    top folder; None for a header beside its includer (no slash)."""
    parts = path.split("/")
    if len(parts) < 2:
        return None
    if parts[0] == "foon":
        return "foon/" + parts[1] + "/" if len(parts) > 2 else None
    return parts[0] + "/"


def allowed_table(architecture):
    """The rows of the table under '## Includes allowed': folder -> folders it may include."""
    text = open(architecture, encoding="utf-8").read()
    section = text.split("## Includes allowed", 1)
    if len(section) != 2:
        sys.exit(f"{architecture}: no '## Includes allowed' section")
    table = {}
    for line in section[1].split("\n## ", 1)[0].splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 2 or not cells[0].startswith("`"):
            continue
        may = set(re.findall(r"`([^`]+)`", cells[1]))
        for folder in re.findall(r"`([^`]+)`", cells[0]):
            table[folder] = may
    return table


def includes(root):
    """(file, line, included path) for every quoted include of the checked folders."""
    for top in CHECKED:
        for folder, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not name.endswith((".h", ".cc")):
                    continue
                path = os.path.join(folder, name)
                text = open(path, encoding="utf-8", errors="replace").read()
                for match in INCLUDE.finditer(text):
                    line = text.count("\n", 0, match.start()) + 1
                    yield os.path.relpath(path, root), line, match.group(1)


def upward_includes(found, table):
    problems = []
    for file, line, included in found:
        mine, theirs = folder_of(file), folder_of(included)
        if theirs is None or theirs == mine:
            continue
        if mine not in table:
            problems.append(f"{file}:{line}: the folder {mine} is not in the table of includes allowed")
        elif theirs not in table[mine]:
            problems.append(f"{file}:{line}: {mine} may not include {included} ({theirs} is not below it)")
    return problems


TARGETS = {  # folder -> the CMake file and target that builds it
    "foon/util/": ("foon/CMakeLists.txt", "foon_util"),
    "foon/core/": ("foon/CMakeLists.txt", "foon_core"),
    "foon/formats/": ("foon/CMakeLists.txt", "foon_formats"),
    "foon/meaning/": ("foon/CMakeLists.txt", "foon_meaning"),
    "foon/search/": ("foon/CMakeLists.txt", "foon_search"),
    "foon/annotation/": ("foon/CMakeLists.txt", "foon_annotation"),
    "foon/merge/": ("foon/CMakeLists.txt", "foon_merge"),
    "foon/query/": ("foon/CMakeLists.txt", "foon_query"),
    "foon/present/": ("foon/CMakeLists.txt", "foon_present"),
    "cli/": ("cli/CMakeLists.txt", "foon_cli"),
    "annotator/": ("annotator/CMakeLists.txt", "foon-annotate"),
    "merger/": ("merger/CMakeLists.txt", "foon-merge"),
    "retriever/": ("retriever/CMakeLists.txt", "foon-retrieve"),
    "python/": ("python/CMakeLists.txt", "foon_python"),
}
LINK = re.compile(r"target_link_libraries\(\s*([\w-]+)([^)]*)\)", re.S)


def unlinked_includes(root, found):
    links = {}
    for cmake in sorted({f for f, _ in TARGETS.values()} | {"retriever/CMakeLists.txt"}):
        for match in LINK.finditer(open(os.path.join(root, cmake), encoding="utf-8").read()):
            links.setdefault(match.group(1), set()).update(re.findall(r"\b(foon[\w-]*)\b", match.group(2)))
    folder_of_target = {target: folder for folder, (_, target) in TARGETS.items()}

    def reached(target, seen):
        for linked in links.get(target, ()):
            if linked not in seen:
                seen.add(linked)
                reached(linked, seen)
        return seen

    problems, said = [], set()
    for file, line, included in found:
        mine, theirs = folder_of(file), folder_of(included)
        if theirs is None or theirs == mine or mine not in TARGETS or theirs not in TARGETS:
            continue
        target = TARGETS[mine][1]
        linked = reached(target, set())
        folders = {folder_of_target.get(t) for t in linked}
        if "foon" in linked:  # the INTERFACE target of every layer
            folders |= {f for f in TARGETS if f.startswith("foon/")}
        if theirs not in folders and (target, theirs) not in said:
            said.add((target, theirs))
            problems.append(f"{file}:{line}: {target} includes {included} but links nothing that builds {theirs}")
    return problems


def main():
    root = sys.argv[1]
    table = allowed_table(os.path.join(root, "docs", "architecture.md"))
    found = list(includes(root))
    problems = upward_includes(found, table) + unlinked_includes(root, found)
    # The check itself: an include from the core up into the merge must be caught.
    planted = upward_includes([("foon/core/planted.h", 1, "foon/merge/merge.h")], table)
    if not planted:
        problems.append("an include planted in foon/core/ of foon/merge/merge.h was not caught")
    for problem in problems:
        print(problem)
    print(f"{len(found)} includes of {len(CHECKED)} folders checked against docs/architecture.md")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Every relative link of the project's Markdown pages leads somewhere: the file (or
folder) exists and, for a link with #anchor, the page has a heading of that anchor, made
as GitHub makes them (lower case; letters, digits, blanks, '-' and '_' kept, blanks to
'-'; a repeated heading gets -1, -2, ...). Links in code blocks and code spans are left
alone, and so are links to other sites.
    check_links.py SOURCE_DIR"""
import os
import re
import subprocess
import sys

root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def prose(text):
    """The text without fenced code blocks and code spans."""
    out, fenced = [], False
    for line in text.split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            out.append("")
            continue
        out.append("" if fenced else re.sub(r"`[^`]*`", "", line))
    return out


def slug(heading):
    text = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return text.replace(" ", "-")


def anchors(path):
    """The anchors of a page's headings (code spans keep their text, links their words)."""
    found, seen, fenced = set(), {}, False
    for line in open(path, encoding="utf-8").read().split("\n"):
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        match = None if fenced else re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if not match:
            continue
        raw = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", match.group(1))
        base = slug(raw)
        n = seen.get(base, 0)
        seen[base] = n + 1
        found.add(base if n == 0 else f"{base}-{n}")
    return found


def markdown_pages():
    """The tracked pages; without git (a source tarball), every page but the build's."""
    files = subprocess.run(["git", "-C", root, "ls-files", "*.md"], capture_output=True, text=True)
    if files.returncode == 0:
        return [f for f in files.stdout.split("\n") if f]
    found = []
    for folder, subfolders, names in os.walk(root):
        subfolders[:] = [s for s in subfolders if not s.startswith((".", "build"))]
        found += [os.path.relpath(os.path.join(folder, n), root) for n in names if n.endswith(".md")]
    return sorted(found)


pages = [f for f in markdown_pages() if not f.startswith("fuzz/corpus/")]
if not pages:
    sys.exit("no Markdown page found under " + root)
bad = 0
links = 0
for page in pages:
    path = os.path.join(root, page)
    for number, line in enumerate(prose(open(path, encoding="utf-8").read()), 1):
        for target in LINK.findall(line):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target):  # https:, mailto:, ...
                continue
            links += 1
            file_part, _, anchor = target.partition("#")
            goal = os.path.normpath(os.path.join(os.path.dirname(path), file_part)) if file_part else path
            if not os.path.exists(goal):
                print(f"{page}:{number}: '{target}': no file {os.path.relpath(goal, root)}")
                bad += 1
            elif anchor and (not goal.endswith(".md") or anchor not in anchors(goal)):
                print(f"{page}:{number}: '{target}': {os.path.relpath(goal, root)} has no heading #{anchor}")
                bad += 1
print(f"{links} relative links in {len(pages)} pages, {bad} broken")
sys.exit(1 if bad else 0)

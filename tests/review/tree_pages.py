"""Task tree pages (foon-retrieve --format html), opened in headless Chromium: one step a
unit of the tree, in order, what the kitchen provided, no element made of a label, and,
in a screenshot of the first 1400 x 900 pixels as the page opens, the goal node (drawn in
its own gold) in view, at least some 1500 pixels of it (a big tree is drawn small, to fit
the width: the browser's zoom enlarges it).

Usage: tree_pages.py FOON-RETRIEVE [--method M]... CASE-FOLDER...
  each folder with foon.txt (or FOON.txt), kitchen.json and goals.json (or goal_nodes.json),
  and, when there, motion.txt and utensils.txt; --method optimal when none is given.
  Chromium: $CHROMIUM or chromium
"""
import html.parser
import os
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import screenshot  # noqa: E402

GOAL_GOLD = (0xFF, 0xD5, 0x4F)  # foon/formats/dot_writer.cc's fill of the goal node
VIEWPORT = "1400,900"
# The goal's ellipse covers thousands of pixels at the scale a 35-step tree is drawn to fit
# 1400 pixels (about 2,500), and none when it is off screen or not drawn.
LEAST_GOAL_PIXELS = 1500


class Dom(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.elements = []

    def handle_starttag(self, tag, attrs):
        self.elements.append((tag, dict(attrs)))


def first_of(folder, *names):
    for name in names:
        if os.path.exists(os.path.join(folder, name)):
            return os.path.join(folder, name)
    return None


def retrieve_pages(retrieve, case, methods, out):
    command = [retrieve, "-q", "--foon", first_of(case, "foon.txt", "FOON.txt"), "--kitchen",
               os.path.join(case, "kitchen.json"), "--goals", first_of(case, "goals.json", "goal_nodes.json"),
               "--format", "html", "--review-pages", "../review", "-o", out]
    for method in methods:
        command += ["--method", method]
    for option, name in (("--motions", "motion.txt"), ("--utensils", "utensils.txt")):
        if first_of(case, name):
            command += [option, first_of(case, name)]
    subprocess.run(command, capture_output=True)


def main(retrieve, arguments):
    chromium = os.environ.get("CHROMIUM", "chromium")
    methods, cases = [], []
    while arguments:
        argument = arguments.pop(0)
        if argument == "--method":
            methods.append(arguments.pop(0))
        else:
            cases.append(argument)
    failures = []
    work = tempfile.mkdtemp()
    browser = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--user-data-dir=" + work + "/profile"]
    try:
        for number, case in enumerate(cases):
            name = os.path.basename(case.rstrip("/"))
            out = os.path.join(work, f"{number}-{name}")
            retrieve_pages(retrieve, case, methods or ["optimal"], out)
            pages = sorted(os.listdir(out)) if os.path.isdir(out) else []
            if not pages:
                failures.append(f"{name}: no page")
                continue
            for page in pages:
                # The file name holds the goal's label: quoted in the URL.
                url = "file://" + urllib.parse.quote(os.path.join(out, page))
                dumped = subprocess.run([*browser, "--dump-dom", url], capture_output=True, text=True,
                                        timeout=120).stdout
                dom = Dom()
                dom.feed(dumped)
                verdict = re.search(r'<p id="verdict">([^<]*)</p>', dumped)
                steps = [a for t, a in dom.elements if t == "li" and a.get("class") == "step"]
                counted = re.search(r"(\d+) steps?", verdict.group(1)) if verdict else None
                wanted = int(counted.group(1)) if counted else 0 if verdict else -1  # "no tree: ..." lists none
                if len(steps) != wanted:
                    failures.append(f"{name}/{page}: {len(steps)} steps listed, the verdict says {wanted}")
                if any(t in ("script", "img") for t, a in dom.elements):
                    failures.append(f"{name}/{page}: a label made an element")
                for t, a in dom.elements:
                    if t == "a" and not a.get("href", "").startswith("../review/"):
                        failures.append(f"{name}/{page}: a link out of the review pages: {a.get('href')}")
                shown = ""
                if steps:
                    goals = [a for t, a in dom.elements if t == "g" and a.get("id") == "goal"]
                    if len(goals) != 1:
                        failures.append(f"{name}/{page}: {len(goals)} goal nodes drawn, not one")
                    shot = os.path.join(work, f"{number}-{page}.png")  # one a page: never an earlier one's
                    taken = subprocess.run([*browser, "--screenshot=" + shot, "--window-size=" + VIEWPORT,
                                            "--hide-scrollbars", url], capture_output=True, timeout=120)
                    if taken.returncode != 0 or not os.path.exists(shot):
                        failures.append(f"{name}/{page}: Chromium took no screenshot (exit {taken.returncode})")
                    gold = screenshot.count_colour(shot, GOAL_GOLD) if os.path.exists(shot) else 0
                    if gold < LEAST_GOAL_PIXELS:
                        failures.append(f"{name}/{page}: the goal node shows {gold} pixels in the first "
                                        f"{VIEWPORT.replace(',', ' x ')} of the page, fewer than {LEAST_GOAL_PIXELS}")
                    shown = f", the goal in view ({gold} pixels)"
                print(f"{name}/{page}: {len(steps)} steps{shown}")
    finally:
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))

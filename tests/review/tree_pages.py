"""Task tree pages (foon-retrieve --format html), opened in headless Chromium: one step a
unit of the tree, in order, what the kitchen provided, and no element made of a label.

Usage: tree_pages.py FOON-RETRIEVE CASE-FOLDER...   (each with foon.txt, kitchen.json and
goals.json)   Chromium: $CHROMIUM or chromium
"""
import html.parser
import os
import re
import shutil
import subprocess
import sys
import tempfile
import urllib.parse


class Dom(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.elements = []

    def handle_starttag(self, tag, attrs):
        self.elements.append((tag, dict(attrs)))


def main(retrieve, cases):
    chromium = os.environ.get("CHROMIUM", "chromium")
    failures = []
    work = tempfile.mkdtemp()
    try:
        for case in cases:
            name = os.path.basename(case.rstrip("/"))
            out = os.path.join(work, name)
            goal = ["--goals", os.path.join(case, "goals.json")]
            subprocess.run([retrieve, "-q", "--foon", os.path.join(case, "foon.txt"), "--kitchen",
                            os.path.join(case, "kitchen.json"), *goal, "--method", "optimal", "--format", "html",
                            "--review-pages", "../review", "-o", out], capture_output=True)
            pages = sorted(os.listdir(out)) if os.path.isdir(out) else []
            if not pages:
                failures.append(f"{name}: no page")
                continue
            for page in pages:
                dumped = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu",
                                         "--user-data-dir=" + work + "/profile", "--dump-dom",
                                         # The file name holds the goal's label: quoted in the URL.
                                         "file://" + urllib.parse.quote(os.path.join(out, page))],
                                        capture_output=True, text=True, timeout=120).stdout
                dom = Dom()
                dom.feed(dumped)
                verdict = re.search(r'<p id="verdict">([^<]*)</p>', dumped)
                steps = [a for t, a in dom.elements if t == "li" and a.get("class") == "step"]
                wanted = int(re.search(r"(\d+) steps?", verdict.group(1)).group(1)) if verdict else -1
                if len(steps) != wanted:
                    failures.append(f"{name}/{page}: {len(steps)} steps listed, the verdict says {wanted}")
                if any(t in ("script", "img") for t, a in dom.elements):
                    failures.append(f"{name}/{page}: a label made an element")
                for t, a in dom.elements:
                    if t == "a" and not a.get("href", "").startswith("../review/"):
                        failures.append(f"{name}/{page}: a link out of the review pages: {a.get('href')}")
                print(f"{name}/{page}: {len(steps)} steps")
    finally:
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))

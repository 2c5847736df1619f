"""Review pages, opened in a real browser: foon-annotate --format html writes a page for each
annotation; headless Chromium loads it and runs its scripts; the DOM after them must have
one focusable element per object node and per motion node, each motion's link at its time
(worked out here from the YAML, not from the page; a video file named by a relative path
is the annotation's, so the page, written elsewhere, reaches it through the folders
between), each diagnostic marked on the node it concerns, every goal object (goal: true)
marked, the player a video file or a YouTube page gets, the YAML's lines numbered with no
element made of them, no element made of a label, and a screenshot that is not blank.

Usage: review_pages.py FOON-ANNOTATE ANNOTATION.yaml...   (Chromium: $CHROMIUM or chromium)
"""
import html.parser
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

import yaml


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "schema"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from yaml12 import Yaml12Loader  # noqa: E402
import screenshot  # noqa: E402


class Dom(html.parser.HTMLParser):
    """The elements of the DOM Chromium dumped: (tag, attributes), and the JSON island."""

    def __init__(self):
        super().__init__()
        self.elements, self.data, self._in_data = [], "", False

    def handle_starttag(self, tag, attrs):
        attributes = dict(attrs)
        self.elements.append((tag, attributes))
        self._in_data = tag == "script" and attributes.get("id") == "review-data"

    def handle_endtag(self, tag):
        self._in_data = False

    def handle_data(self, data):
        if self._in_data:
            self.data += data


def seconds(text):
    parts = [float(p) for p in str(text).split(":")]
    total = 0.0
    for part in parts:
        total = total * 60 + part
    return total


def as_a_browser_reads(source):
    """The URL as a browser reads it: blanks and control characters at its ends cut, tabs
    and line breaks dropped, '\\' read as '/'."""
    return re.sub(r"[\t\n\r]", "", source.strip("".join(map(chr, range(33))))).replace("\\", "/")


def is_link(source):
    read = as_a_browser_reads(source)
    if re.match(r"https?://", read, re.I):
        return True
    # "//host/clip.mp4" names another host (with the page's scheme), not a path: no link.
    return bool(re.match(r"^([^:]*$|[^:]*[/?#])", read)) and not read.startswith("//") \
        and not read.lower().startswith("javascript:")


def is_video_file(source):
    return bool(re.search(r"\.(mp4|webm|ogv|ogg|mov|m4v)$", source, re.I))


def video_url(source, base):
    """Where the page finds the video: a file named by a relative path through base, the
    way from the page's folder to the annotation's."""
    if is_video_file(source) and not re.match(r"^(https?:)?//", source, re.I) and not source.startswith("/"):
        return base + source
    return source


def expected_link(source, start, end, base=""):
    """What the page must link to: YouTube at t=, a video file with a media fragment."""
    if not is_link(source):
        return None
    source = video_url(source, base)
    if "youtube.com/" in source or "youtu.be/" in source:
        return source + ("&" if "?" in source else "?") + f"t={int(start)}"
    if is_video_file(source):
        fragment = f"#t={start:.3g}" + (f",{end:.3g}" if end is not None else "")
        return source + fragment
    return source


def youtube_id(source):
    """The id YouTube's player is given, for a watch page: letters, digits, '-', '_' only."""
    match = re.fullmatch(r"https?://(www\.|m\.)?youtube\.com/watch\?v=([A-Za-z0-9_-]{1,64})", source)
    return match.group(2) if match else None


def not_blank(png_path):
    """Whether the screenshot holds more than a few colours (a blank page has one)."""
    return len(screenshot.colours(png_path)) > 20


def main(annotate, files):
    chromium = os.environ.get("CHROMIUM", "chromium")
    work = tempfile.mkdtemp()
    failures = []
    try:
        subprocess.run([annotate, "--format", "html", "-d", work, *files], capture_output=True)
        for path in files:
            with open(path, encoding="utf-8") as f:
                document = yaml.load(f, Loader=Yaml12Loader)
            page = os.path.join(work, document["video"]["id"] + ".html")
            name = os.path.basename(path)
            if not os.path.exists(page):
                failures.append(f"{name}: no page")
                continue
            browser = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--user-data-dir=" + work + "/profile"]
            dumped = subprocess.run([*browser, "--dump-dom", "file://" + page], capture_output=True, text=True,
                                    timeout=120).stdout
            dom = Dom()
            dom.feed(dumped)
            data = json.loads(dom.data)
            by_id = {a.get("id"): (t, a) for t, a in dom.elements if a.get("id")}
            if not any(a.get("data-ready") == "true" for t, a in dom.elements if t == "body"):
                failures.append(f"{name}: the page's script did not run to its end")
            nodes = [(t, a) for t, a in dom.elements if t == "g" and a.get("data-kind")]
            objects = [a for t, a in nodes if a["data-kind"] == "object"]
            motions = [a for t, a in nodes if a["data-kind"] == "motion"]
            if len(motions) != len(document["units"]):
                failures.append(f"{name}: {len(motions)} motion nodes for {len(document['units'])} units")
            if len(objects) != len(data["objects"]) or not objects:
                failures.append(f"{name}: {len(objects)} object elements for {len(data['objects'])} object nodes")
            for attributes in objects + motions:
                if attributes.get("tabindex") != "0" or not attributes.get("aria-label"):
                    failures.append(f"{name}: node {attributes.get('id')} cannot be reached with Tab or has no label")
            source = document["video"].get("source", "")
            source = source[0] if isinstance(source, list) else source
            base = os.path.relpath(os.path.dirname(os.path.abspath(path)), work) + "/"
            base = "" if base == "./" else base
            for index, unit in enumerate(document["units"]):
                links = [a for t, a in dom.elements if t == "a" and a.get("data-unit") == f"u{index}"]
                if "start" not in unit:
                    if links:
                        failures.append(f"{name}: unit {index} has no time but a link")
                    continue
                end = seconds(unit["end"]) if "end" in unit else None
                want = expected_link(source, seconds(unit["start"]), end, base)
                got = links[0].get("href") if links else None
                if got != want:
                    failures.append(f"{name}: unit {index} links to {got!r}, not {want!r}")
            with open(path, encoding="utf-8") as f:
                yaml_lines = f.read().split("\n")
            labels = {o["id"]: o["label"] for o in data["objects"]}
            for problem in data["problems"]:
                target = problem["target"]
                if not target:
                    continue
                # The right node: the object written on the problem's line or, for a line of
                # its states, the nearest line above that names an object; or its unit.
                line = problem["line"] - 1
                while line > 0 and "object:" not in yaml_lines[line] and labels.get(target, "") not in yaml_lines[line]:
                    line -= 1
                if target.startswith("o") and labels[target] not in yaml_lines[line]:
                    failures.append(f"{name}: the problem on line {problem['line']} is put on {labels[target]!r}")
                attributes = by_id.get(target, ("", {}))[1]
                if "has-problem" not in attributes.get("class", "") or not attributes.get("data-problems"):
                    failures.append(f"{name}: the problem on line {problem['line']} is not marked on {target}")
            # The page's two, and for a YouTube video the one of YouTube's player.
            api = {"src": "https://www.youtube.com/iframe_api"}
            scripts = [a for t, a in dom.elements if t == "script" and a.get("src") != api["src"]]
            loaded = [a.get("src") for t, a in dom.elements if t == "script" and a.get("src")]
            if loaded != ([api["src"]] if youtube_id(source) else []):
                failures.append(f"{name}: the page loads {loaded}")
            if len(scripts) != 2 or any(t in ("img",) for t, a in dom.elements):
                failures.append(f"{name}: a label made an element ({len(scripts)} scripts)")
            if any(t == "a" and a.get("href", "").lower().startswith("javascript:") for t, a in dom.elements):
                failures.append(f"{name}: a javascript: link")
            if any(as_a_browser_reads(a.get(k, "")).startswith("//") for t, a in dom.elements for k in ("src", "href")):
                failures.append(f"{name}: a link or a src to another host without a scheme")
            if is_video_file(source) and is_link(source):
                if "player" not in by_id or by_id["player"][0] != "video":
                    failures.append(f"{name}: a video file's page has no player")
                elif by_id["player"][1].get("src") != video_url(source, base):
                    failures.append(f"{name}: the player plays {by_id['player'][1].get('src')!r}, "
                                    f"not {video_url(source, base)!r}")
            elif "player" in by_id:
                failures.append(f"{name}: a <video> for the source {source!r}")
            if youtube_id(source):
                box = by_id.get("youtube-player", ("", {}))[1]
                if box.get("data-youtube-id") != youtube_id(source):
                    failures.append(f"{name}: YouTube's player is given {box.get('data-youtube-id')!r}")
            elif "youtube-player" in by_id:
                failures.append(f"{name}: YouTube's player for the source {source!r}")
            goals = sorted(o.get("object") for unit in document["units"] for side in ("inputs", "outputs")
                           for o in unit.get(side, []) if o.get("goal") is True)
            marked = sorted(labels[a["id"]] for a in objects if a.get("data-goal") == "true")
            if sorted(set(goals)) != sorted(set(marked)):
                failures.append(f"{name}: the goals marked are {marked}, not {goals}")
            numbered = [a.get("id") for t, a in dom.elements if t == "li" and a.get("id", "").startswith("yaml-")]
            if numbered != [f"yaml-{n + 1}" for n in range(len(yaml_lines) - (yaml_lines[-1] == ""))]:
                failures.append(f"{name}: {len(numbered)} YAML lines shown of {len(yaml_lines)}")
            shot = os.path.join(work, document["video"]["id"] + ".png")
            subprocess.run([*browser, "--screenshot=" + shot, "--window-size=1200,900", "file://" + page],
                           capture_output=True, timeout=120)
            if not os.path.exists(shot) or not not_blank(shot):
                failures.append(f"{name}: the screenshot is blank")
            print(f"{name}: {len(objects)} objects, {len(motions)} motions, {len(data['problems'])} problems"
                  f"{', plays the file' if is_video_file(source) and is_link(source) else ''}")
    finally:
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))

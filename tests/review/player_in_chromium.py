"""The review page beside the video, in real Chromium (puppeteer-core over the DevTools
protocol): a 10 s video made here with ffmpeg, an annotation beside it that names it by a
relative path, and its page written to another folder. A click on each motion node, on a
step's row and on a step's link seeks the video to the unit's start (within 0.1 s); at set
times exactly the units the video is in carry aria-current, visibly, with their YAML
lines highlighted (the lines worked out here from the YAML); the goal is drawn gold. A
YouTube source's page still works with no network: drawn, its links at t=, no script but
the YouTube API's from elsewhere.

Usage: player_in_chromium.py FOON-ANNOTATE NODE-FOLDER [SCREENSHOT.png]
  NODE-FOLDER: where npm installs puppeteer-core (tests/review/package-lock.json).
  SCREENSHOT.png: also keep the screenshot of the page with its player (docs/review-page.png).
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402
import screenshot  # noqa: E402

# Blank lines and comments between the units belong to neither; the second unit has no
# end, so it lasts until the third starts.
ANNOTATION = """# yaml-language-server: $schema=../schemas/annotation.schema.json
video:
  id: omelette
  title: Omelette, on its clip
  source: clip.webm
units:
  - motion: crack
    start: "0:01"
    end: "0:03"
    inputs:
      - object: egg
        states: [whole]
    outputs:
      - object: egg
        states: [cracked, {in: bowl}]

  # beaten in the bowl
  - motion: whisk
    start: "0:04"
    inputs:
      - object: whisk
        in_motion: true
      - object: egg
        states: [cracked, {in: bowl}]
    outputs:
      - object: egg
        states: [beaten, {in: bowl}]
      - object: whisk
  - motion: fry
    start: "0:06.5"
    end: "0:09"
    inputs:
      - object: egg
        states: [beaten, {in: bowl}]
    outputs:
      - object: omelette
        goal: true
        states: [cooked, {in: frying pan}]
"""

YOUTUBE = """video:
  id: omelette-on-youtube
  source: https://www.youtube.com/watch?v=dQw4w9WgXcQ
units:
  - motion: crack
    start: "0:01"
    end: "0:03"
    inputs: [{object: egg, states: [whole]}]
    outputs: [{object: egg, states: [cracked]}]
"""


def unit_lines(text):
    """Each unit's first and last line: from its '- motion:' to its last line that is not
    blank or a comment before the next one."""
    lines = text.split("\n")
    starts = [n + 1 for n, line in enumerate(lines) if line.startswith("  - motion:")]
    ranges = []
    for i, first in enumerate(starts):
        stop = starts[i + 1] if i + 1 < len(starts) else len(lines) + 1
        last = max(n for n in range(first, stop) if lines[n - 1].strip() and not lines[n - 1].strip().startswith("#"))
        ranges.append([first, last])
    return ranges


def main(annotate, node_folder, keep_screenshot=None):
    annotate = os.path.abspath(annotate)
    folder = browser.puppeteer_in(node_folder)
    if not folder:
        return browser.SKIPPED
    work = tempfile.mkdtemp()
    try:
        os.makedirs(os.path.join(work, "videos"))
        os.makedirs(os.path.join(work, "pages"))
        browser.make_video(os.path.join(work, "videos", "clip.webm"))
        annotation = os.path.join(work, "videos", "omelette.yaml")
        with open(annotation, "w", encoding="utf-8") as f:
            f.write(ANNOTATION)
        youtube = os.path.join(work, "videos", "youtube.yaml")
        with open(youtube, "w", encoding="utf-8") as f:
            f.write(YOUTUBE)
        page = os.path.join(work, "pages", "omelette.html")
        youtube_page = os.path.join(work, "pages", "youtube.html")
        for source, out in ((annotation, page), (youtube, youtube_page)):
            # Named from the work folder, as an annotator names them (the page shows the name).
            written = subprocess.run([annotate, "--format", "html", os.path.relpath(source, work), "-o",
                                      os.path.relpath(out, work)], capture_output=True, text=True, cwd=work)
            if written.returncode != 0:
                print("FAIL foon-annotate:", written.stderr)
                return 1
        ranges = unit_lines(ANNOTATION)
        starts = [1.0, 4.0, 6.5]
        # The units the video is in at each time: [start, end), the second until the third.
        spans = [(1.0, 3.0), (4.0, 6.5), (6.5, 9.0)]
        times = []
        for t in (0.5, 1.0, 2.2, 3.5, 4.0, 5.9, 6.5, 8.99, 9.5):
            current = [f"u{i}" for i, (start, end) in enumerate(spans) if start <= t < end]
            lines = sorted(n for i, (first, last) in enumerate(ranges) if f"u{i}" in current
                           for n in range(first, last + 1))
            times.append({"t": t, "current": current, "lines": lines})
        expected = {
            "page": "file://" + page,
            "youtube_page": "file://" + youtube_page,
            "video_src": "../videos/clip.webm",
            "units": [{"id": f"u{i}", "start": start} for i, start in enumerate(starts)],
            "times": times,
            "goal": "omelette",
            "screenshot": os.path.join(work, "page.png"),
            "screenshot_time": 4.6,
        }
        with open(os.path.join(work, "expected.json"), "w", encoding="utf-8") as f:
            json.dump(expected, f)
        code = browser.run_checks(folder, "player_checks.cjs", os.path.join(work, "expected.json"))
        shot = expected["screenshot"]
        if code == 0 and not (os.path.exists(shot) and len(screenshot.colours(shot)) > 20):
            print("FAIL the screenshot of the page with its player is blank")
            code = 1
        if code == 0 and keep_screenshot:
            shutil.copy(shot, keep_screenshot)
        if code == 0:
            print(f"{len(starts)} units: each click seeks to its start, the current unit marked at {len(times)} times")
        return code
    finally:
        shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))

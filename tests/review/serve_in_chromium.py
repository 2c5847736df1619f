"""foon-annotate --serve, over HTTP and in real Chromium (puppeteer-core): a folder with
an annotation, the 10 s video it names (made here with ffmpeg), its labels file and a file
that is no annotation. The server says where it is on its first line; serves the index,
the page, its version and the video (byte ranges exact, 416 past the end), and nothing
else: 404 for the YAML, the other files, "../", "%2e%2e", absolute paths; 403 for another
Host. In Chromium, a unit appended to the file appears in the open page within 2 s without
a reload (a window property set before survives, the player's position and the scroll
stay); a save that does not read shows its problem at the line foon-annotate --check
names, beside the last drawing marked old; the file mended, the page is current again.
SIGTERM and SIGINT stop the server with exit 0, its port closed.

Usage: serve_in_chromium.py FOON-ANNOTATE NODE-FOLDER
"""
import http.client
import json
import os
import re
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402

ANNOTATION = """video:
  id: omelette
  title: Omelette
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
  - motion: whisk
    start: "0:04"
    end: "0:06"
    inputs:
      - object: egg
        states: [cracked, {in: bowl}]
    outputs:
      - object: egg
        states: [beaten, {in: bowl}]
""" + "".join(f"""  - motion: chop
    start: "0:06.{2 * i + 1}"
    end: "0:06.{2 * i + 2}"
    inputs:
      - object: herb {i}
        states: [whole]
    outputs:
      - object: herb {i}
        states: [chopped]
""" for i in range(3))

# Appended while the page is open: a new motion.
NEW_UNIT = """  - motion: garnish
    start: "0:09"
    end: "0:10"
    inputs:
      - object: egg
        states: [beaten, {in: bowl}]
    outputs:
      - object: egg
        states: [garnished, {in: bowl}]
"""
# Then a save that does not read: a unit whose inputs are no list.
BROKEN = """  - motion: serve
    inputs: not a list
    outputs: [{object: plate}]
"""


def start(annotate, *arguments):
    """The server and the port its first line names."""
    server = subprocess.Popen([annotate, "--serve", *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if not select.select([server.stdout], [], [], 30)[0]:
        server.kill()
        raise RuntimeError("the server said nothing for 30 s")
    first = server.stdout.readline().decode()
    match = re.fullmatch(r"serving http://127\.0\.0\.1:(\d+)/\n", first)
    if not match:
        server.kill()
        raise RuntimeError(f"the server's first line is {first!r}")
    return server, int(match.group(1))


def get(port, target, headers=None, method="GET"):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    connection.putrequest(method, target, skip_host=True, skip_accept_encoding=True)
    for name, value in {"Host": f"127.0.0.1:{port}", **(headers or {})}.items():
        connection.putheader(name, value)
    connection.endheaders()
    response = connection.getresponse()
    body = response.read()
    connection.close()
    return response.status, dict(response.getheaders()), body


def stopped(server, port, how):
    """Whether the signal stops the server with exit 0 and closes its port."""
    server.send_signal(how)
    try:
        code = server.wait(timeout=10)
    except subprocess.TimeoutExpired:
        server.kill()
        return f"{how.name} did not stop the server"
    if code != 0:
        return f"{how.name}: exit {code}"
    try:
        socket.create_connection(("127.0.0.1", port), timeout=2).close()
        return f"{how.name}: port {port} still open"
    except OSError:
        return None


def http_checks(port, video):
    failures = []
    status, headers, body = get(port, "/")
    if status != 200 or b'href="omelette.html"' not in body or b"labels" in body:
        failures.append(f"/: {status}, {body[:300]!r}")
    status, headers, body = get(port, "/omelette.html")
    if status != 200 or not headers.get("Content-Type", "").startswith("text/html") or b'data-live="/omelette.version"' not in body:
        failures.append(f"/omelette.html: {status} {headers.get('Content-Type')}")
    if b'src="/video/omelette.webm"' not in body:
        failures.append("the page does not play /video/omelette.webm")
    status, headers, body = get(port, "/omelette.version")
    if (status, body) != (200, b"1\n"):
        failures.append(f"/omelette.version: {status} {body!r}")
    size = len(video)
    for wanted, first, last in (("bytes=100-199", 100, 199), ("bytes=-10", size - 10, size - 1),
                                (f"bytes={size - 5}-", size - 5, size - 1)):
        status, headers, body = get(port, "/video/omelette.webm", {"Range": wanted})
        if (status, headers.get("Content-Range"), body) != (206, f"bytes {first}-{last}/{size}", video[first:last + 1]):
            failures.append(f"Range {wanted}: {status} {headers.get('Content-Range')}, {len(body)} bytes")
    status, headers, body = get(port, "/video/omelette.webm")
    if (status, headers.get("Accept-Ranges"), headers.get("Content-Type"), body) != (200, "bytes", "video/webm", video):
        failures.append(f"the whole video: {status} {headers}, {len(body)} bytes of {size}")
    status, headers, _ = get(port, "/video/omelette.webm", {"Range": f"bytes={size}-"})
    if (status, headers.get("Content-Range")) != (416, f"bytes */{size}"):
        failures.append(f"a range past the end: {status} {headers.get('Content-Range')}")
    for target in ("/omelette.yaml", "/clip.webm", "/secret.txt", "/labels.html", "/../secret.txt",
                   "/%2e%2e/secret.txt", "/%2E%2E%2Fsecret.txt", "/video/../secret.txt", "/video/%2e%2e/secret.txt",
                   "/video/omelette.webm/../../secret.txt", "//etc/passwd", "/etc/passwd", "/omelette.html/x",
                   "/video/labels.webm", "/index.html/../secret.txt", "\\secret.txt",
                   f"http://127.0.0.1:{port}/secret.txt"):
        status, _, body = get(port, target)
        if status != 404 or b"secret" in body:
            failures.append(f"{target}: {status}, not 404")
    status, _, _ = get(port, "/omelette.html", {"Host": "evil.example"})
    if status != 403:
        failures.append(f"another Host: {status}, not 403")
    status, _, _ = get(port, "/", method="POST")
    if status != 405:
        failures.append(f"POST: {status}, not 405")
    return failures


def main(annotate, node_folder):
    folder = browser.puppeteer_in(node_folder)
    if not folder:
        return browser.SKIPPED
    work = tempfile.mkdtemp()
    failures = []
    server = None
    try:
        corpus = os.path.join(work, "corpus")
        os.makedirs(corpus)
        browser.make_video(os.path.join(corpus, "clip.webm"))
        with open(os.path.join(corpus, "clip.webm"), "rb") as f:
            video = f.read()
        annotation = os.path.join(corpus, "omelette.yaml")
        with open(annotation, "w", encoding="utf-8") as f:
            f.write(ANNOTATION)
        with open(os.path.join(corpus, "labels.yaml"), "w", encoding="utf-8") as f:
            f.write("objects:\n  eggs: egg\n")
        with open(os.path.join(work, "secret.txt"), "w", encoding="utf-8") as f:
            f.write("secret\n")
        shutil.copy(os.path.join(work, "secret.txt"), corpus)
        # Where foon-annotate --check puts the broken save's error: the page must show it there.
        broken = os.path.join(work, "broken.yaml")
        with open(broken, "w", encoding="utf-8") as f:
            f.write(ANNOTATION + NEW_UNIT + BROKEN)
        checked = subprocess.run([annotate, "--check", broken], capture_output=True, text=True)
        error_lines = sorted({int(m) for m in re.findall(r": error: [^:]*:(\d+):\d+:", checked.stderr)})
        if checked.returncode != 3 or not error_lines:
            failures.append(f"the broken save checks as {checked.returncode}: {checked.stderr}")

        server, port = start(annotate, corpus)
        failures += http_checks(port, video)
        expected = {"page": f"http://127.0.0.1:{port}/omelette.html", "file": annotation,
                    "new_unit": NEW_UNIT, "broken": BROKEN, "error_lines": error_lines}
        with open(os.path.join(work, "expected.json"), "w", encoding="utf-8") as f:
            json.dump(expected, f)
        if browser.run_checks(folder, "serve_checks.cjs", os.path.join(work, "expected.json")) != 0:
            failures.append("the live page, in Chromium (above)")
        problem = stopped(server, port, signal.SIGTERM)
        if problem:
            failures.append(problem)
        # Ctrl-C, on a port given.
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            free = probe.getsockname()[1]
        server, port = start(annotate, "--port", str(free), annotation)
        if port != free:
            failures.append(f"--port {free} serves on {port}")
        problem = stopped(server, port, signal.SIGINT)
        if problem:
            failures.append(problem)
        server = None
    finally:
        if server and server.poll() is None:
            server.kill()
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    if not failures:
        print("served: index, page, version, video ranges, 404 elsewhere; live update, broken save, SIGTERM, SIGINT")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))

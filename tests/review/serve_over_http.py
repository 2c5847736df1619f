"""foon-annotate --serve over plain HTTP, no browser (serve_in_chromium.py drives one): what
the server's one thread must never wait for. A page whose dot is still drawing when SIGTERM
or SIGINT comes: the server ends at once with exit 0, and that dot is killed, not left
running (a dot that never draws is put first on PATH). An annotation replaced by a FIFO:
its page says so, and the other pages answer. HEAD of a video says what GET would
(Accept-Ranges, the length, the range); a request that is no HTTP is 400, one whose line
or headers are over 8 KiB 431, one with a body over 1 MB 413, each then closed.

Usage: serve_over_http.py FOON-ANNOTATE
"""
import http.client
import os
import re
import select
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

ANNOTATION = """video: {{id: {name}, source: clip.webm}}
units:
  - motion: crack
    inputs: [{{object: egg, states: [whole]}}]
    outputs: [{{object: egg, states: [cracked]}}]
"""


def start(annotate, *arguments, env=None):
    """The server and the port its first line names."""
    server = subprocess.Popen([annotate, "--serve", *arguments], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              env=env)
    if not select.select([server.stdout], [], [], 30)[0]:
        server.kill()
        raise RuntimeError("the server said nothing for 30 s")
    first = server.stdout.readline().decode()
    match = re.fullmatch(r"serving http://127\.0\.0\.1:(\d+)/\n", first)
    if not match:
        server.kill()
        raise RuntimeError(f"the server's first line is {first!r}")
    return server, int(match.group(1))


def request(port, target, method="GET", headers=None, timeout=10):
    connection = http.client.HTTPConnection("127.0.0.1", port, timeout=timeout)
    connection.request(method, target, headers={"Host": f"127.0.0.1:{port}", **(headers or {})})
    response = connection.getresponse()
    body = response.read()
    connection.close()
    return response.status, dict(response.getheaders()), body


def running(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True


def stops_while_drawing(annotate, corpus, work, how):
    """None when the signal ends the server at once, exit 0, its dot killed; else what went wrong."""
    fake = os.path.join(work, "slow-dot")
    os.makedirs(fake, exist_ok=True)
    pid_file = os.path.join(work, "dot.pid")
    if os.path.exists(pid_file):
        os.remove(pid_file)
    with open(os.path.join(fake, "dot"), "w", encoding="utf-8") as f:
        f.write(f"#!/bin/sh\necho $$ >'{pid_file}'\nexec sleep 60\n")
    os.chmod(os.path.join(fake, "dot"), 0o755)
    env = dict(os.environ, PATH=fake + os.pathsep + os.environ.get("PATH", ""))
    server, port = start(annotate, corpus, env=env)
    dot = None
    try:
        # The page's request waits for dot; the signal comes while it draws.
        def ask():
            try:
                request(port, "/a.html", timeout=90)
            except OSError:
                pass  # the server stopped before it answered

        asking = threading.Thread(target=ask, daemon=True)
        asking.start()
        for _ in range(100):
            if os.path.exists(pid_file) and open(pid_file, encoding="utf-8").read().strip():
                dot = int(open(pid_file, encoding="utf-8").read())
                break
            time.sleep(0.05)
        if dot is None:
            return f"{how.name}: the page's dot never ran"
        began = time.monotonic()
        server.send_signal(how)
        try:
            code = server.wait(timeout=5)
        except subprocess.TimeoutExpired:
            return f"{how.name} while dot draws: the server did not stop within 5 s (it waits for dot)"
        if code != 0:
            return f"{how.name} while dot draws: exit {code}"
        time.sleep(0.1)
        if running(dot):
            return f"{how.name}: the server stopped, its dot still runs"
        print(f"{how.name} while dot draws: stopped in {time.monotonic() - began:.2f} s, dot killed")
        return None
    finally:
        if server.poll() is None:
            server.kill()
        if dot and running(dot):
            os.kill(dot, signal.SIGKILL)


def fifo_checks(annotate, corpus):
    failures = []
    server, port = start(annotate, corpus)
    try:
        status, _, body = request(port, "/a.html")
        if status != 200 or b"<figure" not in body:
            failures.append(f"/a.html before: {status}")
        os.remove(os.path.join(corpus, "a.yaml"))
        os.mkfifo(os.path.join(corpus, "a.yaml"))
        try:
            status, _, body = request(port, "/a.html", timeout=5)
            if status != 200 or b"is a FIFO, not a regular file" not in body or b'class="old"' not in body:
                failures.append(f"/a.html as a FIFO: {status}, {body[:200]!r}")
            status, _, _ = request(port, "/b.html", timeout=5)
            if status != 200:
                failures.append(f"/b.html beside the FIFO: {status}")
        except OSError as error:
            failures.append(f"a FIFO in a.yaml's place: {error} (the server blocked opening it)")
        os.remove(os.path.join(corpus, "a.yaml"))
        with open(os.path.join(corpus, "a.yaml"), "w", encoding="utf-8") as f:
            f.write(ANNOTATION.format(name="a"))
    finally:
        server.kill()
        server.wait()
    return failures


def raw(port, data):
    """The status line of the answer to bytes sent as they are, and whether the server then
    closed the connection."""
    with socket.create_connection(("127.0.0.1", port), timeout=10) as connection:
        connection.sendall(data)
        answer = b""
        while True:
            part = connection.recv(65536)
            if not part:
                return answer.split(b"\r\n", 1)[0].decode(), True
            answer += part
            if b"\r\n\r\n" in answer and len(answer) > 2000:
                return answer.split(b"\r\n", 1)[0].decode(), False


def http_checks(annotate, corpus):
    failures = []
    server, port = start(annotate, corpus)
    host = f"Host: 127.0.0.1:{port}\r\n".encode()
    try:
        # HEAD tells a player what GET would: the size, and that parts may be asked for.
        status, headers, body = request(port, "/video/a.webm", method="HEAD")
        if (status, headers.get("Accept-Ranges"), headers.get("Content-Length"), body) != (200, "bytes", "10", b""):
            failures.append(f"HEAD of the video: {status} {headers}")
        status, headers, _ = request(port, "/video/a.webm", method="HEAD", headers={"Range": "bytes=2-4"})
        if (status, headers.get("Accept-Ranges"), headers.get("Content-Range")) != (206, "bytes", "bytes 2-4/10"):
            failures.append(f"HEAD of a range: {status} {headers}")
        status, headers, _ = request(port, "/a.html", method="HEAD")
        if (status, headers.get("Cache-Control"), headers.get("X-Content-Type-Options")) != (200, "no-store",
                                                                                              "nosniff"):
            failures.append(f"HEAD of a page: {status} {headers}")
        # Requests that cannot be read are answered, then the connection closed.
        for what, data, want in (
                ("no HTTP", b"GARBAGE\r\n\r\n", "HTTP/1.1 400 Bad Request"),
                ("a bad header", b"GET / HTTP/1.1\r\n" + host + b"No colon here\r\n\r\n", "HTTP/1.1 400 Bad Request"),
                ("headers of 9 KiB", b"GET / HTTP/1.1\r\n" + host + b"X-Long: " + b"a" * 9216 + b"\r\n\r\n",
                 "HTTP/1.1 431 Request Header Fields Too Large"),
                ("a target of 9 KiB", b"GET /" + b"a" * 9216 + b" HTTP/1.1\r\n" + host + b"\r\n",
                 "HTTP/1.1 431 Request Header Fields Too Large"),
                ("a body of 2 MB", b"GET / HTTP/1.1\r\n" + host + b"Content-Length: 2000000\r\n\r\n",
                 "HTTP/1.1 413 Payload Too Large")):
            line, closed = raw(port, data)
            if (line, closed) != (want, True):
                failures.append(f"{what}: {line!r}{'' if closed else ', the connection left open'}, not {want!r}")
        status, _, _ = request(port, "/a.html")
        if status != 200:
            failures.append(f"after them, /a.html: {status}")
    finally:
        server.kill()
        server.wait()
    return failures


def main(annotate):
    work = tempfile.mkdtemp()
    failures = []
    try:
        corpus = os.path.join(work, "corpus")
        os.makedirs(corpus)
        for name in ("a", "b"):
            with open(os.path.join(corpus, f"{name}.yaml"), "w", encoding="utf-8") as f:
                f.write(ANNOTATION.format(name=name))
        with open(os.path.join(corpus, "clip.webm"), "wb") as f:
            f.write(b"0123456789")
        failures += http_checks(annotate, corpus)
        for how in (signal.SIGTERM, signal.SIGINT):
            problem = stops_while_drawing(annotate, corpus, work, how)
            if problem:
                failures.append(problem)
        failures += fifo_checks(annotate, corpus)
    finally:
        shutil.rmtree(work)
    for failure in failures:
        print("FAIL", failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))

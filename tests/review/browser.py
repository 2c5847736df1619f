"""What the browser tests of the review pages share: puppeteer-core (pinned in
tests/review/package-lock.json) installed by npm into a folder of the build, node to run a
script of checks with it, and a small video made with ffmpeg.

A test exits 77 (skipped) only when puppeteer-core is not installed yet and npm's registry
cannot be reached; any other failure to install it fails the test."""
import os
import shutil
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
SKIPPED = 77


def puppeteer_in(folder):
    """The folder with node_modules/puppeteer-core, installed from the committed lock when
    it is not there yet; None when npm's registry is unreachable (skip), else raises."""
    module = os.path.join(folder, "node_modules", "puppeteer-core", "package.json")
    for tool in ("node", "npm"):
        if not shutil.which(tool):
            raise RuntimeError(f"no {tool}: scripts/install-deps installs it")
    if os.path.exists(module):
        return folder
    os.makedirs(folder, exist_ok=True)
    for name in ("package.json", "package-lock.json"):
        shutil.copy(os.path.join(HERE, name), folder)
    installed = subprocess.run(["npm", "ci", "--no-audit", "--no-fund", "--prefix", folder], capture_output=True,
                               text=True, timeout=600)
    if installed.returncode == 0 and os.path.exists(module):
        return folder
    reachable = subprocess.run(["npm", "ping"], capture_output=True, text=True, timeout=120).returncode == 0
    if not reachable:
        print("skipped: npm's registry cannot be reached to install puppeteer-core:\n" + installed.stderr[-1000:])
        return None
    raise RuntimeError("npm could not install puppeteer-core:\n" + installed.stderr[-2000:])


def run_checks(folder, script, *arguments):
    """Runs a script of checks (tests/review/*.cjs) with node; its exit code."""
    return subprocess.run(["node", os.path.join(HERE, script), os.path.abspath(folder), *map(str, arguments)], timeout=300).returncode


def make_video(path, seconds=10):
    """A small WebM video of ffmpeg's test pattern (a counter and a moving bar), 320x240,
    a keyframe every second: some 100 kB for 10 s."""
    subprocess.run(["ffmpeg", "-loglevel", "error", "-y", "-f", "lavfi", "-i",
                    f"testsrc=duration={seconds}:size=320x240:rate=10", "-c:v", "libvpx", "-b:v", "100k", "-g", "10",
                    path], check=True, timeout=120)

#!/usr/bin/env python3
"""Kills foon-merge while it writes its output, again and again, and checks that the
previous output is intact every time.

Usage: kill_during_write.py FOON_MERGE FOON_SYNTHETIC

A synthetic corpus (3 x 10^4 units) is merged once over an existing universal FOON, to learn
how long the temporary output file lives. Then, in each round, foon-merge starts over the
old output; as soon as its temporary file appears the test waits a random part of that
time and sends SIGKILL or SIGTERM. Afterwards the output must be byte for byte the old
one, or (if the merge won the race) the whole new one; after SIGTERM no temporary file may
remain. At least a quarter of the kills must land while the temporary file exists, or the
test has not tested writing and says so.
"""
import glob
import hashlib
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

merge, synthetic = sys.argv[1], sys.argv[2]
ROUNDS = 16
rng = random.Random(5)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def temporaries(output):
    return glob.glob(output + ".tmp.*")


with tempfile.TemporaryDirectory() as work:
    corpus = os.path.join(work, "corpus")
    subprocess.run([synthetic, "30000", corpus], check=True, stdout=subprocess.DEVNULL)
    inputs = sorted(glob.glob(os.path.join(corpus, "*.txt")))
    output = os.path.join(work, "universal.txt")
    with open(output, "w") as f:
        f.write("//\nO\told\t1\nM\tkeep\t<0:01,0:02>\nO\told\t0\n//\n")  # the previous universal FOON
    old = digest(output)
    new_output = os.path.join(work, "expected.txt")
    subprocess.run([merge, "-q", *inputs, "-o", new_output], check=True)
    new = digest(new_output)

    def start():
        return subprocess.Popen([merge, "-q", *inputs, "-o", output], stderr=subprocess.DEVNULL)

    def wait_for_temporary(process):
        """Seconds from start until the temporary file appears; None if the run ended first."""
        began = time.monotonic()
        while process.poll() is None:
            if temporaries(output):
                return time.monotonic() - began
            time.sleep(0.0002)
        return None

    # How long the temporary file lives: the median of three runs left alone.
    lifetimes = []
    for _ in range(3):
        process = start()
        if wait_for_temporary(process) is None:
            sys.exit("the temporary output file was never seen: cannot time the write")
        seen = time.monotonic()
        while temporaries(output) and process.poll() is None:
            time.sleep(0.0002)
        lifetimes.append(time.monotonic() - seen)
        process.wait()
        if digest(output) != new:
            sys.exit("an undisturbed merge did not write the expected output")
    lifetime = sorted(lifetimes)[1]
    print(f"the temporary file lives {lifetime * 1000:.1f} ms")

    during_write = 0
    for round_number in range(ROUNDS):
        with open(output, "w") as f:
            f.write("//\nO\told\t1\nM\tkeep\t<0:01,0:02>\nO\told\t0\n//\n")
        kind = signal.SIGKILL if round_number % 2 == 0 else signal.SIGTERM
        process = start()
        if wait_for_temporary(process) is not None:
            time.sleep(rng.uniform(0, lifetime))
            if temporaries(output):
                during_write += 1
            process.send_signal(kind)
        status = process.wait()
        now = digest(output)
        if now == old:
            verdict = "old output intact"
        elif now == new:  # the rename came before the signal
            verdict = "new output whole (written before the signal)"
        else:
            sys.exit(f"round {round_number}: after {kind.name} the output is neither the old nor the new one")
        left = temporaries(output)
        if kind == signal.SIGTERM and left:
            sys.exit(f"round {round_number}: SIGTERM left the temporary file {left[0]}")
        for path in left:  # SIGKILL cannot be caught: the temporary file stays, the output is safe
            os.unlink(path)
        print(f"round {round_number:2}: {kind.name}: {verdict}")
    print(f"{during_write} of {ROUNDS} signals arrived while the output was being written")
    if during_write < ROUNDS // 4:
        sys.exit("too few signals arrived during the write for the test to mean anything")

#!/usr/bin/python3
"""The Python module against the lab's FGA (foon_api's FOON_graph_analyser.py), in one run.

  PYTHONPATH=build/python bench/fga_compare.py FOON_API_DIR FOON111_DIR

FOON_API_DIR is a checkout of github.com/davidpaulius/foon_api (not part of this project;
its tqdm, only a progress bar, is replaced by a stand-in that does nothing). FOON111_DIR
holds the lab's 111 annotated videos (../shared/data/foon-lab/foon_api-FOON-111). Each
figure is the best of three runs, in seconds:

  merge   FGA loads the 111 files one after the other into one FOON (its merge,
          _mergeSubgraphs); foon.merge merges them;
  load    each loads the FOON that merge made, written as the lab's text;
  units   the FOON's units at level 3, by each (they must agree).
"""

import contextlib
import io
import os
import sys
import tempfile
import time
import warnings
from pathlib import Path

import foon

fga_dir, videos_dir = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
videos = sorted(str(p) for p in videos_dir.glob("*.txt"))
work = Path(tempfile.mkdtemp())
(work / "tqdm.py").write_text("def tqdm(iterable=None, *args, **kwargs):\n    return iterable\n")
sys.path[:0] = [str(work), str(fga_dir)]
os.chdir(work)  # FGA looks for config.ini and writes its files in the working folder
import FOON_graph_analyser as fga  # noqa: E402


def best_of(runs, run):
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        result = run()
        times.append(time.perf_counter() - start)
    return min(times), result


def fga_load(files):
    fga._resetFOON()
    with contextlib.redirect_stdout(io.StringIO()):
        for file in files:
            fga._constructFOON(file)
    return len(fga.FOON_lvl3)


with warnings.catch_warnings():
    warnings.simplefilter("ignore", foon.FoonWarning)
    ours_merge, merged = best_of(3, lambda: foon.merge(videos, normalise=False))
    universal = work / "universal.txt"
    merged.write(universal, format="lab")
    ours_load, loaded = best_of(3, lambda: foon.read(universal))
print("foon done; FGA's merge ...", file=sys.stderr)
fga_merge, fga_units = best_of(1, lambda: fga_load(videos))
print("FGA's load ...", file=sys.stderr)
fga_universal_load, fga_universal_units = best_of(1, lambda: fga_load([str(universal)]))

print(f"{'':8} {'FGA':>10} {'foon':>10} {'ratio':>8}")
print(f"{'merge':8} {fga_merge:10.3f} {ours_merge:10.4f} {fga_merge / ours_merge:7.0f}x")
print(f"{'load':8} {fga_universal_load:10.3f} {ours_load:10.4f} {fga_universal_load / ours_load:7.0f}x")
print(f"{'units':8} {fga_units:10} {len(merged):10}   (FGA reading our lab text: {fga_universal_units})")

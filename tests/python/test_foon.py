"""The Python module against the tools: the same FOONs, trees and diagnostics.

Run by ctest (python.module) with PYTHONPATH at the built module, FOON_TOOLS at the
build folder (its foon-* tools) and FOON_DATA_DIR at ../shared/data; the tests that need
the data are skipped without it unless FOON_REQUIRE_DATASET is set (.ci/run sets it).
"""

import json
import os
import re
import subprocess
import sys
import threading
import warnings
from pathlib import Path

import pytest

import foon

ROOT = Path(__file__).resolve().parents[2]
TOOLS = Path(os.environ.get("FOON_TOOLS", ROOT / "build"))
DATA = Path(os.environ.get("FOON_DATA_DIR", ROOT.parent / "shared" / "data"))
COURSE = DATA / "foon-assignment"
TEA = ROOT / "examples" / "tea"


def tool(name):
    folder = {"foon-annotate": "annotator", "foon-merge": "merger", "foon-retrieve": "retriever"}[name]
    return str(TOOLS / folder / name)


def need_course():
    if not (COURSE / "FOON.txt").is_file():
        if os.environ.get("FOON_REQUIRE_DATASET"):
            pytest.fail(f"the course's data is missing: {COURSE}")
        pytest.skip(f"the course's data is missing: {COURSE}")


def without_seconds(document):
    """A tree's JSON without the seconds its search took, which no two runs share."""
    tree = json.loads(document)
    tree["statistics"].pop("seconds")
    return tree


def goals_of(path):
    """The goals of a goals file as the module takes them."""
    return foon.read_objects(path)


# ---- Reading and writing ----


def test_a_foon_reads_as_its_units_with_their_objects():
    f = foon.read(TEA / "foon.txt")
    assert len(f) == 2
    units = list(f.units())
    assert [u.motion for u in units] == ["boil", "pour"]
    boil = units[0]
    assert [o.label for o in boil.inputs] == ["water", "stove"]
    assert boil.inputs[0].states == ["cold", "in [kettle]"]
    assert boil.inputs[0].container == "kettle"
    assert units[1].inputs[1].states == ["contains {tea bag}"]
    assert units[1].inputs[1].ingredients == ["tea bag"]
    assert (boil.start, boil.end) == ("Assumed", "Assumed")
    assert [s.file for s in boil.sources] == [str(TEA / "foon.txt")]
    assert f[-1] == units[1]
    with pytest.raises(IndexError):
        f[2]


@pytest.mark.parametrize("format", ["idless", "lab", "json", "pack"])
def test_every_lossless_format_written_reads_back_as_the_same_units(tmp_path, format):
    f = foon.read(TEA / "foon.txt")
    path = tmp_path / "tea.out"
    f.write(path, format=format)
    again = foon.read(path)
    # (Objects compared by repr: the lab text gives every node an id, which == compares.)
    assert [(u.motion, repr(u.inputs), repr(u.outputs), u.start, u.end) for u in again.units()] == \
        [(u.motion, repr(u.inputs), repr(u.outputs), u.start, u.end) for u in f.units()]


def test_a_format_named_wins_over_the_extension(tmp_path):
    f = foon.read(TEA / "foon.txt")
    f.write(tmp_path / "tea.txt", format="lab")
    assert (tmp_path / "tea.txt").read_text().startswith("O0\twater\t0\nS0\tcold\n")
    with pytest.raises(ValueError, match="format: 'pdf' is not one of idless, lab, assignment"):
        f.write(tmp_path / "tea.x", format="pdf")


@pytest.mark.parametrize("extension", [".txt", ".json", ".foonpack", ".dot"])
def test_a_merge_written_is_foon_merges_bytes(tmp_path, extension):
    subprocess.run([tool("foon-merge"), "-q", str(TEA / "foon.txt"), "-o", str(tmp_path / ("tool" + extension))],
                   check=True)
    foon.merge([TEA / "foon.txt"]).write(tmp_path / ("python" + extension))
    assert (tmp_path / ("python" + extension)).read_bytes() == (tmp_path / ("tool" + extension)).read_bytes()


def test_a_malformed_foon_raises_input_error_naming_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.txt"
    bad.write_text("O\tonion\t0\nS\tchopped\nM\tslice\t<Assumed>\nO\tonion\nX\twhat\n//\n")
    with pytest.raises(foon.InputError) as raised:
        foon.read(bad)
    error = raised.value
    assert isinstance(error, ValueError)
    assert str(error) == (f"{bad}:5:1: a line must start with O (object), S (state), M (motion), '//' (end of unit)"
                          " or '#' (comment)")
    assert [str(d) for d in error.diagnostics if d.severity == "error"] == [str(error)]


def test_a_large_foon_truncated_while_it_is_read_raises_input_error(tmp_path):
    # A FOON past 64 MiB is mapped; cut short under the reader, it is the tools' exit 3
    # diagnostic as an InputError, not a SIGBUS that ends Python. It is cut once the map is
    # seen in /proc/self/maps; should the read have ended first, it is tried again.
    path = tmp_path / "large.txt"
    lines = b"# a comment line, one of many\n" * (1 << 16)
    for attempt in range(5):
        with open(path, "wb") as out:
            for _ in range((65 << 20) // len(lines) + 1):
                out.write(lines)
        outcome = {}

        def read():
            try:
                outcome["foon"] = foon.read(path)
            except foon.InputError as error:
                outcome["error"] = error

        reader = threading.Thread(target=read)
        reader.start()
        while reader.is_alive() and str(path) not in Path("/proc/self/maps").read_text():
            pass
        os.truncate(path, 0)
        reader.join()
        if "error" in outcome:
            break
    assert str(outcome["error"]) == (f"{path}: the file changed while it was read (it was truncated; replace a file "
                                     "by renaming a new one over it)")
    assert [d.severity for d in outcome["error"].diagnostics] == ["error"]


def test_a_missing_file_raises_input_error():
    with pytest.raises(foon.InputError, match="no-such-file.txt"):
        foon.read("no-such-file.txt")


def test_bad_arguments_raise_type_and_value_errors_in_the_options_words():
    with pytest.raises(TypeError):
        foon.read(42)
    with pytest.raises(ValueError, match="model: 'level9' is not one of"):
        foon.read(TEA / "foon.txt", model="level9")
    r = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json")
    with pytest.raises(ValueError, match=r"method: 'fastest' is not one of ids, success-rate \(h1\), fewest-inputs \(h2\), bfs, optimal, knuth"):
        r.retrieve("tea", method="fastest")
    with pytest.raises(ValueError, match="assist goes with method='optimal' only"):
        r.retrieve("tea", method="bfs", assist=1)
    with pytest.raises(TypeError, match="goal: a label"):
        r.retrieve(3)
    with pytest.raises(ValueError, match="time_limit: a number of seconds from 0 to 1000000"):
        r.retrieve("tea", time_limit=1e10)
    with pytest.raises(ValueError, match="assist goes with cost='success'"):
        r.retrieve("tea", assist=1, cost="steps")
    with pytest.raises(ValueError, match="embedded null byte"):
        foon.read(str(TEA / "foon.txt") + "\0../x")
    with pytest.raises(TypeError, match="not one path"):
        foon.merge(str(TEA / "foon.txt"))
    with pytest.raises(TypeError):
        foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json", motions={"boil": "fast"})
    with pytest.raises(ValueError, match=r"label: holds a line break \(FOON text cannot hold it\)"):
        foon.Object("two\nlines")
    assert foon.Object("tea") != None  # noqa: E711 (== with another type is False, not an error)


def test_assist_without_any_success_rate_is_refused_as_the_tool_refuses_it(tmp_path):
    r = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json")  # no motions; the FOON has no rates
    for call in (lambda: r.retrieve("tea", assist=1), lambda: r.retrieve_many(["tea"], assist=0)):
        with pytest.raises(ValueError, match="^assist weighs each step by its success rate, and none is given: "):
            call()
    run = subprocess.run([tool("foon-retrieve"), "--foon", str(TEA / "foon.txt"), "--kitchen",
                          str(TEA / "kitchen.json"), "--goal", "tea", "--assist", "1"], capture_output=True, text=True)
    assert run.returncode == 2
    assert run.stderr.startswith("foon-retrieve: error: --assist weighs each step by its success rate, and none is given")
    rated = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json", motions={"boil": 0.5, "pour": 0.9})
    assert rated.retrieve("tea", assist=1).executable


def test_a_search_has_the_tools_time_limit_unless_told_otherwise():
    # foon-retrieve's default (--time-limit 10); 0 or None is no limit, as --time-limit 0.
    for call in (foon.Retriever.retrieve, foon.Retriever.retrieve_many):
        assert re.search(r"time_limit: \w+ = 10\.0,", call.__doc__), call.__doc__
    r = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json")
    for limit in (0, None, 2.5):
        assert r.retrieve("tea", time_limit=limit).verdict == "executable, 2 steps, the fewest (proved)"


def test_arguments_of_the_wrong_type_are_named_in_the_error():
    f = foon.read(TEA / "foon.txt")
    kitchen = TEA / "kitchen.json"
    wrong = [
        (lambda: foon.Retriever(f, kitchen, motions={1: 0.5}), TypeError, "motions: each motion is a str, not int"),
        (lambda: foon.Retriever(f, kitchen, motions={"cut": None}), TypeError,
         "motions: the rate of 'cut' is a number (int or float), not NoneType"),
        (lambda: foon.Retriever(f, kitchen, motions={"cut": "0.5"}), TypeError,
         "motions: the rate of 'cut' is a number (int or float), not str"),
        (lambda: foon.Retriever(f, kitchen, motions={"cut": True}), TypeError,
         "motions: the rate of 'cut' is a number (int or float), not bool"),
        (lambda: foon.Retriever(f, kitchen, utensils=[1, 2]), TypeError, "utensils: each utensil is a str, not int"),
        (lambda: foon.Retriever(str(TEA / "foon.txt"), kitchen), TypeError,
         "foon: a foon.Foon (foon.read(path) gives one), not str"),
    ]
    r = foon.Retriever(f, kitchen)
    wrong += [
        (lambda: r.retrieve("\udcff"), ValueError,
         "goal is not valid Unicode: it holds a lone surrogate (as a name that is not UTF-8 decodes to)"),
        (lambda: r.retrieve("tea", substitute=None), TypeError, "substitute is True or False, not NoneType"),
        (lambda: r.retrieve("tea", any=1), TypeError, "any is True or False, not int"),
        (lambda: r.retrieve("tea", assist=True), TypeError, "assist is a number of steps (int) or None, not bool"),
        (lambda: r.retrieve("tea", assist=-1), ValueError, "assist: from 0 to 1000000"),
        (lambda: r.retrieve("tea", method=None), TypeError, "method is a str, not NoneType"),
        (lambda: r.retrieve("tea", cost=1), TypeError, "cost is a str, not int"),
        (lambda: r.retrieve("tea", time_limit="1"), TypeError, "time_limit is a number (int or float), not str"),
        (lambda: r.retrieve_many(["tea"], substitute=None), TypeError, "substitute is True or False, not NoneType"),
        (lambda: r.retrieve_many(3), TypeError, "goals: a list of labels or foon.Object, not int"),
    ]
    for call, error, message in wrong:
        with pytest.raises(error) as raised:
            call()
        assert str(raised.value) == message


def read_in_another_process(path):
    return foon.read(path)


def test_an_input_error_crosses_processes_whole(tmp_path):
    import concurrent.futures
    import multiprocessing
    import pickle
    bad = tmp_path / "bad.txt"
    bad.write_text("X\twhat\n")
    with pytest.raises(foon.InputError) as raised:
        foon.read(bad)
    again = pickle.loads(pickle.dumps(raised.value))
    assert type(again) is foon.InputError and str(again) == str(raised.value)
    assert [(d.file, d.line, d.column, d.severity, d.message) for d in again.diagnostics] == \
        [(d.file, d.line, d.column, d.severity, d.message) for d in raised.value.diagnostics]
    with concurrent.futures.ProcessPoolExecutor(1, mp_context=multiprocessing.get_context("fork")) as pool:
        with pytest.raises(foon.InputError) as crossed:
            pool.submit(read_in_another_process, str(bad)).result()
    assert str(crossed.value) == str(raised.value)


def test_kitchens_and_goals_read_as_objects_and_objects_build_by_hand():
    kitchen = foon.read_objects(TEA / "kitchen.json")
    assert [o.label for o in kitchen] == ["water", "stove", "cup"]
    assert kitchen[0] == foon.Object("water", states=["cold"], container="kettle")
    assert kitchen[2].ingredients == ["tea bag"]
    assert repr(foon.Object("tea", ["brewed"])) == "foon.Object('tea', states=['brewed'])"
    for item in kitchen:
        assert eval(repr(item)) == item
    assert repr(kitchen[0]) == "foon.Object('water', states=['cold'], container='kettle')"


# ---- Retrieval ----


def test_a_goal_by_label_or_by_object_gives_the_tools_tree(tmp_path):
    f = foon.read(TEA / "foon.txt")
    r = foon.Retriever(f, TEA / "kitchen.json")
    by_label = r.retrieve("tea")
    by_object = r.retrieve(foon.Object("tea", ["brewed"], container="cup"))
    assert len(by_label) == len(by_object) == 2
    assert by_label.executable and by_label.proved
    assert [u.motion for u in by_label.steps] == ["boil", "pour"]
    subprocess.run([tool("foon-retrieve"), "--foon", str(TEA / "foon.txt"), "--kitchen", str(TEA / "kitchen.json"),
                    "--goal", "tea", "--method", "optimal", "-f", "json", "-q", "-o", str(tmp_path)], check=True)
    assert without_seconds(by_label.to_json()) == without_seconds((tmp_path / "output_OPTIMAL_tea.json").read_text())


def test_the_labs_text_is_searched_in_its_own_model_as_the_tool_searches_it(tmp_path):
    # The garlic bread is covered with foil before it is baked: the lab's level 3 keeps the
    # covered bread apart from the bread on its tray, which the course's model would not.
    case = ROOT / "tests" / "golden" / "retrieve" / "lab-model-covers-the-bread"
    for model in ["level3", "assignment"]:
        f = foon.read(case / "foon.txt", model=model)
        tree = foon.Retriever(f, case / "kitchen.json").retrieve(foon.Object("bread", ["baked"]))
        assert [u.motion for u in tree.steps] == ["cover", "bake"]
    f = foon.read(case / "foon.txt")
    covered, oven = list(f.units())[1].inputs  # an Object of a FOON keeps its every relation
    assert covered.states == ["contains {garlic butter}", "covered [aluminium foil]", "on [baking tray]"]
    tree = foon.Retriever(f, [covered, oven]).retrieve(foon.Object("bread", ["baked"]))
    assert [u.motion for u in tree.steps] == ["bake"]
    kitchen = tmp_path / "covered.json"  # and so does one of a kitchen that says them
    kitchen.write_text('[{"label": "bread", "states": [{"covered": "aluminium foil"}], "ingredients": '
                       '["garlic butter"], "container": "baking tray"}, {"label": "oven", "states": ["on"]}]')
    assert foon.read_objects(kitchen)[0].states == ["covered [aluminium foil]", "contains {garlic butter}",
                                                    "in [baking tray]"]
    tree = foon.Retriever(f, kitchen).retrieve(foon.Object("bread", ["baked"]))
    assert [u.motion for u in tree.steps] == ["bake"]
    subprocess.run([tool("foon-retrieve"), "--foon", str(case / "foon.txt"), "--kitchen", str(case / "kitchen.json"),
                    "--goal", "bread", "--state", "baked", "--method", "optimal", "-f", "json", "-q", "-o",
                    str(tmp_path / "trees")], check=True)
    made = foon.Retriever(f, case / "kitchen.json").retrieve(foon.Object("bread", ["baked"]))
    written = (tmp_path / "trees" / "output_OPTIMAL_bread.json").read_text()
    assert '"relations"' in written and without_seconds(made.to_json()) == without_seconds(written)


def test_every_step_leads_back_to_its_videos_as_the_tools_clips_do(tmp_path):
    videos = []
    for name, start, end in [("first", "0:12", "0:41"), ("second", "1:02:05", "1:02:20")]:
        path = tmp_path / f"{name}.yaml"
        path.write_text(f"""video:
  id: {name}
  source: https://www.youtube.com/watch?v={name}
units:
  - motion: chop
    start: "{start}"
    end: "{end}"
    inputs:
      - object: onion
        states: [whole]
      - object: knife
    outputs:
      - object: onion
        states: [chopped]
""")
        videos.append(foon.annotate(path))
    merged = foon.merge(videos)
    assert len(merged) == 1
    first, second = merged[0].sources
    assert (first.video_source, first.start, first.end, first.start_s, first.end_s, first.at) == \
        ("https://www.youtube.com/watch?v=first", "0:12", "0:41", 12.0, 41.0, f"{tmp_path / 'first.yaml'}:5")
    assert (second.video, second.start_s, second.end_s) == ("second", 3725.0, 3740.0)
    merged.write(tmp_path / "u.json")
    (tmp_path / "kitchen.json").write_text(
        '[{"label": "onion", "states": ["whole"], "ingredients": [], "container": null},'
        ' {"label": "knife", "states": [], "ingredients": [], "container": null}]')
    tree = foon.Retriever(foon.read(tmp_path / "u.json"), tmp_path / "kitchen.json").retrieve(
        foon.Object("onion", ["chopped"]))
    subprocess.run([tool("foon-retrieve"), "--foon", str(tmp_path / "u.json"), "--kitchen",
                    str(tmp_path / "kitchen.json"), "--goal", "onion", "--state", "chopped", "--method", "optimal",
                    "-f", "clips", "-q", "-o", str(tmp_path / "trees")], check=True)
    assert tree.to_clips() == (tmp_path / "trees" / "output_OPTIMAL_onion.clips.csv").read_bytes().decode()
    assert [row.split(",")[4] for row in tree.to_clips().splitlines()[1:]] == \
        ["https://www.youtube.com/watch?v=first", "https://www.youtube.com/watch?v=second"]


def test_a_goal_of_many_nodes_takes_the_one_marked_as_the_tools_do():
    case = ROOT / "tests" / "golden" / "retrieve" / "goal-as-a-person-asks"
    r = foon.Retriever(foon.read(case / "foon.txt"), case / "kitchen.json")
    with pytest.warns(foon.FoonWarning, match="omelette \\(folded, on plate\\) is taken \\(marked as the goal; "
                      "a foon.Object with its states says which, any=True takes"):
        tree = r.retrieve("omelette")
    folded = {"label": "omelette", "states": ["folded"], "ingredients": [], "container": "plate"}
    assert json.loads(tree.to_json())["goal"] == folded and len(tree) == 2
    assert json.loads(r.retrieve(foon.Object("omelette", container="plate")).to_json())["goal"] == folded
    # any=True, as --any: the node with the best tree (one step), which goal_object names.
    with pytest.warns(foon.FoonWarning, match="4 object nodes; any=True takes"):
        best = r.retrieve("omelette", any=True)
    assert len(best) == 1 and best.goal_object.states == ["cooked", "in [frying pan]"]
    with pytest.warns(foon.FoonWarning):
        assert [len(t) for t in r.retrieve_many(["omelette", "omelette"], any=True)] == [1, 1]


def test_labels_given_in_python_are_spelled_as_the_kitchen_files_are(tmp_path):
    r = foon.Retriever(foon.read(TEA / "foon.txt"),
                       [foon.Object("Water ", ["COLD"], container="kettle"), foon.Object("stove", ["on"]),
                        foon.Object("cup", ingredients=["tea bag"])], motions={"Boil ": 0.5, "POUR": 0.25})
    tree = r.retrieve("Tea", method="optimal", assist=0)
    assert tree.executable
    assert tree.verdict.endswith("the robot's steps all succeed with probability 0.125")
    assert tree._repr_html_() is None  # as foon-retrieve --assist, which writes no page


def test_a_goal_the_foon_lacks_raises_value_error_with_the_tools_words():
    r = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json")
    with pytest.raises(ValueError, match="^the goal 'zzz' is not in the FOON; the nearest labels are 'cup', 'tea'"):
        r.retrieve("zzz")


def test_a_goal_the_kitchen_cannot_make_is_answered_by_no_tree_which_says_why(tmp_path):
    kitchen = [foon.Object("stove", ["on"])]
    r = foon.Retriever(foon.read(TEA / "foon.txt"), kitchen)
    answer = r.retrieve("tea", method="optimal")
    assert isinstance(answer, foon.NoTree) and not isinstance(answer, foon.TaskTree)
    assert not answer and not answer.found and not answer.executable and answer.proved
    assert not hasattr(answer, "steps")
    assert answer.verdict == ("no tree: the kitchen lacks, and no unit makes, water (cold, in kettle); "
                              "cup (contains tea bag) (2 in all)")
    assert [repr(o) for o in answer.lacking] == [repr(foon.Object("water", ["cold"], container="kettle")),
                                                 repr(foon.Object("cup", ingredients=["tea bag"]))]
    assert answer.loop == []
    # What the tool writes for it, in every form.
    kitchen_file = tmp_path / "kitchen.json"
    kitchen_file.write_text('[{"label": "stove", "states": ["on"], "ingredients": [], "container": null}]')
    for form, write in (("json", answer.to_json), ("text", answer.to_text), ("plan", answer.to_plan)):
        subprocess.run([tool("foon-retrieve"), "--foon", str(TEA / "foon.txt"), "--kitchen", str(kitchen_file),
                        "--goal", "tea", "--method", "optimal", "-q", "-f", form, "-o", str(tmp_path / form)],
                       check=False, capture_output=True)
        (written,) = (tmp_path / form).iterdir()
        if form == "json":
            assert without_seconds(write()) == without_seconds(written.read_text())
        else:
            assert write() == written.read_text()
    assert r.retrieve_many(["tea"], method="ids")[0].verdict == answer.verdict  # every method says the same


def test_steps_the_goal_does_not_need_that_cannot_run_are_left_out_of_an_executable_tree():
    case = ROOT / "tests" / "golden" / "retrieve" / "unneeded-steps-left-out"
    tree = foon.Retriever(foon.read(case / "foon.txt"), case / "kitchen.json").retrieve("salad", method="bfs")
    assert isinstance(tree, foon.TaskTree) and tree.executable and len(tree) == 5
    assert [u.motion for u in tree.steps] == ["wash and dress", "toss"]
    assert [u.motion for u in tree.left_out] == ["turn on", "fill", "rinse"]
    assert tree.verdict.startswith("executable, 2 steps, once the 3 steps it does not need and that cannot run are")
    assert json.loads(tree.to_json())["left_out"] == [0, 1, 3]


def test_a_goal_only_a_loop_leads_to_is_answered_by_no_tree_with_the_loop(tmp_path):
    path = tmp_path / "bread.txt"
    path.write_text("//\nO\tdough\t1\nS\trisen\nM\tbake\t<Assumed>\nO\tbread\t0\nS\tbaked\n//\n"
                    "O\tbread\t1\nS\tbaked\nM\tknead\t<Assumed>\nO\tdough\t0\nS\trisen\n//\n")
    answer = foon.Retriever(foon.read(path), []).retrieve("bread")
    assert isinstance(answer, foon.NoTree) and answer.lacking == []
    assert [o.label for o in answer.loop] == ["bread", "dough"]
    assert answer.verdict.endswith("leans on a loop, as bread (baked) needs dough (risen) needs bread (baked)")


def test_a_hostile_label_is_escaped_in_the_tree_page(tmp_path):
    text = (TEA / "foon.txt").read_text().replace("tea\t0", "<script>alert('x')</script>\t0")
    path = tmp_path / "hostile.txt"
    path.write_text(text)
    r = foon.Retriever(foon.read(path), TEA / "kitchen.json")
    tree = r.retrieve("<script>alert('x')</script>")
    page = tree._repr_html_()
    assert "<script>alert(" not in page
    assert "&lt;script&gt;" in page
    assert json.loads(tree.to_json())["goal"]["label"] == "<script>alert('x')</script>"


@pytest.mark.filterwarnings("ignore::foon.FoonWarning")  # the course's FOON has a unit without outputs
def test_every_method_on_the_course_gives_foon_retrieves_sizes_and_json(tmp_path):
    need_course()
    args = ["--foon", str(COURSE / "FOON.txt"), "--kitchen", str(COURSE / "kitchen.json"),
            "--goals", str(COURSE / "goal_nodes.json"), "--motions", str(COURSE / "motion.txt"),
            "--utensils", str(COURSE / "utensils.txt")]
    subprocess.run([tool("foon-retrieve"), *args, "-f", "json", "-q", "-o", str(tmp_path)], check=False)
    f = foon.read(COURSE / "FOON.txt", model="assignment")
    r = foon.Retriever(f, COURSE / "kitchen.json", motions=COURSE / "motion.txt", utensils=COURSE / "utensils.txt")
    compared = 0
    for goal in goals_of(COURSE / "goal_nodes.json"):
        for method in foon.methods():
            tree = r.retrieve(goal, method=method)
            written = tmp_path / f"output_{method.upper()}_{goal.label}.json"
            # Every goal asked has its file, a goal without a tree too (a NoTree's JSON).
            assert without_seconds(tree.to_json()) == without_seconds(written.read_text()), (goal, method)
            assert len(tree.steps if tree else []) == len(json.loads(written.read_text())["units"])
            compared += 1
    assert compared == 30


@pytest.mark.filterwarnings("ignore::foon.FoonWarning")
def test_four_threads_on_one_retriever_give_one_threads_trees():
    need_course()
    f = foon.read(COURSE / "FOON.txt")  # level3: the Retriever makes its assignment copy once
    r = foon.Retriever(f, COURSE / "kitchen.json", motions=COURSE / "motion.txt", utensils=COURSE / "utensils.txt")
    goals = goals_of(COURSE / "goal_nodes.json")
    methods = foon.methods()
    work = [(goal, methods[i % len(methods)]) for i, goal in enumerate(goals * 20)][:100]
    alone = [without_seconds(r.retrieve(goal, method=method).to_json()) for goal, method in work]
    results = [None] * len(work)

    def run(part):
        for i in range(part, len(work), 4):
            goal, method = work[i]
            results[i] = without_seconds(r.retrieve(goal, method=method).to_json())

    threads = [threading.Thread(target=run, args=(part,)) for part in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == alone


def test_the_docs_first_example_runs_on_the_course(tmp_path):
    need_course()
    text = (ROOT / "docs" / "python.md").read_text()
    example = text.split("```python\n", 1)[1].split("```", 1)[0]
    assert len(example.splitlines()) == 5
    env = dict(os.environ, PYTHONPATH=str(Path(foon.__file__).parent))
    run = subprocess.run([sys.executable, "-W", "ignore", "-c", example], cwd=COURSE, env=env, capture_output=True,
                         text=True, check=True)
    lines = run.stdout.splitlines()
    assert lines[0].startswith("executable, ") and lines[0].endswith(" (proved)")
    assert len(lines) == 1 + int(lines[0].split()[1])


def test_retrieve_many_gives_retrieves_trees_and_errors():
    r = foon.Retriever(foon.read(TEA / "foon.txt"), TEA / "kitchen.json")
    goals = ["tea", foon.Object("tea", ["brewed"], container="cup")]
    many = r.retrieve_many(goals, method="bfs")
    assert [t.to_text() for t in many] == [r.retrieve(g, method="bfs").to_text() for g in goals]
    with pytest.raises(ValueError, match="^the goal 'zzz' is not in the FOON"):
        r.retrieve_many(["tea", "zzz"])
    with pytest.raises(TypeError, match="not one label"):
        r.retrieve_many("tea")


# ---- Merging and annotating ----


def test_merge_of_paths_and_of_foons_is_foon_merges(tmp_path):
    annotations = sorted((ROOT / "videos_annotations").glob("*.yaml"))
    annotations = [a for a in annotations if a.name != "labels.yaml"][:3]
    subgraphs = []
    for i, annotation in enumerate(annotations):
        path = tmp_path / f"{i}.txt"
        subprocess.run([tool("foon-annotate"), str(annotation), "-o", str(path)], check=True)
        subgraphs.append(path)
        assert list(foon.annotate(annotation).units()) == list(foon.read(path).units())
    labels = ROOT / "videos_annotations" / "labels.yaml"
    subprocess.run([tool("foon-merge"), "-q", "--labels", str(labels), *map(str, subgraphs), "-o",
                    str(tmp_path / "tool.txt")], check=True)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", foon.FoonWarning)
        by_path = foon.merge(subgraphs, labels=labels)
        by_foon = foon.merge([foon.read(p) for p in subgraphs], labels=labels)
    by_path.write(tmp_path / "by_path.txt")
    by_foon.write(tmp_path / "by_foon.txt")
    assert (tmp_path / "by_path.txt").read_bytes() == (tmp_path / "tool.txt").read_bytes()
    assert (tmp_path / "by_foon.txt").read_bytes() == (tmp_path / "tool.txt").read_bytes()


def test_a_bad_annotation_raises_input_error_with_every_diagnostic(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("video: {id: x}\nunits:\n  - motion: slice\n    inputs: [{object: onion}]\n    outputs: []\n"
                   "  - motion: dice\n    inputs: [{object: onion, colour: red}]\n    outputs: [{object: onion}]\n")
    with pytest.raises(foon.InputError) as raised:
        foon.annotate(bad)
    shown = subprocess.run([tool("foon-annotate"), "--check", str(bad)], capture_output=True, text=True)
    assert shown.returncode == 3
    assert [f"foon-annotate: {d.severity}: {d}" for d in raised.value.diagnostics] == shown.stderr.splitlines()
    assert len([d for d in raised.value.diagnostics if d.severity == "error"]) == 2
    assert str(raised.value) == str(raised.value.diagnostics[0])


def test_annotate_checks_labels_against_the_rest_of_the_folder_as_the_tool_does(tmp_path):
    corpus = ROOT / "tests" / "golden" / "annotate" / "corpus-vocabulary" / "corpus"
    for name in ("fruit-bowl.yaml", "labels.yaml", "pancakes.yaml"):
        (tmp_path / name).write_bytes((corpus / name).read_bytes())
    shown = subprocess.run([tool("foon-annotate"), "--check", str(tmp_path / "pancakes.yaml")], capture_output=True,
                           text=True)
    expected = [line.removeprefix("foon-annotate: warning: ") for line in shown.stderr.splitlines()
                if line.startswith("foon-annotate: warning: ")]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", foon.FoonWarning)
        foon.annotate(tmp_path / "pancakes.yaml")
    assert [str(w.message) for w in caught] == expected
    assert len(expected) == 4 and "did you mean 'mixing bowl' (4 uses)?" in expected[0]
    # Another vocabulary, named; a path that holds none raises as the tool's exit 2 says.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", foon.FoonWarning)
        foon.annotate(tmp_path / "pancakes.yaml", vocabulary=tmp_path / "fruit-bowl.yaml")
    with pytest.raises(foon.InputError, match="no such file or folder"):
        foon.annotate(tmp_path / "pancakes.yaml", vocabulary=tmp_path / "nonexistent")


# ---- Drafts from segments ----

SEGMENTS = ROOT / "tests" / "golden" / "annotate"


def test_segments_give_the_drafts_foon_annotate_writes(tmp_path):
    epic = SEGMENTS / "segments-epic" / "epic.csv"
    shown = subprocess.run([tool("foon-annotate"), "--segments", str(epic), "-d", str(tmp_path / "drafts")],
                           capture_output=True, text=True)
    assert shown.returncode == 0
    drafts = foon.segments([epic])
    assert len(drafts) == 2
    assert [d.video for d in drafts] == ["P01_01", "P01_02"]
    for draft in drafts:
        assert draft.text == (tmp_path / "drafts" / f"{draft.video}.yaml").read_text()
    assert (drafts["P01_01"].units, drafts["P01_01"].to_complete) == (3, 2)
    assert drafts.report == [line.removeprefix("foon-annotate: note: ") for line in shown.stderr.splitlines()]
    assert drafts.skipped == {"look": 1}
    with pytest.raises(KeyError):
        drafts["P09_99"]


def test_segments_list_the_words_the_maps_lack_and_raise_for_a_broken_file(tmp_path):
    unknown = foon.segments(SEGMENTS / "segments-elan-via" / "unknown.txt")
    assert unknown.unknown_verbs == {"flambe": 2, "spatchcock": 1}
    assert unknown.unknown_nouns == {"crepe": 2, "quail": 1}
    with pytest.raises(foon.InputError) as raised:
        foon.segments([SEGMENTS / "segments-hostile" / "rows.csv"])
    assert str(raised.value).endswith("rows.csv:2:7: the video id '../x' may hold only letters, digits, '-' and '_' "
                                      "(it names the draft's file)")
    # An ELAN export without a media line names its video by source=.
    with pytest.raises(foon.InputError, match="names no media file"):
        foon.segments(SEGMENTS / "segments-elan-via" / "elan-ms.txt")
    assert foon.segments(SEGMENTS / "segments-elan-via" / "elan-ms.txt", source="/videos/P01_01.MP4")["P01_01"].units == 3


def test_a_draft_is_annotated_and_merged_only_with_drafts_true(tmp_path):
    draft = tmp_path / "P01_02.yaml"
    draft.write_text(foon.segments(SEGMENTS / "segments-epic" / "epic.csv")["P01_02"].text)
    with pytest.raises(foon.InputError, match="this annotation is a draft of 1 unit"):
        foon.annotate(draft)
    subgraph = foon.annotate(draft, drafts=True)
    assert [u.motion for u in subgraph.units()] == ["sprinkle"]
    subgraph.write(tmp_path / "P01_02.txt")
    with pytest.raises(foon.InputError, match="the subgraph of a draft"):
        foon.merge([tmp_path / "P01_02.txt"])
    assert len(foon.merge([tmp_path / "P01_02.txt"], drafts=True)) == 1


def test_a_write_leaves_pythons_own_signal_handlers():
    import signal
    before = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)}
    path = Path(os.environ.get("TMPDIR", "/tmp")) / f"foon-signals-{os.getpid()}.json"
    foon.read(TEA / "foon.txt").write(path)
    path.unlink()
    assert {s: signal.getsignal(s) for s in before} == before
    assert before[signal.SIGINT] is signal.default_int_handler


def test_warnings_go_through_pythons_warnings_module(tmp_path):
    no_output = tmp_path / "no-output.txt"
    no_output.write_text("O\tonion\t0\nS\twhole\nM\tlook\t<Assumed>\n//\n")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        f = foon.read(no_output)
    assert len(f) == 1
    assert [(w.category, str(w.message)) for w in caught] == [
        (foon.FoonWarning, f"{no_output}:1: functional unit has no output object")]
    assert [d.severity for d in f.diagnostics] == ["warning"]

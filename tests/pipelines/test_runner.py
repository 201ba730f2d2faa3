"""`artibench run`: a tiny experiment end to end, a second run that does nothing, a changed field
that re-runs exactly its dependents, a killed run finished by the next, malformed experiment files."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from artibench.datasets.root import DataRoot, read_manifest
from artibench.pipelines.experiment import ExperimentError, load_experiment
from artibench.pipelines.runner import RunConfig, StageResult, plan, run_pipeline, stage_key
from artibench.pipelines.runs import RunsConfig, runs
from tests.conftest import N_POINTS, SUITE_FILE, deep_box_suite

TINY = f"""
name = "tiny"
suite = "artibench-s"

[generate]
episodes_per_variation = 2
only = ["close_drawer/drawer/top"]
n_points = {N_POINTS}

[train]
preset = "tiny"
steps = 3
batch_size = 4
num_workers = 0
wandb_mode = "offline"

[evaluate]
methods = ["expert", "policy"]
levels = ["L1"]
only = ["close_drawer/drawer/middle"]
seeds = 1
episodes = 1
max_steps = 150
"""


def _write(tmp_path: Path, text: str, name: str = "exp.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def _stages(home: Path, run_id: str) -> dict[str, tuple[str, dict]]:
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.query("SELECT stage, status, metrics FROM pipeline_stages WHERE run_id = ? ORDER BY position",
                       [run_id])
    return {s: (st, json.loads(m or "{}")) for s, st, m in rows}


def stages_hash(home: Path, run_id: str, stage: str = "generate") -> str:
    with DataRoot(home).catalog(read_only=True) as c:
        return c.query("SELECT output_hash FROM pipeline_stages WHERE run_id = ? AND stage = ?", [run_id, stage])[0][0]


def test_a_tiny_experiment_runs_then_does_nothing_then_reruns_only_what_changed(tmp_path):
    home = tmp_path / "home"
    exp = _write(tmp_path, TINY)
    first = run_pipeline(RunConfig(exp, home=home, progress=False))
    assert first.executed == ["splits", "generate", "memory", "train", "eval:expert", "eval:policy", "results"]
    text = first.results.read_text()
    assert "| L1 | 100.0" in text and "## Lineage" in text and "| train |" in text
    stages = _stages(home, first.run_id)
    assert stages["generate"][1]["stored_episodes"] == 2 and stages["train"][1]["steps"] == 3
    with DataRoot(home).catalog(read_only=True) as c:
        outputs = dict(c.query("SELECT stage, outputs FROM pipeline_stages WHERE run_id = ?", [first.run_id]))
    train_out, policy_out = json.loads(outputs["train"]), json.loads(outputs["eval:policy"])
    assert (home / train_out["wandb"]).is_dir() and (home / policy_out["wandb"]).is_dir()  # W&B offline runs
    lineage = json.loads((home / train_out["run_dir"] / "lineage.json").read_text())
    assert lineage["stage"] == "train" and lineage["inputs"] == {"generate": stages_hash(home, first.run_id)}
    with DataRoot(home).catalog(read_only=True) as c:
        failed = c.query("SELECT count(*) FROM episodes WHERE run_id = ? AND NOT success", [policy_out["run_dir"][5:]])
    # the first failure of each level (recordings = 1 by default) has its recording there to inspect
    assert len(policy_out["recordings"]) == min(failed[0][0], 1)
    assert all((home / rec).is_file() for rec in policy_out["recordings"])
    from artibench.pipelines.publish import PublishConfig, publish

    gen_key = next(k for n, st, k, ref, _ in first.stages if n == "generate")
    card = publish(PublishConfig(first.stages[1][3], repo_id="org/tiny", dry_run=True, home=home, progress=False))
    assert f"stage key: {gen_key}" in (card.staged / "README.md").read_text()  # the card prints its lineage

    second = run_pipeline(RunConfig(exp, home=home, progress=False))
    assert second.executed == [] and "nothing to do" in second.render()
    assert {st for st, _ in _stages(home, second.run_id).values()} == {"cached"}
    assert second.results == first.results

    exp2 = _write(tmp_path, TINY.replace("steps = 3", "steps = 4"), "exp2.toml")
    third = run_pipeline(RunConfig(exp2, home=home, progress=False))
    assert third.executed == ["train", "eval:policy", "results"]
    assert _stages(home, third.run_id)["train"][1]["steps"] == 4

    listing = runs(RunsConfig(home=home))
    assert all(r.run_id in listing for r in (first, second, third))
    shown = runs(RunsConfig("show", third.run_id, home=home))
    assert "train  [finished]" in shown and "generate  [cached]" in shown and "inputs   generate" in shown


def _keys(exp) -> dict[str, str]:
    """Stage keys with each output hash standing in for the stage's key (what changes when inputs change)."""
    done, keys = {}, {}
    for st in plan(exp):
        keys[st.name] = stage_key(exp, st, done)
        done[st.name] = StageResult(st.name, keys[st.name])
    return keys


def test_keys_change_exactly_for_the_dependents_of_what_changed(tmp_path):
    base = _keys(load_experiment(_write(tmp_path, TINY.replace('methods = ["expert", "policy"]',
                                                               'methods = ["expert", "policy", "artibrain"]'))))
    changed = {
        "train config": (TINY.replace("steps = 3", "steps = 5"), {"train", "eval:policy", "eval:artibrain", "results"}),
        "eval config": (TINY.replace("max_steps = 150", "max_steps = 151"),
                        {"eval:expert", "eval:policy", "eval:artibrain", "results"}),
        "generation": (TINY.replace("episodes_per_variation = 2", "episodes_per_variation = 3"),
                       {"generate", "memory", "train", "eval:policy", "eval:artibrain", "results"}),
    }
    for what, (text, expected) in changed.items():
        text = text.replace('methods = ["expert", "policy"]', 'methods = ["expert", "policy", "artibrain"]')
        keys = _keys(load_experiment(_write(tmp_path, text, "changed.toml")))
        assert {s for s in base if keys[s] != base[s]} == expected, what
    suite = tmp_path / "my-suite.yaml"  # the same suite with one more paraphrase: a different suite file
    edited = SUITE_FILE.read_text().replace("slide out the top drawer]", "slide out the top drawer, tug it]", 1)
    assert edited != SUITE_FILE.read_text()
    suite.write_text(edited)
    text = TINY.replace('suite = "artibench-s"', f'suite = "{suite}"').replace(
        'methods = ["expert", "policy"]', 'methods = ["expert", "policy", "artibrain"]')
    keys = _keys(load_experiment(_write(tmp_path, text, "suite.toml")))
    assert all(keys[s] != base[s] for s in base)


GEN_ONLY = f"""
name = "killed"
suite = "artibench-s"

[generate]
episodes_per_variation = 3
only = ["close_drawer/drawer/top"]
n_points = {N_POINTS}
"""


def test_a_killed_run_is_finished_by_the_next_without_repeating_episodes(tmp_path):
    home = tmp_path / "home"
    exp = _write(tmp_path, GEN_ONLY)
    proc = subprocess.Popen([sys.executable, "-m", "artibench.cli", "run", str(exp), "--home", str(home),
                             "--no-progress"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            env={**os.environ, "OMP_NUM_THREADS": "1"})
    staging = home / "staging" / "killed"
    deadline = time.time() + 240
    while time.time() < deadline and not any(p.name[0] != "." for p in staging.glob("*/*")):
        time.sleep(0.2)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    staged = [p for p in staging.glob("*/*") if p.name[0] != "."]
    assert staged, "the run was killed before it staged an episode"
    summary = run_pipeline(RunConfig(exp, home=home, progress=False))
    assert "splits" not in summary.executed  # finished before the kill, reused
    gen = _stages(home, summary.run_id)["generate"][1]
    assert gen["attempted_now"] == 3 - len(staged) and gen["stored_episodes"] == 3
    dataset = DataRoot(home).dataset_path(summary.stages[1][3]).resolve()
    uids = [r.uid for r in read_manifest(dataset)]
    assert len(uids) == len(set(uids)) == 3
    with DataRoot(home).catalog(read_only=True) as c:
        assert c.query("SELECT status FROM pipeline_runs ORDER BY started_at") == [("running",), ("finished",)]


BAD = {
    "unknown top field": ('name = "x"\nsuite = "artibench-s"\nsuit_seed = 1\n[generate]\n',
                          "'suit_seed' is not a field"),
    "unknown section field": (TINY.replace("steps = 3", "stepz = 3"), "[train].stepz is not a field"),
    "managed field": (TINY.replace("steps = 3", 'dataset = "mine/x"'), "[train].dataset is set by the pipeline"),
    "missing suite": (TINY.replace('suite = "artibench-s"', ""), "suite is missing"),
    "suite that does not load": (TINY.replace('suite = "artibench-s"', 'suite = "no-such-suite"'),
                                 "suite 'no-such-suite' does not load"),
    "unknown level": (TINY.replace('levels = ["L1"]', 'levels = ["L1", "L7"]'),
                      "[evaluate]: EvalConfig.levels: ['L7']"),
    "level with nothing selected": (TINY.replace('levels = ["L1"]', 'levels = ["L1", "L2"]'),
                                    "names L2, but no L2 test variation"),
    "only outside the levels": (TINY.replace('levels = ["L1"]', 'levels = ["L2"]'),
                                "selects level(s) ['L1'], which [evaluate].levels ['L2'] leaves out"),
    "unknown method": (TINY.replace('"expert", "policy"', '"expert", "oracle"'), "'oracle' is not one of"),
    "policy without training": (TINY.replace("[train]", "[trainx]"), "'trainx' is not a field"),
    "bad value": (TINY.replace("steps = 3", "steps = 0"), "[train]: TrainConfig.steps must be >= 1"),
    "generation selects nothing": (TINY.replace('only = ["close_drawer/drawer/top"]', 'only = ["nope/*"]'),
                                   "[generate].only pattern 'nope/*' matches no train variation"),
    "not TOML": ("name = [", "not valid TOML"),
    "misspelt section field": (TINY.replace("steps = 3", "stesp = 3"),
                               "[train].stesp is not a field; did you mean 'steps'?"),
    "a string for a number": (TINY.replace("steps = 3", 'steps = "3"'),
                              "[train].steps: input should be a valid integer, got '3' (expected int)"),
    "a number for a list": (TINY.replace('levels = ["L1"]', "levels = 1"), "[evaluate].levels: input should be"),
    "a string for a model field": (TINY.replace("steps = 3", 'horizon = "8"'),
                                   "[train].horizon: input should be a valid integer, got '8' (expected int)"),
    "a model field out of range": (TINY.replace("steps = 3", "horizon = 7"), "[train]: ArtiDiffusionConfig.horizon=7"),
    "unknown policy": (TINY.replace('preset = "tiny"', 'preset = "tiny"\npolicy = "dpp"'), "[train].policy: input"),
    "a suppressed model field": (TINY.replace("steps = 3", "use_affordance = false"),
                                 "[train].use_affordance is not a field"),
    "negative recordings": (TINY.replace('suite = "artibench-s"', 'suite = "artibench-s"\nrecordings = -1'),
                            "recordings must be an integer >= 0"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_malformed_experiment_files_fail_before_any_work(tmp_path, case):
    text, message = BAD[case]
    home = tmp_path / "home"
    with pytest.raises(ExperimentError) as err:
        run_pipeline(RunConfig(_write(tmp_path, text), home=home, progress=False))
    assert message in str(err.value) and str(tmp_path / "exp.toml") in str(err.value)
    assert not home.exists()


def test_a_training_variation_that_cannot_be_simulated_fails_before_any_work(tmp_path):
    """Every ArtiBench-S training variation is simulated; a suite whose box is too deep for the
    lid-opening expert has one that is not, and the experiment names it."""
    suite = deep_box_suite(tmp_path)
    text = TINY.replace('suite = "artibench-s"', f'suite = "{suite}"').replace(
        'only = ["close_drawer/drawer/top"]', 'only = ["open_box/*"]')
    home = tmp_path / "home"
    with pytest.raises(ExperimentError, match="'open_box/box/lid', which cannot be simulated yet"):
        run_pipeline(RunConfig(_write(tmp_path, text), home=home, progress=False))
    assert not home.exists()


def test_a_policy_method_needs_a_train_section(tmp_path):
    text = TINY[:TINY.index("[train]")] + TINY[TINY.index("[evaluate]"):]
    with pytest.raises(ExperimentError, match="'policy' needs a policy, but there is no \\[train\\]"):
        load_experiment(_write(tmp_path, text))
    yaml_exp = tmp_path / "exp.yaml"
    yaml_exp.write_text("name: y\nsuite: artibench-s\ngenerate:\n  only: [close_drawer/drawer/top]\n")
    assert load_experiment(yaml_exp).generate == {"only": ("close_drawer/drawer/top",)}


@pytest.mark.parametrize("path", sorted((Path(__file__).resolve().parents[2] / "experiments").glob("*.toml")),
                         ids=lambda p: p.name)
def test_the_shipped_experiment_files_are_valid(path):
    exp = load_experiment(path)
    assert exp.methods and [s.name for s in plan(exp)][-1] == "results"


STUDY = TINY.replace('''methods = ["expert", "policy"]
''', "") + '''
[policies.dp]
policy = "dp"
preset = "tiny"
steps = 2
batch_size = 4
num_workers = 0

[methods.expert]
agent = "expert"

[methods.expert-cut]
agent = "expert"
max_steps = 20

[methods.dp]
agent = "policy"
policy = "dp"

[methods.no-reasoner]
agent = "artibrain"
ablate = ["reasoner"]
'''


def test_a_study_names_its_methods_and_policies(tmp_path):
    exp = load_experiment(_write(tmp_path, STUDY))
    assert [m.label for m in exp.methods] == ["expert", "expert-cut", "dp", "no-reasoner"]
    assert {m.label: m.policy for m in exp.methods} == {"expert": None, "expert-cut": None, "dp": "dp",
                                                        "no-reasoner": "default"}
    stages = {s.name: s for s in plan(exp)}
    assert list(stages) == ["splits", "generate", "memory", "train", "train:dp", "eval:expert", "eval:expert-cut",
                            "eval:dp", "eval:no-reasoner", "results"]
    assert stages["eval:dp"].deps == ("splits", "train:dp")
    assert stages["eval:no-reasoner"].deps == ("splits", "train", "memory")
    assert stages["eval:expert-cut"].config["evaluate"]["max_steps"] == 20  # the method's own over [evaluate]'s
    assert stages["eval:expert"].config["evaluate"]["max_steps"] == 150
    assert "ablate" not in stages["eval:dp"].config["evaluate"]
    bad = {
        "unknown field": (STUDY.replace("ablate = [", "ablates = ["), "[methods.no-reasoner].ablates is not a field"),
        "unknown policy": (STUDY.replace('policy = "dp"\nlevels', 'policy = "dq"\nlevels').replace(
            'agent = "policy"\npolicy = "dp"', 'agent = "policy"\npolicy = "dq"'), "there is no [policies.dq]"),
        "both forms": (STUDY.replace("[evaluate]", '[evaluate]\nmethods = ["expert"]'), "not both"),
        "bad label": (STUDY.replace("[methods.expert-cut]", "[methods.Expert]"), "'Expert' is not a label"),
        "bad policy field": (STUDY.replace("steps = 2\nbatch", "steps = 0\nbatch"),
                             "[policies.dp]: TrainConfig.steps must be >= 1"),
    }
    for what, (text, message) in bad.items():
        with pytest.raises(ExperimentError) as err:
            load_experiment(_write(tmp_path, text, "bad.toml"))
        assert message in str(err.value), what


def test_a_studys_results_are_published_only_from_one_clean_code_version(tmp_path):
    from artibench.pipelines.runner import _one_clean_code

    root = DataRoot(tmp_path / "home")
    with root.catalog() as c:
        for run_id, code in (("a", ["0.1.0+g1234567"]), ("b", ["0.1.0+g1234567"]), ("c", ["0.1.0+g7654321"]),
                             ("d", ["0.1.0+g1234567.dirty"])):
            c.start_run(run_id, "eval", json.dumps({"code": code}), "runs/" + run_id)
    assert _one_clean_code(root, ("a", "b")) is None
    assert "2 code versions" in _one_clean_code(root, ("a", "c"))
    assert "not a clean commit" in _one_clean_code(root, ("d",))


def test_a_study_with_method_tables_runs_and_labels_its_columns(tmp_path):
    text = STUDY[:STUDY.index("[policies.dp]")] + '''
[methods.expert]
agent = "expert"

[methods.expert-cut]
agent = "expert"
max_steps = 20
'''
    text = text.replace('name = "tiny"', 'name = "tiny"\nresults = "docs/RESULTS.md"')
    home = tmp_path / "home"
    s = run_pipeline(RunConfig(_write(tmp_path, text), home=home, progress=False))
    assert s.executed == ["splits", "generate", "memory", "train", "eval:expert", "eval:expert-cut", "results"]
    doc = s.results.read_text()
    assert "| level | expert | expert-cut |" in doc and "| L1 | 100.0 [" in doc and "(0/1) |" in doc
    assert "Regenerate: `artibench run exp.toml`" in doc and "Suite `artibench-s` sha256" in doc
    assert "--max-steps 20" in doc and str(home) not in doc.split("## Lineage")[0]
    with DataRoot(home).catalog(read_only=True) as c:
        (outputs,) = c.query("SELECT outputs FROM pipeline_stages WHERE run_id = ? AND stage = 'results'",
                             [s.run_id])[0]
    outputs = json.loads(outputs)
    written = (tmp_path / "docs" / "RESULTS.md").is_file()
    # the document is written only from one clean code version (a working tree with changes is not one)
    assert written == ("document" in outputs) and written != ("document_refused" in outputs)
    if written:
        assert (tmp_path / "docs" / "RESULTS.md").read_text() == doc


NO_FRAME = """
name = "noframe"
suite = "artibench-s"

[generate]
episodes_per_variation = 1
only = ["close_drawer/drawer/top"]
n_points = 256

[evaluate]
methods = ["expert"]
levels = ["L2"]
only = ["close_microwave2/microwave2/door"]
seeds = 1
episodes = 11
"""


def test_a_recording_that_cannot_be_written_is_named_and_the_study_goes_on(tmp_path):
    """The 11th seed's expert episode fails before its first action (tests/pipelines/test_failures.py);
    a file where the recordings' folder should be stops its recording, not the evaluation."""
    home = tmp_path / "home"
    home.mkdir()
    (home / "recordings").write_text("not a folder")
    s = run_pipeline(RunConfig(_write(tmp_path, NO_FRAME), home=home, progress=False))
    assert s.executed[-2:] == ["eval:expert", "results"] and s.results.is_file()
    (problem,) = s.problems
    assert problem.startswith("recording failed: noframe-expert-") and " L2: " in problem
    assert "PROBLEM   recording failed" in s.render()
    assert _stages(home, s.run_id)["eval:expert"][0] == "finished"

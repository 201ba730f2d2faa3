"""`artibench failures` and `view --compare` on a catalog with a known failure (a stored rollout)."""

import shutil

import pytest

from artibench.datasets.root import DataRoot
from artibench.pipelines.evaluate import EvalConfig, evaluate
from artibench.pipelines.failures import FailuresConfig, failures
from artibench.pipelines.memory import MemorySqlConfig, memory_sql
from artibench.pipelines.view import ViewConfig, view
from tests.conftest import tree_digest
from tests.viewer.test_recording import blueprint_cursor, entities, properties

#: the query docs/INSPECTING.md documents: failed episodes of one run, newest failure first
DOCUMENTED_SQL = ("SELECT uid, level, task, seed, failure_reason, failed_step FROM failures "
                  "WHERE run_id = 'ro' ORDER BY level, task, seed")


def test_failures_writes_one_recording_that_opens_on_the_failing_frame(rolled_out, tmp_path):
    home, _ = rolled_out
    s = failures(FailuresConfig(run="ro", out=tmp_path / "rrd", home=home, progress=False))
    assert s.episodes == 1
    (f,) = s.failures
    assert (f.seed, f.reason, f.failed_step, f.stored) == (0, "predicate_false_at_end", 7, True)
    assert f.plan_step.startswith("artidiffusion")  # the rollout's one plan step is the policy's
    assert sorted(p.name for p in (tmp_path / "rrd").iterdir()) == [f"{f.uid}.rrd"]
    props = properties(f.recording)
    assert props["uid"] == f.uid and props["start_frame"] == 7 and props["layout"] == "failure"
    assert blueprint_cursor(f.recording) == 7
    assert {"/world/cameras/front/rgb", "/predicate/success", "/plan/step", "/joints/panda_joint4/target"} \
        <= entities(f.recording)
    assert "predicate_false_at_end" in s.render() and f.uid in s.render()


def test_filters_and_list_only(rolled_out, tmp_path):
    home, _ = rolled_out
    s = failures(FailuresConfig(run="ro", level="L1", out=tmp_path / "a", home=home, progress=False))
    assert s.episodes == 0 and not s.failures and not (tmp_path / "a").exists()
    s = failures(FailuresConfig(run="ro", task="open_drawer", record=False, out=tmp_path / "b", home=home,
                                progress=False))
    assert len(s.failures) == 1 and s.failures[0].recording is None and not (tmp_path / "b").exists()


def test_unknown_run_bad_level_and_missing_sidecar_are_named(rolled_out, tmp_path):
    home, _ = rolled_out
    with pytest.raises(KeyError, match="no episodes of run 'nope'.*runs with episodes: .*ro"):
        failures(FailuresConfig(run="nope", home=home, progress=False))
    with pytest.raises(ValueError, match="--level 'L9' is not one of"):
        FailuresConfig(run="ro", level="L9")
    copy = tmp_path / "home"
    shutil.copytree(home, copy, symlinks=True)
    with DataRoot(copy).catalog(read_only=True) as c:
        (rec,) = c.episodes("rollouts/ro")
    (copy / rec.sidecar_path).unlink()
    before = tree_digest(copy)
    with pytest.raises(FileNotFoundError, match=f"sidecar missing for episode {rec.uid}"):
        failures(FailuresConfig(run="ro", home=copy, progress=False))
    assert tree_digest(copy) == before


def test_the_documented_query_returns_uids_that_view_takes(rolled_out, tmp_path):
    home, _ = rolled_out
    table = memory_sql(MemorySqlConfig(sql=DOCUMENTED_SQL, home=home)).splitlines()
    assert table[0].split("\t")[0] == "uid" and table[-1] == "(1 rows)"
    uid = table[1].split("\t")[0]
    out = view(ViewConfig(episode=uid, out=tmp_path / "q.rrd", home=home))
    assert properties(out)["uid"] == uid and properties(out)["start_frame"] == 7


def test_compare_puts_a_demo_and_a_rollout_of_the_same_seed_side_by_side(rolled_out, tmp_path):
    home, _ = rolled_out
    with DataRoot(home).catalog(read_only=True) as c:
        demo = [r for r in c.episodes("quickstart/open_drawer") if r.seed == 0][0]
        (ro,) = c.episodes("rollouts/ro")
        other = [r for r in c.episodes("quickstart/open_drawer") if r.seed == 1][0]
    out = view(ViewConfig(compare=(demo.uid, ro.uid), out=tmp_path / "c.rrd", home=home))
    got = entities(out)
    for prefix in (f"/demo-{demo.uid[:8]}", f"/rollout-{ro.uid[:8]}"):
        assert {f"{prefix}/world/cameras/front/rgb", f"{prefix}/predicate/success", f"{prefix}/episode"} <= got
    assert properties(out, "comparison")["uids"] == [demo.uid, ro.uid]
    with pytest.raises(ValueError, match="must share variation and seed"):
        view(ViewConfig(compare=(other.uid, ro.uid), out=tmp_path / "d.rrd", home=home))
    assert not (tmp_path / "d.rrd").exists()


#: an expert episode whose first motion is out of the arm's reach (found in the ArtiBench-S study):
#: the 11th standard test seed of this L2 variation fails before its first action and stores no frame
NO_FRAME_VARIATION, NO_FRAME_SEED = "close_microwave2/microwave2/door", 1758469977


def test_an_episode_that_failed_before_its_first_action_gets_a_recording_and_a_view(tmp_path):
    home = tmp_path / "home"
    evaluate(EvalConfig(levels=("L2",), seeds=1, episodes=11, only=(NO_FRAME_VARIATION,),
                        run_id="nf", home=home, wandb_mode="disabled", progress=False))
    s = failures(FailuresConfig(run="nf", out=tmp_path / "rrd", home=home, progress=False))
    (f,) = [f for f in s.failures if f.seed == NO_FRAME_SEED]
    assert (f.frames, f.failed_step, f.stored, f.reason) == (0, 0, False, "ik_unreachable:push")
    assert f.recording.is_file() and properties(f.recording)["failure_reason"] == "ik_unreachable:push"
    assert {"/episode", "/events/failure"} <= entities(f.recording)
    out = view(ViewConfig(episode=f.uid, out=tmp_path / "v.rrd", home=home))
    assert "/events/failure" in entities(out)

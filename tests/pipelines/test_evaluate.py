"""`artibench eval` and `artibench results`: stored rollouts, paired seeds, resume after a kill, the table."""

import json
import re
import shlex
from dataclasses import replace
from datetime import datetime
from pathlib import Path

import numpy as np
import pytest
import tyro

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.registry import ExpertAgentConfig, PolicyAgentConfig
from artibench.datasets.provenance import code_version
from artibench.datasets.root import DataRoot
from artibench.datasets.store import DatasetExistsError
from artibench.pipelines.eval_config import eval_command, eval_config_of, flat_run_config, run_config
from artibench.pipelines.evaluate import EvalConfig, evaluate
from artibench.pipelines.failures import FailuresConfig, failures
from artibench.pipelines.results import LevelResult, ResultsConfig, ResultsTable, method_label, results
from tests.conftest import kill_once_staged, tree_digest

VARIATION = "close_drawer/drawer/middle"  # L1, simulated, the quickest expert episodes


def test_a_method_is_named_with_its_variant():
    assert method_label("artibrain", "approach") == "artibrain"  # the default motion
    assert method_label("artibrain", "policy") == "artibrain (policy motion)"
    assert method_label("artibrain", "expert") == "artibrain (expert motion)"
    assert method_label("artibrain", "trajectory") == "artibrain (trajectory motion)"
    assert method_label("expert") == "expert" and method_label("policy") == "policy"
    assert ArtiBrainConfig().motion == "approach" and flat_run_config(run_config(EvalConfig()))["motion"] == "policy"
    assert method_label("artibrain", ablate=("reasoner", "segmentation")) == "artibrain w/o reasoner+segmentation"


def test_an_agent_is_a_subcommand_whose_flags_are_its_configs_fields():
    cfg = tyro.cli(EvalConfig, args=["--levels", "L1", "artibrain", "--checkpoint", "c", "--motion", "trajectory",
                                     "--seeds", "2"], config=(tyro.conf.CascadeSubcommandArgs,))
    assert cfg.agent == ArtiBrainConfig(checkpoint=Path("c"), motion="trajectory")
    assert cfg.levels == ("L1",) and cfg.seeds == 2 and cfg.agent_name == "artibrain"
    assert tyro.cli(EvalConfig, args=[]).agent == ExpertAgentConfig()
    stored = run_config(cfg)
    assert stored["agent"]["type"] == "artibrain" and stored["agent"]["motion"] == "trajectory"
    assert stored["agent"]["k"] == 3  # the agent's own tuning is stored too: a default may change, the run does not


def test_a_runs_command_is_printed_from_its_stored_config_and_parses_back_to_it():
    cfg = EvalConfig(agent=ArtiBrainConfig(checkpoint=Path("/ck/a b"), motion="trajectory", rerank=10,
                                           ablate=("reasoner",)), levels=("L1", "L3"), level_episodes=60)
    cmd = eval_command({**run_config(cfg), "run_id": "r1"})
    assert cmd.startswith("artibench eval artibrain --checkpoint '/ck/a b' --motion trajectory --approach-to grasp "
                          "--reasoner rules --retries 1 --memory-scope run --place-open 0.7 --rerank 10 "
                          "--ablate reasoner --lead-gain 1.0 --suite artibench-s --levels L1 L3")
    assert cmd.endswith("--level-episodes 60 --run-id r1")
    again = tyro.cli(EvalConfig, args=shlex.split(cmd)[2:], config=(tyro.conf.CascadeSubcommandArgs,))
    assert run_config(replace(again, run_id=None)) == run_config(cfg)
    policy = EvalConfig(agent=PolicyAgentConfig(checkpoint=Path("/h/runs/p")))
    assert "artibench eval policy --checkpoint $ARTIBENCH_HOME/runs/p --affordance oracle --lead-gain 1.2" in \
        eval_command(run_config(policy), lambda path: path.replace("/h/", "$ARTIBENCH_HOME/"))
    assert eval_command(run_config(EvalConfig())).startswith("artibench eval expert --suite artibench-s")
    # a run stored flat, before the agent was nested (and before these settings existed), prints as it ran
    legacy = {"agent": "artibrain", "motion": None, "retries": 1, "checkpoint": "c", "suite": "artibench-s",
              "levels": ["L1"], "seeds": 3, "episodes": 2, "split_seed": 0}
    assert eval_command(legacy) == ("artibench eval artibrain --checkpoint c --motion policy --retries 1 "
                                    "--memory-scope all --place-open None --rerank 1 --lead-gain 1.0 "
                                    "--suite artibench-s --levels L1 --seeds 3 --episodes 2 --split-seed 0 "
                                    "--pictures all")


def test_an_agents_settings_are_validated_in_its_config():
    with pytest.raises(ValueError, match="rerank"):
        ArtiBrainConfig(rerank=0)
    with pytest.raises(ValueError, match="memory_scope='some' is not run | all"):
        ArtiBrainConfig(memory_scope="some")
    with pytest.raises(ValueError, match="EvalConfig.render_backend 'opengl' is not one of"):
        EvalConfig(render_backend="opengl")
    with pytest.raises(ValueError, match="needs --checkpoint"):
        EvalConfig(agent=ArtiBrainConfig())
    assert EvalConfig(agent=ArtiBrainConfig(motion="expert")).agent.checkpoint is None  # the scripted reference
    assert ArtiBrainConfig(retries=4).k == 5  # one memory entry per attempt, at least 3


def test_flat_settings_go_to_the_agent_that_has_them():
    cfg = eval_config_of({"agent": "policy", "checkpoint": "c", "retries": 2, "levels": ["L0"], "seeds": 1})
    assert cfg.agent == PolicyAgentConfig(checkpoint="c") and cfg.levels == ("L0",)  # retries: artibrain's only
    assert eval_config_of({"agent": "artibrain", "motion": "expert", "retries": 2}).agent.retries == 2
    with pytest.raises(ValueError, match="retrys: not a setting of the evaluation or of any agent"):
        eval_config_of({"agent": "artibrain", "motion": "expert", "retrys": 2})
    with pytest.raises(ValueError, match="agent 'oracle' is not one of"):
        eval_config_of({"agent": "oracle"})


@pytest.mark.parametrize("k, n, low, high", [  # Newcombe (1998), Statistics in Medicine 17:857, Table I
    (81, 263, 0.2553, 0.3662), (15, 148, 0.0624, 0.1605), (0, 20, 0.0, 0.1611), (1, 29, 0.0061, 0.1718)])
def test_a_cells_interval_is_wilsons_over_episodes(k, n, low, high):
    r = LevelResult("L0", "m", [0.5, 1.0, 0.75], n, k)
    assert r.rate == pytest.approx(k / n)
    assert r.ci == pytest.approx((low, high), abs=5e-5)
    assert 0.0 <= r.ci[0] <= r.rate <= r.ci[1] <= 1.0


def test_every_interval_stays_inside_0_to_100_and_a_cell_shows_it():
    table = ResultsTable([LevelResult("L0", "m", [1.0, 1.0], 24, 24), LevelResult("L1", "m", [0.0], 6, 0)])
    assert all(0.0 <= x <= 1.0 for r in table.rows for x in r.ci)
    assert "| L0 | 100.0 [86.2, 100.0] (24/24) |" in table.markdown()
    assert table.csv().splitlines()[0].startswith("level,method,successes,episodes,ci_low,ci_high")
    # the half-width the study needs: 60 episodes at a 50 % rate
    low, high = LevelResult("L0", "m", [], 60, 30).ci
    assert (high - low) / 2 < 0.13


@pytest.fixture(scope="module")
def expert_eval(tmp_path_factory):
    home = tmp_path_factory.mktemp("eval") / "home"
    s = evaluate(EvalConfig(levels=("L1", "L3"), seeds=2, episodes=1, only=(VARIATION,),
                            run_id="ev", home=home, progress=False))
    return home, s


def test_an_evaluation_stores_rollouts_and_writes_results(expert_eval):
    home, s = expert_eval
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.episodes("eval/ev")
        (run,) = c.query("SELECT kind, status, metrics FROM runs WHERE run_id = 'ev'")
    assert len(rows) == 2 and {r.source for r in rows} == {"rollout"} and {r.run_id for r in rows} == {"ev"}
    assert all(r.episode_index is not None and (home / r.sidecar_path).is_file() for r in rows)
    assert run[:2] == ("eval", "finished")
    cell = s.table.cell("L1", "expert")
    assert cell.episodes == 2 and cell.successes == sum(r.success for r in rows)
    assert json.loads(run[2])["success/L1"] == pytest.approx(cell.rate)
    assert s.table.cell("L3", "expert").episodes == 0  # requested, none of its variations selected
    assert "| L3 | not run |" in (s.run_dir / "results.md").read_text()
    assert (s.run_dir / "results.csv").read_text().startswith("level,method,successes,episodes,ci_low,ci_high")
    assert (s.run_dir / "results.png").read_bytes()[:4] == b"\x89PNG"
    assert list((s.run_dir / "wandb").glob("offline-run-*")), "no offline W&B run"


def test_results_regenerates_the_table_from_the_catalog_with_provenance(expert_eval, tmp_path):
    home, s = expert_eval
    text = results(ResultsConfig(run=("ev",), out=tmp_path / "RESULTS.md", home=home))
    assert text == s.table.markdown()
    doc = (tmp_path / "RESULTS.md").read_text()
    assert "artibench eval expert --suite artibench-s" in doc and "prismatic_closed@1" in doc
    assert "--max-steps" not in doc and "each env's max_episode_steps (200 frames" in doc  # the budget, stated
    assert f"| {code_version()} | finished |" in doc  # the code the run's episodes came from
    assert (tmp_path / "RESULTS.csv").is_file() and (tmp_path / "RESULTS.png").is_file()
    with pytest.raises(KeyError, match="no evaluation run 'nope'"):
        results(ResultsConfig(run=("nope",), home=home))


def test_an_existing_evaluation_is_refused_unchanged(expert_eval):
    home, _ = expert_eval
    before = tree_digest(home / "datasets")
    with pytest.raises(DatasetExistsError, match="evaluation 'ev' already exists"):
        evaluate(EvalConfig(levels=("L1",), seeds=2, episodes=1, only=(VARIATION,), run_id="ev",
                            home=home, progress=False))
    assert tree_digest(home / "datasets") == before


def test_a_killed_evaluation_resumes_without_repeating_or_dropping(tmp_path):
    home = tmp_path / "home"
    found = kill_once_staged(["eval", "expert", "--levels", "L1", "--seeds", "6", "--episodes", "1",
                              "--only", VARIATION, "--run-id", "k", "--home", str(home), "--wandb-mode", "disabled",
                              "--no-progress"], home / "staging" / "eval" / "k")
    staged = {name: rec["created_at"] for name, rec in found.items()}
    assert 1 <= len(staged) < 6, f"kill came too late or too early: {len(staged)} staged"
    from artibench.pipelines.doctor import DoctorConfig, doctor

    found = doctor(DoctorConfig("eval/k", home=home))  # what the kill left is named before the resume
    assert "staging" in {p.check for p in found.problems} and found.exit_code == 1
    s = evaluate(EvalConfig(levels=("L1",), seeds=6, episodes=1, only=(VARIATION,), run_id="k",
                            resume=True, home=home, wandb_mode="disabled", progress=False))
    with DataRoot(home).catalog(read_only=True) as c:
        rows = c.episodes("eval/k")
    assert len(rows) == 6 and len({r.uid for r in rows}) == 6 and len({r.seed for r in rows}) == 6
    assert s.new_episodes == 6 - len(staged)
    for r in rows:  # the episodes finished before the kill are kept, not re-simulated
        if r.uid in staged:  # (the catalog's TIMESTAMP drops the UTC offset the record carries)
            stamp = datetime.fromisoformat(staged[r.uid]).replace(tzinfo=None)
            assert datetime.fromisoformat(r.created_at) == stamp


def test_a_resume_keeps_the_runs_settings_and_may_add_levels(tmp_path):
    home = tmp_path / "home"
    only = (VARIATION, "close_drawer/drawer/top@L0")  # an L1 and an L0 variation

    def ev(**kw):
        return evaluate(EvalConfig(**{"levels": ("L1",), "seeds": 1, "episodes": 1, "only": only, "run_id": "r",
                                      "home": home, "wandb_mode": "disabled", "progress": False, **kw}))

    assert ev().new_episodes == 1  # the L1 variation only
    before = tree_digest(home / "datasets"), (home / "runs" / "r" / "eval_config.json").read_bytes()
    with pytest.raises(ValueError, match=r"--resume r: .*max_steps \(stored None, now 150\)"):
        ev(resume=True, max_steps=150)
    with pytest.raises(ValueError, match=r"seeds \(stored 1, now 2\)"):
        ev(resume=True, levels=("L0",), seeds=2)
    assert (tree_digest(home / "datasets"), (home / "runs" / "r" / "eval_config.json").read_bytes()) == before
    # a new level: only its episodes run; workers may change
    s = ev(resume=True, levels=("L0",), workers=2)
    assert s.new_episodes == 1 and s.episodes == 2
    assert [s.table.cell(lv, "expert").episodes for lv in ("L0", "L1")] == [1, 1]
    with DataRoot(home).catalog(read_only=True) as c:
        (conf,) = c.query("SELECT config FROM runs WHERE run_id = 'r'")[0]
    assert json.loads(conf)["levels"] == ["L0", "L1"]  # so `artibench results` shows both
    assert json.loads(conf)["code"] == [code_version()]  # one code version made every episode


def test_a_run_stored_before_a_setting_existed_resumes_only_as_it_ran(tmp_path):
    from artibench.pipelines.evaluate import resumed

    root = DataRoot(tmp_path / "home")
    cfg = EvalConfig(agent=ArtiBrainConfig(motion="expert"), levels=("L4",), run_id="old", home=root.path)
    flat = flat_run_config(run_config(cfg))  # stored flat, before the agent was nested, and before these settings
    legacy = {k: v for k, v in flat.items() if k not in ("place_open", "memory_scope", "rerank", "code")}
    with root.catalog() as c:
        c.start_run("old", "eval", json.dumps(legacy), "runs/old")
    with pytest.raises(ValueError, match=r"memory_scope \(stored 'all', now 'run'\); "
                                         r"place_open \(stored None, now 0.7\)"):
        resumed(replace(cfg, resume=True), root, "old")
    agent = replace(cfg.agent, place_open=None, memory_scope="all")
    levels, codes = resumed(replace(cfg, resume=True, agent=agent), root, "old")
    assert levels == ("L4",) and codes == ["not recorded", code_version()]
    with root.catalog() as c:  # stored nested: the same comparison
        c.start_run("new", "eval", json.dumps(run_config(cfg)), "runs/new")
    with pytest.raises(ValueError, match=r"retries \(stored 1, now 2\)"):
        resumed(replace(cfg, resume=True, agent=replace(cfg.agent, retries=2)), root, "new")
    assert resumed(replace(cfg, resume=True, levels=("L3", "L4")), root, "new")[0] == ("L3", "L4")


def test_a_run_stored_before_the_lead_gain_resumes_at_gain_1_and_the_expert_ignores_it(tmp_path):
    from artibench.pipelines.evaluate import resumed

    root = DataRoot(tmp_path / "home")
    runs = {"pol": EvalConfig(agent=PolicyAgentConfig(checkpoint="c"), levels=("L0",), run_id="pol", home=root.path),
            "exp": EvalConfig(levels=("L0",), run_id="exp", home=root.path)}
    with root.catalog() as c:
        for run_id, cfg in runs.items():  # as runs stored flat, before the lead gain existed: no lead_gain
            stored = {k: v for k, v in flat_run_config(run_config(cfg)).items() if k != "lead_gain"}
            c.start_run(run_id, "eval", json.dumps(stored), f"runs/{run_id}")
    with pytest.raises(ValueError, match=r"lead_gain \(stored 1.0, now 1.2\)"):
        resumed(replace(runs["pol"], resume=True), root, "pol")
    pol = replace(runs["pol"], resume=True, agent=PolicyAgentConfig(checkpoint="c", lead_gain=1.0))
    assert resumed(pol, root, "pol")[0] == ("L0",)
    assert resumed(replace(runs["exp"], resume=True), root, "exp")[0] == ("L0",)
    with pytest.raises(ValueError, match=r"PolicyAgentConfig.lead_gain must be in \(0, 3\], got 0"):
        PolicyAgentConfig(checkpoint="c", lead_gain=0)
    # the default: the policy alone at DEFAULT_LEAD_GAIN, artibrain's policy motion at 1 (as it was measured)
    assert ArtiBrainConfig().lead_gain == 1.0 and runs["pol"].agent.lead_gain == 1.2


def test_a_policy_evaluation_stores_its_failures_for_inspection(trained, tmp_path):
    home = trained.parent.parent
    s = evaluate(EvalConfig(agent=PolicyAgentConfig(checkpoint=trained), levels=("L1",), seeds=1, episodes=1,
                            only=("open_drawer/drawer/middle",), max_steps=8, run_id="evp", home=home,
                            wandb_mode="disabled", progress=False))
    assert s.table.cell("L1", "policy").episodes == 1 and s.table.cell("L1", "policy").successes == 0
    f = failures(FailuresConfig(run="evp", out=tmp_path / "rrd", home=home, progress=False))
    (one,) = f.failures
    assert one.level == "L1" and one.failed_step == 7 and one.recording.is_file()


def test_bad_evaluation_configs_are_named():
    with pytest.raises(ValueError, match="str is not a registered agent config"):
        EvalConfig(agent="oracle")
    with pytest.raises(TypeError, match="checkpoint"):
        PolicyAgentConfig()
    with pytest.raises(ValueError, match="levels: \\['L7'\\] not in"):
        EvalConfig(levels=("L7",))
    with pytest.raises(ValueError, match="--resume needs the --run-id"):
        EvalConfig(resume=True)


def test_two_workers_store_the_same_evaluation_as_one(expert_eval, tmp_path):
    import pyarrow.parquet as pq

    home_one, one = expert_eval
    two = evaluate(EvalConfig(levels=("L1", "L3"), seeds=2, episodes=1, only=(VARIATION,),
                              run_id="ev", home=tmp_path / "home", workers=2, wandb_mode="disabled", progress=False))
    assert two.new_episodes == one.episodes == two.episodes == 2
    assert (one.workers, two.workers) == (1, 2) and "run now on 2 workers)" in two.render()  # 2 episodes: auto keeps 1
    assert two.table.metrics() == one.table.metrics()
    rows = []
    for home in (home_one, tmp_path / "home"):
        with DataRoot(home).catalog(read_only=True) as c:
            rows.append([(r.uid, r.episode_index, r.seed, r.frames, r.success, r.failure_reason)
                         for r in c.episodes("eval/ev")])
        data = DataRoot(home).dataset_path("eval/ev").resolve() / "data"
        rows.append(pq.read_table(next(data.rglob("*.parquet")), columns=["episode_index", "index", "action"])
                    .to_pydict())
    assert rows[0] == rows[2] and len(rows[0]) == 2  # same episodes, order and outcomes
    assert rows[1]["episode_index"] == rows[3]["episode_index"] and rows[1]["index"] == rows[3]["index"]
    np.testing.assert_allclose(np.asarray(rows[1]["action"]), np.asarray(rows[3]["action"]))


def test_bad_worker_settings_of_an_evaluation_are_named():
    with pytest.raises(ValueError, match="workers must be >= 0"):
        EvalConfig(workers=-1)
    with pytest.raises(ValueError, match="executor='dask' is not one of"):
        EvalConfig(executor="dask")


def test_level_episodes_gives_every_level_at_least_that_many_episodes():
    from artibench.pipelines.evaluate import episodes_by_level

    # ArtiBench-S's test variations per level; 3 seeds and at least 60 episodes a level
    counts = {"L0": 12, "L1": 3, "L2": 4, "L3": 3, "L4": 14}
    per = episodes_by_level(1, 60, 3, counts)
    assert per == {"L0": 2, "L1": 7, "L2": 5, "L3": 7, "L4": 2}
    assert all(60 <= 3 * counts[lv] * n < 60 + 3 * counts[lv] for lv, n in per.items())  # the fewest that reach it
    assert episodes_by_level(4, 60, 3, counts)["L0"] == 4  # never fewer than --episodes
    assert episodes_by_level(2, None, 3, counts) == dict.fromkeys(counts, 2)
    with pytest.raises(ValueError, match="level_episodes"):
        EvalConfig(level_episodes=0)


def test_a_level_with_one_variation_runs_more_episodes_and_the_table_counts_them(tmp_path):
    from artibench.pipelines.evaluate import plan_episodes

    home = tmp_path / "home"
    only = (VARIATION, "close_drawer/drawer/top@L0", "close_drawer/drawer/bottom@L0")
    cfg = EvalConfig(levels=("L0", "L1"), seeds=2, episodes=1, level_episodes=4, only=only,
                     run_id="lv", home=home, wandb_mode="disabled", progress=False)
    jobs, _, _, _, per_level = plan_episodes(cfg, home)
    assert per_level == {"L0": 1, "L1": 2}
    of_l1 = [(k, seed) for spec, k, seed in jobs if spec.variation == VARIATION]
    assert [k for k, _ in of_l1] == [0, 0, 1, 1] and len({seed for _, seed in of_l1}) == 4
    assert len(jobs) == 8
    s = evaluate(replace(cfg, levels=("L1",)))  # the L1 variation alone: its blocks as planned with both levels
    assert s.table.cell("L1", "expert").episodes == 4
    conf = json.loads((s.run_dir / "eval_config.json").read_text())
    assert conf["episodes_per_level"] == per_level
    text = results(ResultsConfig(run=("lv",), home=home))
    assert text == s.table.markdown()


def test_held_out_phrasings_replace_the_suites_and_are_stored_with_each_episode(tmp_path):
    from artibench.agent.language_bench import phrasings
    from artibench.datasets.suite import load_suite

    suite = load_suite("artibench-s")
    held = phrasings(suite, VARIATION, "held-out")
    assert held and not set(held) & set(suite.variations[VARIATION].instructions)
    s = evaluate(EvalConfig(levels=("L1",), seeds=2, episodes=1, only=(VARIATION,), run_id="lang",
                            instructions="held-out", home=tmp_path, progress=False))
    with DataRoot(tmp_path).catalog() as c:
        got = [r[0] for r in c.con.execute("SELECT instruction FROM episodes WHERE run_id = 'lang'").fetchall()]
    assert len(got) == s.episodes == 2 and set(got) <= set(held)
    with pytest.raises(ValueError, match=re.escape("EvalConfig.instructions='heldout' is not suite | dev | held-out")):
        EvalConfig(instructions="heldout")

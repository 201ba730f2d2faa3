"""The pipeline room's tables through its repository, on a real DuckDB catalog."""

from artibench.datasets.root import DataRoot
from artibench.pipelines import pipeline_log


def test_a_run_and_its_stages_are_written_reused_and_read_back(tmp_path):
    root = DataRoot(tmp_path)
    with root.catalog() as c:
        pipeline_log.start_run(c, "exp-1", "exp", "/x/exp.toml", "e" * 64, "s" * 64, "0.1.0+gabc")
        pipeline_log.record_stage(c, "exp-1", "generate", 0, "k-gen", '{"deps": {}}', "running")
        pipeline_log.record_stage(c, "exp-1", "generate", 0, "k-gen", '{"deps": {}}', "finished", "suite/train",
                                  "h" * 64, {"dataset": "datasets/suite/train"}, {"episodes": 3}, 1.5)
        pipeline_log.record_stage(c, "exp-1", "train", 1, "k-train", '{"deps": {"generate": "hhh"}}', "failed",
                                  seconds=0.2)
        pipeline_log.finish_run(c, "exp-1", "failed")
    with root.catalog(read_only=True) as c:
        (run,) = pipeline_log.recent_runs(c, 5)
        assert (run.run_id, run.status) == ("exp-1", "failed") and run.finished_at >= run.started_at
        gen, train = pipeline_log.stages_of(c, "exp-1")
        assert (gen.stage, gen.status, gen.outputs, gen.metrics, gen.seconds) == (
            "generate", "finished", {"dataset": "datasets/suite/train"}, {"episodes": 3}, 1.5)
        assert train.inputs == {"deps": {"generate": "hhh"}} and train.output_ref is None
        assert pipeline_log.finished_stage(c, "k-gen").output_hash == "h" * 64
        assert pipeline_log.finished_stage(c, "k-train") is None  # failed stages are not reused
        assert pipeline_log.producing_stage(c, "suite/train")[0] == "exp-1"
        assert [r.run_id for r in pipeline_log.runs_matching(c, "exp")] == ["exp-1"]
        assert pipeline_log.runs_matching(c, "nope") == []

"""The `artibench` command: one verb per subcommand, each a thin call into `pipelines/`."""

from __future__ import annotations

import signal
import sys
from pathlib import Path
from typing import Annotated, Literal

import tyro

from artibench.pipelines.doctor import DoctorConfig, doctor
from artibench.pipelines.evaluate import EvalConfig, evaluate
from artibench.pipelines.failures import FailuresConfig, failures
from artibench.pipelines.generate import GenerateConfig, generate
from artibench.pipelines.memory import (
    MemoryQueryConfig,
    MemoryReembedConfig,
    MemorySqlConfig,
    MemorySyncConfig,
    memory_sql,
    query_memory,
    reembed_memory,
    sync_memory,
)
from artibench.pipelines.publish import PublishConfig, publish
from artibench.pipelines.quickstart import QuickstartConfig, quickstart
from artibench.pipelines.results import ResultsConfig, results
from artibench.pipelines.rollout import RolloutConfig, rollout
from artibench.pipelines.runner import RunConfig, run_pipeline
from artibench.pipelines.runs import RunsConfig, runs
from artibench.pipelines.splits import SplitsConfig, make_splits, show_suite
from artibench.pipelines.stats import StatsConfig, stats
from artibench.pipelines.train import TrainConfig, train
from artibench.pipelines.view import ViewConfig, view

#: flags without a ``--cfg.`` prefix
Flags = tyro.conf.arg(name="")

#: errors that are the user's input, reported as one line (no traceback)
USER_ERRORS = (ValueError, KeyError, FileNotFoundError, FileExistsError, PermissionError, RuntimeError)


def quickstart_cmd(cfg: Annotated[QuickstartConfig, Flags]) -> None:
    """Generate a few drawer-opening demos, record one in Rerun, and print where everything went."""
    print(quickstart(cfg).render())


def generate_cmd(cfg: Annotated[GenerateConfig, Flags]) -> None:
    """Generate scripted demonstrations into a LeRobot dataset + MCAP sidecars + catalog."""
    print(generate(cfg).render())


def view_cmd(cfg: Annotated[ViewConfig, Flags]) -> None:
    """Write a Rerun recording (.rrd) of a stored episode, or of two side by side (--compare)."""
    out: Path = view(cfg)
    print(f"recording {out}   (open it: rerun {out})")


def failures_cmd(cfg: Annotated[FailuresConfig, Flags]) -> None:
    """List a run's failed episodes and write one recording each, opening on the failing frame."""
    print(failures(cfg).render())


def suite_cmd(action: tyro.conf.Positional[Literal["show"]], name: tyro.conf.Positional[str] = "artibench-s") -> None:
    """Print a suite: counts, then every variation with its level (`artibench suite show artibench-s`)."""
    print(show_suite(name))


def splits_cmd(cfg: Annotated[SplitsConfig, Flags]) -> None:
    """Write a suite's split manifest (level, split, task, variation, episode seed) with its content hash."""
    print(make_splits(cfg))


MemoryCommand = (
    Annotated[MemoryQueryConfig, tyro.conf.subcommand("query")]
    | Annotated[MemorySqlConfig, tyro.conf.subcommand("sql")]
    | Annotated[MemoryReembedConfig, tyro.conf.subcommand("reembed")]
    | Annotated[MemorySyncConfig, tyro.conf.subcommand("sync")]
)
MEMORY_ACTIONS = {MemoryQueryConfig: query_memory, MemorySqlConfig: memory_sql,
                  MemoryReembedConfig: reembed_memory, MemorySyncConfig: sync_memory}


def memory_cmd(cmd: Annotated[MemoryCommand, Flags]) -> None:
    """The affordance memory bank: query, sql (read-only), reembed, sync."""
    print(MEMORY_ACTIONS[type(cmd)](cmd))


def stats_cmd(cfg: Annotated[StatsConfig, Flags]) -> None:
    """Success and memory-growth tables, and PNG plots of both."""
    print(stats(cfg))


def train_cmd(cfg: Annotated[TrainConfig, Flags]) -> None:
    """Train ArtiDiffusion (or the `dp` baseline) on a stored dataset; checkpoints under runs/<run_id>/."""
    print(train(cfg).render())


def rollout_cmd(cfg: Annotated[RolloutConfig, Flags]) -> None:
    """Roll a trained policy out closed-loop on held-out seeds of a task and report its success rate."""
    print(rollout(cfg).render())


def eval_cmd(cfg: Annotated[EvalConfig, Flags]) -> None:
    """Evaluate an agent over a suite's test levels on paired seeds; rollouts stored, results table written."""
    print(evaluate(cfg).render())


def results_cmd(cfg: Annotated[ResultsConfig, Flags]) -> None:
    """Merge evaluation runs from the catalog into one level × method table (--out docs/RESULTS.md)."""
    print(results(cfg))


def publish_cmd(cfg: Annotated[PublishConfig, Flags]) -> None:
    """Validate a dataset (or an evaluation's results), stage it with its card, upload it to the Hub."""
    print(publish(cfg).render())


def run_cmd(cfg: Annotated[RunConfig, Flags]) -> None:
    """Run an experiment file's pipeline (splits → demos → memory → policy → evaluation → results), reusing
    every stage whose inputs did not change. Exits 1 when something went wrong outside the stages' data
    (a failure recording that could not be written)."""
    summary = run_pipeline(cfg)
    print(summary.render())
    if summary.problems:
        raise SystemExit(1)


def runs_cmd(cfg: Annotated[RunsConfig, Flags]) -> None:
    """Past pipeline runs (`artibench runs`), or one in full (`artibench runs show <id>`)."""
    print(runs(cfg))


def doctor_cmd(cfg: Annotated[DoctorConfig, Flags]) -> None:
    """Check a dataset (loader, indices, frame counts, sidecar checksums, catalog); --repair keeps the verified
    episodes."""
    report = doctor(cfg)
    print(report.render())
    if report.exit_code:  # a script or CI can tell an unhealthy dataset from a healthy one
        raise SystemExit(report.exit_code)


class Terminated(KeyboardInterrupt):
    """SIGTERM (``kill``, a batch scheduler's stop) delivered as Ctrl-C is: the pipelines' cleanup
    runs (staged episodes committed, the catalog run marked ``killed``, W&B closed) instead of the
    process vanishing with its run left ``running``."""

    def __init__(self, signum: int):
        super().__init__(f"signal {signum}")
        self.signum = signum


def _terminate(signum: int, _frame) -> None:
    raise Terminated(signum)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script. Returns the exit code (128 + the signal's number when
    stopped by SIGINT or SIGTERM)."""
    signal.signal(signal.SIGTERM, _terminate)
    commands = {"quickstart": quickstart_cmd, "generate": generate_cmd, "view": view_cmd,
                "suite": suite_cmd, "splits": splits_cmd, "memory": memory_cmd, "stats": stats_cmd,
                "train": train_cmd, "rollout": rollout_cmd, "failures": failures_cmd,
                "eval": eval_cmd, "results": results_cmd, "publish": publish_cmd,
                "run": run_cmd, "runs": runs_cmd, "doctor": doctor_cmd}
    try:
        tyro.extras.subcommand_cli_from_dict(commands, args=argv, prog="artibench")
    except USER_ERRORS as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"artibench: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        signum = getattr(exc, "signum", signal.SIGINT)
        print(f"artibench: stopped by {signal.Signals(signum).name}; what finished is kept "
              "(generate, train, eval and rollout continue with --resume)", file=sys.stderr)
        return 128 + signum
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""The `artibench` command: one verb per subcommand, each a thin call into `pipelines/`.

A verb's module is imported only when that verb runs: `artibench --help` lists the verbs from the
table below without importing torch, LeRobot or SAPIEN, and `artibench memory sql` imports DuckDB's
side of the project only (``bench/cli_start.py`` measures both).
"""

from __future__ import annotations

import difflib
import importlib
import os
import signal
import sys
from collections.abc import Callable
from dataclasses import dataclass
from typing import Annotated, Literal

import tyro

#: flags without a ``--cfg.`` prefix
Flags = tyro.conf.arg(name="")

#: errors that are the user's input, reported as one line (no traceback)
USER_ERRORS = (ValueError, KeyError, FileNotFoundError, FileExistsError, PermissionError, RuntimeError)


def _render(result) -> int:
    print(result.render())
    return 0


def _print(result) -> int:
    print(result)
    return 0


def _view(out) -> int:
    print(f"recording {out}   (open it: rerun {out})")
    return 0


def _doctor(report) -> int:
    print(report.render())
    return report.exit_code  # a script or CI can tell an unhealthy dataset from a healthy one


def _run(summary) -> int:
    print(summary.render())
    return 1 if summary.problems else 0  # something went wrong outside the stages' data


@dataclass(frozen=True)
class Verb:
    """One subcommand: ``run`` of ``module``, called with a ``config`` parsed from the flags (or, with
    no ``config``, ``run`` parsed as a function of its own arguments)."""

    module: str
    run: str
    summary: str  # what `artibench --help` lists and the verb's --help opens with
    config: str | None = None
    show: Callable[[object], int] = _render  # prints the result and returns the exit code


def suite_cmd(action: tyro.conf.Positional[Literal["show"]], name: tyro.conf.Positional[str] = "artibench-s") -> str:
    """Print a suite: counts, then every variation with its level (`artibench suite show artibench-s`)."""
    from artibench.pipelines.splits import show_suite

    return show_suite(name)


P = "artibench.pipelines."
VERBS: dict[str, Verb] = {
    "quickstart": Verb(P + "quickstart", "quickstart", "Generate a few drawer-opening demos, record one in Rerun, "
                       "and print where everything went.", "QuickstartConfig"),
    "generate": Verb(P + "generate", "generate", "Generate scripted demonstrations into a LeRobot dataset + MCAP "
                     "sidecars + catalog.", "GenerateConfig"),
    "view": Verb(P + "view", "view", "Write a Rerun recording (.rrd) of a stored episode, or of two side by side "
                 "(--compare).", "ViewConfig", _view),
    "suite": Verb("artibench.cli", "suite_cmd", "Print a suite: counts, then every variation with its level.",
                  show=_print),
    "splits": Verb(P + "splits", "make_splits", "Write a suite's split manifest (level, split, task, variation, "
                   "episode seed) with its content hash.", "SplitsConfig", _print),
    "memory": Verb(P + "memory", "memory_cmd", "The affordance memory bank: query, sql (read-only), reembed, sync.",
                   show=_print),
    "stats": Verb(P + "stats", "stats", "Success and memory-growth tables, and PNG plots of both.", "StatsConfig",
                  _print),
    "train": Verb(P + "train", "train", "Train a policy (the subcommand: artidiffusion, dp, or either's -tiny "
                  "size) on a stored dataset; checkpoints under runs/<run_id>/.", "TrainConfig"),
    "rollout": Verb(P + "rollout", "rollout", "Roll a trained policy out closed-loop on held-out seeds of a task "
                    "and report its success rate.", "RolloutConfig"),
    "failures": Verb(P + "failures", "failures", "List a run's failed episodes and write one recording each, "
                     "opening on the failing frame.", "FailuresConfig"),
    "eval": Verb(P + "evaluate", "evaluate", "Evaluate an agent over a suite's test levels on paired seeds; "
                 "rollouts stored, results table written.", "EvalConfig"),
    "results": Verb(P + "results", "results", "Merge evaluation runs from the catalog into one level × method "
                    "table (--out docs/RESULTS.md).", "ResultsConfig", _print),
    "export": Verb(P + "export", "export", "Write one stored episode as a self-contained Foxglove MCAP file "
                   "(colour, fused cloud, affordance and the sidecar, one timeline).", "ExportConfig"),
    "publish": Verb(P + "publish", "publish", "Validate a dataset (or an evaluation's results), stage it with its "
                    "card, upload it to the Hub.", "PublishConfig"),
    "run": Verb(P + "runner", "run_pipeline", "Run an experiment file's pipeline (splits → demos → memory → policy "
                "→ evaluation → results), reusing every stage whose inputs did not change; exits 1 when a failure "
                "recording could not be written.", "RunConfig", _run),
    "runs": Verb(P + "runs", "runs", "Past pipeline runs (`artibench runs`), or one in full "
                 "(`artibench runs show <id>`).", "RunsConfig", _print),
    "doctor": Verb(P + "doctor", "doctor", "Check a dataset (loader, indices, frame counts, sidecar checksums, "
                   "catalog); --repair keeps the verified episodes.", "DoctorConfig", _doctor),
}


def usage() -> str:
    width = max(map(len, VERBS))
    lines = ["usage: artibench <command> [options]   (artibench <command> --help for its options)", "",
             "commands:"]
    lines += [f"  {name:<{width}}  {v.summary}" for name, v in VERBS.items()]
    return "\n".join(lines)


def _call(verb: Verb, name: str, args: list[str]) -> int:
    module = importlib.import_module(verb.module)
    run = getattr(module, verb.run)
    prog = f"artibench {name}"
    if verb.config is None:
        result = tyro.cli(run, args=args, prog=prog, description=verb.summary)
    else:
        result = tyro.cli(_taking(getattr(module, verb.config), run), args=args, prog=prog,
                          description=verb.summary)
    return verb.show(result)


def _taking(config: type, run: Callable) -> Callable:
    """``run`` as a function of one flattened ``config``: tyro parses a function's arguments and lets a
    config's own validation error (``__post_init__``) through to the one-line report, where a config
    parsed as the root type would turn it into a usage error."""

    def call(cfg):
        return run(cfg)

    # a subcommand's flags (``eval``'s agent) and its parent's may come in any order
    call.__annotations__ = {"cfg": Annotated[config, Flags, tyro.conf.CascadeSubcommandArgs]}
    return call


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
    try:
        return _main(sys.argv[1:] if argv is None else list(argv))
    except BrokenPipeError:  # `artibench … | head`: the reader left; say nothing more
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


def _main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(usage(), file=sys.stdout if argv else sys.stderr)
        return 0 if argv else 2
    name, args = argv[0], argv[1:]
    if name not in VERBS:
        close = difflib.get_close_matches(name, VERBS, n=1)
        print(f"artibench: error: unknown command {name!r}" + (f"; did you mean {close[0]!r}?" if close else "")
              + f" (commands: {', '.join(VERBS)})", file=sys.stderr)
        return 2
    signal.signal(signal.SIGTERM, _terminate)
    try:
        return _call(VERBS[name], name, args)
    except USER_ERRORS as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"artibench: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        signum = getattr(exc, "signum", signal.SIGINT)
        print(f"artibench: stopped by {signal.Signals(signum).name}; what finished is kept "
              "(generate, train, eval and rollout continue with --resume)", file=sys.stderr)
        return 128 + signum


if __name__ == "__main__":
    sys.exit(main())

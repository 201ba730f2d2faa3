"""Experiment files for `artibench run`: one TOML or YAML file naming the whole experiment.

    name = "drawers"               # names the pipeline's datasets and runs
    suite = "artibench-s"
    split_seed = 0

    [generate]                     # the training split's demonstrations (GenerateConfig fields)
    episodes_per_variation = 50
    only = ["open_drawer/*"]

    [train]                        # the policy (TrainConfig fields)
    policy = "artidiffusion"
    steps = 6000

    [evaluate]                     # the evaluation (EvalConfig fields) and the methods compared
    methods = ["expert", "policy", "artibrain"]
    levels = ["L0", "L1", "L2"]
    seeds = 3
    episodes = 2

Everything is checked before any work starts, and each error names the file and the field: an
unknown key (a typo never silently falls back to a default), a suite that does not load, a level
that does not exist or has no test variation selected, ``only`` patterns that select nothing, a
method that is not an agent, a method that needs a policy without a ``[train]`` section. The
fields the runner manages itself (dataset names, run ids, resume, home, progress) are refused.
"""

from __future__ import annotations

import fnmatch
import re
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path

import yaml

from artibench.agent.registry import AGENTS, NEEDS_CHECKPOINT
from artibench.datasets.features import LEVELS
from artibench.datasets.suite import Suite, SuiteError, load_suite
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.pipelines.evaluate import ARTIBRAIN_ONLY, EvalConfig
from artibench.pipelines.generate import GenerateConfig
from artibench.pipelines.train import TrainConfig

#: fields of the stage configs that the runner sets itself
MANAGED = {"generate": {"task", "episodes", "seed_start", "suite", "split", "split_seed", "dataset", "home",
                        "resume", "overwrite", "progress"},
           "train": {"dataset", "run_id", "resume", "home", "progress"},
           "evaluate": {"agent", "suite", "split_seed", "checkpoint", "run_id", "resume", "home", "progress"}}
TOP = {"name", "suite", "split_seed", "generate", "train", "evaluate"}
CONFIGS = {"generate": GenerateConfig, "train": TrainConfig, "evaluate": EvalConfig}


class ExperimentError(ValueError):
    """An experiment file is malformed; the message names the file and the field."""


@dataclass(frozen=True)
class Experiment:
    """A validated experiment. Sections hold only the fields the file sets (the rest keep defaults)."""

    path: Path
    name: str
    suite: Suite
    split_seed: int
    generate: dict = field(default_factory=dict)
    train: dict | None = None
    evaluate: dict | None = None
    methods: tuple[str, ...] = ()

    @property
    def suite_name(self) -> str:
        return self.suite.name


def _read(path: Path) -> dict:
    if not path.is_file():
        raise ExperimentError(f"experiment file not found: {path}")
    text = path.read_text()
    try:
        if path.suffix == ".toml":
            data = tomllib.loads(text)
        elif path.suffix in (".yaml", ".yml"):
            data = yaml.safe_load(text)
        else:
            raise ExperimentError(f"{path}: an experiment file is .toml, .yaml or .yml")
    except (tomllib.TOMLDecodeError, yaml.YAMLError) as exc:
        raise ExperimentError(f"{path}: not valid {path.suffix[1:].upper()}: {exc}") from None
    if not isinstance(data, dict):
        raise ExperimentError(f"{path}: the top level must be a table of fields")
    return data


def _section(path: Path, data: dict, name: str) -> dict | None:
    sec = data.get(name)
    if sec is None:
        return None
    if not isinstance(sec, dict):
        raise ExperimentError(f"{path}: [{name}] must be a table of fields")
    allowed = {f.name for f in fields(CONFIGS[name])} - MANAGED[name]
    if name == "evaluate":
        allowed.add("methods")
    for key in sec:
        if key in MANAGED[name]:
            raise ExperimentError(f"{path}: [{name}].{key} is set by the pipeline, not by the experiment file")
        if key not in allowed:
            raise ExperimentError(f"{path}: [{name}].{key} is not a field; fields: {sorted(allowed)}")
    return {k: tuple(v) if isinstance(v, list) else v for k, v in sec.items()}


def _check_config(path: Path, name: str, values: dict, **managed) -> None:
    try:
        CONFIGS[name](**values, **managed)
    except (TypeError, ValueError) as exc:
        raise ExperimentError(f"{path}: [{name}]: {exc}") from None


def _check_levels(path: Path, suite: Suite, ev: dict) -> None:
    levels = ev.get("levels", EvalConfig.levels)
    bad = [lv for lv in levels if lv not in LEVELS]
    if bad or not levels or len(set(levels)) != len(levels):
        raise ExperimentError(f"{path}: [evaluate].levels {list(levels)}: each of {list(LEVELS)} at most once")
    test = suite.variations_of("test")
    only = ev.get("only", ())
    for pat in only:
        hits = [v for v in test if fnmatch.fnmatchcase(v.id, pat)]
        if not hits:
            raise ExperimentError(f"{path}: [evaluate].only pattern {pat!r} matches no test variation of "
                                  f"suite {suite.name!r}")
        outside = sorted({v.level for v in hits} - set(levels))
        if outside and all(v.level not in levels for v in hits):
            raise ExperimentError(f"{path}: [evaluate].only pattern {pat!r} selects level(s) {outside}, which "
                                  f"[evaluate].levels {list(levels)} leaves out")
    for lv in levels:
        chosen = [v for v in test if v.level == lv and (not only or any(fnmatch.fnmatchcase(v.id, p) for p in only))]
        if not chosen:
            raise ExperimentError(f"{path}: [evaluate].levels names {lv}, but no {lv} test variation of suite "
                                  f"{suite.name!r} is selected" + (" by [evaluate].only" if only else ""))


def _check_generation(path: Path, suite: Suite, gen: dict) -> None:
    train = suite.variations_of("train")
    chosen = [v for v in train if not gen.get("only") or any(fnmatch.fnmatchcase(v.id, p) for p in gen["only"])]
    for pat in gen.get("only", ()):
        if not any(fnmatch.fnmatchcase(v.id, pat) for v in train):
            raise ExperimentError(f"{path}: [generate].only pattern {pat!r} matches no train variation of "
                                  f"suite {suite.name!r}")
    if gen.get("skip_unsupported"):
        return
    for v in chosen:
        try:
            task_spec_for(suite, v)
        except UnsupportedVariation as exc:
            raise ExperimentError(f"{path}: [generate] selects {v.id!r}, which cannot be simulated yet ({exc}); "
                                  "narrow [generate].only or set skip_unsupported = true") from None


def load_experiment(path: Path | str) -> Experiment:
    """Read and validate an experiment file (see the module docstring).

    Raises:
        ExperimentError: naming the file and the field at fault; nothing has been written.
    """
    path = Path(path)
    data = _read(path)
    for key in data:
        if key not in TOP:
            raise ExperimentError(f"{path}: {key!r} is not a field; fields: {sorted(TOP)}")
    name = data.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[a-z0-9][a-z0-9_\-]*", name):
        raise ExperimentError(f"{path}: name must be lowercase letters, digits, '_' or '-', got {name!r}")
    if "suite" not in data:
        raise ExperimentError(f"{path}: suite is missing (e.g. suite = \"artibench-s\")")
    try:
        suite = load_suite(data["suite"])
    except (SuiteError, FileNotFoundError, ValueError) as exc:
        raise ExperimentError(f"{path}: suite {data['suite']!r} does not load: {exc}") from None
    split_seed = data.get("split_seed", 0)
    if not isinstance(split_seed, int) or split_seed < 0:
        raise ExperimentError(f"{path}: split_seed must be an integer >= 0, got {split_seed!r}")
    gen = _section(path, data, "generate")
    if gen is None:
        raise ExperimentError(f"{path}: [generate] is missing: the pipeline needs demonstrations")
    _check_config(path, "generate", gen, suite=suite.name, split="train", split_seed=split_seed)
    _check_generation(path, suite, gen)
    train = _section(path, data, "train")
    if train is not None:
        _check_config(path, "train", train, dataset=f"{name}/train")
    ev = _section(path, data, "evaluate")
    methods: tuple[str, ...] = ()
    if ev is not None:
        methods = tuple(ev.pop("methods", ("expert",)))
        if not methods or len(set(methods)) != len(methods):
            raise ExperimentError(f"{path}: [evaluate].methods must name each agent once, got {list(methods)}")
        for m in methods:
            if m not in AGENTS:
                raise ExperimentError(f"{path}: [evaluate].methods: {m!r} is not one of {sorted(AGENTS)}")
            if m in NEEDS_CHECKPOINT and train is None:
                raise ExperimentError(f"{path}: [evaluate].methods: {m!r} needs a policy, but there is no [train]")
        for m in methods:
            extra = {"checkpoint": Path("checkpoint")} if m in NEEDS_CHECKPOINT else {}
            values = {k: v for k, v in ev.items() if m == "artibrain" or k not in ARTIBRAIN_ONLY}
            _check_config(path, "evaluate", values, agent=m, suite=suite.name, split_seed=split_seed, **extra)
        _check_levels(path, suite, ev)
    return Experiment(path, name, suite, split_seed, gen, train, ev, methods)

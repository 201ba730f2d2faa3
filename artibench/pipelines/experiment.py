"""Experiment files for `artibench run`: one TOML or YAML file naming the whole experiment.

    name = "drawers"               # names the pipeline's datasets and runs
    suite = "artibench-s"
    split_seed = 0
    results = "../docs/RESULTS.md" # also write the results there (relative to this file)
    recordings = 1                 # failure recordings per level and evaluation (`failures` writes the rest)

    [generate]                     # the training split's demonstrations (GenerateConfig fields)
    episodes_per_variation = 50
    only = ["open_drawer/*"]

    [train]                        # the policy: policy, preset, the model's and the training's fields
    policy = "artidiffusion"
    steps = 6000

    [evaluate]                     # the evaluation (EvalConfig's and the agents' fields) and the methods compared
    methods = ["expert", "policy", "artibrain"]
    levels = ["L0", "L1", "L2"]
    seeds = 3
    episodes = 2

A study names its methods instead, each with its own settings over ``[evaluate]``'s, and may train
more policies than ``[train]``'s:

    [policies.dp]                  # another policy (the same fields), trained on the same demos
    policy = "dp"

    [methods.artibrain-no-reasoner]   # a results column: an agent and the settings it changes
    agent = "artibrain"
    ablate = ["reasoner"]
    levels = ["L1", "L2", "L3"]
    [methods.dp]
    agent = "policy"
    policy = "dp"                  # which policy it runs: [policies.<name>], or [train]'s by default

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

from artibench.agent.registry import AGENTS
from artibench.datasets.features import LEVELS
from artibench.datasets.schema import check_fields, cli_fields, did_you_mean
from artibench.datasets.suite import Suite, SuiteError, load_suite
from artibench.envs.suite_envs import UnsupportedVariation, task_spec_for
from artibench.pipelines.eval_config import EvalConfig, eval_config_of, setting_names
from artibench.pipelines.generate import GenerateConfig
from artibench.pipelines.train_config import check_flat, flat_fields, train_config_of

#: fields of the stage configs that the runner sets itself
MANAGED = {"generate": {"task", "episodes", "seed_start", "suite", "split", "split_seed", "dataset", "home",
                        "resume", "overwrite", "progress"},
           "train": {"dataset", "run_id", "resume", "home", "progress"},
           "evaluate": {"agent", "suite", "split_seed", "checkpoint", "run_id", "resume", "home", "progress"}}
TOP = {"name", "suite", "split_seed", "generate", "train", "evaluate", "policies", "methods", "results",
       "recordings"}
DEFAULT_RECORDINGS = 1
#: the policy ``[train]`` trains, which a method runs unless it names one of ``[policies]``
DEFAULT_POLICY = "default"
LABEL = re.compile(r"[a-z0-9][a-z0-9_\-]*")
CONFIGS = {"generate": GenerateConfig, "train": lambda **kw: train_config_of(kw),
           "evaluate": lambda **kw: eval_config_of(kw)}


class ExperimentError(ValueError):
    """An experiment file is malformed; the message names the file and the field."""


@dataclass(frozen=True)
class Method:
    """One compared method, a results column: ``agent`` with ``settings`` over ``[evaluate]``'s, running
    policy ``policy`` (a key of ``Experiment.policies``; None for an agent that needs none)."""

    label: str
    agent: str
    policy: str | None = None
    settings: dict = field(default_factory=dict)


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
    methods: tuple[Method, ...] = ()
    policies: dict = field(default_factory=dict)  # name → TrainConfig fields; DEFAULT_POLICY is [train]'s
    results: Path | None = None  # where the results stage also writes the results document
    # failure recordings each evaluation stage writes per level (its first failures by task and seed):
    # a recording renders every frame again (~1 min for 800 frames on 2 cores), so a method with 100
    # failures would spend longer recording than simulating; `artibench failures --run` writes the rest
    recordings: int = DEFAULT_RECORDINGS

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
    allowed = {"evaluate": lambda: setting_names() | {"methods"}, "train": flat_fields}.get(
        name, lambda: {f.name for f in fields(CONFIGS[name])})() - MANAGED[name]
    for key in sec:
        if key in MANAGED[name]:
            raise ExperimentError(f"{path}: [{name}].{key} is set by the pipeline, not by the experiment file")
        if key not in allowed:
            raise ExperimentError(f"{path}: [{name}].{key} is not a field{did_you_mean(key, allowed)}")
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in sec.items()}
    _check_types(name, values, f"{path}: [{name}]")
    return values


def _check_types(name: str, values: dict, label: str) -> None:
    """Each value strictly of its field's type; an evaluation's against the evaluation's fields and every
    agent config's (a setting ``[evaluate]`` shares goes to each agent that has it)."""
    if name == "train":
        check_flat(values, label, ExperimentError)
        return
    for config in (EvalConfig, *(a.config for a in AGENTS.values())) if name == "evaluate" else (CONFIGS[name],):
        check_fields(config, values, label, ExperimentError)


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
            raise ExperimentError(f"{path}: {key!r} is not a field{did_you_mean(key, TOP)}")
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
    policies = {DEFAULT_POLICY: train} if train is not None else {}
    policies.update(_policies(path, data))
    ev = _section(path, data, "evaluate")
    methods: tuple[Method, ...] = ()
    if ev is not None or "methods" in data:
        ev = ev if ev is not None else {}
        methods = _methods(path, data, ev, policies)
        for m in methods:
            extra = {"checkpoint": Path("checkpoint")} if m.policy else {}
            values = {**ev, **m.settings}
            _check_config(path, "evaluate", values, agent=m.agent, suite=suite.name, split_seed=split_seed, **extra)
            _check_levels(path, suite, values)
    results = data.get("results")
    if results is not None and (not isinstance(results, str) or not results.endswith(".md")):
        raise ExperimentError(f"{path}: results must be the path of a Markdown file, got {results!r}")
    recordings = data.get("recordings", DEFAULT_RECORDINGS)
    if not isinstance(recordings, int) or isinstance(recordings, bool) or recordings < 0:
        raise ExperimentError(f"{path}: recordings must be an integer >= 0 (failure recordings per level and "
                              f"evaluation), got {recordings!r}")
    return Experiment(path, name, suite, split_seed, gen, train, ev, methods, policies,
                      (path.parent / results).resolve() if results else None, recordings)


def _policies(path: Path, data: dict) -> dict:
    out = {}
    tables = data.get("policies", {})
    if not isinstance(tables, dict):
        raise ExperimentError(f"{path}: [policies] must be a table of [policies.<name>] tables")
    for pname, sec in tables.items():
        if not LABEL.fullmatch(pname) or pname == DEFAULT_POLICY:
            raise ExperimentError(f"{path}: [policies.{pname}]: a name of lowercase letters, digits, '_' or '-', "
                                  f"not {DEFAULT_POLICY!r}")
        try:
            values = _section(path, {"train": sec}, "train")
            _check_config(path, "train", values, dataset=f"{data.get('name')}/train")
        except ExperimentError as exc:  # named as the file names it
            raise ExperimentError(str(exc).replace("[train]", f"[policies.{pname}]")) from None
        out[pname] = values
    return out


def _methods(path: Path, data: dict, ev: dict, policies: dict) -> tuple[Method, ...]:
    """``[methods.<label>]`` tables, or ``[evaluate].methods``, a list of agent names (one column each)."""
    listed = ev.pop("methods", None)
    tables = data.get("methods")
    if listed is not None and tables is not None:
        raise ExperimentError(f"{path}: name the methods either in [evaluate].methods or as [methods.<label>], "
                              "not both")
    if tables is None:
        listed = tuple(listed or ("expert",))
        if not listed or len(set(listed)) != len(listed):
            raise ExperimentError(f"{path}: [evaluate].methods must name each agent once, got {list(listed)}")
        tables = {m: {"agent": m} for m in listed}
        where = "[evaluate].methods"
    else:
        where = "[methods]"
        if not isinstance(tables, dict) or not tables:
            raise ExperimentError(f"{path}: [methods] must hold one [methods.<label>] table per method")
    allowed = setting_names() - MANAGED["evaluate"]
    out = []
    for label, sec in tables.items():
        if not LABEL.fullmatch(label):
            raise ExperimentError(f"{path}: {where}: {label!r} is not a label of lowercase letters, digits, '_', '-'")
        if not isinstance(sec, dict) or "agent" not in sec:
            raise ExperimentError(f"{path}: [methods.{label}] needs agent = one of {sorted(AGENTS)}")
        agent = sec["agent"]
        if agent not in AGENTS:
            raise ExperimentError(f"{path}: {where}: {agent!r} is not one of {sorted(AGENTS)}")
        settings = {k: tuple(v) if isinstance(v, list) else v for k, v in sec.items() if k not in ("agent", "policy")}
        for key in settings:
            if key not in allowed:
                raise ExperimentError(f"{path}: [methods.{label}].{key} is not a field"
                                      f"{did_you_mean(key, allowed | {'agent', 'policy'})}")
        _check_types("evaluate", settings, f"{path}: [methods.{label}]")
        needs = "checkpoint" in cli_fields(AGENTS[agent].config) and {**ev, **settings}.get("motion") != "expert"
        policy = sec.get("policy", DEFAULT_POLICY if needs else None)
        if policy is not None and policy not in policies:
            raise ExperimentError(f"{path}: {where}: {label!r} needs a policy, but there is no "
                                  + ("[train]" if policy == DEFAULT_POLICY else f"[policies.{policy}]"))
        out.append(Method(label, agent, policy, settings))
    return tuple(out)

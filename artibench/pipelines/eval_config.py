"""What `artibench eval` takes: the evaluation's settings, with the agent as one typed choice.

The agent is a subcommand, one per registered agent (``agent.registry.AGENTS``), whose flags are its
config's fields — ``artibench eval artibrain --motion trajectory --levels L1`` — the way LeRobot
picks ``--policy.type``. Each setting is defined, defaulted and validated once, in its config class;
the evaluation stores the config as it parsed (``run_config``), and the results table prints the
command that made a run from that stored config (``eval_command``).

Runs stored before the agent was nested hold one flat dict (``agent`` a name, its settings beside
the evaluation's); ``flat_run_config`` reads either layout as that flat dict, so every reader of
stored runs (results, resume, doctor, publish) reads both.
"""

from __future__ import annotations

import json
import shlex
import typing
from dataclasses import MISSING, asdict, dataclass, fields
from pathlib import Path
from typing import Annotated, Any

import tyro

from artibench.agent.artibrain import ArtiBrainConfig
from artibench.agent.registry import AGENTS, ExpertAgentConfig, agent_name
from artibench.datasets.features import LEVELS
from artibench.datasets.root import validate_name
from artibench.datasets.schema import cli_fields
from artibench.datasets.suite import load_suite
from artibench.envs.factory import DEFAULT_RENDER_BACKEND, check_render_backend
from artibench.envs.recorder import PICTURE_MODES
from artibench.pipelines.executor import EXECUTORS
from artibench.pipelines.tracked_run import check_wandb_mode

#: one subcommand per registered agent, named as registered
AgentChoice = typing.Union[tuple(Annotated[a.config, tyro.conf.subcommand(name)]  # noqa: UP007 -- built at run time
                                 for name, a in AGENTS.items())]
#: EvalConfig fields an episode's outcome depends on (with every field of its agent's config): a resume
#: must keep every one, or one run id would mix two methods (levels may grow; workers, executor, logging
#: and the data root may change)
EPISODE_FIELDS = ("instructions", "suite", "seeds", "episodes", "level_episodes", "split_seed", "only", "max_steps",
                  "n_points", "render_backend", "pictures")
#: where an episode's instruction comes from: the suite, or a part of its language corpus
INSTRUCTIONS = ("suite", "dev", "held-out")
#: how a run from before a setting existed ran (its stored config lacks the field, or holds None):
#: artibrain acted by the policy alone, retrieved from every memory entry, ended each opening at its condition;
#: a policy executed its arm targets as predicted (lead gain 1); every frame's pictures were rendered
LEGACY_SETTINGS = {"motion": "policy", "memory_scope": "all", "place_open": None, "rerank": 1, "lead_gain": 1.0,
                   "pictures": "all"}


@dataclass
class EvalConfig:
    """One evaluation run: an agent (the subcommand), a suite's levels, paired seeds."""

    agent: Annotated[AgentChoice, tyro.conf.arg(name="")] = ExpertAgentConfig()
    # the phrasing each episode is given: suite (the variation's own instructions) | dev | held-out (the
    # language corpus's paraphrases of the variation's task, docs/LANGUAGE.md); stored with every episode
    instructions: str = "suite"
    suite: str = "artibench-s"  # the suite whose test split is evaluated
    levels: tuple[str, ...] = ("L0", "L1", "L2", "L3", "L4")  # the generalization levels to evaluate
    seeds: int = 3  # evaluation seeds: the confidence interval is over these
    episodes: int = 2  # episodes per variation and evaluation seed
    # at least this many episodes per level: a level with few variations runs more episodes on each
    # (ceil(level_episodes / (seeds × its variations)) per variation and seed, never fewer than episodes),
    # so every level's interval is as narrow without multiplying the levels that have many. None: episodes
    level_episodes: int | None = None
    split_seed: int = 0  # the split manifest's seed
    only: tuple[str, ...] = ()  # restrict to these variation ids
    # every episode's frame budget, the same for every agent (the expert's included): after it the episode ends,
    # failed unless its predicate holds. None: its env's max_episode_steps (200 for a part, 800 for a chain)
    max_steps: int | None = None
    n_points: int | None = None  # fused cloud size; default the checkpoint's, else 1024
    run_id: str | None = None  # default: eval-<agent>-<UTC time>
    resume: bool = False  # continue run_id: finished episodes are not re-run
    home: Path | None = None
    # parallel evaluation workers; the stored run is the same for any number. None: executor.auto_workers
    # (one per core, at most one per 4 episodes to run and per 2.5 GiB available); 0: one per core
    workers: int | None = None
    executor: str = "local"  # where the workers run: local processes | ray (see artibench.pipelines.executor)
    ray_address: str | None = None  # --executor ray: a running cluster's address (default: a private local Ray)
    write_behind: bool = True  # one local worker: sample clouds and stage episodes in a writer process meanwhile
    # where the cameras render: cpu (lavapipe, the default) | gpu (the CUDA GPU's Vulkan driver); physics stays
    # on the CPU. The pictures an agent sees differ slightly between the two, so a resume keeps it
    render_backend: str = DEFAULT_RENDER_BACKEND
    # which frames' cameras are rendered and stored (envs.recorder.PICTURE_MODES): observed (the frames the agent
    # reads; every frame's state, action and simulator state are stored, and `view`/`failures` render the rest
    # again from them) | all (every frame rendered, stored as videos and clouds). Outcomes are the same
    pictures: str = "observed"
    wandb_mode: str | None = None  # offline | online | disabled; default: $WANDB_MODE, else offline
    wandb_project: str = "artibench"
    progress: bool = True

    def __post_init__(self) -> None:
        agent_name(self.agent)  # names an unregistered config
        if isinstance(self.agent, ArtiBrainConfig) and self.agent.checkpoint is None and self.agent.motion != "expert":
            raise ValueError(f"the artibrain agent with --motion {self.agent.motion} needs --checkpoint "
                             "<run dir or checkpoint dir> (only --motion expert runs without one)")
        if self.instructions not in INSTRUCTIONS:
            raise ValueError(f"EvalConfig.instructions={self.instructions!r} is not {' | '.join(INSTRUCTIONS)}")
        bad = [lv for lv in self.levels if lv not in LEVELS]
        if bad or not self.levels:
            raise ValueError(f"EvalConfig.levels: {bad or 'none'} not in {list(LEVELS)}")
        if self.workers is not None and self.workers < 0:
            raise ValueError(f"EvalConfig.workers must be >= 0 (0: one per core, none: automatic), got {self.workers}")
        if self.executor not in EXECUTORS:
            raise ValueError(f"EvalConfig.executor={self.executor!r} is not one of {sorted(EXECUTORS)}")
        check_render_backend(self.render_backend, "EvalConfig.render_backend")
        if self.pictures not in PICTURE_MODES:
            raise ValueError(f"EvalConfig.pictures={self.pictures!r} is not one of {' | '.join(PICTURE_MODES)}")
        if self.seeds < 1 or self.episodes < 1 or any(v is not None and v < 1 for v in (self.max_steps,
                                                                                          self.level_episodes)):
            raise ValueError("EvalConfig.seeds, episodes, level_episodes and max_steps must be >= 1")
        if self.resume and not self.run_id:
            raise ValueError("--resume needs the --run-id of the evaluation to continue")
        check_wandb_mode("EvalConfig", self.wandb_mode)
        if self.run_id is not None:
            validate_name(f"eval/{self.run_id.lower()}")
        load_suite(self.suite)  # names the file and field of a bad suite before anything is written

    @property
    def agent_name(self) -> str:
        return agent_name(self.agent)


def _json(value: Any) -> Any:
    return json.loads(json.dumps(value, default=str))


def run_config(cfg: EvalConfig) -> dict:
    """``cfg`` as stored with its run (JSON): the agent nested, with its registered name as ``type``."""
    out = _json(asdict(cfg))
    out["agent"] = {"type": cfg.agent_name, **out["agent"]}
    return out


def flat_run_config(conf: dict) -> dict:
    """A stored evaluation config in the flat layout, whichever layout it was stored in: ``agent`` the
    agent's name, its settings beside the evaluation's, and every ``LEGACY_SETTINGS`` field it lacks
    (or holds as None) as it ran."""
    if isinstance(conf.get("agent"), dict):
        agent = dict(conf["agent"])
        name = agent.pop("type")
        conf = {**{k: v for k, v in conf.items() if k != "agent"}, "agent": name, **agent}
        if name != "artibrain":  # the other agents' arm motion is their own policy's, or the expert's
            conf.setdefault("motion", "policy")
    return {**conf, **{k: v for k, v in LEGACY_SETTINGS.items() if conf.get(k) is None}}


def episode_keys(cfg: EvalConfig) -> tuple[str, ...]:
    """The flat keys an episode of ``cfg`` depends on: the agent, its settings and ``EPISODE_FIELDS``."""
    return ("agent", *cli_fields(type(cfg.agent)), *EPISODE_FIELDS)


def defaults_of(cfg: EvalConfig) -> dict:
    """Each flat key's default: where a stored run predates a setting, it is compared at this value."""
    out = {f.name: f.default for f in fields(EvalConfig)}
    for f in fields(type(cfg.agent)):
        default = f.default_factory() if f.default_factory is not MISSING else f.default
        out[f.name] = None if default is MISSING else default
    return _json({**out, "agent": None})  # every stored run names its agent


def eval_config_of(values: dict) -> EvalConfig:
    """An EvalConfig from flat ``values`` (an experiment's ``[evaluate]`` and method tables, a test's
    keywords): ``agent`` names it, the fields of its config go to it, a field of another agent's config
    is left out (a setting ``[evaluate]`` shares applies to the agents that have it).

    Raises:
        ValueError: ``agent`` is not registered, or a key is no field of the evaluation or of any agent.
    """
    values = {k: tuple(v) if isinstance(v, list) else v for k, v in values.items()}  # TOML and JSON lists
    name = values.pop("agent", "expert")
    if name not in AGENTS:
        raise ValueError(f"agent {name!r} is not one of {sorted(AGENTS)}")
    config = AGENTS[name].config
    own = set(cli_fields(config))
    others = {k for a in AGENTS.values() for k in cli_fields(a.config)} - own
    evaluation = {f.name for f in fields(EvalConfig)} - {"agent"}
    unknown = sorted(set(values) - own - others - evaluation)
    if unknown:
        raise ValueError(f"{', '.join(unknown)}: not a setting of the evaluation or of any agent")
    agent = config(**{k: v for k, v in values.items() if k in own})
    return EvalConfig(agent=agent, **{k: v for k, v in values.items() if k in evaluation})


def setting_names() -> set[str]:
    """Every flat key an experiment's ``[evaluate]`` or method table may hold."""
    return ({f.name for f in fields(EvalConfig)} - {"agent"}) | {k for a in AGENTS.values()
                                                                  for k in cli_fields(a.config)}


def _flag(name: str, value: Any) -> str:
    if isinstance(value, list | tuple):
        return f" --{name.replace('_', '-')} {' '.join(shlex.quote(str(v)) for v in value)}" if value else ""
    home = "$ARTIBENCH_HOME/"  # a path in the data root stays one the shell expands
    text = str(value)
    quoted = home + shlex.quote(text[len(home):]) if text.startswith(home) else shlex.quote(text)
    return f" --{name.replace('_', '-')} {quoted}"


def eval_command(conf: dict, portable=lambda path: path) -> str:
    """The `artibench eval` command that made a stored run (either layout): every setting of its agent
    spelled out (a default may change, the run does not), the evaluation's where they are not the
    default. ``portable`` rewrites a checkpoint path (e.g. relative to the data root)."""
    flat = flat_run_config(conf)
    name = flat["agent"]
    cmd = f"artibench eval {name}"
    for key in cli_fields(AGENTS[name].config):
        if key in flat:
            cmd += _flag(key, portable(flat[key]) if key == "checkpoint" and flat[key] else flat[key])
    cmd += (f" --suite {flat['suite']} --levels {' '.join(flat['levels'])} --seeds {flat['seeds']}"
            f" --episodes {flat['episodes']} --split-seed {flat['split_seed']}")
    for key, skip in (("level_episodes", None), ("only", ()), ("instructions", "suite"),
                      ("render_backend", DEFAULT_RENDER_BACKEND), ("pictures", "observed"), ("max_steps", None),
                      ("n_points", None)):
        if flat.get(key, skip) not in (skip, [], None):
            cmd += _flag(key, flat[key])
    return cmd + f" --run-id {flat['run_id']}" if flat.get("run_id") else cmd

"""The explicit list of ArtiBench environments. Importing this module registers them all."""

from artibench.envs.tasks.chain import ArtiChainDrawerEnv, ArtiChainHingedEnv
from artibench.envs.tasks.drawer import ArtiCloseDrawerEnv, ArtiOpenDrawerEnv
from artibench.envs.tasks.hinged import ArtiCloseHingedEnv, ArtiOpenHingedEnv

#: env id → class, for tests that parametrise over every registered env
ENVS = {"ArtiOpenDrawer-v1": ArtiOpenDrawerEnv, "ArtiCloseDrawer-v1": ArtiCloseDrawerEnv,
        "ArtiCloseHinged-v1": ArtiCloseHingedEnv, "ArtiOpenHinged-v1": ArtiOpenHingedEnv,
        "ArtiChainDrawer-v1": ArtiChainDrawerEnv, "ArtiChainHinged-v1": ArtiChainHingedEnv}

# every expert module, so that each has registered its experts (``experts.base.register_expert``)
from artibench.envs.experts import chain_expert, part_experts  # noqa: E402, F401
from artibench.envs.experts.base import EXPERTS  # noqa: E402, F401  (expert id → controller factory)

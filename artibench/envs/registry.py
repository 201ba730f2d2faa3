"""The explicit list of ArtiBench environments. Importing this module registers them all."""

from artibench.envs.tasks.chain import ArtiChainDrawerEnv, ArtiChainHingedEnv
from artibench.envs.tasks.drawer import ArtiCloseDrawerEnv, ArtiOpenDrawerEnv
from artibench.envs.tasks.hinged import ArtiCloseHingedEnv, ArtiOpenHingedEnv

#: env id → class, for tests that parametrise over every registered env
ENVS = {"ArtiOpenDrawer-v1": ArtiOpenDrawerEnv, "ArtiCloseDrawer-v1": ArtiCloseDrawerEnv,
        "ArtiCloseHinged-v1": ArtiCloseHingedEnv, "ArtiOpenHinged-v1": ArtiOpenHingedEnv,
        "ArtiChainDrawer-v1": ArtiChainDrawerEnv, "ArtiChainHinged-v1": ArtiChainHingedEnv}

from artibench.envs.experts.chain_expert import ChainExpert  # noqa: E402
from artibench.envs.experts.part_experts import PART_EXPERT_IDS  # noqa: E402

#: expert id (name@version, stored with every demo) → controller factory
EXPERTS = {
    **PART_EXPERT_IDS,
    # long-horizon chains: the part experts above for open/close, IK keyframes for pick/place
    "chain@1": ChainExpert,
}

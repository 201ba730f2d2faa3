"""The explicit list of ArtiBench environments. Importing this module registers them all."""

from artibench.envs.tasks.open_drawer import ArtiOpenDrawerEnv

#: env id → class, for tests that parametrise over every registered env
ENVS = {"ArtiOpenDrawer-v1": ArtiOpenDrawerEnv}

from artibench.envs.experts.drawer_expert import DrawerExpert  # noqa: E402

#: expert id (name@version, stored with every demo) → controller factory
EXPERTS = {"drawer_ik@1": DrawerExpert}

"""The explicit list of ArtiBench environments. Importing this module registers them all."""

from artibench.envs.tasks.open_drawer import ArtiOpenDrawerEnv

#: env id → class, for tests that parametrise over every registered env
ENVS = {"ArtiOpenDrawer-v1": ArtiOpenDrawerEnv}

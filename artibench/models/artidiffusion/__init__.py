"""ArtiDiffusion (and the `dp` baseline): configuration here; the network is imported lazily by
``artibench.models.factory`` so that reading a config does not load torch modules."""

from artibench.models.artidiffusion.configuration import (
    POLICIES,
    PRESETS,
    ArtiDiffusionConfig,
    Normalization,
    make_config,
)

__all__ = ["ArtiDiffusionConfig", "Normalization", "POLICIES", "PRESETS", "make_config"]

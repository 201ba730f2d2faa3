"""ArtiDiffusion (and the `dp` baseline): configuration here; the network (``modeling.py``) is
imported only where a policy is built (``models/checkpoint.py``, ``pipelines/train.py``), so that
reading a config does not load torch modules."""

from artibench.models.artidiffusion.configuration import (
    POLICIES,
    PRESETS,
    ArtiDiffusionConfig,
    Normalization,
    make_config,
)

__all__ = ["ArtiDiffusionConfig", "Normalization", "POLICIES", "PRESETS", "make_config"]

"""The published experts folder, for tests that need an agent from it."""

import pytest

from habi_zoo.datagen.experts import default_experts_dir

EXPERTS = default_experts_dir()
needs_trpo = pytest.mark.skipif(
    EXPERTS is None or not (EXPERTS / "trpo" / "Ant-v3_1").is_dir(),
    reason="the published TRPO Ant-v3 agent (rl-trained-agents) is not on this machine",
)

"""A campaign's runs on a Ray cluster: one Ray task per run, each :func:`~habi_zoo.runs.campaign.advance`.

The log folder and ``zoo/`` must be on a filesystem every worker shares; a retried task resumes
its run from the last checkpoint, as a restarted local campaign does.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from habi_zoo.common.ray_runtime import connect
from habi_zoo.runs.campaign import Campaign, advance


def run_campaign_on_ray(
    campaign: Campaign, address: str | None, only: Sequence[str] = (), report: Callable[[str], None] = print
) -> list[dict[str, Any]]:
    """Advance the campaign's runs (or those in ``only``) as Ray tasks of one CPU each."""
    ray = connect(address)
    remote = ray.remote(num_cpus=1, max_retries=3, retry_exceptions=[RuntimeError, OSError])(advance)
    pending = {remote.remote(campaign, run): run for run in campaign.select(only)}
    outcomes = []
    while pending:
        [ready], _ = ray.wait(list(pending), num_returns=1)
        run = pending.pop(ready)
        outcome = ray.get(ready)
        report(f"{run.name}: done at step {outcome['step']} ({outcome['reason']})")
        outcomes.append(outcome)
    return outcomes

"""A campaign's runs as Ray tasks: the plumbing, on runs whose outcome is already recorded."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import yaml

from habi_zoo.distributed.campaign import run_campaign_on_ray
from habi_zoo.runs.campaign import load_campaign, outcome_path


def test_ray_tasks_return_each_runs_outcome(local_ray: Any, tmp_path: Path) -> None:
    spec = tmp_path / "c.yml"
    runs = [{"algo": "dql", "task": t, "step_cap": 10} for t in ("maze2d-umaze", "maze2d-medium", "maze2d-large")]
    spec.write_text(yaml.safe_dump({"log_folder": str(tmp_path / "logs"), "runs": runs}))
    campaign = load_campaign(spec, curves_dir=tmp_path / "curves")
    for k, run in enumerate(campaign.runs):
        path = outcome_path(campaign, run)
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({"step": 10 + k, "reason": f"recorded {k}"}))
    reports: list[str] = []
    outcomes = run_campaign_on_ray(campaign, None, only=["dql-maze2d-umaze", "dql-maze2d-large"], report=reports.append)
    assert sorted(o["step"] for o in outcomes) == [10, 12]
    assert sorted(reports) == [
        "dql-maze2d-large: done at step 12 (recorded 2)",
        "dql-maze2d-umaze: done at step 10 (recorded 0)",
    ]

"""``habi-zoo eval --resume-dir``: one resume folder per model file and sampler."""

from __future__ import annotations

from pathlib import Path

from habi_zoo.cli.evaluate import evaluate_models


def test_one_file_under_two_samplers_resumes_in_two_folders(tmp_path: Path) -> None:
    def play(n_candidates: int) -> list[dict]:
        return evaluate_models(
            ["hi-maze2d-umaze"], 2, 2, 0, True, sampler={"n_candidates": n_candidates}, resume_dir=tmp_path
        )

    one, five = play(1), play(5)
    folders = sorted(p.name for p in tmp_path.iterdir())
    assert len(folders) == 2 and all(name.startswith("hi-maze2d-umaze-") for name in folders)
    assert one[0]["episodes"] == five[0]["episodes"] == 2
    blocks = sorted(tmp_path.glob("*/episodes-*.json"))
    written = [p.stat().st_mtime_ns for p in blocks]
    assert play(1)[0]["action_digests"] == one[0]["action_digests"]
    assert [p.stat().st_mtime_ns for p in blocks] == written  # finished blocks are read back, not replayed

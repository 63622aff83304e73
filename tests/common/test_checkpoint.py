import json
import zipfile
from pathlib import Path

import pytest
import torch

from habi_zoo.common.checkpoint import (
    CONFIG_MEMBER,
    WEIGHTS_MEMBER,
    CheckpointError,
    load_state_strict,
    read_checkpoint,
    same_weights,
    write_checkpoint,
)


def _write(tmp_path: Path) -> Path:
    return write_checkpoint(tmp_path / "model", {"algorithm": "DQL", "seed": 1}, {"w": torch.arange(6.0).view(2, 3)})


def test_round_trip_adds_zip_and_keeps_only_json_and_safetensors(tmp_path: Path) -> None:
    path = _write(tmp_path)
    assert path.name == "model.zip" and oct(path.stat().st_mode & 0o777) != "0o600"
    with zipfile.ZipFile(path) as zf:
        assert sorted(zf.namelist()) == [CONFIG_MEMBER, WEIGHTS_MEMBER]
        config = json.loads(zf.read(CONFIG_MEMBER))
    assert config["format_version"] == 1 and "torch" in config["library_versions"]
    config, tensors = read_checkpoint(path, expected_algorithm="DQL")
    assert torch.equal(tensors["w"], torch.arange(6.0).view(2, 3))
    assert not list(tmp_path.glob("*.tmp"))  # atomic write left nothing behind


def _rewrite(path: Path, config: dict | None = None, weights: bytes | None = None, extra: dict | None = None) -> None:
    with zipfile.ZipFile(path) as zf:
        members = {name: zf.read(name) for name in zf.namelist()}
    if config is not None:
        members[CONFIG_MEMBER] = json.dumps(config).encode()
    if weights is not None:
        members[WEIGHTS_MEMBER] = weights
    members.update(extra or {})
    with zipfile.ZipFile(path, "w") as zf:
        for name, data in members.items():
            zf.writestr(name, data)


def test_the_same_model_saved_twice_is_the_same_file_and_same_weights_ignores_zip_metadata(tmp_path: Path) -> None:
    first = _write(tmp_path / "a")
    second = _write(tmp_path / "b")
    assert first.read_bytes() == second.read_bytes()  # no save time inside: sha256-keyed caches hit
    _rewrite(second)  # the same members, written with this moment's zip timestamps
    assert first.read_bytes() != second.read_bytes() and same_weights(first, second)
    other = write_checkpoint(tmp_path / "c", {"algorithm": "DQL", "seed": 0}, {"w": torch.zeros(2, 3)})
    assert not same_weights(first, other)


def test_flipped_weight_byte_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path)
    with zipfile.ZipFile(path) as zf:
        weights = bytearray(zf.read(WEIGHTS_MEMBER))
    weights[-3] ^= 0x01
    _rewrite(path, weights=bytes(weights))
    with pytest.raises(CheckpointError, match="do not match their recorded sha256"):
        read_checkpoint(path)


def test_flipped_byte_in_the_file_itself_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path)
    raw = bytearray(path.read_bytes())
    raw[len(raw) // 2] ^= 0xFF
    path.write_bytes(bytes(raw))
    with pytest.raises(CheckpointError):
        read_checkpoint(path)


def test_other_failures_are_clear(tmp_path: Path) -> None:
    path = _write(tmp_path)
    config, _ = read_checkpoint(path)
    _rewrite(path, config={**config, "format_version": 99})
    with pytest.raises(CheckpointError, match="format_version 99"):
        read_checkpoint(path)
    path = _write(tmp_path)
    with pytest.raises(CheckpointError, match="holds a 'DQL' model"):
        read_checkpoint(path, expected_algorithm="HI")
    _rewrite(path, extra={"data.pkl": b"\x80\x04."})
    with pytest.raises(CheckpointError, match="not a habi-zoo checkpoint"):
        read_checkpoint(path)
    (tmp_path / "truncated.zip").write_bytes(_write(tmp_path).read_bytes()[:100])
    with pytest.raises(CheckpointError, match="not a readable checkpoint zip"):
        read_checkpoint(tmp_path / "truncated.zip")
    with pytest.raises(CheckpointError, match="does not exist"):
        read_checkpoint(tmp_path / "absent.zip")


def test_strict_loading_names_missing_and_misshaped_tensors() -> None:
    module = torch.nn.Linear(3, 2)
    with pytest.raises(CheckpointError, match=r"missing tensors \['bias'\]"):
        load_state_strict(module, {"weight": torch.zeros(2, 3)}, "ckpt")
    with pytest.raises(CheckpointError, match=r"'weight' has shape \(3, 3\), the model expects \(2, 3\)"):
        load_state_strict(module, {"weight": torch.zeros(3, 3), "bias": torch.zeros(2)}, "ckpt")


def test_every_bundled_header_reads_typed_and_writes_back_the_same_json() -> None:
    from habi_zoo.common.checkpoint import ENVELOPE_KEYS, CheckpointHeader, read_header
    from habi_zoo.resources import resource_path

    zips = sorted(resource_path("zoo").glob("*.zip"))
    assert zips
    for path in zips:
        raw, _ = read_checkpoint(path)
        header = read_header(path)
        assert isinstance(header, CheckpointHeader) and header.algo == raw["algorithm"].lower()
        assert header.to_json() == {k: v for k, v in raw.items() if k not in ENVELOPE_KEYS}, path.name


def test_a_header_missing_a_field_names_it() -> None:
    from habi_zoo.common.checkpoint import CheckpointHeader

    with pytest.raises(CheckpointError, match="missing normalizer, dataset"):
        CheckpointHeader.from_json(
            {"algorithm": "DQL", "hyperparameters": {}, "observation_space": {}, "action_space": {}}, "x.zip"
        )
    with pytest.raises(CheckpointError, match=r"x\.zip: config\.json is incomplete or invalid"):
        CheckpointHeader.from_json(
            {
                "algorithm": "DQL",
                "hyperparameters": {},
                "observation_space": {},
                "action_space": {},
                "normalizer": {},
                "dataset": {"id": "d"},
            },
            "x.zip",
        )

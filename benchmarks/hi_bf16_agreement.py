"""How often the opt-in bfloat16 batch kernel decides differently from the float32 one.

    OMP_NUM_THREADS=1 python -m benchmarks.hi_bf16_agreement hi-maze2d-umaze [--states 1000]

Both precisions decide the same batch of observations with the same latent noise
(``deterministic=True`` restarts the generator): the states are drawn from the checkpoint's
training dataset when it is on disk, else from its observation space. Prints the median and the
largest difference of the actions, and the share of states whose actions differ by more than 0.01.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

from habi_zoo import HI
from habi_zoo.data.dataset import load_dataset
from habi_zoo.data.minari_io import DatasetNotFoundError


def observations(model: HI, count: int, seed: int) -> tuple[np.ndarray, str]:
    """(count, obs_dim) flat observations and where they came from."""
    rng = np.random.default_rng(seed)
    try:
        data = load_dataset(model.dataset_id)
        rows = rng.choice(len(data.obs_index), size=count, replace=False)
        return data.observations[data.obs_index[rows]], model.dataset_id or "dataset"
    except DatasetNotFoundError:
        model.observation_space.seed(seed)
        samples = [model.observation_space.sample() for _ in range(count)]
        flat = np.stack([model.adapter.to_batch(s)[0][0] for s in samples])
        return flat, "the observation space"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("checkpoint")
    parser.add_argument("--states", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    torch.set_num_threads(1)
    model = HI.load(args.checkpoint)
    flat, source = observations(model, args.states, args.seed)
    normalized = torch.from_numpy(model.obs_normalizer.normalize(flat.astype(np.float32)))
    actions = {}
    for precision in ("float32", "bfloat16"):
        model.batch_precision = precision
        with torch.inference_mode():
            actions[precision] = model._predict_normalized(normalized, deterministic=True).numpy()
    gap = np.abs(actions["float32"] - actions["bfloat16"]).max(axis=1)
    print(
        f"{args.checkpoint}: {args.states} states from {source}; action difference (scaled to [-1, 1]) "
        f"median {np.median(gap):.4f}, max {gap.max():.3f}; more than 0.01 for {np.mean(gap > 0.01):.1%} of the states"
    )


if __name__ == "__main__":
    main()

"""Training under DistributedDataParallel: a 2-process CPU (gloo) step gives the weights one process
gets from the same global batch."""
import os
import socket

import torch
import torch.multiprocessing as mp

from agents.training.collect import CollectConfig, collect
from agents.training.losses import LossWeights
from agents.training.train import TrainConfig, train

PLAIN_MEANS = LossWeights(waypoints=1.0, depth=1.0, semantics=0, bev_semantics=0, heatmap=0, box_size=0,
                          box_offset=0, yaw_class=0, yaw_res=0)   # per-rank means average exactly


def config(data, out) -> TrainConfig:
    return TrainConfig(model="latefusion", data=str(data), out=str(out), epochs=1, batch_size=4,
                       max_steps_per_epoch=1, freeze_norm=True, weights=PLAIN_MEANS)


def _rank(rank: int, world: int, port: int, data: str, out: str) -> None:
    os.environ.update(MASTER_ADDR="127.0.0.1", MASTER_PORT=str(port), RANK=str(rank), WORLD_SIZE=str(world),
                      LOCAL_RANK=str(rank))
    torch.set_num_threads(1)
    train(config(data, out))
    torch.distributed.destroy_process_group()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_two_process_step_matches_one_process_with_the_same_global_batch(tmp_path):
    from safetensors.torch import load_file
    collect(CollectConfig(suite="mini", routes="0-2", out=str(tmp_path / "d"), max_steps=60), progress=False)
    torch.set_num_threads(1)
    train(config(tmp_path / "d", tmp_path / "one"))
    mp.spawn(_rank, args=(2, free_port(), str(tmp_path / "d"), str(tmp_path / "two")), nprocs=2)
    one = load_file(str(tmp_path / "one" / "epoch_001.safetensors"))
    two = load_file(str(tmp_path / "two" / "epoch_001.safetensors"))
    assert one.keys() == two.keys()
    worst = max(float((one[k].float() - two[k].float()).abs().max()) for k in one)
    assert worst < 1e-6, worst

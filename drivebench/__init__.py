"""drivebench: a closed-loop driving benchmark on highway-env, scored like CARLA's Longest6."""
import gymnasium as _gym

__version__ = "0.1.0"


def make_env(suite: str = "mini", route: int | str = 0, seed: int = 0, **options):
    """The gymnasium env for one route of a suite; see drivebench.env.make_env."""
    from drivebench.env import make_env as _make
    return _make(suite, route, seed, **options)


if "drivebench/Route-v0" not in _gym.registry:
    _gym.register("drivebench/Route-v0", entry_point="drivebench.env:make_env")

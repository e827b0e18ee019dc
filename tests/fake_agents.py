"""Agents that misbehave, for the runner's error handling tests (imported by worker processes)."""
import time

from agents.expert import ExpertAgent


class RaisingAgent(ExpertAgent):
    """Drives like the expert, then raises on its 20th step."""

    def run_step(self, obs):
        self.steps = getattr(self, "steps", 0) + 1
        if self.steps == 20:
            raise RuntimeError("boom")
        return super().run_step(obs)


class HangingAgent(ExpertAgent):
    def run_step(self, obs):
        self.steps = getattr(self, "steps", 0) + 1
        if self.steps == 10:
            time.sleep(3600)
        return super().run_step(obs)


class NaNAgent(ExpertAgent):
    def run_step(self, obs):
        c = super().run_step(obs)
        return type(c)(float("nan"), c.throttle, c.brake)


class CrawlingAgent(ExpertAgent):
    """The expert at a third of the speed: a worse agent, for regression gates."""

    def run_step(self, obs):
        c = super().run_step(obs)
        return type(c)(c.steer, c.throttle * 0.3, c.brake)


class MisspeltSensorAgent(ExpertAgent):
    """Declares a camera id that does not exist ("rgbb")."""

    def sensors(self):
        from drivebench.agent import SensorSpec
        return super().sensors() + [SensorSpec("rgbb", "sensor.camera.rgb")]


class BrokenSetupAgent(ExpertAgent):
    """Cannot even be constructed (a missing weights file, say)."""

    def __init__(self):
        raise FileNotFoundError("weights.safetensors not found")


class ExitingAgent(ExpertAgent):
    """Takes its worker process down on its 15th step (a segfaulting extension, say)."""

    def run_step(self, obs):
        import os
        self.steps = getattr(self, "steps", 0) + 1
        if self.steps == 15:
            os._exit(3)
        return super().run_step(obs)


class NoneAgent(ExpertAgent):
    """Returns None instead of a Control on its 12th step."""

    def run_step(self, obs):
        self.steps = getattr(self, "steps", 0) + 1
        return None if self.steps == 12 else super().run_step(obs)


class HazardBlindAgent(ExpertAgent):
    """Follows the route at the lane's pace and ignores everything on it (leaders, walkers, lights)."""

    def obstacles(self, obs, speed):
        return [o for o in super().obstacles(obs, speed) if o.reason == "route end"]


class SlowSetupAgent(ExpertAgent):
    """The expert after a 4 s setup (a big checkpoint on a loaded machine)."""

    def setup(self, config=None):
        time.sleep(4.0)


class KerbAgent(ExpertAgent):
    """The expert for 2 s, then a steady pull to the right: onto the sidewalk and into what stands behind it."""

    def run_step(self, obs):
        self.steps = getattr(self, "steps", 0) + 1
        c = super().run_step(obs)
        return c if self.steps <= 20 else type(c)(0.15, 0.5, 0.0)

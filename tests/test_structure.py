"""The package's seams: imports run one way, agents are found by name through entry points."""
import ast
from pathlib import Path

import pytest

from drivebench.agent import Agent, registered_agents, resolve

ROOT = Path(__file__).resolve().parents[1]
CLI_LAYER = ROOT / "drivebench" / "cli"   # the command line may import both packages


def _imported_modules(path: Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def test_drivebench_never_imports_agents_outside_the_cli():
    offenders = []
    for path in sorted((ROOT / "drivebench").rglob("*.py")):
        if CLI_LAYER in path.parents:
            continue
        bad = sorted(m for m in _imported_modules(path) if m == "agents" or m.startswith("agents."))
        if bad:
            offenders.append(f"{path.relative_to(ROOT)}: {', '.join(bad)}")
    assert not offenders, "drivebench must not depend on the agents package:\n" + "\n".join(offenders)


def test_the_import_check_sees_a_violation(tmp_path):
    bad = tmp_path / "m.py"
    bad.write_text("import numpy\nfrom agents.expert import ExpertAgent\n")
    assert "agents.expert" in _imported_modules(bad)


def test_expert_is_registered_through_its_entry_point():
    assert registered_agents()["expert"].value == "agents.expert:ExpertAgent"
    assert resolve("expert").__name__ == "ExpertAgent"


THIRD_PARTY_AGENT = '''
from drivebench.agent import Agent, Control, SensorSpec

class StandStill(Agent):
    def sensors(self):
        return [SensorSpec("measurements", "sensor.other.measurements")]
    def reset(self, route):
        pass
    def run_step(self, obs):
        return Control(brake=1.0)
'''


def test_a_third_party_agent_is_found_by_name(tmp_path, monkeypatch):
    """A package that declares `[project.entry-points."drivebench.agents"]` needs no change in drivebench."""
    (tmp_path / "thirdparty_driver").mkdir()
    (tmp_path / "thirdparty_driver" / "__init__.py").write_text(THIRD_PARTY_AGENT)
    info = tmp_path / "thirdparty_driver-0.1.dist-info"
    info.mkdir()
    (info / "METADATA").write_text("Metadata-Version: 2.1\nName: thirdparty-driver\nVersion: 0.1\n")
    (info / "entry_points.txt").write_text("[drivebench.agents]\nstand-still = thirdparty_driver:StandStill\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    cls = resolve("stand-still")
    assert issubclass(cls, Agent) and cls.__name__ == "StandStill"
    assert "stand-still" in registered_agents()


def test_unknown_agent_lists_the_registered_names():
    with pytest.raises(ValueError, match=r"unknown agent 'expertt'; registered: .*expert"):
        resolve("expertt")
    with pytest.raises(ValueError, match="not a subclass of drivebench.agent.Agent"):
        resolve("pathlib:Path")


@pytest.mark.parametrize("field, home", [("contact_model", "contact_models"), ("ego_model", "ego")])
def test_every_entry_point_drives_the_one_default_world_model(field, home):
    """The command line, the runner's and collection's configs (and the world, for the contact model)
    take the model's default from its home in world/, so a change of default is one line."""
    from dataclasses import fields

    from agents.training.collect import CollectConfig
    from drivebench.cli.main import build_parser
    from drivebench.runner.evaluate import RunConfig
    from drivebench.runner.worker import WorkerConfig
    import importlib

    from drivebench.world.world import WorldConfig

    default = getattr(importlib.import_module(f"drivebench.world.{home}"), f"DEFAULT_{field.upper()}")
    classes = (CollectConfig, RunConfig, WorkerConfig) + ((WorldConfig,) if field == "contact_model" else ())
    defaults = {cls.__name__: next(f.default for f in fields(cls) if f.name == field) for cls in classes}
    parser = build_parser()
    for command in ("evaluate", "collect"):
        sub = parser._subparsers._group_actions[0].choices[command]
        defaults[command] = next(a.default for a in sub._actions if a.dest == field)
    assert set(defaults.values()) == {default}, defaults

"""Named route suites shipped in routes/, and lookup of a suite name or path."""
from __future__ import annotations

from pathlib import Path

from drivebench.routing.route_file import RouteFileError, RouteSpec, read_routes

ROUTES_DIR = Path(__file__).resolve().parents[2] / "routes"
SUITES = {"longest6-like": "longest6-like.xml", "mini": "mini.xml", "training": "training.xml"}
SCENARIO_FILE = ROUTES_DIR / "scenarios.json"   # every town's triggers, one file as Longest6 ships

# per-town length ranges [m] of Longest6 (../shared/reference/scoring.md)
LONGEST6_LENGTHS = {"Town01": (700, 1100), "Town02": (800, 1000), "Town03": (1400, 2300),
                    "Town04": (1900, 2400), "Town05": (1000, 2100), "Town06": (1400, 2800)}
MINI_LENGTHS = (300, 500)


def suite_path(suite: str) -> Path:
    if suite in SUITES:
        return ROUTES_DIR / SUITES[suite]
    path = Path(suite)
    if path.suffix.lower() != ".xml" and not path.exists():
        raise RouteFileError(f"unknown suite {suite!r}: use one of {', '.join(SUITES)} or a route XML path")
    return path


def scenario_file(choice: str, suite: str) -> Path | None:
    """The scenario file a run uses: `none` -> None, `suite` -> the suite's own (the shipped one for the
    named suites, none for a route file path), else `choice` is the path of a scenario JSON."""
    if choice == "none":
        return None
    if choice == "suite":
        return SCENARIO_FILE if suite in SUITES else None
    return Path(choice)


def load_suite(suite: str) -> list[RouteSpec]:
    return read_routes(suite_path(suite))


def select_routes(routes: list[RouteSpec], selection: str | None, source: str = "suite") -> list[RouteSpec]:
    """Routes picked by '0,3-5' (route ids), in suite order; None picks all. A selection that picks
    nothing ('5-3', ',') is an error, not an empty run."""
    if selection is None:
        return routes
    ids: list[str] = []
    for part in selection.split(","):
        part = part.strip()
        if "-" in part and all(p.strip().isdigit() for p in part.split("-", 1)):
            a, b = (int(p) for p in part.split("-", 1))
            if b < a:
                raise RouteFileError(f"--routes {selection!r}: range {part} is empty; write low-high, e.g. {b}-{a}")
            ids += [str(i) for i in range(a, b + 1)]
        elif part:
            ids.append(part)
    if not ids:
        raise RouteFileError(f"--routes {selection!r} selects no route; give route ids such as 0,3-5")
    known = {r.id: r for r in routes}
    missing = [i for i in ids if i not in known]
    if missing:
        raise RouteFileError(f"{source}: unknown route id(s) {', '.join(missing)}; "
                             f"this suite has ids {routes[0].id}..{routes[-1].id}")
    wanted = set(ids)
    return [r for r in routes if r.id in wanted]

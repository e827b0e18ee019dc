"""`drivebench` command line: each subcommand parses its arguments and dispatches."""
from __future__ import annotations

import argparse
import sys


def _town(args: argparse.Namespace) -> int:
    from drivebench.render.town_map import draw_town, save_png
    from drivebench.world.towns import load_town
    town = load_town(args.name)
    img, _ = draw_town(town, scale=args.scale)
    save_png(args.png, img)
    print(f"{town.name}: {len(town.lanes)} lanes, {len(town.junctions)} junctions, {len(town.lights)} lights, "
          f"{len(town.stop_signs)} stop signs, {len(town.crosswalks)} crosswalks -> {args.png}")
    return 0


def _routes(args: argparse.Namespace) -> int:
    from drivebench.reports.route_table import route_table
    from drivebench.routing.suites import load_suite, select_routes
    routes = select_routes(load_suite(args.suite), args.routes, source=args.suite)
    table = route_table(routes)
    print(table.to_string(index=False))
    print(f"\n{len(table)} routes, {table.length_m.sum() / 1000:.1f} km, "
          f"mean {table.length_m.mean():.0f} m (min {table.length_m.min():.0f}, max {table.length_m.max():.0f})")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="drivebench", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("town", help="draw a town top-down to a PNG")
    p.add_argument("name", help="Town01 .. Town06")
    p.add_argument("--png", required=True, help="output PNG path")
    p.add_argument("--scale", type=float, default=None, help="pixels per metre (default: fit 2400 px)")
    p.set_defaults(run=_town)

    p = sub.add_parser("routes", help="list the routes of a suite")
    p.add_argument("--suite", default="longest6-like", help="longest6-like | mini | training | PATH.xml")
    p.add_argument("--routes", default=None, help="route ids, e.g. 0,3-5")
    p.set_defaults(run=_routes)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.run(args)
    except (ValueError, KeyError, FileNotFoundError) as err:  # bad input: one clear line, no traceback
        print(f"drivebench {args.command}: error: {err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

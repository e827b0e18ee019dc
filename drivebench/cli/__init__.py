"""The command-line layer: the only part of drivebench that may import the `agents` package."""
from drivebench.cli.main import build_parser, main

__all__ = ["build_parser", "main"]

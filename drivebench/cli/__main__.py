"""`python -m drivebench.cli ...`, the same as the `drivebench` command."""
import sys

from drivebench.cli.main import main

sys.exit(main())

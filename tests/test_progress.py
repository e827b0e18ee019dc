"""Run progress: a live bar on a terminal, plain lines in a log."""
import io

from drivebench.runner.progress import RunProgress


def test_off_a_terminal_progress_is_plain_lines_at_a_bounded_rate():
    log = io.StringIO()
    bar = RunProgress(3, enabled=True, stream=log, period=3600.0)
    for _ in range(1000):                 # the runner's 20 Hz status updates write nothing by themselves
        bar.status("DS 50.0 | 0:10%")
    assert log.getvalue() == ""
    bar.update()
    bar.status("DS 100.0 | 1:0%")         # a finished route is written with the current status
    bar.update()
    bar.close()
    lines = log.getvalue().splitlines()
    assert "\r" not in log.getvalue() and len(lines) == 2
    assert lines[0].startswith("[1/3 routes]") and lines[0].endswith("| DS 100.0 | 1:0%")
    assert lines[1].startswith("[2/3 routes]") and "eta" in lines[1]


def test_a_periodic_line_and_quiet_mode():
    log = io.StringIO()
    bar = RunProgress(2, enabled=True, stream=log, period=0.0)
    bar.status("DS 0.0")
    assert log.getvalue().count("\n") == 1
    quiet = io.StringIO()
    bar = RunProgress(2, enabled=False, stream=quiet, period=0.0)
    bar.status("x"); bar.update(); bar.close()
    assert quiet.getvalue() == ""

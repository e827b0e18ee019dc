"""Evaluation runner: jobs, one worker process per route, orchestration, merging."""

# Example: gate a pull request of YOUR driving agent on drivebench's driving score.
# Copy to .github/workflows/drive.yml in your repository and adapt the three names marked EDIT.
# It installs drivebench, drives the `mini` suite with your agent (2 workers, CPU only) and fails
# when `drivebench regress` finds the driving score below your committed baseline run.
name: driving score
on: [pull_request]
jobs:
  drive:
    runs-on: ubuntu-latest
    timeout-minutes: 30
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: install drivebench and your agent
        run: |
          pip install "drivebench @ git+https://github.com/EDIT/drivebench"   # EDIT: where drivebench lives
          pip install -e .
      - name: drive the mini suite
        # EDIT: your agent, as package.module:Class (or a name your package registers under the
        # `drivebench.agents` entry-point group); --checkpoint if it loads weights
        run: drivebench evaluate --agent my_agent.agent:MyAgent --suite mini --workers 2 --out runs/ci --quiet
      - name: compare with the baseline (fails on a drop of more than 5 DS, or 20 on any route)
        # EDIT: a results folder of your agent on `mini`, committed to your repository. A learned
        # agent's routes move with the runner's CPU; commit a few re-runs of the baseline's command
        # with `--agent-option jitter_seed=K` (if your agent has such an option) and add
        # `--noise baselines/mini_jitter*` so the allowed drops cover that noise (then only the routes
        # every one of those runs ends alike are gated one by one; the others count through the suite)
        run: drivebench regress --baseline baselines/mini --results runs/ci --max-ds-drop 5 --max-route-drop 20 --max-rc-drop 20
      - uses: actions/upload-artifact@v4
        if: always()
        with:
          name: drivebench-results
          path: runs/ci

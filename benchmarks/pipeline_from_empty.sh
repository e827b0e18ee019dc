#!/bin/bash
# The pipeline from an empty folder in one go (collect -> teacher -> curriculum student), each stage timed
# in its log line; session 42 ran it as `benchmarks/pipeline_from_empty.sh /work/main` (docs/training.md).
# Usage: benchmarks/pipeline_from_empty.sh ROOT   (ROOT holds data/, checkpoints/ and runs/)
set -eu
ROOT=$(realpath "${1:?usage: $0 ROOT}")
cd "$(dirname "$0")/.."
echo "$(date -u +%H:%M:%S) start collect"
python3 -m drivebench.cli collect --suite training --out "$ROOT/data/train_lamps_s0" --workers 2 --seed 0 \
  --recovery perturb --target-min-distance 4.0 --contact-model pin --resume --quiet
echo "$(date -u +%H:%M:%S) end collect"
PYTHONPATH=. python3 benchmarks/data_manifest.py "$ROOT/data/train_lamps_s0" --check docs/data/train_lamps_s0.csv || true
echo "$(date -u +%H:%M:%S) start teacher and student"
python3 benchmarks/run_grid.py --root "$ROOT" --only teacher_lamps_s2,student_lamps_curriculum_s2
echo "$(date -u +%H:%M:%S) end pipeline"

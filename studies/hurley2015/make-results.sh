#!/usr/bin/env bash
# Re-makes results/: DS1 and DS2 at the reduced preset (one rank each, side
# by side on a 2-core machine), the paper-size points of DS1 given in
# PAPER_POINTS (default 21,17,12: I = 0.33, 0.11, 0.028), then the figures,
# the fits and the preset comparison, then the speed-against-error study
# (benchmarks/speed_error.py). Resumable: rerun after an interruption.
#   bash studies/hurley2015/make-results.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
bash tools/install-deps.sh
bash tools/build.sh
# the sweeps run from their own snapshot of build/ and inputs/ (docs/sweeps.md)
friction=tools/friction
study=studies/hurley2015
mkdir -p runs
$friction sweep run ds1 --preset reduced --np 1 --points "$(seq -s, 25 -1 0)" > runs/ds1-reduced.out 2>&1 &
p1=$!
$friction sweep run ds2 --preset reduced --np 1 --points "$(seq -s, 17 -1 0)" > runs/ds2-reduced.out 2>&1 &
p2=$!
tail -f runs/ds1-reduced.out runs/ds2-reduced.out --pid=$p2 &
wait $p1 $p2
$friction sweep run ds1 --preset paper --np "$(nproc)" --points "${PAPER_POINTS:-21,17,12}"
$friction figures --ds1 results/ds1-reduced.csv --ds2 results/ds2-reduced.csv --out results/figures-reduced
$friction $study/compare_presets.py results/ds1-reduced.csv results/ds1-paper.csv --md results/preset-comparison.md
# speed against error: one knob at a time against the paper-size points (benchmarks/RESULTS.md)
$friction benchmarks/speed_error.py run --jobs "$(nproc)"

#!/usr/bin/env bash
# Makes the faithful results (issue 14) at the paper's stiffness, resumably:
#  1. DS1 (26 points) and DS2 (18 points) at the `fast` preset, one rank each,
#     side by side on a 2-core machine, lowest I last (the costliest: a point
#     at I = 0.001 is ~6 segments of ~11 min);
#  2. the paper-size DS1 points PAPER_POINTS (default 4,21,25: I = 0.003,
#     0.33, 0.89; 10,000 grains on all cores) into their own work directory
#     and table, results/ds1-paper-balances.csv (the older results/ds1-paper.csv,
#     points 12, 17, 21, predates the kinetic-stress and balance columns);
#  3. the figures, the fits, the paper table and the friction-measures table,
#     and the docs' generated tables (tools/doc_blocks.py).
# Every finished segment is in the work directories under runs/; after each
# stage the state is saved to results/sweep-state/ (tools/friction state), and
# a missing work directory is restored from there first, so a fresh machine
# continues where the last one stopped. Commit results/ to keep it.
#   bash studies/hurley2015/make-results-fast.sh            # everything
#   STAGES=sweeps bash studies/hurley2015/make-results-fast.sh   # one stage: sweeps, paper, figures
set -euo pipefail
cd "$(dirname "$0")/../.."
friction=tools/friction
study=studies/hurley2015
stages=${STAGES:-sweeps,paper,figures}
paper_work=runs/ds1-paper-balances
paper_state=results/sweep-state/ds1-paper-balances
bash tools/install-deps.sh
bash tools/build.sh
mkdir -p runs

restore() {  # dataset preset [work state]
  local work=${3:-runs/$1-$2} state=${4:-results/sweep-state/$1-$2}
  if [ -d "$state" ] && [ ! -d "$work" ]; then
    $friction state restore "$1" --preset "$2" --work "$work" --state "$state"
  fi
}

if [[ $stages == *sweeps* ]]; then
  restore ds1 fast
  restore ds2 fast
  $friction sweep run ds1 --preset fast --np 1 --points "$(seq -s, 25 -1 0)" >> runs/ds1-fast.out 2>&1 &
  p1=$!
  $friction sweep run ds2 --preset fast --np 1 --points "$(seq -s, 17 -1 0)" >> runs/ds2-fast.out 2>&1 &
  p2=$!
  tail -n 0 -f runs/ds1-fast.out runs/ds2-fast.out --pid=$p2 &
  wait $p1 || echo "make-results-fast.sh: the DS1 sweep did not finish every point (runs/ds1-fast.out)"
  wait $p2 || echo "make-results-fast.sh: the DS2 sweep did not finish every point (runs/ds2-fast.out)"
  # at I >= 0.3 the grain gas breathes over tens of t_P and the walls' shear
  # relaxes over ~100 t_P: DS1's points there average over 300 t_P at least
  # (docs/friction-measures.md, "The walls")
  $friction sweep run ds1 --preset fast --np 1 --points 21,22,23,24,25 --min-tP 300 >> runs/ds1-fast.out 2>&1 \
    || echo "make-results-fast.sh: a DS1 point at I >= 0.3 was not continued to 300 t_P (runs/ds1-fast.out)"
  $friction state save ds1 --preset fast
  $friction state save ds2 --preset fast
fi

if [[ $stages == *paper* ]]; then
  restore ds1 paper "$paper_work" "$paper_state"
  $friction sweep run ds1 --preset paper --np "$(nproc)" --points "${PAPER_POINTS:-4,21,25}" \
    --work "$paper_work" --csv results/ds1-paper-balances.csv \
    || echo "make-results-fast.sh: a paper-size point did not finish"
  # the high-I points averaged over 300 t_P, as the fast ones (docs/friction-measures.md)
  $friction sweep run ds1 --preset paper --np "$(nproc)" --points 21,25 --min-tP 300 \
    --work "$paper_work" --csv results/ds1-paper-balances.csv \
    || echo "make-results-fast.sh: a paper-size point at high I was not continued to 300 t_P"
  $friction state save ds1 --preset paper --work "$paper_work" --state "$paper_state"
fi

if [[ $stages == *figures* ]]; then
  $friction figures --ds1 results/ds1-fast.csv --ds2 results/ds2-fast.csv --out results/figures-fast
  # the paper-size points: the older table's, then the new one's (a point in both from the new one)
  refs=(results/ds1-paper.csv)
  [ -f results/ds1-paper-balances.csv ] && refs+=(results/ds1-paper-balances.csv)
  $friction $study/paper_table.py --ds1 results/ds1-fast.csv --ds2 results/ds2-fast.csv --paper-size "${refs[@]}" \
    --md results/figures-fast/paper_table.md
  $friction $study/friction_measures.py results/ds1-fast.csv --md results/figures-fast/friction_measures.md
  $friction $study/compare_presets.py results/ds1-fast.csv results/ds1-paper.csv --md results/preset-comparison-fast.md
  if [ -f results/ds1-paper-balances.csv ]; then
    $friction $study/compare_presets.py results/ds1-fast.csv results/ds1-paper-balances.csv \
      --md results/preset-comparison-fast-balances.md
  fi
  /usr/bin/python3 tools/doc_blocks.py update  # the docs' generated tables (docs/results.md, docs/friction-measures.md)
fi

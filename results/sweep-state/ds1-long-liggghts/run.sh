#!/bin/bash
# after the quick-cold run: LIGGGHTS points 10 and 14, warm (ds1-quick) and cold (a copy of runs/ds1-quick-cold), to 30 segments
cd /work/main
while ! grep -q "ALL DONE" runs/ds1-quick-cold.log; do sleep 30; done
export FRICTION_LAMMPS_EXE=/work/main/build/lammps-friction FRICTION_EXE=/work/main/build/liggghts-friction FRICTION_RESTITUTION=/work/main/build/friction-restitution FRICTION_INPUTS=/work/main/inputs PYTHONPATH=/work/main/python OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
NSEG=30
[ -d runs/ext/ds1-quick-cold ] || cp -r runs/ds1-quick-cold runs/ext/ds1-quick-cold
for pair in "quick ds1-quick" "quick ds1-quick-cold"; do
  set -- $pair; preset=$1; name=$2; work=runs/ext/$name
  [ -d $work ] || tools/friction state restore ds1 --preset $preset --work $work --state results/sweep-state/$name
  for k in 10 14; do
    T=$(/usr/bin/python3 - $work $k $preset $NSEG <<'PY'
import sys, json, os
sys.path.insert(0, '/work/main/python')
from friction.sweep import config as cfg
work, k, preset, nseg = sys.argv[1], int(sys.argv[2]), sys.argv[3], int(sys.argv[4])
s = json.load(open(os.path.join(work, f"point_{k:02d}", "seg_01.json")))
num = cfg.scene_numbers(preset)
print(f"{0.999 * nseg * s['steps'] * s.get('dt', num['dt']) / num['tP']:.3f}")
PY
)
    nice -n 15 tools/friction sweep run ds1 --preset $preset --work $work --csv runs/ext/$name.csv \
      --points $k --min-tP $T --max-segments $NSEG || echo "point $k failed"
  done
done
echo ALL DONE 3

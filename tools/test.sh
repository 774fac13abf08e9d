#!/usr/bin/env bash
# Command 2 of the README: install what is missing, build, run the test suite.
#   bash tools/test.sh            the quick suite: every test but those labelled slow (ctest -LE slow)
#   bash tools/test.sh --all      everything (also FRICTION_TEST_ALL=1, and CI=true as .ci/run sets it)
# Other arguments go to ctest, e.g. -L core, -R servo (with the slow ones: --all -R servo).
set -euo pipefail
cd "$(dirname "$0")/.."
all=0
if [ "${CI:-}" = true ] || [ "${FRICTION_TEST_ALL:-0}" = 1 ]; then
  all=1
fi
args=()
for a in "$@"; do
  if [ "$a" = --all ]; then
    all=1
  else
    args+=("$a")
  fi
done
select=()
if [ "$all" = 0 ]; then
  select=(-LE slow)
fi
bash tools/install-deps.sh
bash tools/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" ${select[@]+"${select[@]}"} ${args[@]+"${args[@]}"}

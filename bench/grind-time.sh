#!/usr/bin/env bash
# Grind time of the Lagrangian step on one core: the elastic bar with
# 131072 cells in plane strain and 16384 cells in 3D, 200 steps each; the
# ALE step on 102400 cells.
# Prints the summary and phase timings; results go to doc/performance.md.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup >/dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for scene in bench/prm/grind-bar-2d.prm bench/prm/grind-bar-3d.prm; do
  build/shism "$scene" | grep -E "cells =|grind time|zone-cycles|step - |Section"
done
# the ALE step: Lagrangian step + remap of an Eulerian body with void, 102400 cells
build/shism bench/prm/grind-ale-2d.prm | grep -E "cells =|grind time|step - "
# and with a prescribed face and a 40-cell smoothed band
build/shism bench/prm/grind-ale-band-2d.prm | grep -E "cells =|grind time|step - "
# the Taylor bar: elastic-only against J2 (+ linear or Mie-Gruneisen EOS)
for scene in bench/prm/grind-taylor-elastic.prm bench/prm/grind-taylor-j2.prm bench/prm/grind-taylor-mg-j2.prm; do
  echo "== $scene"
  build/shism "$scene" | grep -E "cells =|grind time|step - "
done

#!/usr/bin/env bash
# The two mixed-cell closures (ALE/Mixed-cell closure; doc/stability.md, the
# debris film) side by side:
#   * the Eulerian Taylor bar (prm/ale/taylor-bar-eulerian.prm) at its mesh
#     and one level finer, the chord across the mushroom against the
#     converged Lagrangian 7.225 mm (the ctest ale_taylor_bar_eulerian
#     bound: 3 %);
#   * shot 1831 on 0.8 mm cells, the residual velocity;
#   * the debris film: 215 m/s without friction (prm/stability/
#     shism-near-limit-above.prm, 0.4 mm) to 330 us, the fastest node of
#     the nearly empty cells (under 1e-2 of material) beyond r = 4 mm.
# About 20 min on two cores.
#
#   bash bench/closure-study.sh        # output in output/closure-study/
set -uo pipefail
cd "$(dirname "$0")/.."
SHISM=${SHISM:-build/shism}
out=output/closure-study
mkdir -p "$out"

for closure in "void first" "equal strain in tension"; do
  tag=${closure// /-}
  for level in 0 1; do
    dir=$out/taylor-$tag-level-$level
    "$SHISM" prm/ale/taylor-bar-eulerian.prm \
      --set "Body rod/ALE/Mixed-cell closure=$closure" \
      --set "Body rod/Mesh/Global refinement=$level" \
      --set "Output/Directory=$dir" > "$dir.log" 2>&1
    chord=$(sed -n 's/^material chords of rod = \(\S*\) .*/\1/p' "$dir.log")
    echo "Taylor bar, $closure, level $level: chord $chord m" \
      "($(python3 -c "print(f'{($chord / 0.007225 - 1) * 100:+.2f} %')"))"
  done
  dir=$out/shot-1831-$tag-0.8mm
  "$SHISM" prm/forrestal/shot-1831.prm \
    --set "Body plate/ALE/Mixed-cell closure=$closure" \
    --set "SHISM/Geometry/Cell size=8e-4" --set "SHISM/Geometry/Outer cell size=2e-3" \
    --set "Output/Write fields=false" --set "Output/Directory=$dir" > "$dir.log" 2>&1
  echo "shot 1831, $closure, 0.8 mm: $(grep '^residual velocity' "$dir.log")"
  dir=$out/film-$tag
  "$SHISM" prm/stability/shism-near-limit-above.prm \
    --set "Body plate/ALE/Mixed-cell closure=$closure" \
    --set "Time/End time=330e-6" --set "Output/Write fields=true" \
    --set "Output/Field output interval=10e-6" --set "Output/Directory=$dir" > "$dir.log" 2>&1
  echo "debris film, $closure:"
  /usr/bin/python3 - "$dir" <<'EOF'
import glob, sys
import numpy as np
sys.path.insert(0, "bench")
import vtu_reader
for f in sorted(glob.glob(sys.argv[1] + "/plate_00*.0.vtu"))[-4:]:
    a = vtu_reader.read(f)
    cells = a["cells"]
    phi = a["volume_fraction"].reshape(len(cells), -1)[:, 0]
    speed = np.hypot(a["velocity"][:, 0], a["velocity"][:, 1])
    # the nodes of nearly empty cells that no fuller cell touches
    film = np.setdiff1d(np.unique(cells[(phi > 0) & (phi < 1e-2)]),
                        np.unique(cells[phi >= 1e-2]))
    film = film[a["points"][film, 0] > 4e-3]
    print(f"  {f.split('/')[-1]}: fastest film node {speed[film].max():.1f} m/s")
EOF
done

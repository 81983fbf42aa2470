// The closure of a cell holding material and void
// (include/shism/ale/mixed_cell_closure.h), case by case against the
// volumes worked out by hand: a cell of volume 1 whose material has mass 1
// and reference density 2 (zero-pressure volume Vm_ref = 0.5).
// Under void first:
// * compression closes the void before the material is compressed;
// * expansion relaxes compressed material up to rho_ref, then opens void:
//   material in a mixed cell is never pulled into tension;
// * a full intact cell takes the volume change whole (it may be in
//   tension); a full failed cell expands like a mixed one;
// With equal strain in tension, intact material in tension takes its
// share of a compression.
// The layered closure's first stage (stretch_layers): cell and material
// stretch alike along the interface; stretched failed material only up to
// its relaxed density.

#include <shism/ale/mixed_cell_closure.h>

#include "../unit_check.h"

using namespace shism;
using unit_check::check;

int
main()
{
  const double M = 1., rho = 2., tol = 1e-14;
  const auto   void_first = MixedCellClosure::void_first;
  check("compression by 0.1, void 0.5: the void closes, the material stays",
        material_volume_after_step(1., 0.9, 0.5, M, rho, false, void_first, false), 0.5, tol);
  check("compression by 0.6, void 0.5: the material takes the last 0.1",
        material_volume_after_step(1., 0.4, 0.5, M, rho, false, void_first, false), 0.4, tol);
  check("expansion by 0.2 of compressed material (0.4): relaxes to 0.5, void takes 0.1",
        material_volume_after_step(1., 1.2, 0.4, M, rho, false, void_first, false), 0.5, tol);
  check("expansion by 0.05 of compressed material (0.4): all of it relaxes",
        material_volume_after_step(1., 1.05, 0.4, M, rho, false, void_first, false), 0.45, tol);
  check("expansion of material at rho_ref: only void opens",
        material_volume_after_step(1., 1.3, 0.5, M, rho, false, void_first, false), 0.5, tol);
  check("full intact cell stretched by 10 %: the material takes it (tension)",
        material_volume_after_step(1., 1.1, 1., 2., rho, false, void_first, false), 1.1, tol);
  check("full intact cell compressed by 10 %",
        material_volume_after_step(1., 0.9, 1., 2., rho, false, void_first, false), 0.9, tol);
  check("full failed cell stretched by 10 %: void opens",
        material_volume_after_step(1., 1.1, 1., 2., rho, true, void_first, false), 1., tol);
  check("full failed cell compressed by 10 %: the material is compressed",
        material_volume_after_step(1., 0.9, 1., 2., rho, true, void_first, false), 0.9, tol);
  // equal strain in tension: material in tension takes its share of a
  // compression, and only of a compression
  const auto equal = MixedCellClosure::equal_strain_in_tension;
  check("equal strain: material (0.5) in tension compressed by 0.1 takes 0.05",
        material_volume_after_step(1., 0.9, 0.5, M, rho, false, equal, true), 0.45, tol);
  check("equal strain: material not in tension compressed by 0.1: void first",
        material_volume_after_step(1., 0.9, 0.5, M, rho, false, equal, false), 0.5, tol);
  check("equal strain: material in tension expanded by 0.2: void opens",
        material_volume_after_step(1., 1.2, 0.5, M, rho, false, equal, true), 0.5, tol);
  check("equal strain: failed material in tension compressed by 0.1: void first",
        material_volume_after_step(1., 0.9, 0.5, M, rho, true, equal, true), 0.5, tol);
  // layered: V = 1, Vm = 0.5, M = 1, relaxed density 1.6 (Vm up to 0.625)
  auto layered = [&](const double stretch, const bool failed, double &V, double &Vm) {
    V  = 1.;
    Vm = 0.5;
    stretch_layers(V, Vm, stretch, M, 1.6, failed);
  };
  double V, Vm;
  layered(0.9, false, V, Vm);
  check("layered, squeezed by 10 % along the interface: the cell", V, 0.9, tol);
  check("  and the material alike", Vm, 0.45, tol);
  layered(1.2, false, V, Vm);
  check("layered, stretched by 20 %: intact material alike (into tension)", Vm, 0.6, tol);
  layered(1.5, true, V, Vm);
  check("layered, stretched by 50 %: failed material up to M / rho_relaxed", Vm, 0.625, tol);
  check("  and the cell alike", V, 1.5, tol);
  layered(0.9, true, V, Vm);
  check("layered, squeezed: failed material alike", Vm, 0.45, tol);
  return unit_check::exit_status();
}

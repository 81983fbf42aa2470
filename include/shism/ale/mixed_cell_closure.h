#pragma once

#include <algorithm>
#include <array>
#include <string>

namespace shism
{
  /**
   * Which closure a body with void takes (`ALE/Mixed-cell closure`):
   * - void_first: the void takes every volume change first
   *   (material_volume_after_step);
   * - equal_strain_in_tension: the same, except that material in tension
   *   takes its share phi of a cell's compression. Under void first, a
   *   tensile pressure works on a volume change its material does not
   *   take, and the work comes out of the material's energy; a sliver's
   *   tension can then feed on itself (doc/stability.md, the debris film).
   *   With the share the work is the material's own, and the tension
   *   relaxes as the material is compressed.
   */
  enum class MixedCellClosure
  {
    void_first,
    equal_strain_in_tension
  };

  /// the parameter's values, in the order of the enum
  inline constexpr std::array<const char *, 2> mixed_cell_closure_names = {
    {"void first", "equal strain in tension"}};

  inline std::string
  to_string(const MixedCellClosure closure)
  {
    return mixed_cell_closure_names[static_cast<unsigned int>(closure)];
  }

  /// the closure named by one of mixed_cell_closure_names (the parameter's
  /// Patterns::Selection has checked the name)
  inline MixedCellClosure
  mixed_cell_closure_from_string(const std::string &name)
  {
    return name == mixed_cell_closure_names[0] ? MixedCellClosure::void_first :
                                                 MixedCellClosure::equal_strain_in_tension;
  }

  /**
   * The material volume of a cell holding material and void after a
   * Lagrangian step changed the cell's volume from V_old to V_new; the
   * material had the volume Vm_old and has the mass M.
   *
   * Void has no mass, no stress and no pressure, so the material in a mixed
   * cell cannot be held in tension by it and collapses the void before it is
   * compressed:
   *
   * - compression: the void closes first, the material takes what is left,
   *   Vm = Vm_old + min(0, dV + (V_old - Vm_old));
   * - expansion: compressed material relaxes first, up to rho_ref, the
   *   density at which it has no pressure at its energy
   *   (MaterialModel::zero_pressure_density: below the reference density
   *   for heated material), then void opens:
   *   Vm = min(Vm_old + dV, max(Vm_old, M / rho_ref)).
   *
   * A cell without void takes the volume change whole (an intact solid can
   * be in tension) unless its material has failed (fractured): then it
   * expands as a mixed cell, and void opens once the material is back at
   * rho_ref. The closure is that of void in Eulerian hydrocodes (Benson,
   * Comput. Methods Appl. Mech. Engrg. 99, 1992, sec. 5: void takes up the
   * volume change first); the relaxation of compressed material is ours, so
   * that a cell that is emptied by the remap does not keep a trapped
   * pressure. With MixedCellClosure::equal_strain_in_tension, intact
   * material in tension (in_tension) takes its share of a compression,
   * Vm = Vm_old V_new / V_old.
   */
  inline double
  material_volume_after_step(const double           V_old,
                             const double           V_new,
                             const double           Vm_old,
                             const double           M,
                             const double           rho_ref,
                             const bool             failed,
                             const MixedCellClosure closure,
                             const bool             in_tension)
  {
    const double void_old = V_old - Vm_old;
    const double dV       = V_new - V_old;
    if (void_old <= 1e-12 * V_old && !failed)
      return V_new;
    if (closure == MixedCellClosure::equal_strain_in_tension && in_tension && !failed &&
        dV < 0.)
      return std::clamp(Vm_old * V_new / V_old, 0., V_new);
    double Vm = dV < 0. ? Vm_old + std::min(0., dV + std::max(void_old, 0.)) :
                          std::min(Vm_old + dV, std::max(Vm_old, M / rho_ref));
    return std::clamp(Vm, 0., V_new);
  }

  /**
   * The first stage of the layered closure of a traction-free interface
   * cell (ALE/Traction-free closure = layered): material and void are
   * layers that stretch alike along the interface, by the factor
   * `stretch` = 1 + dt tr(D + w (P D P - D)) = 1 + dt (tr D - w D_nn), the
   * trace of the material's rate (w the share of the interface's traction
   * taken out). Cell and material volume, V and Vm, take it; stretched,
   * failed material expands only up to M / rho_relaxed (its zero
   * pressure), and void opens beyond. The cell's remaining change, along
   * the normal, is then material_volume_after_step()'s, from these.
   */
  inline void
  stretch_layers(double &     V,
                 double &     Vm,
                 const double stretch,
                 const double M,
                 const double rho_relaxed,
                 const bool   failed)
  {
    if (!(stretch > 0.))
      return;
    V *= stretch;
    Vm = stretch <= 1. || !failed ? Vm * stretch :
                                    std::min(Vm * stretch, std::max(Vm, M / rho_relaxed));
  }
} // namespace shism

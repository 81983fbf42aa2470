#pragma once

#include <shism/base/plugin_registry.h>
#include <shism/material/cell_state.h>

#include <string>
#include <vector>

namespace shism
{
  /**
   * A material: it advances the stress and the specific internal energy of
   * every cell of a body over one Lagrangian step (batched, so that the loop
   * over cells is the model's own tight loop) and provides the wave speed for
   * the time step.
   *
   * A new model is one file: a class derived from this one and one
   * SHISM_REGISTER_PLUGIN(MaterialModel, ...) line; nothing in the core
   * changes.
   */
  class MaterialModel
  {
  public:
    virtual ~MaterialModel() = default;

    /**
     * sigma^n -> sigma^{n+1} in `state`, from D and W at the middle of the
     * step, the density at its end and the specific internal energy, which
     * the body keeps (compatible update: the work of each cell's corner
     * forces, including q's, heats it) and which holds the work done up to
     * the middle of the step. Also sets the wave speed at the new state.
     * Cells marked empty (kinematics.is_empty(c): void) are left as they are.
     */
    virtual void
    update(const StepKinematics &kinematics, CellState &state) const = 0;

    /// Initial stress, energy, history and wave speed (set-up).
    virtual void
    initialize(CellState &state) const = 0;

    virtual double
    reference_density() const = 0;

    /**
     * The density at which the material has no pressure at the specific
     * internal energy e: what a mixed cell's material relaxes to before its
     * void opens (mixed_cell_closure.h). Heated material at the reference
     * density still has its thermal pressure (Mie-Grueneisen: Gamma rho0 e)
     * and expands to lose it. By default the reference density.
     */
    virtual double
    zero_pressure_density(const double /*e*/) const
    {
      return reference_density();
    }

    /// Names of the per-cell history variables (state.history), for output.
    virtual std::vector<std::string>
    history_names() const
    {
      return {};
    }

    /// One line for the list of active modules.
    virtual std::string
    description() const = 0;
  };

  using MaterialRegistry = PluginRegistry<MaterialModel>;

} // namespace shism

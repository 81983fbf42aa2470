#pragma once

#include <deal.II/base/symmetric_tensor.h>

#include <shism/base/plugin_registry.h>

#include <string>
#include <vector>

namespace shism
{
  /**
   * A failure criterion applied after the equation of state. "none"
   * registers no model: a scene without fracture keeps no damage state.
   */
  class FractureModel
  {
  public:
    virtual ~FractureModel() = default;

    virtual std::vector<std::string>
    history_names() const = 0;

    /// Decide failure and limit the stress of failed cells in place:
    /// pressure p (Pa), deviator s (Pa), this model's history of the cell,
    /// the time t (s) at the end of the step.
    virtual void
    apply(double &p, dealii::SymmetricTensor<2, 3> &s, double *history, double t) const = 0;

    virtual std::string
    description() const = 0;
  };

  using FractureRegistry = PluginRegistry<FractureModel>;

  /**
   * Has a cell with this value of the 'failed' history failed? In a
   * Lagrangian cell the value is 0 or 1. A remap mixes cells, and there it
   * is the failed share of the cell's material: the cell counts as failed
   * when most of its material has (a majority rule, like an interface at a
   * volume fraction of 1/2). Counting any share at all would let the
   * remap's mixing carry failure, cell by cell, through the whole target.
   */
  inline bool
  has_failed(const double failed_share)
  {
    return failed_share >= 0.5;
  }
} // namespace shism

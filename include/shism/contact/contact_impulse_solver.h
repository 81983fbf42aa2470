#pragma once

#include <shism/contact/contact_constraint.h>

#include <vector>

namespace shism
{
  /**
   * Contact impulses for one step. The velocities (flat, node * dim + d) are
   * the mid-step velocities; the positions at the end of the step are
   * x + dt v. Both methods give every impulse equal and opposite reactions
   * on the master nodes (linear momentum is conserved exactly), never pull
   * (normal impulses >= 0) and limit the tangential impulse by the Coulomb
   * cone |lambda_t| <= mu lambda_n (stick inside, slip on the cone).
   */
  template <int dim>
  class ContactImpulseSolver
  {
  public:
    struct Statistics
    {
      unsigned int sweeps    = 0;
      bool         converged = true;
      /// after the last sweep, the largest violation of the linearized
      /// complementarity conditions (a penetration, or a gap where an
      /// impulse pushes) or change of a slip distance in that sweep,
      /// relative to the constraint's tolerance
      double last_change = 0.;
    };

    /// Iterative projection: projected Gauss-Seidel on G M^-1 G^T for the
    /// impulses that make every linearized end-of-step gap >= 0 (and, with
    /// friction, the sliding velocity zero where the cone allows), until the
    /// linearized gaps satisfy the complementarity conditions and a sweep
    /// changes no slip distance, both to `sweep_tolerance` times the
    /// constraint's tolerance, or `max_sweeps`.
    static Statistics
    project(std::vector<ContactConstraint<dim>> &constraints,
            std::vector<double> &                v,
            const std::vector<double> &          inverse_mass,
            double                               dt,
            double                               sweep_tolerance,
            unsigned int                         max_sweeps);

    /// Penalty: normal impulse dt k (-g) for each penetrating constraint
    /// (gap at the start of the step), then the friction impulse that stops
    /// the sliding, limited by the cone. One pass.
    static void
    penalty(std::vector<ContactConstraint<dim>> &constraints,
            std::vector<double> &                v,
            const std::vector<double> &          inverse_mass,
            double                               dt);

  private:
    /// The tangential impulse towards sticking, limited by the cone
    /// (returns the largest slip-velocity change times dt / tolerance).
    static double
    friction_update(ContactConstraint<dim> &   c,
                    std::vector<double> &      v,
                    const std::vector<double> &inverse_mass,
                    double                     dt);
  };
} // namespace shism

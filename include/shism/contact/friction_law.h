#pragma once

#include <cmath>

namespace shism
{
  /**
   * Coulomb friction with a smooth static-to-kinetic transition in the
   * sliding speed (the exponential decay law of LS-DYNA and Oden & Martins,
   * Comput. Methods Appl. Mech. Engrg. 52, 1985):
   *   mu(v) = mu_k + (mu_s - mu_k) exp(-d |v|).
   */
  struct FrictionLaw
  {
    double static_coefficient  = 0.;
    double kinetic_coefficient = 0.;
    double decay               = 0.; ///< d, s/m

    /// A pair with mu_s = mu_k = 0 runs no friction code.
    bool
    active() const
    {
      return static_coefficient > 0. || kinetic_coefficient > 0.;
    }

    double
    coefficient(const double sliding_speed) const
    {
      return kinetic_coefficient + (static_coefficient - kinetic_coefficient) *
                                     std::exp(-decay * std::abs(sliding_speed));
    }
  };
} // namespace shism

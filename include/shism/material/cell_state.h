#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace shism
{
  using dealii::SymmetricTensor;
  using dealii::Tensor;

  /**
   * The state of a body's cells, one entry per locally owned cell (a single
   * stress state per cell: one-point integration). Tensors are always 3x3:
   * in plane strain the zz row is the out-of-plane stress, in axisymmetry
   * the coordinates are (r, z, theta).
   */
  struct CellState
  {
    std::vector<double> mass;                     ///< kg (per radian x 2 pi)
    std::vector<double> volume;                   ///< current volume, m^3
    std::vector<double> density;                  ///< kg/m^3
    std::vector<double> specific_internal_energy; ///< J/kg
    std::vector<double> artificial_viscosity;     ///< q, Pa
    std::vector<double> wave_speed;               ///< m/s, for the CFL
    std::vector<SymmetricTensor<2, 3>> stress;    ///< Cauchy stress, Pa
    /// material volume over cell volume, for ALE bodies with void only
    /// (empty otherwise); density is then the material's, mass / (phi V)
    std::vector<double> volume_fraction;
    /// material history variables, n_history per cell (plastic strain, ...),
    /// allocated only for the models that need them
    unsigned int        n_history = 0;
    std::vector<double> history;

    double *
    history_of(const std::size_t c)
    {
      return history.data() + c * n_history;
    }

    void
    resize(const std::size_t n)
    {
      mass.assign(n, 0.);
      volume.assign(n, 0.);
      density.assign(n, 0.);
      specific_internal_energy.assign(n, 0.);
      artificial_viscosity.assign(n, 0.);
      wave_speed.assign(n, 0.);
      stress.assign(n, SymmetricTensor<2, 3>());
      history.assign(n * n_history, 0.);
    }

    std::size_t
    size() const
    {
      return mass.size();
    }
  };

  /**
   * What the Lagrangian step hands to a material: per cell the rate of
   * deformation D and the spin (axial vector of W = skew(grad v)) at the
   * middle of the step, and the step length.
   */
  struct StepKinematics
  {
    double                             dt   = 0.;
    double                             time = 0.; ///< at the end of the step
    std::vector<double>                midpoint_volume;
    std::vector<SymmetricTensor<2, 3>> rate_of_deformation;
    std::vector<Tensor<1, 3>>          spin;
    /// cells holding no material (void of an ALE body), which a material
    /// leaves untouched; empty when the body has no void
    std::vector<char> empty;

    bool
    is_empty(const std::size_t c) const
    {
      return !empty.empty() && empty[c];
    }

    void
    resize(const std::size_t n)
    {
      midpoint_volume.assign(n, 0.);
      rate_of_deformation.assign(n, SymmetricTensor<2, 3>());
      spin.assign(n, Tensor<1, 3>());
    }
  };
} // namespace shism

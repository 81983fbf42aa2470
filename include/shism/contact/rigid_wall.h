#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <shism/base/plugin_registry.h>

#include <memory>
#include <string>

namespace shism
{
  /**
   * A rigid analytic master surface with a prescribed motion: a plane, or
   * a circle in 2D (a cylinder in plane strain, a sphere in axisymmetry)
   * or a cylinder in 3D. Bodies stay on the outer side of it.
   */
  template <int dim>
  class RigidWall
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    RigidWall(dealii::ParameterHandler &prm, const ParameterContext &context);

    /// Signed distance of x from the wall at time t (> 0 outside) and the
    /// wall's outward unit normal at the closest point.
    double
    gap(const dealii::Point<dim> &x,
        double                    t,
        dealii::Tensor<1, dim> &  normal) const;

    /// The wall's mean velocity over [t, t + dt].
    dealii::Tensor<1, dim>
    mean_velocity(double t, double dt) const;

    std::string
    description() const;

  private:
    dealii::Tensor<1, dim>
    offset(double t) const;

    std::string            shape;
    dealii::Point<dim>     point;
    dealii::Tensor<1, dim> direction; ///< plane normal or cylinder axis (unit)
    double                 radius = 0.;
    std::unique_ptr<dealii::FunctionParser<1>> motion;
    std::string            motion_expression;
  };
} // namespace shism

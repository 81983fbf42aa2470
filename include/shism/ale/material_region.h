#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>

#include <shism/base/plugin_registry.h>

#include <array>
#include <memory>
#include <string>

namespace shism
{
  /**
   * Where an ALE body's material is at t = 0; the rest of its mesh is void.
   * A shape (a box, a ball, or a level set given as an expression: material
   * where it is negative) and the volume fraction of a Q1 cell by sub-cell
   * integration: the cell is split recursively in reference coordinates,
   * sub-cells whose corners and centre lie on one side count whole, and the
   * cut ones are split again down to `Subdivision depth` levels, where a
   * sub-cell counts by the side of its centre. Each sub-cell counts with its
   * exact Q1 volume (of revolution in axisymmetry), so a shape whose
   * boundary follows cell faces gets fractions exactly 0 or 1.
   */
  template <int dim>
  class MaterialRegion
  {
  public:
    static constexpr unsigned int n_vertices = 1u << dim;

    /// Entries of the current subsection ("Material region").
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const ParameterContext &context);

    /// Material in the box [lower, upper] (set by a scene module).
    void
    set_box(const dealii::Point<dim> &lower_corner, const dealii::Point<dim> &upper_corner)
    {
      shape = Shape::box;
      lower = lower_corner;
      upper = upper_corner;
    }

    /// No shape: the material fills the mesh and the body has no void.
    bool
    fills_everything() const
    {
      return shape == Shape::everywhere;
    }

    /// Negative inside the material, positive outside.
    double
    level_set(const dealii::Point<dim> &x) const;

    /// Material volume over cell volume of the cell with the (lexicographic)
    /// vertices x.
    double
    volume_fraction(const std::array<dealii::Point<dim>, n_vertices> &x,
                    bool axisymmetric) const;

    std::string
    description() const;

  private:
    enum class Shape
    {
      everywhere,
      box,
      ball,
      level_set
    };

    /// Material volume and volume of the sub-cell [lo, hi] (reference
    /// coordinates) of the cell x.
    std::array<double, 2>
    integrate(const std::array<dealii::Point<dim>, n_vertices> &x,
              const dealii::Point<dim> &                        lo,
              const dealii::Point<dim> &                        hi,
              unsigned int                                      depth,
              bool                                              axisymmetric) const;

    Shape              shape = Shape::everywhere;
    dealii::Point<dim> lower, upper, centre;
    double             radius = 0.;
    unsigned int       depth  = 5;
    std::string        expression;
    std::unique_ptr<dealii::FunctionParser<dim>> function;
  };
} // namespace shism

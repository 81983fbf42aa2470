#pragma once

#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria.h>

#include <shism/material/material_model.h>

#include <functional>
#include <string>

namespace shism
{
  /**
   * Builds a body's mesh: a deal.II GridGenerator function by name with its
   * argument string, or a Gmsh file; then global refinement and local
   * refinement where a function of position asks for more levels.
   */
  class MeshBuilder
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm, const ParameterContext &context);

    /// Build into `tria`; `extra_global_refinement` is added to the
    /// parameter's global refinement (refinement studies). `coarse_mesh`
    /// builds the coarse mesh of the generators 'shism penetrator' and
    /// 'shism target' (given by the scene's SHISM module).
    template <int dim>
    void
    build(dealii::parallel::distributed::Triangulation<dim> &tria,
          unsigned int extra_global_refinement,
          const std::function<void(dealii::Triangulation<dim> &)> &coarse_mesh = {}) const;

    std::string
    description() const;

  private:
    ParameterContext context;
    std::string      generator;
    std::string      arguments;
    std::string      mesh_file;
    unsigned int     global_refinement = 0;
    std::string      local_refinement;
  };
} // namespace shism

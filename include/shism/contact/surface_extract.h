#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/types.h>

#include <array>
#include <utility>
#include <vector>

namespace shism
{
  /**
   * One MPI rank's share of a body's boundary surface (a set of boundary
   * ids), in global dof numbers, for contact. A surface point is a linear
   * combination of nodes: a node itself, or the masters of a hanging node
   * (hanging-node constraints condensed in). Nodes are identified by the
   * global dof index of their x component.
   */
  template <int dim>
  struct SurfaceExtract
  {
    static constexpr unsigned int n_face_vertices = 1u << (dim - 1);

    using Combination =
      std::vector<std::pair<dealii::types::global_dof_index, double>>;

    /// A node owned by this rank: its dofs (local numbers) and the inverse
    /// lumped mass of each component (0 where a boundary condition sets the
    /// velocity: the node is then immovable in that direction).
    struct Node
    {
      dealii::types::global_dof_index id;
      dealii::Point<dim>              reference;
      std::array<double, dim>         inverse_mass;
      std::array<unsigned int, dim>   local_dofs;
    };

    /// A surface vertex owned by this rank.
    struct SurfacePoint
    {
      dealii::types::global_dof_index id; ///< x dof of the vertex
      Combination        nodes;
      dealii::Point<dim> reference;
    };

    /// A boundary face of an owned cell, its vertices ordered so that the
    /// normal (b - a) rotated clockwise (2D) or (x3 - x0) x (x2 - x1) (3D,
    /// lexicographic quad) points out of the body.
    struct Face
    {
      std::array<Combination, n_face_vertices>                     vertices;
      std::array<dealii::types::global_dof_index, n_face_vertices> vertex_ids;
      dealii::Point<dim> reference_centre;
    };

    std::vector<Node>         nodes;
    std::vector<SurfacePoint> points;
    std::vector<Face>         faces;
  };
} // namespace shism

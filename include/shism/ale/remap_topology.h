#pragma once

#include <deal.II/base/partitioner.h>
#include <deal.II/base/point.h>

#include <deal.II/dofs/dof_handler.h>

#include <array>
#include <vector>

namespace shism
{
  /**
   * What a cell-centred remap needs of a Q1 mesh, as flat arrays: each
   * cell's vertex dofs, each face once with the cells on its two sides, and
   * each cell's vertex neighbours (the stencil of the reconstruction and of
   * the limiter's bounds). A face between a coarse cell and a finer
   * neighbour appears once per fine sub-face (its swept volumes then add up
   * to the coarse face's, because hanging nodes sit on the coarse face).
   *
   * Built from a DoFHandler of FE_Q(1)^dim (the body's); dof numbers are
   * the local numbers of `partitioner`. Locally owned cells only, so far.
   */
  template <int dim>
  struct RemapTopology
  {
    static constexpr unsigned int n_vertices      = 1u << dim;
    static constexpr unsigned int n_face_vertices = 1u << (dim - 1);

    using VertexDofs = std::array<unsigned int, dim>;

    /// A face, its vertices ordered so that its normal points out of
    /// cells[0] (the order of SurfaceExtract: (b - a) rotated clockwise in
    /// 2D, (x3 - x0) x (x2 - x1) in 3D); cells[1] = -1 on the boundary.
    struct Face
    {
      int                                        cells[2];
      std::array<VertexDofs, n_face_vertices>    vertices;
      /// the mesh's boundary id of a boundary face
      dealii::types::boundary_id boundary_id = dealii::numbers::invalid_boundary_id;
    };

    std::vector<std::array<VertexDofs, n_vertices>> cell_dofs;
    std::vector<Face>                               faces;
    std::vector<std::vector<unsigned int>>          vertex_neighbours;
    /// by the local dof of a node's x component: on a boundary face?
    std::vector<char> boundary_node;

    /// Does cell c touch the boundary (at a vertex)?
    bool
    touches_boundary(const unsigned int c) const
    {
      for (const auto &v : cell_dofs[c])
        if (boundary_node[v[0]])
          return true;
      return false;
    }
    /// deal.II's active cell index of each cell
    std::vector<unsigned int> active_cell_index;

    static RemapTopology
    build(const dealii::DoFHandler<dim> &               dof_handler,
          const dealii::Utilities::MPI::Partitioner &partitioner);
  };
} // namespace shism

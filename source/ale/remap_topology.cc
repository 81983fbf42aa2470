#include <deal.II/fe/fe.h>

#include <deal.II/grid/grid_tools.h>

#include <shism/ale/remap_topology.h>
#include <shism/mesh/face_orientation.h>

#include <algorithm>
#include <map>
#include <set>

namespace shism
{
  using namespace dealii;

  template <int dim>
  RemapTopology<dim>
  RemapTopology<dim>::build(const DoFHandler<dim> &              dof_handler,
                            const Utilities::MPI::Partitioner &partitioner)
  {
    RemapTopology<dim>                   t;
    const auto &                         fe = dof_handler.get_fe();
    std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
    std::map<unsigned int, unsigned int> index_of; // active cell index -> cell
    auto vertex_dofs = [&](const unsigned int v) {
      VertexDofs d;
      for (unsigned int c = 0; c < dim; ++c)
        d[c] = partitioner.global_to_local(dofs[fe.component_to_system_index(c, v)]);
      return d;
    };
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          std::array<VertexDofs, n_vertices> cd;
          for (unsigned int v = 0; v < n_vertices; ++v)
            cd[v] = vertex_dofs(v);
          index_of[cell->active_cell_index()] = t.cell_dofs.size();
          t.cell_dofs.push_back(cd);
          t.active_cell_index.push_back(cell->active_cell_index());
        }

    for (const auto &cell : dof_handler.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        cell->get_dof_indices(dofs);
        const int c = index_of.at(cell->active_cell_index());
        for (const unsigned int f : cell->face_indices())
          {
            int other = -1;
            if (!cell->at_boundary(f))
              {
                // each face once: from the finer side, or from the cell of
                // lower index between equals
                if (cell->face(f)->has_children())
                  continue;
                const auto neighbour = cell->neighbor(f);
                if (!neighbour->is_active() || !neighbour->is_locally_owned())
                  continue;
                other = index_of.at(neighbour->active_cell_index());
                if (!cell->neighbor_is_coarser(f) &&
                    neighbour->active_cell_index() < cell->active_cell_index())
                  continue;
              }
            Face face;
            face.cells[0] = c;
            face.cells[1] = other;
            if (other < 0)
              face.boundary_id = cell->face(f)->boundary_id();
            for (unsigned int k = 0; k < n_face_vertices; ++k)
              face.vertices[k] =
                vertex_dofs(GeometryInfo<dim>::face_to_cell_vertices(f, k));
            // outward of cell c in the reference configuration
            if (face_points_inward(cell, f))
              std::swap(face.vertices[1], face.vertices[face_swap_vertex<dim>]);
            t.faces.push_back(face);
          }
      }

    // vertex neighbours: the cells sharing a vertex, through the dofs of
    // component 0 (a hanging vertex links the cells around it as well)
    std::map<unsigned int, std::vector<unsigned int>> cells_at;
    for (unsigned int c = 0; c < t.cell_dofs.size(); ++c)
      for (const auto &v : t.cell_dofs[c])
        cells_at[v[0]].push_back(c);
    t.vertex_neighbours.resize(t.cell_dofs.size());
    for (unsigned int c = 0; c < t.cell_dofs.size(); ++c)
      {
        std::set<unsigned int> around;
        for (const auto &v : t.cell_dofs[c])
          for (const unsigned int n : cells_at[v[0]])
            if (n != c)
              around.insert(n);
        t.vertex_neighbours[c].assign(around.begin(), around.end());
      }
    t.boundary_node.assign(partitioner.locally_owned_size() + partitioner.n_ghost_indices(), 0);
    for (const auto &face : t.faces)
      if (face.cells[1] < 0)
        for (const auto &v : face.vertices)
          t.boundary_node[v[0]] = 1;
    return t;
  }

  template struct RemapTopology<2>;
  template struct RemapTopology<3>;
} // namespace shism

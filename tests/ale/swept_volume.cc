// Swept volumes of faces (include/shism/ale/region_moments.h) against the Q1
// cell volumes (include/shism/lagrange/q1_geometry.h). On patches of
// randomly perturbed cells (4 x 4 in 2D, 3 x 3 x 3 in 3D) moved by a random
// and by a smooth displacement, every cell's volume change equals the signed
// sum of its faces' swept volumes to round-off (the geometric conservation
// law), in 2D plane, 2D axisymmetric and 3D; a translation sweeps no net
// volume, and a uniform expansion x -> 1.1 x of one cell sweeps its exact
// volume change.

#include <shism/ale/region_moments.h>
#include <shism/lagrange/q1_geometry.h>

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include "../unit_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <random>
#include <string>
#include <vector>

using namespace dealii;
using namespace shism;

namespace
{
  constexpr double relative_tolerance = 1e-13;

  template <int dim>
  using Positions = std::vector<Point<dim>>; // by vertex index

  template <int dim>
  using FaceVertices =
    std::array<unsigned int, GeometryInfo<dim>::vertices_per_face>;

  /**
   * A structured patch of cells on the unit square (plane, or axisymmetric
   * with x = r, y = z) or the unit cube, its vertices perturbed at random by
   * up to 10 % of the cell size in each direction (the nodes on the axis
   * r = 0 stay on it). Every face is stored once, its vertices ordered so
   * that its normal points out of the first cell that reaches it in the
   * reference configuration.
   */
  template <int dim>
  struct Patch
  {
    bool                           axisymmetric;
    double                         cell_size;
    Triangulation<dim>             triangulation;
    Positions<dim>                 reference;
    std::vector<FaceVertices<dim>> faces; // by face index
  };

  template <int dim>
  bool
  on_axis(const Patch<dim> &patch, const unsigned int vertex)
  {
    return patch.axisymmetric && patch.reference[vertex][0] == 0.;
  }

  /// The face normal of the header's convention, at the positions x.
  template <int dim>
  Tensor<1, dim>
  face_normal(const FaceVertices<dim> &face, const Positions<dim> &x)
  {
    Tensor<1, dim> n;
    if constexpr (dim == 2)
      {
        const Point<dim> &a = x[face[0]], &b = x[face[1]];
        n[0] = b[1] - a[1];
        n[1] = a[0] - b[0];
      }
    else
      n = cross_product_3d(x[face[3]] - x[face[0]], x[face[2]] - x[face[1]]);
    return n;
  }

  /// Whether the face's normal points out of the cell, i.e. has a positive
  /// component along the direction from the cell centre to the face centre,
  /// at the positions x.
  template <int dim>
  bool
  points_out_of(const FaceVertices<dim>                                 &face,
                const typename Triangulation<dim>::active_cell_iterator &cell,
                const Positions<dim>                                    &x)
  {
    Point<dim> cell_centre, face_centre;
    for (const unsigned int v : GeometryInfo<dim>::vertex_indices())
      cell_centre += x[cell->vertex_index(v)] / GeometryInfo<dim>::vertices_per_cell;
    for (const unsigned int k : face)
      face_centre += x[k] / GeometryInfo<dim>::vertices_per_face;
    return face_normal(face, x) * (face_centre - cell_centre) > 0.;
  }

  template <int dim>
  Patch<dim>
  make_patch(const bool axisymmetric, std::mt19937 &random)
  {
    const unsigned int cells_per_direction = dim == 2 ? 4 : 3;
    Patch<dim>         patch;
    patch.axisymmetric = axisymmetric;
    patch.cell_size    = 1. / cells_per_direction;
    GridGenerator::subdivided_hyper_cube(patch.triangulation, cells_per_direction);
    patch.reference = patch.triangulation.get_vertices();
    std::uniform_real_distribution<double> perturbation(-0.1 * patch.cell_size,
                                                        0.1 * patch.cell_size);
    for (unsigned int i = 0; i < patch.reference.size(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        if (d != 0 || !on_axis(patch, i))
          patch.reference[i][d] += perturbation(random);

    patch.faces.resize(patch.triangulation.n_raw_faces());
    std::vector<bool> stored(patch.faces.size(), false);
    for (const auto &cell : patch.triangulation.active_cell_iterators())
      for (const unsigned int f : GeometryInfo<dim>::face_indices())
        {
          const unsigned int index = cell->face_index(f);
          if (stored[index])
            continue;
          FaceVertices<dim> &face = patch.faces[index];
          for (unsigned int k = 0; k < face.size(); ++k)
            face[k] =
              cell->vertex_index(GeometryInfo<dim>::face_to_cell_vertices(f, k));
          if (!points_out_of(face, cell, patch.reference))
            std::swap(face[1], face[dim == 2 ? 0 : 2]);
          stored[index] = true;
        }
    return patch;
  }

  template <int dim>
  double
  swept_volume(const Patch<dim>        &patch,
               const FaceVertices<dim> &face,
               const Positions<dim>    &moved)
  {
    if constexpr (dim == 2)
      {
        const Point<2> region[4] = {patch.reference[face[0]], moved[face[0]],
                                    moved[face[1]], patch.reference[face[1]]};
        return polygon_moments(region, patch.axisymmetric).volume;
      }
    else
      {
        Point<3> region[8];
        for (unsigned int k = 0; k < 4; ++k)
          {
            region[k]     = patch.reference[face[k]];
            region[k + 4] = moved[face[k]];
          }
        return hexahedron_moments(region).volume;
      }
  }

  template <int dim>
  CellGeometry<dim>
  cell_geometry(const Patch<dim>                                        &patch,
                const typename Triangulation<dim>::active_cell_iterator &cell,
                const Positions<dim>                                    &x)
  {
    double vertices[GeometryInfo<dim>::vertices_per_cell][dim];
    for (const unsigned int v : GeometryInfo<dim>::vertex_indices())
      for (unsigned int d = 0; d < dim; ++d)
        vertices[v][d] = x[cell->vertex_index(v)][d];
    CellGeometry<dim> g;
    if constexpr (dim == 2)
      {
        if (patch.axisymmetric)
          compute_axisymmetric_geometry(vertices, g);
        else
          compute_plane_geometry(vertices, g);
      }
    else
      compute_hexahedron_geometry(vertices, g);
    return g;
  }

  /// One cell's volumes before and after the move and the signed sum of
  /// its faces' swept volumes.
  struct CellBalance
  {
    double old_volume;
    double new_volume;
    double swept_sum;
    double new_min_corner_jacobian;
  };

  /// The balance of every cell (by active cell index), every face's swept
  /// volume computed once and taken with s_f = +1 in the cell its stored
  /// orientation points out of, -1 in the other.
  template <int dim>
  std::vector<CellBalance>
  balances(const Patch<dim> &patch, const Positions<dim> &moved)
  {
    std::vector<double> swept(patch.faces.size());
    for (unsigned int i = 0; i < swept.size(); ++i)
      swept[i] = swept_volume(patch, patch.faces[i], moved);

    std::vector<CellBalance> result(patch.triangulation.n_active_cells());
    for (const auto &cell : patch.triangulation.active_cell_iterators())
      {
        const CellGeometry<dim> old_geometry =
          cell_geometry(patch, cell, patch.reference);
        const CellGeometry<dim> new_geometry = cell_geometry(patch, cell, moved);
        CellBalance            &b = result[cell->active_cell_index()];
        b.old_volume              = old_geometry.volume;
        b.new_volume              = new_geometry.volume;
        b.new_min_corner_jacobian = new_geometry.min_corner_jacobian;
        b.swept_sum               = 0.;
        for (const unsigned int f : GeometryInfo<dim>::face_indices())
          {
            const unsigned int index = cell->face_index(f);
            const double       s =
              points_out_of(patch.faces[index], cell, patch.reference) ? 1. : -1.;
            b.swept_sum += s * swept[index];
          }
      }
    return result;
  }

  /// The geometric conservation law on every cell of the moved patch.
  template <int dim>
  void
  check_conservation(const std::string    &name,
                     const Patch<dim>     &patch,
                     const Positions<dim> &moved)
  {
    double largest_residual = 0., smallest_jacobian = 1e300;
    for (const CellBalance &b : balances(patch, moved))
      {
        largest_residual =
          std::max(largest_residual,
                   std::abs(b.new_volume - b.old_volume - b.swept_sum) / b.old_volume);
        smallest_jacobian = std::min(smallest_jacobian, b.new_min_corner_jacobian);
      }
    unit_check::expect(smallest_jacobian > 0., name + ": no moved cell inverted");
    unit_check::check(name + ": largest |V_new - V_old - sum_f s_f swept_f| / V_old",
                      largest_residual, 0., relative_tolerance);
  }

  /// Every vertex moved by 10-20 % of the cell size in a random direction
  /// (on the axis, along it).
  template <int dim>
  Positions<dim>
  randomly_moved(const Patch<dim> &patch, std::mt19937 &random)
  {
    std::normal_distribution<double>       component;
    std::uniform_real_distribution<double> length(0.1 * patch.cell_size,
                                                  0.2 * patch.cell_size);
    Positions<dim> moved = patch.reference;
    for (unsigned int i = 0; i < moved.size(); ++i)
      {
        Tensor<1, dim> direction;
        for (unsigned int d = 0; d < dim; ++d)
          direction[d] = component(random);
        if (on_axis(patch, i))
          direction[0] = 0.;
        moved[i] += length(random) / direction.norm() * direction;
      }
    return moved;
  }

  /// A smooth displacement of amplitude 0.2 (2D) or 0.15 (3D) that keeps
  /// the nodes at r = 0 on the axis.
  template <int dim>
  Positions<dim>
  smoothly_moved(const Patch<dim> &patch)
  {
    Positions<dim> moved = patch.reference;
    for (Point<dim> &x : moved)
      {
        const Point<dim> p = x;
        if constexpr (dim == 2)
          {
            x[0] += 0.2 * std::sin(M_PI * p[0]) * std::cos(M_PI * p[1]);
            x[1] -= 0.2 * std::cos(M_PI * p[0]) * std::sin(M_PI * p[1]);
          }
        else
          for (unsigned int d = 0; d < 3; ++d)
            x[d] += 0.15 * std::sin(M_PI * p[d]) * std::cos(M_PI * p[(d + 1) % 3]) *
                    std::cos(M_PI * p[(d + 2) % 3]);
      }
    return moved;
  }

  template <int dim>
  void
  check_geometry(const std::string &name,
                 const bool         axisymmetric,
                 std::mt19937      &random)
  {
    const Patch<dim> patch = make_patch<dim>(axisymmetric, random);
    check_conservation(name + ", random displacement", patch,
                       randomly_moved(patch, random));
    check_conservation(name + ", smooth displacement", patch, smoothly_moved(patch));

    // a translation (along the axis in axisymmetry) sweeps no net volume
    {
      Tensor<1, dim> shift;
      for (unsigned int d = 0; d < dim; ++d)
        shift[d] = (0.3 - 0.15 * d) * patch.cell_size;
      if (axisymmetric)
        shift[0] = 0.;
      Positions<dim> moved = patch.reference;
      for (Point<dim> &x : moved)
        x += shift;
      double total_swept = 0., total_volume = 0.;
      for (const CellBalance &b : balances(patch, moved))
        {
          total_swept += b.swept_sum;
          total_volume += b.old_volume;
        }
      check_conservation(name + ", translation", patch, moved);
      unit_check::check(name + ", translation: |sum over cells and faces| / patch volume",
                        std::abs(total_swept) / total_volume, 0., relative_tolerance);
    }

    // one cell (one off the corner) scaled by 1.1 about the origin: the
    // volume grows by 1.1^2 - 1 = 0.21 (plane) or 1.1^3 - 1 = 0.331
    {
      const auto cell = std::next(patch.triangulation.begin_active(), dim == 2 ? 5 : 4);
      Positions<dim> moved = patch.reference;
      for (const unsigned int v : GeometryInfo<dim>::vertex_indices())
        moved[cell->vertex_index(v)] = 1.1 * patch.reference[cell->vertex_index(v)];
      const CellBalance b = balances(patch, moved)[cell->active_cell_index()];
      unit_check::check(name + ", one cell scaled by 1.1: sum_f s_f swept_f / V_old",
                        b.swept_sum / b.old_volume,
                        dim == 2 && !axisymmetric ? 0.21 : 0.331,
                        relative_tolerance);
    }
  }
} // namespace

int
main()
{
  std::mt19937 random(20240917);
  check_geometry<2>("plane", false, random);
  check_geometry<2>("axisymmetric", true, random);
  check_geometry<3>("3D", false, random);
  return unit_check::exit_status();
}

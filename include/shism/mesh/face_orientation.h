#pragma once

#include <deal.II/base/geometry_info.h>
#include <deal.II/base/tensor.h>

namespace shism
{
  /// Does face f of `cell`, its vertices in deal.II's face order, have a
  /// normal pointing into the cell? The normal of a 2D face a -> b is
  /// (b - a) rotated clockwise, that of a 3D face (x3 - x0) x (x2 - x1);
  /// swapping vertices 0 and 1 (2D) or 1 and 2 (3D) turns it outward.
  /// Contact surfaces and remap faces both use this orientation.
  template <class CellIterator>
  bool
  face_points_inward(const CellIterator &cell, const unsigned int f)
  {
    constexpr int dim = CellIterator::AccessorType::dimension;
    const auto    x   = [&](const unsigned int k) {
      return cell->vertex(dealii::GeometryInfo<dim>::face_to_cell_vertices(f, k));
    };
    dealii::Tensor<1, dim> n;
    if constexpr (dim == 2)
      {
        n[0] = x(1)[1] - x(0)[1];
        n[1] = x(0)[0] - x(1)[0];
      }
    else
      n = dealii::cross_product_3d(x(3) - x(0), x(2) - x(1));
    return n * (cell->face(f)->center() - cell->center()) < 0.;
  }

  /// The vertex pair whose swap turns a face's normal over.
  template <int dim>
  constexpr unsigned int face_swap_vertex = dim == 2 ? 0 : 2;
} // namespace shism

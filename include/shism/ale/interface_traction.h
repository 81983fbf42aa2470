#pragma once

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

namespace shism
{
  /**
   * The stress of a mixed cell's material with a traction-free interface:
   * P s P with P = I - n n, n the unit normal of the interface between the
   * material and the void in the plane of the mesh (ALE/Mixed-cell stress =
   * traction-free interface). The interface is a free surface: void pushes
   * on nothing, so s n = 0 there. The mixture stress phi s lets a cell whose
   * material has moved away from a surface (the void between the two)
   * press on that surface with the stress its material brought along; the
   * projection takes out the normal and shear tractions on the interface's
   * plane and keeps the stress along it. The out-of-plane components (the
   * hoop stress of an axisymmetric mesh, s_zz in 3D along a 2D normal) are
   * those of the tangent plane and are kept.
   */
  template <int dim>
  inline dealii::SymmetricTensor<2, 3>
  traction_free_stress(const dealii::SymmetricTensor<2, 3> &s, const dealii::Tensor<1, dim> &n)
  {
    // P s P = s - n (s n)^T - (s n) n^T + (n . s n) n n^T, with n in the
    // first dim components
    double sn[3] = {0., 0., 0.};
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = 0; j < dim; ++j)
        sn[i] += s[i][j] * n[j];
    double nsn = 0.;
    for (unsigned int j = 0; j < dim; ++j)
      nsn += n[j] * sn[j];
    dealii::SymmetricTensor<2, 3> r = s;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        {
          const double ni = i < dim ? n[i] : 0., nj = j < dim ? n[j] : 0.;
          r[i][j] += -ni * sn[j] - sn[i] * nj + nsn * ni * nj;
        }
    return r;
  }

  /**
   * The share w = min(1, (1 - phi) / blend) of the traction on a mixed
   * cell's interface that is taken out (1 where blend <= 0): what
   * interface_stress() exerts, and what the layered closure leaves the
   * void to take of the normal strain.
   */
  inline double
  traction_free_share(const double phi, const double blend)
  {
    return blend > 0. && 1. - phi < blend ? (1. - phi) / blend : 1.;
  }

  /**
   * The traction-free stress phased in over the last `blend` of void: the
   * share w = min(1, (1 - phi) / blend) of the traction on the interface
   * is taken out, s + w (P s P - s), so that a cell whose last void closes
   * takes up its normal stress gradually rather than at once (blend = 0:
   * all of it at any void, traction_free_stress()). LagrangianBody passes
   * ALE/Traction-free gap over the cell's size: a void layer thinner than
   * the gap is taken as partly closed.
   */
  template <int dim>
  inline dealii::SymmetricTensor<2, 3>
  interface_stress(const dealii::SymmetricTensor<2, 3> &s,
                   const dealii::Tensor<1, dim> &       n,
                   const double                         phi,
                   const double                         blend)
  {
    const dealii::SymmetricTensor<2, 3> free = traction_free_stress<dim>(s, n);
    const double                        w    = traction_free_share(phi, blend);
    if (w == 1.)
      return free;
    return s + w * (free - s);
  }
} // namespace shism

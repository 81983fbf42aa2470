#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <cmath>

namespace shism
{
  /// The volume of a region and its first moment (the integral of x), so
  /// that centroid = moment / volume and the integral of a linear field
  /// a + g . x is a volume + g . moment, exactly.
  template <int dim>
  struct RegionMoments
  {
    double                 volume = 0.;
    dealii::Tensor<1, dim> moment;

    RegionMoments &
    operator+=(const RegionMoments &other)
    {
      volume += other.volume;
      moment += other.moment;
      return *this;
    }
  };

  /**
   * Moments of the polygon p[0], ..., p[n-1] (counter-clockwise positive;
   * signed, so a self-intersecting swept quadrilateral counts each part
   * with its winding number), by the shoelace formulas of the area and its
   * moments. Planar: area and the area moments. Axisymmetric (x = r,
   * y = z): the volume of revolution 2 pi int r dA and its moments
   * 2 pi int r (r, z) dA.
   */
  template <unsigned int n>
  RegionMoments<2>
  polygon_moments(const dealii::Point<2> (&p)[n], const bool axisymmetric)
  {
    double a = 0., sx = 0., sy = 0., sxx = 0., sxy = 0.;
    for (unsigned int i = 0; i < n; ++i)
      {
        const auto & p0 = p[i];
        const auto & p1 = p[(i + 1) % n];
        const double c  = p0[0] * p1[1] - p1[0] * p0[1];
        a += c;
        sx += c * (p0[0] + p1[0]);
        sy += c * (p0[1] + p1[1]);
        sxx += c * (p0[0] * p0[0] + p0[0] * p1[0] + p1[0] * p1[0]);
        sxy += c * (p0[0] * p1[1] + 2. * p0[0] * p0[1] + 2. * p1[0] * p1[1] +
                    p1[0] * p0[1]);
      }
    RegionMoments<2> m;
    if (!axisymmetric)
      {
        m.volume    = a / 2.;
        m.moment[0] = sx / 6.;
        m.moment[1] = sy / 6.;
      }
    else
      {
        m.volume    = 2. * M_PI * sx / 6.;
        m.moment[0] = 2. * M_PI * sxx / 12.;
        m.moment[1] = 2. * M_PI * sxy / 24.;
      }
    return m;
  }

  /// Moments of the trilinear hexahedron with lexicographic vertices x[8]:
  /// 2 x 2 x 2 Gauss points integrate det J and x det J exactly (both are
  /// of degree <= 3 in each reference coordinate).
  inline RegionMoments<3>
  hexahedron_moments(const dealii::Point<3> (&x)[8])
  {
    RegionMoments<3> m;
    const double     g[2] = {0.5 - 0.5 / std::sqrt(3.), 0.5 + 0.5 / std::sqrt(3.)};
    for (const double xi : g)
      for (const double eta : g)
        for (const double zeta : g)
          {
            const double s[3] = {xi, eta, zeta};
            dealii::Tensor<2, 3> J;
            dealii::Point<3>     p;
            for (unsigned int v = 0; v < 8; ++v)
              {
                double N = 1., dN[3];
                for (unsigned int d = 0; d < 3; ++d)
                  N *= (v >> d & 1) ? s[d] : 1. - s[d];
                for (unsigned int d = 0; d < 3; ++d)
                  {
                    dN[d] = 1.;
                    for (unsigned int e = 0; e < 3; ++e)
                      dN[d] *= e == d ? ((v >> e & 1) ? 1. : -1.) :
                                        ((v >> e & 1) ? s[e] : 1. - s[e]);
                  }
                for (unsigned int i = 0; i < 3; ++i)
                  {
                    p[i] += N * x[v][i];
                    for (unsigned int j = 0; j < 3; ++j)
                      J[i][j] += x[v][i] * dN[j];
                  }
              }
            const double w = determinant(J) / 8.;
            m.volume += w;
            for (unsigned int i = 0; i < 3; ++i)
              m.moment[i] += w * p[i];
          }
    return m;
  }
} // namespace shism

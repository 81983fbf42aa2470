#include <shism/ale/cell_remap.h>

#include <algorithm>
#include <cmath>

namespace shism
{
  using namespace dealii;

  namespace
  {
    template <int dim>
    Point<dim>
    point_of(const double *x, const std::array<unsigned int, dim> &dofs)
    {
      Point<dim> p;
      for (unsigned int d = 0; d < dim; ++d)
        p[d] = x[dofs[d]];
      return p;
    }
  } // namespace

  template <int dim>
  CellRemap<dim>::CellRemap(const RemapTopology<dim> &topology_, const bool axisymmetric_)
    : topology(topology_)
    , axisymmetric(axisymmetric_)
  {}

  template <int dim>
  void
  CellRemap<dim>::set_motion(const double *x_old, const double *x_new)
  {
    const unsigned int n_cells = topology.cell_dofs.size();
    cell_old.resize(n_cells);
    cell_new.resize(n_cells);
    cell_vertices.resize(n_cells);
    auto at = [](const double *x, const std::array<unsigned int, dim> &dofs) {
      return point_of<dim>(x, dofs);
    };
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const auto &v = topology.cell_dofs[c];
        for (unsigned int k = 0; k < (1u << dim); ++k)
          cell_vertices[c][k] = at(x_old, v[k]);
        if constexpr (dim == 2)
          {
            // lexicographic vertices 0, 1, 3, 2 run counter-clockwise
            const Point<2> p_old[4] = {at(x_old, v[0]), at(x_old, v[1]),
                                       at(x_old, v[3]), at(x_old, v[2])};
            const Point<2> p_new[4] = {at(x_new, v[0]), at(x_new, v[1]),
                                       at(x_new, v[3]), at(x_new, v[2])};
            cell_old[c] = polygon_moments(p_old, axisymmetric);
            cell_new[c] = polygon_moments(p_new, axisymmetric);
          }
        else
          {
            Point<3> p_old[8], p_new[8];
            for (unsigned int k = 0; k < 8; ++k)
              {
                p_old[k] = at(x_old, v[k]);
                p_new[k] = at(x_new, v[k]);
              }
            cell_old[c] = hexahedron_moments(p_old);
            cell_new[c] = hexahedron_moments(p_new);
          }
      }
    // the least-squares matrices of the gradients (geometry only)
    least_squares_inverse.assign(n_cells, Tensor<2, dim>());
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const Point<dim> xc(cell_old[c].moment / cell_old[c].volume);
        Tensor<2, dim>   A;
        for (const unsigned int n : topology.vertex_neighbours[c])
          {
            const Tensor<1, dim> d = cell_old[n].moment / cell_old[n].volume - xc;
            A += outer_product(d, d);
          }
        // too few neighbours for a fit: no gradient (first order)
        if (std::abs(determinant(A)) > 1e-30 * std::pow(trace(A), dim))
          least_squares_inverse[c] = invert(A);
      }
    // the swept region of each face, positive when the face moves along
    // its normal (out of cells[0]: cells[0] grows)
    swept.resize(topology.faces.size());
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const auto &v = topology.faces[f].vertices;
        if constexpr (dim == 2)
          {
            const Point<2> p[4] = {at(x_old, v[0]), at(x_new, v[0]),
                                   at(x_new, v[1]), at(x_old, v[1])};
            swept[f] = polygon_moments(p, axisymmetric);
          }
        else
          {
            Point<3> p[8];
            for (unsigned int k = 0; k < 4; ++k)
              {
                p[k]     = at(x_old, v[k]);
                p[k + 4] = at(x_new, v[k]);
              }
            swept[f] = hexahedron_moments(p);
          }
      }
  }

  template <int dim>
  double
  CellRemap<dim>::geometric_conservation_residual() const
  {
    std::vector<double> change(cell_old.size(), 0.);
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const auto &face = topology.faces[f];
        change[face.cells[0]] += swept[f].volume;
        if (face.cells[1] >= 0)
          change[face.cells[1]] -= swept[f].volume;
      }
    double residual = 0.;
    for (unsigned int c = 0; c < cell_old.size(); ++c)
      residual = std::max(residual,
                          std::abs(cell_new[c].volume - cell_old[c].volume - change[c]) /
                            cell_old[c].volume);
    return residual;
  }

  template <int dim>
  std::vector<Tensor<1, dim>>
  CellRemap<dim>::gradients(const std::vector<double> &u, const bool limited) const
  {
    const unsigned int          n_cells = cell_old.size();
    std::vector<Tensor<1, dim>> grad(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        // least squares over the vertex neighbours: exact for linear fields
        const Point<dim> xc(cell_old[c].moment / cell_old[c].volume);
        Tensor<1, dim>   b;
        for (const unsigned int n : topology.vertex_neighbours[c])
          b += (u[n] - u[c]) * (cell_old[n].moment / cell_old[n].volume - xc);
        grad[c] = least_squares_inverse[c] * b;
      }
    if (!limited)
      return grad;
    // Barth-Jespersen: the reconstruction at the cell's vertices stays
    // within the range of the cell and its vertex neighbours, so neither
    // the fluxes nor what remains of the cell make new extrema. A linear
    // field keeps its gradient wherever its vertex values lie within that
    // range, which fails at cells touching the boundary (a one-sided
    // range); widening the range there to the neighbours' extrapolations
    // made undershoots in the cyclic tests, so boundedness is kept instead.
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const Point<dim> xc(cell_old[c].moment / cell_old[c].volume);
        double           lo = u[c], hi = u[c];
        for (const unsigned int n : topology.vertex_neighbours[c])
          {
            lo = std::min(lo, u[n]);
            hi = std::max(hi, u[n]);
          }
        double phi = 1.;
        for (const Point<dim> &x : cell_vertices[c])
          {
            const double delta = grad[c] * (x - xc);
            if (delta > 0.)
              phi = std::min(phi, (hi - u[c]) / delta);
            else if (delta < 0.)
              phi = std::min(phi, (lo - u[c]) / delta);
          }
        grad[c] *= std::max(phi, 0.);
      }
    return grad;
  }

  template <int dim>
  std::vector<double>
  CellRemap<dim>::face_fluxes(const std::vector<double> &u,
                              const Reconstruction       reconstruction) const
  {
    const unsigned int n_cells = cell_old.size();
    const auto         grad =
      reconstruction == Reconstruction::first_order ?
        std::vector<Tensor<1, dim>>(n_cells) :
        gradients(u, reconstruction == Reconstruction::limited_linear);
    std::vector<double> flux(topology.faces.size(), 0.);
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const int donor = this->donor(f);
        if (donor < 0)
          continue; // nothing flows in from outside
        // the integral of the donor's linear reconstruction over the swept
        // region: u V + grad . (M - x_c V), exact for linear fields
        const auto &         s  = swept[f];
        const Tensor<1, dim> xc = cell_old[donor].moment / cell_old[donor].volume;
        flux[f] = u[donor] * s.volume + grad[donor] * (s.moment - s.volume * xc);
      }
    return flux;
  }

  template <int dim>
  void
  CellRemap<dim>::remap_density(const std::vector<double> &u,
                                std::vector<double> &      u_new,
                                const Reconstruction       reconstruction) const
  {
    std::vector<double> amount, amount_new;
    transport(u, reconstruction, amount, amount_new);
    u_new.resize(amount.size());
    for (unsigned int c = 0; c < amount.size(); ++c)
      u_new[c] = amount_new[c] / cell_new[c].volume;
  }

  template <int dim>
  void
  CellRemap<dim>::remap_mass(const std::vector<double> &density,
                             std::vector<double> &      density_new,
                             const Reconstruction       reconstruction)
  {
    mass_flux = transport(density, reconstruction, mass_old, mass_new);
    density_new.resize(mass_old.size());
    for (unsigned int c = 0; c < mass_old.size(); ++c)
      density_new[c] = mass_new[c] / cell_new[c].volume;
  }

  template <int dim>
  std::vector<double>
  CellRemap<dim>::transport(const std::vector<double> &u,
                            const Reconstruction       reconstruction,
                            std::vector<double> &      amount_old,
                            std::vector<double> &      amount_new) const
  {
    const unsigned int n_cells = cell_old.size();
    auto               flux    = face_fluxes(u, reconstruction);
    amount_old.resize(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      amount_old[c] = u[c] * cell_old[c].volume;
    amount_new   = amount_old;
    last_outflow = 0.;
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const auto &face = topology.faces[f];
        amount_new[face.cells[0]] += flux[f];
        if (face.cells[1] >= 0)
          amount_new[face.cells[1]] -= flux[f];
        else
          last_outflow -= flux[f];
      }
    return flux;
  }

  template <int dim>
  void
  CellRemap<dim>::remap_specific(const std::vector<double> &q,
                                 std::vector<double> &      q_new,
                                 const Reconstruction       reconstruction) const
  {
    const unsigned int n_cells = cell_old.size();
    const auto         grad =
      reconstruction == Reconstruction::first_order ?
        std::vector<Tensor<1, dim>>(n_cells) :
        gradients(q, reconstruction == Reconstruction::limited_linear);
    std::vector<double> amount(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      amount[c] = mass_old[c] * q[c];
    last_outflow = 0.;
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const int donor = this->donor(f);
        if (donor < 0)
          continue;
        // the mass flux carries q reconstructed at the swept region's
        // centroid: a uniform q stays uniform whatever the density does
        const auto &s  = swept[f];
        double      qf = q[donor];
        if (std::abs(s.volume) > 1e-14 * cell_old[donor].volume)
          qf += grad[donor] * (s.moment / s.volume -
                               cell_old[donor].moment / cell_old[donor].volume);
        const auto &face = topology.faces[f];
        amount[face.cells[0]] += mass_flux[f] * qf;
        if (face.cells[1] >= 0)
          amount[face.cells[1]] -= mass_flux[f] * qf;
        else
          last_outflow -= mass_flux[f] * qf;
      }
    q_new.resize(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      q_new[c] = mass_new[c] > 0. ? amount[c] / mass_new[c] : q[c];
  }

  template class CellRemap<2>;
  template class CellRemap<3>;
} // namespace shism

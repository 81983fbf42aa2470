#include <shism/ale/cell_remap.h>

#include <algorithm>
#include <cmath>
#include <numeric>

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
    , every_face(topology.faces.size())
  {
    std::iota(every_face.begin(), every_face.end(), 0u);
    neighbour_start.push_back(0);
    for (const auto &around : topology.vertex_neighbours)
      {
        neighbour.insert(neighbour.end(), around.begin(), around.end());
        neighbour_start.push_back(neighbour.size());
      }
  }

  template <int dim>
  void
  CellRemap<dim>::set_motion(const double *x_old, const double *x_new)
  {
    reached_cells.resize(topology.cell_dofs.size());
    std::iota(reached_cells.begin(), reached_cells.end(), 0u);
    reached_faces = every_face;
    whole_mesh    = true;
    set_geometry(x_old, x_new);
  }

  template <int dim>
  void
  CellRemap<dim>::set_motion(const double *             x_old,
                             const double *             x_new,
                             const std::vector<double> &phi)
  {
    // the cells and faces left out have zero moments: clear the last
    // motion's
    const unsigned int n_cells = topology.cell_dofs.size();
    if (whole_mesh)
      {
        cell_old.assign(n_cells, RegionMoments<dim>());
        cell_new.assign(n_cells, RegionMoments<dim>());
        swept.assign(topology.faces.size(), RegionMoments<dim>());
      }
    else
      {
        for (const unsigned int c : reached_cells)
          cell_old[c] = cell_new[c] = RegionMoments<dim>();
        for (const unsigned int f : reached_faces)
          swept[f] = RegionMoments<dim>();
      }
    whole_mesh = false;
    // Material reaches the face neighbours of its cells in one remap (the
    // faces move less than a cell), and the fits read the neighbours'
    // centroids: hence one layer of vertex neighbours around the material,
    // and the faces of those cells. (A speck looks among its vertex
    // neighbours, up to two layers out, for the one holding the most
    // material; the second layer holds none, so it need not be set up.)
    std::vector<char> reached(n_cells, 0);
    for (unsigned int c = 0; c < n_cells; ++c)
      if (phi[c] > 0.)
        {
          reached[c] = 1;
          for (unsigned int j = neighbour_start[c]; j < neighbour_start[c + 1]; ++j)
            reached[neighbour[j]] = 1;
        }
    // (in ascending order, as the whole mesh's loops run: the specks are
    // handed on in that order)
    reached_cells.clear();
    for (unsigned int c = 0; c < n_cells; ++c)
      if (reached[c])
        reached_cells.push_back(c);
    reached_faces.clear();
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const int *cells = topology.faces[f].cells;
        if (reached[cells[0]] || (cells[1] >= 0 && reached[cells[1]]))
          reached_faces.push_back(f);
      }
    set_geometry(x_old, x_new);
  }

  template <int dim>
  void
  CellRemap<dim>::set_geometry(const double *x_old, const double *x_new)
  {
    const unsigned int n_cells = topology.cell_dofs.size();
    cell_old.resize(n_cells);
    cell_new.resize(n_cells);
    vertex_old.resize(n_cells);
    auto at = [](const double *x, const std::array<unsigned int, dim> &dofs) {
      return point_of<dim>(x, dofs);
    };
    for (const unsigned int c : reached_cells)
      {
        const auto &v = topology.cell_dofs[c];
        for (unsigned int k = 0; k < (1u << dim); ++k)
          vertex_old[c][k] = at(x_old, v[k]);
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
    // the centroids (a void cell may have collapsed to no volume: its
    // vertex average then, so that no NaN reaches its neighbours' fits)
    centroid_old.resize(n_cells);
    for (const unsigned int c : reached_cells)
      {
        centroid_old[c] = Point<dim>(cell_old[c].moment / cell_old[c].volume);
        if (!(cell_old[c].volume > 0.) || !std::isfinite(centroid_old[c].norm_square()))
          {
            centroid_old[c] = Point<dim>();
            for (unsigned int k = 0; k < (1u << dim); ++k)
              centroid_old[c] += vertex_old[c][k] / (1u << dim);
          }
      }
    // the least-squares geometry when a cell is first fitted (most cells
    // of a SHISM target are void, which is never fitted)
    neighbour_offset.resize(neighbour.size());
    least_squares_inverse.resize(n_cells);
    fit_prepared.assign(n_cells, 0);
    // the swept region of each face, positive when the face moves along
    // its normal (out of cells[0]: cells[0] grows)
    swept.resize(topology.faces.size());
    face_normal.resize(topology.faces.size());
    for (const unsigned int f : reached_faces)
      {
        const auto &   v = topology.faces[f].vertices;
        Tensor<1, dim> n;
        if constexpr (dim == 2)
          {
            const Point<2> p[4] = {at(x_old, v[0]), at(x_new, v[0]),
                                   at(x_new, v[1]), at(x_old, v[1])};
            swept[f] = polygon_moments(p, axisymmetric);
            n        = cross_product_2d(p[3] - p[0]);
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
            n        = cross_product_3d(p[3] - p[0], p[2] - p[1]);
          }
        // a collapsed face (of void) has no normal
        face_normal[f] = n.norm() > 0. ? n / n.norm() : Tensor<1, dim>();
      }
  }

  template <int dim>
  double
  CellRemap<dim>::geometric_conservation_residual() const
  {
    AssertThrow(whole_mesh,
                ExcMessage("the geometric conservation residual needs the whole mesh's motion"));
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
  void
  CellRemap<dim>::prepare_fit(const unsigned int c) const
  {
    Tensor<2, dim> A;
    for (unsigned int j = neighbour_start[c]; j < neighbour_start[c + 1]; ++j)
      {
        neighbour_offset[j] = centroid_old[neighbour[j]] - centroid_old[c];
        A += outer_product(neighbour_offset[j], neighbour_offset[j]);
      }
    // too few neighbours for a fit: no gradient (first order)
    least_squares_inverse[c] = std::abs(determinant(A)) > 1e-30 * std::pow(trace(A), dim) ?
                                 invert(A) :
                                 Tensor<2, dim>();
    fit_prepared[c] = 1;
  }

  template <int dim>
  void
  CellRemap<dim>::fit_gradients(const std::vector<double> &      u,
                                const unsigned int               n_fields,
                                const bool                       limited,
                                const bool                       masked,
                                const std::vector<unsigned int> &fitted,
                                std::vector<Tensor<1, dim>> &    grad) const
  {
    const unsigned int F = n_fields;
    if (fit_range.size() < cell_old.size() * F)
      fit_range.resize(cell_old.size() * F);
    std::vector<Tensor<1, dim>> b(F), to_vertex(1u << dim);
    for (const unsigned int c : fitted)
      {
        if (!fit_prepared[c])
          prepare_fit(c);
        // least squares over the vertex neighbours (exact for linear
        // fields), and the range of the cell and its neighbours; a void
        // neighbour holds no value: it enters the fit as the cell's own
        // value and the range not at all
        const double *uc = &u[c * F];
        for (unsigned int k = 0; k < F; ++k)
          {
            b[k]                 = Tensor<1, dim>();
            fit_range[c * F + k] = {{uc[k], uc[k]}};
          }
        for (unsigned int j = neighbour_start[c]; j < neighbour_start[c + 1]; ++j)
          {
            const unsigned int n  = neighbour[j];
            const double *     un = masked && !(carrier_old[n] > 0.) ? uc : &u[n * F];
            for (unsigned int k = 0; k < F; ++k)
              {
                b[k] += (un[k] - uc[k]) * neighbour_offset[j];
                auto &range = fit_range[c * F + k];
                range[0]    = std::min(range[0], un[k]);
                range[1]    = std::max(range[1], un[k]);
              }
          }
        for (unsigned int k = 0; k < F; ++k)
          grad[c * F + k] = least_squares_inverse[c] * b[k];
        if (!limited)
          continue;
        // Barth-Jespersen: the reconstruction at the cell's vertices stays
        // within that range, so neither the fluxes nor what remains of the
        // cell make new extrema. A linear field keeps its gradient wherever
        // its vertex values lie within the range, which fails at cells
        // touching the boundary (a one-sided range); widening the range
        // there to the neighbours' extrapolations made undershoots in the
        // cyclic tests, so boundedness is kept instead.
        for (unsigned int v = 0; v < (1u << dim); ++v)
          to_vertex[v] = vertex_old[c][v] - centroid_old[c];
        // (the smallest ratio is that of the largest rise and of the
        // deepest fall: one division each, the same bits as one per vertex,
        // since a correctly rounded division is monotonic)
        for (unsigned int k = 0; k < F; ++k)
          {
            const auto &[lo, hi] = fit_range[c * F + k];
            double rise = 0., fall = 0.;
            for (const auto &dx : to_vertex)
              {
                const double delta = grad[c * F + k] * dx;
                rise               = std::max(rise, delta);
                fall               = std::min(fall, delta);
              }
            double phi = 1.;
            if (rise > 0.)
              phi = std::min(phi, (hi - uc[k]) / rise);
            if (fall < 0.)
              phi = std::min(phi, (lo - uc[k]) / fall);
            grad[c * F + k] *= std::max(phi, 0.);
          }
      }
  }

  template <int dim>
  std::vector<double>
  CellRemap<dim>::face_fluxes(const std::vector<double> &u,
                              const Reconstruction       reconstruction) const
  {
    // (after the whole mesh's motion: every cell is reached)
    std::vector<Tensor<1, dim>> grad(cell_old.size());
    if (reconstruction != Reconstruction::first_order)
      fit_gradients(
        u, 1, reconstruction == Reconstruction::limited_linear, false, reached_cells, grad);
    std::vector<double> flux(topology.faces.size(), 0.);
    for (unsigned int f = 0; f < topology.faces.size(); ++f)
      {
        const int donor = this->donor(f);
        if (donor < 0)
          continue; // nothing flows in from outside
        // the integral of the donor's linear reconstruction over the swept
        // region: u V + grad . (M - x_c V), exact for linear fields
        const auto &s = swept[f];
        flux[f]       = u[donor] * s.volume + grad[donor] * (s.moment - s.volume * centroid_old[donor]);
      }
    return flux;
  }

  template <int dim>
  void
  CellRemap<dim>::remap_density(const std::vector<double> &u,
                                std::vector<double> &      u_new,
                                const Reconstruction       reconstruction) const
  {
    AssertThrow(whole_mesh, ExcMessage("remap_density() needs the whole mesh's motion"));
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
    AssertThrow(whole_mesh, ExcMessage("remap_mass() needs the whole mesh's motion"));
    carrier_flux = transport(density, reconstruction, carrier_old, carrier_new);
    specks.clear();
    mixed.clear();
    index_carrier();
    density_new.resize(carrier_old.size());
    for (unsigned int c = 0; c < carrier_old.size(); ++c)
      density_new[c] = carrier_new[c] / cell_new[c].volume;
  }

  template <int dim>
  void
  CellRemap<dim>::remap_volume_fraction(const std::vector<double> &phi,
                                        std::vector<double> &      phi_new)
  {
    // (only the reached cells and faces can hold or pass material)
    const unsigned int n_cells = cell_old.size();
    const unsigned int n_faces = topology.faces.size();
    mixed.resize(n_cells);
    for (const unsigned int c : reached_cells)
      mixed[c] = phi[c] < 1. - 1e-6;
    // First the donor-acceptor flux of each face by itself: phi_AD times
    // the swept volume, phi_AD the acceptor's fraction where the donor's
    // interface faces the face, the donor's otherwise.
    std::vector<unsigned int> interface;
    for (const unsigned int c : reached_cells)
      if (phi[c] > pure_fraction && phi[c] < 1. - pure_fraction)
        interface.push_back(c);
    interface_gradient.assign(n_cells, Tensor<1, dim>());
    fit_gradients(phi, 1, false, false, interface, interface_gradient);
    std::vector<double> material_out(n_cells, 0.), void_out(n_cells, 0.);
    // cells the void enters through the boundary (keep_void_from_boundary)
    std::vector<char> void_from_boundary(n_cells, 0);
    carrier_flux.assign(n_faces, 0.);
    for (const unsigned int f : reached_faces)
      {
        const int    d = donor(f);
        const double V = std::abs(swept[f].volume);
        if (keep_boundary_void && d < 0 && V > 0.)
          for (const int c : topology.faces[f].cells)
            if (c >= 0)
              void_from_boundary[c] = 1;
        // (an inverted cell, which only void may be, gives nothing)
        if (d < 0 || V == 0. || !(phi[d] > pure_fraction) || !(cell_old[d].volume > 0.))
          continue;
        const auto & face     = topology.faces[f];
        const int    acceptor = face.cells[0] == d ? face.cells[1] : face.cells[0];
        const double phi_a    = acceptor >= 0 ? phi[acceptor] : 0.; // outside: void
        double       F        = V;
        if (phi[d] < 1. - pure_fraction)
          {
            const double g = interface_gradient[d].norm();
            const bool   facing =
              g > 0. && std::abs(interface_gradient[d] * face_normal[f]) >= std::sqrt(0.5) * g;
            F = (facing ? phi_a : phi[d]) * V;
          }
        carrier_flux[f] = F;
        material_out[d] += F;
        void_out[d] += V - F;
      }
    // Then the donor's budget over all its outgoing faces: no more
    // material than it has (all of it leaves if asked for: an interface
    // crossing the donor's last face does not leave a decaying tail), no
    // more void than it has (material leaves a filling front only once the
    // donor is full). With less swept out than the donor holds, at most one
    // of the two scalings applies, and 0 <= phi <= 1 follows.
    std::vector<double> material_sent(n_cells, 0.);
    for (const unsigned int f : reached_faces)
      {
        const int d = donor(f);
        if (d < 0 || !(phi[d] > pure_fraction) || !(cell_old[d].volume > 0.))
          continue;
        const double V        = std::abs(swept[f].volume);
        const double material = phi[d] * cell_old[d].volume;
        const double space    = (1. - phi[d]) * cell_old[d].volume;
        double       F        = carrier_flux[f];
        if (material_out[d] > material)
          F *= material / material_out[d];
        else if (void_out[d] > space)
          F = V - (V - F) * std::max(space, 0.) / void_out[d];
        carrier_flux[f] = F;
        material_sent[d] += F;
      }
    // A donor whose faces sweep out more than its volume in one remap (a
    // mesh that moved far: a fast rod's rear face, the fold guard's
    // catch-up) meets neither bound by the void's scaling alone: the
    // material it then sends is capped again at what it has, so that no
    // cell is left with negative material (and its mass negative).
    for (const unsigned int f : reached_faces)
      {
        const int d = donor(f);
        if (d < 0 || !(phi[d] > pure_fraction) || !(cell_old[d].volume > 0.))
          continue;
        const double material = phi[d] * cell_old[d].volume;
        double       F        = carrier_flux[f];
        if (material_sent[d] > material * (1. + 1e-12))
          F *= material / material_sent[d];
        carrier_flux[f] = swept[f].volume > 0. ? F : -F;
      }
    carrier_old.resize(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      carrier_old[c] = cell_old[c].volume > 0. ? phi[c] * cell_old[c].volume : 0.;
    carrier_new = carrier_old;
    add_face_fluxes(carrier_flux, reached_faces, carrier_new);
    // Specks. A donor that gave away (almost) all its material keeps a
    // remnant (down to 1e-17 of a cell) whose density and specific values,
    // ratios of cancelling sums, are garbage, and corners of an oblique
    // interface shed slivers into void that upwind fluxes then spread. A
    // cell left with less than 1e-6 of its volume of material hands it to
    // the vertex neighbour holding the most (sent downwind into void it
    // would travel on as a ghost), and carry() sends whatever it holds
    // after it: conservative, and 1e-6 is the smallest volume fraction the
    // body keeps next to material.
    std::vector<char> touched(n_cells, 0); // held or passed material
    for (const unsigned int c : reached_cells)
      touched[c] = carrier_old[c] > 0.;
    for (const unsigned int f : reached_faces)
      if (carrier_flux[f] != 0.)
        for (const int c : topology.faces[f].cells)
          if (c >= 0)
            touched[c] = 1;
    specks.clear();
    for (const unsigned int c : reached_cells)
      if (touched[c] && std::abs(carrier_new[c]) <= 1e-6 * cell_new[c].volume)
        {
          // (an inverted or collapsed neighbour, whose volume is not
          // positive, holds nothing a speck could join)
          int richest = -1;
          for (const unsigned int n : topology.vertex_neighbours[c])
            if (carrier_new[n] > std::max(0., 1e-6 * cell_new[n].volume) &&
                (richest < 0 || carrier_new[n] > carrier_new[richest]))
              richest = n;
          if (richest < 0)
            continue; // no material around: the speck stays
          specks.emplace_back(c, richest);
          carrier_new[richest] += carrier_new[c];
          carrier_new[c] = 0.;
        }
    // and void specks: a cell whose void is below 1e-6 of it is full (void
    // is not conserved; the material's density takes the difference, a
    // relative 1e-6 at most), or round-off voids left by the fluxes would
    // let material in tension open void inside a body; unless asked to,
    // also where the void came in through the boundary
    phi_new.resize(n_cells);
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        // (a void cell collapsed to no volume stays void: 0 / 0 would make
        // a NaN that the next remap's fits spread to the neighbours)
        phi_new[c] = cell_new[c].volume > 0. ?
                       std::clamp(carrier_new[c] / cell_new[c].volume, 0., 1.) :
                       0.;
        if (phi_new[c] > 1. - 1e-6 && !void_from_boundary[c])
          phi_new[c] = 1.;
      }
    index_carrier();
  }

  template <int dim>
  void
  CellRemap<dim>::remap_material_mass(const std::vector<double> &material_density,
                                      std::vector<double> &      mass_new,
                                      const Reconstruction       reconstruction)
  {
    mass_new.assign(carrier_old.size(), 0.);
    std::vector<double> outflow, separate_outflow;
    carry(material_density, 1, reconstruction, mass_new, outflow, separate_outflow);
    last_outflow          = outflow[0];
    last_separate_outflow = separate_outflow[0];
    for (unsigned int c = 0; c < carrier_old.size(); ++c)
      carrier_old[c] *= material_density[c];
    carrier_flux = carried_flux;
    carrier_new  = mass_new;
    index_carrier();
  }

  template <int dim>
  void
  CellRemap<dim>::index_carrier()
  {
    carried_flux.resize(topology.faces.size());
    for (const unsigned int f : carrier_faces)
      carried_flux[f] = 0.;
    // (the carrier is on the reached cells and faces only)
    carrier_faces.clear();
    for (const unsigned int f : reached_faces)
      if (donor(f) >= 0 && carrier_flux[f] != 0.)
        carrier_faces.push_back(f);
    carrier_cells.clear();
    carried.clear();
    for (const unsigned int c : reached_cells)
      {
        if (carrier_old[c] > 0.)
          carrier_cells.push_back(c);
        if (carrier_old[c] > 0. || carrier_new[c] > 0.)
          carried.push_back(c);
      }
    // and the cells the carrier's faces and specks touch (flux into a cell
    // that then hands it on)
    std::vector<char> listed(carrier_old.size(), 0);
    for (const unsigned int c : carried)
      listed[c] = 1;
    auto list = [&](const int c) {
      if (c >= 0 && !listed[c])
        {
          listed[c] = 1;
          carried.push_back(c);
        }
    };
    for (const unsigned int f : carrier_faces)
      for (const int c : topology.faces[f].cells)
        list(c);
    for (const auto &[speck, target] : specks)
      {
        list(speck);
        list(target);
      }
  }

  template <int dim>
  void
  CellRemap<dim>::add_face_fluxes(const std::vector<double> &flux,
                                  std::vector<double> &      amount) const
  {
    add_face_fluxes(flux, every_face, amount);
  }

  template <int dim>
  void
  CellRemap<dim>::add_face_fluxes(const std::vector<double> &      flux,
                                  const std::vector<unsigned int> &faces,
                                  std::vector<double> &            amount) const
  {
    last_outflow = last_separate_outflow = 0.;
    for (const unsigned int f : faces)
      add_face_flux(f, flux[f], 1, 0, amount, last_outflow, last_separate_outflow);
  }

  template <int dim>
  inline void
  CellRemap<dim>::add_face_flux(const unsigned int   f,
                                const double         flux,
                                const unsigned int   n_fields,
                                const unsigned int   k,
                                std::vector<double> &amount,
                                double &             outflow,
                                double &             separate_outflow) const
  {
    const auto &face = topology.faces[f];
    amount[face.cells[0] * n_fields + k] += flux;
    if (face.cells[1] >= 0)
      amount[face.cells[1] * n_fields + k] -= flux;
    else
      {
        outflow -= flux;
        if (std::find(separate_ids.begin(), separate_ids.end(), face.boundary_id) !=
            separate_ids.end())
          separate_outflow -= flux;
      }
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
    amount_new = amount_old;
    add_face_fluxes(flux, amount_new);
    return flux;
  }

  template <int dim>
  void
  CellRemap<dim>::carry(const std::vector<double> &q,
                        const unsigned int         n_fields,
                        const Reconstruction       reconstruction,
                        std::vector<double> &      amount,
                        std::vector<double> &      outflow,
                        std::vector<double> &      separate_outflow) const
  {
    const unsigned int F = n_fields;
    // (read below only with a reconstruction)
    auto &grad = carried_gradient;
    if (reconstruction != Reconstruction::first_order)
      {
        if (grad.size() < cell_old.size() * F)
          grad.resize(cell_old.size() * F);
        fit_gradients(
          q, F, reconstruction == Reconstruction::limited_linear, true, carrier_cells, grad);
      }
    if (amount.size() < cell_old.size() * F)
      amount.resize(cell_old.size() * F);
    for (const unsigned int c : carried)
      for (unsigned int k = 0; k < F; ++k)
        amount[c * F + k] = carrier_old[c] * q[c * F + k];
    outflow.assign(F, 0.);
    separate_outflow.assign(F, 0.);
    for (const unsigned int f : carrier_faces)
      {
        const int donor = this->donor(f);
        // the carrier's flux takes q reconstructed at the swept region's
        // centroid: a uniform q stays uniform whatever the carrier does.
        // The centroid of a swept region of small net volume (a face that
        // turns sweeps two lobes of opposite sign) lies anywhere, so the
        // value is kept within the range of the donor and its neighbours.
        // A mixed donor passes its mean (first order): its material flux is
        // not the swept region's, and what it keeps, possibly a sliver, is
        // then a mean of bounded values too.
        // (The range is the fit's: the donor's and its neighbours' holding
        // carrier. A donor without carrier has no gradient.)
        const auto &   s = swept[f];
        const bool     reconstructed = reconstruction != Reconstruction::first_order &&
                                   (mixed.empty() || !mixed[donor]) && carrier_old[donor] > 0. &&
                                   std::abs(s.volume) > 1e-14 * cell_old[donor].volume;
        Tensor<1, dim> to_centroid;
        if (reconstructed)
          to_centroid = s.moment / s.volume - centroid_old[donor];
        for (unsigned int k = 0; k < F; ++k)
          {
            double qf = q[donor * F + k];
            if (reconstructed)
              {
                qf += grad[donor * F + k] * to_centroid;
                qf = std::clamp(qf, fit_range[donor * F + k][0], fit_range[donor * F + k][1]);
              }
            const double flux = carrier_flux[f] * qf;
            if (k == 0)
              carried_flux[f] = flux;
            add_face_flux(f, flux, F, k, amount, outflow[k], separate_outflow[k]);
          }
      }
    // a speck's amount follows its carrier (remap_volume_fraction)
    for (const auto &[speck, target] : specks)
      for (unsigned int k = 0; k < F; ++k)
        {
          amount[target * F + k] += amount[speck * F + k];
          amount[speck * F + k] = 0.;
        }
  }

  template <int dim>
  void
  CellRemap<dim>::remap_specific(const std::vector<double> &q,
                                 std::vector<double> &      q_new,
                                 const Reconstruction       reconstruction) const
  {
    std::vector<double> outflow;
    remap_specific(q, 1, q_new, reconstruction, outflow);
  }

  template <int dim>
  void
  CellRemap<dim>::remap_specific(const std::vector<double> &q,
                                 const unsigned int         n_fields,
                                 std::vector<double> &      q_new,
                                 const Reconstruction       reconstruction,
                                 std::vector<double> &      outflow) const
  {
    const unsigned int  F = n_fields;
    auto &              amount = carried_amount;
    std::vector<double> separate_outflow;
    carry(q, F, reconstruction, amount, outflow, separate_outflow);
    last_outflow          = outflow[0];
    last_separate_outflow = separate_outflow[0];
    q_new.resize(q.size());
    for (const unsigned int c : carried)
      for (unsigned int k = 0; k < F; ++k)
        {
          // a cell without carrier keeps its value (it has no meaning there)
          const double value  = amount[c * F + k] / carrier_new[c];
          q_new[c * F + k] = carrier_new[c] > 0. && std::isfinite(value) ? value : q[c * F + k];
        }
  }


  template class CellRemap<2>;
  template class CellRemap<3>;
} // namespace shism

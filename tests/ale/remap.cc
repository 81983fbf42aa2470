// The flux-form cell remap (include/shism/ale/cell_remap.h) on Q1 meshes
// built with deal.II, with and without hanging nodes:
// * a uniform state stays uniform to round-off under random and smooth mesh
//   motions (2D plane, axisymmetric, 3D): the geometric conservation law;
// * a linear field is preserved to round-off on the deforming mesh of the
//   Amanzi test (../shared/validation/benchmarks.md) by the unlimited
//   second-order remap (the limited one is reported);
// * cyclic remap (the mesh is moved out and back, remapped every step) of
//   a smooth Gaussian, a C1 cosine bump and a step: L1 error against the
//   initial field at four resolutions, observed order, no new extrema,
//   mass to round-off; a specific step carried by the density stays in its
//   range and its mass-weighted sum is conserved;
// * degenerate void: an inverted void cell that still says phi = 1 and a
//   void cell collapsed to no volume (found by the 4000 m/s SHISM run,
//   doc/stability.md) give nothing and take no NaN: the new volume
//   fractions and masses stay finite and the material volume and mass are
//   conserved;
// * a speck of material whose only vertex neighbour without material
//   above the speck threshold is a void cell the new mesh inverts keeps its
//   material (it used to hand it to that cell, where it vanished);
// * void that comes in through the boundary: a full 4 x 4 mesh whose
//   right boundary moves out by 1e-8 of a cell closes the void by default
//   (below 1e-6 of a cell) and keeps it with keep_void_from_boundary, the
//   material volume then conserved to round-off;
// * a remap of a body with void whose geometry is set up only around the
//   material gives the whole mesh's results to the bit;
// * fields carried together (interleaved) give each field's result alone,
//   and its outflow, to the bit.

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <deal.II/lac/affine_constraints.h>

#include <shism/ale/cell_remap.h>

#include "../unit_check.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>

using namespace dealii;
using namespace shism;

namespace
{
  /// A Q1 mesh of the unit square/cube (in axisymmetry r in [0, 1]) with
  /// reference node positions, optionally refined once where x < 0.5.
  template <int dim>
  struct Mesh
  {
    Triangulation<dim>                triangulation;
    FESystem<dim>                     fe{FE_Q<dim>(1), dim};
    DoFHandler<dim>                   dof_handler;
    AffineConstraints<double>         hanging;
    std::shared_ptr<Utilities::MPI::Partitioner> partitioner;
    std::vector<double>               reference; // by dof
    RemapTopology<dim>                topology;

    Mesh(const unsigned int n, const bool refine_half)
      : dof_handler(triangulation)
    {
      GridGenerator::subdivided_hyper_cube(triangulation, n, 0., 1.);
      if (refine_half)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->center()[0] < 0.5)
              cell->set_refine_flag();
          triangulation.execute_coarsening_and_refinement();
        }
      dof_handler.distribute_dofs(fe);
      DoFTools::make_hanging_node_constraints(dof_handler, hanging);
      hanging.close();
      partitioner = std::make_shared<Utilities::MPI::Partitioner>(
        dof_handler.locally_owned_dofs(), MPI_COMM_SELF);
      reference.assign(dof_handler.n_dofs(), 0.);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            {
              const auto [component, vertex] = fe.system_to_component_index(i);
              reference[dofs[i]] = cell->vertex(vertex)[component];
            }
        }
      topology = RemapTopology<dim>::build(dof_handler, *partitioner);
    }

    /// Positions X + u(X), u zero in the normal direction on the boundary
    /// of the unit box; hanging nodes put back on their coarse faces.
    std::vector<double>
    moved(const std::function<double(const Point<dim> &, unsigned int)> &u) const
    {
      std::vector<double> x = reference;
      for (unsigned int i = 0; i < x.size(); i += dim)
        {
          Point<dim> X;
          for (unsigned int d = 0; d < dim; ++d)
            X[d] = reference[i + d];
          for (unsigned int d = 0; d < dim; ++d)
            {
              const bool on_boundary = X[d] < 1e-12 || X[d] > 1. - 1e-12;
              if (!on_boundary)
                x[i + d] += u(X, d);
            }
        }
      Vector<double> v(x.begin(), x.end());
      hanging.distribute(v);
      std::copy(v.begin(), v.end(), x.begin());
      return x;
    }
  };

  /// The smooth motion of the Amanzi test, amplitude a, in each direction
  /// (zero normal component on the box boundary).
  template <int dim>
  double
  vortex(const Point<dim> &X, const unsigned int d, const double a)
  {
    double value = a;
    for (unsigned int e = 0; e < dim; ++e)
      value *= e == d ? std::sin(M_PI * X[e]) : std::cos(M_PI * X[e]);
    return d == 1 ? -value : value;
  }

  template <int dim>
  std::string
  label(const bool axisymmetric)
  {
    return dim == 3 ? "3D" : axisymmetric ? "axisymmetric" : "plane";
  }

  template <int dim>
  void
  uniform_state(const bool axisymmetric, const bool refine_half)
  {
    Mesh<dim>        mesh(8, refine_half);
    std::mt19937     random(7);
    std::uniform_real_distribution<double> shake(-0.2 / 8, 0.2 / 8);
    const auto random_motion = [&](const Point<dim> &, unsigned int) { return shake(random); };
    const auto smooth_motion = [&](const Point<dim> &X, unsigned int d) {
      return vortex(X, d, 0.1);
    };
    for (const auto &[name, motion] :
         {std::make_pair(std::string("random"),
                         std::function<double(const Point<dim> &, unsigned int)>(random_motion)),
          std::make_pair(std::string("smooth"),
                         std::function<double(const Point<dim> &, unsigned int)>(smooth_motion))})
      {
        const auto        x_new = mesh.moved(motion);
        CellRemap<dim>    remap(mesh.topology, axisymmetric);
        remap.set_motion(mesh.reference.data(), x_new.data());
        std::vector<double> u(mesh.topology.cell_dofs.size(), 1.7), u_new;
        remap.remap_density(u, u_new, CellRemap<dim>::Reconstruction::limited_linear);
        double deviation = 0.;
        for (const double v : u_new)
          deviation = std::max(deviation, std::abs(v / 1.7 - 1.));
        const std::string what = label<dim>(axisymmetric) + (refine_half ? ", hanging nodes" : "") +
                                 ", " + name + " motion: ";
        unit_check::check(what + "geometric conservation residual",
                          remap.geometric_conservation_residual(), 0., 1e-13);
        unit_check::check(what + "uniform state, largest relative change", deviation, 0., 1e-13);

        // a uniform specific quantity carried by a non-uniform density stays
        // uniform, and sum(rho V q) is conserved
        std::vector<double> rho, q, rho_new, q_new;
        for (const auto &c : remap.old_cells())
          {
            const Tensor<1, dim> x = c.moment / c.volume;
            rho.push_back(1. + std::exp(-10. * x.norm_square()));
            q.push_back(2.5 + std::sin(7. * x[0]));
          }
        remap.remap_mass(rho, rho_new, CellRemap<dim>::Reconstruction::limited_linear);
        std::vector<double> q_uniform(q.size(), 2.5);
        remap.remap_specific(q_uniform, q_new, CellRemap<dim>::Reconstruction::limited_linear);
        double q_deviation = 0.;
        for (const double v : q_new)
          q_deviation = std::max(q_deviation, std::abs(v / 2.5 - 1.));
        unit_check::check(what + "uniform specific field on a varying density, largest relative change",
                          q_deviation, 0., 1e-13);
        remap.remap_specific(q, q_new, CellRemap<dim>::Reconstruction::limited_linear);
        double before = 0., after = 0.;
        for (unsigned int c = 0; c < q.size(); ++c)
          {
            before += rho[c] * q[c] * remap.old_cells()[c].volume;
            after += rho_new[c] * q_new[c] * remap.new_cells()[c].volume;
          }
        unit_check::check(what + "sum(rho V q) relative change", (after - before) / before, 0., 1e-13);
      }
  }

  /// Amanzi: a 20 x 20 mesh moved by u = 0.2 sin(pi x) cos(pi y),
  /// v = -0.2 cos(pi x) sin(pi y) in 10 steps to t = 1, a linear field
  /// remapped at every step; its new cell averages against the exact ones.
  void
  linear_field(const bool axisymmetric, const typename CellRemap<2>::Reconstruction r,
               const std::string &name)
  {
    Mesh<2>                  mesh(20, false);
    const auto               f = [](const Tensor<1, 2> &x) { return 1. + 2. * x[0] + 3. * x[1]; };
    std::vector<double>      x_old = mesh.reference;
    CellRemap<2>             remap(mesh.topology, axisymmetric);
    std::vector<double>      u;
    double                   error = 0., boundary_error = 0.;
    for (unsigned int step = 1; step <= 10; ++step)
      {
        const double t     = step / 10.;
        const auto   x_new = mesh.moved([t](const Point<2> &X, unsigned int d) {
          return t * vortex(X, d, 0.2);
        });
        remap.set_motion(x_old.data(), x_new.data());
        if (step == 1)
          for (const auto &c : remap.old_cells())
            u.push_back(f(c.moment / c.volume));
        std::vector<double> u_new;
        remap.remap_density(u, u_new, r);
        u = u_new;
        x_old = x_new;
      }
    for (unsigned int c = 0; c < u.size(); ++c)
      {
        const auto & m = remap.new_cells()[c];
        const double e = std::abs(u[c] - f(m.moment / m.volume));
        if (mesh.topology.touches_boundary(c))
          boundary_error = std::max(boundary_error, e);
        else
          error = std::max(error, e);
      }
    const std::string what = label<2>(axisymmetric) + ", Amanzi linear field, " + name;
    if (r == CellRemap<2>::Reconstruction::linear)
      unit_check::check(what + ": largest error of the cell averages",
                        std::max(error, boundary_error), 0., 1e-12);
    else
      // the limiter keeps its one-sided bounds at the boundary, where a
      // linear field's vertex values lie beyond the neighbouring averages
      // (cell_remap.h): reported, not asserted
      std::cout << "        " << what << ": largest error of the cell averages "
                << boundary_error << " in cells at the boundary, " << error
                << " elsewhere" << std::endl;
  }

  /// One cycle out and back, `steps` remaps; the L1 error against the
  /// initial averages (relative to the L1 norm of the field minus its
  /// background 1), and the range and mass checks.
  double
  cyclic(const unsigned int n, const std::function<double(const Point<2> &)> &field,
         const std::string &name, const bool report)
  {
    Mesh<2>            mesh(n, false);
    const unsigned int steps = 8 * n;
    std::vector<double> x_old = mesh.reference;
    CellRemap<2>        remap(mesh.topology, false);
    std::vector<double> u, u0, q, q0;
    double              lo = 1e300, hi = -1e300, mass0 = 0.;
    for (unsigned int step = 1; step <= steps; ++step)
      {
        const double t     = static_cast<double>(step) / steps;
        const auto   x_new = mesh.moved([t](const Point<2> &X, unsigned int d) {
          return std::sin(2. * M_PI * t) * vortex(X, d, 0.1);
        });
        remap.set_motion(x_old.data(), x_new.data());
        if (step == 1)
          {
            for (const auto &c : remap.old_cells())
              {
                // the cell average by 4 x 4 Gauss on the (square) initial cell
                const Point<2> centre(c.moment / c.volume);
                const double   h = 1. / n, g[4] = {-0.861136311594053, -0.339981043584856,
                                                    0.339981043584856, 0.861136311594053},
                             w[4] = {0.347854845137454, 0.652145154862546,
                                     0.652145154862546, 0.347854845137454};
                double avg = 0.;
                for (unsigned int i = 0; i < 4; ++i)
                  for (unsigned int j = 0; j < 4; ++j)
                    avg += w[i] * w[j] / 4. *
                           field(Point<2>(centre[0] + 0.5 * h * g[i], centre[1] + 0.5 * h * g[j]));
                u.push_back(avg);
                // a step of a specific quantity, carried by this density
                q.push_back(centre[0] < 0.5 ? 3. : 1.);
                lo = std::min(lo, avg);
                hi = std::max(hi, avg);
                mass0 += avg * c.volume;
              }
            u0 = u;
            q0 = q;
          }
        std::vector<double> u_new, q_new;
        remap.remap_mass(u, u_new, CellRemap<2>::Reconstruction::limited_linear);
        remap.remap_specific(q, q_new, CellRemap<2>::Reconstruction::limited_linear);
        u     = u_new;
        q     = q_new;
        x_old = x_new;
      }
    double error = 0., norm = 0., mass = 0., new_lo = 1e300, new_hi = -1e300;
    double carried0 = 0., carried = 0.;
    for (unsigned int c = 0; c < u.size(); ++c)
      {
        carried0 += u0[c] * q0[c] * (1. / (n * n));
        carried += u[c] * q[c] * remap.new_cells()[c].volume;
      }
    const auto [q_lo, q_hi] = std::minmax_element(q.begin(), q.end());
    for (unsigned int c = 0; c < u.size(); ++c)
      {
        const double V = remap.new_cells()[c].volume;
        error += std::abs(u[c] - u0[c]) * V;
        norm += std::abs(u0[c] - 1.) * V;
        mass += u[c] * V;
        new_lo = std::min(new_lo, u[c]);
        new_hi = std::max(new_hi, u[c]);
      }
    if (report)
      {
        const std::string what = "cyclic " + name + ", " + std::to_string(n) + "^2 cells, " +
                                 std::to_string(steps) + " remaps: ";
        unit_check::expect(new_lo >= lo - 1e-12 && new_hi <= hi + 1e-12,
                           what + "no new extrema (range [" + std::to_string(new_lo) + ", " +
                             std::to_string(new_hi) + "] within [" + std::to_string(lo) + ", " +
                             std::to_string(hi) + "])");
        unit_check::check(what + "relative mass change", (mass - mass0) / mass0, 0., 1e-13);
        unit_check::expect(*q_lo >= 1. - 1e-12 && *q_hi <= 3. + 1e-12,
                           what + "a specific step carried by it stays in [1, 3] ([" +
                             std::to_string(*q_lo) + ", " + std::to_string(*q_hi) + "])");
        unit_check::check(what + "relative change of sum(rho V q)",
                          (carried - carried0) / carried0, 0., 1e-13);
      }
    return error / norm;
  }
  /// A 4 x 4 plane mesh, material (phi = 1, rho = 2) in the cells with
  /// x < 0.5, void elsewhere. In the old mesh the interior node (0.75, 0.75)
  /// is pushed to (1.05, 1.05), which inverts the void cell above and right
  /// of it; that cell keeps a stale phi = 1 but no mass (a massless cell is
  /// not checked for inversion). The cell [0.75, 1] x [0, 0.25] is collapsed
  /// to a line by putting its upper nodes on its lower ones, in the old and
  /// the new mesh. The new mesh is otherwise the reference one moved
  /// slightly, so that every face sweeps.
  void
  degenerate_void()
  {
    Mesh<2>             mesh(4, false);
    std::vector<double> x_old = mesh.reference;
    auto                node  = [&](const double x, const double y) {
      for (unsigned int i = 0; i < x_old.size(); i += 2)
        if (std::abs(mesh.reference[i] - x) < 1e-12 && std::abs(mesh.reference[i + 1] - y) < 1e-12)
          return i;
      return ~0u;
    };
    x_old[node(0.75, 0.75)] = x_old[node(0.75, 0.75) + 1] = 1.05;
    x_old[node(0.75, 0.25) + 1] = 0.;   // onto (0.75, 0)
    x_old[node(1., 0.25) + 1]   = 0.;   // onto (1, 0)
    auto x_new = mesh.moved([](const Point<2> &X, unsigned int d) {
      return 0.01 * std::sin(3. * X[0] + 1.) * std::cos(2. * X[1] + 0.5 * d);
    });
    x_new[node(0.75, 0.25)]     = x_new[node(0.75, 0.)];
    x_new[node(0.75, 0.25) + 1] = x_new[node(0.75, 0.) + 1];
    x_new[node(1., 0.25) + 1]   = 0.;
    CellRemap<2> remap(mesh.topology, false);
    remap.set_motion(x_old.data(), x_new.data());
    const unsigned int  n = mesh.topology.cell_dofs.size();
    std::vector<double> phi(n), rho(n, 2.), phi_new, mass_new;
    unsigned int        inverted = 0, collapsed = 0;
    for (unsigned int c = 0; c < n; ++c)
      {
        const double V = remap.old_cells()[c].volume;
        // material where the cell's lower left vertex has x < 0.5
        const bool material = mesh.reference[mesh.topology.cell_dofs[c][0][0]] < 0.5 - 1e-12;
        phi[c]              = material || V < 0. ? 1. : 0.;
        inverted += V < 0.;
        collapsed += std::abs(V) < 1e-15 && std::abs(remap.new_cells()[c].volume) < 1e-15;
      }
    unit_check::expect(inverted == 1 && collapsed == 1,
                       "degenerate void: one inverted and one collapsed cell built (" +
                         std::to_string(inverted) + ", " + std::to_string(collapsed) + ")");
    remap.remap_volume_fraction(phi, phi_new);
    remap.remap_material_mass(rho, mass_new, CellRemap<2>::Reconstruction::limited_linear);
    bool   finite = true;
    double volume_before = 0., volume_after = 0., mass_before = 0., mass_after = 0.;
    for (unsigned int c = 0; c < n; ++c)
      {
        finite = finite && std::isfinite(phi_new[c]) && std::isfinite(mass_new[c]);
        const double V = remap.old_cells()[c].volume;
        if (V > 0.) // the inverted cell's stale phi is not material
          {
            volume_before += phi[c] * V;
            mass_before += rho[c] * phi[c] * V;
          }
        volume_after += phi_new[c] * remap.new_cells()[c].volume;
        mass_after += mass_new[c];
      }
    unit_check::expect(finite, "degenerate void: new volume fractions and masses finite");
    unit_check::check("degenerate void: material volume, relative change",
                      (volume_after - volume_before) / volume_before, 0., 1e-13);
    unit_check::check("degenerate void: mass, relative change",
                      (mass_after - mass_before) / mass_before, 0., 1e-13);
  }

  /// A speck beside an inverted cell. On a 4 x 4 mesh of the unit square
  /// only the cell [0.5, 0.75]^2 holds material, a sliver of 1e-7 of it: a
  /// speck, which looks for the vertex neighbour holding the most material
  /// (above 1e-6 of its volume). The new mesh puts the node (0.75, 0.75) at
  /// (1.05, 1.05), which inverts the void cell above and right of it. No
  /// neighbour holds material, so the speck must keep its own; an inverted
  /// cell, whose volume is negative, must not pass the threshold with none.
  void
  speck_beside_inverted_cell()
  {
    Mesh<2>             mesh(4, false);
    std::vector<double> x_new = mesh.reference;
    for (unsigned int i = 0; i < x_new.size(); i += 2)
      if (std::abs(mesh.reference[i] - 0.75) < 1e-12 && std::abs(mesh.reference[i + 1] - 0.75) < 1e-12)
        x_new[i] = x_new[i + 1] = 1.05;
    CellRemap<2> remap(mesh.topology, false);
    remap.set_motion(mesh.reference.data(), x_new.data());
    const unsigned int  n = mesh.topology.cell_dofs.size();
    std::vector<double> phi(n, 0.), rho(n, 2.), phi_new, mass_new;
    unsigned int        inverted = 0, specks = 0;
    for (unsigned int c = 0; c < n; ++c)
      {
        const auto &lower_left = mesh.topology.cell_dofs[c][0];
        if (std::abs(mesh.reference[lower_left[0]] - 0.5) < 1e-12 &&
            std::abs(mesh.reference[lower_left[1]] - 0.5) < 1e-12)
          {
            phi[c] = 1e-7;
            ++specks;
          }
        inverted += remap.new_cells()[c].volume < 0.;
      }
    unit_check::expect(inverted == 1 && specks == 1,
                       "speck beside an inverted cell: one inverted cell and one speck built (" +
                         std::to_string(inverted) + ", " + std::to_string(specks) + ")");
    remap.remap_volume_fraction(phi, phi_new);
    remap.remap_material_mass(rho, mass_new, CellRemap<2>::Reconstruction::limited_linear);
    double volume_before = 0., volume_after = 0., mass_in_inverted = 0.;
    for (unsigned int c = 0; c < n; ++c)
      {
        volume_before += phi[c] * remap.old_cells()[c].volume;
        if (remap.new_cells()[c].volume > 0.)
          volume_after += phi_new[c] * remap.new_cells()[c].volume;
        else
          mass_in_inverted += std::abs(mass_new[c]);
      }
    unit_check::check("speck beside an inverted cell: material volume, relative change",
                      (volume_after - volume_before) / volume_before, 0., 1e-13);
    unit_check::check("speck beside an inverted cell: mass in the inverted cell",
                      mass_in_inverted, 0., 0.);
    // and the same to the bit with the geometry set up around the material
    CellRemap<2> reached(mesh.topology, false);
    reached.set_motion(mesh.reference.data(), x_new.data(), phi);
    std::vector<double> reached_phi_new, reached_mass_new;
    reached.remap_volume_fraction(phi, reached_phi_new);
    reached.remap_material_mass(rho, reached_mass_new, CellRemap<2>::Reconstruction::limited_linear);
    unit_check::expect(reached_phi_new == phi_new && reached_mass_new == mass_new,
                       "speck beside an inverted cell: the reached region's volume fractions "
                       "and masses those of the whole mesh to the bit");
  }

  /// Void through the boundary. A 4 x 4 mesh of the unit square full of
  /// material; the new mesh moves the nodes of its right boundary out by
  /// 2.5e-9 (1e-8 of a cell's width), so that void comes in through the
  /// boundary faces there. Closed by default: the right column stays full.
  /// With keep_void_from_boundary the void stays: phi < 1 there, and the
  /// material volume is unchanged.
  void
  void_from_boundary()
  {
    Mesh<2>             mesh(4, false);
    std::vector<double> x_new = mesh.reference;
    for (unsigned int i = 0; i < x_new.size(); i += 2)
      if (std::abs(mesh.reference[i] - 1.) < 1e-12)
        x_new[i] += 2.5e-9;
    const unsigned int n = mesh.topology.cell_dofs.size();
    for (const bool keep : {false, true})
      {
        CellRemap<2> remap(mesh.topology, false);
        remap.keep_void_from_boundary(keep);
        remap.set_motion(mesh.reference.data(), x_new.data());
        std::vector<double> phi(n, 1.), phi_new;
        remap.remap_volume_fraction(phi, phi_new);
        double       volume_before = 0., volume_after = 0.;
        unsigned int opened = 0, right_column = 0;
        for (unsigned int c = 0; c < n; ++c)
          {
            volume_before += phi[c] * remap.old_cells()[c].volume;
            volume_after += phi_new[c] * remap.new_cells()[c].volume;
            opened += phi_new[c] < 1.;
            right_column += remap.new_cells()[c].volume > remap.old_cells()[c].volume;
          }
        const std::string what = keep ? "void from the boundary, kept: " :
                                        "void from the boundary, closed: ";
        unit_check::expect(right_column == 4,
                           what + "the four cells of the right column grow (" +
                             std::to_string(right_column) + ")");
        unit_check::expect(opened == (keep ? 4u : 0u),
                           what + std::to_string(opened) + " cells hold void");
        if (keep)
          unit_check::check(what + "material volume, relative change",
                            (volume_after - volume_before) / volume_before, 0., 1e-14);
      }
  }

  /// The remap of a body with void on the reached region only (set_motion
  /// with the volume fractions) against the same remap on the whole mesh:
  /// a disc of material with a mixed rim, on a 16 x 16 mesh refined where
  /// x < 0.5 (hanging nodes), shaken and then moved smoothly. The new
  /// volume fractions, masses and a carried specific field, and the cells
  /// carried, must agree to the bit.
  void
  reached_region(const bool axisymmetric)
  {
    const std::string  what = "reached region, " + label<2>(axisymmetric) + ": ";
    Mesh<2>            mesh(16, true);
    std::mt19937       random(11);
    std::uniform_real_distribution<double> shake(-0.1 / 32, 0.1 / 32);
    const auto x_old = mesh.moved([&](const Point<2> &, unsigned int) { return shake(random); });
    const auto x_new =
      mesh.moved([](const Point<2> &X, unsigned int d) { return vortex(X, d, 0.01); });
    const unsigned int  n = mesh.topology.cell_dofs.size();
    std::vector<double> phi(n), rho(n), q(n);
    unsigned int        n_material = 0;
    for (unsigned int c = 0; c < n; ++c)
      {
        Point<2> centre;
        for (const auto &vertex : mesh.topology.cell_dofs[c])
          for (unsigned int d = 0; d < 2; ++d)
            centre[d] += mesh.reference[vertex[d]] / 4.;
        const double r = centre.distance(Point<2>(0.45, 0.4));
        phi[c]         = std::clamp((0.25 - r) / 0.05, 0., 1.);
        rho[c]         = 1. + centre[0];
        q[c]           = 2. + std::sin(5. * centre[1]);
        n_material += phi[c] > 0.;
      }
    CellRemap<2> whole(mesh.topology, axisymmetric), reached(mesh.topology, axisymmetric);
    whole.set_motion(x_old.data(), x_new.data());
    reached.set_motion(x_old.data(), x_new.data(), phi);
    std::vector<std::vector<double>> result[2];
    for (CellRemap<2> *remap : {&whole, &reached})
      {
        std::vector<double> phi_new, mass_new, q_new;
        remap->remap_volume_fraction(phi, phi_new);
        remap->remap_material_mass(rho, mass_new, CellRemap<2>::Reconstruction::limited_linear);
        remap->remap_specific(q, q_new, CellRemap<2>::Reconstruction::limited_linear);
        std::vector<double> carried_q;
        for (const unsigned int c : remap->carried_cells())
          carried_q.push_back(q_new[c]);
        result[remap == &reached] = {phi_new, mass_new, carried_q};
      }
    unit_check::expect(n_material > 20 && n_material < n / 2,
                       what + "material in " + std::to_string(n_material) + " of " +
                         std::to_string(n) + " cells");
    unit_check::expect(whole.carried_cells() == reached.carried_cells(),
                       what + "the same cells carried (" +
                         std::to_string(whole.carried_cells().size()) + ")");
    const char *names[3] = {"volume fractions", "masses", "carried specific field"};
    for (unsigned int i = 0; i < 3; ++i)
      unit_check::expect(result[0][i] == result[1][i],
                         what + "the same new " + names[i] + " to the bit");
  }

  /// Three specific fields carried together, interleaved per cell, against
  /// each carried alone: the disc of reached_region() on a 16 x 16 mesh
  /// with hanging nodes, material leaving through the boundary; limited
  /// and first order.
  void
  fields_together(const bool axisymmetric)
  {
    const std::string  what = "fields together, " + label<2>(axisymmetric) + ": ";
    Mesh<2>            mesh(16, true);
    // a vortex inside, and the whole mesh shifted to the left by an affine
    // motion (hanging nodes stay on their faces), so that its right
    // boundary sweeps into the disc
    auto x_new = mesh.moved([](const Point<2> &X, unsigned int d) { return vortex(X, d, 0.01); });
    for (unsigned int i = 0; i < x_new.size(); i += 2)
      x_new[i] -= 0.02 + 0.01 * mesh.reference[i + 1];
    const unsigned int n     = mesh.topology.cell_dofs.size();
    const unsigned int F     = 3;
    std::vector<double> phi(n), rho(n), q(n * F);
    for (unsigned int c = 0; c < n; ++c)
      {
        Point<2> centre;
        for (const auto &vertex : mesh.topology.cell_dofs[c])
          for (unsigned int d = 0; d < 2; ++d)
            centre[d] += mesh.reference[vertex[d]] / 4.;
        phi[c]       = std::clamp((0.3 - centre.distance(Point<2>(0.8, 0.5))) / 0.05, 0., 1.);
        rho[c]       = 1. + centre[0];
        q[c * F]     = 2. + std::sin(5. * centre[1]);
        q[c * F + 1] = centre[0] * centre[1];
        q[c * F + 2] = centre[0] > 0.85 ? 1. : -1.;
      }
    for (const auto r :
         {CellRemap<2>::Reconstruction::limited_linear, CellRemap<2>::Reconstruction::first_order})
      {
        CellRemap<2> remap(mesh.topology, axisymmetric);
        remap.set_motion(mesh.reference.data(), x_new.data(), phi);
        std::vector<double> phi_new, mass_new, together, outflow;
        remap.remap_volume_fraction(phi, phi_new);
        remap.remap_material_mass(rho, mass_new, r);
        remap.remap_specific(q, F, together, r, outflow);
        bool same = true, outflows_same = true, leaves = false;
        for (unsigned int k = 0; k < F; ++k)
          {
            std::vector<double> alone(n), alone_new;
            for (unsigned int c = 0; c < n; ++c)
              alone[c] = q[c * F + k];
            remap.remap_specific(alone, alone_new, r);
            for (const unsigned int c : remap.carried_cells())
              same = same && alone_new[c] == together[c * F + k];
            outflows_same = outflows_same && remap.outflow() == outflow[k];
            leaves        = leaves || outflow[k] != 0.;
          }
        const std::string order =
          r == CellRemap<2>::Reconstruction::first_order ? "first order: " : "limited: ";
        unit_check::expect(leaves, what + order + "material leaves through the boundary");
        unit_check::expect(same, what + order + "each field's new values those carried alone, to the bit");
        unit_check::expect(outflows_same, what + order + "each field's outflow that carried alone, to the bit");
      }
  }
} // namespace

int
main()
{
  degenerate_void();
  speck_beside_inverted_cell();
  void_from_boundary();
  for (const bool axisymmetric : {false, true})
    {
      reached_region(axisymmetric);
      fields_together(axisymmetric);
    }
  for (const bool hanging : {false, true})
    {
      uniform_state<2>(false, hanging);
      uniform_state<2>(true, hanging);
      uniform_state<3>(false, hanging);
    }
  for (const bool axisymmetric : {false, true})
    {
      linear_field(axisymmetric, CellRemap<2>::Reconstruction::linear, "unlimited");
      linear_field(axisymmetric, CellRemap<2>::Reconstruction::limited_linear, "limited");
    }

  const auto radius = [](const Point<2> &x) {
    return std::hypot(x[0] - 0.5, x[1] - 0.5);
  };
  const std::vector<std::pair<std::string, std::function<double(const Point<2> &)>>> fields = {
    {"Gaussian", [&](const Point<2> &x) { return 1. + std::exp(-std::pow(radius(x) / 0.15, 2)); }},
    {"cosine bump",
     [&](const Point<2> &x) {
       const double r = radius(x);
       return r < 0.3 ? 1. + std::pow(std::cos(M_PI * r / 0.6), 2) : 1.;
     }},
    {"step", [&](const Point<2> &x) { return radius(x) < 0.3 ? 2. : 1.; }}};
  for (const auto &[name, field] : fields)
    {
      std::vector<double> errors;
      for (const unsigned int n : {16u, 32u, 64u, 128u})
        errors.push_back(cyclic(n, field, name, true));
      std::ostringstream line;
      line << "cyclic " << name << ": L1 errors";
      for (const double e : errors)
        line << ' ' << e;
      const double order = std::log2(errors[2] / errors[3]);
      line << ", observed order of the last two " << order;
      if (name == "Gaussian")
        unit_check::expect(order >= 1.8, line.str() + " (>= 1.8)");
      else
        unit_check::expect(errors[3] < errors[2], line.str() + " (decreasing)");
    }
  return unit_check::exit_status();
}

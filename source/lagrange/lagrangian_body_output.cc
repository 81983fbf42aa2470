// Output, error norms and descriptions of LagrangianBody: everything that is
// not on the time-step path.
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/mapping_q1.h>
#include <deal.II/fe/mapping_q_eulerian.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <shism/lagrange/lagrangian_body.h>
#include <shism/material/fracture_model.h>

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

namespace shism
{
  using namespace dealii;

  template <int dim>
  std::string
  LagrangianBody<dim>::write_output(const std::string &directory,
                                    const unsigned int counter,
                                    const double       time,
                                    const std::string &tag) const
  {
    VectorType displacement(position);
    displacement -= reference_position;
    displacement.update_ghost_values();

    const unsigned int n_active = triangulation.n_active_cells();
    const char *names[] = {"density",
                           "pressure",
                           "von_mises",
                           "sigma_xx",
                           "sigma_yy",
                           "sigma_zz",
                           "sigma_xy",
                           "sigma_yz",
                           "sigma_xz",
                           "specific_internal_energy",
                           "artificial_viscosity",
                           "rank",
                           "level"};
    constexpr unsigned int n_fields = 13;
    std::vector<Vector<float>> fields(n_fields, Vector<float>(n_active));
    const float rank = Utilities::MPI::this_mpi_process(communicator);
    unsigned int c = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const unsigned int     a = cell_active_index[c];
        const SymmetricTensor<2, 3> &s = state.stress[c];
        const double p   = -trace(s) / 3.;
        const auto   dev = deviator(s);
        fields[0][a]     = state.density[c];
        fields[1][a]     = p;
        fields[2][a]     = std::sqrt(1.5 * (dev * dev));
        fields[3][a]     = s[0][0];
        fields[4][a]     = s[1][1];
        fields[5][a]     = s[2][2];
        fields[6][a]     = s[0][1];
        fields[7][a]     = s[1][2];
        fields[8][a]     = s[0][2];
        fields[9][a]     = state.specific_internal_energy[c];
        fields[10][a]    = state.artificial_viscosity[c];
        fields[11][a]    = rank;
        fields[12][a]    = cell->level();
        ++c;
      }

    MappingQEulerian<dim, VectorType> mapping(1, dof_handler, displacement);
    DataOut<dim>                      data_out;
    data_out.attach_dof_handler(dof_handler);
    const std::vector<DataComponentInterpretation::DataComponentInterpretation>
      vector_field(dim,
                   DataComponentInterpretation::component_is_part_of_vector);
    data_out.add_data_vector(velocity,
                             std::vector<std::string>(dim, "velocity"),
                             DataOut<dim>::type_dof_data,
                             vector_field);
    // the material's history variables (plastic strain, failure, ...)
    const std::vector<std::string> history_names = material->history_names();
    std::vector<Vector<float>>     history_fields(history_names.size(),
                                              Vector<float>(n_active));
    for (unsigned int c = 0; c < state.size(); ++c)
      for (unsigned int k = 0; k < history_names.size(); ++k)
        history_fields[k][cell_active_index[c]] =
          state.history[c * state.n_history + k];
    for (unsigned int k = 0; k < history_names.size(); ++k)
      data_out.add_data_vector(history_fields[k],
                               history_names[k],
                               DataOut<dim>::type_cell_data);
    data_out.add_data_vector(displacement,
                             std::vector<std::string>(dim, "displacement"),
                             DataOut<dim>::type_dof_data,
                             vector_field);
    for (unsigned int k = 0; k < n_fields; ++k)
      data_out.add_data_vector(fields[k], names[k], DataOut<dim>::type_cell_data);
    Vector<float> volume_fraction;
    if (has_void)
      {
        volume_fraction.reinit(n_active);
        for (unsigned int c = 0; c < state.size(); ++c)
          volume_fraction[cell_active_index[c]] = state.volume_fraction[c];
        data_out.add_data_vector(volume_fraction,
                                 "volume_fraction",
                                 DataOut<dim>::type_cell_data);
      }
    data_out.build_patches(mapping);
    DataOutBase::VtkFlags flags;
    flags.time  = time;
    flags.cycle = counter;
    // (deal.II's default, best_compression, took 3 % of a SHISM run at
    // 0.2 mm, for files 13 % smaller)
    flags.compression_level = DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(flags);
    return data_out.write_vtu_with_pvtu_record(directory + "/",
                                               body_name + tag,
                                               counter,
                                               communicator,
                                               4);
  }

  template <int dim>
  double
  LagrangianBody<dim>::compute_error(const std::string &field,
                                     Function<dim> &    exact,
                                     const std::string &norm_name,
                                     const bool         relative,
                                     const std::string &region,
                                     const double       time) const
  {
    exact.set_time(time);
    const VectorTools::NormType norm =
      norm_name == "L1" ? VectorTools::L1_norm :
      norm_name == "L2" ? VectorTools::L2_norm :
                          VectorTools::Linfty_norm;
    // norms over the reference configuration; in axisymmetry weighted by
    // 2 pi r, the measure of the volume of revolution
    FunctionParser<dim> weight(1);
    weight.initialize(dim == 2 ? "x,y" : "x,y,z",
                      geometry == Geometry::axisymmetric &&
                          norm != VectorTools::Linfty_norm ?
                        "(" + region + ")*2*pi*x" :
                        region,
                      {{"pi", M_PI}});
    const Function<dim> *w = &weight;
    FunctionParser<dim>  in_region(1);
    in_region.initialize(dim == 2 ? "x,y" : "x,y,z", region, {{"pi", M_PI}});

    if (field == "velocity" || field == "displacement")
      {
        VectorType u(position);
        if (field == "velocity")
          u = velocity;
        else
          u -= reference_position;
        u.update_ghost_values();
        const QGauss<dim> quadrature(3);
        Vector<double>    cellwise(triangulation.n_active_cells());
        auto              integrate = [&](const VectorType &vec) {
          VectorTools::integrate_difference(MappingQ1<dim>(),
                                            dof_handler,
                                            vec,
                                            exact,
                                            cellwise,
                                            quadrature,
                                            norm,
                                            w);
          return VectorTools::compute_global_error(triangulation, cellwise, norm);
        };
        const double error = integrate(u);
        if (!relative)
          return error;
        u = 0.;
        u.update_ghost_values();
        return error / integrate(u);
      }

    // cell fields: the cell value against the exact value at the cell's
    // reference centre, weighted by the cell's reference volume.
    // "density": one component; "stress": xx, yy, zz, xy[, yz, xz]
    // (axisymmetric: rr, zz, theta theta, rz)
    const unsigned int n = exact.n_components;
    const unsigned int map[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}};
    auto cell_value = [&](const unsigned int c, const unsigned int k) {
      return field == "density" ? state.density[c] :
                                  state.stress[c][map[k][0]][map[k][1]];
    };
    double         error = 0., reference = 0.;
    Vector<double> value(n);
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        const Point<dim> &X = cell_reference_centre[c];
        exact.vector_value(X, value);
        const double w      = in_region.value(X);
        const double volume = state.mass[c] / material->reference_density();
        for (unsigned int k = 0; k < n; ++k)
          {
            const double e = std::abs(cell_value(c, k) - value[k]);
            const double r = std::abs(value[k]);
            if (norm == VectorTools::Linfty_norm)
              error     = std::max(error, w * e),
              reference = std::max(reference, w * r);
            else if (norm == VectorTools::L1_norm)
              error += w * e * volume, reference += w * r * volume;
            else
              error += w * e * e * volume, reference += w * r * r * volume;
          }
      }
    if (norm == VectorTools::Linfty_norm)
      {
        error     = Utilities::MPI::max(error, communicator);
        reference = Utilities::MPI::max(reference, communicator);
      }
    else
      {
        error     = Utilities::MPI::sum(error, communicator);
        reference = Utilities::MPI::sum(reference, communicator);
        if (norm == VectorTools::L2_norm)
          error = std::sqrt(error), reference = std::sqrt(reference);
      }
    return relative ? error / reference : error;
  }

  template <int dim>
  double
  LagrangianBody<dim>::velocity_front(const double threshold) const
  {
    double front = -std::numeric_limits<double>::infinity();
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        double X[n_vertices][dim], v[n_vertices][dim];
        gather(c, eulerian ? position : reference_position, X);
        gather(c, velocity, v);
        for (unsigned int a = 0; a < n_vertices; ++a)
          if ((a & 1u) == 0)
            {
              const unsigned int b = a | 1u; // the neighbour along xi_0
              const double       fa = v[a][0] - threshold, fb = v[b][0] - threshold;
              if ((fa >= 0.) != (fb >= 0.))
                front = std::max(front,
                                 X[a][0] + fa / (fa - fb) * (X[b][0] - X[a][0]));
            }
      }
    return Utilities::MPI::max(front, communicator);
  }

  template <int dim>
  std::string
  LagrangianBody<dim>::plastic_strain_summary() const
  {
    const unsigned int k = history_index("plastic_strain");
    if (k == state.n_history)
      return "";
    double largest = 0.;
    for (unsigned int c = 0; c < state.size(); ++c)
      if (state.mass[c] > 0.)
        largest = std::max(largest, state.history[c * state.n_history + k]);
    largest = Utilities::MPI::max(largest, communicator);
    std::ostringstream s;
    s << std::setprecision(10) << "largest plastic strain of " << body_name << " = " << largest;
    return s.str();
  }

  template <int dim>
  std::string
  LagrangianBody<dim>::failure_summary() const
  {
    const unsigned int k = history_index("failed");
    if (k == state.n_history)
      return "";
    const unsigned int t_k   = history_index("failure_time");
    unsigned long long count = 0;
    double             x_min = std::numeric_limits<double>::infinity(),
           x_max = -x_min, first = x_min;
    for (unsigned int c = 0; c < state.size(); ++c)
      if (has_failed(state.history[c * state.n_history + k]))
        {
          ++count;
          x_min = std::min(x_min, cell_reference_centre[c][0]);
          x_max = std::max(x_max, cell_reference_centre[c][0]);
          if (t_k < state.n_history)
            first = std::min(first, state.history[c * state.n_history + t_k]);
        }
    count = Utilities::MPI::sum(count, communicator);
    x_min = Utilities::MPI::min(x_min, communicator);
    x_max = Utilities::MPI::max(x_max, communicator);
    first = Utilities::MPI::min(first, communicator);
    std::ostringstream s;
    s << std::setprecision(10) << "failed cells of " << body_name << " = " << count;
    if (count > 0)
      s << ", reference x in [" << x_min << ", " << x_max << "] m, first at t = "
        << first << " s";
    return s.str();
  }

  template <int dim>
  std::array<std::pair<double, double>, dim>
  LagrangianBody<dim>::current_extent() const
  {
    std::array<std::pair<double, double>, dim> box;
    for (unsigned int d = 0; d < dim; ++d)
      box[d] = {std::numeric_limits<double>::infinity(),
                -std::numeric_limits<double>::infinity()};
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        double x[n_vertices][dim];
        gather(c, position, x);
        if (has_void)
          {
            // the material of a body with void: each cell's range in x_d,
            // shrunk to its volume fraction from either side (exact for an
            // interface normal to x_d in a mesh of boxes); slivers below
            // the minimum volume fraction (debris without stress) left out
            const double phi = state.volume_fraction[c];
            if (!(phi >= minimum_volume_fraction))
              continue;
            for (unsigned int d = 0; d < dim; ++d)
              {
                double lo = x[0][d], hi = x[0][d];
                for (unsigned int k = 1; k < n_vertices; ++k)
                  {
                    lo = std::min(lo, x[k][d]);
                    hi = std::max(hi, x[k][d]);
                  }
                box[d].first  = std::min(box[d].first, hi - phi * (hi - lo));
                box[d].second = std::max(box[d].second, lo + phi * (hi - lo));
              }
            continue;
          }
        if (!(state.mass[c] > 0.))
          continue; // eroded
        for (unsigned int k = 0; k < n_vertices; ++k)
          for (unsigned int d = 0; d < dim; ++d)
            {
              box[d].first  = std::min(box[d].first, x[k][d]);
              box[d].second = std::max(box[d].second, x[k][d]);
            }
      }
    for (unsigned int d = 0; d < dim; ++d)
      {
        box[d].first  = Utilities::MPI::min(box[d].first, communicator);
        box[d].second = Utilities::MPI::max(box[d].second, communicator);
      }
    return box;
  }

  template <int dim>
  double
  LagrangianBody<dim>::minimal_cell_diameter() const
  {
    return GridTools::minimal_cell_diameter(triangulation);
  }

  template <int dim>
  double
  LagrangianBody<dim>::maximal_reference_cell_diameter() const
  {
    return GridTools::maximal_cell_diameter(triangulation);
  }

  template <int dim>
  std::vector<std::string>
  LagrangianBody<dim>::module_descriptions() const
  {
    std::vector<std::string> lines;
    std::ostringstream       s;
    s << "lagrangian body '" << body_name << "' (" << to_string(geometry)
      << ", Q1 one-point + Flanagan-Belytschko hourglass kappa = "
      << hourglass_coefficient;
    if (hourglass_stiffness > 0.)
      s << ", stiffness epsilon = " << hourglass_stiffness;
    s << "): " << triangulation.n_global_active_cells()
      << " cells, " << dof_handler.n_dofs() << " dofs, "
      << triangulation.n_global_levels() << " levels";
    lines.push_back(s.str());
    lines.push_back("  mesh: " + mesh_builder.description());
    lines.push_back("  material: " + material->description());
    lines.push_back("  boundary conditions: " + boundary_conditions.description());
    // settings that are allowed but rarely wanted are said as warnings
    // (doc/stability.md, "bad numerical settings")
    if (linear_viscosity > 0. || quadratic_viscosity > 0.)
      {
        std::ostringstream q;
        q << "  artificial viscosity: c_l = " << linear_viscosity
          << ", c_q = " << quadratic_viscosity;
        lines.push_back(q.str());
      }
    else
      lines.push_back("  artificial viscosity: off (warning: a shock rings and its "
                      "entropy is not produced; for smooth, elastic problems only)");
    if (!hourglass_control())
      lines.push_back("  hourglass control: off (warning: hourglass modes grow "
                      "unopposed; a long run inverts cells)");
    if (damping > 0.)
      {
        std::ostringstream a;
        a << "  mass-proportional damping: alpha = " << damping << " 1/s";
        lines.push_back(a.str());
      }
    if (Utilities::MPI::max(hanging_node_constraints.n_constraints(),
                            communicator) > 0)
      lines.push_back("  hanging-node constraints (local refinement)");
    if (eulerian)
      {
        const std::string reconstruction[] = {"first order", "linear", "limited linear"};
        std::ostringstream a;
        a << "  ALE: ";
        if (smoothed_band)
          {
            a << "Lagrangian boundary ids";
            for (const auto id : lagrangian_ids)
              a << ' ' << id;
            if (!prescribed_ids.empty())
              {
                a << ", prescribed boundary ids";
                for (const auto id : prescribed_ids)
                  a << ' ' << id;
                a << " (" << prescribed_references.size() << " nodes, "
                  << (prescribed_motion ? "placed by the scene" : "Prescribed displacement") << ")";
              }
            a << ", a band of " << band_width
              << " m placed by a harmonic map of the reference mesh (sparse LU), "
              << (band_covers_interior ?
                    "covering every interior node (warning: 'Band width' is wider than the "
                    "mesh, no Eulerian far field is left)" :
                    "Eulerian beyond");
          }
        else
          a << "Eulerian mesh";
        if (tracked)
          a << ", tracking the centre of mass of " << tracked->name();
        a << ", remap every " << remap_interval << " step(s), "
          << reconstruction[static_cast<int>(remap_reconstruction)]
          << " reconstruction; material region: " << material_region.description();
        if (has_void)
          a << "; mixed cells: " << to_string(mixed_cell_closure);
        lines.push_back(a.str());
      }
    return lines;
  }

  template <int dim>
  std::string
  LagrangianBody<dim>::material_summary() const
  {
    if (!has_void)
      return "";
    double       volume = 0.;
    Point<dim>   moment;
    unsigned int mixed   = 0;
    double       phi_min = 1., phi_max = 0.;
    for (unsigned int c = 0; c < state.size(); ++c)
      {
        const double     phi    = state.volume_fraction[c];
        const Point<dim> centre = cell_centre(c);
        volume += phi * state.volume[c];
        moment += phi * state.volume[c] * centre;
        mixed += phi > 1e-12 && phi < 1. - 1e-12;
        phi_min = std::min(phi_min, phi);
        phi_max = std::max(phi_max, phi);
      }
    // velocity range of the nodes that carry mass, per component
    std::array<double, dim> v_min, v_max;
    v_min.fill(std::numeric_limits<double>::infinity());
    v_max.fill(-std::numeric_limits<double>::infinity());
    for (unsigned int i = 0; i < inverse_mass.size(); ++i)
      if (mass.local_element(i) > 1e-12 * full_node_mass) // not debris (remap)
        {
          const unsigned int d = dof_component[i];
          v_min[d]             = std::min(v_min[d], velocity.local_element(i));
          v_max[d]             = std::max(v_max[d], velocity.local_element(i));
        }
    std::ostringstream s;
    s << std::setprecision(12) << "material of " << body_name
      << ": volume = " << volume << " m^3, centroid = (" << moment / volume
      << ") m, mixed cells = " << mixed << ", volume fraction in [" << phi_min
      << ", " << phi_max << "], velocity in";
    for (unsigned int d = 0; d < dim; ++d)
      s << " [" << v_min[d] << ", " << v_max[d] << "]";
    s << " m/s";
    if (chord_origin)
      {
        // chords along each axis through the origin point
        std::array<double, dim> chord{};
        for (unsigned int c = 0; c < state.size(); ++c)
          {
            double x[n_vertices][dim];
            gather(c, position, x);
            std::array<double, dim> lo, hi;
            for (unsigned int d = 0; d < dim; ++d)
              {
                lo[d] = hi[d] = x[0][d];
                for (unsigned int k = 1; k < n_vertices; ++k)
                  {
                    lo[d] = std::min(lo[d], x[k][d]);
                    hi[d] = std::max(hi[d], x[k][d]);
                  }
              }
            for (unsigned int d = 0; d < dim; ++d)
              {
                bool crossed = true;
                for (unsigned int j = 0; j < dim; ++j)
                  if (j != d)
                    crossed = crossed && lo[j] <= (*chord_origin)[j] && (*chord_origin)[j] < hi[j];
                if (crossed)
                  chord[d] += state.volume_fraction[c] * (hi[d] - lo[d]);
              }
          }
        s << "\nmaterial chords of " << body_name << " =";
        for (unsigned int d = 0; d < dim; ++d)
          s << ' ' << chord[d];
        s << " m";
      }
    return s.str();
  }

  template class LagrangianBody<2>;
  template class LagrangianBody<3>;
} // namespace shism

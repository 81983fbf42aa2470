#pragma once

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <shism/base/scene_file.h>
#include <shism/contact/contact_pair.h>
#include <shism/coupling/shism_coupling.h>
#include <shism/lagrange/lagrangian_body.h>

#include <memory>
#include <string>
#include <vector>

namespace shism
{
  /// What a finished run reports (for the summary and refinement studies).
  struct RunResult
  {
    bool         completed = false;
    unsigned int steps     = 0;
    double       time      = 0.;
    double       wall_seconds = 0.;       ///< the time loop
    double       grind_time   = 0.;       ///< s per zone per cycle
    unsigned long long cells  = 0;
    double       h            = 0.;       ///< largest reference cell diameter
    double       error        = -1.;      ///< against the exact solution
    double       energy_error = 0.;       ///< largest |relative| seen
    double       min_scaled_jacobian = 1.; ///< smallest over the history rows
  };

  /**
   * A scene: its bodies and contact pairs, the time loop (one global CFL
   * time step; each step: first half kick of every body, contact, the rest
   * of every body's step), output,
   * history, diagnostics, and the error against a declared exact solution.
   */
  template <int dim>
  class Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &      prm,
                       const std::vector<std::string> &body_names,
                       const std::vector<std::string> &contact_names);

    /// `extra_refinement` global levels on every body (refinement studies);
    /// `output_directory` overrides Output/Directory if not empty.
    Scene(SceneFile &        scene,
          unsigned int       extra_refinement,
          const std::string &output_directory,
          bool               verbose);

    RunResult
    run();

  private:
    void
    write_fields(unsigned int counter, double time, const std::string &tag);
    void
    print_modules() const;

    SceneFile &                                     scene;
    MPI_Comm                                        communicator;
    const unsigned int                              extra_refinement;
    const bool                                      verbose;
    std::vector<std::unique_ptr<LagrangianBody<dim>>> bodies;
    std::vector<std::unique_ptr<ContactPair<dim>>>    contacts;
    std::unique_ptr<ShismCoupling<dim>>               shism;

    double       end_time, cfl, min_dt, max_dt;
    unsigned int max_steps;
    std::string  output_directory;
    double       output_interval;
    bool         write_vtu;
    unsigned int history_interval;
    double       status_interval;
    double       energy_error_limit;
    unsigned int energy_check_start;

    std::string                                  error_field;
    std::string                                  error_body;
    std::string                                  error_norm;
    bool                                         error_relative = false;
    std::string                                  error_region;
    std::vector<double>                          front_thresholds;
    std::unique_ptr<dealii::Function<dim>>       exact_solution;

    /// per body: (time, pvtu file) for the PVD record
    std::vector<std::vector<std::pair<double, std::string>>> pvd_records;
  };
} // namespace shism

#include <deal.II/base/convergence_table.h>
#include <deal.II/base/mpi.h>

#include <shism/analysis/convergence_study.h>
#include <shism/base/input_error.h>
#include <shism/base/scene.h>
#include <shism/base/scene_file.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <vector>

namespace shism
{
  ConvergenceStudy::ConvergenceStudy(const std::string &             file,
                                     const unsigned int              levels,
                                     const std::vector<std::string> &settings_)
    : scene_file(file)
    , n_levels(levels)
    , settings(settings_)
  {}

  int
  ConvergenceStudy::run() const
  {
    const bool root = dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    std::vector<RunResult> results;
    std::string            directory;
    for (unsigned int level = 0; level < n_levels; ++level)
      {
        SceneFile scene(scene_file, settings);
        scene.prm.enter_subsection("Exact solution");
        const bool has_exact = scene.prm.get("Field") != "none";
        scene.prm.leave_subsection();
        if (!has_exact)
          throw InputError::for_entry(scene_file,
                                      "Exact solution",
                                      "Field",
                                      "a refinement study needs an exact solution",
                                      "velocity|displacement|stress");
        scene.prm.enter_subsection("Output");
        directory = scene.prm.get("Directory");
        scene.prm.leave_subsection();
        const std::string level_directory =
          directory + "/level-" + std::to_string(level);
        RunResult r;
        if (scene.geometry == Geometry::three_d)
          r = Scene<3>(scene, level, level_directory, false).run();
        else
          r = Scene<2>(scene, level, level_directory, false).run();
        results.push_back(r);
        if (root)
          std::cout << "level " << level << ": " << r.cells << " cells, "
                    << r.steps << " steps, error " << std::setprecision(6)
                    << r.error << ", " << r.wall_seconds << " s" << std::endl;
      }

    dealii::ConvergenceTable table;
    std::ofstream            csv;
    if (root)
      {
        csv.open(directory + "/convergence.csv");
        csv << "level,h,cells,steps,error,rate,wall_s\n";
      }
    for (unsigned int k = 0; k < results.size(); ++k)
      {
        const RunResult &r    = results[k];
        double           rate = 0.;
        const bool       has_rate = k > 0 && results[k - 1].error > 0. && r.error > 0.;
        if (has_rate)
          rate = std::log(results[k - 1].error / r.error) /
                 std::log(results[k - 1].h / r.h);
        table.add_value("level", k);
        table.add_value("h", r.h);
        table.add_value("cells", static_cast<unsigned int>(r.cells));
        table.add_value("steps", r.steps);
        table.add_value("error", r.error);
        table.add_value("rate", has_rate ? rate : 0.);
        table.add_value("wall_s", r.wall_seconds);
        if (root)
          {
            csv << std::setprecision(10) << k << ',' << r.h << ',' << r.cells
                << ',' << r.steps << ',' << r.error << ',';
            if (has_rate)
              csv << rate;
            csv << ',' << r.wall_seconds << '\n';
          }
      }
    table.set_scientific("h", true);
    table.set_scientific("error", true);
    table.set_precision("error", 4);
    table.set_precision("rate", 3);
    table.set_precision("wall_s", 3);
    if (root)
      {
        table.write_text(std::cout);
        std::cout << "convergence table written to " << directory
                  << "/convergence.csv" << std::endl;
      }
    return 0;
  }
} // namespace shism

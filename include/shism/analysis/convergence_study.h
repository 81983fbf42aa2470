#pragma once

#include <string>
#include <vector>

namespace shism
{
  /**
   * Run a scene with an exact solution at `n_levels` successive global
   * refinements (level k adds k to every body's 'Global refinement') and
   * report error against run time: a deal.II ConvergenceTable on screen and
   * <output>/convergence.csv with the columns
   * level,h,cells,steps,error,rate,wall_s.
   */
  class ConvergenceStudy
  {
  public:
    ConvergenceStudy(const std::string &             scene_file,
                     unsigned int                    n_levels,
                     const std::vector<std::string> &settings = {});

    /// Returns the process exit status.
    int
    run() const;

  private:
    std::string              scene_file;
    unsigned int             n_levels;
    std::vector<std::string> settings;
  };
} // namespace shism

// The strength of a cell whose 'failed' history is a share, as a remap
// leaves it (include/shism/material/fracture_model.h, has_failed): 6061-T6
// with a pressure cutoff (prm/forrestal/common.prm's block), one cell
// sheared at 1e4/s for 1 us from rest with the failed share set to 0, 0.3,
// 0.49, 0.5 and 1. Below one half the cell is intact: its shear stress
// G gamma_dot t (276 MPa at 1 us) is capped by the yield stress, Y / sqrt(3)
// = 167 MPa. From one half on it is failed and carries none. (The first version took any nonzero share as
// failed: after the first fracture in the Forrestal plate the remap's
// mixing took the strength out of the cells around the nose within a few
// steps, and the plate let the rod go.)

#include "../unit_check.h"
#include "plate_material.h"

#include <cmath>
#include <string>

using namespace shism;
using unit_check::check;

int
main()
{
  const auto   model = plate_material("failed_share");
  const auto   names = model->history_names();
  unsigned int failed = 0;
  while (failed < names.size() && names[failed] != "failed")
    ++failed;
  unit_check::expect(failed < names.size(), "the solid with a pressure cutoff has a 'failed' history");
  if (failed == names.size())
    return unit_check::exit_status();

  const double G = 27.6e9, rate = 1e4, dt = 1e-8;
  const unsigned int n_steps = 100;
  for (const double share : {0., 0.3, 0.49, 0.5, 1.})
    {
      CellState state;
      state.n_history = names.size();
      state.resize(1);
      state.density[0] = model->reference_density();
      state.mass[0]    = state.density[0];
      state.volume[0]  = 1.;
      model->initialize(state);
      state.history_of(0)[failed] = share;
      StepKinematics kinematics;
      kinematics.resize(1);
      kinematics.dt                        = dt;
      kinematics.midpoint_volume[0]        = 1.;
      kinematics.rate_of_deformation[0][0][1] = 0.5 * rate; // simple shear, gamma_dot = rate
      for (unsigned int k = 1; k <= n_steps; ++k)
        {
          kinematics.time = k * dt;
          model->update(kinematics, state);
        }
      const double expected = share < 0.5 ? std::min(G * rate * n_steps * dt, 0.29e9 / std::sqrt(3.)) : 0.;
      check("shear stress with a failed share of " + std::to_string(share) + ", Pa",
            state.stress[0][0][1], expected, 1e-9 * G * rate * n_steps * dt);
    }
  return unit_check::exit_status();
}

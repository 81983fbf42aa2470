// MaterialModel::zero_pressure_density(e), the density a mixed cell's
// material relaxes to before its void opens (ALE/Mixed-cell relaxation =
// zero pressure), for the Forrestal plate's 6061-T6 (prm/forrestal/
// common.prm's block: Mie-Grueneisen, J2; plate_material.h). In expansion
// the reference is linear, p = rho0 c0^2 eta + Gamma0 rho0 e with
// eta = 1 - rho0 / rho, so
// p = 0 at rho = rho0 / (1 + Gamma0 e / c0^2) exactly; cold or cooled
// material (e <= 0) stays at rho0.

#include "../unit_check.h"
#include "plate_material.h"

#include <shism/material/mie_gruneisen.h>

#include <cmath>
#include <string>

using namespace shism;
using unit_check::check;

int
main()
{
  const auto   model = plate_material("zero_pressure_density");
  const double rho0 = 2703., c0 = 5240., gamma0 = 1.97;
  MieGruneisen eos(c0, 1.40, gamma0);
  eos.set_reference_density(rho0);

  for (const double e : {-1e4, 0.})
    check("zero-pressure density at e = " + std::to_string(e) + " J/kg (cold: rho0), kg/m^3",
          model->zero_pressure_density(e), rho0, 0.);
  for (const double e : {1e3, 1e5, 1e6})
    {
      const double rho = model->zero_pressure_density(e);
      check("zero-pressure density at e = " + std::to_string(e) + " J/kg, kg/m^3",
            rho, rho0 / (1. + gamma0 * e / (c0 * c0)), 1e-12 * rho0);
      check("  pressure there, Pa", eos.pressure(rho, e), 0., 1e-9 * gamma0 * rho0 * e);
    }

  return unit_check::exit_status();
}

#include <shism/base/input_error.h>
#include <shism/material/hypoelastic.h>
#include <shism/material/objective_rotation.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <sstream>

namespace shism
{
  Hypoelastic::Hypoelastic(const double density,
                           const double youngs_modulus,
                           const double poisson_ratio)
    : rho0(density)
    , lambda(youngs_modulus * poisson_ratio /
             ((1. + poisson_ratio) * (1. - 2. * poisson_ratio)))
    , mu(youngs_modulus / (2. * (1. + poisson_ratio)))
  {}

  void
  Hypoelastic::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.declare_entry("Density",
                      "1",
                      dealii::Patterns::Double(),
                      "Reference density rho0, kg/m^3; > 0.");
    prm.declare_entry("Young's modulus",
                      "1",
                      dealii::Patterns::Double(),
                      "Young's modulus E, Pa; > 0.");
    prm.declare_entry("Poisson's ratio",
                      "0.25",
                      dealii::Patterns::Double(),
                      "Poisson's ratio nu, dimensionless; in (-1, 0.5).");
  }

  std::unique_ptr<MaterialModel>
  Hypoelastic::create(dealii::ParameterHandler &prm,
                      const ParameterContext &  context)
  {
    const double rho = prm.get_double("Density");
    const double E   = prm.get_double("Young's modulus");
    const double nu  = prm.get_double("Poisson's ratio");
    auto         check = [&](const bool   ok,
                     const char * entry,
                     const double value,
                     const char * range) {
      require(ok,
              context,
              entry,
              "impossible value " + dealii::Utilities::to_string(value),
              range);
    };
    check(rho > 0. && std::isfinite(rho), "Density", rho, "rho0 > 0 kg/m^3");
    check(E > 0. && std::isfinite(E), "Young's modulus", E, "E > 0 Pa");
    check(nu > -1. && nu < 0.5, "Poisson's ratio", nu, "-1 < nu < 0.5");
    return std::make_unique<Hypoelastic>(rho, E, nu);
  }

  void
  Hypoelastic::update(const StepKinematics &kinematics, CellState &state) const
  {
    const double dt = kinematics.dt;
    const auto   I  = dealii::unit_symmetric_tensor<3>();
    for (std::size_t c = 0; c < state.size(); ++c)
      {
        if (kinematics.is_empty(c))
          continue;
        const SymmetricTensor<2, 3> &D   = kinematics.rate_of_deformation[c];
        state.stress[c] = rotate_jaumann(state.stress[c], kinematics.spin[c], dt) +
                          dt * (lambda * dealii::trace(D) * I + 2. * mu * D);
      }
    compute_wave_speed(state);
  }

  void
  Hypoelastic::initialize(CellState &state) const
  {
    compute_wave_speed(state);
  }

  void
  Hypoelastic::compute_wave_speed(CellState &state) const
  {
    const double modulus = lambda + 2. * mu;
    for (std::size_t c = 0; c < state.size(); ++c)
      state.wave_speed[c] = std::sqrt(modulus / state.density[c]);
  }

  std::string
  Hypoelastic::description() const
  {
    std::ostringstream s;
    s << "hypoelastic (Jaumann rate, Hughes-Winget), rho0 = " << rho0
      << " kg/m^3, lambda = " << lambda << " Pa, mu = " << mu << " Pa";
    return s.str();
  }

  SHISM_REGISTER_PLUGIN(MaterialModel, Hypoelastic, "hypoelastic")
} // namespace shism

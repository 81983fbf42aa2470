#include <shism/analysis/cavity_expansion_perforation.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace shism
{
  CavityExpansionPerforation::CavityExpansionPerforation(const Parameters &parameters)
    : p(parameters)
  {
    auto require = [](const bool ok, const std::string &what) {
      if (!ok)
        throw std::invalid_argument("cavity-expansion perforation model: " + what);
    };
    require(p.rod_mass > 0., "the rod mass must be positive");
    require(p.shank_radius > 0., "the shank radius must be positive");
    require(p.half_angle > 0. && p.half_angle < M_PI / 2,
            "the nose half-angle must lie in (0, pi/2)");
    require(p.plate_thickness > 0., "the plate thickness must be positive");
    require(p.target_density > 0., "the target density must be positive");
    require(p.cavity_strength >= 0., "the cavity strength must be >= 0");
    require(p.inertia_factor > 0., "the inertia factor beta must be positive");
    require(p.friction >= 0., "the friction coefficient must be >= 0");
    tan_phi     = std::tan(p.half_angle);
    nose_length = p.shank_radius / tan_phi;
  }

  double
  CavityExpansionPerforation::cylindrical_cavity_strength(const double yield_stress,
                                                          const double youngs_modulus)
  {
    return yield_stress / std::sqrt(3.) *
           (1. + std::log(youngs_modulus / (std::sqrt(3.) * yield_stress)));
  }

  double
  CavityExpansionPerforation::plug_mass() const
  {
    return p.target_density * M_PI * p.shank_radius * p.shank_radius * p.plate_thickness;
  }

  double
  CavityExpansionPerforation::kappa() const
  {
    return plug_mass() / p.rod_mass * p.inertia_factor * tan_phi * tan_phi *
           (1. + p.friction / tan_phi);
  }

  double
  CavityExpansionPerforation::ballistic_limit() const
  {
    return std::sqrt(p.cavity_strength * std::expm1(2. * kappa()) /
                     (p.inertia_factor * p.target_density * tan_phi * tan_phi));
  }

  double
  CavityExpansionPerforation::residual_velocity(const double striking_velocity) const
  {
    const double v_bl = ballistic_limit();
    if (striking_velocity <= v_bl)
      return 0.;
    return std::sqrt((striking_velocity * striking_velocity - v_bl * v_bl) *
                     std::exp(-2. * kappa()));
  }

  double
  CavityExpansionPerforation::contact_weight(const double z) const
  {
    // nose coordinates s = z - zeta of the slices 0 <= zeta <= h on the cone
    const double s_lo = std::max(0., z - p.plate_thickness);
    const double s_hi = std::min(nose_length, z);
    if (s_hi <= s_lo)
      return 0.;
    return M_PI * tan_phi * tan_phi * (s_hi * s_hi - s_lo * s_lo);
  }

  double
  CavityExpansionPerforation::nose_force(const double z, const double v) const
  {
    const double normal_stress =
      p.cavity_strength + p.inertia_factor * p.target_density * std::pow(v * tan_phi, 2);
    return (1. + p.friction / tan_phi) * normal_stress * contact_weight(z);
  }

  double
  CavityExpansionPerforation::integrate_residual_velocity(const double       striking_velocity,
                                                          const unsigned int n_steps) const
  {
    // d(V^2)/dz = -2 F(z, V) / m; the rod stops where V^2 reaches 0
    const double length = p.plate_thickness + nose_length;
    const double dz     = length / n_steps;
    auto         rate   = [&](const double z, const double u) {
      return -2. * nose_force(z, std::sqrt(std::max(u, 0.))) / p.rod_mass;
    };
    double u = striking_velocity * striking_velocity;
    for (unsigned int i = 0; i < n_steps; ++i)
      {
        const double z  = i * dz;
        const double k1 = rate(z, u);
        const double k2 = rate(z + 0.5 * dz, u + 0.5 * dz * k1);
        const double k3 = rate(z + 0.5 * dz, u + 0.5 * dz * k2);
        const double k4 = rate(z + dz, u + dz * k3);
        u += dz / 6. * (k1 + 2. * k2 + 2. * k3 + k4);
        if (u <= 0.)
          return 0.;
      }
    return std::sqrt(u);
  }
} // namespace shism

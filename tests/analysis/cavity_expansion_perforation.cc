// The cavity-expansion perforation model (Forrestal et al. 1987): the closed
// form against a direct integration of the equation of motion through the
// plate slices, the integral of the contact weight (pi a^2 h), the
// energy-balance limit for small kappa, sigma_s of 6061-T651 (about
// 0.95 GPa, ../shared/validation/forrestal.md), and the reference geometry
// against the seed's calculated column, V_r = 0.9895 (V_s^2 - 225.2^2)^(1/2).

#include "../unit_check.h"

#include <shism/analysis/cavity_expansion_perforation.h>

#include <cmath>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>

namespace
{
  using namespace unit_check;
  using Model = shism::CavityExpansionPerforation;

  // the reference rod and plate of ../shared/validation/forrestal.md
  Model::Parameters
  reference(const double beta, const double mu)
  {
    Model::Parameters p;
    p.rod_mass        = 18.9e-3;
    p.shank_radius    = 0.5 * 7.11e-3;
    p.half_angle      = 21. * M_PI / 180.;
    p.plate_thickness = 12.7e-3;
    p.target_density  = 2703.;
    p.cavity_strength = Model::cylindrical_cavity_strength(276e6, 68.9e9);
    p.inertia_factor  = beta;
    p.friction        = mu;
    return p;
  }
} // namespace

int
main()
{
  try
    {
      const double sigma_s = Model::cylindrical_cavity_strength(276e6, 68.9e9);
      check("sigma_s of 6061-T651, GPa", sigma_s / 1e9, 0.95, 0.01);

      for (const double mu : {0., 0.1})
        {
          const Model        model(reference(1., mu));
          const std::string  tag = " (beta 1, mu " + std::to_string(mu).substr(0, 3) + ")";
          // the contact weight integrates to pi a^2 h (Simpson, the kinks at
          // z = L and z = h on nodes: 2 n intervals over h + L with n large)
          const double a = 0.5 * 7.11e-3, h = 12.7e-3, L = a / std::tan(21. * M_PI / 180.);
          const unsigned int n = 200000;
          double             integral = 0.;
          for (unsigned int i = 0; i <= n; ++i)
            {
              const double z = (h + L) * i / n;
              integral += (i == 0 || i == n ? 1. : i % 2 ? 4. : 2.) * model.contact_weight(z);
            }
          integral *= (h + L) / n / 3.;
          check("integral of G over the perforation / (pi a^2 h)" + tag,
                integral / (M_PI * a * a * h),
                1.,
                1e-8);
          for (const double v_s : {300., 479., 892., 1195.})
            {
              const double closed = model.residual_velocity(v_s);
              const double coarse = model.integrate_residual_velocity(v_s, 2000);
              const double fine   = model.integrate_residual_velocity(v_s, 20000);
              check("V_r at " + std::to_string(int(v_s)) + " m/s, integrated / closed form" + tag,
                    fine / closed,
                    1.,
                    1e-9);
              // the kinks of G make the step error second order: 100 x
              // smaller for 10 x more steps
              expect(std::abs(fine - closed) < 0.02 * std::abs(coarse - closed) + 1e-12,
                     "integration error falls with the step" + tag);
            }
          const double v_bl = model.ballistic_limit();
          check("integrated V_r just below V_bl" + tag,
                model.integrate_residual_velocity(0.999 * v_bl, 20000),
                0.,
                0.);
          check("closed-form V_r at V_bl" + tag, model.residual_velocity(v_bl), 0., 0.);
        }

      // small kappa: 1/2 m V_bl^2 = pi a^2 h sigma_s (1 + mu cot phi)
      {
        auto p           = reference(1., 0.2);
        p.target_density = 1e-3 * p.target_density; // kappa ~ 1e-5
        const Model  model(p);
        const double energy = M_PI * p.shank_radius * p.shank_radius * p.plate_thickness *
                              p.cavity_strength * (1. + p.friction / std::tan(p.half_angle));
        check("small kappa: 1/2 m V_bl^2 / energy balance",
              0.5 * p.rod_mass * std::pow(model.ballistic_limit(), 2) / energy,
              1.,
              1e-4);
      }

      // the reference geometry with beta = 1, mu = 0 against the fit of the
      // seed's calculated column, V_r = 0.9895 (V_s^2 - 225.2^2)^(1/2)
      {
        const Model model(reference(1., 0.));
        check("e^(-kappa) against the seed's 0.9895", std::exp(-model.kappa()), 0.9895, 1e-3);
        check("V_bl against the seed's 225.2 m/s", model.ballistic_limit(), 225.2, 3.);
      }

      bool rejected = false;
      try
        {
          auto p       = reference(1., 0.);
          p.half_angle = 0.;
          Model model(p);
        }
      catch (const std::invalid_argument &e)
        {
          rejected = std::string(e.what()).find("half-angle") != std::string::npos;
        }
      expect(rejected, "a zero half-angle is rejected, naming the half-angle");
    }
  catch (const std::exception &e)
    {
      std::cout << "exception: " << e.what() << std::endl;
      return 1;
    }
  return exit_status();
}

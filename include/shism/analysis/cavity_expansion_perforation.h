#pragma once

namespace shism
{
  /**
   * The analytic perforation model of Forrestal, Rosenberg, Luk & Bless,
   * "Perforation of aluminum plates with conical-nosed rods", J. Appl.
   * Mech. 54 (1987) 230-232, as written in ../shared/validation/forrestal.md:
   * a rigid rod with a conical nose (half-angle phi, shank radius a) passes
   * through a plate of thickness h; each plate slice opens as a cylindrical
   * cavity whose radius follows the local nose radius, so that its wall
   * moves at V tan(phi) and presses on the nose with
   *   sigma_n = sigma_s + beta rho_t (V tan phi)^2,
   * with Coulomb friction mu along the nose. A slice at depth zeta with the
   * tip at depth z meets the nose at radius r = (z - zeta) tan(phi) while
   * 0 <= z - zeta <= L = a / tan(phi); its axial force on the rod is
   * 2 pi r tan(phi) (1 + mu cot(phi)) sigma_n d zeta. Summed over the slices,
   *   m V dV/dz = -(1 + mu cot phi) (sigma_s + beta rho_t V^2 tan^2 phi) G(z),
   *   G(z) = pi tan^2(phi) (s_hi^2 - s_lo^2), s in [max(0, z - h), min(L, z)],
   * which is linear in V^2 and integrates over 0 <= z <= h + L (the integral
   * of G is pi a^2 h) to
   *   V_r^2 = (V_s^2 - V_bl^2) e^(-2 kappa),
   *   V_bl^2 = sigma_s (e^(2 kappa) - 1) / (beta rho_t tan^2 phi),
   *   kappa = (m_p / m) beta tan^2(phi) (1 + mu cot phi), m_p = rho_t pi a^2 h.
   *
   * SI units; the half-angle in radians.
   */
  class CavityExpansionPerforation
  {
  public:
    struct Parameters
    {
      double rod_mass;        ///< m, kg
      double shank_radius;    ///< a, m
      double half_angle;      ///< phi of the conical nose, rad
      double plate_thickness; ///< h, m
      double target_density;  ///< rho_t, kg/m^3
      double cavity_strength; ///< sigma_s, Pa
      double inertia_factor;  ///< beta
      double friction;        ///< mu
    };

    /// Check the parameters (positive sizes, 0 < phi < pi/2, mu >= 0);
    /// throws std::invalid_argument naming the first bad one.
    explicit CavityExpansionPerforation(const Parameters &parameters);

    /// The quasi-static cylindrical cavity-expansion stress of an
    /// elastic-perfectly plastic, incompressible von Mises material in plane
    /// strain: sigma_s = (Y / sqrt 3) [1 + ln(E / (sqrt 3 Y))] (Forrestal
    /// et al. 1987; Hill, "The Mathematical Theory of Plasticity", 1950).
    static double
    cylindrical_cavity_strength(double yield_stress, double youngs_modulus);

    /// kappa of the closed form.
    double
    kappa() const;

    /// The mass of the plug the rod's shank cross-section cuts out,
    /// m_p = rho_t pi a^2 h, kg.
    double
    plug_mass() const;

    /// V_bl, m/s.
    double
    ballistic_limit() const;

    /// V_r of the closed form at striking speed V_s (0 at or below V_bl).
    double
    residual_velocity(double striking_velocity) const;

    /// The slices' geometric weight G(z) at tip depth z, m^2 per m of
    /// travel.
    double
    contact_weight(double tip_depth) const;

    /// The axial force on the nose at tip depth z and speed V, N.
    double
    nose_force(double tip_depth, double velocity) const;

    /// V_r by integrating m V dV/dz = -F(z, V) through the slices with
    /// `n_steps` classical Runge-Kutta steps in V^2 over 0 <= z <= h + L;
    /// 0 if the rod stops. An independent check of the closed form.
    double
    integrate_residual_velocity(double striking_velocity, unsigned int n_steps) const;

  private:
    Parameters p;
    double     tan_phi;
    double     nose_length;
  };
} // namespace shism

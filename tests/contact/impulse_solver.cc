// The contact impulse solver on small problems with closed-form answers:
// two free nodes meeting (momentum, closed gap, no pull), a node sliding on a
// rigid wall (the Coulomb cone: slip at mu lambda_n, stick below it), and the
// penalty impulse.

#include <shism/contact/contact_impulse_solver.h>

#include "../unit_check.h"

using namespace shism;
using Constraint = ContactConstraint<2>;

namespace
{
  /// Node 0 (the slave) against node 1 (the master point) along n = (0, 1),
  /// or against a rigid wall when `rigid`.
  Constraint
  make_constraint(const double gap, const bool rigid)
  {
    Constraint c;
    c.entries = {{0, 1.}};
    if (!rigid)
      c.entries.emplace_back(1, -1.);
    c.normal[1]      = 1.;
    c.tangents[0][0] = -1.;
    c.gap            = gap;
    c.tolerance      = 1e-6;
    return c;
  }
} // namespace

int
main()
{
  using unit_check::check;
  const double dt = 1e-3;

  // Two free nodes (masses 1 and 3) approaching at 1 m/s, the gap 4e-4 m
  // closing by 1e-3 m over the step: the projection leaves the end-of-step
  // gap zero, conserves momentum, and the relative velocity is -gap / dt.
  {
    std::vector<double>     v = {0., -0.25, 0., 0.75}; // [node * 2 + d]
    std::vector<double>     inverse_mass = {1., 1., 1. / 3., 1. / 3.};
    std::vector<Constraint> cs = {make_constraint(4e-4 - 1e-3, false)};
    const auto stats = ContactImpulseSolver<2>::project(cs, v, inverse_mass, dt, 1e-3, 50);
    const double relative = v[1] - v[3];
    check("two nodes: end-of-step gap", 4e-4 - 1e-3 + dt * (relative + 1.), 0., 1e-15);
    check("two nodes: momentum", v[1] + 3. * v[3], -0.25 + 3. * 0.75, 1e-14);
    check("two nodes: impulse", cs[0].normal_impulse, 0.75 * (1e-3 - 4e-4) / dt * 1., 1e-12);
    unit_check::expect(stats.converged && stats.sweeps <= 2,
                       "two nodes: one sweep solves one constraint");
  }

  // Separating nodes get no impulse (no tension).
  {
    std::vector<double>     v = {0., 1., 0., -1.};
    std::vector<double>     inverse_mass(4, 1.);
    std::vector<Constraint> cs = {make_constraint(0., false)};
    ContactImpulseSolver<2>::project(cs, v, inverse_mass, dt, 1e-3, 50);
    check("separating: impulse", cs[0].normal_impulse, 0., 0.);
    check("separating: velocity unchanged", v[1], 1., 0.);
  }

  // A node (mass 2) moving at (3, -1) m/s onto a rigid wall y = 0 from the
  // gap 0: lambda_n = m * 1 = 2. With mu = 0.25 the cone allows 0.5 N s of
  // the 6 N s needed to stop it: it slips, 3 - 0.25 * 1 = 2.75 m/s. With
  // mu = 5 (cone 10 N s) it sticks.
  for (const double mu : {0.25, 5.})
    {
      std::vector<double>     v = {3., -1.};
      std::vector<double>     inverse_mass = {0.5, 0.5};
      std::vector<Constraint> cs = {make_constraint(-dt * 1., true)};
      cs[0].friction = mu;
      ContactImpulseSolver<2>::project(cs, v, inverse_mass, dt, 1e-3, 50);
      const std::string what = mu < 1. ? "slip" : "stick";
      check(what + ": normal impulse", cs[0].normal_impulse, 2., 1e-12);
      check(what + ": normal velocity", v[1], 0., 1e-12);
      check(what + ": tangential velocity", v[0], mu < 1. ? 2.75 : 0., 1e-12);
      check(what + ": |tangential impulse| <= mu lambda_n",
            std::abs(cs[0].tangential_impulse[0]),
            mu < 1. ? mu * 2. : 6.,
            1e-12);
    }

  // Penalty: the impulse dt k (-g), not more.
  {
    std::vector<double>     v = {0., -1.};
    std::vector<double>     inverse_mass = {1., 1.};
    std::vector<Constraint> cs = {make_constraint(-2e-6, true)};
    cs[0].penalty_stiffness = 1e3;
    ContactImpulseSolver<2>::penalty(cs, v, inverse_mass, dt);
    check("penalty: impulse", cs[0].normal_impulse, dt * 1e3 * 2e-6, 1e-18);
    check("penalty: velocity", v[1], -1. + dt * 1e3 * 2e-6, 1e-15);
  }
  return unit_check::exit_status();
}

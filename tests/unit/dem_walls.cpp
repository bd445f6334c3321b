// Walls: a moving plane travels at its set velocity; a servo plane holds its target
// stress (oedometric compression of a frictional packing); the energy ledger
// balances with damping, friction and gravity.
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <pendular/dem/lattice.hpp>
#include <pendular/dem/simulation.hpp>

using namespace pendular;
using lsd = force::linear_spring_dashpot<double>;
using M = dem::model<lsd, dem::friction<double>, dem::no_capillary, dem::no_viscous, dem::gravity<double>>;

namespace {
dem::box<double> column_box() {
  dem::box<double> b;
  b.hi[0] = b.hi[1] = 6 * 1.1e-3;
  b.hi[2] = 20e-3;
  b.periodic[0] = b.periodic[1] = true;
  return b;
}
}  // namespace

TEST_CASE("a servo wall holds its target stress; a moving wall moves at its velocity") {
  const lsd law(1000, 2000.0 / 7, force::damping_kind::mass_weighted, 8820, 4410);
  M model(law, dem::friction<double>(0.5), {}, {}, dem::gravity<double>(0, 0, 0));
  dem::simulation<M> sim(model, column_box(), 2e-6, 2e-4);
  const double o[3] = {0.55e-3, 0.55e-3, 0.6e-3}, v[3] = {0, 0, 0};
  for (const auto& x : dem::cubic_lattice(6, 6, 6, 1.1e-3, o)) sim.add_sphere(x.data(), v, 5e-4, 2500);
  const double p0[3] = {0, 0, 0}, nz[3] = {0, 0, 1};
  sim.add_wall(dem::wall<double>::fixed_plane(p0, nz));
  const double A = sim.domain().length(0) * sim.domain().length(1);
  const double sigma = 200.0;  // Pa: 8.7e-3 N on the lid
  const double pt[3] = {0, 0, 7.2e-3}, nd[3] = {0, 0, -1};
  sim.add_wall(dem::wall<double>::servo_plane(pt, nd, sigma, A, 2.0, 0.05));
  sim.prepare();
  sim.run(150000);  // 0.3 s
  double mean = 0, floor_mean = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    sim.step();
    mean += sim.walls()[1].normal_force / n;
    floor_mean += sim.walls()[0].normal_force / n;
  }
  CHECK(mean == pendular_test::approx(sigma * A).epsilon(0.01));
  CHECK(floor_mean == pendular_test::approx(sigma * A).epsilon(0.01));  // no gravity: the floor carries the lid
  CHECK(sim.walls()[1].point[2] < 7.2e-3);                          // the lid came down

  // a moving wall: point(t) = point(0) + v t exactly (to round-off)
  const double q[3] = {0, 0, 15e-3}, vw[3] = {0, 0, -0.01};
  dem::simulation<M> s2(model, column_box(), 2e-6, 2e-4);
  s2.add_sphere(o, v, 5e-4, 2500);
  s2.add_wall(dem::wall<double>::moving_plane(q, nd, vw));
  s2.prepare();
  s2.run(1000);
  CHECK(s2.walls()[0].point[2] == pendular_test::approx(15e-3 - 0.01 * 1000 * 2e-6).epsilon(1e-12));
}

TEST_CASE("energy ledger: a damped frictional column settling under gravity balances") {
  const lsd law(1000, 2000.0 / 7, force::damping_kind::mass_weighted, 8820, 4410);
  M model(law, dem::friction<double>(0.5), {}, {}, dem::gravity<double>(0, 0, -9.81));
  dem::simulation<M> sim(model, column_box(), 2e-6, 2e-4);
  const double o[3] = {0.55e-3, 0.55e-3, 0.6e-3};
  unsigned seed = 11;
  for (const auto& x : dem::cubic_lattice(6, 6, 6, 1.1e-3, o)) {
    seed = seed * 1103515245u + 12345u;
    const double v[3] = {0.1 * (double((seed >> 8) & 255) / 255 - 0.5), 0.05, 0};
    sim.add_sphere(x.data(), v, 5e-4, 2500);
  }
  const double p0[3] = {0, 0, 0}, nz[3] = {0, 0, 1};
  sim.add_wall(dem::wall<double>::fixed_plane(p0, nz));
  sim.prepare();
  const auto e0 = sim.ledger();
  sim.run(60000);
  const auto e1 = sim.ledger();
  const double released = e0.gravitational - e1.gravitational;  // potential energy released
  CHECK(released > 0);
  CHECK(e1.damping > 0.1 * released);
  CHECK(e1.friction > 0);
  // balance: (total now - total at start) relative to the energy that changed hands.
  // The dashpots act on half-step velocities, so the ledger is first order in
  // gamma_n dt (= 0.018 here) on the part that goes through them: measured 0.26 %;
  // a missing or doubled term (damping or friction) would show as > 30 %.
  CHECK(std::abs(e1.total() - e0.total()) < 5e-3 * (released + e0.kinetic));
  MESSAGE("ledger: released " << released << " J, damping " << e1.damping << ", friction " << e1.friction
                              << ", imbalance " << (e1.total() - e0.total()) / (released + e0.kinetic));
}

// The stepper against exact results: head-on restitution of the linear
// spring-dashpot, energy conservation without dissipation, a block and a sphere on
// an incline (Coulomb), and the critical time-step check.
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <pendular/core/error.hpp>
#include <pendular/dem/lattice.hpp>
#include <pendular/dem/simulation.hpp>
#include <pendular/force/contact/hertz.hpp>
#include <string>

using namespace pendular;
using force::damping_kind;
using lsd = force::linear_spring_dashpot<double>;

namespace {
dem::box<double> open_box(double L) {
  dem::box<double> b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = -L;
    b.hi[d] = L;
  }
  return b;
}
}  // namespace

TEST_CASE("head-on collision: restitution of the linear spring-dashpot (exp(-pi zeta / sqrt(1 - zeta^2)))") {
  const double R = 5e-4, rho = 2500, m = rho * 4.0 / 3 * M_PI * R * R * R;
  const lsd law(1000, 0, damping_kind::mass_weighted, 8820, 0);
  const double meff = m / 2, zeta = 8820 * meff / (2 * std::sqrt(1000 * meff));
  const double e_exact = std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta));
  const double tc = M_PI / std::sqrt(1000 / meff) / std::sqrt(1 - zeta * zeta);
  for (double v : {0.05, 0.5}) {
    dem::simulation<dem::model<lsd>> sim(dem::model<lsd>(law), open_box(0.01), tc / 2000, 1e-4);
    const double x1[3] = {-R - 1e-6, 0, 0}, x2[3] = {R + 1e-6, 0, 0};
    const double v1[3] = {v, 0, 0}, v2[3] = {-v, 0, 0};
    sim.add_sphere(x1, v1, R, rho);
    sim.add_sphere(x2, v2, R, rho);
    sim.prepare();
    sim.run(static_cast<std::uint64_t>(2.0 * tc / sim.dt()) + 200);
    const auto& p = sim.spheres();
    CHECK(sim.contact_count() == 0);
    const double e = (p.vx[1] - p.vx[0]) / (2 * v);
    CHECK(e == pendular_test::approx(e_exact).epsilon(2e-3));
    CHECK(std::abs(p.vx[0] + p.vx[1]) <= 1e-12 * v);  // momentum, against the approach speed
  }
}

TEST_CASE("energy is conserved without damping or friction (periodic gas of 64 spheres)") {
  const double R = 5e-4, rho = 2500;
  const lsd law(1000, 0, damping_kind::absolute, 0, 0);
  dem::box<double> b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = 0;
    b.hi[d] = 8e-3;
    b.periodic[d] = true;
  }
  const double m = rho * 4.0 / 3 * M_PI * R * R * R;
  const double tc = M_PI * std::sqrt(m / 2 / 1000);
  dem::simulation<dem::model<lsd>> sim(dem::model<lsd>(law), b, tc / 50, 2e-4);
  const double o[3] = {1e-3, 1e-3, 1e-3};
  unsigned seed = 12345;
  auto rnd = [&] {
    seed = seed * 1103515245u + 12345u;
    return double((seed >> 8) & 0xffff) / 65535.0 - 0.5;
  };
  for (const auto& x : dem::cubic_lattice(4, 4, 4, 2e-3, o)) {
    const double v[3] = {0.2 * rnd(), 0.2 * rnd(), 0.2 * rnd()};
    sim.add_sphere(x.data(), v, R, rho);
  }
  sim.prepare();
  const double E0 = sim.ledger().total();
  double worst = 0;
  std::size_t contacts_seen = 0;
  sim.run(20000, 10, [&](const auto& s) {
    worst = std::max(worst, std::abs(s.ledger().total() - E0) / E0);
    contacts_seen += s.contact_count();
  });
  CHECK(contacts_seen > 100);              // collisions happened
  CHECK(sim.rebuild_count() > 1);          // and the list was rebuilt across the periodic box
  CHECK(worst < 2e-4);                     // stated drift: < 0.02 % at dt = t_c / 50
  MESSAGE("relative energy drift at dt = tc/50: " << worst);
}

TEST_CASE("a too-large time step is rejected with a clear error") {
  const double R = 5e-4, rho = 2500;
  const lsd law(1000, 0, damping_kind::absolute, 0, 0);
  dem::simulation<dem::model<lsd>> sim(dem::model<lsd>(law), open_box(0.01), 1e-4, 1e-4);
  const double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  sim.add_sphere(x, v, R, rho);
  // dt_crit = 2 / sqrt(k / m*), m* = m / 2
  const double m = rho * 4.0 / 3 * M_PI * R * R * R;
  CHECK(sim.critical_time_step() == pendular_test::approx(2 / std::sqrt(1000 / (m / 2))).epsilon(1e-12));
  try {
    sim.prepare();
    FAIL("no throw");
  } catch (const invalid_parameter& e) {
    const std::string msg = e.what();
    CHECK(e.name() == "dt");
    CHECK(msg.find("critical time step") != std::string::npos);
  }
  // Hertz: the Rayleigh time step
  using hm = force::hertz_mindlin<double>;
  const hm h(70e9, 0.25, 0.5);
  dem::simulation<dem::model<hm>> sh(dem::model<hm>(h), open_box(0.01), 1e-6, 1e-4);
  sh.add_sphere(x, v, R, rho);
  const double G = 70e9 / 2.5;
  CHECK(sh.critical_time_step() == pendular_test::approx(M_PI * R * std::sqrt(rho / G) / (0.1631 * 0.25 + 0.8766)));
  CHECK_THROWS_AS(sh.prepare(), invalid_parameter);
}

namespace {
// A sphere on the floor z = 0 with gravity tilted by theta (an incline); returns
// the mean acceleration along the slope and its spin rate over [t1, t2].
struct incline_result { double accel, x_travel, omega_y; };
incline_result incline(double theta, double mu, bool block) {
  const double R = 5e-4, rho = 2500, g = 9.81;
  const lsd law(1e4, 1e4 * 2 / 7, damping_kind::restitution, 0.3, 0.3);
  using M = dem::model<lsd, dem::friction<double>, dem::no_capillary, dem::no_viscous, dem::gravity<double>>;
  M model(law, dem::friction<double>(mu), {}, {}, dem::gravity<double>(g * std::sin(theta), 0, -g * std::cos(theta)));
  dem::box<double> b;
  b.lo[0] = -1; b.hi[0] = 1; b.lo[1] = -1e-2; b.hi[1] = 1e-2; b.lo[2] = -1e-2; b.hi[2] = 1e-2;
  dem::simulation<M> sim(model, b, 2e-6, 1e-4);
  const double m = rho * 4.0 / 3 * M_PI * R * R * R;
  const double x[3] = {0, 0, R - m * g * std::cos(theta) / 1e4}, v[3] = {0, 0, 0};
  sim.add_sphere(x, v, R, rho);
  if (block) sim.spheres().inv_I[0] = 0;  // no rotation: a sliding block
  const double p0[3] = {0, 0, 0}, nz[3] = {0, 0, 1};
  sim.add_wall(dem::wall<double>::fixed_plane(p0, nz));
  sim.prepare();
  sim.run(10000);  // settle 0.02 s
  const double t1 = sim.time(), x1 = sim.spheres().x[0], v1 = sim.spheres().vx[0];
  sim.run(20000);
  const double t2 = sim.time(), v2 = sim.spheres().vx[0];
  return {(v2 - v1) / (t2 - t1), sim.spheres().x[0] - x1, sim.spheres().wy[0]};
}
}  // namespace

TEST_CASE("a block on an incline sticks below the friction angle and slides above it") {
  const double mu = 0.5, phi = std::atan(mu), g = 9.81;
  const auto below = incline(phi - 2 * M_PI / 180, mu, true);
  CHECK(std::abs(below.x_travel) < 1e-7);  // creep of the spring only
  CHECK(std::abs(below.accel) < 1e-3 * g);
  for (double dth : {2.0, 10.0}) {
    const double th = phi + dth * M_PI / 180;
    const auto above = incline(th, mu, true);
    CHECK(above.accel == pendular_test::approx(g * (std::sin(th) - mu * std::cos(th))).epsilon(1e-3));
  }
}

TEST_CASE("a sphere on an incline rolls (5/7 g sin theta) or slides and spins (g (sin - mu cos))") {
  const double g = 9.81, th = 20 * M_PI / 180;
  const auto roll = incline(th, 0.5, false);  // tan 20 deg = 0.36 < 7/2 mu
  CHECK(roll.accel == pendular_test::approx(5.0 / 7 * g * std::sin(th)).epsilon(2e-3));
  const double mu = 0.05;  // tan 20 deg > 7/2 mu: slides
  const auto slide = incline(th, mu, false);
  CHECK(slide.accel == pendular_test::approx(g * (std::sin(th) - mu * std::cos(th))).epsilon(2e-3));
  CHECK(slide.omega_y > 0);
}

TEST_CASE("head-on Hertz-Mindlin collision in the stepper: restitution e at two speeds (Antypov & Elliott 2011)") {
  using hm = force::hertz_mindlin<double>;
  const double R = 5e-4, rho = 2500, m = rho * 4.0 / 3 * M_PI * R * R * R, meff = m / 2;
  for (double e : {0.2, 0.7}) {
    const hm law(70e9, 0.25, e);
    const double kH = law.pair(R / 2, meff).kH;
    for (double v : {0.05, 1.0}) {
      const double tc = 3.21 * std::pow(meff * meff / (kH * kH * 2 * v), 0.2);
      dem::simulation<dem::model<hm>> sim(dem::model<hm>(law), open_box(0.01), tc / 1000, 1e-4);
      const double x1[3] = {-R - 1e-9, 0, 0}, x2[3] = {R + 1e-9, 0, 0};
      const double v1[3] = {v, 0, 0}, v2[3] = {-v, 0, 0};
      sim.add_sphere(x1, v1, R, rho);
      sim.add_sphere(x2, v2, R, rho);
      sim.prepare();
      sim.run(3000);
      const auto& p = sim.spheres();
      CHECK(sim.contact_count() == 0);
      CHECK((p.vx[1] - p.vx[0]) / (2 * v) == pendular_test::approx(e).epsilon(5e-3));
    }
  }
}

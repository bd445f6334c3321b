// Every capillary law in the stepper: two unequal spheres (R2/R1 = 1.5) touch, the
// bridge forms at contact (not before), pulls with the law's force while the spheres
// are pulled apart, and breaks at the law's rupture distance. Constant volume: the
// eleven laws of force/capillary/ through dem::capillary; constant suction: gorge
// (toroidal and exact meniscus) through dem::capillary_suction.
// Reference: the law called directly at the gap the stepper sees (the stepper is the
// code under test, the laws are tested against their sources elsewhere).
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <memory>
#include <pendular/dem/simulation.hpp>
#include <pendular/force/capillary/gorge.hpp>
#include <pendular/force/capillary/registry.hpp>
#include <pendular/force/capillary/tabulated.hpp>
#include <pendular/force/capillary/young_laplace_law.hpp>

using namespace pendular;
using lsd = force::linear_spring_dashpot<double>;

namespace {
// Inside every law's domain: V/R_D^3 = 4.5e-3 (Willett, Mikami, Weigert), V/R1^3 = 7.8e-3
// and R2/R1 = 1.5 (inside the small table below), theta = 0.2 rad (11.5 deg).
const double gam = 0.072, theta = 0.2, R1 = 4e-4, R2 = 6e-4, V = 5e-13;
// Drive: sphere 2 moves at -u, then +u, sphere 1 is held at rest. dt = 1e-6 s is far
// below the contact's critical step (~3e-5 s); u dt = 1e-7 m, about s_rup / 900.
const double dt = 1e-6, u = 0.1;

lsd contact() { return lsd(1000, 2000.0 / 7, force::damping_kind::restitution, 0.5, 0.5); }
dem::box<double> open_box() {
  dem::box<double> b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = -0.02;
    b.hi[d] = 0.02;
  }
  return b;
}

struct cycle_log {
  bool formed_at_first_contact = false;
  int early = 0;         // steps with s > 0 before the first contact that had a bridge
  int missing = 0;       // steps after formation with s <= s_rup and no bridge
  int ghost = 0;         // steps with s > s_rup and a bridge, or a force
  int samples = 0;       // force comparisons (bridged, s > 0)
  double worst = 0;      // largest |f_dem - f_law| / |f_law| over them
  double s_break = -1;   // gap of the first step without the bridge after formation
  double max_step = 0;   // largest change of the gap in one step
};

// Runs approach, contact and separation; f_law(s) is the law at gap s, s_rup its
// rupture distance. The spheres lie on the x axis (n = e_x, so f_x of sphere 2 is
// the pair force) and the gap is computed as the stepper does (r - (R_i + R_j),
// r = sqrt(dx^2 + dy^2 + dz^2)), so the test and the stepper see the same gap bits.
// The velocities are set before every step (kinematic drive): within one step the
// forces still change them by F dt / m in the two half-kicks, which moves a sphere
// by at most F dt^2 / m ~ 1e-10 m per step; the gap is measured, not assumed, so
// this only makes the travel per step slightly uneven (max_step records it).
template <class Sim, class F>
cycle_log drive(Sim& sim, double s_rup, F f_law) {
  cycle_log log;
  auto& p = sim.spheres();
  auto gap = [&] {
    const double dx = p.x[1] - p.x[0], dy = p.y[1] - p.y[0], dz = p.z[1] - p.z[0];
    return std::sqrt(dx * dx + dy * dy + dz * dz) - (p.R[0] + p.R[1]);
  };
  bool formed = false;
  double s_prev = gap();
  for (int it = 0; it < 20000; ++it) {
    p.vx[0] = p.vy[0] = p.vz[0] = 0;
    p.vx[1] = formed ? u : -u;
    p.vy[1] = p.vz[1] = 0;
    sim.step();
    const double s = gap();
    log.max_step = std::max(log.max_step, std::abs(s - s_prev));
    s_prev = s;
    const bool bridged = sim.bridge_count() == 1;
    if (!formed) {
      if (s > 0) {
        log.early += bridged;
      } else {
        log.formed_at_first_contact = bridged;
        formed = true;
      }
      continue;
    }
    if (s <= s_rup) {
      log.missing += !bridged;
      if (bridged && s > 0) {
        const double expect = f_law(s);
        log.worst = std::max(log.worst, std::abs(p.fx[1] - expect) / std::abs(expect));
        ++log.samples;
      }
    } else {
      log.ghost += bridged || p.fx[1] != 0.0;
      if (log.s_break < 0) log.s_break = s;
      if (s > 1.1 * s_rup) break;
    }
  }
  return log;
}

void check_cycle(const cycle_log& log, double s_rup, double tol, int min_samples) {
  CHECK(log.early == 0);
  CHECK(log.formed_at_first_contact);
  CHECK(log.missing == 0);
  CHECK(log.ghost == 0);
  CHECK(log.samples > min_samples);
  CHECK(log.worst <= tol);
  CHECK(log.s_break > s_rup);
  CHECK(log.s_break - s_rup <= log.max_step);  // broke at the first step beyond s_rup
  CHECK(log.max_step < 1.01 * u * dt);
}

// Constant volume: capillary<Law>, films of 10 V each (the bridge takes exactly V).
template <class Law>
void constant_volume_cycle(const Law& law, double tol = 1e-12, double min_fraction = 0.01) {
  using cap = dem::capillary<Law>;
  using M = dem::model<lsd, dem::no_friction, cap>;
  const auto pl = law.pair(R1, R2, V);
  const double s_rup = law.rupture_distance(pl);
  REQUIRE(s_rup > 0);
  const cap c(law, V, dem::bond_creation::at_contact, dem::reformation::reversible, min_fraction);
  dem::simulation<M> sim(M(contact(), dem::no_friction{}, c), open_box(), dt, 2e-4);
  const double s0 = 1.3 * s_rup;  // start beyond the rupture distance: no bridge on approach
  const double x1[3] = {-R1 - 0.5 * s0, 0, 0}, x2[3] = {R2 + 0.5 * s0, 0, 0}, v[3] = {0, 0, 0};
  sim.add_sphere(x1, v, R1, 2500, 10 * V);
  sim.add_sphere(x2, v, R2, 2500, 10 * V);
  sim.prepare();
  CHECK(sim.bridge_count() == 0);
  const auto log = drive(sim, s_rup, [&](double s) { return law(pl, s); });
  check_cycle(log, s_rup, tol, 700);  // s_rup ~ 8.5e-5 m: ~850 bridged steps of 1e-7 m
  CHECK(sim.formations() == 1);
  CHECK(sim.ruptures() == 1);
  CHECK(sim.liquid_total() == pendular_test::approx(20 * V).epsilon(1e-14));
}

// Constant suction: capillary_suction<gorge>, S = 1000 Pa (s_max ~ 5e-5 m).
void constant_suction_cycle(force::meniscus_model model) {
  using law_type = force::gorge<double>;
  using cap = dem::capillary_suction<law_type>;
  using M = dem::model<lsd, dem::no_friction, cap>;
  const law_type law(gam, theta, 1000.0, model);
  const auto pl = law.pair(R1, R2);
  const double s_rup = law.rupture_distance(pl);
  REQUIRE(s_rup > 0);
  dem::simulation<M> sim(M(contact(), dem::no_friction{}, cap(law)), open_box(), dt, 2e-4);
  const double s0 = 1.3 * s_rup;
  const double x1[3] = {-R1 - 0.5 * s0, 0, 0}, x2[3] = {R2 + 0.5 * s0, 0, 0}, v[3] = {0, 0, 0};
  sim.add_sphere(x1, v, R1, 2500, 0);
  sim.add_sphere(x2, v, R2, 2500, 0);
  sim.prepare();
  CHECK(sim.bridge_count() == 0);
  const auto log = drive(sim, s_rup, [&](double s) { return law(pl, s); });
  check_cycle(log, s_rup, 1e-12, 400);  // s_max ~ 5e-5 m: ~480 bridged steps of 1e-7 m
  CHECK(sim.formations() == 1);
  CHECK(sim.ruptures() == 1);
  CHECK(std::abs(sim.liquid_from_reservoir()) <= 1e-26);  // m^3, against bridge volumes ~4e-12
}
}  // namespace

TEST_CASE("DEM bridge cycle: the closed-form laws") {
  for (auto name : force::closed_form_names) {
    CAPTURE(name);
    const auto law = force::make_closed_form<double>(name, gam, theta);
    std::visit([](const auto& l) { constant_volume_cycle(l); }, law);
  }
}

TEST_CASE("DEM bridge cycle: toroidal (gorge method at constant volume)") {
  constant_volume_cycle(force::toroidal<double>(gam, theta));
}

TEST_CASE("DEM bridge cycle: young-laplace (exact meniscus solved each step)") {
  // The stepper and the test call the same solver with the same pair and gap bits,
  // so the forces agree to round-off although the solver's own error is ~1e-8.
  constant_volume_cycle(force::young_laplace_law<double>(gam, theta, 1e-8));
}

TEST_CASE("DEM bridge cycle: tabulated (smallest table)") {
  // 3 x 2 x 2 nodes, 4 gap intervals (as tests/unit/tabulated_file.cpp): a coarse
  // table, but the stepper and the reference use the same one. Its V/R1^3 floor 1e-4
  // needs min_fraction >= 0.0432 here (prepare() refuses 0.01: the smallest bridge
  // between the two largest spheres would leave the table).
  const force::table_domain d{1e-4, 1e-2, 2.0, 0.0, 0.3};
  const force::table_size n{3, 2, 2, 4};
  auto table = std::make_shared<const force::capillary_table>(force::capillary_table::build(d, n, 1e-9));
  const force::tabulated<double, 4> law(gam, theta, table);
  CHECK_THROWS_AS(constant_volume_cycle(law), invalid_parameter);
  constant_volume_cycle(law, 1e-12, 0.05);
}

TEST_CASE("DEM bridge cycle: gorge at constant suction, toroidal and exact meniscus") {
  SUBCASE("toroidal") { constant_suction_cycle(force::meniscus_model::toroidal); }
  SUBCASE("exact") { constant_suction_cycle(force::meniscus_model::exact); }
}

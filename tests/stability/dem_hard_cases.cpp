// Hard cases of the stepper stay finite: coincident centres, a bridge exactly at
// its rupture gap, an empty film, a sphere crossing the periodic box many times,
// and the whole stepper in float.
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <pendular/dem/simulation.hpp>
#include <pendular/force/capillary/richefeu.hpp>

using namespace pendular;

namespace {
template <class T>
dem::box<T> cube(T L, bool periodic) {
  dem::box<T> b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = -L;
    b.hi[d] = L;
    b.periodic[d] = periodic;
  }
  return b;
}
template <class V>
bool all_finite(const V& v) {
  for (auto x : v)
    if (!std::isfinite(double(x))) return false;
  return true;
}
}  // namespace

TEST_CASE("coincident centres and a bridge exactly at rupture stay finite") {
  using lsd = force::linear_spring_dashpot<double>;
  using M = dem::model<lsd, dem::friction<double>, dem::capillary<force::richefeu<double>>>;
  const double R = 5e-4, V = 1e-12;
  M model(lsd(1000, 285.7, force::damping_kind::restitution, 0.5, 0.5), dem::friction<double>(0.5),
          dem::capillary<force::richefeu<double>>(force::richefeu<double>(0.072, 0), V, dem::bond_creation::at_preparation));
  dem::simulation<M> sim(model, cube(0.01, false), 1e-7, 1e-4);
  const double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
  sim.add_sphere(x, v, R, 2500, 1e-12);
  sim.add_sphere(x, v, R, 2500, 1e-12);  // same centre
  const double s_rup = std::cbrt(V);
  const double y[3] = {0, 2 * R + s_rup, 0};  // exactly at the rupture gap of sphere 0
  sim.add_sphere(y, v, R, 2500, 1e-12);
  const double w[3] = {0, -(2 * R + s_rup), 0};
  sim.add_sphere(w, v, R, 0.5, 0.0);  // an empty film: no bridge can form
  sim.prepare();
  sim.run(100);
  const auto& p = sim.spheres();
  CHECK(all_finite(p.x));
  CHECK(all_finite(p.vy));
  CHECK(all_finite(p.fx));
  CHECK(p.film[3] == 0.0);
  CHECK(sim.liquid_total() == pendular_test::approx(3e-12).epsilon(1e-14));
}

TEST_CASE("a fast sphere crossing the periodic box many times") {
  using lsd = force::linear_spring_dashpot<double>;
  using M = dem::model<lsd>;
  dem::simulation<M> sim(M(lsd(1000, 0, force::damping_kind::absolute, 0, 0)), cube(5e-3, true), 1e-6, 2e-4);
  const double x[3] = {0, 0, 0}, v[3] = {50, 30, -20}, x2[3] = {2.5e-3, 2.5e-3, 2.5e-3}, z[3] = {0, 0, 0};
  sim.add_sphere(x, v, 5e-4, 2500);
  sim.add_sphere(x2, z, 5e-4, 2500);
  sim.prepare();
  sim.run(2000);  // 0.1 m in x: ten box lengths
  const auto& p = sim.spheres();
  CHECK(all_finite(p.x));
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(p.x[i] >= -5e-3 - 2e-4);
    CHECK(p.x[i] <= 5e-3 + 2e-4);
  }
  CHECK(sim.rebuild_count() > 100);
  const double E = 0.5 * p.m[0] * (p.vx[0] * p.vx[0] + p.vy[0] * p.vy[0] + p.vz[0] * p.vz[0]) +
                   0.5 * p.m[1] * (p.vx[1] * p.vx[1] + p.vy[1] * p.vy[1] + p.vz[1] * p.vz[1]);
  CHECK(E == pendular_test::approx(0.5 * p.m[0] * (2500 + 900 + 400)).epsilon(1e-3));  // elastic: energy kept
}

TEST_CASE("the stepper in float: head-on restitution") {
  using lsd = force::linear_spring_dashpot<float>;
  using M = dem::model<lsd, dem::friction<float>>;
  const float R = 5e-4f;
  const lsd law(1000.f, 285.7f, force::damping_kind::restitution, 0.7f, 0.7f);
  const float m = 2500.f * 4.f / 3.f * 3.14159265f * R * R * R;
  const float tc = 3.14159265f * std::sqrt(m / 2 / 1000.f);
  dem::simulation<M> sim(M(law, dem::friction<float>(0.5f)), cube(0.01f, false), tc / 500, 1e-4f);
  const float x1[3] = {-R - 1e-6f, 0, 0}, x2[3] = {R + 1e-6f, 0, 0}, v1[3] = {0.1f, 0, 0}, v2[3] = {-0.1f, 0, 0};
  sim.add_sphere(x1, v1, R, 2500.f);
  sim.add_sphere(x2, v2, R, 2500.f);
  sim.prepare();
  sim.run(1500);
  const auto& p = sim.spheres();
  CHECK(double((p.vx[1] - p.vx[0]) / 0.2f) == pendular_test::approx(0.7).epsilon(1e-2));
}

// Hard cases of the exact bridge solver: tiny and large bridges, near contact,
// near rupture, size ratio 10, contact angle 80 deg. Each result is either a
// finite, correctly signed answer that is continuous in the gap, or a clear
// status (no_bridge / not_converged) with all fields zero, never a NaN.
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <pendular/bridge/young_laplace.hpp>

using pendular::bridge::meniscus;
using pendular::bridge::meniscus_status;
using pendular::bridge::young_laplace;

namespace {
bool all_finite(const meniscus& m) {
  return std::isfinite(m.gap) && std::isfinite(m.volume) && std::isfinite(m.suction) && std::isfinite(m.force) &&
         std::isfinite(m.neck_radius) && std::isfinite(m.delta1) && std::isfinite(m.delta2) &&
         std::isfinite(m.error_estimate);
}
bool all_zero(const meniscus& m) {
  return m.gap == 0 && m.volume == 0 && m.suction == 0 && m.force == 0 && m.neck_radius == 0 && m.delta1 == 0 &&
         m.delta2 == 0;
}
}  // namespace

TEST_CASE("constant volume from contact to rupture: finite, attractive, continuous") {
  struct C { double r, th, V; };
  for (C c : {C{1, 0.0, 1e-6}, C{1, 0.0, 0.2}, C{10, 0.0, 1e-6}, C{10, 0.3, 0.2}, C{4, 0.6, 1e-2},
              C{1, 1.396, 1e-4}, C{10, 1.396, 1e-6}}) {
    CAPTURE(c.r); CAPTURE(c.th); CAPTURE(c.V);
    young_laplace yl(1.0, c.r, c.th, c.th, 1.0, 1e-8);
    const meniscus rup = yl.rupture(c.V);
    REQUIRE(rup.ok());
    CHECK(all_finite(rup));
    CHECK(rup.gap > 0);
    double prev = 0;
    for (int i = 0; i <= 40; ++i) {
      // denser near contact and near rupture
      const double u = i / 40.0;
      const double x = 0.5 - 0.5 * std::cos(3.141592653589793 * u);
      const meniscus m = yl.at_volume(c.V, x * rup.gap);
      CAPTURE(x);
      REQUIRE(m.ok());
      CHECK(all_finite(m));
      CHECK(m.force < 0);  // attraction in this range (theta <= 80 deg, V <= 0.2 away from contact+large V)
      CHECK(m.volume == pendular_test::approx(c.V).epsilon(1e-6));
      if (i > 0) {
        // |f| decreases with the gap at constant volume, without jumps
        CHECK(-m.force <= -prev * (1 + 1e-7));
        CHECK(-m.force > 0.5 * -prev);
      }
      prev = m.force;
    }
    // at rupture the force is the end of the same curve
    CHECK(rup.force == pendular_test::approx(prev).epsilon(1e-4));
  }
}

TEST_CASE("beyond rupture and bad input: a clear status, zero fields, no NaN") {
  young_laplace yl(1.0, 2.0, 0.2, 0.2, 1.0, 1e-8);
  const meniscus rup = yl.rupture(1e-3);
  REQUIRE(rup.ok());
  const meniscus far = yl.at_volume(1e-3, 1.05 * rup.gap);
  CHECK(far.status == meniscus_status::no_bridge);
  CHECK(all_zero(far));
  for (double V : {0.0, -1.0, std::nan("")}) {
    const meniscus m = yl.at_volume(V, 0.01);
    CHECK(m.status == meniscus_status::no_bridge);
    CHECK(all_zero(m));
  }
  const meniscus ns = yl.at_suction(std::nan(""), 0.0);
  CHECK(ns.status == meniscus_status::no_bridge);
  CHECK(all_zero(ns));
  // overlap is solved at contact
  const meniscus a = yl.at_volume(1e-3, -0.01), b = yl.at_volume(1e-3, 0.0);
  REQUIRE(a.ok());
  CHECK(a.force == b.force);
}

TEST_CASE("large contact angle and large volume at contact: finite, convex bridge pushes") {
  // theta = 80 deg, V = 0.1: the liquid pressure exceeds the gas pressure (S < 0)
  // and the bridge is repulsive at contact; the sign is physical, not a failure
  young_laplace yl(1.0, 1.0, 1.396, 1.396, 1.0, 1e-8);
  const meniscus m = yl.at_volume(0.1, 0.0);
  REQUIRE(m.ok());
  CHECK(all_finite(m));
  CHECK(m.suction < 0);
  // gorge check at the widest section: F = 2 pi gamma r + pi r^2 S
  const double pi = 3.141592653589793;
  if (m.interior_neck)
    CHECK(-m.force == pendular_test::approx(2 * pi * m.neck_radius + pi * m.neck_radius * m.neck_radius * m.suction)
                          .epsilon(1e-6));
}

TEST_CASE("tolerance trades accuracy: looser tolerance, larger but bounded error") {
  young_laplace tight(1.0, 2.0, 0.3, 0.3, 1.0, 1e-11), loose(1.0, 2.0, 0.3, 0.3, 1.0, 1e-4);
  const meniscus a = tight.at_volume(1e-2, 0.05), b = loose.at_volume(1e-2, 0.05);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  const double err = std::fabs(b.force - a.force) / std::fabs(a.force);
  CAPTURE(err); CAPTURE(b.error_estimate);
  CHECK(err < 1e-3);
  CHECK(a.error_estimate < 1e-8);
  CHECK(b.shots <= a.shots);
}

TEST_CASE("constant suction: volume and force continuous in the gap up to the largest gap") {
  for (double r : {1.0, 3.0}) {
    young_laplace yl(1.0, r, 0.2, 0.2, 1.0, 1e-9);
    const double S = 20.0;  // gamma / R1
    // largest gap with a bridge at this suction, by bisection on existence
    double lo = 0, hi = 1;
    REQUIRE(yl.at_suction(S, lo).ok());
    REQUIRE_FALSE(yl.at_suction(S, hi).ok());
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (yl.at_suction(S, mid).ok() ? lo : hi) = mid;
    }
    double pv = 0, pf = 0, v0 = 0;
    for (int i = 0; i <= 60; ++i) {
      const double s = lo * i / 60.0;
      const meniscus m = yl.at_suction(S, s);
      CAPTURE(r); CAPTURE(s);
      REQUIRE(m.ok());
      CHECK(all_finite(m));
      CHECK(m.suction == pendular_test::approx(S).epsilon(1e-12));
      CHECK(m.force < 0);
      if (i == 0) v0 = m.volume;
      if (i > 0) {
        // no jump in volume (it first grows slightly, then falls steeply, like
        // sqrt(s_max - s), towards the largest gap); the attraction falls monotonically
        CHECK(std::fabs(m.volume - pv) < 0.2 * v0);
        CHECK(-m.force < -pf);
      }
      CHECK(m.volume > 0);
      pv = m.volume;
      pf = m.force;
    }
  }
}

// prepare() refuses a capillary model whose full bridge between the two smallest
// spheres, or whose smallest bridge (min_fraction of it) between the two largest,
// lies outside the law's volume range (force/capillary/domain.hpp), so a run does not
// stop at the first such bond in mid-run; pairs of the largest sphere with every
// radius are checked too (rupture distances).
#include <doctest/doctest.h>

#include <pendular/core/error.hpp>
#include <pendular/dem/simulation.hpp>
#include <pendular/force/capillary/willett.hpp>
#include <string>

using namespace pendular;
using lsd = force::linear_spring_dashpot<double>;
using wet_model = dem::model<lsd, dem::friction<>, dem::capillary<force::willett<>>>;

namespace {
// Willett: V / R^3 <= 0.1. A large sphere of 1 mm and two small ones of 0.2 mm, V = 1e-12:
// small-large V/R_D^3 = 1e-12 / (2 x 0.2 x 1 / 1.2 mm)^3 = 0.027, small-small 0.125.
void build(double R_small, bool expect_refusal, double min_fraction = 0.01, const char* named = "V/R_D^3",
           const char* range = "[1e-05, 0.1]") {
  dem::print_warnings(false);
  const wet_model model(lsd(1000, 1000 * 2.0 / 7, force::damping_kind::restitution, 0.5, 0.5), dem::friction<>(0.5),
                        dem::capillary<force::willett<>>(force::willett<>(0.072, 0.0), 1e-12,
                                                         dem::bond_creation::at_contact,
                                                         dem::reformation::reversible, min_fraction));
  dem::box<> b;
  for (int d = 0; d < 3; ++d) b.hi[d] = 1e-2;
  dem::simulation<wet_model> sim(model, b, 1e-6, 1e-4);
  const double v0[3] = {0, 0, 0}, x0[3] = {5e-3, 5e-3, 5e-3}, x1[3] = {7e-3, 5e-3, 5e-3}, x2[3] = {3e-3, 5e-3, 5e-3};
  sim.add_sphere(x0, v0, 1e-3, 2500, 1e-12);
  sim.add_sphere(x1, v0, R_small, 2500, 1e-12);
  sim.add_sphere(x2, v0, R_small, 2500, 1e-12);
  if (expect_refusal) {
    try {
      sim.prepare();
      FAIL("prepare() accepted bridges outside Willett's volume range");
    } catch (const invalid_parameter& e) {
      CHECK(e.name() == named);
      CHECK(std::string(e.what()).find(range) != std::string::npos);
    }
  } else {
    CHECK_NOTHROW(sim.prepare());
  }
}
}  // namespace

TEST_CASE("prepare() checks the largest V/R^3 of the run (the two smallest spheres)") {
  build(2e-4, true);    // small-small: 0.125 > 0.1
  build(2.5e-4, false); // small-small: 0.064
}

// The smallest bridge: min_fraction x 1e-12 m^3 between two spheres of the largest radius
// (1 mm; the check takes the range of radii, not the pairs present) has V/R^3 =
// min_fraction x 1e-3, so Willett's floor 1e-5 needs min_fraction >= 0.01.
TEST_CASE("prepare() checks the smallest V/R^3 of the run (min_fraction between the two largest spheres)") {
  build(2.5e-4, true, 0.005, "min_fraction", "[0.01, 1]");
  build(2.5e-4, true, 0.0, "min_fraction", "[0.01, 1]");
  build(2.5e-4, false, 0.02);
}

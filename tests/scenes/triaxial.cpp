// Reduced triaxial tests of seed 002 (examples/triaxial/main.cpp,
// examples/triaxial/scene.hpp): 300 spheres, sigma_3 = 10 kPa,
// sheared to 10 % axial strain, dry and at S = 100 kPa.
// Trend asserted (seed 002 Sec. 3.3, Fig. 8a): the wet stress ratio q/p exceeds
// the dry one at low mean stress. Also (seed 002 Sec. 3.1, 4.1, Fig. 13b, Table 2):
// the capillary mean stress is negative, so p_cont > p; the water coordination
// number exceeds the solid one; S_r is pendular (Table 2: 1.19 % at 100 kPa);
// the lateral servo walls hold sigma_3. The tabulated bridge law of the wet run
// (force::gorge_table) is checked against the direct law in
// tests/unit/capillary_gorge_table.cpp.
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>

#include "triaxial/scene.hpp"  // examples/triaxial/scene.hpp

using namespace pendular;
namespace sc = triaxial_scene;

// 300 spheres at sigma_3 = 10 kPa, sheared to 10 % axial strain
namespace {
sc::triaxial_config small_config() {
  sc::triaxial_config c;
  c.n = 300;
  c.strain_max = 0.1;
  c.confining = 10e3;
  c.rows = 40;
  return c;
}
}  // namespace

TEST_CASE("triaxial: wet critical stress ratio exceeds the dry one at low mean stress") {
  const sc::triaxial_config c = small_config();
  const auto pk = sc::consolidate(c);
  sc::triaxial_summary dry, wet;
  std::vector<sc::triaxial_row> rd, rw;
  sc::triaxial_config cd = c;
  rd = sc::shear(cd, pk, dry, [](const sc::triaxial_row&) {});
  sc::triaxial_config cw = c;
  cw.suction = 100e3;
  rw = sc::shear(cw, pk, wet, [](const sc::triaxial_row&) {});
  MESSAGE("dry M = " << dry.M << ", wet M = " << wet.M << ", ratio " << wet.M / dry.M << ", S_r = " << wet.S_r
          << ", p_cap/p = " << (wet.p - wet.p_cont) / wet.p);
  REQUIRE(rd.size() >= 10);
  REQUIRE(rw.size() >= 10);
  // the trend of seed 002: M_wet > M_dry at sigma_3 = 10 kPa
  CHECK(wet.M > dry.M);
  // quasi-static shear: seed 002 keeps the unbalanced force ratio below 0.01
  MESSAGE("unbalanced force ratio: dry mean " << dry.uf_mean << " max " << dry.uf_max << ", wet mean "
          << wet.uf_mean << " max " << wet.uf_max);
  CHECK(dry.uf_mean < 0.01);
  CHECK(wet.uf_mean < 0.01);
  CHECK(wet.q > dry.q);
  // dry: no capillary stress
  CHECK(dry.p_cont == pendular_test::approx(dry.p).epsilon(1e-12));
  CHECK(dry.Z_w == 0.0);
  // wet: capillary stress pulls (p_cap < 0, seed 002 Eq. 9 sign), pendular saturation
  CHECK(wet.p_cont > wet.p);
  CHECK(wet.S_r > 1e-3);
  CHECK(wet.S_r < 0.05);
  CHECK(wet.Z_w > wet.Z_s);  // a bridge may exist without contact (seed 002 Fig. 13b)
  // the lateral servo walls hold sigma_3 during shear (every row: the servo's tolerance
  // is 2 %; a 300-sphere sample slips in bursts that move a wall stress by up to ~10 %)
  for (const auto* rows : {&rd, &rw}) {
    for (const auto& r : *rows) CHECK(r.sigma3 == pendular_test::approx(10e3).epsilon(0.10));
    CHECK(rows->back().strain == pendular_test::approx(0.1).epsilon(0.02));
    CHECK(rows->back().q > 0);
  }
}

// [CriticalStateDEM] Fig. 6d: q_cont against p_cont is one line for all suctions and the
// dry case. The friction limit decides it (docs/reproduction.md, 4,000-sphere study in
// docs/examples/data/triaxial-friction-limit/): with the capillary pull counted as
// normal load (the library default) a wet contact carries more tangential force, so the
// contact stress ratio of the same packing sheared at the same suction exceeds that of
// the contact-only limit, which stays nearer the dry M.
TEST_CASE("triaxial: the capillary pull in the friction limit raises the wet contact stress ratio") {
  const sc::triaxial_config c = small_config();
  const auto pk = sc::consolidate(c);
  sc::triaxial_summary dry, with_pull, contact_only;
  (void)sc::shear(c, pk, dry, [](const sc::triaxial_row&) {});
  sc::triaxial_config cw = c;
  cw.suction = 100e3;
  (void)sc::shear(cw, pk, with_pull, [](const sc::triaxial_row&) {});
  cw.limit = wet::friction_limit::contact;
  (void)sc::shear(cw, pk, contact_only, [](const sc::triaxial_row&) {});
  const double r_pull = with_pull.q_cont / with_pull.p_cont, r_contact = contact_only.q_cont / contact_only.p_cont;
  MESSAGE("q_cont/p_cont: default limit " << r_pull << ", contact limit " << r_contact << ", dry M " << dry.M);
  CHECK(r_pull > r_contact);
  CHECK(std::abs(r_contact - dry.M) < std::abs(r_pull - dry.M));
  // With the contact-only limit (the rule the reproduction rows quote), the wet sample
  // against the dry one of the same packing ([CriticalStateDEM]; 4,000-sphere values in
  // docs/reproduction.md): capillarity raises q/p and e at 10 kPa (T9, T17); Bishop's
  // p' = p + S_r S leaves the wet point above the dry line (T14, Fig. 6b); more solid
  // contacts (T33, Fig. 13) and a less anisotropic contact network (T36, Fig. 15a).
  const auto& w = contact_only;
  const double bishop = w.q / (w.p + w.S_r * cw.suction);
  MESSAGE("contact limit against dry: M " << w.M << " / " << dry.M << ", e " << w.e << " / " << dry.e
          << ", q/p' " << bishop << ", omega_s " << w.Z_s << " / " << dry.Z_s << ", dD^s " << w.dDs << " / "
          << dry.dDs);
  CHECK(w.M > dry.M);
  CHECK(w.e > dry.e);
  CHECK(bishop > dry.M);
  CHECK(w.Z_s > dry.Z_s);
  CHECK(w.dDs < dry.dDs);
}

// [CriticalStateDEM] Sec. 3.1, Figs. 5a, 5c: a dense and a loose sample sheared at the same
// confining stress reach one critical void ratio and one stress ratio ("regardless the
// initial void ratio difference"). The two preparations differ only in the friction during
// the dry consolidation (0: dense; 0.5: loose).
TEST_CASE("triaxial: dense and loose samples reach one critical state") {
  sc::triaxial_config c = small_config();
  c.confining = 100e3;  // fewer steps to eps_1 = 0.4 than at 10 kPa (the rate scales as sqrt(sigma_3))
  c.strain_max = 0.4;
  sc::triaxial_summary dense, loose;
  c.mu_prep = 0;
  (void)sc::shear(c, sc::consolidate(c), dense, [](const sc::triaxial_row&) {});
  c.mu_prep = 0.5;
  (void)sc::shear(c, sc::consolidate(c), loose, [](const sc::triaxial_row&) {});
  MESSAGE("e0 dense " << dense.e0 << ", loose " << loose.e0 << "; critical e dense " << dense.e << ", loose "
          << loose.e << "; M dense " << dense.M << ", loose " << loose.M);
  const double de0 = loose.e0 - dense.e0;
  REQUIRE(de0 > 0.05);  // the preparations differ
  // the initial difference is forgotten: one critical void ratio (within a quarter of
  // the initial gap) and one stress ratio (a 300-sphere sample fluctuates by a few %)
  CHECK(std::abs(dense.e - loose.e) < 0.25 * de0);
  CHECK(std::abs(dense.M - loose.M) < 0.1);
  CHECK(dense.e - dense.e0 > loose.e - loose.e0);  // the dense sample dilates more
}

// Scene test for examples/tensile_cohesion/main.cpp (seed 000): reduced wet packings pulled
// apart (400 spheres) and sheared at three normal stresses (1,000 spheres).
// What is checked, each from a route independent of the quantity tested:
//   * the time step is at most 0.7 of the network estimate (simulation::network_time_step)
//     of the prepared sample and stays below it during the pull;
//   * the packing's polydispersity factor s matches the closed form of the uniform
//     distribution (theory/polydispersity.hpp, d_max/d_min = 2) to sampling error;
//   * equilibrium: the force on the plates and the Love-Weber stress of the middle
//     slab (homogenize/, Eq. 3) agree at the peak (two different sums);
//   * sigma_th of Eq. 6 is an upper estimate (every bond at f0, no contact repulsion),
//     so 0.15 sigma_th < sigma_t < sigma_th (measured 0.26 here);
//   * the grown packing's jamming prestress is relieved (dry pressure below
//     grow_pressure = 2 Pa before wetting; it was 1.6 kPa without step 1b);
//   * sigma_t is proportional to gamma: at fixed geometry every force of the model
//     (Soulie's capillary force, and the contact forces that balance it) scales with
//     gamma, so doubling gamma doubles sigma_t in the quasi-static limit. The noise is
//     the sample-to-sample scatter of the ratio: 5 preparations (seeds 1-5) gave
//     2.02, 1.92, 2.07, 1.97, 1.98, standard deviation 0.057. The test averages seeds
//     1-3 and allows 3 standard errors of a 3-seed mean: 2 +- 3 (0.057 / sqrt 3) = 2 +- 0.099;
//   * a dry packing carries no tension: sigma_t(dry) < 5 % of sigma_t(wet);
//   * the split by bond kind adds up and contact bonds carry more tension than gap
//     bridges (seed 000's microstructure point);
//   * --law exact: against Soulie at size ratio 2 and its kappa_h at size ratio 10 (below);
//   * gravity on the shear route: the plates' normal stresses differ by the weight of
//     the spheres between them (from their masses), and a bad gravity is refused;
//   * the shear route, seed 000's definition of c (docs/examples/tensile-cohesion.md):
//     the intercept of the peak yield line through (sigma_n at the peak, tau_peak) at
//     200, 400, 800 Pa lies within the seed's "fairly good agreement" of
//     c_th = mu sigma_th (Eq. 8 with s, mu of the same fit). The band comes from the
//     seed's wording: it calls the polydispersity correction s, at most a factor 15/8
//     for uniform distributions (s >= 8/15, Eq. 7), the difference between agreement
//     and "an important discrepancy" (with s = 1), so agreement means a ratio within
//     [8/15, 15/8]. One 1,000-sphere sample is a noisy measurement of it: seeds 1-3
//     gave 0.524, 0.552, 0.724 (and 0.547, 0.674, 0.724 with a slightly different
//     time-step history), standard deviation 0.09 over the five distinct values, mean
//     0.60. The mean lies in the band, on its low edge (docs); the
//     single sample tested here must lie in the band widened by 2 standard deviations
//     of that scatter, [8/15 - 0.18, 15/8 + 0.18]: a ratio outside it would contradict
//     the seed at the 2-sigma level. (s = 1 is reported, not asserted: the seed claims
//     no agreement for s = 1.)
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <vector>

#include "tensile_cohesion/scene.hpp"  // examples/tensile_cohesion/scene.hpp

using namespace pendular;

namespace {
tensile_scene::tensile_config small(unsigned seed = 1) {
  tensile_scene::tensile_config c;
  c.n = 400;
  c.max_disp = 1.2e-4;
  c.record_every = 100;
  c.homog_every = 1;
  c.seed = seed;
  return c;
}
// the seed-1 packing and its wet pull, shared by the first two test cases
const tensile_scene::packing& packing1() {
  static const auto pk = tensile_scene::make_packing(small(1));
  return pk;
}
const tensile_scene::tensile_result& wet1() {
  static const auto w = tensile_scene::run_tensile(small(1), packing1());
  return w;
}
}  // namespace

TEST_CASE("tensile_cohesion: reduced wet packing against seed 000 Eq. 6") {
  const auto c = small();
  const auto& w = wet1();
  MESSAGE("phi = " << w.phi << ", z = " << w.z << ", s = " << w.s << ", sigma_t = " << w.sigma_t
                   << " Pa, sigma_th = " << w.sigma_th << " Pa, ratio " << w.sigma_t / w.sigma_th);
  MESSAGE("dt = " << w.dt << " s, network step prepared " << w.dt_net_prepared << " s, smallest " << w.dt_net_min
                  << " s, largest dt / network step " << w.dt_over_net_max);
  CHECK(w.dt <= 0.7 * w.dt_net_prepared * (1 + 1e-12));
  CHECK(w.dt_over_net_max < 0.85);
  // s of the sample vs the uniform closed form (x = 1/2): 400 draws, sampling error < 1 %
  CHECK(w.s == pendular_test::approx(theory::polydispersity_factor_uniform(1.0, 2.0)).epsilon(0.02));
  REQUIRE(w.sigma_th > 0);
  REQUIRE(w.z > 3);
  CHECK(w.sigma_t > 0.15 * w.sigma_th);
  CHECK(w.sigma_t < w.sigma_th);
  // plates vs slab (Love-Weber) at the peak
  CHECK(w.peak_total == pendular_test::approx(w.sigma_t).epsilon(0.15));
  // decomposition adds up (the slab total is contact + capillary, no viscous effect)
  CHECK(w.peak_contact + w.peak_cap_contact + w.peak_cap_gap == pendular_test::approx(w.peak_total).epsilon(1e-9));
  CHECK(w.peak_cap_contact > w.peak_cap_gap);

  auto cd = c;
  cd.gamma = 0;
  const auto d = tensile_scene::run_tensile(cd, packing1());
  MESSAGE("sigma_t(dry) = " << d.sigma_t << " Pa");
  CHECK(d.sigma_t < 0.05 * w.sigma_t);
}

TEST_CASE("tensile_cohesion: doubling gamma doubles sigma_t (mean of 3 preparations)") {
  double sum = 0;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const auto c = small(seed);
    const auto pk = seed == 1 ? packing1() : tensile_scene::make_packing(c);
    MESSAGE("seed " << seed << ": dry pressure " << pk.p_grown << " Pa after the growth, " << pk.p_relieved
                    << " Pa after the expansion");
    CHECK(pk.p_relieved <= c.grow_pressure);
    auto c2 = c;
    c2.gamma = 2 * c.gamma;
    const double s1 = seed == 1 ? wet1().sigma_t : tensile_scene::run_tensile(c, pk).sigma_t;
    const double r = tensile_scene::run_tensile(c2, pk).sigma_t / s1;
    MESSAGE("seed " << seed << ": sigma_t(2 gamma) / sigma_t(gamma) = " << r);
    sum += r;
  }
  const double mean = sum / 3;
  MESSAGE("mean ratio " << mean);
  CHECK(mean == pendular_test::approx(2.0).epsilon(0.099 / 2.0));
}

TEST_CASE("tensile_cohesion: shear route, peak Coulomb cohesion against c_th (seed 000 Eq. 8)") {
  auto c = small();
  c.n = 1000;
  const auto pk = tensile_scene::make_packing(c);
  tensile_scene::shear_config sc;
  sc.max_strain = 0.04;  // the peaks lie at shear strains 0.009-0.025
  sc.plateau_from = 0.02;
  std::vector<double> sn, tau;
  double sth = 0, sth1 = 0;
  for (double s : {200.0, 400.0, 800.0}) {
    sc.sigma_n = s;
    const auto r = tensile_scene::run_shear(c, pk, sc);
    MESSAGE("sigma_n = " << s << " Pa: tau_peak = " << r.tau_peak << " Pa at sigma_n = " << r.sigma_n_peak
                         << " Pa, strain " << r.strain_peak << "; largest dt / network step "
                         << r.sample.dt_over_net_max);
    CHECK(r.strain_peak < 0.9 * sc.max_strain);  // a peak, not the end of the run
    CHECK(r.sample.dt_over_net_max < 0.85);
    sn.push_back(r.sigma_n_peak);
    tau.push_back(r.tau_peak);
    sth += r.sample.sigma_th / 3;
    sth1 += r.sample.sigma_th_s1 / 3;
  }
  const auto y = tensile_scene::fit_yield_line(sn, tau);
  const double ratio = y.c / (y.mu * sth), ratio1 = y.c / (y.mu * sth1);
  MESSAGE("peak yield line: mu = " << y.mu << ", c = " << y.c << " Pa; c / c_th = " << ratio << " (s = 1: " << ratio1
                                   << ")");
  const double sd = 0.09;  // seed-to-seed standard deviation of the ratio at this size
  const double lo = 8.0 / 15.0 - 2 * sd, hi = 15.0 / 8.0 + 2 * sd;
  CHECK(ratio > lo);
  CHECK(ratio < hi);
}

// Gravity on the shear route (--gravity): every interior sphere's weight reaches the
// plates through the contact network, so in equilibrium the bottom plate carries the
// top plate's normal stress plus the weight per unit area of the spheres between them,
// sum(m_i) g / A, computed here from the masses, not from the plate forces. The shear
// is slow (inertial number ~ 4e-3), so the balance holds to the small inertia of the
// shearing sample; 5 % of the weight is allowed, averaged over the recorded points.
TEST_CASE("tensile_cohesion: shear under gravity, the plates differ by the sample's weight") {
  auto c = small();
  const auto pk = packing1();
  tensile_scene::shear_config sc;
  sc.sigma_n = 200;
  sc.max_strain = 0.02;
  sc.plateau_from = 0.01;
  sc.gravity = 9.81;
  const auto r = tensile_scene::run_shear(c, pk, sc);
  double diff = 0;
  for (const auto& q : r.curve) diff += (q.sigma_bottom - q.sigma_top) / double(r.curve.size());
  // the weight from the masses of the spheres that are not glued (independent of the forces)
  REQUIRE(r.weight > 0);
  MESSAGE("weight per area " << r.weight << " Pa, bottom - top plate " << diff << " Pa, tau_peak " << r.tau_peak
                             << " Pa, gap fraction " << r.sample.gap_fraction);
  CHECK(diff == pendular_test::approx(r.weight).epsilon(0.05));

  auto bad = sc;
  bad.gravity = -1;
  CHECK_THROWS_AS(tensile_scene::run_shear(c, pk, bad), invalid_parameter);
  bad.gravity = 2000;
  CHECK_THROWS_AS(tensile_scene::check_shear_config(bad), invalid_parameter);
}

// --law exact: the tabulated Young-Laplace bridge in place of Soulie's fit.
//  * size ratio 2 (inside Soulie's range), the seed-1 packing of the cases above: every
//    force of the model scales with the capillary force at contact (the gamma case
//    above), so sigma_t(exact) / sigma_t(Soulie) must equal the ratio of the two laws'
//    kappa = f0/sqrt(R1 R2), each averaged over the same bonds, to the scatter of that
//    scaling. Seeds 1-5 gave 1.015, 1.022, 1.014, 1.015, 0.994 (sd 0.010, kappa ratio
//    1.040-1.044): 1 +- 0.05 is allowed. The two laws' kappa (Soulie's fit against the
//    exact solver, independent routes) must agree within 8 % (Soulie's fit error there).
//  * size ratio 10 (Soulie refuses it): the exact contact force tends to Derjaguin's
//    2 pi gamma R_h, R_h = 2 R1 R2/(R1 + R2), as V -> 0 and lies a few per cent below it
//    at the packing's volumes (tools/pendular-bridge: 0.935-0.965 for V/R1^3 of 5e-4 to
//    5e-3 at R2/R1 = 1-10); so kappa_h = f0/R_h over the bonds lies in
//    [0.9, 1] 2 pi gamma at both size ratios and within 3 % between them, while
//    kappa = f0/sqrt(R1 R2) at size ratio 10 is lower than kappa_h (sqrt(R1 R2) > R_h for
//    any unequal pair; by > 1 % over the bonds of this sample).
//  * the table refuses a bridge volume outside the pendular range it covers.
TEST_CASE("tensile_cohesion: --law exact against Soulie (size ratio 2) and at size ratio 10") {
  auto cx = small(1);
  cx.law = tensile_scene::law_kind::exact;
  cx.table = tensile_scene::exact_table(cx, "");
  const auto& ws = wet1();
  const auto wx = tensile_scene::run_tensile(cx, packing1());
  const double kr = wx.kappa / ws.kappa, sr = wx.sigma_t / ws.sigma_t;
  MESSAGE("size ratio 2: kappa exact " << wx.kappa << ", Soulie " << ws.kappa << " N/m; sigma_t exact " << wx.sigma_t
                                       << ", Soulie " << ws.sigma_t << " Pa; (sigma_t ratio) / (kappa ratio) = " << sr / kr
                                       << "; kappa_h / 2 pi gamma = " << wx.kappa_h / wx.kappa_2pi);
  CHECK(kr == pendular_test::approx(1.0).epsilon(0.08));
  CHECK(sr / kr == pendular_test::approx(1.0).epsilon(0.05));
  CHECK(wx.kappa_h > 0.9 * wx.kappa_2pi);
  CHECK(wx.kappa_h < wx.kappa_2pi);
  CHECK(wx.s_h == pendular_test::approx(theory::polydispersity_factor_harmonic_uniform(1.0, 2.0)).epsilon(0.02));
  CHECK(wx.sigma_th_h == pendular_test::approx(3 / (4 * math::pi<double>) * wx.s_h * wx.kappa_h * wx.phi * wx.z / wx.mean_d).epsilon(1e-12));

  // size ratio 10: the bonds at the start of the pull (short relaxation and pull)
  auto c10 = small(1);
  c10.size_ratio = 10;
  c10.v_ratio = 5e-4;  // the study's bridge volume (V_b / R_min^3 = 0.083, inside the table's range)
  c10.relax_time = 0.01;
  c10.max_disp = 1e-6;
  c10.homog_every = 100;
  auto s10 = c10;
  const auto pk10 = tensile_scene::make_packing(c10);
  CHECK_THROWS_AS(tensile_scene::run_tensile(s10, pk10), invalid_parameter);  // Soulie: R2/R1 <= 4
  c10.law = tensile_scene::law_kind::exact;
  c10.table = tensile_scene::exact_table(c10, "");
  const auto w10 = tensile_scene::run_tensile(c10, pk10);
  MESSAGE("size ratio 10: kappa = " << w10.kappa << " N/m, kappa_h = " << w10.kappa_h << " N/m, 2 pi gamma = "
                                    << w10.kappa_2pi << ", z = " << w10.z << ", gap fraction " << w10.gap_fraction
                                    << ", s = " << w10.s << ", s_h = " << w10.s_h);
  REQUIRE(w10.z > 0);
  CHECK(w10.kappa_h > 0.9 * w10.kappa_2pi);
  CHECK(w10.kappa_h < w10.kappa_2pi);
  CHECK(w10.kappa_h == pendular_test::approx(wx.kappa_h).epsilon(0.03));
  CHECK(w10.kappa < 0.99 * w10.kappa_h);
  CHECK(w10.s_h < w10.s);

  auto bad = c10;
  bad.v_ratio = 1e-3;  // V_b / R_min^3 = 1e-3 (11/2)^3 = 0.166 > 0.1
  CHECK_THROWS_AS(tensile_scene::exact_table_domain(bad), invalid_parameter);
  bad.v_ratio = 1e-9;  // 0.01 V_b / R_max^3 below 1e-7
  CHECK_THROWS_AS(tensile_scene::exact_table_domain(bad), invalid_parameter);
}

// tests/scenes/agglomerate_impact.cpp -- a reduced seed 001 impact (300 spheres): the trends
// the seed reports between reversible and irreversible capillary bonds, the energy
// balance, the time step against the contact network, and bookkeeping identities of the
// measurements. Scene: examples/agglomerate_impact/scene.hpp.
//
// Parameters: a weak, fluid agglomerate (gamma = 2.3 N/m, sigma_c = 8 kPa; eta = 0.05 Pa s;
// both inside seed 001 Table 1) hit at v0 = 4 m/s, where the seed reports the largest
// reversible-irreversible differences ("especially for rapid impact test ... weak
// agglomerates", Section 4). At the default gamma = 4.64 N/m, eta = 0.1 Pa s, 300 spheres
// do not resolve the D_stop difference (docs/examples/agglomerate-impact.md).
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "agglomerate_impact/scene.hpp"  // examples/agglomerate_impact/scene.hpp

namespace {

struct runs {
  impact::params p;
  impact::packing pk;
  impact::result rev, irr, slow;  // slow: reversible at v0 = 1.5 m/s (lower I_c)
};

const runs& shared() {
  static const runs r = [] {
    runs x;
    x.p.n = 300;
    x.p.gamma = 2.3;
    x.p.eta = 0.05;
    x.pk = impact::make_agglomerate(x.p);
    x.p.reversible = true;
    x.rev = impact::run_impact(x.pk, x.p);
    x.p.reversible = false;
    x.irr = impact::run_impact(x.pk, x.p);
    x.p.reversible = true;
    const double v0 = x.p.v0;
    x.p.v0 = 1.5;
    x.slow = impact::run_impact(x.pk, x.p);
    x.p.v0 = v0;
    MESSAGE("D0 " << x.pk.D0 << " phi " << x.pk.phi << " I_c " << x.rev.I_c << " | D_stop/D0 (centroid) rev "
                  << x.rev.D_stop_centroid_ratio << " irr " << x.irr.D_stop_centroid_ratio << " (deposit) rev "
                  << x.rev.D_stop_ratio << " irr " << x.irr.D_stop_ratio << " | dE/E rev " << x.rev.dE_ratio << " irr "
                  << x.irr.dE_ratio << " | Z rev " << x.rev.Z << " irr " << x.irr.Z << " Z0 " << x.rev.Z0
                  << " | sigma_p/sigma_c rev " << x.rev.sigma_p_ratio << " irr " << x.irr.sigma_p_ratio
                  << " | slow: I_c " << x.slow.I_c << " D_stop/D0 (centroid) " << x.slow.D_stop_centroid_ratio
                  << " | ledger drift rev " << x.rev.ledger_drift << " irr " << x.irr.ledger_drift << " slow "
                  << x.slow.ledger_drift << " | dt/network max rev " << x.rev.dt_ratio_max << " irr "
                  << x.irr.dt_ratio_max << " slow " << x.slow.dt_ratio_max);
    return x;
  }();
  return r;
}

}  // namespace

TEST_CASE("agglomerate impact: packing is dense and bonded (seed 001 Section 3)") {
  const auto& r = shared();
  // random dense packing of a 2:1 polydisperse mixture: solid fraction of the order of
  // random close packing (0.64 for monodisperse); measured against the bounding height
  // D_0, so the rough surface lowers it.
  CHECK(r.pk.phi > 0.5);
  CHECK(r.pk.phi < 0.7);
  // bridges on all pairs within the rupture distance: a dense packing has Z > 4
  CHECK(r.rev.Z0 > 4.0);
  CHECK(r.rev.Z0 == pendular_test::approx(r.irr.Z0));  // same packing, same bonds
}

TEST_CASE("agglomerate impact: the time step is inside the contact network's stable step") {
  const auto& r = shared();
  // The network estimate (power iteration over translations and rotations, dashpots
  // included) of every check during the runs. Before the scene took its step from it,
  // the pair step 0.45 dt_crit was 1.6-2.0x the network step during the impact.
  for (const auto* x : {&r.rev, &r.irr, &r.slow}) {
    CHECK(x->dt_ratio_max < 0.9);
    CHECK(x->dt_checks.size() > 50);
  }
}

TEST_CASE("agglomerate impact: energy balance (conservation law)") {
  const auto& r = shared();
  // kinetic + gravitational + elastic + capillary + dissipated (dashpots, friction,
  // lubrication) is constant up to the integration error, first order in dt (the
  // dashpots and lubrication act on half-step velocities; the drift halves with dt).
  // Largest drift over the run, / energy before impact, at dt = 0.7 network step:
  // 0.59-0.81 % in the 10 fast runs of seeds 1-5, 0.2 % in the slow one. With the pair
  // step of the first version: 6-20 % at 300 spheres, 8-9 % at 2,000.
  for (const auto* x : {&r.rev, &r.irr, &r.slow}) CHECK(x->ledger_drift < 0.012);
}

TEST_CASE("agglomerate impact: impact speed follows free fall (hand calculation)") {
  const auto& r = shared();
  // lowest point D0/4 above the plane, v0 downward, gravity: v_i^2 = v0^2 + 2 g D0/4
  // (cohesion is internal, lubrication acts only on relative motion).
  const double vi = std::sqrt(r.p.v0 * r.p.v0 + 2 * r.p.g * r.pk.D0 / 4);
  CHECK(r.rev.v_i == pendular_test::approx(vi).epsilon(0.01));
  CHECK(r.irr.v_i == pendular_test::approx(vi).epsilon(0.01));
  // I_c (Eq. 14) by hand: (v_i / D0) <d> sqrt(rho / sigma_c), sigma_c = pi gamma / <d>
  const double sc = M_PI * r.p.gamma / r.pk.mean_d;
  CHECK(r.rev.I_c == pendular_test::approx(vi / r.pk.D0 * r.pk.mean_d * std::sqrt(r.p.rho / sc)).epsilon(0.01));
}

TEST_CASE("agglomerate impact: reversible bonds give a higher deposit, consume more energy, keep more bridges "
          "(seed 001 Figs. 8, 9, 12)") {
  const auto& r = shared();
  CHECK(r.rev.E_before == pendular_test::approx(r.irr.E_before));
  // D_stop/D_0 from the deposit's centre of mass (twice its height above the plane; the
  // seed's highest-sphere height is too noisy at 300 spheres to order the two, see the
  // docs page). Measured over 5 packings (seeds 1-5): reversible 0.46-0.49, irreversible
  // 0.28-0.32, a difference of 0.14-0.19; asserted: > 0.07.
  CHECK(r.rev.D_stop_centroid_ratio > r.irr.D_stop_centroid_ratio + 0.07);
  // Delta E 8 ms after the touch: measured 0.914-0.945 against 0.846-0.860, a difference
  // of 0.068-0.085 (seeds 1-5)
  CHECK(r.rev.dE_ratio > r.irr.dE_ratio + 0.04);
  // seed 001 Fig. 12: more bridges remain with reformation
  CHECK(r.rev.Z > r.irr.Z + 0.5);
  // the impact crushes the agglomerate but the energy before impact is finite: 0 < dE/E <= 1 + 1%
  CHECK(r.irr.dE_ratio > 0.3);
  CHECK(r.rev.dE_ratio < 1.01);
}

TEST_CASE("agglomerate impact: D_stop/D0 falls as I_c rises (seed 001 Fig. 14)") {
  const auto& r = shared();
  CHECK(r.slow.I_c < 0.5 * r.rev.I_c);
  CHECK(r.slow.D_stop_centroid_ratio > r.rev.D_stop_centroid_ratio + 0.15);
  CHECK(r.slow.D_stop_ratio > r.rev.D_stop_ratio + 0.15);
}

TEST_CASE("agglomerate impact: irreversible bonds only break (bond bookkeeping)") {
  const auto& r = shared();
  // without reformation the bonds left are the initial ones minus the ruptures (up to the
  // rare full-volume formations the scene header describes: allow 1 % of Z0)
  CHECK(std::abs(r.irr.Z - (r.irr.Z0 - r.irr.Z_lost)) < 0.01 * r.irr.Z0);
  CHECK(r.irr.Z_lost > 0.0);
  // with reformation, bonds broken and re-formed: Z0 - Z_lost < Z
  CHECK(r.rev.Z > r.rev.Z0 - r.rev.Z_lost);
}

TEST_CASE("agglomerate impact: diameters uniform by number or by volume (--size-distribution)") {
  // Exact moments on [a, b] = [d_min, 2 d_min]. Uniform by number: <d> = (a + b) / 2.
  // Uniform by volume (p(d) ~ d^-3): <d> = 2ab / (a + b) by number, the volume-weighted
  // mean sum d^4 / sum d^3 = (a + b) / 2, and half the solid volume below (a + b) / 2.
  // 20,000 draws: the standard error of <d> is below 1.3 um for both.
  impact::params p;
  p.n = 20000;
  const double a = p.d_min, b = p.ratio * p.d_min;
  for (auto sizes : {impact::size_distribution::number, impact::size_distribution::volume}) {
    p.sizes = sizes;
    std::mt19937_64 rng(p.seed);
    const auto d = impact::draw_diameters(p, rng);
    REQUIRE(d.size() == p.n);
    double s1 = 0, s3 = 0, s4 = 0, s3_low = 0, lo = b, hi = a;
    for (double x : d) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      s1 += x;
      s3 += x * x * x;
      s4 += x * x * x * x;
      if (x < (a + b) / 2) s3_low += x * x * x;
    }
    CHECK(lo >= a);
    CHECK(hi <= b);
    const double mean = s1 / double(p.n);
    const double expected = sizes == impact::size_distribution::number ? (a + b) / 2 : 2 * a * b / (a + b);
    CHECK(std::abs(mean - expected) < 5e-6);
    CHECK(impact::distribution_mean_diameter(p) == pendular_test::approx(expected));
    if (sizes == impact::size_distribution::volume) {
      CHECK(s4 / s3 == pendular_test::approx((a + b) / 2).epsilon(0.005));
      CHECK(s3_low / s3 == pendular_test::approx(0.5).epsilon(0.02));
    }
  }
}

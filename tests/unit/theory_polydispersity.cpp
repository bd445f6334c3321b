// Polydispersity factor s of [CoulombCohesion] Eq. 7: limits, closed forms against
// independent moment formulas and against large samples (fixed seeds).
#include <doctest/doctest.h>

#include "../approx.hpp"

#include <cmath>
#include <pendular/theory/polydispersity.hpp>
#include <random>
#include <string>
#include <vector>

namespace th = pendular::theory;
using pendular::invalid_parameter;

namespace {
// <d^k> of the uniform distribution on [a, b] by the textbook formula
// (b^(k+1) - a^(k+1)) / ((k+1)(b - a)) -- independent of the library's route.
double uniform_moment(double a, double b, double k) {
  return (std::pow(b, k + 1) - std::pow(a, k + 1)) / ((k + 1) * (b - a));
}
double s_uniform_textbook(double a, double b) {
  return uniform_moment(a, b, 0.5) * uniform_moment(a, b, 1) * uniform_moment(a, b, 1.5) / uniform_moment(a, b, 3);
}
template <class Dist>
std::vector<double> draw(Dist dist, std::size_t n, unsigned long long seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> d(n);
  for (auto& x : d) x = dist(rng);
  return d;
}
}  // namespace

TEST_CASE("monodisperse packings give s = 1 by every route") {
  const std::vector<double> d(1000, 2.5e-4);
  CHECK(th::polydispersity_factor<double>(d) == pendular_test::approx(1.0).epsilon(1e-14));
  CHECK(th::polydispersity_factor_uniform(1e-3, 1e-3) == pendular_test::approx(1.0).epsilon(1e-15));
  CHECK(th::polydispersity_factor(th::uniform_moments(1e-3, 1e-3)) == pendular_test::approx(1.0).epsilon(1e-14));
  CHECK(th::polydispersity_factor(th::power_law_moments(1e-3, 1e-3, 3.0)) == pendular_test::approx(1.0).epsilon(1e-14));
  CHECK(th::polydispersity_factor_lognormal(0.0) == 1.0);
  CHECK(th::polydispersity_factor(th::lognormal_moments(-7.0, 0.0)) == pendular_test::approx(1.0).epsilon(1e-14));
  // narrow Weibull / gamma distributions tend to one size
  CHECK(th::polydispersity_factor_weibull(1e4) == pendular_test::approx(1.0).epsilon(1e-6));
  CHECK(th::polydispersity_factor_gamma(1e7) == pendular_test::approx(1.0).epsilon(1e-6));
}

TEST_CASE("uniform distribution from 0: s = 8/15 ([CoulombCohesion]), from the moments 2/3, 1/2, 2/5, 1/4") {
  // Hand: <d^k> = b^k / (k+1) on [0, b]; s = (2/3)(1/2)(2/5)/(1/4) = 8/15.
  const double hand = (2.0 / 3.0) * 0.5 * 0.4 / 0.25;
  CHECK(hand == pendular_test::approx(8.0 / 15.0).epsilon(1e-15));
  CHECK(th::polydispersity_factor_uniform(0.0, 1.0) == pendular_test::approx(8.0 / 15.0).epsilon(1e-15));
  CHECK(th::polydispersity_factor_uniform(0.0, 3.7e-4) == pendular_test::approx(8.0 / 15.0).epsilon(1e-15));
  CHECK(th::polydispersity_factor(th::uniform_moments(0.0, 2.0)) == pendular_test::approx(8.0 / 15.0).epsilon(1e-14));
  // the limit d_min -> 0 is continuous: s - 8/15 = O(d_min / d_max)
  for (double x : {1e-2, 1e-4, 1e-6, 1e-8}) {
    const double s = th::polydispersity_factor_uniform(x, 1.0);
    CHECK(s > 8.0 / 15.0);
    CHECK(s - 8.0 / 15.0 < 2.0 * x);
    CHECK(s == pendular_test::approx(s_uniform_textbook(x, 1.0)).epsilon(1e-12));
  }
}

TEST_CASE("uniform closed form equals the textbook moments and rises monotonically from 8/15 to 1") {
  double prev = 8.0 / 15.0;
  for (int i = 1; i < 100; ++i) {
    const double x = i / 100.0;
    const double s = th::polydispersity_factor_uniform(x, 1.0);
    if (x < 0.9) CHECK(s == pendular_test::approx(s_uniform_textbook(x, 1.0)).epsilon(1e-12));
    CHECK(s > prev);
    CHECK(s < 1.0);
    prev = s;
  }
  // near d_min = d_max the textbook formula cancels; the closed form does not
  CHECK(th::polydispersity_factor_uniform(1.0 - 1e-12, 1.0) == pendular_test::approx(1.0).epsilon(1e-12));
  // [AgglomerateImpact]'s size span d_max/d_min = 2 (Table 1)
  CHECK(th::polydispersity_factor_uniform(600e-6, 1200e-6) == pendular_test::approx(s_uniform_textbook(0.6, 1.2)).epsilon(1e-12));
  // [CoulombCohesion]'s statement: s from 8/15 to 1 as d_min rises from 0 to the mean m (b = 2m - a)
  const double m = 1.0;
  CHECK(th::polydispersity_factor_uniform(0.0, 2 * m) == pendular_test::approx(8.0 / 15.0));
  CHECK(th::polydispersity_factor_uniform(m, m) == pendular_test::approx(1.0));
  // the moments route agrees with the closed form (both in the library, different algebra)
  for (double x : {0.0, 0.1, 0.5, 0.999999})
    CHECK(th::polydispersity_factor(th::uniform_moments(x, 1.0)) ==
          pendular_test::approx(th::polydispersity_factor_uniform(x, 1.0)).epsilon(1e-12));
}

TEST_CASE("uniform closed form against the sample estimate at large sample size") {
  // N = 2e6 draws; the sampling error of s is ~ 1e-4 (CV of d^3 ~ 1 / sqrt(N)).
  for (double a : {0.0, 0.2, 0.5}) {
    const auto d = draw(std::uniform_real_distribution<double>(a, 1.0), 2'000'000, 42);
    const double s_sample = th::polydispersity_factor<double>(d);
    CHECK(s_sample == pendular_test::approx(th::polydispersity_factor_uniform(a, 1.0)).epsilon(1e-3));
  }
}

TEST_CASE("lognormal: s = exp(-11 sigma^2 / 4), independent of mu, against moments and samples") {
  for (double sigma : {0.1, 0.3, 0.5}) {
    const double closed = std::exp(-11.0 * sigma * sigma / 4.0);
    CHECK(th::polydispersity_factor_lognormal(sigma) == pendular_test::approx(closed).epsilon(1e-15));
    CHECK(th::polydispersity_factor(th::lognormal_moments(-8.0, sigma)) == pendular_test::approx(closed).epsilon(1e-12));
    CHECK(th::polydispersity_factor(th::lognormal_moments(3.0, sigma)) == pendular_test::approx(closed).epsilon(1e-12));
    const auto d = draw(std::lognormal_distribution<double>(std::log(1e-3), sigma), 2'000'000, 7);
    CHECK(th::polydispersity_factor<double>(d) == pendular_test::approx(closed).epsilon(3e-3));
  }
  // 8/15 is not a lower bound for other distributions
  CHECK(th::polydispersity_factor_lognormal(1.0) < 8.0 / 15.0);
}

TEST_CASE("Weibull and gamma closed forms against large samples") {
  for (double shape : {1.5, 3.0, 8.0}) {
    const double closed = th::polydispersity_factor_weibull(shape);
    CHECK(th::polydispersity_factor(th::weibull_moments(2e-4, shape)) == pendular_test::approx(closed).epsilon(1e-12));
    const auto d = draw(std::weibull_distribution<double>(shape, 2e-4), 2'000'000, 11);
    CHECK(th::polydispersity_factor<double>(d) == pendular_test::approx(closed).epsilon(3e-3));
  }
  for (double k : {2.0, 5.0, 20.0}) {
    const double closed = th::polydispersity_factor_gamma(k);
    CHECK(th::polydispersity_factor(th::gamma_moments(k, 1e-4)) == pendular_test::approx(closed).epsilon(1e-12));
    const auto d = draw(std::gamma_distribution<double>(k, 1e-4), 2'000'000, 13);
    CHECK(th::polydispersity_factor<double>(d) == pendular_test::approx(closed).epsilon(3e-3));
  }
  // exponential = Weibull(1) = gamma(1): the two closed forms must agree
  CHECK(th::polydispersity_factor_weibull(1.0) == pendular_test::approx(th::polydispersity_factor_gamma(1.0)).epsilon(1e-12));
  // hand: exponential <d^k> = Gamma(1 + k) (unit scale)
  const double hand = std::tgamma(1.5) * 1.0 * std::tgamma(2.5) / 6.0;
  CHECK(th::polydispersity_factor_gamma(1.0) == pendular_test::approx(hand).epsilon(1e-12));
}

TEST_CASE("power law d^-alpha on [a, b]: uniform by number (0) and by volume (3), continuous at log cases") {
  CHECK(th::polydispersity_factor(th::power_law_moments(0.3, 1.0, 0.0)) ==
        pendular_test::approx(th::polydispersity_factor_uniform(0.3, 1.0)).epsilon(1e-12));
  // alpha = 3 sampled by inverse CDF: d = (a^-2 - u (a^-2 - b^-2))^(-1/2)
  const double a = 0.5, b = 1.0;
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> d(2'000'000);
  for (auto& x : d) x = 1.0 / std::sqrt(1.0 / (a * a) - u(rng) * (1.0 / (a * a) - 1.0 / (b * b)));
  const double closed3 = th::polydispersity_factor(th::power_law_moments(a, b, 3.0));
  CHECK(th::polydispersity_factor<double>(d) == pendular_test::approx(closed3).epsilon(1e-3));
  // hand: alpha = 3 on [1/2, 1] has <d> = int d^-2 / int d^-3 = 1 / 1.5 = 2/3
  CHECK(th::power_law_moments(a, b, 3.0).m_one == pendular_test::approx(2.0 / 3.0).epsilon(1e-12));
  // the integrals switch to logarithms at alpha = 1, 1.5, 2, 2.5, 4: no jump
  for (double al : {1.0, 1.5, 2.0, 2.5, 4.0}) {
    const double s0 = th::polydispersity_factor(th::power_law_moments(0.2, 1.0, al));
    CHECK(th::polydispersity_factor(th::power_law_moments(0.2, 1.0, al + 1e-9)) == pendular_test::approx(s0).epsilon(1e-7));
    CHECK(th::polydispersity_factor(th::power_law_moments(0.2, 1.0, al - 1e-9)) == pendular_test::approx(s0).epsilon(1e-7));
  }
}

TEST_CASE("weighted (bidisperse) samples and general properties") {
  // 50/50 by number of d = 1 and d = 2: hand moments
  const std::vector<double> d{1.0, 2.0}, w{1.0, 1.0};
  const double hand = 0.5 * (1 + std::sqrt(2.0)) * 1.5 * 0.5 * (1 + std::pow(2.0, 1.5)) / (0.5 * (1 + 8));
  CHECK(th::polydispersity_factor<double>(d, w) == pendular_test::approx(hand).epsilon(1e-14));
  // counts or fractions: only ratios matter
  CHECK(th::polydispersity_factor<double>(d, std::vector<double>{0.3, 0.3}) == pendular_test::approx(hand).epsilon(1e-14));
  // scale invariance and 0 < s <= 1 for arbitrary samples
  std::mt19937_64 rng(5);
  std::lognormal_distribution<double> ln(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> x(50);
    for (auto& v : x) v = ln(rng);
    const double s = th::polydispersity_factor<double>(x);
    CHECK(s > 0.0);
    CHECK(s <= 1.0);
    for (auto& v : x) v *= 1e-6;
    CHECK(th::polydispersity_factor<double>(x) == pendular_test::approx(s).epsilon(1e-13));
  }
}

TEST_CASE("float instantiation") {
  const std::vector<float> d(100, 1e-3f);
  CHECK(th::polydispersity_factor<float>(d) == pendular_test::approx(1.0).epsilon(1e-6));
  CHECK(th::polydispersity_factor_uniform(0.0f, 1.0f) == pendular_test::approx(8.0 / 15.0).epsilon(1e-6));
  CHECK(th::polydispersity_factor_uniform(0.25f, 1.0f) == pendular_test::approx(th::polydispersity_factor_uniform(0.25, 1.0)).epsilon(1e-6));
  CHECK(th::polydispersity_factor_lognormal(0.3f) == pendular_test::approx(std::exp(-11 * 0.09 / 4)).epsilon(1e-6));
}

TEST_CASE("out-of-domain input is rejected with a named error") {
  auto name_of = [](auto&& f) {
    try {
      f();
    } catch (const invalid_parameter& e) {
      return e.name();
    }
    return std::string("no throw");
  };
  const std::vector<double> empty, bad{1.0, -2.0, 3.0}, nan{1.0, std::nan("")};
  CHECK(name_of([&] { th::polydispersity_factor<double>(empty); }) == "diameters.size()");
  CHECK(name_of([&] { th::polydispersity_factor<double>(bad); }) == "diameters[1]");
  CHECK(name_of([&] { th::polydispersity_factor<double>(nan); }) == "diameters[1]");
  const std::vector<double> d{1.0, 2.0};
  CHECK(name_of([&] { th::polydispersity_factor<double>(d, std::vector<double>{1.0}); }) == "weights.size()");
  CHECK(name_of([&] { th::polydispersity_factor<double>(d, std::vector<double>{1.0, -1.0}); }) == "weights[1]");
  CHECK(name_of([&] { th::polydispersity_factor<double>(d, std::vector<double>{0.0, 0.0}); }) == "sum of weights");
  CHECK(name_of([] { th::polydispersity_factor_uniform(2.0, 1.0); }) == "d_min");
  CHECK(name_of([] { th::polydispersity_factor_uniform(-0.1, 1.0); }) == "d_min");
  CHECK(name_of([] { th::polydispersity_factor_uniform(0.0, 0.0); }) == "d_max");
  CHECK(name_of([] { th::power_law_moments(0.0, 1.0, 1.0); }) == "alpha");
  CHECK(name_of([] { th::power_law_moments(0.1, 1.0, HUGE_VAL); }) == "alpha");
  CHECK(name_of([] { th::polydispersity_factor_lognormal(-0.1); }) == "sigma");
  CHECK(name_of([] { th::lognormal_moments(std::nan(""), 0.1); }) == "mu");
  CHECK(name_of([] { th::polydispersity_factor_weibull(0.0); }) == "shape");
  CHECK(name_of([] { th::weibull_moments(-1.0, 2.0); }) == "scale");
  CHECK(name_of([] { th::polydispersity_factor_gamma(-1.0); }) == "shape");
  CHECK(name_of([] { th::polydispersity_factor(th::size_moments<double>{1, 1, 1, 0}); }) == "size_moments.m_three");
}

// The harmonic-radius factor s_h = <d>^3 / <d^3> (docs/theory.md; not in [CoulombCohesion]).
TEST_CASE("harmonic-radius factor s_h: monodisperse 1, uniform by hand, lognormal, bounds") {
  // one size: 1 by every route
  const std::vector<double> mono(500, 3e-4);
  CHECK(th::polydispersity_factor_harmonic<double>(mono) == pendular_test::approx(1.0).epsilon(1e-14));
  CHECK(th::polydispersity_factor_harmonic_uniform(2e-3, 2e-3) == pendular_test::approx(1.0).epsilon(1e-15));
  // uniform on [a, b] by hand: <d> = (a + b)/2, <d^3> = (a + b)(a^2 + b^2)/4, so
  // s_h = (a + b)^2 / (2 (a^2 + b^2)); [0, 1]: (1/8) / (1/4) = 1/2; [1, 3]: 16/20 = 0.8;
  // size ratio 10, [1, 10]: 121/202.
  CHECK(th::polydispersity_factor_harmonic_uniform(0.0, 1.0) == pendular_test::approx(0.5).epsilon(1e-15));
  CHECK(th::polydispersity_factor_harmonic_uniform(1.0, 3.0) == pendular_test::approx(0.8).epsilon(1e-15));
  CHECK(th::polydispersity_factor_harmonic_uniform(1e-4, 1e-3) == pendular_test::approx(121.0 / 202.0).epsilon(1e-14));
  // the textbook moments (independent of the library's moment code)
  for (double x : {0.0, 0.1, 0.25, 0.5, 0.9}) {
    const double a = x, b = 1.0;
    const double hand = std::pow(uniform_moment(a, b, 1), 3) / uniform_moment(a, b, 3);
    CHECK(th::polydispersity_factor_harmonic_uniform(a, b) == pendular_test::approx(hand).epsilon(1e-13));
    CHECK(th::polydispersity_factor_harmonic(th::uniform_moments(a, b)) == pendular_test::approx(hand).epsilon(1e-12));
  }
  // a large uniform sample (fixed seed) against the closed form: relative sampling error
  // of <d>^3/<d^3> at 2e6 draws is ~1e-3 at most
  const auto d = draw(std::uniform_real_distribution<double>(1e-4, 1e-3), 2000000, 11);
  CHECK(th::polydispersity_factor_harmonic<double>(d) == pendular_test::approx(121.0 / 202.0).epsilon(3e-3));
  // lognormal: <d^k> = exp(k mu + k^2 sigma^2 / 2) gives exp(3 mu + 3 sigma^2 / 2 - 3 mu - 9 sigma^2 / 2)
  CHECK(th::polydispersity_factor_harmonic(th::lognormal_moments(-6.0, 0.4)) ==
        pendular_test::approx(std::exp(-3 * 0.16)).epsilon(1e-13));
  // bounds: 0 < s_h <= s <= 1 (Cauchy-Schwarz <d>^2 <= <d^(1/2)><d^(3/2)>; Lyapunov) on
  // bidisperse, uniform and skewed samples; s_h -> 1/2 as d_min -> 0 (uniform)
  const std::vector<double> bi = {1e-4, 1e-4, 1e-4, 5e-4};
  for (const auto& sample : {bi, d, draw(std::lognormal_distribution<double>(0.0, 0.8), 100000, 5)}) {
    const double sh = th::polydispersity_factor_harmonic<double>(sample), s = th::polydispersity_factor<double>(sample);
    CHECK(sh > 0);
    CHECK(sh <= s * (1 + 1e-14));
    CHECK(s <= 1 + 1e-14);
  }
  for (double x : {1e-2, 1e-4, 1e-8}) {
    const double sh = th::polydispersity_factor_harmonic_uniform(x, 1.0);
    CHECK(sh > 0.5);
    CHECK(sh - 0.5 < 2 * x);
    CHECK(sh <= th::polydispersity_factor_uniform(x, 1.0));
  }
  CHECK_THROWS_AS(th::polydispersity_factor_harmonic_uniform(2.0, 1.0), invalid_parameter);
  CHECK_THROWS_AS(th::polydispersity_factor_harmonic_uniform(0.0, 0.0), invalid_parameter);
  CHECK_THROWS_AS(th::polydispersity_factor_harmonic(th::size_moments<double>{1, 0, 1, 1}), invalid_parameter);
}

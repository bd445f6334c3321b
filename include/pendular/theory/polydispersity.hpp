// pendular/theory/polydispersity.hpp -- the polydispersity factor s of [CoulombCohesion].
//
// Source: [CoulombCohesion] ("The Coulomb cohesion of wet granular materials";
//   docs/references.md), Eqs. 6-7:
//     s = <d^(1/2)> <d> <d^(3/2)> / <d^3>
//   <.> is the NUMBER average over particles (the paper averages over bonds
//   assuming uncorrelated radii; see docs/theory.md for the derivation that
//   turns <(R1 + R2) sqrt(R1 R2)> into <d^(1/2)><d^(3/2)>/2).
//
// Properties (checked in tests/unit/theory_polydispersity.cpp):
//   * s is scale invariant (dimensionless), s = 1 for a monodisperse packing.
//   * 0 < s <= 1 for every size distribution: ln<d^k> is convex in k and 0 at
//     k = 0 (Lyapunov), so ln<d^k> <= (k/3) ln<d^3> for 0 <= k <= 3; summing
//     k = 1/2, 1, 3/2 gives s <= 1, with equality only for one size.
//   * 8/15 is NOT a general lower bound: it is the limit of the UNIFORM
//     distribution on [d_min, d_max] as d_min -> 0 ([CoulombCohesion]'s statement).
//     A lognormal distribution gives s = exp(-11 sigma^2 / 4) -> 0.
//
// Closed forms (derived in docs/theory.md; moments <d^k> = integral d^k p(d)):
//   uniform on [a, b]: with t = sqrt(a/b),
//     s = (8/15) P3(t) P4(t) P5(t) / (P8(t) (1 + t)^2),  Pn(t) = 1 + t + ... + t^(n-1)
//     (exact; no cancellation as a -> b; s(0) = 8/15, s(1) = 1)
//   power law p(d) ~ d^(-alpha) on [a, b] (alpha = 0 uniform by number,
//     alpha = 3 equal volume per size interval, "uniform by volume")
//   lognormal, ln d ~ N(mu, sigma^2):   <d^k> = exp(k mu + k^2 sigma^2 / 2),
//     s = exp(-11 sigma^2 / 4)  (independent of mu)
//   Weibull / Rosin-Rammler (scale l, shape n): <d^k> = l^k Gamma(1 + k/n)
//   gamma (shape k0, scale th):  <d^k> = th^k Gamma(k0 + k) / Gamma(k0)
//
// Harmonic-radius variant (not in [CoulombCohesion]; docs/theory.md):
//   s_h = <d>^3 / <d^3>   (polydispersity_factor_harmonic), for f0 = kappa_h R_h;
//   uniform on [a, b]: s_h = (1 + x)^2 / (2 (1 + x^2)), x = a/b; lognormal exp(-3 sigma^2).
//
// Sign: none (s is a positive, dimensionless ratio).
// Domain: diameters > 0 and finite; every function throws
// pendular::invalid_parameter (core/error.hpp) on input outside its domain.
// Header-only, standard library only.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>

#include "../core/error.hpp"
#include "../core/validate.hpp"

namespace pendular::theory {

// The four number-averaged moments that s needs.
template <class T = double>
struct size_moments {
  T m_half;        // <d^(1/2)>
  T m_one;         // <d>
  T m_three_half;  // <d^(3/2)>
  T m_three;       // <d^3>
};

// s from the four moments ([CoulombCohesion] Eq. 7).
template <class T>
T polydispersity_factor(const size_moments<T>& m) {
  validate::positive("size_moments.m_half", m.m_half);
  validate::positive("size_moments.m_one", m.m_one);
  validate::positive("size_moments.m_three_half", m.m_three_half);
  validate::positive("size_moments.m_three", m.m_three);
  return m.m_half * m.m_one * m.m_three_half / m.m_three;
}

namespace detail {
inline void check_diameter(std::size_t i, double d) {
  if (!(d > 0.0) || !std::isfinite(d))
    throw invalid_parameter("diameters[" + std::to_string(i) + "]", d, "(0, inf)");
}
// integral_a^b x^(c-1) dx, stable for c -> 0 and for a -> b (expm1).
// Requires 0 <= a < b; a == 0 requires c > 0.
inline double power_integral(double a, double b, double c) {
  if (a == 0.0) return std::pow(b, c) / c;
  const double L = std::log(b / a);
  const double cL = c * L;
  return std::pow(a, c) * (cL == 0.0 ? L : std::expm1(cL) / c);
}
}  // namespace detail

// Number-averaged moments of a sample of diameters (equal weights).
// Accumulates in double; diameters are divided by the largest one first so
// that d^3 cannot overflow whatever the unit.
template <class T>
size_moments<T> sample_moments(std::span<const T> diameters) {
  if (diameters.empty()) throw invalid_parameter("diameters.size()", 0.0, "[1, inf)");
  double dmax = 0.0;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double d = static_cast<double>(diameters[i]);
    detail::check_diameter(i, d);
    dmax = d > dmax ? d : dmax;
  }
  double s05 = 0, s1 = 0, s15 = 0, s3 = 0;
  for (const T di : diameters) {
    const double x = static_cast<double>(di) / dmax;
    const double r = std::sqrt(x);
    s05 += r;
    s1 += x;
    s15 += x * r;
    s3 += x * x * x;
  }
  const double n = static_cast<double>(diameters.size());
  return {static_cast<T>(std::sqrt(dmax) * s05 / n), static_cast<T>(dmax * s1 / n),
          static_cast<T>(dmax * std::sqrt(dmax) * s15 / n), static_cast<T>(dmax * dmax * dmax * s3 / n)};
}

// Weighted moments: weights[i] is the number fraction (or count) of size
// diameters[i] (e.g. a bidisperse mixture). Weights >= 0, not all zero.
template <class T>
size_moments<T> sample_moments(std::span<const T> diameters, std::span<const T> weights) {
  if (diameters.empty()) throw invalid_parameter("diameters.size()", 0.0, "[1, inf)");
  if (weights.size() != diameters.size())
    throw invalid_parameter("weights.size()", static_cast<double>(weights.size()),
                            "equal to diameters.size() = " + std::to_string(diameters.size()));
  double dmax = 0.0, wsum = 0.0;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double d = static_cast<double>(diameters[i]);
    const double w = static_cast<double>(weights[i]);
    detail::check_diameter(i, d);
    if (!(w >= 0.0) || !std::isfinite(w)) throw invalid_parameter("weights[" + std::to_string(i) + "]", w, "[0, inf)");
    dmax = d > dmax ? d : dmax;
    wsum += w;
  }
  if (!(wsum > 0.0)) throw invalid_parameter("sum of weights", wsum, "(0, inf)");
  double s05 = 0, s1 = 0, s15 = 0, s3 = 0;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    const double x = static_cast<double>(diameters[i]) / dmax;
    const double w = static_cast<double>(weights[i]) / wsum;
    const double r = std::sqrt(x);
    s05 += w * r;
    s1 += w * x;
    s15 += w * x * r;
    s3 += w * x * x * x;
  }
  return {static_cast<T>(std::sqrt(dmax) * s05), static_cast<T>(dmax * s1),
          static_cast<T>(dmax * std::sqrt(dmax) * s15), static_cast<T>(dmax * dmax * dmax * s3)};
}

// s of a sample of diameters (the estimator a user applies to a DEM packing).
template <class T>
T polydispersity_factor(std::span<const T> diameters) {
  return polydispersity_factor(sample_moments(diameters));
}
template <class T>
T polydispersity_factor(std::span<const T> diameters, std::span<const T> weights) {
  return polydispersity_factor(sample_moments(diameters, weights));
}

// The harmonic-radius factor s_h = <d>^3 / <d^3> (NOT in [CoulombCohesion]; derived in
// docs/theory.md): Eq. 6 with f0 = kappa_h R_h, R_h = 2 R1 R2 / (R1 + R2) (Derjaguin's
// form of the contact force, which the exact bridge follows at wide size ratios) in
// place of f0 = kappa sqrt(R1 R2). Uncorrelated radii give <(R1 + R2) R_h> = 2 <R>^2.
// 0 < s_h <= s <= 1: <d>^2 <= <d^(1/2)> <d^(3/2)> (Cauchy-Schwarz).
template <class T>
T polydispersity_factor_harmonic(const size_moments<T>& m) {
  validate::positive("size_moments.m_one", m.m_one);
  validate::positive("size_moments.m_three", m.m_three);
  return m.m_one * m.m_one * m.m_one / m.m_three;
}
template <class T>
T polydispersity_factor_harmonic(std::span<const T> diameters) {
  return polydispersity_factor_harmonic(sample_moments(diameters));
}
// Uniform by number on [d_min, d_max]: s_h = (1 + x)^2 / (2 (1 + x^2)), x = d_min/d_max
// (1/2 at x = 0, 1 at x = 1).
template <class T>
T polydispersity_factor_harmonic_uniform(T d_min, std::type_identity_t<T> d_max) {
  validate::positive("d_max", d_max);
  validate::in_range("d_min", d_min, T(0), d_max, true);
  const T x = d_min / d_max;
  return (T(1) + x) * (T(1) + x) / (T(2) * (T(1) + x * x));
}

// Moments of the truncated power law p(d) ~ d^(-alpha) on [d_min, d_max]
// (alpha = 0: uniform by number; alpha = 3: uniform by volume).
// 0 <= d_min <= d_max, d_max > 0; d_min = 0 requires alpha < 1 (normalisable).
template <class T>
size_moments<T> power_law_moments(T d_min, std::type_identity_t<T> d_max, std::type_identity_t<T> alpha) {
  validate::positive("d_max", d_max);
  validate::in_range("d_min", d_min, T(0), d_max, true);
  validate::finite("alpha", alpha);
  const double a = static_cast<double>(d_min), b = static_cast<double>(d_max), al = static_cast<double>(alpha);
  if (a == b) {
    const double r = std::sqrt(b);
    return {static_cast<T>(r), static_cast<T>(b), static_cast<T>(b * r), static_cast<T>(b * b * b)};
  }
  if (a == 0.0 && !(al < 1.0)) throw invalid_parameter("alpha", al, "(-inf, 1) when d_min = 0");
  // Work with x = d / d_max on [a/b, 1], then restore the units.
  const double x0 = a / b;
  const double norm = detail::power_integral(x0, 1.0, 1.0 - al);
  auto mom = [&](double k) { return detail::power_integral(x0, 1.0, k + 1.0 - al) / norm; };
  return {static_cast<T>(std::sqrt(b) * mom(0.5)), static_cast<T>(b * mom(1.0)),
          static_cast<T>(b * std::sqrt(b) * mom(1.5)), static_cast<T>(b * b * b * mom(3.0))};
}

// Moments of the uniform (by number) distribution on [d_min, d_max]:
// <d^k> = (b^(k+1) - a^(k+1)) / ((k + 1)(b - a)).
template <class T>
size_moments<T> uniform_moments(T d_min, std::type_identity_t<T> d_max) {
  return power_law_moments<T>(d_min, d_max, T(0));
}

// Closed form of s for the uniform distribution on [d_min, d_max]
// (0 <= d_min <= d_max, d_max > 0). Derivation in docs/theory.md:
//   s = (8/15) (1 - x^(3/2))(1 - x^2)(1 - x^(5/2)) / ((1 - x^4)(1 - x)^2),  x = d_min/d_max,
// rewritten with t = sqrt(x) and 1 - t^n = (1 - t) Pn(t) to cancel (1 - t)^3.
template <class T>
T polydispersity_factor_uniform(T d_min, std::type_identity_t<T> d_max) {
  validate::positive("d_max", d_max);
  validate::in_range("d_min", d_min, T(0), d_max, true);
  using std::sqrt;
  const T t = sqrt(d_min / d_max);
  auto P = [t](int n) {
    T s = 0, p = 1;
    for (int i = 0; i < n; ++i, p *= t) s += p;
    return s;
  };
  const T one_t = T(1) + t;
  return T(8) / T(15) * P(3) * P(4) * P(5) / (P(8) * one_t * one_t);
}

// Lognormal: ln d ~ N(mu, sigma^2), sigma >= 0 (the geometric standard
// deviation is exp(sigma)). s = exp(-11 sigma^2 / 4), whatever mu.
template <class T>
size_moments<T> lognormal_moments(T mu, std::type_identity_t<T> sigma) {
  validate::finite("mu", mu);
  validate::non_negative("sigma", sigma);
  using std::exp;
  auto m = [&](T k) { return exp(k * mu + k * k * sigma * sigma / T(2)); };
  return {m(T(0.5)), m(T(1)), m(T(1.5)), m(T(3))};
}
template <class T>
T polydispersity_factor_lognormal(T sigma) {
  validate::non_negative("sigma", sigma);
  using std::exp;
  return exp(T(-11) * sigma * sigma / T(4));
}

// Weibull (Rosin-Rammler) with scale l > 0 and shape n > 0:
// <d^k> = l^k Gamma(1 + k/n); s depends on n only.
template <class T>
size_moments<T> weibull_moments(T scale, std::type_identity_t<T> shape) {
  validate::positive("scale", scale);
  validate::positive("shape", shape);
  using std::pow, std::tgamma;
  auto m = [&](T k) { return pow(scale, k) * tgamma(T(1) + k / shape); };
  return {m(T(0.5)), m(T(1)), m(T(1.5)), m(T(3))};
}
template <class T>
T polydispersity_factor_weibull(T shape) {
  validate::positive("shape", shape);
  using std::tgamma;
  return tgamma(T(1) + T(0.5) / shape) * tgamma(T(1) + T(1) / shape) * tgamma(T(1) + T(1.5) / shape) /
         tgamma(T(1) + T(3) / shape);
}

// Gamma distribution with shape k0 > 0 and scale th > 0:
// <d^k> = th^k Gamma(k0 + k) / Gamma(k0); s depends on k0 only (computed with
// lgamma so that large k0, i.e. narrow distributions, do not overflow).
template <class T>
size_moments<T> gamma_moments(T shape, std::type_identity_t<T> scale) {
  validate::positive("shape", shape);
  validate::positive("scale", scale);
  using std::exp, std::lgamma, std::pow;
  auto m = [&](T k) { return pow(scale, k) * exp(lgamma(shape + k) - lgamma(shape)); };
  return {m(T(0.5)), m(T(1)), m(T(1.5)), m(T(3))};
}
template <class T>
T polydispersity_factor_gamma(T shape) {
  validate::positive("shape", shape);
  using std::exp, std::lgamma;
  return exp(lgamma(shape + T(0.5)) + lgamma(shape + T(1)) + lgamma(shape + T(1.5)) - lgamma(shape + T(3)) -
             T(2) * lgamma(shape));
}

}  // namespace pendular::theory

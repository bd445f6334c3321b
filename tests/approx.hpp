// tests/approx.hpp -- a relative doctest::Approx.
//
// doctest::Approx(b) accepts a when |a - b| < epsilon (scale + max(|a|, |b|)), with
// scale = 1 by default: for quantities well below 1 (in SI units: forces of 1e-4 N,
// time steps of 1e-8 s, gaps of 1e-6 m) that is an absolute tolerance of epsilon, far
// looser than the relative one the test states, or no check at all. approx(b) is the
// same with scale 0: |a - b| < epsilon max(|a|, |b|). Against an expected value of
// exactly 0 it demands exactly 0; use an explicit absolute bound there.
#pragma once

#include <doctest/doctest.h>

namespace pendular_test {
inline doctest::Approx approx(double value) { return doctest::Approx(value).scale(0); }
}  // namespace pendular_test

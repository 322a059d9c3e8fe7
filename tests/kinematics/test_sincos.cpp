// SPDX-License-Identifier: BSD-3-Clause
// The kinematics' own sincos against the C library, to within 2 ulp over joint-angle ranges and beyond.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "../../src/kinematics/sincos.hpp"

TEST(FastSinCos, WithinTwoUlpOfLibm) {
  std::mt19937_64 rng(7);
  const double eps = std::numeric_limits<double>::epsilon();
  double worst = 0;
  for (double range : {1e-8, 1.0, 3.2, 10.0, 1000.0, 8e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      double s, c;
      sinew::detail::fast_sincos(x, s, c);
      const double es = std::abs(s - std::sin(x)), ec = std::abs(c - std::cos(x));
      // error in units of the last place of the larger of |value| and 2^-1022
      worst = std::max({worst, es / (eps * std::max(std::abs(std::sin(x)), 1e-300)),
                        ec / (eps * std::max(std::abs(std::cos(x)), 1e-300))});
      ASSERT_LE(es, 2 * eps * std::max(std::abs(std::sin(x)), 0.5 * eps)) << x;
      ASSERT_LE(ec, 2 * eps * std::max(std::abs(std::cos(x)), 0.5 * eps)) << x;
    }
  }
  std::printf("worst relative error: %.2f ulp\n", worst);
}

TEST(FastSinCos, SpecialValues) {
  double s, c;
  sinew::detail::fast_sincos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sinew::detail::fast_sincos(std::nan(""), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  sinew::detail::fast_sincos(1e10, s, c);  // falls back to the library
  EXPECT_EQ(s, std::sin(1e10));
  EXPECT_EQ(c, std::cos(1e10));
}

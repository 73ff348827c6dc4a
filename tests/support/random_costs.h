// A dense n x n pattern-to-pattern cost matrix of uniform [0, 1) values, the same for the same
// seed: the motion graph's input without a take. Gtest-free.
#pragma once

#include <Eigen/Core>
#include <random>

namespace choros::testing {

inline Eigen::MatrixXd RandomCosts(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Eigen::MatrixXd costs(n, n);
  for (int u = 0; u < n; ++u) {
    for (int v = 0; v < n; ++v) costs(u, v) = uniform(rng);
  }
  return costs;
}

}  // namespace choros::testing

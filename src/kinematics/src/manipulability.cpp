#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "bodyfollow/kinematics/chain.hpp"

namespace bodyfollow::kinematics {

Manipulability manipulability(const Jacobian& J) {
  // Singular values of J are the square roots of the eigenvalues of the 6×6 J·Jᵀ: a
  // fixed-size symmetric problem, allocation-free and cheaper than an SVD of J.
  const Eigen::Matrix<double, 6, 6> JJt = J * J.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(
      JJt, Eigen::EigenvaluesOnly);
  const auto& lambda = eig.eigenvalues();  // ascending
  Manipulability m;
  m.sigma_min = std::sqrt(std::max(0.0, lambda[0]));
  m.sigma_max = std::sqrt(std::max(0.0, lambda[5]));
  m.condition = m.sigma_min > 0.0 ? m.sigma_max / m.sigma_min
                                  : std::numeric_limits<double>::infinity();
  double product = 1.0;
  for (int i = 0; i < 6; ++i) product *= std::max(0.0, lambda[i]);
  m.yoshikawa = std::sqrt(product);
  return m;
}

}  // namespace bodyfollow::kinematics

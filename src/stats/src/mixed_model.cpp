#include "bodyfollow/stats/mixed_model.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "bodyfollow/stats/minimise.hpp"
#include "bodyfollow/stats/t_test.hpp"

namespace bodyfollow::stats {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// The data regrouped once: per group its size and the column sums of X and y, which is all
// H^-1 = I - sum_g c_g 1_g 1_g' (c_g = theta / (1 + n_g theta)) needs.
struct Prepared {
  std::vector<int> group_of_row;
  std::vector<double> group_size;
  MatrixXd group_x_sums;  // groups x p
  VectorXd group_y_sums;  // groups
  MatrixXd xtx;
  VectorXd xty;
};

Prepared prepare(const MixedModelData& d) {
  Prepared p;
  std::map<std::string, int> index;
  for (const std::string& g : d.groups) index.emplace(g, static_cast<int>(index.size()));
  const auto groups = static_cast<Eigen::Index>(index.size());
  p.group_size.assign(index.size(), 0.0);
  p.group_x_sums = MatrixXd::Zero(groups, d.design.cols());
  p.group_y_sums = VectorXd::Zero(groups);
  p.group_of_row.reserve(d.groups.size());
  for (Eigen::Index i = 0; i < d.design.rows(); ++i) {
    const int g = index.at(d.groups[static_cast<std::size_t>(i)]);
    p.group_of_row.push_back(g);
    p.group_size[static_cast<std::size_t>(g)] += 1.0;
    p.group_x_sums.row(g) += d.design.row(i);
    p.group_y_sums(g) += d.response(i);
  }
  p.xtx = d.design.transpose() * d.design;
  p.xty = d.design.transpose() * d.response;
  return p;
}

// Everything the profiled criterion yields at one theta.
struct Profile {
  double criterion = 0.0;
  double q = 0.0;  // r' H^-1 r at the GLS estimate
  VectorXd beta;
  MatrixXd xthx;  // X' H^-1 X
  // d criterion / d theta, exactly (docs/statistics.md):
  //   sum_g [n_g u_g - u_g^2 R_g^2 / sigma_hat^2 - (REML only) u_g^2 S_g' (X'H^-1X)^-1 S_g],
  // u_g = 1 / (1 + n_g theta), R_g and S_g the group sums of residuals and of X's rows.
  // Zero at an interior optimum.
  double slope = 0.0;
};

Profile profile(const MixedModelData& d, const Prepared& p, double theta, FitMethod method) {
  const auto n = static_cast<double>(d.response.size());
  const auto k = static_cast<double>(d.design.cols());
  Profile out;
  out.xthx = p.xtx;
  VectorXd xthy = p.xty;
  double log_det_h = 0.0;
  for (Eigen::Index g = 0; g < p.group_x_sums.rows(); ++g) {
    const double ng = p.group_size[static_cast<std::size_t>(g)];
    const double c = theta / (1.0 + ng * theta);
    out.xthx.noalias() -= c * p.group_x_sums.row(g).transpose() * p.group_x_sums.row(g);
    xthy.noalias() -= c * p.group_y_sums(g) * p.group_x_sums.row(g).transpose();
    log_det_h += std::log1p(ng * theta);
  }
  const Eigen::LLT<MatrixXd> llt(out.xthx);
  out.beta = llt.solve(xthy);
  // q from the residuals themselves, not y'H^-1y - beta'X'H^-1y: no cancellation when the
  // response has a large mean.
  const VectorXd r = d.response - d.design * out.beta;
  VectorXd group_r = VectorXd::Zero(p.group_y_sums.size());
  for (Eigen::Index i = 0; i < r.size(); ++i)
    group_r(p.group_of_row[static_cast<std::size_t>(i)]) += r(i);
  out.q = r.squaredNorm();
  for (Eigen::Index g = 0; g < group_r.size(); ++g) {
    const double ng = p.group_size[static_cast<std::size_t>(g)];
    out.q -= theta / (1.0 + ng * theta) * group_r(g) * group_r(g);
  }
  const double sigma2 = out.q / (method == FitMethod::ml ? n : n - k);
  for (Eigen::Index g = 0; g < group_r.size(); ++g) {
    const double ng = p.group_size[static_cast<std::size_t>(g)];
    const double u = 1.0 / (1.0 + ng * theta);
    out.slope += ng * u - u * u * group_r(g) * group_r(g) / sigma2;
    if (method == FitMethod::reml) {
      const VectorXd sg = p.group_x_sums.row(g).transpose();
      out.slope -= u * u * sg.dot(llt.solve(sg));
    }
  }
  const double two_pi = 2.0 * std::numbers::pi;
  if (method == FitMethod::ml) {
    out.criterion = n * (1.0 + std::log(two_pi * out.q / n)) + log_det_h;
  } else {
    const MatrixXd& l = llt.matrixLLT();
    double log_det_xthx = 0.0;
    for (Eigen::Index i = 0; i < l.rows(); ++i) log_det_xthx += 2.0 * std::log(l(i, i));
    out.criterion = (n - k) * (1.0 + std::log(two_pi * out.q / (n - k))) + log_det_h + log_det_xthx;
  }
  return out;
}

// Minimises over s = sqrt(theta) = sigma_b / sigma >= 0, lme4's parameter. A log-spaced scan
// brackets the global minimum (the profiled criterion need not be unimodal); Brent refines it.
double best_theta(const MixedModelData& d, const Prepared& p, FitMethod method, int& evaluations) {
  auto crit = [&](double s) {
    ++evaluations;
    return profile(d, p, s * s, method).criterion;
  };
  std::vector<double> grid{0.0};
  for (int e = -40; e <= 40; ++e) grid.push_back(std::pow(10.0, 0.1 * e));
  std::vector<double> values;
  for (double s : grid) values.push_back(crit(s));
  std::size_t best = 0;
  for (std::size_t i = 1; i < grid.size(); ++i)
    if (values[i] < values[best]) best = i;
  // A minimum beyond the grid: group variance > 10^8 residual variance, keep widening.
  while (best == grid.size() - 1 && grid.back() < 1e12) {
    grid.push_back(grid.back() * 10.0);
    values.push_back(crit(grid.back()));
    if (values.back() < values[best]) best = grid.size() - 1;
  }
  const double lo = best == 0 ? 0.0 : grid[best - 1];
  const double hi = best + 1 < grid.size() ? grid[best + 1] : grid[best];
  const Minimum m = minimise_brent(crit, lo, hi, 1e-10, 1e-14);
  if (values[0] <= m.value) return 0.0;  // the boundary: no between-participant variance
  // Brent finds the minimum only to ~sqrt(machine epsilon) (the criterion is flat there);
  // bisection on the sign of the analytic derivative pins it to rounding.
  auto slope = [&](double s) {
    ++evaluations;
    return profile(d, p, s * s, method).slope;
  };
  double a = lo;
  double b = hi;
  if (!(slope(a) < 0.0 && slope(b) > 0.0)) return m.x * m.x;  // no sign change: keep Brent's
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (a + b);
    if (mid <= a || mid >= b) break;
    (slope(mid) < 0.0 ? a : b) = mid;
  }
  const double s = 0.5 * (a + b);
  return s * s;
}

void check(const MixedModelData& d) {
  const Eigen::Index n = d.response.size();
  const Eigen::Index k = d.design.cols();
  if (d.design.rows() != n || static_cast<Eigen::Index>(d.groups.size()) != n)
    throw std::invalid_argument("fit_random_intercept: " + std::to_string(n) + " responses but " +
                                std::to_string(d.design.rows()) + " design rows and " +
                                std::to_string(d.groups.size()) + " group labels");
  if (static_cast<Eigen::Index>(d.coefficient_names.size()) != k)
    throw std::invalid_argument("fit_random_intercept: " + std::to_string(k) +
                                " design columns but " +
                                std::to_string(d.coefficient_names.size()) + " names");
  if (k < 1 || k >= n)
    throw std::invalid_argument(
        "fit_random_intercept: needs 1 <= coefficients < observations, got " + std::to_string(k) +
        " and " + std::to_string(n));
  if (!d.response.allFinite() || !d.design.allFinite())
    throw std::invalid_argument("fit_random_intercept: response or design has a non-finite value");
  std::map<std::string, int> sizes;
  for (const std::string& g : d.groups) ++sizes[g];
  if (sizes.size() < 2)
    throw std::invalid_argument("fit_random_intercept: needs at least two groups (participants)");
  // One row per participant: the intercept variance and the residual variance cannot be told
  // apart (H = (1 + theta) I, the profiled likelihood is flat in theta).
  if (sizes.size() == static_cast<std::size_t>(n))
    throw std::invalid_argument(
        "fit_random_intercept: every participant has a single row, so the random intercept is "
        "not identifiable; use repeated measures per participant or an ordinary regression");
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(d.design);
  if (qr.rank() < k)
    throw std::invalid_argument("fit_random_intercept: the design has rank " +
                                std::to_string(qr.rank()) + " < " + std::to_string(k) +
                                " columns; drop or combine collinear predictors");
}

// Satterthwaite df per coefficient (derivation: docs/statistics.md). Derivatives are exact
// in the variance components psi = (sigma_b^2, sigma^2), V = sigma_b^2 ZZ' + sigma^2 I:
//   C = (X'V^-1X)^-1,   dC/dpsi_k = C X'V^-1 V_k V^-1 X C,   V_1 = ZZ', V_2 = I,
//   d(-2 log L)/dpsi_k        = tr(B V_k) - y'P V_k P y,
//   d2(-2 log L)/dpsi_k dpsi_l = -tr(B V_k B V_l) + 2 y'P V_k P V_l P y,
// with B = P for REML and B = V^-1 for ML (beta profiled out). They are then carried by the
// chain rule to lmerTest's parameters phi = (s, sigma), s = sigma_b / sigma, so that the
// result equals lmerTest's also where the gradient does not vanish (s = 0, a singular fit):
//   A = 2 H_phi^+ (pseudo-inverse over eigenvalues > 1e-8, as lmerTest),
//   df_j = 2 C_jj^2 / (g_j' A g_j),  g_j = d C_jj / d phi.
void satterthwaite(const MixedModelData& d, const Prepared& p, MixedModelFit& fit) {
  const Eigen::Index n = d.response.size();
  const double s2 = fit.variance_residual;
  const double theta = fit.variance_group / s2;
  MatrixXd same_group(n, n);  // ZZ'
  MatrixXd v_inv(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const int gi = p.group_of_row[static_cast<std::size_t>(i)];
    const double c = theta / (1.0 + p.group_size[static_cast<std::size_t>(gi)] * theta);
    for (Eigen::Index j = 0; j < n; ++j) {
      const bool same = gi == p.group_of_row[static_cast<std::size_t>(j)];
      same_group(i, j) = same ? 1.0 : 0.0;
      v_inv(i, j) = ((i == j ? 1.0 : 0.0) - (same ? c : 0.0)) / s2;
    }
  }
  const MatrixXd& c_beta = fit.covariance;
  const MatrixXd w = v_inv * d.design;                       // V^-1 X
  const MatrixXd proj = v_inv - w * c_beta * w.transpose();  // P
  const VectorXd py = proj * d.response;
  const MatrixXd& base = fit.method == FitMethod::reml ? proj : v_inv;
  const MatrixXd base_m = base * same_group;
  // tr(A B) = sum(A o B'); every matrix here is symmetric except base_m.
  const double t11 = base_m.cwiseProduct(base_m.transpose()).sum();
  const double t12 = base_m.cwiseProduct(base).sum();
  const double t22 = base.cwiseProduct(base).sum();
  const VectorXd a1 = same_group * py;  // V_1 P y
  const VectorXd& a2 = py;              // V_2 P y
  const Eigen::Vector2d grad_psi(base_m.trace() - a1.dot(py), base.trace() - a2.dot(py));
  Eigen::Matrix2d hess_psi;
  hess_psi(0, 0) = -t11 + 2.0 * a1.dot(proj * a1);
  hess_psi(0, 1) = -t12 + 2.0 * a1.dot(proj * a2);
  hess_psi(1, 0) = hess_psi(0, 1);
  hess_psi(1, 1) = -t22 + 2.0 * a2.dot(proj * a2);

  // psi_1 = s^2 sigma^2, psi_2 = sigma^2.
  const double sd = std::sqrt(theta);
  const double sigma = std::sqrt(s2);
  Eigen::Matrix2d jac;  // d psi / d phi
  jac << 2.0 * sd * s2, 2.0 * theta * sigma, 0.0, 2.0 * sigma;
  Eigen::Matrix2d second_psi1;  // d2 psi_1 / d phi^2; psi_2's is diag(0, 2)
  second_psi1 << 2.0 * s2, 4.0 * sd * sigma, 4.0 * sd * sigma, 2.0 * theta;
  Eigen::Matrix2d hess_phi = jac.transpose() * hess_psi * jac + grad_psi(0) * second_psi1;
  hess_phi(1, 1) += 2.0 * grad_psi(1);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(hess_phi);
  Eigen::Matrix2d cov_phi = Eigen::Matrix2d::Zero();
  for (Eigen::Index k = 0; k < 2; ++k)
    if (eig.eigenvalues()(k) > 1e-8)
      cov_phi += 2.0 / eig.eigenvalues()(k) * eig.eigenvectors().col(k) *
                 eig.eigenvectors().col(k).transpose();

  const MatrixXd dc1 = c_beta * (w.transpose() * same_group * w) * c_beta;
  const MatrixXd dc2 = c_beta * (w.transpose() * w) * c_beta;
  for (std::size_t j = 0; j < fit.fixed.size(); ++j) {
    const auto jj = static_cast<Eigen::Index>(j);
    const Eigen::Vector2d g = jac.transpose() * Eigen::Vector2d(dc1(jj, jj), dc2(jj, jj));
    const double denom = g.dot(cov_phi * g);
    FixedEffect& fe = fit.fixed[j];
    if (denom > 0.0) {
      fe.df = 2.0 * c_beta(jj, jj) * c_beta(jj, jj) / denom;
      fe.p_value = two_sided_t_p_value(fe.t, fe.df);
    } else {
      fe.df = std::numeric_limits<double>::quiet_NaN();
      fe.p_value = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

}  // namespace

std::string_view to_string(FitMethod method) {
  return method == FitMethod::reml ? "REML" : "ML";
}

MixedModelData random_intercept_data(const std::vector<double>& response,
                                     const std::vector<Predictor>& predictors,
                                     const std::vector<std::string>& groups) {
  MixedModelData d;
  const auto n = static_cast<Eigen::Index>(response.size());
  d.response = Eigen::Map<const VectorXd>(response.data(), n);
  d.design.resize(n, static_cast<Eigen::Index>(predictors.size()) + 1);
  d.design.col(0).setOnes();
  d.coefficient_names.push_back("(Intercept)");
  for (std::size_t k = 0; k < predictors.size(); ++k) {
    const Predictor& pr = predictors[k];
    if (static_cast<Eigen::Index>(pr.values.size()) != n)
      throw std::invalid_argument("random_intercept_data: predictor '" + pr.name + "' has " +
                                  std::to_string(pr.values.size()) + " values, response " +
                                  std::to_string(n));
    d.design.col(static_cast<Eigen::Index>(k) + 1) =
        Eigen::Map<const VectorXd>(pr.values.data(), n);
    d.coefficient_names.push_back(pr.name);
  }
  d.groups = groups;
  return d;
}

MixedModelFit fit_random_intercept(const MixedModelData& data, FitMethod method) {
  check(data);
  const Prepared prepared = prepare(data);
  MixedModelFit fit;
  fit.method = method;
  fit.observations = static_cast<std::size_t>(data.response.size());
  fit.group_count = prepared.group_size.size();
  const double theta = best_theta(data, prepared, method, fit.evaluations);
  const Profile at = profile(data, prepared, theta, method);
  const auto n = static_cast<double>(data.response.size());
  const auto k = static_cast<double>(data.design.cols());
  fit.variance_residual = at.q / (method == FitMethod::reml ? n - k : n);
  fit.variance_group = theta * fit.variance_residual;
  fit.singular = theta == 0.0;
  fit.criterion = at.criterion;
  fit.log_likelihood = -0.5 * at.criterion;
  fit.covariance = fit.variance_residual * at.xthx.inverse();
  for (Eigen::Index j = 0; j < data.design.cols(); ++j) {
    FixedEffect fe;
    fe.name = data.coefficient_names[static_cast<std::size_t>(j)];
    fe.estimate = at.beta(j);
    fe.std_error = std::sqrt(fit.covariance(j, j));
    fe.t = fe.estimate / fe.std_error;
    fit.fixed.push_back(fe);
  }
  satterthwaite(data, prepared, fit);
  return fit;
}

}  // namespace bodyfollow::stats

// Random-intercept linear mixed model against lme4::lmer (REML and ML) with lmerTest's
// Satterthwaite df, on the committed datasets; values from reference/make_reference.R.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "bodyfollow/stats/mixed_model.hpp"
#include "reference_values.hpp"

namespace bodyfollow::stats {
namespace {

using testing::DataFile;

struct Case {
  const char* name;  // reference key prefix
  const char* file;
  const char* response;
  std::vector<const char*> predictors;  // in the R formula's order
  const char* group;
  std::vector<const char*> r_names;  // R's coefficient names, intercept first
};

std::vector<Case> cases() {
  return {
      {"cleaning_time",
       "cleaning_mixed.csv",
       "task_time",
       {"coupled_share"},
       "participant",
       {"(Intercept)", "coupled_share"}},
      {"cleaning_time_trial",
       "cleaning_mixed.csv",
       "task_time",
       {"coupled_share", "trial"},
       "participant",
       {"(Intercept)", "coupled_share", "trial"}},
      {"cleaning_tlx",
       "cleaning_mixed.csv",
       "tlx",
       {"coupled_share"},
       "participant",
       {"(Intercept)", "coupled_share"}},
      // Published example: lme4's sleepstudy (Belenky et al. 2003).
      {"sleepstudy",
       "sleepstudy_belenky2003.csv",
       "reaction",
       {"days"},
       "subject",
       {"(Intercept)", "days"}},
  };
}

MixedModelData load(const Case& c) {
  const DataFile data(c.file);
  std::vector<Predictor> predictors;
  for (const char* p : c.predictors) predictors.push_back({p, data.numbers(p)});
  return random_intercept_data(data.numbers(c.response), predictors, data.text(c.group));
}

class MixedModelGolden : public ::testing::TestWithParam<std::tuple<std::size_t, FitMethod>> {};

TEST_P(MixedModelGolden, MatchesLme4AndLmerTest) {
  const Case c = cases()[std::get<0>(GetParam())];
  const FitMethod method = std::get<1>(GetParam());
  const MixedModelFit fit = fit_random_intercept(load(c), method);
  // Appends only: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
  std::string prefix = c.name;
  prefix += method == FitMethod::reml ? ".reml" : ".ml";
  EXPECT_FALSE(fit.singular);
  EXPECT_MATCHES_R(fit.variance_group, prefix + ".var_group");
  EXPECT_MATCHES_R(fit.variance_residual, prefix + ".var_residual");
  EXPECT_MATCHES_R(fit.log_likelihood, prefix + ".loglik");
  ASSERT_EQ(fit.fixed.size(), c.r_names.size());
  for (std::size_t j = 0; j < fit.fixed.size(); ++j) {
    const FixedEffect& fe = fit.fixed[j];
    const std::string key = prefix + "." + c.r_names[j];
    EXPECT_MATCHES_R(fe.estimate, key + ".estimate");
    EXPECT_MATCHES_R(fe.std_error, key + ".se");
    EXPECT_MATCHES_R(fe.df, key + ".df");
    EXPECT_MATCHES_R(fe.t, key + ".t");
    EXPECT_MATCHES_R(fe.p_value, key + ".p");
  }
}

INSTANTIATE_TEST_SUITE_P(Golden, MixedModelGolden,
                         ::testing::Combine(::testing::Values(0u, 1u, 2u, 3u),
                                            ::testing::Values(FitMethod::reml, FitMethod::ml)));

// Row order must not matter: the same data shuffled give the same fit, to the precision the
// optimum's location allows (about 1e-8 relative in s; the estimates follow it linearly).
TEST(MixedModel, RowOrderDoesNotMatter) {
  MixedModelData d = load(cases()[1]);
  const MixedModelFit a = fit_random_intercept(d);
  MixedModelData r = d;
  const Eigen::Index n = d.response.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index from = (i * 7) % n;  // 7 is coprime with 48: a permutation
    r.response(i) = d.response(from);
    r.design.row(i) = d.design.row(from);
    r.groups[static_cast<std::size_t>(i)] = d.groups[static_cast<std::size_t>(from)];
  }
  const MixedModelFit b = fit_random_intercept(r);
  for (std::size_t j = 0; j < a.fixed.size(); ++j) {
    EXPECT_NEAR(a.fixed[j].estimate, b.fixed[j].estimate, 1e-7 * std::fabs(a.fixed[j].estimate));
    EXPECT_NEAR(a.fixed[j].df, b.fixed[j].df, 1e-6 * a.fixed[j].df);
  }
}

// No between-participant variance: the fit lands on the boundary and says so.
TEST(MixedModel, SingularFitWhenGroupsDoNotDiffer) {
  std::vector<double> y;
  std::vector<double> x;
  std::vector<std::string> g;
  for (int p = 0; p < 6; ++p)
    for (int t = 0; t < 4; ++t) {
      x.push_back(t);
      // Group means exactly equal and a within-group spread: sigma_b^2 estimate is 0.
      y.push_back(10.0 + 2.0 * t + ((t + p) % 2 == 0 ? 1.0 : -1.0));
      g.push_back(std::to_string(p));
    }
  const MixedModelFit fit = fit_random_intercept(random_intercept_data(y, {{"x", x}}, g));
  EXPECT_TRUE(fit.singular);
  EXPECT_EQ(fit.variance_group, 0.0);
  EXPECT_NEAR(fit.fixed[1].estimate, 2.0, 1e-12);
}

TEST(MixedModel, RejectsBadInput) {
  const std::vector<double> y{1, 2, 3, 4, 5, 6};
  const std::vector<std::string> g{"a", "a", "b", "b", "c", "c"};
  const std::vector<std::string> one_group(6, "a");
  EXPECT_THROW((void)fit_random_intercept(random_intercept_data(y, {}, one_group)),
               std::invalid_argument);
  // Collinear predictors: x2 = 2 x1.
  const std::vector<double> x1{1, 2, 3, 1, 2, 3};
  const std::vector<double> x2{2, 4, 6, 2, 4, 6};
  EXPECT_THROW((void)fit_random_intercept(random_intercept_data(y, {{"x1", x1}, {"x2", x2}}, g)),
               std::invalid_argument);
  EXPECT_THROW((void)random_intercept_data(y, {{"short", {1.0}}}, g), std::invalid_argument);
  // One row per participant (e.g. a single cleaning trial each): not identifiable.
  const std::vector<std::string> distinct{"a", "b", "c", "d", "e", "f"};
  EXPECT_THROW((void)fit_random_intercept(random_intercept_data(y, {{"x1", x1}}, distinct)),
               std::invalid_argument);
}

}  // namespace
}  // namespace bodyfollow::stats

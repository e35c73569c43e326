# Study statistics: hypothesis tests, linear mixed model, NASA-TLX, Likert summaries and the
# questionnaire reader. Eigen and header-only Boost.Math only, so it builds and tests without
# the simulator (see docs/architecture.md, Decisions).
bodyfollow_module(stats
  SOURCES
    src/descriptive.cpp
    src/minimise.cpp
    src/variance_test.cpp
    src/t_test.cpp
    src/group_comparison.cpp
    src/mixed_model.cpp
    src/nasa_tlx.cpp
    src/likert.cpp
    src/questionnaire_csv.cpp
    src/questionnaire_analysis.cpp
  DEPENDS Eigen3::Eigen
  PRIVATE_DEPENDS bodyfollow_boost_math)

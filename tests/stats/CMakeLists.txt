bodyfollow_test(stats_tests
  SOURCES
    reference_values.cpp
    minimise_test.cpp
    hypothesis_test_golden_test.cpp
    mixed_model_golden_test.cpp
    nasa_tlx_test.cpp
    likert_test.cpp
    questionnaire_csv_test.cpp
    questionnaire_analysis_test.cpp
  DEPENDS bodyfollow::stats)

# The command-line end: `bodyfollow analyze` on a study folder holding the example
# questionnaire (a link to data/questionnaire_example.csv) prints the paired weighted-TLX row
# with the values R gives (reference/reference_values.csv: t 2.72, p 0.020).
add_test(NAME analyze_questionnaire_example
         COMMAND bodyfollow analyze ${CMAKE_CURRENT_SOURCE_DIR}/data/study_example)
set_tests_properties(analyze_questionnaire_example PROPERTIES
  PASS_REGULAR_EXPRESSION "\\| weighted TLX \\| 13\\.22 \\| \\[2\\.54, 23\\.90\\] \\| 2\\.72 \\| 11 \\| 0\\.020 \\|")
add_test(NAME analyze_fails_without_questionnaire
         COMMAND bodyfollow analyze ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(analyze_fails_without_questionnaire PROPERTIES WILL_FAIL TRUE)

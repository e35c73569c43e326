# Tests of bodyfollow::config: strict reading, writing, reference docs, committed files.
bodyfollow_test(config_tests
  SOURCES
    reader_all_problems_test.cpp
    reader_types_test.cpp
    round_trip_test.cpp
    writer_test.cpp
    markdown_reference_test.cpp
    committed_files_test.cpp
  DEPENDS bodyfollow::config GTest::gmock rapidcheck rapidcheck_gtest)

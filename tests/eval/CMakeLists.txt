bodyfollow_test(eval_tests
  SOURCES
    log_test.cpp
  DEPENDS bodyfollow::eval)

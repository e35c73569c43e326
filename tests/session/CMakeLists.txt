bodyfollow_test(session_tests
  SOURCES
    session_test.cpp
    scripted_operator_test.cpp
  DEPENDS bodyfollow::session bodyfollow::sim)

# Strict YAML <-> configuration structs (set-up time only; never on the real-time path).
bodyfollow_module(config
  SOURCES
    src/placeholder.cpp
  DEPENDS bodyfollow::core
  PRIVATE_DEPENDS yaml-cpp)

# Pure real-time layer: value types, config structs, hybrid mapping, coupling, safety rules,
# session step. Eigen only (checked at the top level).
bodyfollow_module(core
  SOURCES
    src/placeholder.cpp
  DEPENDS Eigen3::Eigen)

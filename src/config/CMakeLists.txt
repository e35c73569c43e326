# Strict YAML <-> configuration structs (set-up time only; never on the real-time path).
bodyfollow_module(config
  SOURCES
    src/config_error.cpp
    src/schema.cpp
    src/yaml_document.cpp
    src/source_file.cpp
    src/text_layout.cpp
    src/yaml_writer.cpp
    src/markdown_reference.cpp
  DEPENDS bodyfollow::core bodyfollow::kinematics
  PRIVATE_DEPENDS yaml-cpp)

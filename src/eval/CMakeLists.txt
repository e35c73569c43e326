# Session logs, measures, replay, (later) synthetic operator, study runner, statistics.
bodyfollow_module(eval
  SOURCES
    src/crc32.cpp
    src/log_file.cpp
    src/log_reader.cpp
    src/async_log_writer.cpp
  DEPENDS bodyfollow::core Threads::Threads)

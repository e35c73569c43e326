# Operator display: renderer (Cairo), render thread, encoders (PNG, JPEG, MP4 via ffmpeg),
# the desktop operator's window (SDL2).
bodyfollow_module(gui
  SOURCES
    src/arm_markers.cpp
    src/desktop_input.cpp
    src/desktop_window.cpp
    src/display_renderer.cpp
    src/display_thread.cpp
    src/draw_back_view.cpp
    src/draw_region.cpp
    src/draw_status.cpp
    src/draw_top_view.cpp
    src/example_states.cpp
    src/jpeg_encoder.cpp
    src/mp4_writer.cpp
    src/paint.cpp
    src/png_writer.cpp
    src/session_snapshot.cpp
    src/view_geometry.cpp
  DEPENDS bodyfollow::core bodyfollow::kinematics Threads::Threads
  PRIVATE_DEPENDS PkgConfig::CAIRO PkgConfig::TURBOJPEG PkgConfig::SDL2)

# Tests of the operator display (src/gui).
# Fontconfig only for the tests: they free its caches at exit for the leak checker.
pkg_check_modules(FONTCONFIG REQUIRED IMPORTED_TARGET fontconfig)
bodyfollow_test(gui_tests
  SOURCES
    golden_image_test.cpp
    renderer_test.cpp
    display_thread_test.cpp
    encoders_test.cpp
    desktop_input_test.cpp
    release_font_caches.cpp
  DEPENDS bodyfollow::gui PkgConfig::CAIRO PkgConfig::TURBOJPEG PkgConfig::FONTCONFIG)

# Every dependency is a Debian 12 package installed by scripts/setup-debian.sh.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(mujoco REQUIRED)
# Boost.Math (libboost-math-dev) for the statistics module's distributions; header-only, so
# no component is needed.
find_package(Boost 1.74 REQUIRED)
# Debian ships NLopt's C target and its C++ target under the same package name; the plain
# find_package(NLopt) finds the C one. Point at the nlopt_cxx config for NLopt::nlopt_cxx.
find_package(NLopt REQUIRED CONFIG NO_DEFAULT_PATH
             PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx)
if(NOT TARGET NLopt::nlopt_cxx)
  message(FATAL_ERROR "NLopt's C++ target NLopt::nlopt_cxx not found: install libnlopt-cxx-dev "
                      "(scripts/setup-debian.sh)")
endif()

# urdfdom's config exports urdfdom::urdfdom_model but not its include folders.
add_library(bodyfollow_urdfdom INTERFACE)
target_link_libraries(bodyfollow_urdfdom INTERFACE urdfdom::urdfdom_model)
target_include_directories(bodyfollow_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})

# KDL is only the comparison in tests and benchmarks, never a dependency of a module.
add_library(bodyfollow_kdl INTERFACE)
target_link_libraries(bodyfollow_kdl INTERFACE ${orocos_kdl_LIBRARIES})
target_include_directories(bodyfollow_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS})

# The operator display (src/gui): Cairo for drawing, libturbojpeg for streaming frames, SDL2
# for the desktop operator's window.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
pkg_check_modules(TURBOJPEG REQUIRED IMPORTED_TARGET libturbojpeg)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2)

# Boost's headers only, without the compiled libraries' targets (src/stats).
add_library(bodyfollow_boost_math INTERFACE)
target_link_libraries(bodyfollow_boost_math INTERFACE Boost::headers)

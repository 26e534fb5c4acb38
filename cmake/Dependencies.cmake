# Host dependencies, found the way Debian 12 ships them:
#   box2d and Eigen3: CMake config packages with imported targets;
#   ODE and LCM: pkg-config files only;
#   cmocka: a config file that sets CMOCKA_INCLUDE_DIR / CMOCKA_LIBRARIES
#   but defines no imported target, so we make one.
find_package(PkgConfig REQUIRED)
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_package(cmocka CONFIG REQUIRED)
if(NOT TARGET swarmhh::cmocka)
  add_library(swarmhh::cmocka INTERFACE IMPORTED)
  set_target_properties(swarmhh::cmocka PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${CMOCKA_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${CMOCKA_LIBRARIES}")
endif()
find_program(LCM_LOGPLAYER lcm-logplayer)

# crpfb-detect, the command-line detector (public API only). Needs cJSON
# (libcjson-dev) and libsndfile (libsndfile1-dev), found with pkg-config.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(CRPFB_CLI_DEPS QUIET IMPORTED_TARGET libcjson sndfile)
endif()
if(NOT TARGET PkgConfig::CRPFB_CLI_DEPS)
  message(WARNING "crpfb-detect not built: cJSON and libsndfile not found "
                  "(apt-get install libcjson-dev libsndfile1-dev), or -DCRPFB_BUILD_CLI=OFF")
  return()
endif()

add_executable(crpfb-detect main.c options.c input.c output.c)
set_target_properties(crpfb-detect PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(crpfb-detect PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
target_compile_options(crpfb-detect PRIVATE ${CRPFB_APP_WARNINGS})
target_link_libraries(crpfb-detect PRIVATE crpfb::crpfb PkgConfig::CRPFB_CLI_DEPS m)
if(CRPFB_OPENMP)
  target_link_libraries(crpfb-detect PRIVATE OpenMP::OpenMP_C)
endif()
install(TARGETS crpfb-detect RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

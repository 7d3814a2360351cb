# crpfb - CMake build (the GNU make build in Makefile is the other one).
#
#   cmake -S . -B build-cmake
#   cmake --build build-cmake -j2
#   ctest --test-dir build-cmake --output-on-failure
#   cmake --install build-cmake --prefix /some/prefix
#
# Options: CRPFB_DOUBLE (real type double), CRPFB_OPENMP (host threads),
#          CRPFB_BUILD_TESTS (CMocka unit tests and the install check),
#          CRPFB_BUILD_SHARED (libcrpfb.so; off on bare-metal targets),
#          CRPFB_BUILD_CLI (the crpfb-detect tool; off when cross-compiling),
#          CRPFB_STACK_USAGE (gcc -Wstack-usage limit, 0 for sanitizer builds),
#          CRPFB_PYTHON_INSTALL_DIR (the pip build: where libcrpfb.so goes),
#          CRPFB_DEFINES (other crpfb_config.h options, e.g. "CRPFB_MAX_THREADS=8";
#          like CRPFB_DOUBLE and CRPFB_OPENMP they reach consumers through
#          crpfb::crpfb and crpfb.pc).
#
# Sanitizers, for example:
#   cmake -S . -B build-cmake-asan -DCMAKE_BUILD_TYPE=Debug -DCRPFB_STACK_USAGE=0 \
#     -DCMAKE_C_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=all"
#
# Builds the static libcrpfb.a (target crpfb::crpfb) and the shared
# libcrpfb.so (target crpfb::shared) from the sources listed below; installs the headers, both
# libraries, crpfbConfig.cmake (find_package(crpfb)), crpfb.pc (the shared library, with its
# run path) and crpfb-static.pc (the static library).
# Keep the build directory out of build/, which belongs to the Makefile.

cmake_minimum_required(VERSION 3.16)

# The version lives in include/crpfb/crpfb_types.h.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/crpfb/crpfb_types.h" _crpfb_ver_lines
     REGEX "^#define CRPFB_VERSION_(MAJOR|MINOR|PATCH) [0-9]+")
foreach(_part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define CRPFB_VERSION_${_part} ([0-9]+).*" "\\1"
         _crpfb_ver_${_part} "${_crpfb_ver_lines}")
endforeach()

project(crpfb
        VERSION ${_crpfb_ver_MAJOR}.${_crpfb_ver_MINOR}.${_crpfb_ver_PATCH}
        DESCRIPTION "Track-before-detect with a cost-reference particle filter bank"
        LANGUAGES C)

option(CRPFB_DOUBLE "Real type double instead of float" OFF)
option(CRPFB_OPENMP "Split the filter bank across host threads (OpenMP)" ON)
option(CRPFB_GRID_SMALL "Grid evaluation in little memory (16-bit states, moves stored at init, docs/grid.md)" OFF)
# gcc -Wstack-usage limit for src/ in bytes, as the Makefile's STACK_LIMIT
# (1024 on the host; the firmware build holds frames to 512). 0: off, e.g.
# for sanitizer builds, whose instrumented frames are larger.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(_crpfb_stack_default 512)
else()
  set(_crpfb_stack_default 1024)
endif()
set(CRPFB_STACK_USAGE ${_crpfb_stack_default} CACHE STRING "gcc -Wstack-usage limit for src/ (0 disables)")
# Tests by default only at top level and when the host can run them.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR AND NOT CMAKE_CROSSCOMPILING)
  set(_crpfb_tests_default ON)
else()
  set(_crpfb_tests_default OFF)
endif()
option(CRPFB_BUILD_TESTS "Build the CMocka unit tests and the install check" ${_crpfb_tests_default})
# The shared library where the platform has them (not on bare-metal targets,
# e.g. port/qemu-mps2-an386/arm-none-eabi.cmake).
get_property(_crpfb_shared_ok GLOBAL PROPERTY TARGET_SUPPORTS_SHARED_LIBS)
if(_crpfb_shared_ok)
  set(_crpfb_shared_default ON)
else()
  set(_crpfb_shared_default OFF)
endif()
option(CRPFB_BUILD_SHARED "Build libcrpfb.so besides libcrpfb.a" ${_crpfb_shared_default})
# The command-line detector crpfb-detect (tools/cli), on hosts.
if(CMAKE_CROSSCOMPILING)
  set(_crpfb_cli_default OFF)
else()
  set(_crpfb_cli_default ON)
endif()
option(CRPFB_BUILD_CLI "Build and install crpfb-detect (needs cJSON and libsndfile)" ${_crpfb_cli_default})

if(CMAKE_BINARY_DIR STREQUAL "${CMAKE_SOURCE_DIR}/build")
  message(FATAL_ERROR "build/ belongs to the Makefile; use another directory, e.g. build-cmake/")
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

if(CRPFB_OPENMP)
  find_package(OpenMP REQUIRED COMPONENTS C)
endif()

# The library's sources, one line per layer of src/ (mk/sources.mk lists the
# same files for the Makefile build). The kernels are one file per
# instruction set: x86-64 builds every x86 file with its own flags (the CPU
# is probed at crpfb_init), AArch64 the NEON file, other targets (Cortex-M)
# only the scalar one; a Cortex-M55 or M85 (Helium) the MVE file too (empty
# unless the flags give MVE-F).
set(CRPFB_SRC_CORE    src/core/status.c src/core/workspace.c)
set(CRPFB_SRC_DETECTOR src/detector/check.c src/detector/detector.c src/detector/fields.c
                       src/detector/kernel_select.c src/detector/presets.c src/detector/registry.c
                       src/detector/background.c)
set(CRPFB_SRC_ALGO    src/algo/bank.c src/algo/bank_grid.c src/algo/crpf.c src/algo/followup.c src/algo/followup_search.c
                      src/algo/resample.c src/algo/crpf_fb.c src/algo/chirplet_chain.c src/algo/track_tv.c)
set(CRPFB_SRC_MODEL   src/model/prior.c src/model/dynamics.c src/model/bounds.c src/model/front_end.c
                       src/model/whiten.c src/model/lines.c)
set(CRPFB_SRC_KERNELS src/kernels/dispatch.c src/kernels/kernels_scalar.c src/kernels/powermap.c)
set(CRPFB_SRC_KERNELS_X86  src/kernels/cpu_x86.c src/kernels/kernels_sse2.c
                           src/kernels/kernels_avx2.c src/kernels/kernels_avx512.c)
set(CRPFB_SRC_KERNELS_NEON src/kernels/kernels_neon.c)
set(CRPFB_SRC_KERNELS_MVE  src/kernels/kernels_mve.c)
set(CRPFB_SRC_RNG     src/rng/rng.c)
set(CRPFB_SRC_STATS   src/stats/gev.c src/stats/threshold.c src/stats/threshold_table.c
                      src/stats/calibrate.c src/stats/hull.c)
set(CRPFB_SRC_EVAL    src/eval/noise.c)
set(CRPFB_SRC_STREAM  src/stream/stream.c src/stream/channels.c src/stream/normalise.c
                      src/stream/events.c)
set(CRPFB_SOURCES ${CRPFB_SRC_CORE} ${CRPFB_SRC_DETECTOR} ${CRPFB_SRC_ALGO} ${CRPFB_SRC_MODEL} ${CRPFB_SRC_KERNELS}
                  ${CRPFB_SRC_RNG} ${CRPFB_SRC_STATS} ${CRPFB_SRC_EVAL} ${CRPFB_SRC_STREAM})
string(TOLOWER "${CMAKE_SYSTEM_PROCESSOR}" _crpfb_cpu)
if(_crpfb_cpu MATCHES "^(x86_64|amd64)$")
  list(APPEND CRPFB_SOURCES ${CRPFB_SRC_KERNELS_X86})
  set_source_files_properties(src/kernels/kernels_sse2.c PROPERTIES COMPILE_OPTIONS "-msse2")
  set_source_files_properties(src/kernels/kernels_avx2.c PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(src/kernels/kernels_avx512.c PROPERTIES COMPILE_OPTIONS "-mavx512f;-mfma")
  set(CRPFB_WIDE_KERNELS src/kernels/kernels_avx2.c src/kernels/kernels_avx512.c)
elseif(_crpfb_cpu MATCHES "^(aarch64|arm64)$")
  list(APPEND CRPFB_SOURCES ${CRPFB_SRC_KERNELS_NEON})
elseif(_crpfb_cpu MATCHES "^cortex-m(55|85)$")
  list(APPEND CRPFB_SOURCES ${CRPFB_SRC_KERNELS_MVE})
endif()
file(GLOB CRPFB_PUBLIC_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/crpfb/*.h")

# Definitions that change the ABI (real type, workspace size) travel with the
# targets to every consumer.
set(CRPFB_PUBLIC_DEFS "")
if(CRPFB_DOUBLE)
  list(APPEND CRPFB_PUBLIC_DEFS CRPFB_DOUBLE)
endif()
if(CRPFB_OPENMP)
  list(APPEND CRPFB_PUBLIC_DEFS CRPFB_OPENMP)
endif()
if(CRPFB_GRID_SMALL)
  list(APPEND CRPFB_PUBLIC_DEFS CRPFB_GRID_SMALL=1)
endif()
# Other options of crpfb_config.h (CRPFB_MAX_THREADS=8;CRPFB_CHUNK=128, ...)
# change the workspace size too: given here, they travel the same way.
set(CRPFB_DEFINES "" CACHE STRING "Extra crpfb_config.h options, a ;-list such as CRPFB_MAX_THREADS=8")
list(APPEND CRPFB_PUBLIC_DEFS ${CRPFB_DEFINES})

# the one list of warning flags: the library's, and the programs' around it
set(CRPFB_WARNINGS -Wall -Wextra -Wpedantic -Werror -Wshadow -Wstrict-prototypes)
set(CRPFB_APP_WARNINGS -Wall -Wextra -Werror)
# -ffp-contract=fast: fuse multiply-adds in the kernel (ISO C mode turns
# contraction off by default); no errno from libm.
set(CRPFB_FPFLAGS -ffp-contract=fast -fno-math-errno)

# One set of position-independent objects feeds both libraries.
add_library(crpfb_objects OBJECT ${CRPFB_SOURCES})
set_target_properties(crpfb_objects PROPERTIES
  C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(crpfb_objects
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(crpfb_objects PUBLIC ${CRPFB_PUBLIC_DEFS})
target_compile_options(crpfb_objects PRIVATE ${CRPFB_WARNINGS} ${CRPFB_FPFLAGS})
if(CMAKE_C_COMPILER_ID STREQUAL "GNU" AND CRPFB_STACK_USAGE GREATER 0)
  # Stack frames in src/ stay small (firmware budget); the wide x86 kernels
  # spill vector registers (host only).
  target_compile_options(crpfb_objects PRIVATE -Wstack-usage=${CRPFB_STACK_USAGE})
  foreach(_wide IN LISTS CRPFB_WIDE_KERNELS)
    get_source_file_property(_opts ${_wide} COMPILE_OPTIONS)
    set_source_files_properties(${_wide} PROPERTIES COMPILE_OPTIONS "${_opts};-Wstack-usage=4096")
  endforeach()
endif()
if(CRPFB_OPENMP)
  target_link_libraries(crpfb_objects PRIVATE OpenMP::OpenMP_C)
endif()

function(crpfb_library target kind export_name)
  add_library(${target} ${kind} $<TARGET_OBJECTS:crpfb_objects>)
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME crpfb
    EXPORT_NAME ${export_name}
    C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_definitions(${target} PUBLIC ${CRPFB_PUBLIC_DEFS})
  # For the static library these become link-only dependencies of consumers.
  if(CRPFB_OPENMP)
    target_link_libraries(${target} PRIVATE OpenMP::OpenMP_C)
  endif()
  target_link_libraries(${target} PRIVATE m)
endfunction()

crpfb_library(crpfb_static STATIC crpfb)
add_library(crpfb::crpfb ALIAS crpfb_static) # same name as after find_package(crpfb)
set(CRPFB_INSTALL_TARGETS crpfb_static)
if(CRPFB_BUILD_SHARED)
  crpfb_library(crpfb_shared SHARED shared)
  set_target_properties(crpfb_shared PROPERTIES
    VERSION ${PROJECT_VERSION}
    SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  add_library(crpfb::shared ALIAS crpfb_shared)
  list(APPEND CRPFB_INSTALL_TARGETS crpfb_shared)
endif()

if(CRPFB_BUILD_CLI)
  add_subdirectory(tools/cli)
endif()

# ---- install -------------------------------------------------------------------

set(CRPFB_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/crpfb")

install(FILES ${CRPFB_PUBLIC_HEADERS} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/crpfb")
install(TARGETS ${CRPFB_INSTALL_TARGETS}
  EXPORT crpfbTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(EXPORT crpfbTargets NAMESPACE crpfb:: DESTINATION "${CRPFB_CMAKE_DIR}")

configure_package_config_file(cmake/crpfbConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/crpfbConfig.cmake"
  INSTALL_DESTINATION "${CRPFB_CMAKE_DIR}")
# 0.x: a new minor version may break the API.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/crpfbConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/crpfbConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/crpfbConfigVersion.cmake"
        DESTINATION "${CRPFB_CMAKE_DIR}")

# Python package build (pip, scikit-build-core): libcrpfb.so as
# <dir>/libcrpfb.so and crpfb-detect as <dir>/bin/crpfb-detect, in the
# install component "python".
set(CRPFB_PYTHON_INSTALL_DIR "" CACHE STRING "Install libcrpfb.so into this directory as component python (the pip build)")
if(CRPFB_PYTHON_INSTALL_DIR)
  if(NOT CRPFB_BUILD_SHARED)
    message(FATAL_ERROR "CRPFB_PYTHON_INSTALL_DIR needs CRPFB_BUILD_SHARED=ON")
  endif()
  install(FILES $<TARGET_FILE:crpfb_shared> DESTINATION "${CRPFB_PYTHON_INSTALL_DIR}"
          RENAME libcrpfb.so COMPONENT python)
  install(FILES LICENSE DESTINATION "${CRPFB_PYTHON_INSTALL_DIR}" COMPONENT python)
  # crpfb-detect too (linked with the static library), as <dir>/bin/crpfb-detect:
  # the package's console command crpfb-detect runs it
  if(TARGET crpfb-detect)
    install(TARGETS crpfb-detect RUNTIME DESTINATION "${CRPFB_PYTHON_INSTALL_DIR}/bin"
            COMPONENT python)
  else()
    message(WARNING "the Python package is built without crpfb-detect (see tools/cli)")
  endif()
endif()

# pkg-config: relocatable (prefix found from the .pc file's own place).
set(CRPFB_PC_DIR "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(CRPFB_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH _pc_up "/prefix/${CRPFB_PC_DIR}" "/prefix")
  string(REGEX REPLACE "/$" "" _pc_up "${_pc_up}")
  set(CRPFB_PC_PREFIX "\${pcfiledir}/${_pc_up}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(CRPFB_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  set(CRPFB_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(CRPFB_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(CRPFB_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
set(CRPFB_PC_CFLAGS "")
foreach(_d IN LISTS CRPFB_PUBLIC_DEFS)
  string(APPEND CRPFB_PC_CFLAGS " -D${_d}")
endforeach()
set(CRPFB_PC_LIBS_PRIVATE "-lm")
if(CRPFB_OPENMP)
  string(APPEND CRPFB_PC_LIBS_PRIVATE " ${OpenMP_C_FLAGS}")
endif()
# crpfb.pc: the shared library (with its run path, when built) -- else the
# static one; crpfb-static.pc: always the static library.
configure_file(cmake/crpfb.pc.in "${CMAKE_CURRENT_BINARY_DIR}/crpfb.pc" @ONLY)
configure_file(cmake/crpfb-static.pc.in "${CMAKE_CURRENT_BINARY_DIR}/crpfb-static.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/crpfb.pc" "${CMAKE_CURRENT_BINARY_DIR}/crpfb-static.pc"
        DESTINATION "${CRPFB_PC_DIR}")

# ---- tests ---------------------------------------------------------------------

if(CRPFB_BUILD_TESTS)
  enable_testing()

  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(CMOCKA QUIET IMPORTED_TARGET cmocka)
  endif()
  if(TARGET PkgConfig::CMOCKA)
    set(CRPFB_CMOCKA PkgConfig::CMOCKA)
  else()
    find_path(CMOCKA_INCLUDE_DIR cmocka.h)
    find_library(CMOCKA_LIBRARY cmocka)
    if(NOT CMOCKA_INCLUDE_DIR OR NOT CMOCKA_LIBRARY)
      message(FATAL_ERROR "CMocka not found (apt-get install libcmocka-dev), or configure with -DCRPFB_BUILD_TESTS=OFF")
    endif()
    add_library(crpfb_cmocka INTERFACE)
    target_include_directories(crpfb_cmocka INTERFACE "${CMOCKA_INCLUDE_DIR}")
    target_link_libraries(crpfb_cmocka INTERFACE "${CMOCKA_LIBRARY}")
    set(CRPFB_CMOCKA crpfb_cmocka)
  endif()

  file(GLOB CRPFB_UNIT_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/tests/unit/test_*.c")
  foreach(_src IN LISTS CRPFB_UNIT_TESTS)
    get_filename_component(_name "${_src}" NAME_WE)
    add_executable(${_name} "${_src}")
    set_target_properties(${_name} PROPERTIES
      C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
      RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/tests")
    target_include_directories(${_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/tests/unit")
    target_compile_options(${_name} PRIVATE ${CRPFB_APP_WARNINGS})
    target_link_libraries(${_name} PRIVATE crpfb::crpfb ${CRPFB_CMOCKA} m)
    if(CRPFB_OPENMP)
      target_link_libraries(${_name} PRIVATE OpenMP::OpenMP_C)
    endif()
    add_test(NAME ${_name} COMMAND ${_name})
  endforeach()

  # Install into a scratch prefix, then build a consumer with
  # find_package(crpfb) and with pkg-config (static and shared).
  if(NOT CRPFB_BUILD_SHARED)
    message(FATAL_ERROR "the install check needs CRPFB_BUILD_SHARED=ON")
  endif()
  # The consumer is built with this build's C and linker flags (a sanitizer
  # build's library needs the sanitizer runtime in the consumer too).
  add_test(NAME install_consumer
    COMMAND "${CMAKE_COMMAND}" -E env
            "CONSUMER_CFLAGS=${CMAKE_C_FLAGS}" "CONSUMER_LDFLAGS=${CMAKE_EXE_LINKER_FLAGS}"
            sh "${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check.sh"
            "${CMAKE_CURRENT_BINARY_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/tests/install/consumer"
            "${CMAKE_COMMAND}" "${CMAKE_C_COMPILER}" "$<CONFIG>")
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)
endif()

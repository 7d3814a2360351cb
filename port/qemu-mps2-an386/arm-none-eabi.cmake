# arm-none-eabi.cmake - CMake toolchain file for the Cortex-M4F (mps2-an386).
#
#   cmake -B build-m4 -DCMAKE_TOOLCHAIN_FILE=port/qemu-mps2-an386/arm-none-eabi.cmake
#
# Float build, hardware single-precision FPU, no OpenMP (CRPFB_MAX_THREADS 1).
# Executables link with the mps2-an386 linker script and the startup file in
# this directory when CRPFB_M4_LINK_IMAGE is ON (default); a library-only
# build needs neither.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)

set(CRPFB_M4_PREFIX "arm-none-eabi-" CACHE STRING "cross tool prefix")
find_program(CMAKE_C_COMPILER ${CRPFB_M4_PREFIX}gcc REQUIRED)
find_program(CMAKE_ASM_COMPILER ${CRPFB_M4_PREFIX}gcc REQUIRED)
find_program(CMAKE_AR ${CRPFB_M4_PREFIX}ar REQUIRED)
find_program(CMAKE_RANLIB ${CRPFB_M4_PREFIX}ranlib REQUIRED)
find_program(CMAKE_OBJCOPY ${CRPFB_M4_PREFIX}objcopy)
find_program(CMAKE_SIZE ${CRPFB_M4_PREFIX}size)

# No host executables can run: try_compile builds a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(CRPFB_M4_ARCH "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${CRPFB_M4_ARCH} -ffunction-sections -fdata-sections -ffp-contract=fast -fno-math-errno")
set(CMAKE_ASM_FLAGS_INIT "${CRPFB_M4_ARCH}")

get_filename_component(CRPFB_M4_PORT_DIR "${CMAKE_CURRENT_LIST_DIR}" ABSOLUTE)
option(CRPFB_M4_LINK_IMAGE "link executables for QEMU mps2-an386" ON)
if(CRPFB_M4_LINK_IMAGE)
  set(CMAKE_EXE_LINKER_FLAGS_INIT
      "${CRPFB_M4_ARCH} -nostartfiles -T${CRPFB_M4_PORT_DIR}/mps2_an386.ld -Wl,--gc-sections")
endif()

# Libraries and headers come from the target's sysroot only.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# The firmware build has no threads.
set(CRPFB_OPENMP OFF CACHE BOOL "" FORCE)

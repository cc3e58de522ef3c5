cmake_minimum_required(VERSION 3.18)
project(granularSPH VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(GSPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GSPH_NATIVE "Tune for the build machine (-march=native)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# Calls inside the shared library bind locally (no PLT, inlinable).
add_compile_options(-fno-semantic-interposition)
if(GSPH_NATIVE AND NOT GSPH_SANITIZE)
    add_compile_options(-march=native)
endif()
if(GSPH_SANITIZE)
    # Line tables only (-g1) are enough for the sanitizers' stack traces. The
    # null-reference and alignment checks of UBSan are left out: on the Eigen
    # expressions they make the force pass compile three times slower, and a
    # null access still stops the run with ASan's report of the SEGV.
    add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-sanitize=alignment,null
        -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options mpi)
# Open MPI (Debian) for decomposed runs (granularSPHFoam -parallel under mpirun).
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(OpenMP REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

# The main build (build/) puts the applications in platform/bin, where the
# tutorials' scripts find them; any other build folder keeps its own platform/.
if(CMAKE_BINARY_DIR STREQUAL "${PROJECT_SOURCE_DIR}/build")
    set(GSPH_PLATFORM ${PROJECT_SOURCE_DIR}/platform)
else()
    set(GSPH_PLATFORM ${CMAKE_BINARY_DIR}/platform)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${GSPH_PLATFORM}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${GSPH_PLATFORM}/lib)
set(CMAKE_BUILD_RPATH ${GSPH_PLATFORM}/lib)

include(GNUInstallDirs)
# Installed applications and the library find each other relative to themselves.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# One library and one set of applications per space dimension (cmake/Dimension.cmake):
# the 2D build (granularSPH, applications in platform/bin) and the 3D build
# (granularSPH3D, applications in platform/bin/3d). Each application runs the
# build of the dimension the case states (system/controlDict, key 'dimension').
include(cmake/Dimension.cmake)
set(GSPH_APPLICATIONS)
gsph_add_dimension(2)
gsph_add_dimension(3)

include(cmake/Install.cmake)

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
    add_subdirectory(benchmarks)
endif()

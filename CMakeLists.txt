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
set(GSPH_DIM 2 CACHE STRING "Number of space dimensions (2 or 3)")

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
# Calls inside the shared library bind locally (no PLT, inlinable).
add_compile_options(-fno-semantic-interposition)
if(GSPH_NATIVE AND NOT GSPH_SANITIZE)
    add_compile_options(-march=native)
endif()
if(GSPH_SANITIZE)
    add_compile_options(-O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer
        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.70 REQUIRED COMPONENTS program_options)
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

# The shared library: every physics and I/O piece, one folder per domain.
file(GLOB_RECURSE GSPH_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libsrc/*.C)
add_library(granularSPH SHARED ${GSPH_LIB_SOURCES})
add_library(granularSPH::granularSPH ALIAS granularSPH)
set_target_properties(granularSPH PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(granularSPH PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/libsrc>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/granularSPH>)
target_compile_definitions(granularSPH PUBLIC GSPH_DIM=${GSPH_DIM}
    GSPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(granularSPH PUBLIC Eigen3::Eigen Boost::boost Boost::program_options
    OpenMP::OpenMP_CXX)

# The applications, each in its own folder with its main in <name>.C.
set(GSPH_APPLICATIONS)
foreach(app
        solvers/granularSPHFoam
        utilities/preProcessing/particleGen
        utilities/postProcessing/surfaceSample
        utilities/postProcessing/rsmCompare)
    get_filename_component(appName ${app} NAME)
    add_executable(${appName} applications/${app}/${appName}.C)
    target_link_libraries(${appName} PRIVATE granularSPH)
    list(APPEND GSPH_APPLICATIONS ${appName})
endforeach()

include(cmake/Install.cmake)

enable_testing()
add_subdirectory(tests)
if(benchmark_FOUND)
    add_subdirectory(benchmarks)
endif()

# A project outside granularSPH that builds on an installation of it, as a
# user's would: find_package(granularSPH) and the imported target
# granularSPH::granularSPH. case.install configures it with
# CMAKE_PREFIX_PATH set to a temporary `cmake --install` prefix.
cmake_minimum_required(VERSION 3.18)
project(usesGranularSPH LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(granularSPH 1.0 REQUIRED)
add_executable(kernelSum kernelSum.C)
target_link_libraries(kernelSum PRIVATE granularSPH::granularSPH)

# What `cmake --install` and the .deb package put where (GNU layout under the
# prefix):
#   bin/                          the applications (2D build)
#   bin/3d/                       the same applications, 3D build
#   lib/                          libgranularSPH.so and libgranularSPH3D.so (with
#                                 their version links)
#   include/granularSPH/          the library's headers, by domain as in libsrc/
#   lib/cmake/granularSPH/        granularSPHConfig.cmake: find_package(granularSPH)
#                                 gives the targets granularSPH::granularSPH (2D)
#                                 and granularSPH::granularSPH3D
#   share/granularSPH/etc/bashrc  the environment file
#   share/granularSPH/bin/        RunFunctions, CleanFunctions, gsphFields.py, gsphDictionary.py,
#                                 gsphDepositLaws.py, gsphArguments.py, gsphResults.py,
#                                 gsphFailure.py, speedErrorTable, depositLawCurves
#   share/granularSPH/tutorials/  the tutorials, without results
include(CMakePackageConfigHelpers)

set(GSPH_SHARE ${CMAKE_INSTALL_DATADIR}/granularSPH)
set(GSPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/granularSPH)

install(TARGETS granularSPH granularSPH3D EXPORT granularSPHTargets
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granularSPH)
install(TARGETS ${GSPH_APPLICATIONS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${GSPH_APPLICATIONS3D} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}/3d)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libsrc/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granularSPH
    FILES_MATCHING PATTERN "*.H")
install(EXPORT granularSPHTargets NAMESPACE granularSPH:: DESTINATION ${GSPH_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/granularSPHConfig.cmake.in
    ${PROJECT_BINARY_DIR}/granularSPHConfig.cmake INSTALL_DESTINATION ${GSPH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/granularSPHConfigVersion.cmake
    COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/granularSPHConfig.cmake ${PROJECT_BINARY_DIR}/granularSPHConfigVersion.cmake
    DESTINATION ${GSPH_CMAKE_DIR})

install(FILES ${PROJECT_SOURCE_DIR}/etc/bashrc DESTINATION ${GSPH_SHARE}/etc)
install(FILES ${PROJECT_SOURCE_DIR}/bin/RunFunctions ${PROJECT_SOURCE_DIR}/bin/CleanFunctions
    DESTINATION ${GSPH_SHARE}/bin)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/bin/gsphFields.py ${PROJECT_SOURCE_DIR}/bin/speedErrorTable
    ${PROJECT_SOURCE_DIR}/bin/depositLawCurves DESTINATION ${GSPH_SHARE}/bin)
install(FILES ${PROJECT_SOURCE_DIR}/bin/gsphDictionary.py ${PROJECT_SOURCE_DIR}/bin/gsphDepositLaws.py
    ${PROJECT_SOURCE_DIR}/bin/gsphArguments.py ${PROJECT_SOURCE_DIR}/bin/gsphResults.py
    ${PROJECT_SOURCE_DIR}/bin/gsphFailure.py DESTINATION ${GSPH_SHARE}/bin)
# The tutorials as shipped: every tracked file, none of the results a run
# leaves in the source tree (the same patterns as .gitignore).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tutorials DESTINATION ${GSPH_SHARE} USE_SOURCE_PERMISSIONS
    PATTERN "[0-9]*" EXCLUDE
    PATTERN "VTK" EXCLUDE
    PATTERN "postProcessing" EXCLUDE
    PATTERN "log.*" EXCLUDE
    PATTERN "runs" EXCLUDE
    PATTERN "processor[0-9]*" EXCLUDE
    PATTERN "spacing0.*" EXCLUDE
    PATTERN "treatmentStudy.run" EXCLUDE
    PATTERN "particleProperties" EXCLUDE
    PATTERN "__pycache__" EXCLUDE
    PATTERN ".*.tmp.*" EXCLUDE
    PATTERN ".*.old.*" EXCLUDE)
# The a = 3.2 reference surfaces are results that ship: numbered folders inside reference/.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tutorials/granularDamBreak/a3.2/reference/
    DESTINATION ${GSPH_SHARE}/tutorials/granularDamBreak/a3.2/reference)

# The .deb package (cpack -G DEB in the build folder), from the same rules.
# Built with -march=native (GSPH_NATIVE, the default) it runs on CPUs like the
# build machine's only.
if(GSPH_NATIVE)
    message(STATUS "granularSPH: the installation and the .deb are tuned for this CPU (-march=native); "
        "configure with -DGSPH_NATIVE=OFF for a package that other x86-64 machines can run")
endif()
set(CPACK_PACKAGE_NAME granularsph)
set(CPACK_PACKAGE_VENDOR "granularSPH")
set(CPACK_PACKAGE_CONTACT "granularSPH developers <granularsph@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "SPH solver for dense granular flows with the mu(I) rheology, used like OpenFOAM")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Run-time: the shared libraries the binaries link, as dpkg-shlibdeps finds
# them (the C++ runtime, OpenMP, Boost program_options); gnuplot for the
# plots and python3 for the tutorials' scripts; and for find_package from
# another project, the Eigen and Boost headers the library's headers include.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "gnuplot-nox | gnuplot, python3, libeigen3-dev, libboost-dev, libboost-program-options-dev, openmpi-bin")
include(CPack)

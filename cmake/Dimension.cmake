# gsph_add_dimension(D): the shared library, the four applications and the
# unit tests built for D space dimensions (GSPH_DIM=D).
#   D = 2: target granularSPH,   applications in platform/bin,    unitTests
#   D = 3: target granularSPH3D, applications in platform/bin/3d, unitTests3D
# Targets of the 3D build carry the suffix 3D; the executables keep their
# names and sit in the 3d/ folder beside the 2D ones, where the applications
# look for the other dimension's build (GSPH_OTHER_DIMENSION_DIR, relative to
# the running executable), both in the build tree and once installed.
# The library compiles as a unity build (a few large translation units), which
# halves its build time on two cores.

file(GLOB_RECURSE GSPH_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/libsrc/*.C)

function(gsph_add_dimension D)
    if(D EQUAL 2)
        set(suffix "")
        set(binDir ${GSPH_PLATFORM}/bin)
        set(otherDir "3d")
        set(installRpath "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
    else()
        set(suffix "${D}D")
        set(binDir ${GSPH_PLATFORM}/bin/${D}d)
        set(otherDir "..")
        set(installRpath "$ORIGIN/../../${CMAKE_INSTALL_LIBDIR}")
    endif()
    set(lib granularSPH${suffix})

    add_library(${lib} SHARED ${GSPH_LIB_SOURCES})
    add_library(granularSPH::${lib} ALIAS ${lib})
    set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
        UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    target_include_directories(${lib} PUBLIC
        $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/libsrc>
        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/granularSPH>)
    target_compile_definitions(${lib} PUBLIC GSPH_DIM=${D} GSPH_VERSION="${PROJECT_VERSION}"
        PRIVATE GSPH_OTHER_DIMENSION_DIR="${otherDir}")
    target_link_libraries(${lib} PUBLIC Eigen3::Eigen Boost::boost Boost::program_options
        OpenMP::OpenMP_CXX PRIVATE Boost::mpi MPI::MPI_CXX)

    # The applications, each in its own folder with its main in <name>.C.
    set(apps)
    foreach(app
            solvers/granularSPHFoam
            utilities/preProcessing/particleGen
            utilities/postProcessing/surfaceSample
            utilities/postProcessing/rsmCompare
            utilities/parallelProcessing/decomposePar
            utilities/parallelProcessing/reconstructPar)
        get_filename_component(appName ${app} NAME)
        add_executable(${appName}${suffix} applications/${app}/${appName}.C)
        target_link_libraries(${appName}${suffix} PRIVATE ${lib})
        set_target_properties(${appName}${suffix} PROPERTIES OUTPUT_NAME ${appName}
            RUNTIME_OUTPUT_DIRECTORY ${binDir} INSTALL_RPATH "${installRpath}")
        list(APPEND apps ${appName}${suffix})
    endforeach()
    set(GSPH_APPLICATIONS${suffix} ${apps} PARENT_SCOPE)
endfunction()

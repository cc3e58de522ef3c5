# Unit tests: every tests/unit/*Test.C joins one GoogleTest executable.
include(GoogleTest)
file(GLOB GSPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*Test.C)
add_executable(unitTests ${GSPH_UNIT_TESTS})
target_link_libraries(unitTests PRIVATE granularSPH GTest::gtest GTest::gtest_main)
target_compile_definitions(unitTests PRIVATE
    GSPH_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/unit")
gtest_discover_tests(unitTests DISCOVERY_TIMEOUT 60)

# Case-level tests: every tests/cases/test_*.py runs the applications on small
# cases in a temporary folder and checks what they wrote (plain python3, no
# third-party modules).
find_program(GSPH_CASE_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
file(GLOB GSPH_CASE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/test_*.py)
if(GSPH_SANITIZE)
    # Under the sanitizers: the short collapse and the bad-input battery.
    set(GSPH_CASE_TESTS
        ${CMAKE_CURRENT_SOURCE_DIR}/cases/test_shortCollapse.py
        ${CMAKE_CURRENT_SOURCE_DIR}/cases/test_badInput.py)
endif()
foreach(caseTest ${GSPH_CASE_TESTS})
    get_filename_component(caseName ${caseTest} NAME_WE)
    string(REPLACE "test_" "" caseName ${caseName})
    add_test(NAME case.${caseName}
        COMMAND ${GSPH_CASE_PYTHON} ${caseTest})
    set_tests_properties(case.${caseName} PROPERTIES
        ENVIRONMENT "GSPH_BIN=${GSPH_PLATFORM}/bin;GSPH_ROOT=${PROJECT_SOURCE_DIR};GSPH_PROJECT_DIR=${PROJECT_SOURCE_DIR};GSPH_BUILD=${CMAKE_BINARY_DIR};OMP_NUM_THREADS=1"
        TIMEOUT 900)
endforeach()

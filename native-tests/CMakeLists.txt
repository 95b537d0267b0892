find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB ARTICULATE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(articulate_tests ${ARTICULATE_TEST_SOURCES})
# nlohmann-json is a test-only tool: parity_cases_test.cpp writes the KDL parity cases with it.
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(articulate_tests PRIVATE articulate::core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
# White-box tests of internal kernels (math/sincos.h) include core/src headers.
target_include_directories(articulate_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_compile_definitions(articulate_tests PRIVATE
  ARTICULATE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
articulate_set_warnings(articulate_tests)
gtest_discover_tests(articulate_tests DISCOVERY_TIMEOUT 60)

# The million-solve soak (soak/) is its own executable so that ctest can start it first
# (COST): under the sanitizers it is the longest test by far, and run last it would run alone.
add_executable(articulate_soak_tests soak/soak_test.cpp)
target_include_directories(articulate_soak_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(articulate_soak_tests PRIVATE articulate::core GTest::gtest GTest::gtest_main)
articulate_set_warnings(articulate_soak_tests)
gtest_discover_tests(articulate_soak_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 1000)

# The allocation counter replaces malloc, which the sanitizers also do: build it only without them.
if(NOT ARTICULATE_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_executable(articulate_allocation_tests allocation/no_allocation_test.cpp)
  target_link_libraries(articulate_allocation_tests PRIVATE articulate::core GTest::gtest GTest::gtest_main)
  articulate_set_warnings(articulate_allocation_tests)
  gtest_discover_tests(articulate_allocation_tests DISCOVERY_TIMEOUT 60)
endif()

# The URDF tests compare with a KDL chain where liborocos-kdl-dev is installed.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(articulate_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(articulate_tests PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(articulate_tests PRIVATE ARTICULATE_HAVE_KDL=1)
endif()

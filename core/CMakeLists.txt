find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB ARTICULATE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(articulate_core ${ARTICULATE_CORE_SOURCES})
add_library(articulate::core ALIAS articulate_core)
set_target_properties(articulate_core PROPERTIES EXPORT_NAME core OUTPUT_NAME articulate)
target_compile_features(articulate_core PUBLIC cxx_std_17)
target_include_directories(articulate_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(articulate_core PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

include(${PROJECT_SOURCE_DIR}/cmake/ArticulateWarnings.cmake)
articulate_set_warnings(articulate_core)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS articulate_core EXPORT ArticulateTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/articulate DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT ArticulateTargets NAMESPACE articulate::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Articulate)
configure_package_config_file(cmake/ArticulateConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ArticulateConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Articulate)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ArticulateConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ArticulateConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ArticulateConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Articulate)

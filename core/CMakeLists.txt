include(GNUInstallDirs)  # before target_include_directories, which uses CMAKE_INSTALL_INCLUDEDIR
if(EMSCRIPTEN)
  # emcmake re-roots find_package() into the Emscripten sysroot, where Debian's Eigen config
  # files are not found. It is header-only, so point an imported target at the host headers.
  # GLOBAL: bindings/ links it too.
  find_package(Eigen3 3.3 QUIET NO_MODULE)
  if(NOT TARGET Eigen3::Eigen)
    add_library(Eigen3::Eigen INTERFACE IMPORTED GLOBAL)
    set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include/eigen3)
  endif()
else()
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()

file(GLOB ARTICULATE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*/*.cpp)
add_library(articulate_core ${ARTICULATE_CORE_SOURCES})
add_library(articulate::core ALIAS articulate_core)
set_target_properties(articulate_core PROPERTIES EXPORT_NAME core OUTPUT_NAME articulate)
target_compile_features(articulate_core PUBLIC cxx_std_17)
target_include_directories(articulate_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# JSON is read and written by the library's own code (core/src/formats/json_*.cpp): no JSON
# dependency, for the library or its installed consumers.
target_link_libraries(articulate_core PUBLIC Eigen3::Eigen)

# rapidxml (Debian's librapidxml-dev, header-only) parses URDF. Its directory holds only its own
# headers, so it is safe to add under Emscripten too, whose sysroot does not search /usr/include.
find_path(RAPIDXML_INCLUDE_DIR rapidxml.hpp PATHS /usr/include/rapidxml NO_CMAKE_FIND_ROOT_PATH REQUIRED)
target_include_directories(articulate_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(articulate_core SYSTEM PRIVATE ${RAPIDXML_INCLUDE_DIR})

include(${PROJECT_SOURCE_DIR}/cmake/ArticulateWarnings.cmake)
articulate_set_warnings(articulate_core)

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

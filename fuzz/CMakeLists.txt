# libFuzzer targets (ARTICULATE_BUILD_FUZZERS=ON, clang only). Run them with scripts/test-fuzz.sh
# (bounded, replays fuzz/corpus and fuzz/regressions first) or scripts/fuzz-long.sh.
#
# The fuzz targets link their own copy of the core, built with coverage feedback for libFuzzer and
# the same sanitizers as the targets, so a bug inside the library is caught where it happens. The
# regular articulate::core stays uninstrumented for coverage: the comparison tracing libFuzzer
# adds slows the test suite several times over, and with ARTICULATE_SANITIZE one build directory
# serves both the sanitized tests and the fuzzers (scripts/test-robustness.sh).
# Imported targets of core/ are local to its directory.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
file(GLOB ARTICULATE_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/core/src/*/*.cpp)
add_library(articulate_core_fuzz STATIC ${ARTICULATE_FUZZ_CORE_SOURCES})
target_compile_features(articulate_core_fuzz PUBLIC cxx_std_17)
target_include_directories(articulate_core_fuzz PUBLIC ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(articulate_core_fuzz PUBLIC Eigen3::Eigen)
find_path(RAPIDXML_INCLUDE_DIR rapidxml.hpp PATHS /usr/include/rapidxml REQUIRED)
target_include_directories(articulate_core_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_include_directories(articulate_core_fuzz SYSTEM PRIVATE ${RAPIDXML_INCLUDE_DIR})
articulate_set_warnings(articulate_core_fuzz)
set(ARTICULATE_FUZZ_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
target_compile_options(articulate_core_fuzz PRIVATE -fsanitize=fuzzer-no-link ${ARTICULATE_FUZZ_FLAGS})

foreach(target fuzz_skeleton_json fuzz_solver fuzz_urdf)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE articulate_core_fuzz)
  articulate_set_warnings(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${ARTICULATE_FUZZ_FLAGS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

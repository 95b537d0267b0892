# libFuzzer targets (ARTICULATE_BUILD_FUZZERS=ON, clang only). Run them with scripts/test-fuzz.sh
# (bounded, replays fuzz/corpus and fuzz/regressions first) or scripts/fuzz-long.sh.
foreach(target fuzz_skeleton_json fuzz_solver)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE articulate::core)
  articulate_set_warnings(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()

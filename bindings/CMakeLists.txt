# The WebAssembly module: the core plus its embind layer, as an ES module pair
# (articulate_wasm.mjs + articulate_wasm.wasm) that web/src/articulate.mjs loads.
# Configure with `emcmake cmake -S . -B build/wasm` (see scripts/build-wasm.sh). The artifacts are
# written to the top of the build tree, where web/src/articulate.mjs expects them when that tree
# is build/wasm.

file(GLOB ARTICULATE_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(articulate_wasm ${ARTICULATE_BINDING_SOURCES})
target_link_libraries(articulate_wasm PRIVATE articulate::core)
# The core's internal headers, for detail::forwardKinematicsWithoutZBases() (skeleton_handle.cpp).
target_include_directories(articulate_wasm PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
articulate_set_warnings(articulate_wasm)

# Native Wasm exception handling: articulate::Error is thrown by the core and caught in the
# binding layer (js_error.h). It must be on for every object file, the core's included.
target_compile_options(articulate_core PRIVATE -fwasm-exceptions)
target_compile_options(articulate_wasm PRIVATE -fwasm-exceptions)

# A wasm feature every engine that runs wasm exceptions has (Chrome 75, Firefox 64, Safari 15, Node
# 12+): double-to-int conversions without range-check branches. (-mbulk-memory does not link with
# Emscripten 3.1.6: its thread-local storage then needs the atomics feature.)
set(ARTICULATE_WASM_FEATURES -mnontrapping-fptoint)
target_compile_options(articulate_core PRIVATE ${ARTICULATE_WASM_FEATURES})
target_compile_options(articulate_wasm PRIVATE ${ARTICULATE_WASM_FEATURES})

# Link-time optimization over the core and the bindings: 28 KB (3.7 %) smaller, speed and results
# unchanged (docs/benchmarks-wasm.md). emcc passes no --lto-O level to wasm-ld, so the link-time
# pipeline runs at wasm-ld's default (O2) whatever the link -O; the link -O sets Binaryen's level:
# -Oz would save 27 KB but makes pose IK ~10-20 % slower, -O2 8 KB but FK ~10 % slower.
target_compile_options(articulate_core PRIVATE -flto)
target_compile_options(articulate_wasm PRIVATE -flto)

# The core keeps -O3: -O2 would save 7.6 KB, since with LTO the pre-link level only shapes the IR
# that the link-time O2 pipeline optimizes again, but the natural humanoid ran 1-6 % slower in every
# run (docs/benchmarks-wasm.md, 2026-12-16 night).

# Code that runs once per document, preset, skeleton or page load (readers and writers, presets,
# clips, the contract, building and validating a skeleton, fitting a pose prior, the Jacobian check,
# the closed-form solvers, the generic least-squares binding) is compiled for size; the per-frame
# code (kinematics, solvers, IK problems, the skeleton's handle) keeps -O3. -Os everywhere
# keeps Eigen from being inlined and makes IK ~90x slower; even -Os with -O3's inline threshold
# (225) makes it 4-6x slower (docs/benchmarks-wasm.md).
file(GLOB ARTICULATE_COLD_CORE_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/core/src/formats/*.cpp ${PROJECT_SOURCE_DIR}/core/src/presets/*.cpp
  ${PROJECT_SOURCE_DIR}/core/src/animation/*.cpp ${PROJECT_SOURCE_DIR}/core/src/model/joint.cpp
  ${PROJECT_SOURCE_DIR}/core/src/model/skeleton.cpp ${PROJECT_SOURCE_DIR}/core/src/model/validation.cpp
  ${PROJECT_SOURCE_DIR}/core/src/problems/pose_prior.cpp ${PROJECT_SOURCE_DIR}/core/src/solvers/finite_difference.cpp
  ${PROJECT_SOURCE_DIR}/core/src/solvers/analytic_ik.cpp)
set_source_files_properties(${ARTICULATE_COLD_CORE_SOURCES} TARGET_DIRECTORY articulate_core
  PROPERTIES COMPILE_OPTIONS -Os)
set_source_files_properties(contract.cpp enums.cpp urdf_binding.cpp clip_handle.cpp analytic_binding.cpp
  least_squares_binding.cpp PROPERTIES COMPILE_OPTIONS -Os)

set_target_properties(articulate_wasm PROPERTIES
  SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  # emcc's JS optimizer (acorn) needs Debian's node modules; set NODE_PATH for the link only,
  # so nobody has to export it.
  CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
target_link_options(articulate_wasm PRIVATE
  -fwasm-exceptions
  ${ARTICULATE_WASM_FEATURES}
  -flto
  --bind
  -O3
  -sMODULARIZE=1
  -sEXPORT_ES6=1
  -sEXPORT_NAME=createArticulateModule
  # No Node code in the generated loader: web/src/articulate.mjs reads the .wasm itself in Node
  # and passes it as wasmBinary, so one file serves Node and browsers without require() quirks.
  -sENVIRONMENT=web,worker
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=16MB
  -sFILESYSTEM=0
  -sASSERTIONS=0
  # emmalloc instead of dlmalloc: 26 KB smaller. Solves allocate nothing once warm, so its slower
  # allocation only touches loading documents and building skeletons (same speed in the benchmarks).
  -sMALLOC=emmalloc
  -sINCOMING_MODULE_JS_API=[wasmBinary,locateFile,print,printErr]
  -sEXPORTED_RUNTIME_METHODS=[stackSave,stackRestore,UTF8ToString])

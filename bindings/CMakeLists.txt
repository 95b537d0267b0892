# The WebAssembly module: the core plus its embind layer, as an ES module pair
# (articulate_wasm.mjs + articulate_wasm.wasm) that web/src/articulate.mjs loads.
# Configure with `emcmake cmake -S . -B build/wasm` (see scripts/build-wasm.sh). The artifacts are
# written to the top of the build tree, where web/src/articulate.mjs expects them when that tree
# is build/wasm.

file(GLOB ARTICULATE_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(articulate_wasm ${ARTICULATE_BINDING_SOURCES})
target_link_libraries(articulate_wasm PRIVATE articulate::core nlohmann_json::nlohmann_json)
articulate_set_warnings(articulate_wasm)

# Native Wasm exception handling: articulate::Error is thrown by the core and caught in the
# binding layer (js_error.h). It must be on for every object file, the core's included.
target_compile_options(articulate_core PRIVATE -fwasm-exceptions)
target_compile_options(articulate_wasm PRIVATE -fwasm-exceptions)

set_target_properties(articulate_wasm PROPERTIES
  SUFFIX ".mjs"
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  # emcc's JS optimizer (acorn) needs Debian's node modules; set NODE_PATH for the link only,
  # so nobody has to export it.
  CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
target_link_options(articulate_wasm PRIVATE
  -fwasm-exceptions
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
  -sINCOMING_MODULE_JS_API=[wasmBinary,locateFile,print,printErr]
  -sEXPORTED_RUNTIME_METHODS=[stackSave,stackRestore])

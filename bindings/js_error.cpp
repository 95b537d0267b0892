#include "js_error.h"

#include <emscripten/emscripten.h>

// clang-format off
EM_JS(void, articulate_throw_js_error, (const char* message), {
  throw new Error(UTF8ToString(message));
});
// clang-format on

namespace articulate::wasm {

void throwJsError(const char* message) {
  articulate_throw_js_error(message);
  __builtin_unreachable();
}

}  // namespace articulate::wasm

#include "js_error.h"

#include <emscripten/emscripten.h>

// clang-format off
EM_JS(void, articulate_throw_js_error, (const char* message), {
  throw new Error(UTF8ToString(message));
});
// clang-format on

namespace articulate::wasm {

std::string messageOf(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const std::exception& e) {
    return e.what();
  } catch (...) {
    return "internal: unknown C++ exception";
  }
}

void throwJsError(const char* message) {
  articulate_throw_js_error(message);
  __builtin_unreachable();
}

}  // namespace articulate::wasm

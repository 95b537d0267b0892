#pragma once
// The boundary between C++ exceptions and JavaScript errors. Every embind entry point runs its
// body through guard(), so an articulate::Error reaches JavaScript as an Error with the same
// "field: problem" message.

#include <exception>
#include <stdexcept>
#include <string>

namespace articulate::wasm {

/// Thrown by a callback adapter when the JavaScript function it called threw; the JavaScript
/// wrapper keeps the original error and rethrows it instead of this one.
class CallbackFailed : public std::runtime_error {
 public:
  CallbackFailed() : std::runtime_error("callback: the JavaScript function threw") {}
};

/// Throws `new Error(message)` in JavaScript. Never returns. Called after the C++ exception has
/// been destroyed, so nothing C++-side is left to unwind.
[[noreturn]] void throwJsError(const char* message);

/// The message of a thrown object that is not a std::exception. The handlers below catch by
/// reference, not through std::exception_ptr and std::rethrow_exception: with those, under
/// Emscripten 3.1.6's JavaScript-based exceptions, the heap in use after an error was 8 bytes
/// more or less depending on the calls before it (js-tests/errors.test.mjs caught it).
inline constexpr const char* kUnknownException = "internal: unknown C++ exception";

/// Runs `body`; a C++ exception becomes a JavaScript Error carrying what().
template <class Body>
auto guard(Body&& body) -> decltype(body()) {
  // The message must outlive the catch block, and a local would never be destroyed once the JS
  // exception unwinds this frame, so it lives in one reused static buffer (the module is
  // single-threaded).
  static std::string message;
  try {
    return body();
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = kUnknownException;
  }
  throwJsError(message.c_str());
}

/// Runs `body` (returning nothing) for a plain wasm export that reports failure by its result:
/// nullptr, or the message of the C++ exception it threw (valid until the next call). Nothing
/// is thrown across the wasm boundary, so the caller need not restore the wasm stack.
template <class Body>
const char* errorOf(Body&& body) {
  static std::string message;
  try {
    body();
    return nullptr;
  } catch (const std::exception& e) {
    message = e.what();
  } catch (...) {
    message = kUnknownException;
  }
  return message.c_str();
}

}  // namespace articulate::wasm

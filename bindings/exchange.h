#pragma once
// Buffers in linear memory through which JavaScript and the bindings exchange numbers and text.
// JavaScript writes a call's numeric input into the input buffer (HEAPF64) and its text into the
// text buffer (HEAPU8) before calling; entry points write results into the output buffer and
// return its address. One conversion per call, no embind array marshalling, and the buffers only
// ever grow, so calling the same function every frame allocates nothing.

#include <cstddef>
#include <cstdint>
#include <string>

namespace articulate::wasm {

/// Address in linear memory, as JavaScript sees it (byte offset into HEAP8).
using Address = std::uint32_t;

/// Grows the input buffer to at least `count` doubles and returns its address. The address stays
/// valid until the next call of reserveInput().
Address reserveInput(std::uint32_t count);
/// The input buffer.
const double* input();
/// Number of doubles the input buffer holds.
std::size_t inputCapacity();

/// Grows the output buffer to at least `count` doubles and returns it. Contents are kept only
/// until the next call.
double* output(std::size_t count);
/// Address of the output buffer.
Address outputAddress();

/// Grows the text buffer to at least `bytes` bytes and returns its address.
Address reserveText(std::uint32_t bytes);
/// The first `length` bytes of the text buffer (UTF-8) as a string.
std::string takeText(std::uint32_t length);

/// Address of a C++ object for JavaScript.
inline Address addressOf(const void* pointer) {
  return static_cast<Address>(reinterpret_cast<std::uintptr_t>(pointer));
}

}  // namespace articulate::wasm

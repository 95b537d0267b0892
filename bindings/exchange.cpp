#include "exchange.h"

#include <emscripten/bind.h>

#include <vector>

#include "articulate/error.h"

namespace articulate::wasm {
namespace {

std::vector<double>& inputStorage() {
  static std::vector<double> storage(64);
  return storage;
}
std::vector<double>& outputStorage() {
  static std::vector<double> storage(64);
  return storage;
}
std::vector<char>& textStorage() {
  static std::vector<char> storage(256);
  return storage;
}

}  // namespace

Address reserveInput(std::uint32_t count) {
  std::vector<double>& storage = inputStorage();
  if (storage.size() < count) storage.resize(count);
  return addressOf(storage.data());
}

const double* input() { return inputStorage().data(); }

std::size_t inputCapacity() { return inputStorage().size(); }

double* output(std::size_t count) {
  std::vector<double>& storage = outputStorage();
  if (storage.size() < count) storage.resize(count);
  return storage.data();
}

Address outputAddress() { return addressOf(outputStorage().data()); }

Address reserveText(std::uint32_t bytes) {
  std::vector<char>& storage = textStorage();
  if (storage.size() < bytes) storage.resize(bytes);
  return addressOf(storage.data());
}

std::string takeText(std::uint32_t length) {
  const std::vector<char>& storage = textStorage();
  if (length > storage.size()) throw Error("text", "length exceeds the reserved buffer");
  return std::string(storage.data(), length);
}

}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_exchange) {
  emscripten::function("reserveInput", &articulate::wasm::reserveInput);
  emscripten::function("reserveText", &articulate::wasm::reserveText);
}

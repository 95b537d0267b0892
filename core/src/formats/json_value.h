#pragma once
// The library's own JSON value: what the readers parse documents into and the writers build
// documents from. Small on purpose: nlohmann::json cost the WebAssembly module about 95 KB
// (docs/benchmarks-wasm.md), and the readers need only a tree to walk and a writer.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace articulate::detail {

/// A JSON value: null, boolean, number, string, array, or object whose members keep their
/// insertion order. A number remembers whether its text was an integer that fits 64 bits (the
/// `version` field must be one, and an error message quotes it exactly); its double is the
/// correctly rounded value of the text.
class JsonValue {
 public:
  using Array = std::vector<JsonValue>;
  using Member = std::pair<std::string, JsonValue>;
  using Object = std::vector<Member>;

  JsonValue() = default;
  JsonValue(std::nullptr_t) {}
  JsonValue(bool value) : data_(value) {}
  JsonValue(double value) : data_(value) {}
  JsonValue(int value) : data_(static_cast<std::int64_t>(value)) {}
  JsonValue(const char* text) : data_(std::string(text)) {}
  JsonValue(std::string text) : data_(std::move(text)) {}
  /// An array of strings.
  JsonValue(const std::vector<std::string>& texts);
  /// An integer read from a document: signed when it had a minus sign, unsigned when not.
  static JsonValue integer(std::int64_t value);
  static JsonValue unsignedInteger(std::uint64_t value);
  static JsonValue array();
  static JsonValue object();

  bool isNull() const { return data_.index() == kNull; }
  bool isBool() const { return data_.index() == kBool; }
  bool isNumber() const { return isInteger() || data_.index() == kDouble; }
  /// A number written as an integer that fits 64 bits.
  bool isInteger() const { return data_.index() == kSigned || data_.index() == kUnsigned; }
  bool isString() const { return data_.index() == kString; }
  bool isArray() const { return data_.index() == kArray; }
  bool isObject() const { return data_.index() == kObject; }
  /// An array or an object.
  bool isContainer() const { return isArray() || isObject(); }

  /// Preconditions: the value has the type asked for.
  bool asBool() const { return std::get<bool>(data_); }
  /// The number as a double (an integer converted as C++ converts it: `-0` gives +0.0).
  double asDouble() const;
  /// An integer as `long long` (an unsigned one above LLONG_MAX wraps, as a C++ cast does).
  long long asLongLong() const;
  /// An integer's decimal digits.
  std::string integerText() const;
  const std::string& asString() const { return std::get<std::string>(data_); }
  const Array& items() const { return std::get<Array>(data_); }
  Array& items() { return std::get<Array>(data_); }
  const Object& members() const { return std::get<Object>(data_); }
  Object& members() { return std::get<Object>(data_); }

  /// Element count of an array or member count of an object; 0 for a scalar.
  std::size_t size() const;
  /// Array element `i`.
  const JsonValue& operator[](std::size_t i) const { return items()[i]; }
  JsonValue& operator[](std::size_t i) { return items()[i]; }
  /// The member named `key` of an object, or nullptr.
  const JsonValue* find(const std::string& key) const;
  /// The member named `key`, appended as null when absent: the writers' `object["key"] = value`.
  JsonValue& operator[](const std::string& key) { return member(key.data(), key.size()); }
  /// A literal key. (An array reference, not `const char*`: `value[0]` is the element.)
  template <std::size_t N>
  JsonValue& operator[](const char (&key)[N]) {
    return member(key, N - 1);
  }
  /// Appends to an array, constructing the element in place from `value` (a JsonValue or
  /// anything one converts from).
  template <class T>
  void push_back(T&& value) {
    items().emplace_back(std::forward<T>(value));
  }

 private:
  JsonValue& member(const char* key, std::size_t length);

  enum Kind : std::size_t { kNull, kBool, kDouble, kSigned, kUnsigned, kString, kArray, kObject };
  std::variant<std::nullptr_t, bool, double, std::int64_t, std::uint64_t, std::string, Array, Object> data_{
      nullptr};
};

/// Thrown by the writers for a string that is not valid UTF-8. what() is the text nlohmann::json
/// gave, so that messages read as they did before the library had its own writer.
class InvalidUtf8 : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Appends `value` as JSON text: the shortest digits that read back to the same double (the
/// Grisu2 algorithm, as nlohmann::json writes them), `null` for NaN and infinities.
void appendNumber(double value, std::string& out);
/// Appends `text` as a JSON string literal; throws InvalidUtf8 for text that is not UTF-8.
void appendString(const std::string& text, std::string& out);
/// Appends a scalar (not an array or object).
void appendScalar(const JsonValue& value, std::string& out);
/// Appends `value` with `itemSeparator` between elements and members and `keySeparator` after
/// keys: `", "` and `": "` for the pretty writer's one-line containers, `","` and `":"` for the
/// tightest text.
void appendCompact(const JsonValue& value, std::string& out, const char* itemSeparator,
                   const char* keySeparator);

}  // namespace articulate::detail

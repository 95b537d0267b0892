#pragma once
// A minimal JSON text writer for the documents the bindings emit once (the contract) or per
// object (metadata): plain appends straight into the text, cheaper than building a
// detail::JsonValue tree (formats/json_value.h) for documents that are only ever written.

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace articulate::wasm {

/// Appends JSON tokens to a string, inserting commas. Keys and strings are escaped.
class JsonWriter {
 public:
  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  /// The key of the next value in an object.
  JsonWriter& key(const std::string& name) {
    separate();
    quoted(name);
    text_ += ':';
    afterKey_ = true;
    return *this;
  }
  JsonWriter& value(const std::string& text) {
    separate();
    quoted(text);
    return *this;
  }
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& value(bool flag) { return raw(flag ? "true" : "false"); }
  /// A finite number in round-trip precision; infinities as the strings "Infinity"/"-Infinity".
  JsonWriter& value(double number) {
    if (std::isinf(number)) return value(number > 0 ? "Infinity" : "-Infinity");
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", number);
    return raw(buffer);
  }
  JsonWriter& value(int number) { return raw(std::to_string(number)); }
  JsonWriter& value(const std::vector<std::string>& texts) {
    beginArray();
    for (const std::string& text : texts) value(text);
    return endArray();
  }
  JsonWriter& value(const std::vector<double>& numbers) {
    beginArray();
    for (double number : numbers) value(number);
    return endArray();
  }
  /// `key(name).value(v)`.
  template <class T>
  JsonWriter& field(const std::string& name, const T& v) {
    return key(name).value(v);
  }
  /// The document written so far.
  const std::string& text() const { return text_; }

 private:
  JsonWriter& raw(const char* token) {
    separate();
    text_ += token;
    return *this;
  }
  JsonWriter& raw(const std::string& token) { return raw(token.c_str()); }
  JsonWriter& open(char bracket) {
    separate();
    text_ += bracket;
    first_ = true;
    return *this;
  }
  JsonWriter& close(char bracket) {
    text_ += bracket;
    first_ = false;
    return *this;
  }
  void separate() {
    if (!afterKey_ && !first_) text_ += ',';
    afterKey_ = first_ = false;
  }
  void quoted(const std::string& s) {
    text_ += '"';
    for (const char c : s) {
      if (c == '"' || c == '\\') {
        text_ += '\\';
        text_ += c;
      } else if (static_cast<unsigned char>(c) < 0x20) {
        char escape[8];
        std::snprintf(escape, sizeof escape, "\\u%04x", c);
        text_ += escape;
      } else {
        text_ += c;
      }
    }
    text_ += '"';
  }

  std::string text_;
  bool first_ = true, afterKey_ = false;
};

}  // namespace articulate::wasm

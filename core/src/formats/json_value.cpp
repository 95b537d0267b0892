#include "formats/json_value.h"

#include <cstdio>
#include <tuple>

namespace articulate::detail {

JsonValue::JsonValue(const std::vector<std::string>& texts) : data_(Array(texts.begin(), texts.end())) {}

JsonValue JsonValue::integer(std::int64_t value) {
  JsonValue out;
  out.data_ = value;
  return out;
}

JsonValue JsonValue::unsignedInteger(std::uint64_t value) {
  JsonValue out;
  out.data_ = value;
  return out;
}

JsonValue JsonValue::array() {
  JsonValue out;
  out.data_ = Array();
  return out;
}

JsonValue JsonValue::object() {
  JsonValue out;
  out.data_ = Object();
  return out;
}

double JsonValue::asDouble() const {
  if (const auto* value = std::get_if<std::int64_t>(&data_)) return static_cast<double>(*value);
  if (const auto* value = std::get_if<std::uint64_t>(&data_)) return static_cast<double>(*value);
  return std::get<double>(data_);
}

long long JsonValue::asLongLong() const {
  if (const auto* value = std::get_if<std::uint64_t>(&data_)) return static_cast<long long>(*value);
  return static_cast<long long>(std::get<std::int64_t>(data_));
}

std::string JsonValue::integerText() const {
  if (const auto* value = std::get_if<std::uint64_t>(&data_)) return std::to_string(*value);
  return std::to_string(std::get<std::int64_t>(data_));
}

std::size_t JsonValue::size() const {
  if (isArray()) return items().size();
  return isObject() ? members().size() : 0;
}

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const Member& member : members())
    if (member.first == key) return &member.second;
  return nullptr;
}

JsonValue& JsonValue::member(const char* key, std::size_t length) {
  if (isNull()) data_ = Object();
  Object& object = members();
  for (Member& existing : object)
    if (existing.first.compare(0, std::string::npos, key, length) == 0) return existing.second;
  object.emplace_back(std::piecewise_construct, std::forward_as_tuple(key, length), std::forward_as_tuple());
  return object.back().second;
}

namespace {

// Length of the UTF-8 sequence `lead` starts and the range its second byte must be in (the
// later bytes are 80..BF); 0 for a byte that cannot start one. RFC 3629: no overlong forms, no
// surrogates, nothing above U+10FFFF.
int sequenceLength(unsigned char lead, unsigned char& low, unsigned char& high) {
  low = 0x80;
  high = 0xBF;
  if (lead < 0x80) return 1;
  if (lead < 0xC2) return 0;
  if (lead < 0xE0) return 2;
  if (lead < 0xF0) {
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
    return 3;
  }
  if (lead > 0xF4) return 0;
  if (lead == 0xF0) low = 0x90;
  if (lead == 0xF4) high = 0x8F;
  return 4;
}

std::string hexByte(unsigned char byte) {
  char text[3];
  std::snprintf(text, sizeof text, "%02X", byte);
  return text;
}

// Throws InvalidUtf8 unless `text` is UTF-8, naming the first bad byte as nlohmann did.
void checkUtf8(const std::string& text) {
  for (size_t i = 0; i < text.size();) {
    unsigned char low = 0, high = 0;
    const auto lead = static_cast<unsigned char>(text[i]);
    const int length = sequenceLength(lead, low, high);
    size_t bad = length == 0 ? i : text.size();
    for (int k = 1; k < length && bad == text.size() && i + static_cast<size_t>(k) < text.size(); ++k) {
      const auto byte = static_cast<unsigned char>(text[i + static_cast<size_t>(k)]);
      if (byte < low || byte > high) bad = i + static_cast<size_t>(k);
      low = 0x80;
      high = 0xBF;
    }
    if (bad < text.size())
      throw InvalidUtf8("[json.exception.type_error.316] invalid UTF-8 byte at index " + std::to_string(bad) +
                        ": 0x" + hexByte(static_cast<unsigned char>(text[bad])));
    if (i + static_cast<size_t>(length) > text.size())
      throw InvalidUtf8("[json.exception.type_error.316] incomplete UTF-8 string; last byte: 0x" +
                        hexByte(static_cast<unsigned char>(text.back())));
    i += static_cast<size_t>(length);
  }
}

// The escape of a byte below 0x20 or of '"' and '\\', or nullptr for a byte written as it is.
const char* shortEscape(char c) {
  switch (c) {
    case '\b':
      return "\\b";
    case '\t':
      return "\\t";
    case '\n':
      return "\\n";
    case '\f':
      return "\\f";
    case '\r':
      return "\\r";
    case '"':
      return "\\\"";
    case '\\':
      return "\\\\";
    default:
      return nullptr;
  }
}

}  // namespace

void appendString(const std::string& text, std::string& out) {
  checkUtf8(text);
  out += '"';
  for (const char c : text) {
    if (const char* escape = shortEscape(c)) {
      out += escape;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  out += '"';
}

void appendScalar(const JsonValue& value, std::string& out) {
  if (value.isString()) {
    appendString(value.asString(), out);
  } else if (value.isInteger()) {
    out += value.integerText();
  } else if (value.isNumber()) {
    appendNumber(value.asDouble(), out);
  } else if (value.isBool()) {
    out += value.asBool() ? "true" : "false";
  } else {
    out += "null";
  }
}

void appendCompact(const JsonValue& value, std::string& out, const char* itemSeparator,
                   const char* keySeparator) {
  if (value.isObject()) {
    out += '{';
    for (const JsonValue::Member& member : value.members()) {
      if (&member != &value.members().front()) out += itemSeparator;
      appendString(member.first, out);
      out += keySeparator;
      appendCompact(member.second, out, itemSeparator, keySeparator);
    }
    out += '}';
  } else if (value.isArray()) {
    out += '[';
    for (const JsonValue& element : value.items()) {
      if (&element != &value.items().front()) out += itemSeparator;
      appendCompact(element, out, itemSeparator, keySeparator);
    }
    out += ']';
  } else {
    appendScalar(value, out);
  }
}

}  // namespace articulate::detail

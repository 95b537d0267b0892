#include "formats/json_lexer.h"

#include <cerrno>
#include <clocale>
#include <cstdio>
#include <cstdlib>

namespace articulate::detail {

const char* tokenName(JsonToken token) {
  static const char* const kNames[] = {"<uninitialized>",
                                       "true literal",
                                       "false literal",
                                       "null literal",
                                       "string literal",
                                       "number literal",
                                       "number literal",
                                       "number literal",
                                       "'['",
                                       "'{'",
                                       "']'",
                                       "'}'",
                                       "':'",
                                       "','",
                                       "<parse error>",
                                       "end of input",
                                       "'[', '{', or a literal"};
  return kNames[static_cast<int>(token)];
}

JsonLexer::JsonLexer(const std::string& text) : text_(text) {
  const std::lconv* locale = std::localeconv();
  decimalPoint_ = locale == nullptr || locale->decimal_point == nullptr ? '.' : *locale->decimal_point;
}

int JsonLexer::get() {
  ++position_;
  if (ungot_)
    ungot_ = false;
  else
    current_ = next_ < text_.size() ? static_cast<unsigned char>(text_[next_++]) : kEnd;
  if (current_ != kEnd) tokenText_ += static_cast<char>(current_);
  return current_;
}

void JsonLexer::unget() {
  ungot_ = true;
  --position_;
  if (current_ != kEnd) tokenText_.pop_back();
}

void JsonLexer::reset() {
  buffer_.clear();
  tokenText_.assign(1, static_cast<char>(current_));
}

std::string JsonLexer::tokenText() const {
  std::string out;
  for (const char c : tokenText_) {
    if (static_cast<unsigned char>(c) <= 0x1F) {
      char escaped[9];
      std::snprintf(escaped, sizeof escaped, "<U+%.4X>", static_cast<unsigned>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

JsonToken JsonLexer::fail(const char* message) {
  error_ = message;
  return JsonToken::ParseError;
}

bool JsonLexer::reject(const char* message) {
  error_ = message;
  return false;
}

bool JsonLexer::skipByteOrderMark() {
  if (get() == 0xEF) return get() == 0xBB && get() == 0xBF;
  unget();
  return true;
}

JsonToken JsonLexer::scan() {
  if (position_ == 0 && !skipByteOrderMark()) return fail("invalid BOM; must be 0xEF 0xBB 0xBF if given");
  do get();
  while (current_ == ' ' || current_ == '\t' || current_ == '\n' || current_ == '\r');
  switch (current_) {
    case '[':
      return JsonToken::BeginArray;
    case ']':
      return JsonToken::EndArray;
    case '{':
      return JsonToken::BeginObject;
    case '}':
      return JsonToken::EndObject;
    case ':':
      return JsonToken::NameSeparator;
    case ',':
      return JsonToken::ValueSeparator;
    case 't':
      return scanLiteral("true", JsonToken::True);
    case 'f':
      return scanLiteral("false", JsonToken::False);
    case 'n':
      return scanLiteral("null", JsonToken::Null);
    case '"':
      return scanString();
    case '\0':
    case kEnd:
      return JsonToken::EndOfInput;
    default:
      if (current_ == '-' || (current_ >= '0' && current_ <= '9')) return scanNumber();
      return fail("invalid literal");
  }
}

JsonToken JsonLexer::scanLiteral(const char* literal, JsonToken token) {
  for (const char* c = literal + 1; *c != '\0'; ++c)
    if (static_cast<char>(get()) != *c) return fail("invalid literal");
  return token;
}

JsonToken JsonLexer::scanString() {
  reset();
  while (true) {
    const int c = get();
    if (c == kEnd) return fail("invalid string: missing closing quote");
    if (c == '"') return JsonToken::String;
    if (c == '\\') {
      if (!scanEscape()) return JsonToken::ParseError;
    } else if (c < 0x20) {
      return controlCharacter(c);
    } else if (c < 0x80) {
      add(c);
    } else if (!scanUtf8(c)) {
      return JsonToken::ParseError;
    }
  }
}

bool JsonLexer::scanEscape() {
  switch (get()) {
    case '"':
      add('"');
      return true;
    case '\\':
      add('\\');
      return true;
    case '/':
      add('/');
      return true;
    case 'b':
      add('\b');
      return true;
    case 'f':
      add('\f');
      return true;
    case 'n':
      add('\n');
      return true;
    case 'r':
      add('\r');
      return true;
    case 't':
      add('\t');
      return true;
    case 'u':
      return scanUnicodeEscape();
    default:
      return reject("invalid string: forbidden character after backslash");
  }
}

// \uXXXX, a high surrogate needing a low one after it.
bool JsonLexer::scanUnicodeEscape() {
  const char* const kHexMissing = "invalid string: '\\u' must be followed by 4 hex digits";
  int codepoint = readCodepoint();
  if (codepoint == -1) return reject(kHexMissing);
  if (0xD800 <= codepoint && codepoint <= 0xDBFF) {
    if (!(get() == '\\' && get() == 'u'))
      return reject("invalid string: surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF");
    const int low = readCodepoint();
    if (low == -1) return reject(kHexMissing);
    if (!(0xDC00 <= low && low <= 0xDFFF))
      return reject("invalid string: surrogate U+D800..U+DBFF must be followed by U+DC00..U+DFFF");
    codepoint =
        static_cast<int>((static_cast<unsigned>(codepoint) << 10u) + static_cast<unsigned>(low) - 0x35FDC00u);
  } else if (0xDC00 <= codepoint && codepoint <= 0xDFFF) {
    return reject("invalid string: surrogate U+DC00..U+DFFF must follow U+D800..U+DBFF");
  }
  addCodepoint(codepoint);
  return true;
}

// The four hex digits after \u, or -1.
int JsonLexer::readCodepoint() {
  int codepoint = 0;
  for (int shift = 12; shift >= 0; shift -= 4) {
    const int c = get();
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (digit < 0) return -1;
    codepoint += digit << shift;
  }
  return codepoint;
}

void JsonLexer::addCodepoint(int codepoint) {
  const auto cp = static_cast<unsigned>(codepoint);
  if (cp < 0x80) {
    add(codepoint);
  } else if (cp <= 0x7FF) {
    add(static_cast<int>(0xC0u | (cp >> 6u)));
    add(static_cast<int>(0x80u | (cp & 0x3Fu)));
  } else if (cp <= 0xFFFF) {
    add(static_cast<int>(0xE0u | (cp >> 12u)));
    add(static_cast<int>(0x80u | ((cp >> 6u) & 0x3Fu)));
    add(static_cast<int>(0x80u | (cp & 0x3Fu)));
  } else {
    add(static_cast<int>(0xF0u | (cp >> 18u)));
    add(static_cast<int>(0x80u | ((cp >> 12u) & 0x3Fu)));
    add(static_cast<int>(0x80u | ((cp >> 6u) & 0x3Fu)));
    add(static_cast<int>(0x80u | (cp & 0x3Fu)));
  }
}

// A multi-byte UTF-8 sequence starting with `lead` (RFC 3629, table 3-7 of Unicode).
bool JsonLexer::scanUtf8(int lead) {
  static const unsigned char kTail[] = {0x80, 0xBF, 0x80, 0xBF, 0x80, 0xBF};
  static const unsigned char kE0[] = {0xA0, 0xBF, 0x80, 0xBF};
  static const unsigned char kED[] = {0x80, 0x9F, 0x80, 0xBF};
  static const unsigned char kF0[] = {0x90, 0xBF, 0x80, 0xBF, 0x80, 0xBF};
  static const unsigned char kF4[] = {0x80, 0x8F, 0x80, 0xBF, 0x80, 0xBF};
  if (lead >= 0xC2 && lead <= 0xDF) return nextBytesInRange(kTail, 1);
  if (lead == 0xE0) return nextBytesInRange(kE0, 2);
  if (lead == 0xED) return nextBytesInRange(kED, 2);
  if (lead >= 0xE1 && lead <= 0xEF) return nextBytesInRange(kTail, 2);
  if (lead == 0xF0) return nextBytesInRange(kF0, 3);
  if (lead >= 0xF1 && lead <= 0xF3) return nextBytesInRange(kTail, 3);
  if (lead == 0xF4) return nextBytesInRange(kF4, 3);
  return reject("invalid string: ill-formed UTF-8 byte");
}

bool JsonLexer::nextBytesInRange(const unsigned char* ranges, int pairs) {
  add(current_);
  for (int k = 0; k < pairs; ++k) {
    const int c = get();
    if (c < ranges[2 * k] || c > ranges[2 * k + 1]) return reject("invalid string: ill-formed UTF-8 byte");
    add(c);
  }
  return true;
}

JsonToken JsonLexer::controlCharacter(int c) {
  static const char* const kNames[] = {"NUL", "SOH", "STX", "ETX", "EOT", "ENQ", "ACK", "BEL",
                                       "BS",  "HT",  "LF",  "VT",  "FF",  "CR",  "SO",  "SI",
                                       "DLE", "DC1", "DC2", "DC3", "DC4", "NAK", "SYN", "ETB",
                                       "CAN", "EM",  "SUB", "ESC", "FS",  "GS",  "RS",  "US"};
  const char* shortForm = c == 0x08   ? " or \\b"
                          : c == 0x09 ? " or \\t"
                          : c == 0x0A ? " or \\n"
                          : c == 0x0C ? " or \\f"
                          : c == 0x0D ? " or \\r"
                                      : "";
  char message[120];
  std::snprintf(message, sizeof message,
                "invalid string: control character U+%04X (%s) must be escaped to \\u%04X%s",
                static_cast<unsigned>(c), kNames[c], static_cast<unsigned>(c), shortForm);
  return fail(message);
}

// RFC 8259's number grammar, checked digit by digit as nlohmann's state machine does so that the
// same character is reported; then the text converted as an integer when it is one that fits.
JsonToken JsonLexer::scanNumber() {
  reset();
  JsonToken type = JsonToken::Unsigned;
  auto isDigit = [](int c) { return c >= '0' && c <= '9'; };
  add(current_);
  if (current_ == '-') {
    type = JsonToken::Integer;
    if (!isDigit(get())) return fail("invalid number; expected digit after '-'");
    add(current_);
  }
  if (current_ != '0')
    while (isDigit(get())) add(current_);
  else
    get();
  if (current_ == '.') {
    type = JsonToken::Float;
    add(decimalPoint_);
    if (!isDigit(get())) return fail("invalid number; expected digit after '.'");
    add(current_);
    while (isDigit(get())) add(current_);
  }
  if (current_ == 'e' || current_ == 'E') {
    type = JsonToken::Float;
    add(current_);
    get();
    if (current_ == '+' || current_ == '-') {
      add(current_);
      if (!isDigit(get())) return fail("invalid number; expected digit after exponent sign");
    } else if (!isDigit(current_)) {
      return fail("invalid number; expected '+', '-', or digit after exponent");
    }
    add(current_);
    while (isDigit(get())) add(current_);
  }
  unget();
  return convertNumber(type);
}

JsonToken JsonLexer::convertNumber(JsonToken type) {
  errno = 0;
  if (type == JsonToken::Unsigned) {
    const unsigned long long value = std::strtoull(buffer_.c_str(), nullptr, 10);
    if (errno == 0) {
      unsigned_ = value;
      return type;
    }
  } else if (type == JsonToken::Integer) {
    const long long value = std::strtoll(buffer_.c_str(), nullptr, 10);
    if (errno == 0) {
      integer_ = value;
      return type;
    }
  }
  float_ = std::strtod(buffer_.c_str(), nullptr);
  return JsonToken::Float;
}

}  // namespace articulate::detail

#pragma once
// The JSON tokenizer behind parseJson(). It reads exactly as nlohmann::json 3.11's lexer did (RFC
// 8259; a leading UTF-8 byte order mark skipped; a NUL byte outside strings ends the input) and
// keeps the same bookkeeping (characters read, the text read since the last string or number),
// because error messages quote both: "invalid literal; last read: '1, tru]'" at byte 7.

#include <cstdint>
#include <string>

namespace articulate::detail {

enum class JsonToken {
  Uninitialized,
  True,
  False,
  Null,
  String,
  Unsigned,
  Integer,
  Float,
  BeginArray,
  BeginObject,
  EndArray,
  EndObject,
  NameSeparator,
  ValueSeparator,
  ParseError,
  EndOfInput,
  LiteralOrValue,
};

/// How an error message names a token: "number literal", "']'", "end of input".
const char* tokenName(JsonToken token);

/// Splits a document into tokens, one scan() at a time.
class JsonLexer {
 public:
  explicit JsonLexer(const std::string& text);

  /// Reads the next token. A string's or number's value is then in string(), unsignedValue(),
  /// integerValue() or floatValue(); a ParseError's description in error().
  JsonToken scan();

  /// Characters read so far, the one that ended the last token included (end of input counts).
  std::size_t position() const { return position_; }
  /// What was read since the last string or number started, control characters as <U+001F>.
  std::string tokenText() const;
  const std::string& error() const { return error_; }
  /// The last string's unescaped bytes (moved out by the caller).
  std::string& string() { return buffer_; }
  std::uint64_t unsignedValue() const { return unsigned_; }
  std::int64_t integerValue() const { return integer_; }
  double floatValue() const { return float_; }

 private:
  static constexpr int kEnd = -1;

  int get();
  void unget();
  void reset();
  bool skipByteOrderMark();
  JsonToken fail(const char* message);
  bool reject(const char* message);
  JsonToken scanLiteral(const char* literal, JsonToken token);
  JsonToken scanString();
  bool scanEscape();
  bool scanUnicodeEscape();
  int readCodepoint();
  void addCodepoint(int codepoint);
  bool scanUtf8(int lead);
  bool nextBytesInRange(const unsigned char* ranges, int pairs);
  JsonToken controlCharacter(int c);
  JsonToken scanNumber();
  JsonToken convertNumber(JsonToken type);
  void add(int c) { buffer_ += static_cast<char>(c); }

  const std::string& text_;
  std::size_t next_ = 0;      // index of the next byte of text_ to read
  std::size_t position_ = 0;  // characters read (nlohmann's chars_read_total)
  int current_ = kEnd;
  bool ungot_ = false;     // the next get() returns current_ again
  std::string tokenText_;  // raw bytes since the last reset()
  std::string buffer_;     // a string's unescaped bytes or a number's characters
  std::string error_;
  char decimalPoint_;  // the C locale's, which strtod expects in place of '.'
  std::uint64_t unsigned_ = 0;
  std::int64_t integer_ = 0;
  double float_ = 0;
};

}  // namespace articulate::detail

// parseJson(): tokens (json_lexer.h) into a JsonValue tree, with the JSON path of the value being
// read at hand for errors. Iterative, with an explicit stack, so nesting costs heap, not stack.

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "formats/io_json.h"
#include "formats/json_lexer.h"
#include "model/validation.h"

namespace articulate::detail {

namespace {

// Builds the tree from the parser's events while tracking the JSON path of the value being
// parsed, so errors the parser reports mid-document (a number overflowing a double) and
// duplicate keys can name the offending field. The events and the checks run in the order
// nlohmann::json's SAX interface gave them, so the first problem of a bad document is the one
// reported, as before.
class PathTrackingBuilder {
 public:
  PathTrackingBuilder(JsonValue& root, size_t textSize, std::string rootArrayPath)
      : root_(root), textSize_(textSize), rootArrayPath_(std::move(rootArrayPath)) {}

  void value(JsonValue value) {
    nextValue();
    place(std::move(value));
  }
  void startObject() {
    if (stack_.empty()) rootPath_.clear();
    nextValue();
    checkDepth();
    JsonValue* object = place(JsonValue::object());
    stack_.push_back({object, true, 0, "", {}});
  }
  void key(std::string& key) {
    Level& level = stack_.back();
    if (!level.keys.insert(key).second) throw Error(memberPath(openPath(), key), "duplicate key");
    level.key = key;
    level.container->members().emplace_back(std::piecewise_construct, std::forward_as_tuple(std::move(key)),
                                            std::forward_as_tuple());
  }
  void startArray() {
    if (stack_.empty()) rootPath_ = rootArrayPath_;
    nextValue();
    checkDepth();
    JsonValue* array = place(JsonValue::array());
    stack_.push_back({array, false, 0, "", {}});
  }
  void end() { stack_.pop_back(); }
  /// A syntax error `message` after `position` characters (the offending one included; end of
  /// input counts as one), so the 0-based offset of the offending character is one less.
  [[noreturn]] void syntaxError(size_t position, const std::string& message) const {
    const size_t offset = std::min(position > 0 ? position - 1 : 0, textSize_);
    throw Error("json", "invalid JSON at byte " + std::to_string(offset) +
                            (offset == textSize_ ? " (end of input)" : "") + ": " + message);
  }
  /// A number that is too large for a double; `position` is just past it.
  [[noreturn]] void overflow(size_t position, const std::string& token) const {
    const size_t start = position >= token.size() ? position - token.size() : 0;
    const std::string path = pendingPath();
    throw Error(path.empty() ? "json" : path,
                "number " + token + " is too large for a double (at byte " + std::to_string(start) + ")");
  }

 private:
  // A level does not store its own path: that would cost O(depth) per level, O(depth^2) for a
  // deeply nested document (a 100000-deep array took gigabytes). While a level is open its
  // ancestors do not move on, so their current key or count spells its path when one is needed.
  // For the same reason `container` stays valid: only the innermost open container grows.
  struct Level {
    JsonValue* container;
    bool object;
    size_t count;                // array elements seen so far
    std::string key;             // last key seen in an object
    std::set<std::string> keys;  // every key seen in an object
  };

  // Puts a parsed value where it belongs: the root, the next array element, or the member whose
  // key came last.
  JsonValue* place(JsonValue value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    JsonValue& container = *stack_.back().container;
    if (!stack_.back().object) {
      container.push_back(std::move(value));
      return &container.items().back();
    }
    container.members().back().second = std::move(value);
    return &container.members().back().second;
  }
  // Path of the innermost open level. An array ancestor has counted the open child already.
  std::string openPath() const {
    // Appends in place (as memberPath() and indexed() would spell it) to stay linear in the depth.
    std::string path = rootPath_;
    for (size_t k = 0; k + 1 < stack_.size(); ++k) {
      if (!stack_[k].object) {
        path += "[" + std::to_string(stack_[k].count - 1) + "]";
      } else {
        if (!path.empty()) path += '.';
        path += stack_[k].key;
      }
    }
    return path;
  }
  // Path of the value about to be parsed.
  std::string pendingPath() const {
    if (stack_.empty()) return "";
    const Level& level = stack_.back();
    return level.object ? memberPath(openPath(), level.key) : indexed(openPath(), level.count);
  }
  // Counts the value about to be added; past limits::kMaxJsonValues the document is rejected
  // before the tree (16 or more bytes a value) outgrows the text many times over.
  void nextValue() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().count;
    if (++values_ > limits::kMaxJsonValues)
      throw Error(currentPath(), "the document has more than " + std::to_string(limits::kMaxJsonValues) +
                                     " values (articulate::limits::kMaxJsonValues)");
  }
  // Called as an array or object opens, before it is pushed: rejects it before the tree grows.
  void checkDepth() const {
    if (stack_.size() < static_cast<size_t>(limits::kMaxJsonDepth)) return;
    throw Error(currentPath(), "nesting is deeper than " + std::to_string(limits::kMaxJsonDepth) +
                                   " levels (articulate::limits::kMaxJsonDepth)");
  }
  // Path of the value just counted by nextValue().
  std::string currentPath() const {
    if (stack_.empty()) return "json";
    return stack_.back().object ? memberPath(openPath(), stack_.back().key)
                                : indexed(openPath(), stack_.back().count - 1);
  }

  JsonValue& root_;
  size_t textSize_;
  size_t values_ = 0;
  std::string rootArrayPath_;
  std::string rootPath_;  // path of the outermost level: "" for an object, rootArrayPath_ for an array
  std::vector<Level> stack_;
};

// The grammar: which token may come next, and the message when another one does (the wording is
// nlohmann::json's: "syntax error while parsing array - unexpected number literal; expected ']'").
class Parser {
 public:
  Parser(const std::string& text, PathTrackingBuilder& builder) : lexer_(text), builder_(builder) {}

  void parse() {
    next();
    bool valueExpected = true;
    while (true) {
      if (valueExpected && beginValue()) continue;
      if (open_.empty()) break;
      valueExpected = open_.back() ? continueArray() : continueObject();
    }
    if (next() != JsonToken::EndOfInput) fail(JsonToken::EndOfInput, "value");
  }

 private:
  JsonToken next() { return last_ = lexer_.scan(); }

  [[noreturn]] void fail(JsonToken expected, const char* context) {
    std::string message = std::string("syntax error while parsing ") + context + " - ";
    if (last_ == JsonToken::ParseError)
      message += lexer_.error() + "; last read: '" + lexer_.tokenText() + "'";
    else
      message += std::string("unexpected ") + tokenName(last_);
    if (expected != JsonToken::Uninitialized) message += std::string("; expected ") + tokenName(expected);
    builder_.syntaxError(lexer_.position(), message);
  }

  // The value whose first token is last_. Returns true when it opened a non-empty array or
  // object, whose first value then starts at last_; false when the value is complete.
  bool beginValue() {
    switch (last_) {
      case JsonToken::BeginObject:
        builder_.startObject();
        if (next() == JsonToken::EndObject) return builder_.end(), false;
        readKey();
        open_.push_back(false);
        return true;
      case JsonToken::BeginArray:
        builder_.startArray();
        if (next() == JsonToken::EndArray) return builder_.end(), false;
        open_.push_back(true);
        return true;
      case JsonToken::Float:
        if (!std::isfinite(lexer_.floatValue())) builder_.overflow(lexer_.position(), lexer_.tokenText());
        builder_.value(lexer_.floatValue());
        return false;
      case JsonToken::Unsigned:
        builder_.value(JsonValue::unsignedInteger(lexer_.unsignedValue()));
        return false;
      case JsonToken::Integer:
        builder_.value(JsonValue::integer(lexer_.integerValue()));
        return false;
      case JsonToken::String:
        builder_.value(std::move(lexer_.string()));
        return false;
      case JsonToken::True:
      case JsonToken::False:
        builder_.value(last_ == JsonToken::True);
        return false;
      case JsonToken::Null:
        builder_.value(JsonValue());
        return false;
      case JsonToken::ParseError:
        fail(JsonToken::Uninitialized, "value");
      default:
        fail(JsonToken::LiteralOrValue, "value");
    }
  }

  // last_ is a member's key: takes it and the ':' after it, leaving last_ at the value.
  void readKey() {
    if (last_ != JsonToken::String) fail(JsonToken::String, "object key");
    builder_.key(lexer_.string());
    if (next() != JsonToken::NameSeparator) fail(JsonToken::NameSeparator, "object separator");
    next();
  }

  // After an element: true when another follows (last_ at its start), false when the array closed.
  bool continueArray() {
    if (next() == JsonToken::ValueSeparator) return next(), true;
    if (last_ != JsonToken::EndArray) fail(JsonToken::EndArray, "array");
    builder_.end();
    open_.pop_back();
    return false;
  }

  // After a member: true when another follows (last_ at its value), false when the object closed.
  bool continueObject() {
    if (next() == JsonToken::ValueSeparator) {
      next();
      readKey();
      return true;
    }
    if (last_ != JsonToken::EndObject) fail(JsonToken::EndObject, "object");
    builder_.end();
    open_.pop_back();
    return false;
  }

  JsonLexer lexer_;
  PathTrackingBuilder& builder_;
  JsonToken last_ = JsonToken::Uninitialized;
  std::vector<bool> open_;  // the open containers, innermost last: true for an array
};

}  // namespace

JsonValue parseJson(const std::string& text, const std::string& rootArrayPath) {
  if (text.size() > limits::kMaxJsonBytes)
    throw Error("json", "document is " + std::to_string(text.size()) + " bytes, more than the " +
                            std::to_string(limits::kMaxJsonBytes) +
                            " allowed (articulate::limits::kMaxJsonBytes)");
  JsonValue root;
  PathTrackingBuilder builder(root, text.size(), rootArrayPath);
  Parser(text, builder).parse();
  return root;
}

}  // namespace articulate::detail

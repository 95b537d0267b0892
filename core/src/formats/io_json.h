#pragma once
// JSON plumbing shared by the skeleton, pose and clip readers and writers: a parser that reports
// errors as articulate::Error with JSON paths, typed accessors that name the path of a bad value,
// and a compact, human-friendly writer. Private to the library, and free of any JSON library: the
// value type, tokenizer and number formatting are the library's own (json_value.h, json_lexer.h).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <initializer_list>
#include <string>
#include <vector>

#include "formats/json_value.h"

namespace articulate::detail {

/// Parses `text`. Syntax errors and truncation throw Error("json", ...) with the byte offset; a
/// number that overflows a double throws Error naming its JSON path; duplicate object keys throw
/// Error naming the repeated key's path. Elements of a top-level array are named
/// `rootArrayPath[i]` (a bare pose array stands for `dofs`), else `[i]`. Nesting deeper than
/// limits::kMaxJsonDepth and more than limits::kMaxJsonValues values throw Error; the parser does
/// not recurse, so no document can exhaust the stack.
JsonValue parseJson(const std::string& text, const std::string& rootArrayPath = "");

/// `base.key`, or `key` at the root.
std::string memberPath(const std::string& base, const std::string& key);

/// The members of an object in the order of their keys (std::string's <): the order in which
/// readers visit them, so that of several bad members the same one is reported whatever the
/// document's order.
std::vector<const JsonValue::Member*> sortedMembers(const JsonValue& object);

/// Read access to one JSON object that insists on known keys.
class ObjectReader {
 public:
  /// Throws Error naming `path` (or `json` at the root) unless `value` is an object whose keys
  /// all appear in `allowed`; of several unknown keys the first in sortedMembers() order.
  ObjectReader(const JsonValue& value, std::string path, std::initializer_list<const char*> allowed);

  /// The member, or nullptr when absent.
  const JsonValue* optional(const char* key) const;
  /// The member; throws Error naming its path when absent.
  const JsonValue& required(const char* key) const;
  /// Path of member `key`.
  std::string path(const char* key) const { return memberPath(path_, key); }

 private:
  const JsonValue& value_;
  std::string path_;
};

/// `value` as a number; throws Error naming `path` for any other type.
double readNumber(const JsonValue& value, const std::string& path);
/// `value` as a number, with null meaning `whenNull` (used for infinite limits).
double readNumberOrNull(const JsonValue& value, const std::string& path, double whenNull);
/// `value` as a string.
std::string readString(const JsonValue& value, const std::string& path);
/// `value` as a boolean.
bool readBool(const JsonValue& value, const std::string& path);
/// Throws Error naming `path` unless `value` is an array; returns it.
const JsonValue& readArray(const JsonValue& value, const std::string& path);
/// An array of `count` numbers into a vector.
Eigen::VectorXd readNumbers(const JsonValue& value, const std::string& path, Eigen::Index count);
/// A point: 3 numbers, or 2 numbers for the x-y plane (z = 0).
Eigen::Vector3d readPoint(const JsonValue& value, const std::string& path);
/// A quaternion written [w, x, y, z] (not normalized: the Skeleton checks it is a unit one).
Eigen::Quaterniond readQuaternion(const JsonValue& value, const std::string& path);

/// Checks the `format` and `version` members of a document's root object.
void checkHeader(const ObjectReader& root, const char* format);

/// The file format version this build reads and writes.
constexpr int kFormatVersion = 1;

/// JSON array of the vector's entries.
JsonValue writeNumbers(const double* data, Eigen::Index count);

/// Serializes `value` with two-space indentation, keeping short arrays and objects on one line.
/// Doubles are written in their shortest round-trip form. Throws Error("json", ...) for a string
/// that is not valid UTF-8.
std::string writeJson(const JsonValue& value);

/// `value` on one line without spaces, as JSON.stringify() writes it. Throws InvalidUtf8 for a
/// string that is not valid UTF-8.
std::string writeTightJson(const JsonValue& value);

}  // namespace articulate::detail

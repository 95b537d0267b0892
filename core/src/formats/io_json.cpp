#include "formats/io_json.h"

#include <algorithm>
#include <vector>

#include "articulate/error.h"
#include "articulate/limits.h"
#include "model/validation.h"

namespace articulate::detail {

namespace {

const char* describe(const JsonValue& value) {
  if (value.isNull()) return "null";
  if (value.isBool()) return "a boolean";
  if (value.isNumber()) return "a number";
  if (value.isString()) return "a string";
  return value.isArray() ? "an array" : "an object";
}

[[noreturn]] void wrongType(const JsonValue& value, const std::string& path, const char* expected) {
  throw Error(path.empty() ? "json" : path, std::string("expected ") + expected + ", got " + describe(value));
}

// True for containers whose members are all scalars or arrays of scalars: those read well on one
// line (a point, a DOF with its limits).
bool isShallow(const JsonValue& value) {
  auto isFlat = [](const JsonValue& member) {
    if (member.isObject()) return false;
    if (member.isArray())
      for (const JsonValue& element : member.items())
        if (element.isContainer()) return false;
    return true;
  };
  if (value.isArray()) return std::all_of(value.items().begin(), value.items().end(), isFlat);
  return std::all_of(value.members().begin(), value.members().end(),
                     [&](const JsonValue::Member& member) { return isFlat(member.second); });
}

void writePretty(const JsonValue& value, int indent, std::string& out) {
  constexpr size_t kLineLimit = 100;
  if (!value.isContainer()) {
    appendScalar(value, out);
    return;
  }
  // Only empty and shallow containers may go on one line: the others are not flattened into text
  // first, which for a whole document would write every subtree once per level above it.
  if (value.size() == 0 || isShallow(value)) {
    std::string compact;
    appendCompact(value, compact, ", ", ": ");
    if (value.size() == 0 || compact.size() + static_cast<size_t>(indent) <= kLineLimit) {
      out += compact;
      return;
    }
  }
  const std::string inner(static_cast<size_t>(indent + 2), ' ');
  out += value.isObject() ? "{\n" : "[\n";
  for (size_t i = 0; i < value.size(); ++i) {
    out += i > 0 ? ",\n" : "";
    out += inner;
    if (value.isObject()) {
      appendString(value.members()[i].first, out);
      out += ": ";
    }
    writePretty(value.isObject() ? value.members()[i].second : value[i], indent + 2, out);
  }
  out += '\n' + std::string(static_cast<size_t>(indent), ' ') + (value.isObject() ? "}" : "]");
}

}  // namespace

std::string memberPath(const std::string& base, const std::string& key) {
  return base.empty() ? key : base + "." + key;
}

std::vector<const JsonValue::Member*> sortedMembers(const JsonValue& object) {
  std::vector<const JsonValue::Member*> members;
  for (const JsonValue::Member& member : object.members()) members.push_back(&member);
  std::sort(members.begin(), members.end(), [](const auto* a, const auto* b) { return a->first < b->first; });
  return members;
}

ObjectReader::ObjectReader(const JsonValue& value, std::string path,
                           std::initializer_list<const char*> allowed)
    : value_(value), path_(std::move(path)) {
  if (!value.isObject()) wrongType(value, path_, "an object");
  const std::string* unknown = nullptr;  // the first unknown key in sortedMembers() order
  for (const JsonValue::Member& member : value.members()) {
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&](const char* name) { return member.first == name; });
    if (!known && (unknown == nullptr || member.first < *unknown)) unknown = &member.first;
  }
  if (unknown == nullptr) return;
  std::string list;
  for (const char* name : allowed) list += (list.empty() ? "" : ", ") + std::string(name);
  throw Error(memberPath(path_, *unknown), "unknown field (expected one of: " + list + ")");
}

const JsonValue* ObjectReader::optional(const char* key) const { return value_.find(key); }

const JsonValue& ObjectReader::required(const char* key) const {
  const JsonValue* member = optional(key);
  if (member == nullptr) throw Error(path(key), "is required");
  return *member;
}

double readNumber(const JsonValue& value, const std::string& path) {
  if (!value.isNumber()) wrongType(value, path, "a number");
  return value.asDouble();
}

double readNumberOrNull(const JsonValue& value, const std::string& path, double whenNull) {
  if (value.isNull()) return whenNull;
  if (!value.isNumber()) wrongType(value, path, "a number or null");
  return value.asDouble();
}

std::string readString(const JsonValue& value, const std::string& path) {
  if (!value.isString()) wrongType(value, path, "a string");
  return value.asString();
}

bool readBool(const JsonValue& value, const std::string& path) {
  if (!value.isBool()) wrongType(value, path, "a boolean");
  return value.asBool();
}

const JsonValue& readArray(const JsonValue& value, const std::string& path) {
  if (!value.isArray()) wrongType(value, path, "an array");
  return value;
}

Eigen::VectorXd readNumbers(const JsonValue& value, const std::string& path, Eigen::Index count) {
  readArray(value, path);
  if (static_cast<Eigen::Index>(value.size()) != count)
    throw Error(path, "expected " + std::to_string(count) + " numbers, got " + std::to_string(value.size()));
  Eigen::VectorXd numbers(count);
  for (size_t i = 0; i < value.size(); ++i)
    numbers[static_cast<Eigen::Index>(i)] = readNumber(value[i], indexed(path, i));
  return numbers;
}

Eigen::Vector3d readPoint(const JsonValue& value, const std::string& path) {
  readArray(value, path);
  if (value.size() != 2 && value.size() != 3)
    throw Error(path, "expected 2 or 3 numbers, got " + std::to_string(value.size()));
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < value.size(); ++i)
    point[static_cast<Eigen::Index>(i)] = readNumber(value[i], indexed(path, i));
  return point;
}

Eigen::Quaterniond readQuaternion(const JsonValue& value, const std::string& path) {
  const Eigen::VectorXd wxyz = readNumbers(value, path, 4);
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

void checkHeader(const ObjectReader& root, const char* format) {
  const std::string given = readString(root.required("format"), "format");
  if (given != format) throw Error("format", "expected '" + std::string(format) + "', got '" + given + "'");
  const JsonValue& version = root.required("version");
  if (!version.isInteger()) wrongType(version, "version", "an integer");
  if (version.asLongLong() != kFormatVersion)
    throw Error("version", "unsupported version " + version.integerText() + " (this build reads version " +
                               std::to_string(kFormatVersion) + ")");
}

JsonValue writeNumbers(const double* data, Eigen::Index count) {
  JsonValue array = JsonValue::array();
  for (Eigen::Index i = 0; i < count; ++i) array.items().emplace_back(data[i]);
  return array;
}

std::string writeJson(const JsonValue& value) {
  std::string out;
  try {
    writePretty(value, 0, out);
  } catch (const InvalidUtf8& problem) {
    throw Error("json", std::string("cannot write a name that is not valid UTF-8 (") + problem.what() + ")");
  }
  out += '\n';
  return out;
}

std::string writeTightJson(const JsonValue& value) {
  std::string out;
  appendCompact(value, out, ",", ":");
  return out;
}

}  // namespace articulate::detail

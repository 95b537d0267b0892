#include "options.h"

#include <cmath>
#include <initializer_list>
#include <string>
#include <type_traits>

#include "articulate/error.h"
#include "enums.h"

namespace articulate::wasm {
namespace {

constexpr double kIntRange = 1 << 30;
constexpr double kMaxSafeInteger = 9007199254740991.0;  // Number.MAX_SAFE_INTEGER

// Wire values are doubles; enums travel as their underlying value.
template <class T>
double toWire(T value) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<double>(static_cast<int>(value));
  else
    return static_cast<double>(value);
}
template <class T>
T fromWire(double value) {
  if constexpr (std::is_enum_v<T>)
    return static_cast<T>(static_cast<int>(value));
  else
    return static_cast<T>(value);
}

// OPTION(Options, "jsName", formerName, kind, enumName, excluded, lowest, highest, member path)
// registers one field; `member` is the path below an Options value `o`, such as
// naturalness.limitWeight.
#define ARTICULATE_OPTION(Options, name, former, kind, enumName, excluded, lowest, highest, member) \
  OptionField<Options> {                                                                            \
    name, former, OptionKind::kind, enumName, excluded, lowest, highest,                            \
        [](Options& o, double v) { o.member = fromWire<std::decay_t<decltype(o.member)>>(v); },     \
        [](const Options& o) { return toWire(o.member); }                                           \
  }
#define NUMBER(Options, name, member) \
  ARTICULATE_OPTION(Options, name, nullptr, Number, nullptr, nullptr, 0, 0, member)
#define BOOLEAN(Options, name, member) \
  ARTICULATE_OPTION(Options, name, nullptr, Boolean, nullptr, nullptr, 0, 0, member)
#define INTEGER(Options, name, member) \
  ARTICULATE_OPTION(Options, name, nullptr, Integer, nullptr, nullptr, -kIntRange, kIntRange, member)
#define ENUM(Options, name, former, table, excluded, member) \
  ARTICULATE_OPTION(Options, name, former, Enum, table, excluded, 0, 0, member)

}  // namespace

// clang-format off
// The fields of IterationOptions, which IkOptions and SolverOptions share: one decoder for both.
// `jacobianExcluded` lists the Jacobian names the caller cannot choose by name.
template <class Options>
std::vector<OptionField<Options>> iterationFields(const char* jacobianExcluded) {
  return {
      ENUM(Options, "method", nullptr, "method", nullptr, method),
      ENUM(Options, "stopRule", "stop", "stopRule", nullptr, stopRule),
      ENUM(Options, "jacobian", nullptr, "jacobian", jacobianExcluded, jacobian),
      INTEGER(Options, "maxIterations", maxIterations),
      NUMBER(Options, "stepSize", stepSize),
      BOOLEAN(Options, "lineSearch", lineSearch),
      NUMBER(Options, "stepTolerance", stepTolerance),
      NUMBER(Options, "maxSeconds", maxSeconds),
      BOOLEAN(Options, "history", recordHistory),
  };
}

template <class Options>
std::vector<OptionField<Options>> joined(std::vector<OptionField<Options>> fields,
                                         std::initializer_list<OptionField<Options>> more) {
  fields.insert(fields.end(), more.begin(), more.end());
  return fields;
}

const std::vector<OptionField<IkOptions>>& ikOptionFields() {
  static const std::vector<OptionField<IkOptions>> fields = joined(iterationFields<IkOptions>(nullptr), {
      NUMBER(IkOptions, "tolerance", tolerance),
      NUMBER(IkOptions, "costTolerance", costTolerance),
      NUMBER(IkOptions, "maxStepNorm", maxStepNorm),
      BOOLEAN(IkOptions, "hardLimits", hardLimits),
      NUMBER(IkOptions, "regularization", regularization),
      NUMBER(IkOptions, "naturalness.limitWeight", naturalness.limitWeight),
      NUMBER(IkOptions, "naturalness.limitMargin", naturalness.limitMargin),
      NUMBER(IkOptions, "naturalness.priorWeight", naturalness.priorWeight),
      INTEGER(IkOptions, "restarts", restarts),
      BOOLEAN(IkOptions, "slideToStart", slideToStart),
      ARTICULATE_OPTION(IkOptions, "seed", nullptr, Integer, nullptr, nullptr, 0, kMaxSafeInteger, seed),
  });
  return fields;
}

const std::vector<OptionField<SolverOptions>>& leastSquaresOptionFields() {
  // 'analytic' is chosen by passing a Jacobian function instead of a name.
  static const std::vector<OptionField<SolverOptions>> fields = joined(iterationFields<SolverOptions>("analytic"), {
      NUMBER(SolverOptions, "costTolerance", costTolerance),
      ARTICULATE_OPTION(SolverOptions, "residualTolerance", "tolerance", Number, nullptr, nullptr, 0, 0,
                        residualTolerance),
      NUMBER(SolverOptions, "gradientTolerance", gradientTolerance),
      NUMBER(SolverOptions, "finiteDifferenceStep", finiteDifferenceStep),
      NUMBER(SolverOptions, "initialDamping", initialDampingScale),
      NUMBER(SolverOptions, "maxStepNorm", maxStepNorm),
  });
  return fields;
}
// clang-format on

#undef ENUM
#undef INTEGER
#undef BOOLEAN
#undef NUMBER
#undef ARTICULATE_OPTION

namespace {

// Re-checks a value the JavaScript side type-checked, so a wrapper bug cannot turn into
// undefined behaviour (an out-of-range enum or a double that does not fit an int).
// Re-checks a value the JavaScript side type-checked, so a wrapper bug cannot turn into
// undefined behaviour (an out-of-range enum or a double that does not fit an int). Allocates only
// to report an error.
template <class Options>
void checkWireValue(const OptionField<Options>& field, double value) {
  double lowest = field.lowest, highest = field.highest;
  if (field.kind == OptionKind::Enum) {
    lowest = 0;
    highest = static_cast<double>(enumTable(field.enumName).names.size()) - 1;
  } else if (field.kind != OptionKind::Integer) {
    return;
  }
  if (!(value >= lowest && value <= highest) || value != std::floor(value))
    throw Error(std::string("options.") + field.name, "invalid value " + std::to_string(value));
}

template <class Options>
void writeDefault(JsonWriter& out, const OptionField<Options>& field) {
  const double value = field.get(Options{});
  out.key("default");
  if (field.kind == OptionKind::Boolean)
    out.value(value != 0.0);
  else if (field.kind == OptionKind::Enum)
    out.value(enumTable(field.enumName).names.at(static_cast<std::size_t>(value)));
  else
    out.value(value);
}

const char* kindName(OptionKind kind) {
  constexpr const char* kNames[] = {"number", "integer", "boolean", "enum"};
  return kNames[static_cast<int>(kind)];
}

}  // namespace

template <class Options>
void applyOptions(const std::vector<OptionField<Options>>& fields, const double* pairs, Options& options) {
  static const Options defaults{};
  for (const OptionField<Options>& field : fields) {
    const bool given = pairs[0] != 0.0;
    const double value = given ? pairs[1] : field.get(defaults);
    if (given) checkWireValue(field, value);
    field.set(options, value);
    pairs += 2;
  }
}

template <class Options>
void describeOptions(JsonWriter& out, const std::vector<OptionField<Options>>& fields) {
  out.beginArray();
  for (const OptionField<Options>& field : fields) {
    out.beginObject().field("name", field.name).field("kind", kindName(field.kind));
    writeDefault(out, field);
    if (field.formerName != nullptr) out.field("formerName", field.formerName);
    if (field.enumName != nullptr) out.field("enum", field.enumName);
    if (field.excluded != nullptr) out.field("excluded", field.excluded);
    if (field.kind == OptionKind::Integer) out.field("lowest", field.lowest).field("highest", field.highest);
    out.endObject();
  }
  out.endArray();
}

template void applyOptions(const std::vector<OptionField<IkOptions>>&, const double*, IkOptions&);
template void applyOptions(const std::vector<OptionField<SolverOptions>>&, const double*, SolverOptions&);
template void describeOptions(JsonWriter&, const std::vector<OptionField<IkOptions>>&);
template void describeOptions(JsonWriter&, const std::vector<OptionField<SolverOptions>>&);

}  // namespace articulate::wasm

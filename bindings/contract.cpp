// The contract between the bindings and the JavaScript wrapper, as one JSON document that
// web/src/contract.mjs reads at load: record layouts (wire.h), enum tables (enums.cpp), the
// converged reasons, the option tables with their C++ defaults (options.cpp), the size limits
// (limits.h) and the preset and clip names. Nothing of it is typed again in JavaScript.

#include <emscripten/bind.h>

#include <string>

#include "articulate/animation/animation.h"
#include "articulate/limits.h"
#include "articulate/presets/presets.h"
#include "articulate/problems/ik.h"
#include "enums.h"
#include "js_error.h"
#include "json_writer.h"
#include "options.h"
#include "wire.h"

namespace articulate::wasm {
namespace {

#define ARTICULATE_WIRE_NAME(name) #name,

// "name": {field: offset, ..., size}, offsets starting at `first`.
void record(JsonWriter& out, const char* name, std::initializer_list<const char*> fields, int first = 0) {
  out.key(name).beginObject();
  int offset = first;
  for (const char* field : fields) out.field(field, offset++);
  out.field("size", offset).endObject();
}

void records(JsonWriter& out) {
  out.key("records").beginObject();
  record(out, "solveRequest", {ARTICULATE_WIRE_SOLVE_REQUEST(ARTICULATE_WIRE_NAME)});
  record(out, "target", {ARTICULATE_WIRE_TARGET(ARTICULATE_WIRE_NAME)});
  record(out, "summary", {ARTICULATE_WIRE_SUMMARY(ARTICULATE_WIRE_NAME)});
  record(out, "solveResult", {ARTICULATE_WIRE_SOLVE_RESULT(ARTICULATE_WIRE_NAME)}, wire::summary::size);
  record(out, "targetResult", {ARTICULATE_WIRE_TARGET_RESULT(ARTICULATE_WIRE_NAME)});
  record(out, "history", {ARTICULATE_WIRE_HISTORY(ARTICULATE_WIRE_NAME)});
  record(out, "constraint", {ARTICULATE_WIRE_CONSTRAINT(ARTICULATE_WIRE_NAME)});
  record(out, "constraintResult", {ARTICULATE_WIRE_CONSTRAINT_RESULT(ARTICULATE_WIRE_NAME)});
  record(out, "lsRequest", {ARTICULATE_WIRE_LS_REQUEST(ARTICULATE_WIRE_NAME)});
  record(out, "lsResult", {}, wire::ls_result::size);
  record(out, "twoLink", {ARTICULATE_WIRE_TWO_LINK(ARTICULATE_WIRE_NAME)});
  out.endObject();
}

#undef ARTICULATE_WIRE_NAME

void enums(JsonWriter& out) {
  out.key("enums").beginObject();
  for (const EnumTable& table : enumTables()) {
    out.key(table.name).beginObject().field("names", table.names).key("aliases").beginObject();
    for (const auto& [alias, value] : table.aliases) out.field(alias, value);
    out.endObject().endObject();
  }
  out.endObject().key("converged").beginArray();
  for (const bool converged : convergedReasons()) out.value(converged);
  out.endArray();
}

void limitTable(JsonWriter& out) {
  namespace l = articulate::limits;
  const auto number = [](auto value) { return static_cast<double>(value); };
  out.key("limits")
      .beginObject()
      .field("maxJsonBytes", number(l::kMaxJsonBytes))
      .field("maxJsonValues", number(l::kMaxJsonValues))
      .field("maxJsonDepth", l::kMaxJsonDepth)
      .field("maxJoints", l::kMaxJoints)
      .field("maxDofs", l::kMaxDofs)
      .field("maxEffectors", l::kMaxEffectors)
      .field("maxTargets", l::kMaxTargets)
      .field("maxConstraints", l::kMaxConstraints)
      .field("maxIterations", l::kMaxIterations)
      .field("maxRestarts", l::kMaxRestarts)
      .field("maxHistoryLength", l::kMaxHistoryLength)
      .field("maxHistoryValues", number(l::kMaxHistoryValues))
      .field("maxParameters", l::kMaxParameters)
      .field("maxResiduals", l::kMaxResiduals)
      .field("maxJacobianEntries", number(l::kMaxJacobianEntries))
      .field("maxUrdfBytes", number(l::kMaxUrdfBytes))
      .field("maxUrdfElements", number(l::kMaxUrdfElements))
      .endObject();
}

std::string contract() {
  JsonWriter out;
  out.beginObject();
  records(out);
  enums(out);
  out.key("options").beginObject();
  describeOptions(out.key("solve"), ikOptionFields());
  describeOptions(out.key("leastSquares"), leastSquaresOptionFields());
  out.endObject();
  limitTable(out);
  // IkTarget's defaults that JavaScript fills in for omitted target fields.
  const IkTarget target{};
  out.key("targetDefaults").beginObject();
  out.field("weight", target.weight).field("orientationWeight", target.orientationWeight);
  out.field("lookAtWeight", target.lookAtWeight).key("up").beginArray();
  for (int c = 0; c < 3; ++c) out.value(target.up[c]);
  out.endArray().endObject();
  out.field("presets", presetNames()).field("clips", clipNames()).endObject();
  return out.text();
}

std::string guardedContract() {
  return guard([] { return contract(); });
}

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_contract) {
  emscripten::function("contract", &articulate::wasm::guardedContract);
}

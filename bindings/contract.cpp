// The contract between the bindings and the JavaScript wrapper, as one JSON document that
// web/src/contract.mjs reads at load: record layouts (wire.h), enum tables (enums.cpp), the
// converged reasons, the option tables with their C++ defaults (options.cpp), the size limits
// (limits.h) and the preset and clip names. Nothing of it is typed again in JavaScript.

#include <emscripten/bind.h>

#include <nlohmann/json.hpp>
#include <string>

#include "articulate/animation.h"
#include "articulate/limits.h"
#include "articulate/presets.h"
#include "enums.h"
#include "js_error.h"
#include "options.h"
#include "wire.h"

namespace articulate::wasm {
namespace {

#define ARTICULATE_WIRE_NAME(name) #name,

// {field: offset, ..., size}, offsets starting at `first`.
nlohmann::json record(std::initializer_list<const char*> fields, int first = 0) {
  nlohmann::json out = nlohmann::json::object();
  int offset = first;
  for (const char* field : fields) out[field] = offset++;
  out["size"] = offset;
  return out;
}

nlohmann::json records() {
  return {
      {"solveRequest", record({ARTICULATE_WIRE_SOLVE_REQUEST(ARTICULATE_WIRE_NAME)})},
      {"target", record({ARTICULATE_WIRE_TARGET(ARTICULATE_WIRE_NAME)})},
      {"summary", record({ARTICULATE_WIRE_SUMMARY(ARTICULATE_WIRE_NAME)})},
      {"solveResult", record({ARTICULATE_WIRE_SOLVE_RESULT(ARTICULATE_WIRE_NAME)}, wire::summary::size)},
      {"targetResult", record({ARTICULATE_WIRE_TARGET_RESULT(ARTICULATE_WIRE_NAME)})},
      {"history", record({ARTICULATE_WIRE_HISTORY(ARTICULATE_WIRE_NAME)})},
      {"lsRequest", record({ARTICULATE_WIRE_LS_REQUEST(ARTICULATE_WIRE_NAME)})},
      {"lsResult", record({}, wire::ls_result::size)},
      {"frame", record({ARTICULATE_WIRE_FRAME(ARTICULATE_WIRE_NAME)})},
      {"twoLink", record({ARTICULATE_WIRE_TWO_LINK(ARTICULATE_WIRE_NAME)})},
  };
}

#undef ARTICULATE_WIRE_NAME

nlohmann::json enums() {
  nlohmann::json out = nlohmann::json::object();
  for (const EnumTable& table : enumTables()) {
    nlohmann::json aliases = nlohmann::json::object();
    for (const auto& [alias, value] : table.aliases) aliases[alias] = value;
    out[table.name] = {{"names", table.names}, {"aliases", aliases}};
  }
  return out;
}

nlohmann::json limitTable() {
  namespace l = articulate::limits;
  return {{"maxJsonBytes", l::kMaxJsonBytes},
          {"maxJsonValues", l::kMaxJsonValues},
          {"maxJsonDepth", l::kMaxJsonDepth},
          {"maxJoints", l::kMaxJoints},
          {"maxDofs", l::kMaxDofs},
          {"maxEffectors", l::kMaxEffectors},
          {"maxTargets", l::kMaxTargets},
          {"maxIterations", l::kMaxIterations},
          {"maxRestarts", l::kMaxRestarts},
          {"maxHistoryLength", l::kMaxHistoryLength},
          {"maxHistoryValues", l::kMaxHistoryValues},
          {"maxParameters", l::kMaxParameters},
          {"maxResiduals", l::kMaxResiduals},
          {"maxJacobianEntries", l::kMaxJacobianEntries}};
}

std::string contract() {
  const nlohmann::json document = {
      {"records", records()},
      {"enums", enums()},
      {"converged", convergedReasons()},
      {"options",
       {{"solve", describeOptions(ikOptionFields())},
        {"leastSquares", describeOptions(leastSquaresOptionFields())}}},
      {"limits", limitTable()},
      {"presets", presetNames()},
      {"clips", clipNames()},
  };
  return document.dump();
}

std::string guardedContract() {
  return guard([] { return contract(); });
}

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_contract) {
  emscripten::function("contract", &articulate::wasm::guardedContract);
}

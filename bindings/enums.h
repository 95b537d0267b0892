#pragma once
// The enum name tables JavaScript reads at load (contract.cpp): index = the C++ enum value, name =
// the stable string of the core's ToString() (or of the binding for enums the core does not name).

#include <string>
#include <utility>
#include <vector>

namespace articulate::wasm {

/// The names of one enum, in value order.
struct EnumTable {
  /// Table name in the contract, such as `method` or `terminationReason`.
  const char* name;
  /// Stable name of each value; index = enum value.
  std::vector<std::string> names;
  /// Short names JavaScript also accepts, as (alias, value) pairs.
  std::vector<std::pair<std::string, int>> aliases = {};
};

/// Every table: method, stopRule, jacobian, terminationReason, twoLinkCase, priorKind.
const std::vector<EnumTable>& enumTables();
/// The table called `name`; throws std::logic_error for an unregistered one (a bindings bug).
const EnumTable& enumTable(const char* name);
/// For each TerminationReason value, whether articulate::isConverged() holds.
std::vector<bool> convergedReasons();

}  // namespace articulate::wasm

#pragma once
// The option tables of solve() and leastSquares(): one registration line per option (see
// options.cpp) gives its JavaScript name, its kind and where it lives in IkOptions or
// SolverOptions. JavaScript reads the tables at load (contract.cpp) and sends one (given, value)
// pair per option in table order, so an option the caller left out keeps its C++ default.

#include <cstdint>
#include <cstring>
#include <vector>

#include "articulate/problems/ik.h"
#include "articulate/solvers/least_squares.h"
#include "json_writer.h"

namespace articulate::wasm {

/// How an option's value travels and is checked for type.
enum class OptionKind {
  Number,   ///< Any double; the core checks the range.
  Integer,  ///< An integer in [lowest, highest] (checked on both sides), range further checked by the core.
  Boolean,  ///< true / false, sent as 1 / 0.
  Enum,     ///< A name of the enum table `enumName` (contract.cpp), sent as its value.
};

/// One option of `Options`.
template <class Options>
struct OptionField {
  /// JavaScript name; `a.b` for a field of the nested object `a`.
  const char* name;
  /// Former JavaScript name still accepted (0.x deprecation), or nullptr.
  const char* formerName;
  OptionKind kind;
  /// Enum table for OptionKind::Enum, otherwise nullptr.
  const char* enumName;
  /// Enum names JavaScript must not accept for this option (comma-separated), or nullptr.
  const char* excluded;
  /// Integer range (OptionKind::Integer).
  double lowest, highest;
  /// Writes a wire value into the options.
  void (*set)(Options&, double);
  /// Reads the field as a wire value (used for the defaults).
  double (*get)(const Options&);
};

/// The options of IkSolver::solve() as solve() accepts them.
const std::vector<OptionField<IkOptions>>& ikOptionFields();
/// The options of LeastSquaresSolver::solve() as leastSquares() accepts them.
const std::vector<OptionField<SolverOptions>>& leastSquaresOptionFields();

/// Applies the option pairs at `pairs` (2 doubles per field of `fields`) to `options`: a given
/// value is type-checked (Integer, Enum ranges) and set, an omitted one is reset to the default
/// of a value-initialized Options. Throws Error naming `options.<name>`.
template <class Options>
void applyOptions(const std::vector<OptionField<Options>>& fields, const double* pairs, Options& options);

/// applyOptions() for a caller that applies pairs to the same Options object on every call (a
/// skeleton solving every frame): pairs bit-equal to the last ones applied are skipped, since
/// `options` already holds them. Applying 19 pairs costs ~120 ns in WebAssembly (two indirect calls
/// per field), against ~10 ns to compare them. `options` must not be changed elsewhere in the
/// fields the table covers.
template <class Options>
class OptionCache {
 public:
  explicit OptionCache(const std::vector<OptionField<Options>>& fields) : fields_(fields) {}

  /// applyOptions(fields, pairs, options), unless `pairs` equal the last pairs applied.
  void apply(const double* pairs, Options& options) {
    if (valid_ && sameBits(pairs)) return;
    valid_ = false;  // a throw below leaves `options` partly applied
    applyOptions(fields_, pairs, options);
    last_.assign(pairs, pairs + 2 * fields_.size());
    valid_ = true;
  }

 private:
  // Compared as bits, so that -0 and 0 (or two NaNs) count as different values. Word by word:
  // Emscripten's memcmp() compares byte by byte.
  bool sameBits(const double* pairs) const {
    for (std::size_t i = 0; i < last_.size(); ++i) {
      std::uint64_t a, b;
      std::memcpy(&a, &last_[i], sizeof a);
      std::memcpy(&b, &pairs[i], sizeof b);
      if (a != b) return false;
    }
    return true;
  }

  const std::vector<OptionField<Options>>& fields_;
  std::vector<double> last_;
  bool valid_ = false;
};

/// Writes the table as JSON for JavaScript: [{name, formerName?, kind, enum?, excluded?, lowest?,
/// highest?, default}] with the default as JavaScript sees it (enum name, boolean, number, or the
/// string "Infinity").
template <class Options>
void describeOptions(JsonWriter& out, const std::vector<OptionField<Options>>& fields);

}  // namespace articulate::wasm

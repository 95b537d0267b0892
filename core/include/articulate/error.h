#pragma once
/// \file
/// The one exception type Articulate throws for bad input.

#include <stdexcept>
#include <string>

namespace articulate {

/// Thrown for every invalid input: the message names the offending field (for example
/// `joints[2].dofs[0].lower`) and says what is wrong with it. Functions that throw it leave their
/// arguments and the objects they were called on unchanged.
class Error : public std::invalid_argument {
 public:
  /// \param field Path of the offending field, such as `targets[1].weight`.
  /// \param problem What is wrong, such as `must be finite (got nan)`.
  Error(std::string field, const std::string& problem)
      : std::invalid_argument(field + ": " + problem), field_(std::move(field)) {}

  /// Path of the offending field, without the problem text.
  const std::string& field() const noexcept { return field_; }

 private:
  std::string field_;
};

}  // namespace articulate

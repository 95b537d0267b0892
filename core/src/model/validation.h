#pragma once
// Shared checks that throw articulate::Error with a field path and the offending value.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "articulate/error.h"

namespace articulate::detail {

std::string formatNumber(double value);

// Field names are taken as `const char*`, std::string or FieldRef and turned into strings only when
// an error is thrown, so validating a solve's input allocates nothing.

/// A field path `base + member` (such as "joints[2]" + ".mass"), concatenated only when an error names it.
struct FieldRef {
  const std::string& base;
  const char* member;
  std::string str() const { return base + member; }
};

/// Throws Error(field, problem). Out of line and cold, so that a throw site is one call instead of
/// allocating, constructing and throwing the exception inline.
[[noreturn, gnu::cold, gnu::noinline]] void throwError(const char* field, const std::string& problem);
[[noreturn, gnu::cold, gnu::noinline]] void throwError(std::string field, const std::string& problem);
[[noreturn, gnu::cold, gnu::noinline]] void throwError(const FieldRef& field, const std::string& problem);

/// The throwing halves of the checks below: out of line and cold, so that every inlined check keeps
/// only its test and a call, not the message's string building and the exception's construction.
/// Each throws Error(field, problem + formatNumber(value) + ")"), or with `[index]` appended to field.
[[noreturn, gnu::cold, gnu::noinline]] void throwValueError(const char* field, const char* problem,
                                                            double value);
[[noreturn, gnu::cold, gnu::noinline]] void throwValueError(const std::string& field, const char* problem,
                                                            double value);
[[noreturn, gnu::cold, gnu::noinline]] void throwValueError(const FieldRef& field, const char* problem,
                                                            double value);
[[noreturn, gnu::cold, gnu::noinline]] void throwEntryError(const char* field, Eigen::Index index,
                                                            double value);
[[noreturn, gnu::cold, gnu::noinline]] void throwEntryError(const std::string& field, Eigen::Index index,
                                                            double value);
[[noreturn, gnu::cold, gnu::noinline]] void throwEntryError(const FieldRef& field, Eigen::Index index,
                                                            double value);

inline constexpr const char* kNotFinite = "must be finite (got ";

template <typename Field>
void requireFinite(double value, const Field& field) {
  if (!std::isfinite(value)) throwValueError(field, kNotFinite, value);
}

template <typename Field>
void requirePositive(double value, const Field& field) {
  requireFinite(value, field);
  if (!(value > 0.0)) throwValueError(field, "must be positive (got ", value);
}

template <typename Field>
void requireNonNegative(double value, const Field& field) {
  requireFinite(value, field);
  if (value < 0.0) throwValueError(field, "must not be negative (got ", value);
}

template <typename Derived, typename Field>
void requireFinite(const Eigen::MatrixBase<Derived>& values, const Field& field) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values.derived().data()[i])) throwEntryError(field, i, values.derived().data()[i]);
  }
}

void requireUnitQuaternion(const Eigen::Quaterniond& q, const std::string& field);
void requireUnitQuaternion(const Eigen::Quaterniond& q, const FieldRef& field);

// options.maxIterations within [1, limits::kMaxIterations], and within limits::kMaxHistoryLength
// and limits::kMaxHistoryValues (for n parameters) when history is recorded.
void checkIterationLimit(int maxIterations, bool recordHistory, int n);

// At most `limit` (a limits.h bound named `limitName`) of `what` in `field`: otherwise an Error
// "field: has <count> <what>, more than the <limit> allowed (articulate::limits::<limitName>)".
void checkCount(size_t count, long long limit, const char* field, const char* what, const char* limitName);

// options.maxSeconds > 0 (infinity for no budget).
void checkTimeBudget(double maxSeconds);

// A least-squares problem of m residuals and n parameters within limits.h (the field names are
// those of the caller's API).
void checkProblemSize(int m, int n, const char* residualField, const char* parameterField);
void requireUnitVector(const Eigen::Vector3d& v, const std::string& field);
void requireUnitVector(const Eigen::Vector3d& v, const FieldRef& field);

/// Path helper: indexed("joints", 3) == "joints[3]".
inline std::string indexed(const std::string& base, size_t index) {
  return base + "[" + std::to_string(index) + "]";
}

}  // namespace articulate::detail

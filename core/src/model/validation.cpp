#include "model/validation.h"

#include <cstdio>
#include <utility>

#include "articulate/limits.h"

namespace articulate::detail {

std::string formatNumber(double value) {
  // snprintf rather than a stringstream: the same digits without pulling iostreams into the WASM build.
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void throwError(const char* field, const std::string& problem) { throw Error(field, problem); }

void throwError(std::string field, const std::string& problem) { throw Error(std::move(field), problem); }

void throwError(const FieldRef& field, const std::string& problem) { throwError(field.str(), problem); }

void throwValueError(const char* field, const char* problem, double value) {
  throwError(field, problem + formatNumber(value) + ")");
}

void throwValueError(const std::string& field, const char* problem, double value) {
  throwError(field, problem + formatNumber(value) + ")");
}

void throwValueError(const FieldRef& field, const char* problem, double value) {
  throwValueError(field.str(), problem, value);
}

void throwEntryError(const FieldRef& field, Eigen::Index index, double value) {
  throwEntryError(field.str(), index, value);
}

void throwEntryError(const char* field, Eigen::Index index, double value) {
  throwValueError(indexed(field, static_cast<size_t>(index)), kNotFinite, value);
}

void throwEntryError(const std::string& field, Eigen::Index index, double value) {
  throwValueError(indexed(field, static_cast<size_t>(index)), kNotFinite, value);
}

namespace {

template <typename Field>
void unitQuaternion(const Eigen::Quaterniond& q, const Field& field) {
  requireFinite(q.coeffs(), field);
  if (std::abs(q.squaredNorm() - 1.0) > 1e-9)
    throwValueError(field, "must be a unit quaternion (norm ", q.norm());
}

template <typename Field>
void unitVector(const Eigen::Vector3d& v, const Field& field) {
  requireFinite(v, field);
  if (std::abs(v.squaredNorm() - 1.0) > 1e-9)
    throwValueError(field, "must be a unit vector (norm ", v.norm());
}

}  // namespace

void requireUnitQuaternion(const Eigen::Quaterniond& q, const std::string& field) {
  unitQuaternion(q, field);
}
void requireUnitQuaternion(const Eigen::Quaterniond& q, const FieldRef& field) { unitQuaternion(q, field); }
void requireUnitVector(const Eigen::Vector3d& v, const std::string& field) { unitVector(v, field); }
void requireUnitVector(const Eigen::Vector3d& v, const FieldRef& field) { unitVector(v, field); }

namespace {

/// "must be at most <limit><condition> (got <value>; articulate::limits::<limitName>)".
std::string atMost(long long limit, const std::string& condition, long long value, const char* limitName) {
  return "must be at most " + std::to_string(limit) + condition + " (got " + std::to_string(value) +
         "; articulate::limits::" + limitName + ")";
}

/// The first of checkIterationLimit()'s bounds that maxIterations breaks, as an Error.
[[noreturn, gnu::cold, gnu::noinline]] void throwIterationLimit(int maxIterations, bool recordHistory,
                                                                int n) {
  const char* field = "options.maxIterations";
  if (maxIterations < 1) throwError(field, "must be at least 1 (got " + std::to_string(maxIterations) + ")");
  if (maxIterations > limits::kMaxIterations)
    throwError(field, atMost(limits::kMaxIterations, "", maxIterations, "kMaxIterations"));
  if (recordHistory && maxIterations > limits::kMaxHistoryLength)
    throwError(field, atMost(limits::kMaxHistoryLength, " when history is recorded", maxIterations,
                             "kMaxHistoryLength"));
  throwError(field, atMost(limits::kMaxHistoryValues / n,
                           " for " + std::to_string(n) + " parameters when history is recorded",
                           maxIterations, "kMaxHistoryValues"));
}

/// The first of checkProblemSize()'s bounds that m residuals and n parameters break, as an Error.
[[noreturn, gnu::cold, gnu::noinline]] void throwProblemSize(int m, int n, const char* residualField,
                                                             const char* parameterField) {
  if (m <= 0) throwError(residualField, "must be positive (got " + std::to_string(m) + ")");
  if (n <= 0) throwError(parameterField, "must be positive (got " + std::to_string(n) + ")");
  if (m > limits::kMaxResiduals)
    throwError(residualField, atMost(limits::kMaxResiduals, "", m, "kMaxResiduals"));
  if (n > limits::kMaxParameters)
    throwError(parameterField, atMost(limits::kMaxParameters, "", n, "kMaxParameters"));
  throwError(residualField, std::to_string(m) + " residuals x " + std::to_string(n) +
                                " parameters is more than the " +
                                std::to_string(limits::kMaxJacobianEntries) +
                                " Jacobian entries allowed (articulate::limits::kMaxJacobianEntries)");
}

[[noreturn, gnu::cold, gnu::noinline]] void throwCount(size_t count, long long limit, const char* field,
                                                       const char* what, const char* limitName) {
  throwError(field, "has " + std::to_string(count) + " " + what + ", more than the " + std::to_string(limit) +
                        " allowed (articulate::limits::" + limitName + ")");
}

[[noreturn, gnu::cold, gnu::noinline]] void throwTimeBudget(double maxSeconds) {
  throwError("options.maxSeconds",
             "must be positive (got " + formatNumber(maxSeconds) + "; infinity means no limit)");
}

}  // namespace

void checkIterationLimit(int maxIterations, bool recordHistory, int n) {
  const bool historyTooLong =
      recordHistory && (maxIterations > limits::kMaxHistoryLength ||
                        static_cast<long long>(maxIterations) * n > limits::kMaxHistoryValues);
  if (maxIterations < 1 || maxIterations > limits::kMaxIterations || historyTooLong)
    throwIterationLimit(maxIterations, recordHistory, n);
}

void checkCount(size_t count, long long limit, const char* field, const char* what, const char* limitName) {
  if (static_cast<long long>(count) > limit) throwCount(count, limit, field, what, limitName);
}

void checkTimeBudget(double maxSeconds) {
  if (!(maxSeconds > 0.0)) throwTimeBudget(maxSeconds);
}

void checkProblemSize(int m, int n, const char* residualField, const char* parameterField) {
  if (m <= 0 || n <= 0 || m > limits::kMaxResiduals || n > limits::kMaxParameters ||
      static_cast<long long>(m) * n > limits::kMaxJacobianEntries)
    throwProblemSize(m, n, residualField, parameterField);
}

}  // namespace articulate::detail

// Generic least squares for JavaScript: leastSquares() with a JavaScript residual function.

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <optional>
#include <string>

#include "articulate/error.h"
#include "articulate/least_squares.h"
#include "exchange.h"
#include "history_wire.h"
#include "js_error.h"
#include "wire.h"

namespace articulate::wasm {
namespace {

// Return codes of the JavaScript trampoline.
enum CallbackResult : int { kCallbackOk = 0, kCallbackRejected = 1, kCallbackThrew = 2 };

// Calls `trampoline(kind, xAddress, outAddress)`: kind 0 asks for m residuals, kind 1 for the
// m x n Jacobian (column-major), both written straight into the solver's Eigen storage.
bool callTrampoline(const emscripten::val& trampoline, int kind, const Eigen::VectorXd& x, double* out) {
  const int code =
      trampoline.call<int>("call", emscripten::val::undefined(), kind, addressOf(x.data()), addressOf(out));
  if (code == kCallbackThrew) throw CallbackFailed();
  return code == kCallbackOk;
}

// Input: a wire::LeastSquaresRequest. `m` residuals, `n` parameters; `hasJacobian` when the
// JavaScript side supplies a Jacobian function. Output: a wire::LeastSquaresResult.
Address leastSquares(const emscripten::val& trampoline, int m, int n, bool hasJacobian) {
  return guard([&] {
    using namespace wire;
    if (n < 1) throw Error("x0", "must have at least one entry");
    if (m < 1) throw Error("residuals", "the residual function must return at least one number");
    const double* in = input();
    const bool hasBounds = in[kLsHasBounds] != 0.0;
    const auto size = static_cast<std::size_t>(n);
    if (kLsRequestSize + size * (hasBounds ? 3 : 1) > inputCapacity())
      throw Error("x0", "request larger than the input buffer");

    SolverOptions options;
    const auto method = static_cast<int>(in[kLsMethod]), stop = static_cast<int>(in[kLsStopRule]),
               jacobian = static_cast<int>(in[kLsJacobian]);
    if (method < 0 || method > 2) throw Error("options.method", "invalid value");
    if (stop < 0 || stop > 2) throw Error("options.stop", "invalid value");
    if (jacobian < 0 || jacobian > 3) throw Error("options.jacobian", "invalid value");
    options.method = static_cast<Method>(method);
    options.stopRule = static_cast<StopRule>(stop);
    options.jacobian = static_cast<JacobianMode>(jacobian);
    options.maxIterations = static_cast<int>(in[kLsMaxIterations]);
    options.stepSize = in[kLsStepSize];
    options.lineSearch = in[kLsLineSearch] != 0.0;
    options.stepTolerance = in[kLsStepTolerance];
    options.residualTolerance = in[kLsResidualTolerance];
    options.gradientTolerance = in[kLsGradientTolerance];
    options.recordHistory = in[kLsHistory] != 0.0;
    options.finiteDifferenceStep = in[kLsFiniteDifferenceStep];
    options.initialDampingScale = in[kLsInitialDamping];
    options.maxSeconds = in[kLsMaxSeconds];
    const auto count = static_cast<Eigen::Index>(n);
    Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(in + kLsRequestSize, count);
    if (hasBounds) {
      options.lowerBounds = Eigen::Map<const Eigen::VectorXd>(in + kLsRequestSize + n, count);
      options.upperBounds = Eigen::Map<const Eigen::VectorXd>(in + kLsRequestSize + 2 * n, count);
    }

    FunctionProblem::Jacobian jacobianFunction;
    if (hasJacobian)
      jacobianFunction = [&trampoline](const Eigen::VectorXd& at, Eigen::MatrixXd& j) {
        return callTrampoline(trampoline, 1, at, j.data());
      };
    std::optional<FunctionProblem> problem;
    try {
      problem.emplace(
          m, n,
          [&trampoline](const Eigen::VectorXd& at, Eigen::VectorXd& r) {
            return callTrampoline(trampoline, 0, at, r.data());
          },
          jacobianFunction);
    } catch (const Error& error) {
      // Size limits: the core names the sizes; in JavaScript they are x0 and the residual vector.
      const std::string what = error.what();
      throw Error(error.field() == "parameterCount" ? "x0" : "residuals",
                  what.substr(error.field().size() + 2));
    }
    LeastSquaresSolver solver;
    const SolverSummary s = solver.solve(*problem, x, options);

    const std::size_t historyCount = s.history.size();
    double* out = output(kLsResultSize + size + historyCount * (kHistoryRecordSize + size));
    writeSummary(s, out);
    double* p = out + kLsResultSize;
    for (Eigen::Index i = 0; i < count; ++i) *p++ = x[i];
    p = writeHistory(s.history, p);
    return outputAddress();
  });
}

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_least_squares) {
  emscripten::function("leastSquares", &articulate::wasm::leastSquares);
}

// Closed-form IK for JavaScript: twoLinkIK().

#include <emscripten/bind.h>

#include "articulate/analytic_ik.h"
#include "exchange.h"
#include "js_error.h"

namespace articulate::wasm {
namespace {

// Output: case (TwoLinkCase value), solution count, two solutions (theta1, theta2), closest
// (theta1, theta2), closest tip (x, y), distance: 11 values.
Address twoLinkIK(double l1, double l2, double x, double y) {
  return guard([&] {
    const TwoLinkResult r = solveTwoLink(l1, l2, x, y);
    double* out = output(11);
    out[0] = static_cast<double>(r.kind);
    out[1] = static_cast<double>(r.solutionCount);
    for (std::size_t i = 0; i < 2; ++i) {
      out[2 + 2 * i] = r.solutions[i].theta1;
      out[3 + 2 * i] = r.solutions[i].theta2;
    }
    out[6] = r.closest.theta1;
    out[7] = r.closest.theta2;
    out[8] = r.closestTip.x();
    out[9] = r.closestTip.y();
    out[10] = r.distance;
    return outputAddress();
  });
}

}  // namespace
}  // namespace articulate::wasm

EMSCRIPTEN_BINDINGS(articulate_analytic) { emscripten::function("twoLinkIK", &articulate::wasm::twoLinkIK); }

#pragma once
/// SolveReport: what every recto_param solver returns next to its values.
namespace recto::param {

/// Residual, iteration count and wall time of one solve.
struct SolveReport {
  /// Solver-specific residual: relative ‖Ax − b‖ / ‖b‖ of the final linear system for linear
  /// solvers, the final relative energy decrease for iterative ones (0 when exact).
  double residual = 0.0;
  int iterations = 0;     ///< outer iterations (1 for a direct solve)
  double seconds = 0.0;   ///< wall time of the solve, excluding argument checks
};

}  // namespace recto::param

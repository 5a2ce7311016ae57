#pragma once
/// FactorOrdering: how a solver's sparse Cholesky factorization orders its unknowns.
namespace recto::param {

/// Measured on a 47k-face direction field here: nested dissection (METIS) takes about seven
/// times AMD's analysis and saves a third of each numeric factorization, so it pays for a
/// solver refactorized on every edit, and not for a one-shot solve.
enum class FactorOrdering {
  MinimumDegree,     ///< approximate minimum degree (AMD): the cheapest analysis
  NestedDissection,  ///< METIS: less fill, for systems refactorized many times
};

}  // namespace recto::param

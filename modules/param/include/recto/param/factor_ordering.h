#pragma once
/// FactorOrdering: how a solver's sparse Cholesky factorization orders its unknowns.
namespace recto::param {

/// Measured on a 47k-face direction field here: nested dissection (METIS) takes about seven
/// times AMD's analysis and saves a third of each numeric factorization, so it pays for a
/// solver refactorized on every edit, and not for a one-shot solve. Systems of 12k unknowns and
/// more are split in two domains first (one level of nested dissection, each domain ordered by
/// constrained AMD), whichever ordering is asked for; the ordering then applies below that size.
enum class FactorOrdering {
  MinimumDegree,     ///< approximate minimum degree (AMD): the cheapest analysis
  NestedDissection,  ///< METIS: less fill, for systems refactorized many times
};

}  // namespace recto::param

#pragma once
/// Vectorisable kernel of the lubricant coefficients (rho, d rho/dP, eps = rho H^3/(eta lambda)) on all
/// nodes. Compiled in its own translation unit with -ffast-math so that exp/log map to the SIMD math
/// library; inputs are finite by contract (P, H of the iterate), and the caller checks the iterate.

#include "common/lubricant.hpp"

namespace ehl {

/// rho[k], drho[k], mob[k] = rho/(eta lambda) and eps[k] = mob max(H, 0)^3 for k < n from P, H (eta = exp(ln
/// eta), underflow to 0 instead of overflow of eta).
void lubricant_coefficients(const common::ScaledLubricant& lub, double inv_lambda, const double* P,
                            const double* H, double* rho, double* drho, double* mob, double* eps, int n);

} // namespace ehl

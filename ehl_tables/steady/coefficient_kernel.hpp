#pragma once
/// Vectorisable kernel of the lubricant coefficients (rho, d rho/dP, eps = rho H^3/(eta lambda)) on all
/// nodes. Compiled in its own translation unit with -ffast-math so that exp/log map to the SIMD math
/// library; inputs are finite by contract (P, H of the iterate), and the caller checks the iterate.

#include "common/physics/lubricant.hpp"

namespace ehl {

/// rho[k], drho[k] and the mobility mob[k] = rho/(eta lambda) for k < n from P (eta = exp(ln eta), underflow
/// to 0 instead of overflow of eta; eps = mob max(H, 0)^3 is formed by update_eps, discretization.hpp).
void lubricant_coefficients(const common::ScaledLubricant& lub, double inv_lambda, const double* P,
                            double* rho, double* drho, double* mob, int n);

} // namespace ehl

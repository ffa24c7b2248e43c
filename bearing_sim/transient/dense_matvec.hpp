#pragma once
/// Dense matrix-vector product y = A x for the Newmark corrections.
///
/// The ~120-DOF bearing's effective-matrix inverse is applied once per time step; Eigen's product is built
/// for the portable SSE2 baseline. This kernel has an AVX2 + FMA clone chosen at run time (GCC
/// target_clones), which changes results at rounding level only.

namespace bearing {

/// y = A x, A column-major n x n with leading dimension n; x and y of size n, not aliased.
void dense_matvec(int n, const double* A, const double* x, double* y);

} // namespace bearing

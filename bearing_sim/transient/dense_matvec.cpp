#include "bearing_sim/transient/dense_matvec.hpp"

#include "common/core/cpu_dispatch.hpp"

namespace bearing {

EHLB_CLONES_X86_64_V3 void dense_matvec(int n, const double* A, const double* x, double* y) {
    for (int i = 0; i < n; ++i)
        y[i] = 0.0;
    int j = 0;
    // four columns per pass: y is loaded and stored once per four columns
    for (; j + 4 <= n; j += 4) {
        const double* c0 = A + static_cast<long>(j) * n;
        const double* c1 = c0 + n;
        const double* c2 = c1 + n;
        const double* c3 = c2 + n;
        const double x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
        for (int i = 0; i < n; ++i)
            y[i] += c0[i] * x0 + c1[i] * x1 + c2[i] * x2 + c3[i] * x3;
    }
    for (; j < n; ++j) {
        const double* c = A + static_cast<long>(j) * n;
        const double xj = x[j];
        for (int i = 0; i < n; ++i)
            y[i] += c[i] * xj;
    }
}

} // namespace bearing

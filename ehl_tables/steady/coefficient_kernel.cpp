#include "ehl_tables/steady/coefficient_kernel.hpp"

#include "common/core/cpu_dispatch.hpp"

#include <cmath>

namespace ehl {

EHLB_CLONES_AVX2 void lubricant_coefficients(const common::ScaledLubricant& lub, double inv_lambda,
                                             const double* P, double* rho, double* drho, double* mob, int n) {
    const bool roelands = lub.viscosity == common::ViscosityModel::roelands;
    const bool dh = lub.density == common::DensityModel::dowson_higginson;
    const double ab = lub.alpha_bar;
    const double beta = lub.alpha_bar * lub.p0 / (lub.p_h * lub.z); // alpha p0/z
    const double scale = lub.p_h / lub.p0;
    const double z = lub.z;
    const double c1 = common::dowson_higginson_p1, cc = common::dowson_higginson_c, ph = lub.p_h;
#pragma omp simd
    for (int k = 0; k < n; ++k) {
        const double p = P[k] > 0.0 ? P[k] : 0.0;
        const double pd = p * ph;
        const double den = c1 + pd;
        const double r = dh ? (c1 + cc * pd) / den : 1.0;
        const double dr = dh ? ph * (cc - 1.0) * c1 / (den * den) : 0.0;
        const double le = roelands ? beta * (std::exp(z * std::log(1.0 + p * scale)) - 1.0) : ab * p;
        const double mb = le < 200.0 ? r * std::exp(-(le < 700.0 ? le : 700.0)) * inv_lambda : 0.0;
        rho[k] = r;
        drho[k] = dr;
        mob[k] = mb;
    }
}

} // namespace ehl

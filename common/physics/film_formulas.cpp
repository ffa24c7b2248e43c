#include "common/physics/film_formulas.hpp"

#include "common/core/error.hpp"

#include <cmath>

namespace common {

double nijenbanning_central_film(double M, double L, double D) {
    require_positive("M", M);
    require_positive("L", L);
    require_range("D", D, 1e-6, 1.0);
    const double c1 = 1.0 + 0.006 * std::log(D) + 0.63 * std::pow(D, 4.0 / 7.0);
    const double H_RI = 145.0 * std::pow(1.0 + 0.796 * std::pow(D, 14.0 / 15.0), -15.0 / 7.0) / D / (M * M);
    const double H_EI =
        3.18 * std::pow(c1, -14.0 / 25.0) * std::pow(D, -1.0 / 15.0) * std::pow(M, -2.0 / 15.0);
    const double H_RP = 1.29 * std::pow(1.0 + 0.691 * D, -2.0 / 3.0) * std::pow(L, 2.0 / 3.0);
    const double H_EP = 1.48 * std::pow(c1, -7.0 / 20.0) * std::pow(D, -1.0 / 24.0) *
                        std::pow(M, -1.0 / 12.0) * std::pow(L, 0.75);
    const double H00 = 1.8 / D;
    const double s = 1.5 * (1.0 + std::exp(-1.2 * H_EI / H_RI));
    const double inner =
        std::pow(H_RI, 1.5) + std::pow(std::pow(H_EI, -4.0) + std::pow(H00, -4.0), -3.0 / 8.0);
    const double outer = std::pow(std::pow(H_RP, -8.0) + std::pow(H_EP, -8.0), -s / 8.0);
    return std::pow(std::pow(inner, 2.0 * s / 3.0) + outer, 1.0 / s);
}

HamrockDowsonFilm hamrock_dowson_film(double load, double e_prime, double Rx, double kappa, double eta0,
                                      double alpha, double u_s) {
    require_positive("load", load, "N");
    require_positive("E'", e_prime, "Pa");
    require_positive("Rx", Rx, "m");
    require_range("kappa", kappa, 1e-3, 1.0);
    require_positive("eta0", eta0, "Pa s");
    require_positive("alpha", alpha, "1/Pa");
    require_positive("u_s", u_s, "m/s");
    const double k = 1.0 / kappa;
    const double U = eta0 * 0.5 * u_s / (e_prime * Rx);
    const double G = alpha * e_prime;
    const double W = load / (e_prime * Rx * Rx);
    const double hc = Rx * 2.69 * std::pow(U, 0.67) * std::pow(G, 0.53) * std::pow(W, -0.067) *
                      (1.0 - 0.61 * std::exp(-0.73 * k));
    const double hmin =
        Rx * 3.63 * std::pow(U, 0.68) * std::pow(G, 0.49) * std::pow(W, -0.073) * (1.0 - std::exp(-0.68 * k));
    return {hc, hmin};
}

} // namespace common

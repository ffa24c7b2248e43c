#include "common/physics/moes.hpp"

#include "common/core/error.hpp"
#include "common/physics/elliptic.hpp"

#include <cmath>
#include <numbers>

namespace common {

namespace {
constexpr double pi = std::numbers::pi;
}

MoesParameters moes_parameters(double load, double e_prime, double Rx, double eta0, double alpha,
                               double u_s) {
    require_non_negative("load", load, "N");
    require_positive("E'", e_prime, "Pa");
    require_positive("Rx", Rx, "m");
    require_positive("eta0", eta0, "Pa s");
    require_non_negative("alpha", alpha, "1/Pa");
    require_positive("u_s", u_s, "m/s");
    const double U = eta0 * u_s / (e_prime * Rx);
    return {load / (e_prime * Rx * Rx) * std::pow(U, -0.75), alpha * e_prime * std::pow(U, 0.25)};
}

double load_from_moes_M(double M, double e_prime, double Rx, double eta0, double u_s) {
    require_non_negative("M", M);
    require_positive("E'", e_prime, "Pa");
    require_positive("Rx", Rx, "m");
    require_positive("eta0", eta0, "Pa s");
    require_positive("u_s", u_s, "m/s");
    const double U = eta0 * u_s / (e_prime * Rx);
    return M * e_prime * Rx * Rx * std::pow(U, 0.75);
}

double sum_velocity_from_moes_L(double L, double e_prime, double Rx, double eta0, double alpha) {
    require_positive("L", L);
    require_positive("E'", e_prime, "Pa");
    require_positive("Rx", Rx, "m");
    require_positive("eta0", eta0, "Pa s");
    require_positive("alpha", alpha, "1/Pa");
    const double U = std::pow(L / (alpha * e_prime), 4.0);
    return U * e_prime * Rx / eta0;
}

double alpha_bar(double M, double L, double kappa) {
    require_positive("M", M);
    require_non_negative("L", L);
    const auto [K, E] = elliptic_ke(kappa);
    const double D = radii_ratio_from_ellipticity(kappa);
    return L / pi * std::cbrt(1.5 * M) * std::cbrt(pi * pi * (1.0 + D) * (1.0 + D) * kappa / (16.0 * E * E));
}

double lambda_parameter(double M, double kappa) {
    require_positive("M", M);
    const auto [K, E] = elliptic_ke(kappa);
    const double D = radii_ratio_from_ellipticity(kappa);
    const double k4 = kappa * kappa * kappa * kappa;
    return std::cbrt(128.0 * pi * pi * pi / (3.0 * M * M * M * M)) *
           std::cbrt(16.0 * pi * std::pow(E, 5) / (k4 * std::pow(K, 6) * std::pow(1.0 + D, 5)));
}

double lambda_parameter(const HertzGeometry& g, const HertzContact& c, double eta0, double u_s) {
    require_positive("eta0", eta0, "Pa s");
    require_positive("u_s", u_s, "m/s");
    require_positive("load", c.load, "N");
    const double EK = g.E / g.K;
    return 6.0 * u_s * eta0 * 4.0 * g.R * g.R / (c.a * c.a * c.a * c.p_h) * EK * EK;
}

double omega_parameter(const HertzGeometry& g, double load, double mass, double u_s) {
    require_positive("load", load, "N");
    require_positive("mass", mass, "kg");
    require_positive("u_s", u_s, "m/s");
    return std::sqrt(8.0 * load * g.R * g.E / (mass * u_s * u_s * g.K));
}

double damping_dimensionless(const HertzGeometry& g, double load, double u_s, double c) {
    require_positive("load", load, "N");
    require_positive("u_s", u_s, "m/s");
    require_finite("damping c", c, "N s/m");
    const double a = hertz_semi_axis_a(g, load);
    return c * a * u_s * g.K / (4.0 * load * g.R * g.E);
}

double damping_dimensional(const HertzGeometry& g, double load, double u_s, double C) {
    require_positive("load", load, "N");
    require_positive("u_s", u_s, "m/s");
    require_finite("damping C", C);
    const double a = hertz_semi_axis_a(g, load);
    return C * 4.0 * load * g.R * g.E / (a * u_s * g.K);
}

double moes_to_hertz_film_factor(double M, double kappa) {
    require_positive("M", M);
    const auto [K, E] = elliptic_ke(kappa);
    const double D = radii_ratio_from_ellipticity(kappa);
    return 2.0 / (1.0 + D) * (E / K) * std::pow(pi * (1.0 + D) / (6.0 * kappa * E * M), 2.0 / 3.0);
}

} // namespace common

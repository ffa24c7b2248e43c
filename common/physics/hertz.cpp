#include "common/physics/hertz.hpp"

#include "common/core/error.hpp"
#include "common/physics/elliptic.hpp"

#include <cmath>
#include <numbers>

namespace common {

double reduced_modulus(double E1, double nu1, double E2, double nu2) {
    require_positive("E1", E1, "Pa");
    require_positive("E2", E2, "Pa");
    require_range("nu1", nu1, -1.0, 0.5);
    require_range("nu2", nu2, -1.0, 0.5);
    return 2.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

HertzGeometry hertz_geometry(double Rx, double Ry, double e_prime) {
    require_positive("Rx", Rx, "m");
    require_positive("Ry", Ry, "m");
    require_positive("E'", e_prime, "Pa");
    if (Rx > Ry)
        throw Error("Rx = " + format_value(Rx) + " m must not exceed Ry = " + format_value(Ry) +
                    " m (x is the rolling direction, kappa = a/b <= 1)");
    HertzGeometry g{};
    g.Rx = Rx;
    g.Ry = Ry;
    g.D = Rx / Ry;
    if (g.D < 1e-12)
        throw Error("Rx/Ry = " + format_value(g.D) + " is out of range [1e-12, 1] (contact too elongated)");
    g.R = 1.0 / (1.0 / Rx + 1.0 / Ry);
    g.kappa = ellipticity_from_radii_ratio(g.D);
    const auto ke = elliptic_ke(g.kappa);
    g.K = ke.K;
    g.E = ke.E;
    g.e_prime = e_prime;
    // c^3 = 9 f^2 4 kappa^2 K^3 / (8 E'^2 R pi^2 E)  (eq 7, corrected) => f = k_hertz c^1.5
    const double c3_per_f2 = 9.0 * 4.0 * g.kappa * g.kappa * g.K * g.K * g.K /
                             (8.0 * e_prime * e_prime * g.R * std::numbers::pi * std::numbers::pi * g.E);
    g.k_hertz = 1.0 / std::sqrt(c3_per_f2);
    return g;
}

double hertz_semi_axis_a(const HertzGeometry& g, double load) {
    require_non_negative("load", load, "N");
    return std::cbrt(3.0 * load * g.R / g.e_prime * 2.0 * g.kappa * g.E / std::numbers::pi);
}

HertzContact hertz_contact(const HertzGeometry& g, double load) {
    require_non_negative("load", load, "N");
    HertzContact c{};
    c.load = load;
    if (load == 0.0) return c;
    c.a = hertz_semi_axis_a(g, load);
    c.b = c.a / g.kappa;
    c.p_h = 3.0 * load / (2.0 * std::numbers::pi * c.a * c.b);
    c.approach = c.a * c.a * g.K / (2.0 * g.R * g.E);
    c.stiffness = 1.5 * load / c.approach;
    return c;
}

double hertz_load_from_approach(const HertzGeometry& g, double delta) {
    require_finite("approach", delta, "m");
    return delta > 0.0 ? g.k_hertz * delta * std::sqrt(delta) : 0.0;
}

double hertz_approach_from_load(const HertzGeometry& g, double load) {
    require_non_negative("load", load, "N");
    return std::cbrt((load / g.k_hertz) * (load / g.k_hertz));
}

} // namespace common

#include "common/physics/lubricant.hpp"

#include "common/core/error.hpp"

namespace common {

ViscosityModel parse_viscosity_model(std::string_view text, std::string_view key) {
    if (text == "roelands") return ViscosityModel::roelands;
    if (text == "barus") return ViscosityModel::barus;
    throw Error(std::string(key) + " = \"" + std::string(text) + "\" is not one of: roelands, barus");
}

DensityModel parse_density_model(std::string_view text, std::string_view key) {
    if (text == "dowson-higginson") return DensityModel::dowson_higginson;
    if (text == "incompressible") return DensityModel::incompressible;
    throw Error(std::string(key) + " = \"" + std::string(text) +
                "\" is not one of: dowson-higginson, incompressible");
}

std::string to_string(ViscosityModel m) {
    return m == ViscosityModel::roelands ? "roelands" : "barus";
}

std::string to_string(DensityModel m) {
    return m == DensityModel::dowson_higginson ? "dowson-higginson" : "incompressible";
}

void validate(const Lubricant& lub) {
    require_positive("eta0", lub.eta0, "Pa s");
    require_non_negative("alpha", lub.alpha, "1/Pa");
    require_range("z", lub.z, 1e-3, 2.0);
    require_positive("p0", lub.p0, "Pa");
}

double viscosity_ratio(const Lubricant& lub, double p) {
    require_finite("pressure", p, "Pa");
    return scale(lub, 1.0).eta(p);
}

double density_ratio(const Lubricant& lub, double p) {
    require_finite("pressure", p, "Pa");
    return scale(lub, 1.0).rho(p);
}

ScaledLubricant scale(const Lubricant& lub, double p_h) {
    validate(lub);
    require_positive("p_h", p_h, "Pa");
    ScaledLubricant s;
    s.viscosity = lub.viscosity;
    s.density = lub.density;
    s.alpha_bar = lub.alpha * p_h;
    s.p_h = p_h;
    s.z = lub.z;
    s.p0 = lub.p0;
    return s;
}

ScaledLubricant scale_with_closure(ViscosityModel v, DensityModel d, double alpha_bar, double alpha_ref,
                                   double z, double p0) {
    require_non_negative("alpha_bar", alpha_bar);
    require_positive("alpha_ref", alpha_ref, "1/Pa");
    Lubricant lub{1.0, alpha_ref, v, d, z, p0};
    return scale(lub, alpha_bar > 0.0 ? alpha_bar / alpha_ref : 1.0);
}

} // namespace common

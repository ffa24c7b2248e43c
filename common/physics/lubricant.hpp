#pragma once
/// Pressure-viscosity and pressure-density laws of the lubricant (section 3 of the paper;
/// docs/physics_conventions.md, Conventions), in dimensional form and in the Hertzian-scaled form used by the
/// EHL solver (P = p/p_h).

#include <string>
#include <string_view>

namespace common {

/// Viscosity-pressure relation.
enum class ViscosityModel {
    roelands, ///< ln(eta/eta0) = (alpha p0/z) ((1 + p/p0)^z - 1)  (Roelands [8], ln eta0 + 9.67 = alpha p0/z)
    barus,    ///< eta/eta0 = exp(alpha p)
};

/// Density-pressure relation.
enum class DensityModel {
    dowson_higginson, ///< rho/rho0 = (5.9e8 + 1.34 p)/(5.9e8 + p)  (Dowson-Higginson [9], p in Pa)
    incompressible,   ///< rho/rho0 = 1
};

/// Parses "roelands" | "barus"; throws naming `key` otherwise.
ViscosityModel parse_viscosity_model(std::string_view text, std::string_view key = "viscosity");
/// Parses "dowson-higginson" | "incompressible"; throws naming `key` otherwise.
DensityModel parse_density_model(std::string_view text, std::string_view key = "density");
std::string to_string(ViscosityModel m);
std::string to_string(DensityModel m);

/// Default Roelands pressure-viscosity index z [-].
inline constexpr double roelands_z_default = 0.67;
/// Default Roelands reference pressure p0 [Pa].
inline constexpr double roelands_p0_default = 1.96e8;
/// Dowson-Higginson constant [Pa].
inline constexpr double dowson_higginson_p1 = 5.9e8;
/// Dowson-Higginson compressibility limit factor [-].
inline constexpr double dowson_higginson_c = 1.34;

/// Dimensional lubricant description.
struct Lubricant {
    double eta0;  ///< viscosity at ambient pressure [Pa s]
    double alpha; ///< pressure-viscosity coefficient [1/Pa]
    ViscosityModel viscosity = ViscosityModel::roelands;
    DensityModel density = DensityModel::dowson_higginson;
    double z = roelands_z_default;   ///< Roelands index [-]
    double p0 = roelands_p0_default; ///< Roelands reference pressure [Pa]
};

/// Validates a lubricant (positive eta0, alpha >= 0, z in (0, 2], p0 > 0); throws naming the field.
void validate(const Lubricant& lub);

/// eta/eta0 at gauge pressure p [Pa] (p < 0 is treated as 0: cavitated lubricant).
double viscosity_ratio(const Lubricant& lub, double p);
/// rho/rho0 at gauge pressure p [Pa] (p < 0 is treated as 0).
double density_ratio(const Lubricant& lub, double p);

/// The laws in Hertzian scaling, P = p/p_h: eta_bar(P) = eta/eta0, rho_bar(P) = rho/rho0.
/// Small and inline: evaluated at every grid point in the EHL kernels.
struct ScaledLubricant {
    ViscosityModel viscosity = ViscosityModel::roelands;
    DensityModel density = DensityModel::dowson_higginson;
    double alpha_bar = 0.0; ///< alpha p_h [-]
    double p_h = 1.0;       ///< maximum Hertzian pressure [Pa]; needed by Roelands and Dowson-Higginson
    double z = roelands_z_default;
    double p0 = roelands_p0_default; ///< [Pa]

    /// ln(eta_bar) at dimensionless pressure P (P < 0 treated as 0).
    double ln_eta(double P) const;
    /// eta_bar(P).
    double eta(double P) const;
    /// d ln(eta_bar)/dP.
    double dln_eta_dP(double P) const;
    /// rho_bar(P).
    double rho(double P) const;
    /// d rho_bar/dP.
    double drho_dP(double P) const;
};

/// Scaled laws for a lubricant and a Hertzian maximum pressure p_h [Pa].
ScaledLubricant scale(const Lubricant& lub, double p_h);

/// Scaled laws from the dimensionless alpha_bar and the closure alpha_ref [1/Pa] that fixes
/// p_h = alpha_bar/alpha_ref ((M, L, kappa) alone do not close Roelands/Dowson-Higginson).
ScaledLubricant scale_with_closure(ViscosityModel v, DensityModel d, double alpha_bar, double alpha_ref,
                                   double z = roelands_z_default, double p0 = roelands_p0_default);

} // namespace common

#include <cmath>

namespace common {

inline double ScaledLubricant::ln_eta(double P) const {
    const double Pp = P > 0.0 ? P : 0.0;
    if (viscosity == ViscosityModel::barus) return alpha_bar * Pp;
    const double beta = alpha_bar * p0 / (p_h * z); // alpha p0 / z
    return beta * (std::pow(1.0 + Pp * p_h / p0, z) - 1.0);
}

inline double ScaledLubricant::eta(double P) const {
    return std::exp(ln_eta(P));
}

inline double ScaledLubricant::dln_eta_dP(double P) const {
    const double Pp = P > 0.0 ? P : 0.0;
    if (viscosity == ViscosityModel::barus) return alpha_bar;
    return alpha_bar * std::pow(1.0 + Pp * p_h / p0, z - 1.0);
}

inline double ScaledLubricant::rho(double P) const {
    if (density == DensityModel::incompressible) return 1.0;
    const double p = (P > 0.0 ? P : 0.0) * p_h;
    return (dowson_higginson_p1 + dowson_higginson_c * p) / (dowson_higginson_p1 + p);
}

inline double ScaledLubricant::drho_dP(double P) const {
    if (density == DensityModel::incompressible) return 0.0;
    const double p = (P > 0.0 ? P : 0.0) * p_h;
    const double den = dowson_higginson_p1 + p;
    return p_h * (dowson_higginson_c - 1.0) * dowson_higginson_p1 / (den * den);
}

} // namespace common

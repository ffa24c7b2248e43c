#pragma once
/// Contact laws of a ball-raceway contact behind one interface (used by the bearing model):
/// (approach delta [m], approach rate [m/s], sum velocity u_s [m/s]) -> force, stiffness, damping.

#include "common/physics/ehl_fits.hpp"
#include "common/physics/hertz.hpp"
#include "common/physics/lubricant.hpp"

#include <memory>
#include <optional>
#include <string>

namespace common {

/// Flags describing how a response was obtained (bitwise or).
enum ContactFlag : unsigned {
    contact_flag_none = 0,
    contact_flag_M_below_fit = 1u << 0,         ///< M < M_min of the fits: fitted power law continued
    contact_flag_M_above_fit = 1u << 1,         ///< M > M_max of the fits: power-law tail towards Hertz
    contact_flag_damping_noncircular = 1u << 2, ///< damping fit (kappa = 1 only) applied at kappa < 1
    contact_flag_dry_no_speed = 1u << 3,        ///< u_s = 0: the EHL law reduces to dry Hertz
    contact_flag_damping_fallback = 1u << 4,    ///< damping from eq 11: the table has no valid value here
    contact_flag_table_gap = 1u << 5,    ///< a single failed table case was bridged by its neighbours in M
    contact_flag_damping_tail = 1u << 6, ///< table damping: M outside its M range, power-law tail C = r M^s
    contact_flag_damping_gap = 1u << 7,  ///< table damping: a single failed case bridged by its neighbours
    contact_flag_impedance_w_clamped = 1u << 8, ///< impedance: w above the table's last node, its value used
    contact_flag_impedance_static = 1u << 9,    ///< impedance: not tabulated here, the static spring used
    contact_flag_impedance_damping_constant = 1u
                                              << 10, ///< impedance: no C(w) here, the contact's damping used
};

/// One phrase per set bit of a ContactFlag combination, joined by "; " ("" for none).
std::string describe_contact_flags(unsigned flags);

/// Response of a contact at one state.
struct ContactResponse {
    double force = 0.0;     ///< restoring (spring) force f(delta) >= 0 [N]
    double stiffness = 0.0; ///< df/d(delta) [N/m]
    double damping = 0.0;   ///< viscous damping constant c [N s/m]
    double M = 0.0;         ///< Moes load parameter at the solution (0 if not applicable) [-]
    double L = 0.0;         ///< Moes lubricant parameter (0 if not applicable) [-]
    unsigned flags = contact_flag_none;
    /// Total normal force f + c d(delta)/dt [N].
    double total_force(double approach_rate) const { return force + damping * approach_rate; }
};

/// Frequency response of a lubricated contact at its operating state (from a table's impedance section).
struct DynamicResponse {
    double k_ratio = 1.0;               ///< dynamic over static stiffness k(w)/k(0) [-]
    double C = 0.0;                     ///< damping C(w) (eq 8 convention, Hertzian units) [-]; 0 when !has_C
    bool has_C = false;                 ///< C(w) is tabulated at this state
    unsigned flags = contact_flag_none; ///< ContactFlag bits of k(w)/k(0)
    unsigned C_flags = contact_flag_none; ///< ContactFlag bits of C(w) (when has_C)
};

/// A contact law of one contact (geometry and materials fixed at construction).
class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    /// Response at approach delta [m] (positive = compression), approach rate [m/s] and sum
    /// velocity u_s >= 0 [m/s].
    virtual ContactResponse evaluate(double delta, double delta_rate, double u_s) const = 0;
    /// Short name ("dry", "ehl-fit", "ehl-table").
    virtual std::string name() const = 0;
    /// The contact's Hertzian geometry.
    virtual const HertzGeometry& geometry() const = 0;
    /// Approach delta [m] at spring force f > 0 [N] and sum velocity u_s >= 0 [m/s] (the explicit
    /// direction of the law, eq 7 for the EHL laws).
    virtual double approach_from_load(double load, double u_s) const = 0;
    /// Dynamic stiffness ratio and damping at Moes parameters (M, L) and dimensionless angular frequency
    /// w = omega 2a/u_s [-]; false when the law has no frequency response there (dry, fits, or a table
    /// without an impedance section or not covering the state).
    virtual bool dynamic_response([[maybe_unused]] double M, [[maybe_unused]] double L,
                                  [[maybe_unused]] double w, [[maybe_unused]] DynamicResponse& out) const {
        return false;
    }
};

/// Dry Hertz: f = k_hertz delta^1.5 for delta > 0, zero force and stiffness otherwise, no damping.
class DryHertzLaw final : public ContactLaw {
public:
    explicit DryHertzLaw(const HertzGeometry& g) : g_(g) {}
    ContactResponse evaluate(double delta, double delta_rate, double u_s) const override;
    std::string name() const override { return "dry"; }
    const HertzGeometry& geometry() const override { return g_; }
    double approach_from_load(double load, double u_s) const override;

private:
    HertzGeometry g_;
};

/// The common start of a lubricated law's evaluate: checks the state (finite approach [m] and rate [m/s],
/// u_s >= 0 [m/s]); without speed (u_s = 0) the contact is dry, and the dry Hertz response is returned,
/// flagged contact_flag_dry_no_speed; otherwise nullopt.
std::optional<ContactResponse> dry_without_speed(const HertzGeometry& g, double delta, double delta_rate,
                                                 double u_s);

/// Damping source of the EHL laws.
enum class DampingModel {
    none,     ///< no contact damping
    eq11_fit, ///< C = r M^s (eq 11, fitted for kappa = 1 at Omega = 5.13) converted by eq 9
};

/// The paper's lubricated contact: the EHL spring of eq 7 with the corrected fits (eqs 6, 23-26,
/// ln-kappa interpolation) inverted by safeguarded Newton, and the eq 11 damping converted by eq 9.
/// M outside [5, 2000] continues the fitted power laws (flagged); L outside [0, 25] or kappa outside
/// [0.05, 1] throw. At u_s = 0 it is dry Hertz (flagged).
class EhlFitLaw final : public ContactLaw {
public:
    /// `lub` supplies eta0 [Pa s] and alpha [1/Pa] (the fits were made with Roelands + Dowson-Higginson).
    EhlFitLaw(const HertzGeometry& g, const Lubricant& lub, DampingModel damping = DampingModel::eq11_fit);
    ContactResponse evaluate(double delta, double delta_rate, double u_s) const override;
    std::string name() const override { return "ehl-fit"; }
    const HertzGeometry& geometry() const override { return g_; }

    /// Approach delta [m] at load f [N] and sum velocity u_s [m/s] (the explicit direction of eq 7).
    double approach_from_load(double load, double u_s) const override;

private:
    HertzGeometry g_;
    Lubricant lub_;
    DampingModel damping_;
};

/// Dimensionless EHL spring of eq 10: the force ratio I = f/f0 with Delta = Delta_inf(I M, L) I^(2/3),
/// from the fits, and dI/dDelta.
struct DimensionlessSpring {
    double I;         ///< contact force over the reference load [-]
    double dI_dDelta; ///< stiffness in Hertzian units [-]
};
DimensionlessSpring ehl_fit_dimensionless_force(double Delta, double M, double L, double kappa,
                                                MRange policy = MRange::power_law);

} // namespace common

#pragma once
/// The bearing analyses behind the commands: outer-ring construction from the config, static equilibrium,
/// modes at the operating speed, and the speed sweep of Figures 10-12 (eigenfrequencies lubricated over
/// dry, contact angles and forces with and without centrifugal force).

#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/model/bearing_model.hpp"
#include "bearing_sim/model/modal.hpp"
#include "bearing_sim/model/statics.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace bearing {

/// Outer-ring cross-section of the configured bearing.
RingSection ring_section_of(const BearingConfig& cfg);

/// The configured outer ring (flexible CMS or rigid).
std::shared_ptr<const OuterRing> build_outer_ring(const BearingConfig& cfg);

/// Static equilibrium at operating.shaft_speed; throws common::Error if it is not found.
StaticResult run_static(BearingModel& model);

/// Names of modes ("tilting 1", "tilting 2", "axial 1", ...) by label and rank; ball modes get "ball k".
/// The sweep names its tracked modes so at the dry non-rotating reference.
std::vector<std::string> mode_keys(const std::vector<BearingMode>& modes);

/// MAC below which a step of a tracked mode from one speed to the next (or the pairing of its lubricated
/// and dry shapes at one speed) is reported as uncertain [-].
inline constexpr double uncertain_track_mac = 0.8;

/// One speed of the sweep. Every mode of the dry non-rotating reference is followed from speed to speed by
/// its shape (mass-weighted MAC with the previous speed, see mode_tracking.hpp), separately with the
/// lubricated and with the dry contacts; the per-mode vectors below are in the order of SweepResult::keys.
struct SweepPoint {
    double speed_rpm = 0.0;
    std::vector<double> f_lubricated; ///< per tracked mode [Hz] (0 where not found)
    std::vector<double> f_dry;        ///< per tracked mode, dry contacts [Hz]
    std::vector<double>
        mac_lubricated;              ///< per tracked mode: MAC with the previous speed (first: reference) [-]
    std::vector<double> mac_dry;     ///< the same with dry contacts [-]
    std::vector<double> mac_lub_dry; ///< per tracked mode: MAC of its lubricated and dry shapes here [-]
    std::vector<std::string> label_lubricated; ///< per tracked mode: automatic label at this speed
    std::vector<std::string> label_dry;        ///< the same with dry contacts
    /// per tracked mode with contact.stiffness = dynamic: common::ContactFlag bits of the contacts' frequency
    /// responses (contact_flag_impedance_static: a contact without impedance data kept its static stiffness)
    std::vector<unsigned> dynamic_flags;
    /// per tracked mode with analysis.modal_damping != none: modal damping ratio of the lubricated mode (NaN
    /// where not found) [-], and with = dynamic the ContactFlag bits of its contacts' C(w)
    std::vector<double> zeta_lubricated;
    std::vector<unsigned> damping_flags;
    double alpha_inner = 0.0, alpha_outer = 0.0;           ///< mean contact angles, centrifugal on [rad]
    double alpha_inner_nocf = 0.0, alpha_outer_nocf = 0.0; ///< centrifugal off [rad]
    double force_inner = 0.0, force_outer = 0.0;           ///< mean contact forces, centrifugal on [N]
    double force_inner_nocf = 0.0, force_outer_nocf = 0.0; ///< centrifugal off [N]
    double alpha_dry = 0.0, force_dry = 0.0;               ///< dry, centrifugal on, mean inner [rad], [N]
    double axial_stiffness = 0.0;                          ///< lubricated, centrifugal on [N/m]
    double wall_s = 0.0;                                   ///< time of this point [s]
};

struct SweepResult {
    std::vector<std::string> keys; ///< tracked ring modes, named at the dry non-rotating reference
    std::vector<SweepPoint> points;
};

/// One message per step of a tracked mode (lubricated or dry) whose MAC is below `threshold` [-], and per
/// speed where a tracked mode's lubricated and dry shapes correlate below it.
std::vector<std::string> uncertain_tracks(const SweepResult& sweep, double threshold = uncertain_track_mac);

/// Runs the speed sweep of the config with its contact law (lubricated) and with dry contacts.
/// `progress(done, total)` is called after each speed (may be empty).
SweepResult run_speed_sweep(const BearingConfig& cfg, const std::shared_ptr<const OuterRing>& ring,
                            const std::function<void(int, int)>& progress = {});

} // namespace bearing

#pragma once
/// Builds the contact law of one ball-raceway contact from the configuration (dry Hertz, the paper's EHL
/// fits, or the interpolated EHL table), behind common::ContactLaw.

#include "bearing_sim/config/bearing_config.hpp"
#include "common/physics/contact_law.hpp"
#include "common/table/table_contact_law.hpp"

#include <memory>

namespace bearing {

/// The EHL table at `path`, loaded once and shared (validated on load; throws common::Error).
std::shared_ptr<const common::EhlTableSource> table_source(const std::string& path);

/// The configured law for a contact of Hertz geometry `g`.
std::unique_ptr<common::ContactLaw> make_contact_law(const BearingConfig& cfg,
                                                     const common::HertzGeometry& g);

} // namespace bearing

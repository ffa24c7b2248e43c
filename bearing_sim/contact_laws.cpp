#include "bearing_sim/contact_laws.hpp"

#include "common/error.hpp"

namespace bearing {

std::unique_ptr<common::ContactLaw> make_contact_law(const BearingConfig& cfg, const common::HertzGeometry& g) {
    switch (cfg.contact.model) {
    case ContactModel::dry: return std::make_unique<common::DryHertzLaw>(g);
    case ContactModel::ehl_fit:
        return std::make_unique<common::EhlFitLaw>(g, cfg.lubricant,
                                                   cfg.contact.damping == ContactDamping::eq11
                                                       ? common::DampingModel::eq11_fit
                                                       : common::DampingModel::none);
    case ContactModel::ehl_table:
        throw common::Error(cfg.raw.where("contact.model") +
                            ": contact.model = \"ehl-table\": the table contact law is not available in this build "
                            "yet (issue 5); use ehl-fit");
    }
    throw common::Error("contact.model: unknown model");
}

} // namespace bearing

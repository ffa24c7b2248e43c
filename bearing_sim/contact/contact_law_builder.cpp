#include "bearing_sim/contact/contact_law_builder.hpp"

#include "common/core/error.hpp"
#include "common/table/table_contact_law.hpp"

#include <map>
#include <mutex>

namespace bearing {

std::shared_ptr<const common::EhlTableSource> table_source(const std::string& path) {
    // One load per table file, shared by every contact of every model that uses it.
    static std::mutex mutex;
    static std::map<std::string, std::weak_ptr<const common::EhlTableSource>> cache;
    const std::lock_guard<std::mutex> lock(mutex);
    if (auto p = cache[path].lock()) return p;
    auto p = std::make_shared<const common::EhlTableSource>(path);
    cache[path] = p;
    return p;
}

std::unique_ptr<common::ContactLaw> make_contact_law(const BearingConfig& cfg,
                                                     const common::HertzGeometry& g) {
    switch (cfg.contact.model) {
    case ContactModel::dry:
        return std::make_unique<common::DryHertzLaw>(g);
    case ContactModel::ehl_fit:
        return std::make_unique<common::EhlFitLaw>(g, cfg.lubricant,
                                                   cfg.contact.damping == ContactDamping::eq11
                                                       ? common::DampingModel::eq11_fit
                                                       : common::DampingModel::none);
    case ContactModel::ehl_table: {
        using D = common::TableContactLaw::Damping;
        const D d = cfg.contact.damping == ContactDamping::table  ? D::table
                    : cfg.contact.damping == ContactDamping::eq11 ? D::eq11
                                                                  : D::none;
        auto source = table_source(cfg.contact.table_path);
        const bool dynamic_damping = cfg.analysis.modal_damping == ModalDamping::dynamic;
        if ((cfg.contact.dynamic_stiffness || dynamic_damping) && !source->impedance())
            throw common::Error(
                std::string(cfg.contact.dynamic_stiffness ? "contact.stiffness = dynamic"
                                                          : "analysis.modal_damping = dynamic") +
                ": the table " + cfg.contact.table_path +
                (source->impedance_error().empty()
                     ? std::string(" has no impedance section (/impedance; ehl_tables sweep with "
                                   "[impedance])")
                     : ": " + source->impedance_error()));
        return std::make_unique<common::TableContactLaw>(g, cfg.lubricant, std::move(source), d);
    }
    }
    throw common::Error("contact.model: unknown model");
}

} // namespace bearing

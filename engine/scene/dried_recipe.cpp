#include "engine/scene/dried_recipe.hpp"

#include <iterator>

namespace cellsim {

std::string driedRecipeMissing(const Scene& scene) {
    std::string missing;
    const auto add = [&](const std::string& what) { missing += (missing.empty() ? "" : ", ") + what; };
    if (!scene.hasEffect("osmotic_transport")) add("no water transport (osmotic_transport)");
    if (!scene.hasEffect("pressure") || scene.table("pressure").real("background_pressure_Pa") <= 0)
        add("no background pressure (pressure.background_pressure_Pa = 0; recipe 1e5 Pa)");
    if (scene.hasEffect("wall_fluid_contact")) {
        const ParamSet& c = scene.table("wall_fluid_contact");
        if (c.real("cutoff_m") > c.real("zero_force_distance_m"))
            add("an attractive wall-fluid contact (cutoff_m > zero_force_distance_m; recipe: cut at r0)");
    }
    if (!scene.hasEffect("wall_bending") || scene.table("wall_bending").real("stiffness_N_m_rad") <= 0)
        add("no wall bending (wall_bending; recipe 3e-10 N m/rad)");
    if (!scene.hasEffect("smoothing_rescale")) add("no smoothing-length rescale (smoothing_rescale)");
    // A tissue's inner cells have no exposed wall to fold: bonded on every side, they keep their wall length
    // unless it contracts with the water (tissue_dried), and a cell drying without it opened voids.
    if (scene.table("tissue").integer("rings") > 0 && !scene.hasEffect("wall_contraction"))
        add("no wall contraction for a tissue's inner cells (wall_contraction; recipe of tissue_dried)");
    return missing;
}

const DriedSwitch* driedSwitches(int& count) {
    static const DriedSwitch list[] = {
        {"osmotic_transport", "osmotic_law", 1.0},  // "van_t_hoff" (MODEL §3.5)
        {"smoothing_rescale", "enabled", 1.0},      // MODEL §4.4.1 step 5
    };
    count = static_cast<int>(std::size(list));
    return list;
}

}  // namespace cellsim

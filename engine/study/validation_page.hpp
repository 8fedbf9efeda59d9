#pragma once
// docs/validation.md as the output of the runs it reports: the fresh cell and the hoop force series to their
// MODEL §6.3 steady states, and the kernels' lattice moments. `cellsim validate` writes the page; its check
// mode compares a page on disk with a fresh one, number by number.
#include <string>
#include <vector>

#include "engine/core/diagnostics.hpp"
#include "engine/core/rim_pressure.hpp"
#include "engine/run/protocol.hpp"
#include "engine/scene/scene.hpp"

namespace cellsim {

// One scene's protocol run to its end, with what was watched at every sample.
struct ValidationRun {
    Scene scene;
    Measurements initial;            // before the first step
    std::vector<StageRecord> stages;
    std::uint64_t steps = 0;
    double simulated_s = 0;
    int max_fluid_outside = 0;       // largest count over every sample
    bool finite = true;              // every sample finite
    double max_water_balance = 0;    // largest |M - M(0) - integral flux dt| / M over every sample
    RimPressure rim;                 // the fluid next to the wall against the interior, at the end
};

ValidationRun runValidationScene(Scene scene);

// The whole page (Markdown), every number in it computed from the two runs or the kernels.
std::string validationPage(const ValidationRun& fresh_cell, const ValidationRun& hoop_series);

// Differences between a page on disk (`expected`, read from `expected_name`) and a freshly generated one: text
// must match exactly; each number within `relative_tolerance` of the fresh value, or one unit of the last
// digit printed on the page, whichever is larger. One message per difference, naming the line; empty if none.
std::vector<std::string> comparePages(const std::string& expected, const std::string& expected_name,
                                      const std::string& fresh, double relative_tolerance);

}  // namespace cellsim

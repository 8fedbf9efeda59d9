#pragma once
// The pressure of the fluid next to the wall against the interior (a measurement, MODEL §0.4 P1/P2): the
// particles within one smoothing length h of the wall polygon carry the wall-fluid contact load, so their
// pressure differs from the interior turgor. Mean and spread of each group.
#include "engine/core/world.hpp"

namespace cellsim {

struct PressureGroup {
    int count = 0;
    double mean_Pa = 0, sd_Pa = 0, min_Pa = 0, max_Pa = 0;
};

struct RimPressure {
    double smoothing_length_m = 0;  // h [m]: the rim is every particle closer than h to the wall polygon
    PressureGroup rim, interior;
    double turgor_Pa = 0;           // the interior turgor the outputs report (MODEL §3.4)
};

RimPressure measureRimPressure(const World& world);

}  // namespace cellsim

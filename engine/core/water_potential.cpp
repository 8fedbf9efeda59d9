#include "engine/core/water_potential.hpp"

#include <cmath>

namespace cellsim {

double waterPotentialFromHumidity_Pa(double relative_humidity, double temperature_K) {
    return kGasConstant_J_mol_K * temperature_K / kWaterMolarVolume_m3_mol * std::log(relative_humidity);
}

double humidityFromWaterPotential(double potential_Pa, double temperature_K) {
    return std::exp(potential_Pa * kWaterMolarVolume_m3_mol / (kGasConstant_J_mol_K * temperature_K));
}

}  // namespace cellsim

// The Kelvin relation between air humidity and water potential (engine/core/water_potential.hpp).
#include <doctest/doctest.h>

#include <initializer_list>

#include "engine/core/water_potential.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

TEST_CASE("Kelvin relation between air humidity and water potential") {
    // RT/Vw at 25 °C = 8.314 * 298.15 / 1.8e-5 = 137.7 MPa.
    CHECK(waterPotentialFromHumidity_Pa(1.0, kRoomTemperature_K) == 0.0);
    CHECK(waterPotentialFromHumidity_Pa(0.9978, kRoomTemperature_K) == rel(-0.3033e6, 1e-3));
    CHECK(humidityFromWaterPotential(-0.75e6, kRoomTemperature_K) == rel(0.994568, 1e-5));
    for (double psi : {0.0, -1e5, -3e5, -7.5e5, -1e8})
        CHECK(waterPotentialFromHumidity_Pa(humidityFromWaterPotential(psi, 290.0), 290.0) ==
              rel(psi, 1e-9));
}

// The window's pure helpers: the Kelvin relation, reference CSV parsing, the scene catalog order.
#include <doctest/doctest.h>

#include "app/gui/reference_curves.hpp"
#include "app/gui/scene_catalog.hpp"
#include "app/gui/water_potential.hpp"
#include "../si_approx.hpp"

using namespace cellsim::app::gui;
using cellsim::test::rel;

TEST_CASE("gui: Kelvin relation between air humidity and water potential") {
    // RT/Vw at 25 °C = 8.314 * 298.15 / 1.8e-5 = 137.7 MPa.
    CHECK(waterPotentialFromHumidity_Pa(1.0, kRoomTemperature_K) == 0.0);
    CHECK(waterPotentialFromHumidity_Pa(0.9978, kRoomTemperature_K) == rel(-0.3033e6, 1e-3));
    CHECK(humidityFromWaterPotential(-0.75e6, kRoomTemperature_K) == rel(0.994568, 1e-5));
    for (double psi : {0.0, -1e5, -3e5, -7.5e5, -1e8})
        CHECK(waterPotentialFromHumidity_Pa(humidityFromWaterPotential(psi, 290.0), 290.0) ==
              rel(psi, 1e-9));
}

TEST_CASE("gui: reference CSVs need X_over_X0 and A_over_A0 columns") {
    const auto c = parseReferenceCsv("# Mahiuddin 2018, apple\nsample,X_over_X0,A_over_A0\na,1.0,1.0\nb,0.5,0.62\n"
                                     "c,,0.3\nd,0.2,0.35\n",
                                     "apple");
    CHECK(c.label == "apple");
    REQUIRE(c.moisture_ratio.size() == 3);  // the row with an empty cell is skipped
    CHECK(c.moisture_ratio[1] == 0.5);
    CHECK(c.area_ratio[2] == 0.35);
    CHECK(parseReferenceCsv("t,mass\n1,2\n", "other").moisture_ratio.empty());
    CHECK(loadReferenceCurves("/nonexistent/dir").empty());
}

TEST_CASE("gui: scene catalog sorts by category and steps round") {
    const std::string dir = CELLSIM_SCENE_DIR;
    SceneCatalog catalog({dir + "/fresh_cell.toml", dir + "/drying_cell.toml", dir + "/wall_only.toml",
                          "/nonexistent/broken.toml"});
    REQUIRE(catalog.entries().size() == 4);
    for (std::size_t i = 1; i < catalog.entries().size(); ++i)
        CHECK(catalog.entries()[i - 1].category <= catalog.entries()[i].category);
    const std::string first = catalog.entries().front().path;
    const std::string last = catalog.entries().back().path;
    CHECK(catalog.neighbour(last, +1) == first);
    CHECK(catalog.neighbour(first, -1) == last);
    CHECK(catalog.indexOf(dir + "/drying_cell.toml") >= 0);
    CHECK(catalog.indexOf("/nowhere.toml") == -1);
}

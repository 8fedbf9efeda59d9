// The accuracy study's comparison logic (engine/study/accuracy_study.hpp) on made-up results: the Richardson
// estimate, the errors against the finest run, the fitted order and the Pareto front, against hand-computed values.
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/study/accuracy_study.hpp"

using namespace cellsim;

namespace {

// A run of the study with only what the comparison reads.
AccuracyResult made(const std::string& group, const std::string& kernel, double wall_s, double error_pct) {
    AccuracyResult r;
    r.s.group = group;
    r.kernel = kernel;  // the configuration: runs with different kernels are different configurations
    r.dt_fraction = 0.75;
    r.n_f = 500;
    r.total_wall_s = wall_s;
    r.e_turgor = error_pct;  // the only error: the worst error is its magnitude
    return r;
}

}  // namespace

TEST_CASE("Richardson estimate: |fine - coarse| / ((coarse spacing / fine spacing)^p - 1), in % of fine") {
    // Hand values: 1.03 against 1.00 at half the spacing is 0.03 / (2^2 - 1) = 1 % at p = 2, 0.03 / 1 = 3 % at
    // p = 1; at a spacing ratio 1.5 and p = 2, 0.03 / 1.25 = 2.4 %. Relative 1e-12: a few roundings of doubles.
    CHECK(richardsonErrorPct(1.0, 1.03, 1e-6, 2e-6, 2.0) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(richardsonErrorPct(1.0, 1.03, 1e-6, 2e-6, 1.0) == doctest::Approx(3.0).epsilon(1e-12));
    CHECK(richardsonErrorPct(1.0, 0.97, 2e-6, 3e-6, 2.0) == doctest::Approx(2.4).epsilon(1e-12));
    CHECK(richardsonErrorPct(0.5, 0.515, 1e-6, 2e-6, 2.0) == doctest::Approx(1.0).epsilon(1e-12));  // % of 0.5
}

TEST_CASE("comparison with the finest run: errors vs finest, the fitted order, the Richardson estimate") {
    // Four resolution runs at spacings 8, 4, 2, 1 um whose dried A/A0 lies above the finest one's 0.5 by a
    // factor 1 + 1e-3 (Delta / um)^2: errors vs finest of exactly 6.4, 1.6 and 0.4 %, a fitted order p = 2,
    // and the Richardson estimate of the finest run's own error from the 2 um run: 0.4 % / (2^2 - 1).
    std::vector<AccuracyResult> rs;
    const double spacing_um[] = {8, 4, 2, 1};
    const int n_f[] = {125, 250, 500, 1000};
    for (int i = 0; i < 4; ++i) {
        AccuracyResult r = made("resolution", "quartic", 1.0 + i, 0.1);
        r.n_f = static_cast<std::size_t>(n_f[i]);
        r.spacing_m = spacing_um[i] * 1e-6;
        r.A_over_A0 = i < 3 ? 0.5 * (1 + 1e-3 * spacing_um[i] * spacing_um[i]) : 0.5;
        r.area_m2 = 1e-8 * (1 + 1e-2 * spacing_um[i]);  // fresh area vs finest: 7, 3, 1 % (x 1/1.01)
        rs.push_back(r);
    }
    // A run at the finest resolution in another group: no error vs finest, the Richardson estimate instead.
    AccuracyResult same_n = made("kernel", "wendland_c2", 4.5, 0.2);
    same_n.n_f = 1000;
    same_n.A_over_A0 = 0.5;
    rs.push_back(same_n);
    const AccuracyFits fits = compareWithFinest(rs);

    CHECK(rs[3].reference);
    CHECK_FALSE(rs[2].reference);
    CHECK(rs[4].at_finest);
    CHECK_FALSE(rs[4].reference);
    // Relative 1e-9: the percentages come from ratios of doubles near 1, good to ~1e-13 absolute.
    CHECK(rs[0].e_dried_area_fine == doctest::Approx(6.4).epsilon(1e-9));
    CHECK(rs[1].e_dried_area_fine == doctest::Approx(1.6).epsilon(1e-9));
    CHECK(rs[2].e_dried_area_fine == doctest::Approx(0.4).epsilon(1e-9));
    CHECK(rs[0].e_area_fine == doctest::Approx(100 * (1.08 / 1.01 - 1)).epsilon(1e-9));
    CHECK(std::isnan(rs[3].e_dried_area_fine));
    CHECK(std::isnan(rs[4].e_dried_area_fine));
    REQUIRE(fits.dried_area.n == 3);
    CHECK(fits.dried_area.slope == doctest::Approx(2.0).epsilon(1e-9));
    CHECK(fits.richardson_pct == doctest::Approx(0.4 / 3).epsilon(1e-9));
    CHECK(rs[3].e_dried_area_est == doctest::Approx(0.4 / 3).epsilon(1e-9));
    CHECK(rs[4].e_dried_area_est == doctest::Approx(0.4 / 3).epsilon(1e-9));
    CHECK(std::isnan(rs[2].e_dried_area_est));
    // The worst error is the largest magnitude of a run's errors: 7 / 1.01 - 1 = 6.93 % for the coarsest (its
    // fresh area), the turgor's 0.1 % against the Richardson 0.133 % for the finest.
    CHECK(rs[0].worst == doctest::Approx(100 * (1.08 / 1.01 - 1)).epsilon(1e-9));
    CHECK(rs[3].worst == doctest::Approx(0.4 / 3).epsilon(1e-9));
    CHECK(rs[4].worst == doctest::Approx(0.2).epsilon(1e-12));
}

TEST_CASE("Pareto front: no other usable run is no slower and no less accurate, and better in one") {
    std::vector<AccuracyResult> rs = {
        made("kernel", "a", 1.0, -5.0),  // 0: fastest usable run: on the front (the sign of the error is ignored)
        made("kernel", "b", 2.0, 3.0),   // 1: on the front
        made("kernel", "c", 3.0, 4.0),   // 2: beaten by 1 on both
        made("kernel", "d", 4.0, 1.0),   // 3: on the front
        made("kernel", "e", 2.0, 3.0),   // 4: ties 1 exactly: neither beats the other
        made("kernel", "f", 2.0, 3.5),   // 5: as fast as 1, less accurate: beaten
        made("kernel", "g", 0.5, 0.1),   // 6: unstable: off the front, beats nobody
        made("kernel", "a", 0.9, 4.9),   // 7: the configuration of 0: does not beat 0; nothing faster: on the front
        made("kernel", "h", 5.0, 1.0),   // 8: as accurate as 3, slower: beaten
    };
    rs[6].status = "fresh unstable: non-finite position";
    compareWithFinest(rs);
    const bool expected[] = {true, true, false, true, true, false, false, true, false};
    for (std::size_t i = 0; i < rs.size(); ++i) {
        CAPTURE(i);
        CHECK(rs[i].pareto == expected[i]);
    }
    CHECK(rs[0].worst == 5.0);
    CHECK(anyUnstable(rs));
    rs.erase(rs.begin() + 6);
    CHECK_FALSE(anyUnstable(rs));
}

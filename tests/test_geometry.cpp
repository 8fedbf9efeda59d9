// Polygon metrics (MODEL §6.1) against shapes with known answers.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "engine/core/geometry.hpp"

using namespace cellsim;

TEST_CASE("square: area, perimeter, hull, Feret, inside test") {
    const std::vector<double> x{0, 2, 2, 0}, y{0, 0, 2, 2};
    const Polygon p{x, y};
    CHECK(signedArea(p) == doctest::Approx(4.0));
    CHECK(perimeter(p) == doctest::Approx(8.0));
    CHECK(hullPerimeter(p) == doctest::Approx(8.0));
    CHECK(feretDiameter(p) == doctest::Approx(2 * std::sqrt(2.0)));
    CHECK(pointInPolygon(p, 1, 1));
    CHECK_FALSE(pointInPolygon(p, 3, 1));
    CHECK_FALSE(selfIntersects(p));
}

TEST_CASE("ellipse polygon: fitted axes equal the semi-axes times 2") {
    // 2000 vertices on x = 3 cos t, y = 1 sin t: the inscribed polygon misses area ~ (2 pi/n)^2/6 ~ 2e-6.
    std::vector<double> x, y;
    for (int i = 0; i < 2000; ++i) {
        const double t = 2 * std::numbers::pi * i / 2000;
        x.push_back(5 + 3 * std::cos(t));
        y.push_back(-2 + std::sin(t));
    }
    const Polygon p{x, y};
    const EllipseAxes e = ellipseAxes(p);
    CHECK(e.major_m == doctest::Approx(6.0).epsilon(1e-5));
    CHECK(e.minor_m == doctest::Approx(2.0).epsilon(1e-5));
    CHECK(e.cx_m == doctest::Approx(5.0).epsilon(1e-9));
    CHECK(e.cy_m == doctest::Approx(-2.0).epsilon(1e-9));
    CHECK(signedArea(p) == doctest::Approx(3 * std::numbers::pi).epsilon(1e-5));
    CHECK(feretDiameter(p) == doctest::Approx(6.0).epsilon(1e-9));
}

TEST_CASE("warped star: hull perimeter below polygon perimeter, bow-tie self-intersects") {
    std::vector<double> x, y;
    for (int i = 0; i < 10; ++i) {
        const double t = 2 * std::numbers::pi * i / 10, r = (i % 2) ? 0.5 : 1.0;
        x.push_back(r * std::cos(t));
        y.push_back(r * std::sin(t));
    }
    const Polygon star{x, y};
    CHECK(hullPerimeter(star) < perimeter(star));
    // Hull = regular pentagon of circumradius 1: perimeter 10 sin(pi/5).
    CHECK(hullPerimeter(star) == doctest::Approx(10 * std::sin(std::numbers::pi / 5)));
    CHECK_FALSE(selfIntersects(star));
    const std::vector<double> bx{0, 1, 1, 0}, by{0, 1, 0, 1};
    CHECK(selfIntersects(Polygon{bx, by}));
}

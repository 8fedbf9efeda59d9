// Polygon metrics (MODEL §6.1) against shapes with known answers.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "engine/core/geometry.hpp"
#include "si_approx.hpp"

using namespace cellsim;
using cellsim::test::rel;

TEST_CASE("square: area, perimeter, hull, Feret, inside test") {
    const std::vector<double> x{0, 2, 2, 0}, y{0, 0, 2, 2};
    const Polygon p{x, y};
    CHECK(signedArea(p) == rel(4.0, 1e-5));
    CHECK(perimeter(p) == rel(8.0, 1e-5));
    CHECK(hullPerimeter(p) == rel(8.0, 1e-5));
    CHECK(feretDiameter(p) == rel(2 * std::sqrt(2.0), 1e-5));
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
    CHECK(e.major_m == rel(6.0, 1e-5));
    CHECK(e.minor_m == rel(2.0, 1e-5));
    CHECK(e.cx_m == rel(5.0, 1e-9));
    CHECK(e.cy_m == rel(-2.0, 1e-9));
    CHECK(signedArea(p) == rel(3 * std::numbers::pi, 1e-5));
    CHECK(feretDiameter(p) == rel(6.0, 1e-9));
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
    CHECK(hullPerimeter(star) == rel(10 * std::sin(std::numbers::pi / 5), 1e-5));
    CHECK_FALSE(selfIntersects(star));
    const std::vector<double> bx{0, 1, 1, 0}, by{0, 1, 0, 1};
    CHECK(selfIntersects(Polygon{bx, by}));
}

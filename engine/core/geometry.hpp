#pragma once
// Polygon metrics of the wall outline (MODEL §6.1). All lengths in m, areas in m^2.
#include <vector>

namespace cellsim {

struct Polygon {
    const std::vector<double>& x;
    const std::vector<double>& y;
    std::size_t size() const { return x.size(); }
};

double signedArea(const Polygon& p);              // shoelace, > 0 counter-clockwise
double perimeter(const Polygon& p);               // sum of edge lengths
std::vector<std::size_t> convexHull(const Polygon& p);  // indices, counter-clockwise (Andrew's monotone chain)
double hullPerimeter(const Polygon& p);
double feretDiameter(const Polygon& p);           // largest distance between two vertices (on the hull)

struct EllipseAxes {
    double major_m = 0, minor_m = 0;  // ImageJ fitted-ellipse convention: 4 sqrt(lambda_1,2) of the moments
    double cx_m = 0, cy_m = 0;        // centroid
};
EllipseAxes ellipseAxes(const Polygon& p);        // from polygon moments via Green's theorem (MODEL §6.1)

bool pointInPolygon(const Polygon& p, double x, double y);  // even-odd rule
bool selfIntersects(const Polygon& p);            // any two non-adjacent edges cross
bool edgesCross(const Polygon& p, std::size_t i, std::size_t j);  // edges i -> i+1 and j -> j+1 cross properly

}  // namespace cellsim

#include "engine/core/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace cellsim {

double signedArea(const Polygon& p) {
    const std::size_t n = p.size();
    double s = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1 == n) ? 0 : k + 1;
        s += p.x[k] * p.y[k1] - p.x[k1] * p.y[k];
    }
    return 0.5 * s;
}

double perimeter(const Polygon& p) {
    const std::size_t n = p.size();
    double s = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1 == n) ? 0 : k + 1;
        s += std::hypot(p.x[k1] - p.x[k], p.y[k1] - p.y[k]);
    }
    return s;
}

std::vector<std::size_t> convexHull(const Polygon& p) {
    const std::size_t n = p.size();
    std::vector<std::size_t> idx(n);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
        return p.x[a] < p.x[b] || (p.x[a] == p.x[b] && p.y[a] < p.y[b]);
    });
    if (n < 3) return idx;
    auto cross = [&](std::size_t o, std::size_t a, std::size_t b) {
        return (p.x[a] - p.x[o]) * (p.y[b] - p.y[o]) - (p.y[a] - p.y[o]) * (p.x[b] - p.x[o]);
    };
    std::vector<std::size_t> h(2 * n);
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
        while (k >= 2 && cross(h[k - 2], h[k - 1], idx[i]) <= 0) --k;
        h[k++] = idx[i];
    }
    for (std::size_t i = n - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross(h[k - 2], h[k - 1], idx[i - 1]) <= 0) --k;
        h[k++] = idx[i - 1];
    }
    h.resize(k - 1);
    return h;
}

double hullPerimeter(const Polygon& p) {
    const auto h = convexHull(p);
    double s = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        const std::size_t a = h[i], b = h[(i + 1) % h.size()];
        s += std::hypot(p.x[b] - p.x[a], p.y[b] - p.y[a]);
    }
    return s;
}

double feretDiameter(const Polygon& p) {
    // The farthest pair of vertices lies on the convex hull; the hull has few points, so test all its pairs.
    const auto h = convexHull(p);
    double best2 = 0;
    for (std::size_t i = 0; i < h.size(); ++i)
        for (std::size_t j = i + 1; j < h.size(); ++j) {
            const double dx = p.x[h[i]] - p.x[h[j]], dy = p.y[h[i]] - p.y[h[j]];
            best2 = std::max(best2, dx * dx + dy * dy);
        }
    return std::sqrt(best2);
}

EllipseAxes ellipseAxes(const Polygon& p) {
    const std::size_t n = p.size();
    double a2 = 0, sx = 0, sy = 0, ixx = 0, iyy = 0, ixy = 0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = (k + 1 == n) ? 0 : k + 1;
        const double x0 = p.x[k], y0 = p.y[k], x1 = p.x[k1], y1 = p.y[k1];
        const double c = x0 * y1 - x1 * y0;
        a2 += c;
        sx += (x0 + x1) * c;
        sy += (y0 + y1) * c;
        ixx += (x0 * x0 + x0 * x1 + x1 * x1) * c;
        iyy += (y0 * y0 + y0 * y1 + y1 * y1) * c;
        ixy += (x0 * y1 + 2 * x0 * y0 + 2 * x1 * y1 + x1 * y0) * c;
    }
    EllipseAxes e;
    const double area = 0.5 * a2;
    if (area == 0) return e;
    e.cx_m = sx / (6 * area);
    e.cy_m = sy / (6 * area);
    const double mu20 = ixx / 12 / area - e.cx_m * e.cx_m;
    const double mu02 = iyy / 12 / area - e.cy_m * e.cy_m;
    const double mu11 = ixy / 24 / area - e.cx_m * e.cy_m;
    const double mean = 0.5 * (mu20 + mu02);
    const double d = std::sqrt(0.25 * (mu20 - mu02) * (mu20 - mu02) + mu11 * mu11);
    e.major_m = 4 * std::sqrt(std::max(0.0, mean + d));
    e.minor_m = 4 * std::sqrt(std::max(0.0, mean - d));
    return e;
}

bool pointInPolygon(const Polygon& p, double x, double y) {
    bool inside = false;
    const std::size_t n = p.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        if ((p.y[i] > y) != (p.y[j] > y) &&
            x < (p.x[j] - p.x[i]) * (y - p.y[i]) / (p.y[j] - p.y[i]) + p.x[i])
            inside = !inside;
    }
    return inside;
}

bool edgesCross(const Polygon& p, std::size_t i, std::size_t j) {
    const std::size_t n = p.size(), i1 = (i + 1) % n, j1 = (j + 1) % n;
    auto orient = [&](std::size_t a, std::size_t b, std::size_t c) {
        const double v = (p.x[b] - p.x[a]) * (p.y[c] - p.y[a]) - (p.y[b] - p.y[a]) * (p.x[c] - p.x[a]);
        return (v > 0) - (v < 0);
    };
    return orient(i, i1, j) * orient(i, i1, j1) < 0 && orient(j, j1, i) * orient(j, j1, i1) < 0;
}

bool selfIntersects(const Polygon& p) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j)
            if ((j + 1) % n != i && edgesCross(p, i, j)) return true;
    return false;
}

}  // namespace cellsim

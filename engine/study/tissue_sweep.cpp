#include "engine/study/tissue_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace cellsim {

const std::vector<std::string>& tissueSweepQuantities() {
    static const std::vector<std::string> q = {"X_over_X0",     "A_over_A0",       "Deq_over_D0",
                                               "Dferet_over_D0", "P_over_P0",       "roundness_over_fresh",
                                               "elongation_over_fresh", "void_fraction",  "min_lobe_particles",
                                               "fluid_pieces",  "area_balance"};
    return q;
}

const CellSpread& TissueSweepRow::get(const std::string& quantity) const {
    const auto& q = tissueSweepQuantities();
    for (std::size_t i = 0; i < q.size(); ++i)
        if (q[i] == quantity) return spread.at(i);
    throw std::out_of_range("tissue sweep: no quantity " + quantity);
}

namespace {

// One cell's value of quantity i: a ratio to its fresh value, or a soundness metric as it is.
double value(std::size_t i, const Measurements& m, const Measurements& f, const ShapeMetrics& s) {
    switch (i) {
    case 0: return m.mass_kg / f.mass_kg;
    case 1: return m.area_m2 / f.area_m2;
    case 2: return m.d_eq_m / f.d_eq_m;
    case 3: return m.d_feret_m / f.d_feret_m;
    case 4: return m.perimeter_m / f.perimeter_m;
    case 5: return m.roundness / f.roundness;
    case 6: return m.elongation / f.elongation;
    case 7: return s.void_fraction;
    case 8: return s.min_lobe_particles;
    case 9: return s.fluid_pieces;
    default: return s.area_balance;
    }
}

CellSpread spreadOf(const std::vector<double>& v) {
    CellSpread s;
    if (v.empty()) return s;
    s.min = s.max = v[0];
    double sum = 0;
    for (double x : v) {
        sum += x;
        s.min = std::min(s.min, x);
        s.max = std::max(s.max, x);
    }
    s.mean = sum / static_cast<double>(v.size());
    if (v.size() > 1) {
        double ss = 0;
        for (double x : v) ss += (x - s.mean) * (x - s.mean);
        s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
    }
    return s;
}

}  // namespace

std::vector<TissueSweepRow> tissueSweepRows(const std::vector<Measurements>& fresh,
                                            const std::vector<std::vector<Measurements>>& states,
                                            const std::vector<std::vector<ShapeMetrics>>& shapes,
                                            const std::vector<std::string>& labels) {
    std::vector<TissueSweepRow> rows;
    const std::size_t nq = tissueSweepQuantities().size();
    for (std::size_t s = 0; s < states.size(); ++s) {
        if (states[s].size() != fresh.size() || s >= shapes.size() || shapes[s].size() != fresh.size())
            throw std::invalid_argument("tissue sweep: state " + std::to_string(s) + " has " +
                                        std::to_string(states[s].size()) + " cells (shape metrics of " +
                                        std::to_string(s < shapes.size() ? shapes[s].size() : 0) + "), the fresh state " +
                                        std::to_string(fresh.size()));
        TissueSweepRow row;
        row.label = s < labels.size() ? labels[s] : "";
        row.cells = fresh.size();
        for (std::size_t i = 0; i < nq; ++i) {
            std::vector<double> v;
            for (std::size_t c = 0; c < fresh.size(); ++c) v.push_back(value(i, states[s][c], fresh[c], shapes[s][c]));
            row.spread.push_back(spreadOf(v));
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

std::string tissueFigure4Csv(const std::vector<TissueSweepRow>& rows) {
    std::ostringstream o;
    o.precision(9);
    o << "label,cells";
    for (const auto& q : tissueSweepQuantities()) o << "," << q << "_mean," << q << "_sd," << q << "_min," << q << "_max";
    o << "\n";
    for (const auto& r : rows) {
        std::string label = r.label;
        for (char& ch : label)
            if (ch == ',' || ch == '"') ch = ';';
        o << label << "," << r.cells;
        for (const auto& s : r.spread) o << "," << s.mean << "," << s.sd << "," << s.min << "," << s.max;
        o << "\n";
    }
    return o.str();
}

}  // namespace cellsim

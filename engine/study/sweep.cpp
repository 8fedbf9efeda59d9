#include "engine/study/sweep.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "engine/core/input_error.hpp"

namespace cellsim {

const std::vector<std::string>& sweepColumns() {
    static const std::vector<std::string> c = {
        "X_over_X0",     "A_over_A0",          "Deq_over_D0",   "Dferet_over_D0",     "P_over_P0",
        "Phull_over_P0", "fluid_area_over_A0", "void_fraction", "min_lobe_particles", "empty_lobes",
        "fluid_pieces",  "area_balance",       "turgor_Pa",     "osmotic_Pa",         "psi_ext_Pa",
        "X_fixed_solute", "roundness",         "elongation",    "compactness",        "steps",
        "wall_s"};
    return c;
}

double SweepRow::get(const std::string& column) const {
    const auto it = values.find(column);
    return it == values.end() ? NAN : it->second;
}

std::vector<SweepRow> sweepRows(const std::vector<CsvTable>& tables) {
    const CsvTable* fresh_table = nullptr;
    std::size_t fresh_row = 0;
    for (const auto& t : tables) {
        const int c = t.column("fresh_reference");
        if (c < 0) continue;
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            if (t.rows[r][static_cast<std::size_t>(c)] == 1) {
                fresh_table = &t;
                fresh_row = r;
            }
    }
    if (!fresh_table) throw InputError("sweep: no stage marked fresh_reference in the results");
    auto val = [](const CsvTable& t, std::size_t r, const char* name) {
        const int c = t.column(name);
        if (c < 0) throw InputError(std::string("sweep: stages.csv lacks column ") + name);
        return t.number(r, c);
    };
    const double m0 = val(*fresh_table, fresh_row, "mass_kg"), a0 = val(*fresh_table, fresh_row, "area_m2");
    const double d0 = val(*fresh_table, fresh_row, "d_eq_m"), f0 = val(*fresh_table, fresh_row, "d_feret_m");
    const double p0 = val(*fresh_table, fresh_row, "perimeter_m"), h0 = val(*fresh_table, fresh_row, "hull_perimeter_m");
    const double pi_ref = val(*fresh_table, fresh_row, "osmotic_Pa");
    std::vector<SweepRow> rows;
    for (const auto& t : tables) {
        const int cs = t.column("sweep_state");
        for (std::size_t r = 0; r < t.rows.size(); ++r) {
            if (cs < 0 || t.rows[r][static_cast<std::size_t>(cs)] != 1) continue;
            SweepRow row;
            const int cl = t.column("label");
            row.label = cl >= 0 ? t.text[r][static_cast<std::size_t>(cl)] : "";
            auto& v = row.values;
            v["X_over_X0"] = val(t, r, "mass_kg") / m0;
            v["A_over_A0"] = val(t, r, "area_m2") / a0;
            v["Deq_over_D0"] = val(t, r, "d_eq_m") / d0;
            v["Dferet_over_D0"] = val(t, r, "d_feret_m") / f0;
            v["P_over_P0"] = val(t, r, "perimeter_m") / p0;
            v["Phull_over_P0"] = val(t, r, "hull_perimeter_m") / h0;
            v["fluid_area_over_A0"] = val(t, r, "fluid_area_m2") / a0;
            v["void_fraction"] = val(t, r, "void_fraction");
            v["min_lobe_particles"] = val(t, r, "min_lobe_particles");
            // Pleats (lobes with no fluid) are a newer stages.csv column; older runs read as NaN.
            v["empty_lobes"] = t.column("empty_lobes") >= 0 ? val(t, r, "empty_lobes") : std::nan("");
            v["fluid_pieces"] = val(t, r, "fluid_pieces");
            v["area_balance"] = val(t, r, "area_balance");
            v["turgor_Pa"] = val(t, r, "turgor_Pa");
            v["osmotic_Pa"] = val(t, r, "osmotic_Pa");
            v["psi_ext_Pa"] = val(t, r, "external_Pa");
            // Fixed solute (van 't Hoff) steady state: M/M0 = Pi_ref / (Psi_e - P_T), with Pi_ref the fresh Pi.
            const double gap = v["psi_ext_Pa"] - v["turgor_Pa"];
            v["X_fixed_solute"] = gap < 0 ? pi_ref / gap : NAN;
            v["roundness"] = val(t, r, "roundness");
            v["elongation"] = val(t, r, "elongation");
            v["compactness"] = val(t, r, "compactness");
            v["steps"] = val(t, r, "step");
            v["wall_s"] = val(t, r, "wall_s");
            rows.push_back(row);
        }
    }
    return rows;
}

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
    LineFit f;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
        sx += x[i];
        sy += y[i];
        sxx += x[i] * x[i];
        sxy += x[i] * y[i];
        ++f.n;
    }
    if (f.n < 2) return {NAN, NAN, NAN, f.n};
    const double n = f.n, den = n * sxx - sx * sx;
    f.slope = (n * sxy - sx * sy) / den;
    f.intercept = (sy - f.slope * sx) / n;
    double ss_res = 0, ss_tot = 0;
    const double mean = sy / n;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
        const double e = y[i] - (f.slope * x[i] + f.intercept);
        ss_res += e * e;
        ss_tot += (y[i] - mean) * (y[i] - mean);
    }
    f.r2 = ss_tot > 0 ? 1 - ss_res / ss_tot : 1.0;
    return f;
}

std::string figure4Csv(const std::vector<SweepRow>& rows) {
    std::ostringstream o;
    o.precision(10);
    o << "label";
    for (const auto& c : sweepColumns()) o << ',' << c;
    o << '\n';
    for (const auto& r : rows) {
        o << '"' << r.label << '"';
        for (const auto& c : sweepColumns()) {
            const double v = r.get(c);
            o << ',';
            if (std::isfinite(v)) o << v;
        }
        o << '\n';
    }
    return o.str();
}

std::string fitsCsv(const std::vector<SweepRow>& rows, const std::vector<ReferenceSet>& refs) {
    std::ostringstream o;
    o.precision(10);
    o << "quantity,dataset,slope,intercept,r2,n\n";
    static const char* kQuantities[] = {"A_over_A0", "Deq_over_D0", "Dferet_over_D0", "P_over_P0", "Phull_over_P0"};
    std::vector<double> x;
    for (const auto& r : rows) x.push_back(r.get("X_over_X0"));
    auto line = [&](const std::string& q, const std::string& set, const LineFit& f) {
        o << q << ',' << set << ',' << f.slope << ',' << f.intercept << ',' << f.r2 << ',' << f.n << '\n';
    };
    for (const char* q : kQuantities) {
        std::vector<double> y;
        for (const auto& r : rows) y.push_back(r.get(q));
        line(q, "model", fitLine(x, y));
        for (const auto& ref : refs) {
            const int cx = ref.table.column("X_over_X0"), cy = ref.table.column(q);
            if (cx < 0 || cy < 0) continue;
            std::vector<double> rx, ry;
            for (const auto& row : ref.table.rows) {
                rx.push_back(row[static_cast<std::size_t>(cx)]);
                ry.push_back(row[static_cast<std::size_t>(cy)]);
            }
            line(q, ref.name, fitLine(rx, ry));
        }
    }
    return o.str();
}

}  // namespace cellsim

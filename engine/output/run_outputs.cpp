#include "engine/output/run_outputs.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/core/cell_view.hpp"

namespace cellsim {

namespace {
const char* kColumns =
    "t_s,step,turgor_Pa,turgor_all_Pa,young_laplace_Pa,osmotic_Pa,external_Pa,mass_kg,area_m2,perimeter_m,"
    "hull_perimeter_m,d_eq_m,d_feret_m,major_m,minor_m,mean_tension_N,hoop_strain,kinetic_J,wall_elastic_J,"
    "water_balance_rel,max_speed_m_s,density_ratio_min,density_ratio_max,fluid_outside,"
    "plate_gap_m,plate_strain,plate_force_N,contact_length_m";

void row(std::ostream& o, const Measurements& m, bool end_line = true) {
    o << m.time_s << ',' << m.step << ',' << m.turgor_Pa << ',' << m.turgor_all_Pa << ',' << m.young_laplace_Pa << ','
      << m.osmotic_Pa << ',' << m.external_Pa << ',' << m.mass_kg << ',' << m.area_m2 << ',' << m.perimeter_m << ','
      << m.hull_perimeter_m << ',' << m.d_eq_m << ',' << m.d_feret_m << ',' << m.major_m << ',' << m.minor_m << ','
      << m.mean_tension_N << ',' << m.hoop_strain << ',' << m.kinetic_J << ',' << m.wall_elastic_J << ','
      << m.water_balance_rel << ',' << m.max_speed_m_s << ',' << m.density_ratio_min << ',' << m.density_ratio_max
      << ',' << m.fluid_outside << ',' << m.plate_gap_m << ',' << m.plate_strain << ',' << m.plate_force_N << ','
      << m.contact_length_m;
    if (end_line) o << '\n';
}

// A tissue's columns of timeseries.csv, after the cell's.
const char* kTissueColumns =
    ",cells_X_over_X0_mean,cells_X_over_X0_sd,cells_X_over_X0_min,cells_X_over_X0_max,cells_turgor_mean_Pa,"
    "cells_turgor_sd_Pa,cells_turgor_min_Pa,cells_turgor_max_Pa,cells_area_mean_m2,cells_area_sd_m2,cells_area_min_m2,"
    "cells_area_max_m2,inner_X_over_X0,surface_X_over_X0,inner_turgor_Pa,surface_turgor_Pa,inner_area_m2,"
    "surface_area_m2,outline_area_m2,space_area_m2,space_fraction,bonds_intact,bonds_broken,max_lamella_strain";

void tissueRow(std::ostream& o, const TissueReadout& t) {
    for (const Spread* s : {&t.moisture_ratio, &t.turgor_Pa, &t.area_m2})
        o << ',' << s->mean << ',' << s->sd << ',' << s->min << ',' << s->max;
    o << ',' << t.inner_moisture_ratio << ',' << t.surface_moisture_ratio << ',' << t.inner_turgor_Pa << ','
      << t.surface_turgor_Pa << ',' << t.inner_area_m2 << ',' << t.surface_area_m2 << ',' << t.outline_area_m2 << ','
      << t.space_area_m2 << ',' << t.space_fraction << ',' << t.bonds_intact << ',' << t.bonds_broken << ','
      << t.max_lamella_strain;
}

// JSON numbers: non-finite values are not JSON, write null.
std::string num(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream o;
    o.precision(17);
    o << v;
    return o.str();
}

std::string hex(std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

std::string quote(const std::string& s) {
    std::string r = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') r += '\\';
        if (c == '\n') {
            r += "\\n";
            continue;
        }
        r += c;
    }
    return r + "\"";
}
}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::string& path, bool tissue) : file_(path), tissue_(tissue) {
    file_.stream() << kColumns << (tissue ? kTissueColumns : "") << '\n';
}

void TimeseriesWriter::write(const Measurements& m, const TissueReadout* tissue) {
    auto& o = file_.stream();
    row(o, m, !tissue_);
    if (tissue_) {
        tissueRow(o, tissue ? *tissue : TissueReadout{});
        o << '\n';
    }
}

CellsWriter::CellsWriter(const std::string& path) : file_(path) {
    file_.stream() << "t_s,cell_id,surface,X_over_X0,water_kg,turgor_Pa,osmotic_Pa,young_laplace_Pa,area_m2,perimeter_m,"
                      "d_eq_m,d_feret_m,roundness,elongation,hoop_strain,max_bond_stretch,fluid_outside\n";
    file_.stream().precision(10);
}

void CellsWriter::write(const World& world, const std::vector<double>& fresh_cell_water_kg) {
    const std::vector<CellReading> cells = readCells(world, fresh_cell_water_kg);
    auto& o = file_.stream();
    for (std::size_t c = 0; c < cells.size(); ++c) {
        const Measurements& m = cells[c].m;
        o << m.time_s << ',' << c << ',' << (cells[c].surface ? 1 : 0) << ',' << cells[c].moisture_ratio << ','
          << m.mass_kg << ',' << m.turgor_Pa << ',' << cells[c].osmotic_Pa << ',' << m.young_laplace_Pa << ',' << m.area_m2 << ',' << m.perimeter_m << ',' << m.d_eq_m << ',' << m.d_feret_m
          << ',' << m.roundness << ',' << m.elongation << ',' << m.hoop_strain << ',' << m.max_bond_stretch << ','
          << m.fluid_outside << '\n';
    }
}

std::string stagesCsv(const std::vector<StageRecord>& records, double height_m) {
    std::ostringstream o;
    o.precision(17);
    o << "stage,label,start_s,end_s,wall_s,steady,fresh_reference,sweep_state," << kColumns
      << ",tension_over_PRH,spacing_m,fluid_area_m2,gap_layer_m2,area_balance,void_fraction,fluid_pieces,"
         "min_lobe_particles,necks,empty_lobes,circularity,roundness,elongation,compactness\n";
    for (const auto& r : records) {
        o << r.index + 1 << ',' << '"' << r.label << '"' << ',' << r.start_s << ',' << r.end_s << ',' << r.wall_s
          << ',' << (r.steady ? 1 : 0) << ',' << (r.fresh_reference ? 1 : 0) << ',' << (r.sweep_state ? 1 : 0) << ',';
        row(o, r.end);
        std::string line = o.str();
        line.pop_back();  // drop the newline row() wrote, to append one more column
        o.str("");
        o << line;
        const double radius = std::sqrt(r.end.area_m2 / 3.14159265358979323846);
        const double prh = r.end.turgor_Pa * radius * height_m;
        o << ',' << (prh != 0 ? r.end.mean_tension_N / prh : 0.0);
        const ShapeMetrics& sh = r.shape;
        o << ',' << sh.spacing_m << ',' << sh.fluid_area_m2 << ',' << sh.gap_layer_m2 << ',' << sh.area_balance << ','
          << sh.void_fraction << ',' << sh.fluid_pieces << ',' << sh.min_lobe_particles << ',' << sh.necks << ',' << sh.empty_lobes << ','
          << r.end.circularity << ',' << r.end.roundness << ',' << r.end.elongation << ',' << r.end.compactness << '\n';
    }
    return o.str();
}

std::string summaryJson(const Simulation& sim, const Protocol& protocol, const Measurements& m,
                        const HealthRecord& health, const RunInfo& info) {
    const StepBudget b = sim.stepBudget();
    std::ostringstream o;
    o << "{\n";
    o << "  \"scene\": " << quote(sim.scene().name) << ",\n";
    o << "  \"preset\": " << quote(sim.scene().preset) << ",\n";
    o << "  \"stop_reason\": " << quote(info.stop_reason) << ",\n";
    o << "  \"turgor_Pa\": " << num(m.turgor_Pa) << ",\n";
    o << "  \"turgor_all_particles_Pa\": " << num(m.turgor_all_Pa) << ",\n";
    o << "  \"young_laplace_Pa\": " << num(m.young_laplace_Pa) << ",\n";
    o << "  \"hoop_tension_N\": " << num(m.mean_tension_N) << ",\n";
    o << "  \"hoop_strain\": " << num(m.hoop_strain) << ",\n";
    o << "  \"osmotic_potential_Pa\": " << num(m.osmotic_Pa) << ",\n";
    o << "  \"external_potential_Pa\": " << num(m.external_Pa) << ",\n";
    o << "  \"mass_kg\": " << num(m.mass_kg) << ",\n";
    o << "  \"area_m2\": " << num(m.area_m2) << ",\n";
    o << "  \"perimeter_m\": " << num(m.perimeter_m) << ",\n";
    o << "  \"hull_perimeter_m\": " << num(m.hull_perimeter_m) << ",\n";
    o << "  \"d_eq_m\": " << num(m.d_eq_m) << ",\n";
    o << "  \"d_feret_m\": " << num(m.d_feret_m) << ",\n";
    o << "  \"major_m\": " << num(m.major_m) << ",\n";
    o << "  \"minor_m\": " << num(m.minor_m) << ",\n";
    o << "  \"kinetic_J\": " << num(m.kinetic_J) << ",\n";
    o << "  \"wall_elastic_J\": " << num(m.wall_elastic_J) << ",\n";
    o << "  \"water_balance_rel\": " << num(m.water_balance_rel) << ",\n";
    o << "  \"max_speed_m_s\": " << num(m.max_speed_m_s) << ",\n";
    o << "  \"fluid_outside\": " << m.fluid_outside << ",\n";
    o << "  \"wall_self_intersects\": " << (m.wall_self_intersects ? "true" : "false") << ",\n";
    if (sim.world().plates.engaged) {
        const PlateReadings& pl = sim.world().plates;
        o << "  \"plate_gap_m\": " << num(pl.gap_m) << ",\n";
        o << "  \"plate_contact_gap_m\": " << num(pl.contact_gap_m) << ",\n";
        o << "  \"plate_strain\": " << num(pl.strain()) << ",\n";
        o << "  \"plate_force_N\": " << num(pl.force_N()) << ",\n";
        o << "  \"plate_forces_N\": [" << num(pl.force_a_N) << ", " << num(pl.force_b_N) << "],\n";
        o << "  \"contact_length_m\": " << num(pl.contactLength_m()) << ",\n";
    }
    const FreshReference& fr = protocol.fresh();
    if (fr.valid) {
        o << "  \"X_over_X0\": " << num(m.mass_kg / fr.mass_kg) << ",\n";
        o << "  \"A_over_A0\": " << num(m.area_m2 / fr.area_m2) << ",\n";
        o << "  \"P_over_P0\": " << num(m.perimeter_m / fr.perimeter_m) << ",\n";
        o << "  \"Deq_over_D0\": " << num(m.d_eq_m / fr.d_eq_m) << ",\n";
    }
    if (isTissue(sim.world())) {
        const TissueReadout t = readTissue(sim.world(), readCells(sim.world(), protocol.freshCellWater()));
        auto spread = [&](const char* name, const Spread& s) {
            o << "    " << quote(name) << ": {\"mean\": " << num(s.mean) << ", \"sd\": " << num(s.sd)
              << ", \"min\": " << num(s.min) << ", \"max\": " << num(s.max) << "},\n";
        };
        o << "  \"tissue\": {\n";
        o << "    \"cells\": " << t.cells << ", \"surface_cells\": " << t.surface_cells
          << ", \"inner_cells\": " << t.inner_cells << ",\n";
        spread("X_over_X0", t.moisture_ratio);
        spread("turgor_Pa", t.turgor_Pa);
        spread("area_m2", t.area_m2);
        o << "    \"inner\": {\"X_over_X0\": " << num(t.inner_moisture_ratio) << ", \"turgor_Pa\": "
          << num(t.inner_turgor_Pa) << ", \"area_m2\": " << num(t.inner_area_m2) << "},\n";
        o << "    \"surface\": {\"X_over_X0\": " << num(t.surface_moisture_ratio) << ", \"turgor_Pa\": "
          << num(t.surface_turgor_Pa) << ", \"area_m2\": " << num(t.surface_area_m2) << "},\n";
        o << "    \"outline_area_m2\": " << num(t.outline_area_m2) << ",\n";
        o << "    \"space_area_m2\": " << num(t.space_area_m2) << ",\n";
        o << "    \"space_fraction\": " << num(t.space_fraction) << ",\n";
        o << "    \"bonds_intact\": " << t.bonds_intact << ",\n";
        o << "    \"bonds_broken\": " << t.bonds_broken << ",\n";
        o << "    \"max_lamella_strain\": " << num(t.max_lamella_strain) << "\n";
        o << "  },\n";
    }
    o << "  \"steady\": " << (info.steady ? "true" : "false") << ",\n";
    o << "  \"stages_completed\": " << protocol.records().size() << ",\n";
    o << "  \"steps\": " << sim.world().step << ",\n";
    o << "  \"sim_time_s\": " << num(sim.world().time_s) << ",\n";
    o << "  \"wall_time_s\": " << num(info.wall_time_s) << ",\n";
    o << "  \"dt_s\": " << num(b.dt_s) << ",\n";
    o << "  \"dt_limit_s\": " << num(b.limit_s) << ",\n";
    o << "  \"dt_limit_binding\": " << quote(b.binding) << ",\n";
    o << "  \"dt_limits\": {";
    for (std::size_t i = 0; i < b.limits.size(); ++i)
        o << (i ? ", " : "") << quote(b.limits[i].what) << ": " << num(b.limits[i].dt_s);
    o << "},\n";
    o << "  \"fluid_particles\": " << sim.world().fluid.size() << ",\n";
    o << "  \"wall_beads\": " << sim.world().wall.size() << ",\n";
    o << "  \"neighbour_rebuilds\": " << sim.neighbours().rebuilds() << ",\n";
    o << "  \"phases\": {";
    for (int p = 0; p < kPhaseCount; ++p)
        o << (p ? ", " : "") << quote(phaseName(static_cast<Phase>(p))) << ": " << num(sim.phaseSeconds()[static_cast<std::size_t>(p)]);
    o << "},\n";
    o << "  \"effects\": {";
    const auto& st = sim.effectStats();
    for (std::size_t i = 0; i < st.size(); ++i)
        o << (i ? "," : "") << "\n    " << quote(st[i].name) << ": {\"calls\": " << st[i].calls
          << ", \"seconds\": " << num(st[i].seconds) << "}";
    o << "\n  },\n";
    o << "  \"state_hash\": " << quote(hex(sim.stateHash())) << ",\n";
    o << "  \"health_checks\": " << health.checks << ",\n";
    o << "  \"health_worst_margin\": {";
    for (int i = 0; i < kMonitorCount; ++i)
        o << (i ? ", " : "") << quote(monitorName(static_cast<Monitor>(i))) << ": " << num(health.worst[static_cast<std::size_t>(i)]);
    o << "},\n";
    o << "  \"notes\": [";
    for (std::size_t i = 0; i < protocol.notes().size(); ++i) o << (i ? ", " : "") << quote(protocol.notes()[i]);
    o << "]\n}\n";
    return o.str();
}

}  // namespace cellsim

#include "engine/study/compression_study.hpp"

#include <sstream>

namespace cellsim {

CompressionStudy runCompressionStudy(Scene scene, const std::function<void(double, const std::string&)>& progress) {
    const std::size_t n_stages = scene.stages.size();
    Runner runner(std::move(scene));
    CompressionStudy study;
    bool was_engaged = false;
    std::size_t contact_stage = 0;
    while (runner.advance(RunTarget{-1, true})) {
        const Simulation& sim = runner.sim();
        const PlateReadings& p = sim.world().plates;
        const std::size_t stage = runner.protocol().stageIndex();
        if (progress && runner.protocol().justSampled())
            progress(static_cast<double>(stage) / static_cast<double>(n_stages),
                     stage < n_stages ? sim.scene().stages[stage].label : "");
        if (!p.engaged) {
            was_engaged = false;
            continue;
        }
        const Measurements& m = runner.last();
        if (!was_engaged) {
            // A new contact: its level is named by the stage that placed the plates.
            was_engaged = true;
            contact_stage = stage;
            CompressionLevel level;
            const std::string& label = sim.scene().stages[std::min(stage, n_stages - 1)].label;
            level.label = label.substr(0, label.find(':'));
            const FreshReference& fresh = runner.protocol().fresh();
            level.x_over_x0 = fresh.valid ? m.mass_kg / fresh.mass_kg : 1.0;
            level.contact_gap_m = p.contact_gap_m;
            study.levels.push_back(level);
        }
        CompressionRow r;
        r.level = static_cast<int>(study.levels.size()) - 1;
        r.x_over_x0 = study.levels.back().x_over_x0;
        r.loading = stage == contact_stage;
        r.t_s = m.time_s;
        r.gap_m = m.plate_gap_m;
        r.strain = m.plate_strain;
        r.plate_force_N = m.plate_force_N;
        r.turgor_Pa = m.turgor_Pa;
        r.contact_length_m = m.contact_length_m;
        r.area_m2 = m.area_m2;
        r.perimeter_m = m.perimeter_m;
        r.wall_elastic_J = m.wall_elastic_J;
        study.rows.push_back(r);
    }
    study.stages = runner.protocol().records();
    study.healthy = runner.healthy();
    study.failure = runner.failure().message;
    return study;
}

std::string compressionCsv(const CompressionStudy& study) {
    std::ostringstream o;
    o.precision(10);
    o << "level,label,X_over_X0,loading,t_s,gap_m,strain,plate_force_N,turgor_Pa,contact_length_m,area_m2,"
         "perimeter_m,wall_elastic_J\n";
    for (const CompressionRow& r : study.rows)
        o << r.level << ",\"" << study.levels[static_cast<std::size_t>(r.level)].label << "\"," << r.x_over_x0 << ','
          << (r.loading ? 1 : 0) << ',' << r.t_s << ',' << r.gap_m << ',' << r.strain << ',' << r.plate_force_N << ','
          << r.turgor_Pa << ',' << r.contact_length_m << ',' << r.area_m2 << ',' << r.perimeter_m << ','
          << r.wall_elastic_J << '\n';
    return o.str();
}

}  // namespace cellsim

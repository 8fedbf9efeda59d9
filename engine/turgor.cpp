#include "engine/turgor.hpp"

namespace cellsim {

double interiorTurgor(const World& world) {
    const auto& f = world.fluid;
    const bool have_flags = f.near_wall.size() == f.size();
    double pv = 0, v = 0, pv_all = 0, v_all = 0;
    for (std::size_t a = 0; a < f.size(); ++a) {
        const double vol = f.mass[a] / f.rho_pred[a];
        pv_all += vol * f.pressure[a];
        v_all += vol;
        if (have_flags && !f.near_wall[a]) {
            pv += vol * f.pressure[a];
            v += vol;
        }
    }
    if (v > 0) return pv / v;
    return v_all > 0 ? pv_all / v_all : 0.0;
}

}  // namespace cellsim

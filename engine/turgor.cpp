#include "engine/turgor.hpp"

#include "engine/worker_pool.hpp"

namespace cellsim {

namespace {

struct VolumeSums {
    double pv = 0, v = 0, pv_all = 0, v_all = 0;  // [Pa m^3], [m^3]: away from the wall, and of all particles
    VolumeSums operator+(const VolumeSums& o) const { return {pv + o.pv, v + o.v, pv_all + o.pv_all, v_all + o.v_all}; }
};

}  // namespace

double interiorTurgor(const World& world) {
    const auto& f = world.fluid;
    const bool have_flags = f.near_wall.size() == f.size();
    const VolumeSums s = WorkerPool::sumHalves<VolumeSums>(world.pool, f.size(), [&](std::size_t a) {
        const double vol = f.mass[a] / f.rho_pred[a];
        const double interior = have_flags && !f.near_wall[a] ? 1.0 : 0.0;
        return VolumeSums{interior * vol * f.pressure[a], interior * vol, vol * f.pressure[a], vol};
    });
    if (s.v > 0) return s.pv / s.v;
    return s.v_all > 0 ? s.pv_all / s.v_all : 0.0;
}

}  // namespace cellsim

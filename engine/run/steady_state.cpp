#include "engine/run/steady_state.hpp"

#include <algorithm>
#include <cmath>

namespace cellsim {

SteadyStateDetector::SteadyStateDetector(const ParamSet& t, bool exchange_on)
    : window_s_(t.real("window_s")), mass_tol_(t.real("mass_tolerance")), area_tol_(t.real("area_tolerance")),
      psi_tol_(t.real("potential_tolerance_Pa")), ke_ratio_(t.real("kinetic_ratio")),
      ke_floor_(t.real("kinetic_floor_J")), exchange_(exchange_on) {}

void SteadyStateDetector::serialize(StateArchive& ar) {
    ar.io(steady_);
    std::vector<double> flat;
    for (const Sample& s : window_) flat.insert(flat.end(), {s.t, s.mass, s.area});
    ar.io(flat);
    window_.clear();
    for (std::size_t i = 0; i + 2 < flat.size(); i += 3) window_.push_back({flat[i], flat[i + 1], flat[i + 2]});
}

bool SteadyStateDetector::add(const Measurements& m) {
    window_.push_back({m.time_s, m.mass_kg, m.area_m2});
    while (window_.size() > 2 && window_[1].t <= m.time_s - window_s_) window_.pop_front();
    steady_ = false;
    if (window_.empty() || m.time_s - window_.front().t < window_s_ * (1 - 1e-9)) return false;
    double mmin = window_.front().mass, mmax = mmin, amin = window_.front().area, amax = amin;
    for (const Sample& s : window_) {
        mmin = std::min(mmin, s.mass);
        mmax = std::max(mmax, s.mass);
        amin = std::min(amin, s.area);
        amax = std::max(amax, s.area);
    }
    const bool mass_ok = m.mass_kg <= 0 || (mmax - mmin) / m.mass_kg < mass_tol_;
    const bool area_ok = m.area_m2 <= 0 || (amax - amin) / m.area_m2 < area_tol_;
    const bool psi_ok = !exchange_ || std::abs(m.potential_gap_Pa) < psi_tol_;
    const bool ke_ok = m.kinetic_J < ke_ratio_ * m.wall_elastic_J || m.kinetic_J < ke_floor_;
    steady_ = mass_ok && area_ok && psi_ok && ke_ok;
    return steady_;
}

}  // namespace cellsim

// Middle lamella bonds between neighbouring cells of a tissue (TISSUE §T2). At set-up each wall bead a is bonded
// to the nearest bead b of another ring within ratio * g (g = t_w + t_ml, the bead lines' gap). With d = x_b - x_a,
// t the unit tangent of a's wall (x_next(a) - x_prev(a))/|..| and s = d . t its slide along that wall:
//   U = 1/2 k_n (|d| - |d_0|)^2 + 1/2 k_t (s - s_0)^2,   k_n = E_ml l0 H / t_ml,   k_t = G_ml l0 H / t_ml
// a central spring against opening and closing, and a spring against the walls sliding past each other, both
// from U (so they conserve energy, momentum and angular momentum: s is unchanged by a rotation); the slide's
// gradient also acts on a's two neighbours through t. Dashpots c = 2 zeta sqrt(k m_w / 2) damp the relative
// velocity along d and along t. The bonds live in World::lamella_bonds (the snapshot, the outputs and
// lamella_failure read them); a broken one acts no more.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/effects/effects.hpp"

namespace cellsim::effects {
namespace {

// The ring (cell) each bead belongs to.
std::vector<std::uint32_t> ringOfBead(const WallState& w) {
    std::vector<std::uint32_t> ring(w.size());
    for (std::size_t r = 0; r < w.rings(); ++r)
        for (std::size_t k = w.ringBegin(r); k < w.ringEnd(r); ++k) ring[k] = static_cast<std::uint32_t>(r);
    return ring;
}

class LamellaBonds final : public Effect {
public:
    using Effect::Effect;
    void configure(World& world) override {
        const auto& w = world.wall;
        const double t_ml = world.lamella_thickness_m;
        double l0 = 0;
        for (double l : w.rest_length_m) l0 += l / static_cast<double>(w.size());
        k_n_N_m_ = t_ml > 0 ? params_.real("modulus_Pa") * l0 * world.height_m / t_ml : 0.0;
        k_t_N_m_ = t_ml > 0 ? params_.real("shear_modulus_Pa") * l0 * world.height_m / t_ml : 0.0;
        zeta_ = params_.real("damping_ratio");
        // The bonds are formed once, from the walls at set-up (configure runs again after parameter changes).
        if (!formed_) formBonds(world, params_.real("bond_radius_ratio") * (world.wall_thickness_m + t_ml));
        formed_ = true;
        publishBonds(world);
        world.updateCellContacts();
    }
    void run(Phase, World& world) override {
        auto& w = world.wall;
        // The dashpots from the bead mass in force now (wall_mass_scaling may change it after configure).
        const double c_n_N_s_m = 2.0 * zeta_ * std::sqrt(k_n_N_m_ * 0.5 * w.bead_mass_kg);
        const double c_t_N_s_m = 2.0 * zeta_ * std::sqrt(k_t_N_m_ * 0.5 * w.bead_mass_kg);
        double energy = 0;
        for (const World::LamellaBond& bond : world.lamella_bonds) {
            if (bond.broken) continue;
            const std::size_t a = bond.a, b = bond.b, ap = w.next(a), am = w.prev(a);
            const double dx = w.x[b] - w.x[a], dy = w.y[b] - w.y[a];
            const double r = std::sqrt(dx * dx + dy * dy);
            const double ux = w.x[ap] - w.x[am], uy = w.y[ap] - w.y[am];
            const double L = std::sqrt(ux * ux + uy * uy);
            if (r == 0 || L == 0) continue;
            const double ex = dx / r, ey = dy / r, tx = ux / L, ty = uy / L;
            const double nx = ty, ny = -tx;  // a's wall normal (outward for a counter-clockwise ring)
            const double dvx = w.vx_pred[b] - w.vx_pred[a], dvy = w.vy_pred[b] - w.vy_pred[a];
            // Normal: central spring and dashpot, force on b along e.
            const double stretch = r - bond.rest_m;
            const double fn = -k_n_N_m_ * stretch - c_n_N_s_m * (dvx * ex + dvy * ey);
            // Tangential: slide s along a's wall; force on b along t, and on a's neighbours along n.
            const double s = dx * tx + dy * ty, d_n = dx * nx + dy * ny;
            const double slide = s - bond.slide0_m;
            const double ft = -k_t_N_m_ * slide - c_t_N_s_m * (dvx * tx + dvy * ty);
            const double fnb = -k_t_N_m_ * slide * d_n / L;  // on next(a); minus it on prev(a)
            w.fx[b] += fn * ex + ft * tx;
            w.fy[b] += fn * ey + ft * ty;
            w.fx[a] -= fn * ex + ft * tx;
            w.fy[a] -= fn * ey + ft * ty;
            w.fx[ap] += fnb * nx;
            w.fy[ap] += fnb * ny;
            w.fx[am] -= fnb * nx;
            w.fy[am] -= fnb * ny;
            energy += 0.5 * k_n_N_m_ * stretch * stretch + 0.5 * k_t_N_m_ * slide * slide;
        }
        world.wall_elastic_energy_J += energy;
    }
    StepLimit stepLimit(const World& world) const override {
        // The stiffer bond spring on the reduced mass m_w/2 of its two beads: 2/omega (MODEL §5.3).
        const double k = std::max(k_n_N_m_, k_t_N_m_);
        if (k <= 0 || world.lamella_bonds.empty()) return {};
        return {2.0 / std::sqrt(2.0 * k / world.wall.bead_mass_kg), "lamella bond 2/omega"};
    }
    void serializeState(StateArchive& ar) override {
        ar.io(a_);
        ar.io(b_);
        ar.io(rest_m_);
        ar.io(slide0_m_);
        if (!ar.saving() && (b_.size() != a_.size() || rest_m_.size() != a_.size() || slide0_m_.size() != a_.size()))
            ar.fail("lamella bonds: arrays of different lengths");
    }

private:
    // The formed bonds into the world's list; a list that already holds them keeps its broken flags
    // (lamella_failure's record, which that effect's configure writes again after a load).
    void publishBonds(World& world) const {
        auto& list = world.lamella_bonds;
        bool same = list.size() == a_.size();
        for (std::size_t q = 0; same && q < a_.size(); ++q) same = list[q].a == a_[q] && list[q].b == b_[q];
        if (same) return;
        list.assign(a_.size(), World::LamellaBond{});
        for (std::size_t q = 0; q < a_.size(); ++q) list[q] = {a_[q], b_[q], rest_m_[q], slide0_m_[q], false};
    }

    // Bead a to the nearest bead of another ring within reach_m; each pair once (a < b, both nearest-first).
    void formBonds(const World& world, double reach_m) {
        const auto& w = world.wall;
        const std::vector<std::uint32_t> ring = ringOfBead(w);
        for (std::size_t a = 0; a < w.size(); ++a) {
            std::size_t best = a;
            double best2 = reach_m * reach_m;
            for (std::size_t b = 0; b < w.size(); ++b) {
                if (ring[b] == ring[a]) continue;
                const double dx = w.x[b] - w.x[a], dy = w.y[b] - w.y[a];
                if (dx * dx + dy * dy <= best2) {
                    best2 = dx * dx + dy * dy;
                    best = b;
                }
            }
            if (best == a || best < a) continue;  // none in reach, or the pair is b's (formed from b's side)
            const double dx = w.x[best] - w.x[a], dy = w.y[best] - w.y[a];
            const double ux = w.x[w.next(a)] - w.x[w.prev(a)], uy = w.y[w.next(a)] - w.y[w.prev(a)];
            const double L = std::sqrt(ux * ux + uy * uy);
            a_.push_back(static_cast<std::uint32_t>(a));
            b_.push_back(static_cast<std::uint32_t>(best));
            rest_m_.push_back(std::sqrt(dx * dx + dy * dy));
            slide0_m_.push_back(L > 0 ? (dx * ux + dy * uy) / L : 0.0);
        }
    }

    double k_n_N_m_ = 0, k_t_N_m_ = 0, zeta_ = 0;
    bool formed_ = false;
    // The bonds as formed (the state this effect saves): bonded beads (a < b), |d| and s at set-up [m].
    std::vector<std::uint32_t> a_, b_;
    std::vector<double> rest_m_, slide0_m_;
};

const std::vector<ParamSpec>& specs() {
    static const std::vector<ParamSpec> s = {
        realParam("modulus_Pa", "Pa", 1e6, 0.0, 1e9,
                  "middle lamella Young's modulus E_ml (TISSUE §T2: ~1 MPa, a soft pectin gel; scan 0.1-10 MPa)", true),
        realParam("shear_modulus_Pa", "Pa", 1e6 / 3.0, 0.0, 1e9,
                  "middle lamella shear modulus G_ml (E_ml/3 for an incompressible gel)", true),
        realParam("damping_ratio", "1", 1.0, 0.0, 10.0,
                  "bond dashpots as a fraction of critical damping of the bond on m_w/2 (1: the gel does not ring)"),
        realParam("bond_radius_ratio", "1", 1.05, 0.5, 2.0,
                  "bond facing beads within ratio * (t_w + t_ml) at set-up (TISSUE §T2: 1.05; larger bridges the "
                  "junction voids)"),
    };
    return s;
}

}  // namespace

EffectInfo lamellaBondsInfo() {
    return {"lamella_bonds",
            "middle lamella: springs and dashpots between facing wall beads of neighbouring cells (TISSUE §T2)",
            phaseBit(Phase::Forces), specs(), [](ParamSet ps) { return std::make_unique<LamellaBonds>(std::move(ps)); }};
}

}  // namespace cellsim::effects

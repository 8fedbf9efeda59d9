#include "engine/step/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/worker_pool.hpp"

namespace cellsim {

void updateVirtualBeads(World& world) {
    const auto& w = world.wall;
    auto& v = world.virt;
    const std::size_t n = w.size();
    v.x.resize(n);
    v.y.resize(n);
    v.vx.resize(n);
    v.vy.resize(n);
    v.fx.assign(n, 0.0);
    v.fy.assign(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t k1 = w.next(k);
        v.x[k] = 0.5 * (w.x[k] + w.x[k1]);
        v.y[k] = 0.5 * (w.y[k] + w.y[k1]);
        v.vx[k] = 0.5 * (w.vx_pred[k] + w.vx_pred[k1]);
        v.vy[k] = 0.5 * (w.vy_pred[k] + w.vy_pred[k1]);
    }
}

void NeighbourSearch::serialize(StateArchive& ar, World& world) {
    ar.io(valid_);
    ar.io(rebuilds_);
    ar.io(built_h_m_);
    ar.io(skin_m_);
    for (auto* v : {&fluid_x0_, &fluid_y0_, &wall_x0_, &wall_y0_}) ar.io(*v);
    if (ar.saving()) return;
    near_pairs_stale_ = true;  // the loaded contact pairs
    // The blocks are rebuilt from what was read: refuse what the build could never have saved.
    if (!valid_ || !world.request.fluid_blocks || fluid_x0_.size() != world.fluid.size()) return;
    if (!(std::isfinite(built_h_m_) && built_h_m_ > 0) || fluid_y0_.size() != fluid_x0_.size())
        ar.fail("neighbour list reference: bad smoothing length or position arrays");
    constexpr double kFar_m = 1e6;  // any real position is within metres; this keeps the band arithmetic finite
    for (std::size_t a = 0; a < fluid_x0_.size(); ++a)
        if (!(std::abs(fluid_x0_[a]) < kFar_m && std::abs(fluid_y0_[a]) < kFar_m))
            ar.fail("neighbour list reference: position of fluid particle " + std::to_string(a) +
                    " not finite or beyond 1e6 m");
    buildFluidBlocks(world);
}

void NeighbourSearch::buildFluidBlocks(World& world) {
        // Band height 1.25 h (about 1.5 lattice spacings at h = 1.2 Delta): the fewest evaluated lanes per pair
    // within 2h of the heights tried (docs/performance.md).
    // The reach is the Verlet list's, 2h + skin, so no pair within 2h is missing before the next rebuild.
    constexpr double kBandHeightPerH = 1.25;
    // A tissue's cells are laid out side by side along x, kCellSeparation_m apart (the pair pass places them
    // the same way), so no two cells' fluids are ever within the cutoff of each other (TISSUE §T2).
    const std::vector<double>* x0 = &fluid_x0_;
    if (!world.fluid.cell.empty()) {
        separated_x_.resize(fluid_x0_.size());
        for (std::size_t a = 0; a < fluid_x0_.size(); ++a)
            separated_x_[a] = fluid_x0_[a] + FluidPairBlocks::kCellSeparation_m * world.fluid.cell[a];
        x0 = &separated_x_;
    }
    block_builder_.build(*x0, fluid_y0_, 2.0 * built_h_m_ + skin_m_, kBandHeightPerH * built_h_m_, world.pool,
                         world.fluid_blocks);
}

void NeighbourSearch::update(World& world) {
    updateVirtualBeads(world);
    // On two threads the near-wall flags are set in the same parallel pass as the displacement check, from the
    // current lists; a rebuild (rare) then sets them again from the new ones.
    const bool flag_in_check = world.request.contact_pairs && splitNearWall(world) && !near_pairs_stale_;
    const bool rebuild_now = !valid_ || world.smoothing_length_m != built_h_m_ || movedTooFar(world, flag_in_check);
    if (rebuild_now) rebuild(world);
    if (world.request.fluid_pairs) refreshFluidPairs(world);
    if (world.request.contact_pairs && (rebuild_now || !flag_in_check)) refreshNearWall(world);
}

bool NeighbourSearch::splitNearWall(const World& world) {
    return WorkerPool::splitsHalves(world.pool, world.fluid.size());
}

bool NeighbourSearch::movedTooFar(World& world, bool flag_near_wall) {
    // A virtual bead moves by at most the larger displacement of its two end beads, so checking the beads
    // covers it.
    const double limit2 = 0.25 * skin_m_ * skin_m_;
    const auto& f = world.fluid;
    if (f.size() != fluid_x0_.size() || world.wall.size() != wall_x0_.size()) return true;
    const auto& w = world.wall;
    for (std::size_t k = 0; k < w.size(); ++k) {
        const double dx = w.x[k] - wall_x0_[k], dy = w.y[k] - wall_y0_[k];
        if (dx * dx + dy * dy > limit2) return true;
    }
    // Split like the per-particle loops (each thread reads the positions it wrote); any order finds the same.
    bool moved[2] = {false, false};
    WorkerPool::forHalves(world.pool, f.size(), [&](int l) {
        // A local flag, written to moved[l] once: the two flags share a cache line.
        bool far = false;
        const std::size_t a1 = l == 0 ? f.size() / 2 : f.size();
        for (std::size_t a = l == 0 ? 0 : f.size() / 2; a < a1 && !far; ++a) {
            const double dx = f.x[a] - fluid_x0_[a], dy = f.y[a] - fluid_y0_[a];
            far = dx * dx + dy * dy > limit2;
        }
        moved[l] = far;
        if (flag_near_wall && !far) flagNearWallHalf(world, l);
    });
    return moved[0] || moved[1];
}

namespace {

// Positions must be finite and within a generous box around the wall (1000 wall radii), or the grid below
// would need absurd memory: such a state is reported as a fault with the offending particles.
void checkIndexable(const World& world) {
    double reach = 0;
    for (std::size_t k = 0; k < world.wall.size(); ++k) reach = std::max(reach, std::hypot(world.wall.x[k], world.wall.y[k]));
    const double limit = 1000.0 * std::max(reach, 1e-6);
    std::vector<std::uint32_t> bad_f, bad_w;
    const auto& f = world.fluid;
    for (std::uint32_t a = 0; a < f.size(); ++a)
        if (!(std::abs(f.x[a]) < limit && std::abs(f.y[a]) < limit)) bad_f.push_back(a);
    for (std::uint32_t k = 0; k < world.wall.size(); ++k)
        if (!(std::isfinite(world.wall.x[k]) && std::isfinite(world.wall.y[k]))) bad_w.push_back(k);
    if (!bad_f.empty() || !bad_w.empty())
        throw NumericalFault(std::to_string(bad_f.size()) + " fluid particles and " + std::to_string(bad_w.size()) +
                                 " wall beads left the domain or became non-finite",
                             bad_f, bad_w);
}

}  // namespace

void NeighbourSearch::rebuild(World& world) {
    checkIndexable(world);
    ++rebuilds_;
    near_pairs_stale_ = true;
    valid_ = true;
    built_h_m_ = world.smoothing_length_m;
    const auto& f = world.fluid;
    fluid_x0_ = f.x;
    fluid_y0_ = f.y;
    wall_x0_ = world.wall.x;
    wall_y0_ = world.wall.y;

    const double fluid_cut = 2.0 * world.smoothing_length_m;
    const double contact_cut = std::max(world.request.contact_cutoff_m, fluid_cut);
    const bool fluid_list = world.request.fluid_pairs;
    if (fluid_list || world.request.contact_pairs) {
        // One grid of fluid particles serves both searches; cell size = the larger cutoff plus skin.
        double cell = std::max(fluid_list ? fluid_cut : 0.0,
                                     world.request.contact_pairs ? contact_cut : 0.0) + skin_m_;
        double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
        if (f.size() > 0) {
            xmin = *std::min_element(f.x.begin(), f.x.end());
            xmax = *std::max_element(f.x.begin(), f.x.end());
            ymin = *std::min_element(f.y.begin(), f.y.end());
            ymax = *std::max_element(f.y.begin(), f.y.end());
        }
        // Bound the grid to a few cells per particle: a cell larger than the cutoff loses no pair, and a fluid
        // spread thin (or an h that has shrunk a hundredfold with extreme drying) must not ask for gigabytes.
        const double max_cells = 4.0 * static_cast<double>(f.size()) + 1024.0;
        const double span_x = xmax - xmin, span_y = ymax - ymin;
        if ((span_x / cell + 1) * (span_y / cell + 1) > max_cells)
            cell = std::max(cell, std::sqrt(span_x * span_y / max_cells) + std::max(span_x, span_y) / max_cells);
        cell_m_ = cell;
        grid_x0_ = xmin;
        grid_y0_ = ymin;
        nx_ = std::max(1, static_cast<int>(std::floor((xmax - xmin) / cell)) + 1);
        ny_ = std::max(1, static_cast<int>(std::floor((ymax - ymin) / cell)) + 1);
        const std::size_t ncell = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
        cell_start_.assign(ncell + 1, 0);
        particle_cell_.resize(f.size());
        for (std::size_t a = 0; a < f.size(); ++a) {
            const int cx = std::clamp(static_cast<int>((f.x[a] - xmin) / cell), 0, nx_ - 1);
            const int cy = std::clamp(static_cast<int>((f.y[a] - ymin) / cell), 0, ny_ - 1);
            particle_cell_[a] = static_cast<std::uint32_t>(cy * nx_ + cx);
            ++cell_start_[particle_cell_[a] + 1];
        }
        for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
        cell_particles_.resize(f.size());
        std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t a = 0; a < f.size(); ++a) cell_particles_[fill[particle_cell_[a]]++] = static_cast<std::uint32_t>(a);
    }
    if (fluid_list) buildFluidPairs(world, fluid_cut + skin_m_);
    if (world.request.fluid_blocks) buildFluidBlocks(world);
    if (world.request.contact_pairs)
        buildContactPairs(world, contact_cut + skin_m_, world.request.contact_cutoff_m + skin_m_);
    if (world.request.wall_pairs) buildWallPairs(world, world.request.wall_cutoff_m + skin_m_);
}

void NeighbourSearch::buildFluidPairs(World& world, double cutoff_m) {
    // Only effects that need stored pairs (XSPH, Shepard density) ask for the list; the fused pair pass reads
    // the pair blocks, found without it.
    auto& p = world.fluid_pairs;
    p.list_i.clear();
    p.list_j.clear();
    const auto& f = world.fluid;
    const double c2 = cutoff_m * cutoff_m;
    // Half stencil: own cell (j > i) and four of the eight neighbour cells, so each pair appears once.
    static constexpr int kStencil[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};
    for (int cy = 0; cy < ny_; ++cy) {
        for (int cx = 0; cx < nx_; ++cx) {
            const std::uint32_t c = static_cast<std::uint32_t>(cy * nx_ + cx);
            for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
                const std::uint32_t a = cell_particles_[s];
                for (std::uint32_t t = s + 1; t < cell_start_[c + 1]; ++t) {
                    const std::uint32_t b = cell_particles_[t];
                    if (!f.cell.empty() && f.cell[a] != f.cell[b]) continue;  // fluids of two cells never pair
                    const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
                    if (dx * dx + dy * dy < c2) {
                        p.list_i.push_back(std::min(a, b));
                        p.list_j.push_back(std::max(a, b));
                    }
                }
                for (const auto& st : kStencil) {
                    const int ox = cx + st[0], oy = cy + st[1];
                    if (ox < 0 || ox >= nx_ || oy >= ny_) continue;
                    const std::uint32_t o = static_cast<std::uint32_t>(oy * nx_ + ox);
                    for (std::uint32_t t = cell_start_[o]; t < cell_start_[o + 1]; ++t) {
                        const std::uint32_t b = cell_particles_[t];
                        if (!f.cell.empty() && f.cell[a] != f.cell[b]) continue;
                        const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
                        if (dx * dx + dy * dy < c2) {
                            p.list_i.push_back(std::min(a, b));
                            p.list_j.push_back(std::max(a, b));
                        }
                    }
                }
            }
        }
    }
    // Size the active arrays for the whole list once per rebuild: the per-step refresh fills a prefix.
    p.count = 0;
    const std::size_t n = p.list_i.size();
    for (auto* v : {&p.i, &p.j}) v->resize(n);
    for (auto* v : {&p.dx, &p.dy, &p.r2, &p.grad}) v->resize(n);
    p.w.resize(world.request.kernel_values ? n : 0);
}

void NeighbourSearch::buildContactPairs(World& world, double cutoff_m, double force_cutoff_m) {
    const auto& f = world.fluid;
    auto& p = world.contact_pairs;
    const double c2 = cutoff_m * cutoff_m;
    const double force2 = std::min(force_cutoff_m, cutoff_m) * std::min(force_cutoff_m, cutoff_m);
    const std::size_t nw = world.wall.size();
    // The centres in two halves (the wall beads, then the virtual beads), each half's pairs found on one thread
    // and joined in centre order below: the same list as one pass over the centres.
    auto search = [&](int lane) {
        ContactLane& out = contact_lane_[lane];
        for (auto* v : {&out.force_fluid, &out.force_centre, &out.near_fluid, &out.near_centre}) v->clear();
        for (std::size_t c = lane == 0 ? 0 : nw; c < (lane == 0 ? nw : 2 * nw); ++c) {
            const double cxm = c < nw ? world.wall.x[c] : world.virt.x[c - nw];
            const double cym = c < nw ? world.wall.y[c] : world.virt.y[c - nw];
            // Centres outside the fluid grid still find particles in the clamped border cells: the grid
            // spans the fluid's bounding box, so clamping loses nothing within one cell of it.
            const int gx = static_cast<int>(std::floor((cxm - grid_x0_) / cell_m_));
            const int gy = static_cast<int>(std::floor((cym - grid_y0_) / cell_m_));
            for (int oy = gy - 1; oy <= gy + 1; ++oy) {
                if (oy < 0 || oy >= ny_) continue;
                for (int ox = gx - 1; ox <= gx + 1; ++ox) {
                    if (ox < 0 || ox >= nx_) continue;
                    const std::uint32_t o = static_cast<std::uint32_t>(oy * nx_ + ox);
                    for (std::uint32_t t = cell_start_[o]; t < cell_start_[o + 1]; ++t) {
                        const std::uint32_t a = cell_particles_[t];
                        const double dx = f.x[a] - cxm, dy = f.y[a] - cym;
                        const double d2 = dx * dx + dy * dy;
                        if (d2 < force2) {
                            out.force_fluid.push_back(a);
                            out.force_centre.push_back(static_cast<std::uint32_t>(c));
                        } else if (d2 < c2) {
                            out.near_fluid.push_back(a);
                            out.near_centre.push_back(static_cast<std::uint32_t>(c));
                        }
                    }
                }
            }
        }
    };
    WorkerPool::forHalves(world.pool, f.size(), search);
    // The contact force loops over the first part only: with r_c = 6 um and 2h = 13.6 um (fresh_cell) it is
    // about a quarter of the list.
    const ContactLane &a = contact_lane_[0], &b = contact_lane_[1];
    p.force_count = a.force_fluid.size() + b.force_fluid.size();
    p.fluid.clear();
    p.centre.clear();
    for (const auto* v : {&a.force_fluid, &b.force_fluid, &a.near_fluid, &b.near_fluid})
        p.fluid.insert(p.fluid.end(), v->begin(), v->end());
    for (const auto* v : {&a.force_centre, &b.force_centre, &a.near_centre, &b.near_centre})
        p.centre.insert(p.centre.end(), v->begin(), v->end());
}

void NeighbourSearch::buildWallPairs(World& world, double cutoff_m) {
    const auto& w = world.wall;
    auto& p = world.wall_pairs;
    const std::size_t n = w.size();
    const double c2 = cutoff_m * cutoff_m;
    // A cell grid of the beads (cell side >= the cutoff, so a bead's partners lie in its 3 x 3 cells): a tissue
    // has thousands of beads, and a direct double loop would grow with their square. Each bead's partners
    // above it are sorted, so the list is the one a double loop over k < l gives: (k, l) in ascending order.
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
    if (n > 0) {
        const auto [xlo, xhi] = std::minmax_element(w.x.begin(), w.x.end());
        const auto [ylo, yhi] = std::minmax_element(w.y.begin(), w.y.end());
        xmin = *xlo;
        xmax = *xhi;
        ymin = *ylo;
        ymax = *yhi;
    }
    double cell = cutoff_m;
    // At most a few cells per bead, as the fluid grid: a larger cell loses no pair.
    const double max_cells = 4.0 * static_cast<double>(n) + 1024.0;
    const double span_x = xmax - xmin, span_y = ymax - ymin;
    if ((span_x / cell + 1) * (span_y / cell + 1) > max_cells)
        cell = std::max(cell, std::sqrt(span_x * span_y / max_cells) + std::max(span_x, span_y) / max_cells);
    const int nx = std::max(1, static_cast<int>(std::floor(span_x / cell)) + 1);
    const int ny = std::max(1, static_cast<int>(std::floor(span_y / cell)) + 1);
    const std::size_t ncell = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    wall_cell_start_.assign(ncell + 1, 0);
    wall_bead_cell_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const int cx = std::clamp(static_cast<int>((w.x[k] - xmin) / cell), 0, nx - 1);
        const int cy = std::clamp(static_cast<int>((w.y[k] - ymin) / cell), 0, ny - 1);
        wall_bead_cell_[k] = static_cast<std::uint32_t>(cy * nx + cx);
        ++wall_cell_start_[wall_bead_cell_[k] + 1];
    }
    for (std::size_t c = 0; c < ncell; ++c) wall_cell_start_[c + 1] += wall_cell_start_[c];
    wall_cell_beads_.resize(n);
    {
        std::vector<std::uint32_t> fill(wall_cell_start_.begin(), wall_cell_start_.end() - 1);
        for (std::size_t k = 0; k < n; ++k) wall_cell_beads_[fill[wall_bead_cell_[k]]++] = static_cast<std::uint32_t>(k);
    }
    // The lanes take the beads below and above n/2 (each bead's search costs about the same) and are joined in
    // k order.
    const std::size_t split = n / 2;
    auto search = [&](int lane) {
        std::vector<std::uint32_t>&kk = wall_lane_k_[lane], &ll = wall_lane_l_[lane];
        std::vector<std::uint32_t>& found = wall_found_[lane];
        kk.clear();
        ll.clear();
        for (std::size_t k = lane == 0 ? 0 : split; k < (lane == 0 ? split : n); ++k) {
            const int cx = static_cast<int>(wall_bead_cell_[k] % static_cast<std::uint32_t>(nx));
            const int cy = static_cast<int>(wall_bead_cell_[k] / static_cast<std::uint32_t>(nx));
            found.clear();
            for (int oy = std::max(0, cy - 1); oy <= std::min(ny - 1, cy + 1); ++oy)
                for (int ox = std::max(0, cx - 1); ox <= std::min(nx - 1, cx + 1); ++ox) {
                    const std::size_t o = static_cast<std::size_t>(oy) * static_cast<std::size_t>(nx) +
                                          static_cast<std::size_t>(ox);
                    for (std::uint32_t t = wall_cell_start_[o]; t < wall_cell_start_[o + 1]; ++t) {
                        const std::uint32_t l = wall_cell_beads_[t];
                        if (l <= k) continue;
                        if (l == w.next(k) || k == w.next(l)) continue;  // bonded along a ring (also its closure)
                        const double dx = w.x[k] - w.x[l], dy = w.y[k] - w.y[l];
                        if (dx * dx + dy * dy < c2) found.push_back(l);
                    }
                }
            std::sort(found.begin(), found.end());
            for (std::uint32_t l : found) {
                kk.push_back(static_cast<std::uint32_t>(k));
                ll.push_back(l);
            }
        }
    };
    WorkerPool::forHalves(world.pool, world.fluid.size(), search);
    p.k.assign(wall_lane_k_[0].begin(), wall_lane_k_[0].end());
    p.k.insert(p.k.end(), wall_lane_k_[1].begin(), wall_lane_k_[1].end());
    p.l.assign(wall_lane_l_[0].begin(), wall_lane_l_[0].end());
    p.l.insert(p.l.end(), wall_lane_l_[1].begin(), wall_lane_l_[1].end());
}

namespace {

// Refreshes the active pairs for one kernel type (a template, so the kernel's branch is resolved once).
template <KernelType K, bool WithW>
std::size_t refreshPairs(const FluidState& f, FluidPairs& p, double h) {
    const double support2 = 4.0 * h * h;
    const KernelEvaluator kernel(K, h);
    const std::size_t n = p.list_i.size();
    std::size_t active = 0;
    for (std::size_t q = 0; q < n; ++q) {
        const std::uint32_t a = p.list_i[q], b = p.list_j[q];
        const double dx = f.x[a] - f.x[b], dy = f.y[a] - f.y[b];
        const double r2 = dx * dx + dy * dy;
        if (r2 >= support2) continue;  // a skin pair: not inside the support this step
        const KernelValue kv = kernel.evaluate<K>(std::sqrt(r2));
        p.i[active] = a;
        p.j[active] = b;
        p.dx[active] = dx;
        p.dy[active] = dy;
        p.r2[active] = r2;
        if constexpr (WithW) p.w[active] = kv.w;
        p.grad[active] = kv.grad_factor;
        ++active;
    }
    return active;
}

template <bool WithW>
std::size_t refreshPairsFor(KernelType k, const FluidState& f, FluidPairs& p, double h) {
    switch (k) {
    case KernelType::CubicSpline: return refreshPairs<KernelType::CubicSpline, WithW>(f, p, h);
    case KernelType::WendlandC2: return refreshPairs<KernelType::WendlandC2, WithW>(f, p, h);
    case KernelType::Quartic: break;
    }
    return refreshPairs<KernelType::Quartic, WithW>(f, p, h);
}

}  // namespace

void NeighbourSearch::refreshFluidPairs(World& world) const {
    // Keep only the pairs inside the support now, so that every effect's pair loop skips the skin pairs.
    auto& p = world.fluid_pairs;
    const double h = world.smoothing_length_m;
    p.count = world.request.kernel_values ? refreshPairsFor<true>(world.kernel, world.fluid, p, h)
                                          : refreshPairsFor<false>(world.kernel, world.fluid, p, h);
}

namespace {
// Flags particle a when centre c lies within 2h (a flag does not depend on the order the pairs are visited in);
// a particle already flagged by a nearer centre is skipped.
inline void flagPair(World& world, double lim2, std::uint32_t a, std::uint32_t c) {
    auto& f = world.fluid;
    if (f.near_wall[a]) return;
    const std::size_t nw = world.wall.size();
    const double cx = c < nw ? world.wall.x[c] : world.virt.x[c - nw];
    const double cy = c < nw ? world.wall.y[c] : world.virt.y[c - nw];
    const double dx = f.x[a] - cx, dy = f.y[a] - cy;
    if (dx * dx + dy * dy < lim2) f.near_wall[a] = 1;
}
}  // namespace

void NeighbourSearch::flagNearWallHalf(World& world, int half) const {
    auto& f = world.fluid;
    const double lim = 2.0 * world.smoothing_length_m;
    const std::uint32_t n = static_cast<std::uint32_t>(f.size());
    const std::uint32_t first = half == 0 ? 0 : n / 2, last = half == 0 ? n / 2 : n;
    std::fill(f.near_wall.begin() + first, f.near_wall.begin() + last, std::uint8_t{0});
    for (const std::uint32_t a : near_always_[half]) f.near_wall[a] = 1;
    for (const NearPair& q : near_pairs_[half]) flagPair(world, lim * lim, q.fluid, q.centre);
}

void NeighbourSearch::splitNearPairs(const World& world, int half) {
    // A pair that was closer than 2h - skin at the build stays within 2h until the next rebuild (each end moves
    // at most skin/2 before one, a virtual bead as its two beads): its particle is flagged without a test, and its
    // other pairs are dropped. The factor below 1 keeps the bound strict through the round-off of these
    // distances (1e-16), so the flags are the ones the test of every pair gives.
    const auto& f = world.fluid;
    const auto& w = world.wall;
    const auto& p = world.contact_pairs;
    const std::uint32_t n = static_cast<std::uint32_t>(f.size());
    const std::uint32_t first = half == 0 ? 0 : n / 2, last = half == 0 ? n / 2 : n;
    const std::size_t nw = w.size();
    const double inner = 2.0 * world.smoothing_length_m - skin_m_;
    const bool have_reference =
        valid_ && fluid_x0_.size() == f.size() && wall_x0_.size() == nw && world.smoothing_length_m == built_h_m_;
    const double always2 = have_reference && inner > 0 ? inner * inner * (1.0 - 1e-9) : -1.0;
    std::vector<NearPair>& mine = near_pairs_[half];
    std::vector<std::uint32_t>& always = near_always_[half];
    mine.clear();
    always.clear();
    for (std::size_t q = 0; q < p.fluid.size(); ++q) {
        const std::uint32_t a = p.fluid[q], c = p.centre[q];
        if (a < first || a >= last) continue;
        if (always2 > 0) {
            double cx, cy;
            if (c < nw) {
                cx = wall_x0_[c];
                cy = wall_y0_[c];
            } else {
                const std::size_t k = c - nw, k1 = w.next(k);
                cx = 0.5 * (wall_x0_[k] + wall_x0_[k1]);
                cy = 0.5 * (wall_y0_[k] + wall_y0_[k1]);
            }
            const double dx = fluid_x0_[a] - cx, dy = fluid_y0_[a] - cy;
            if (dx * dx + dy * dy < always2) {
                if (!near_mark_[a]) always.push_back(a);
                near_mark_[a] = 1;
                continue;
            }
        }
        mine.push_back({a, c});
    }
    // Pairs of particles flagged anyway need no test; the marks are cleared for the next split.
    mine.erase(std::remove_if(mine.begin(), mine.end(), [&](const NearPair& q) { return near_mark_[q.fluid] != 0; }),
               mine.end());
    for (const std::uint32_t a : always) near_mark_[a] = 0;
}

void NeighbourSearch::refreshNearWall(World& world) {
    auto& f = world.fluid;
    f.near_wall.resize(f.size());
    const std::uint32_t n = static_cast<std::uint32_t>(f.size());
    // Each half of the fluid flagged (on two threads by the thread that owns it, WorkerPool::forHalves) from that
    // half's pairs, which the same thread takes from the list after a rebuild or load.
    const bool stale = near_pairs_stale_;
    near_pairs_stale_ = false;
    if (stale) near_mark_.assign(f.size(), 0);
    WorkerPool::forHalves(world.pool, n, [&](int half) {
        if (stale) splitNearPairs(world, half);
        flagNearWallHalf(world, half);
    });
}

}  // namespace cellsim

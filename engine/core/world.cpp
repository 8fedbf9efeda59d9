#include "engine/core/world.hpp"

#include <algorithm>

#include "engine/core/worker_pool.hpp"

namespace cellsim {

namespace {

double sumOf(WorkerPool* pool, const std::vector<double>& v) {
    return WorkerPool::sumHalves<double>(pool, v.size(), [&](std::size_t a) { return v[a]; });
}

}  // namespace

void WallState::setRings(std::vector<std::uint32_t> starts) {
    ring_start.clear();
    next_bead.clear();
    prev_bead.clear();
    if (starts.size() <= 2) return;  // one ring: the plain wrap-around
    ring_start = std::move(starts);
    next_bead.resize(x.size());
    prev_bead.resize(x.size());
    for (std::size_t r = 0; r + 1 < ring_start.size(); ++r) {
        const std::uint32_t b = ring_start[r], e = ring_start[r + 1];
        for (std::uint32_t k = b; k < e; ++k) {
            next_bead[k] = k + 1 == e ? b : k + 1;
            prev_bead[k] = k == b ? e - 1 : k - 1;
        }
    }
}

void FluidState::setCells(std::vector<std::uint32_t> starts) {
    cell_start.clear();
    cell.clear();
    if (starts.size() <= 2) return;
    cell_start = std::move(starts);
    cell.resize(x.size());
    for (std::size_t c = 0; c + 1 < cell_start.size(); ++c)
        for (std::uint32_t a = cell_start[c]; a < cell_start[c + 1]; ++a) cell[a] = static_cast<std::uint32_t>(c);
}

void World::updateCellContacts() {
    // The bonds are the definition of the shared length (TISSUE §T3): a broken bond takes its length with it.
    double l0_m = 0;
    for (double l : wall.rest_length_m) l0_m += l / static_cast<double>(wall.size());
    std::vector<std::uint32_t> ring(wall.size());
    for (std::size_t r = 0; r < wall.rings(); ++r)
        for (std::size_t k = wall.ringBegin(r); k < wall.ringEnd(r); ++k) ring[k] = static_cast<std::uint32_t>(r);
    std::vector<CellContact> contacts;
    for (const LamellaBond& b : lamella_bonds) {
        if (b.broken) continue;
        const std::uint32_t i = std::min(ring[b.a], ring[b.b]), j = std::max(ring[b.a], ring[b.b]);
        auto it = std::find_if(contacts.begin(), contacts.end(), [&](const CellContact& c) { return c.i == i && c.j == j; });
        if (it == contacts.end()) it = contacts.insert(contacts.end(), CellContact{i, j, 0.0});
        it->shared_length_m += l0_m;
    }
    std::sort(contacts.begin(), contacts.end(), [](const CellContact& x, const CellContact& y) {
        return x.i != y.i ? x.i < y.i : x.j < y.j;
    });
    cell_contacts = std::move(contacts);
}

double World::fluidMass() const { return sumOf(pool, fluid.mass); }

double World::waterMass() const { return fluidMass() - sumOf(pool, fluid.solid_mass); }

}  // namespace cellsim

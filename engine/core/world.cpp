#include "engine/core/world.hpp"

#include "engine/core/worker_pool.hpp"

namespace cellsim {

namespace {

double sumOf(WorkerPool* pool, const std::vector<double>& v) {
    return WorkerPool::sumHalves<double>(pool, v.size(), [&](std::size_t a) { return v[a]; });
}

}  // namespace

double World::fluidMass() const { return sumOf(pool, fluid.mass); }

double World::waterMass() const { return fluidMass() - sumOf(pool, fluid.solid_mass); }

}  // namespace cellsim

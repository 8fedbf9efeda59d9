// Effect selection: an effect the scene does not list is never constructed, never called, allocates nothing;
// a listed one is called once per step for each phase it joins (counters).
#include <doctest/doctest.h>

#include <set>

#include "engine/scene/scene.hpp"
#include "engine/step/simulation.hpp"

using namespace cellsim;

namespace {

void checkOnlyListedEffectsRun(const std::string& scene_name, std::uint64_t steps) {
    Simulation sim(loadScene(std::string(CELLSIM_SCENE_DIR) + "/" + scene_name + ".toml"));
    sim.run(steps);
    const std::set<std::string> listed(sim.scene().effects.begin(), sim.scene().effects.end());
    std::set<std::string> seen;
    for (const EffectStat& s : sim.effectStats()) {
        seen.insert(s.name);
        const EffectInfo* info = findEffect(s.name);
        int phases = 0;
        for (int p = 0; p < kPhaseCount; ++p) phases += (info->phases & phaseBit(static_cast<Phase>(p))) ? 1 : 0;
        INFO(scene_name, ": ", s.name);
        CHECK(s.calls == steps * static_cast<std::uint64_t>(phases));
    }
    CHECK(seen == listed);
    for (const EffectInfo& e : effectRegistry())
        if (!listed.count(e.name)) CHECK_FALSE(sim.hasEffect(e.name));
}

}  // namespace

TEST_CASE("wall_only: only the wall effects are constructed and called, no fluid lists are allocated") {
    checkOnlyListedEffectsRun("wall_only", 200);
    Simulation sim(loadScene(std::string(CELLSIM_SCENE_DIR) + "/wall_only.toml"));
    sim.run(10);
    CHECK(sim.world().fluid.size() == 0);
    CHECK(sim.world().fluid_pairs.i.capacity() == 0);
    CHECK(sim.world().contact_pairs.fluid.capacity() == 0);
    CHECK_FALSE(sim.hasEffect("pressure"));
    CHECK_FALSE(sim.hasEffect("osmotic_transport"));
}

TEST_CASE("fluid_only: no wall effect runs and the fixed ring never moves") {
    checkOnlyListedEffectsRun("fluid_only", 200);
    Simulation sim(loadScene(std::string(CELLSIM_SCENE_DIR) + "/fluid_only.toml"));
    const std::vector<double> x0 = sim.world().wall.x;
    sim.run(500);
    CHECK(sim.world().wall.x == x0);
    CHECK_FALSE(sim.hasEffect("wall_spring"));
    CHECK_FALSE(sim.hasEffect("wall_dashpot"));
    CHECK(sim.world().wall_pairs.k.capacity() == 0);
}

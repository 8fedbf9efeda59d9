// State save/restore: a loaded state continues the scene's clock and step count and reproduces a single
// uninterrupted run bit for bit; damaged files are refused with a clear message.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <thread>

#include "engine/core/input_error.hpp"
#include "engine/run/runner.hpp"
#include "engine/scene/scene.hpp"
#include "engine/core/state_archive.hpp"
#include "engine/run/state_file.hpp"
#include "engine/core/worker_pool.hpp"
#include "test_support.hpp"

using namespace cellsim;
namespace fs = std::filesystem;

namespace {

Scene freshScene() { return loadScene(std::string(CELLSIM_SCENE_DIR) + "/fresh_cell.toml"); }

void runTo(Runner& r, double t_s) {
    while (r.advance(RunTarget{t_s, false})) {
    }
    REQUIRE(r.healthy());
}

std::vector<char> readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("save at t1 (between two samples), load, continue to t2 == one run to t2, bit for bit") {
    const fs::path file = cellsim::test::scratchPath("cellsim_state_test.state");
    const double t1 = 20.0025e-6, t2 = 40e-6;  // t1 = 4000.5 steps: not on the 100-step sample grid
    Runner whole(freshScene());
    runTo(whole, t2);
    Runner first(freshScene());
    runTo(first, t1);
    first.save(file.string());
    Runner second(freshScene());
    second.load(file.string());
    CHECK(second.sim().world().step == first.sim().world().step);
    CHECK(second.sim().world().time_s == first.sim().world().time_s);
    runTo(second, t2);
    CHECK(second.sim().world().step == whole.sim().world().step);
    CHECK(second.sim().stateHash() == whole.sim().stateHash());
    const Measurements a = whole.last(), b = second.last();
    CHECK(a.turgor_Pa == b.turgor_Pa);
    CHECK(a.area_m2 == b.area_m2);
    CHECK(a.mass_kg == b.mass_kg);
    CHECK(a.water_balance_rel == b.water_balance_rel);
    CHECK(whole.health().checks == second.health().checks);
    fs::remove(file);
}

TEST_CASE("the state before the first step loads, and a copy of a run in memory goes on bit for bit") {
    // A run that fails its first health check keeps the state captured at its start as its last good state;
    // before the initial virtual beads were set at construction that state was refused on loading ("virtual
    // bead arrays of different lengths").
    Runner start(freshScene());
    Runner from_start(freshScene());
    from_start.loadCapture(start.lastGoodState(), "the state at t = 0");
    CHECK(from_start.sim().stateHash() == start.sim().stateHash());
    // Runner::capture / loadCapture (the sweep's branched holds): the copy continues exactly as the original.
    Runner original(freshScene());
    runTo(original, 20.0025e-6);
    Runner copy(freshScene());
    copy.loadCapture(original.capture(), "a capture");
    runTo(original, 40e-6);
    runTo(copy, 40e-6);
    CHECK(copy.sim().world().step == original.sim().world().step);
    CHECK(copy.sim().stateHash() == original.sim().stateHash());
}

TEST_CASE("damaged or foreign state files are refused with a message naming the file") {
    const fs::path file = cellsim::test::scratchPath("cellsim_state_damaged.state");
    Runner r(freshScene());
    runTo(r, 1e-6);
    r.save(file.string());
    const std::vector<char> good = readAll(file);
    auto refused = [&](std::vector<char> bytes, const char* expected) {
        const fs::path bad = cellsim::test::scratchPath("cellsim_state_bad.state");
        std::ofstream(bad, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        Runner target(freshScene());
        CHECK_THROWS_WITH_AS(target.load(bad.string()), doctest::Contains(expected), InputError);
        fs::remove(bad);
    };
    std::vector<char> v = good;
    v[0] = 'X';
    refused(v, "bad magic");
    v = good;
    v.resize(v.size() - 10);
    refused(v, "truncated");
    v = good;
    v[v.size() / 2] ^= 0x5a;
    refused(v, "checksum");
    v = good;
    v[8] = 7;  // version
    refused(v, "format version 7");
    // A state of another scene: the names and counts are checked.
    Runner other(loadScene(std::string(CELLSIM_SCENE_DIR) + "/hoop_validation.toml"));
    CHECK_THROWS_WITH_AS(other.load(file.string()), doctest::Contains("scene name differs"), InputError);
    fs::remove(file);
}

TEST_CASE("determinism: the same scene in 1 thread and in 2 concurrent threads gives one state hash") {
    // The engine keeps no global mutable state: two simulations stepping at once on two threads (as the
    // sweep's --jobs runs them) end bit-identical to one run alone. Needs the same binary and
    // -ffp-contract=off (set for every target in CMakeLists.txt), so no fused multiply-add reorders a sum.
    auto hashAfter = [](double t_s) {
        Runner r(freshScene());
        runTo(r, t_s);
        return r.sim().stateHash();
    };
    const std::uint64_t alone = hashAfter(10e-6);
    std::uint64_t a = 0, b = 0;
    std::thread ta([&] { a = hashAfter(10e-6); });
    std::thread tb([&] { b = hashAfter(10e-6); });
    ta.join();
    tb.join();
    CHECK(a == alone);
    CHECK(b == alone);
}

TEST_CASE("determinism: threads inside a step (numerics.threads = 1, 2, 3) give one state hash") {
    // The fused pair pass cuts the pair list into fixed lanes with their own accumulators, reduced in lane
    // order, so the thread count decides only who sums a lane (engine/step/fluid_pair_pass.hpp).
    auto hashWith = [](int threads) {
        Scene s = freshScene();
        applyOverride(s, "numerics.threads=" + std::to_string(threads));
        Runner r(std::move(s));
        REQUIRE(r.sim().threads() == threads);
        runTo(r, 20e-6);
        REQUIRE(r.sim().world().step > 1000);
        return r.sim().stateHash();
    };
    const std::uint64_t one = hashWith(1);
    CHECK(hashWith(2) == one);
    CHECK(hashWith(3) == one);
}

TEST_CASE("a state array whose count wraps round when multiplied by its element size is refused") {
    // Found by fuzz_state: a count of 2^61 + 1 doubles needs 2^64 + 8 bytes, which wraps to 8; the loader must
    // refuse it as truncated instead of trying to allocate 2^61 doubles.
    std::vector<std::uint8_t> bytes(16, 0);
    const std::uint64_t count = (std::uint64_t{1} << 61) + 1;
    std::memcpy(bytes.data(), &count, sizeof count);
    StateArchive ar = StateArchive::reader(bytes, "damaged.state");
    std::vector<double> v;
    try {
        ar.io(v);
        FAIL("a count of 2^61 + 1 doubles in 16 bytes was accepted");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find("damaged.state: state file: truncated") != std::string::npos);
    }
    CHECK(v.empty());
}

TEST_CASE("determinism: threads inside a step at N_f = 5000 (per-particle loops in halves) give one state hash") {
    // From WorkerPool::kMinSplit particles the per-particle loops, the sums over the fluid, the contact and the
    // pair blocks' search run in halves on two threads; the parts are fixed, so 1, 2 and 3 threads agree.
    auto hashWith = [](int threads) {
        Scene s = freshScene();
        // The fresh cell at N_f = 5000, the wall and the contact scaled with the spacing as `bench throughput`
        // does (assets/scenes/hard/fine.toml): sqrt(5000/500) = 3.162.
        for (const char* o : {"geometry.fluid_particles=5000", "geometry.wall_beads=316",
                              "wall_fluid_contact.zero_force_distance_m=9.4868e-7",
                              "wall_fluid_contact.cutoff_m=1.8974e-6", "wall_fluid_contact.strength_N=1.8974e-5"})
            applyOverride(s, o);
        applyOverride(s, "numerics.threads=" + std::to_string(threads));
        Simulation sim(std::move(s));
        REQUIRE(sim.world().fluid.size() >= WorkerPool::kMinSplit);
        const std::uint64_t rebuilds0 = sim.neighbourRebuilds();
        sim.run(300);
        REQUIRE(sim.neighbourRebuilds() > rebuilds0 + 2);  // the blocks were rebuilt in halves too
        return sim.stateHash();
    };
    const std::uint64_t one = hashWith(1);
    CHECK(hashWith(2) == one);
    CHECK(hashWith(3) == one);
}

TEST_CASE("a state whose neighbour-list reference position is not finite is refused (the pair blocks are rebuilt from it)") {
    Runner r(freshScene());
    // Right after the first build the reference positions are the initial ones, and the neighbour search is
    // saved last of the simulation (only the protocol and the health record, which hold no positions, follow):
    // the last copy of particle 0's initial x in the bytes is a reference position (of particle 0 or of one in
    // the same lattice column).
    const double x0 = r.sim().world().fluid.x[0];
    r.sim().run(1);
    HealthRecord record = r.health();
    const std::vector<std::uint8_t> payload0 = captureState(r.sim(), r.protocol(), record);
    std::vector<std::uint8_t> payload = payload0;
    std::uint8_t pattern[8];
    std::memcpy(pattern, &x0, 8);
    const auto it = std::find_end(payload.begin(), payload.end(), pattern, pattern + 8);
    REQUIRE(it != payload.end());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(&*it, &nan, 8);
    // Written as state files by the project's own writer (header, length, checksum), so only the payload differs.
    const fs::path bad = cellsim::test::scratchPath("cellsim_state_nan.state");
    const fs::path good_file = cellsim::test::scratchPath("cellsim_state_nan_good.state");
    writeStateFile(bad.string(), payload);
    writeStateFile(good_file.string(), payload0);
    Runner target(freshScene());
    CHECK_THROWS_WITH_AS(target.load(bad.string()),
                         doctest::Contains("neighbour list reference: position of fluid particle"), InputError);
    // The untouched payload loads.
    Runner good(freshScene());
    CHECK_NOTHROW(good.load(good_file.string()));
    fs::remove(bad);
    fs::remove(good_file);
}

// The engine thread's parts one by one: triple buffer, command queue, and an EngineThread that must report
// (never crash on) a bad scene, pause on request, single-step, and reset.
#include <doctest/doctest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <unistd.h>

#include "app/engine_thread/command_queue.hpp"
#include "app/engine_thread/engine_thread.hpp"
#include "app/engine_thread/triple_buffer.hpp"

using namespace cellsim::app;
using namespace std::chrono_literals;

namespace {

const std::string kSceneDir = CELLSIM_SCENE_DIR;

// Refresh until pred(frame) holds or the timeout passes; returns whether it held.
template <class Pred>
bool waitForFrame(EngineThread& engine, Pred pred, std::chrono::milliseconds timeout = 20000ms) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < end) {
        engine.refresh();
        if (pred(engine.frame())) return true;
        std::this_thread::sleep_for(2ms);
    }
    return false;
}

}  // namespace

TEST_CASE("engine_thread: triple buffer hands over the newest value and never a torn one") {
    TripleBuffer<std::array<std::uint64_t, 64>> buffer;
    CHECK_FALSE(buffer.refresh());  // nothing published yet
    std::atomic<bool> done{false};
    std::thread writer([&] {
        for (std::uint64_t n = 1; n <= 200000; ++n) {
            buffer.back().fill(n);   // a torn read would show two different values
            buffer.publish();
        }
        done = true;
    });
    std::uint64_t last = 0, seen = 0;
    for (;;) {
        const bool finished = done.load();  // read first: a publish before it is still seen below
        if (buffer.refresh()) {
            const auto& v = buffer.front();
            for (std::uint64_t x : v) REQUIRE(x == v[0]);
            REQUIRE(v[0] > last);  // newest first: never an older value after a newer one
            last = v[0];
            ++seen;
        } else if (finished) {
            break;
        }
    }
    writer.join();
    CHECK(buffer.front()[0] == 200000);  // the last value published is the last one read
    CHECK(seen > 0);
}

TEST_CASE("engine_thread: command queue keeps order and wakes a waiter") {
    CommandQueue queue;
    queue.push(cmd::SetRunning{false});
    queue.push(cmd::Step{3});
    auto got = queue.drain();
    REQUIRE(got.size() == 2);
    CHECK(std::holds_alternative<cmd::SetRunning>(got[0]));
    CHECK(std::get<cmd::Step>(got[1]).steps == 3);
    CHECK(queue.drain().empty());

    // A waiter with no timeout to speak of: only the push can end its wait (a lost wake-up hangs the test, which
    // ctest reports); the 20 ms pause just lets it fall asleep first, no outcome depends on it.
    std::atomic<bool> returned{false};
    std::thread waiter([&] {
        queue.wait(std::chrono::hours(24));
        returned = true;
    });
    std::this_thread::sleep_for(20ms);
    queue.push(cmd::Reset{});
    waiter.join();
    CHECK(returned.load());
    CHECK(queue.drain().size() == 1);
}

TEST_CASE("engine_thread: a bad scene is reported in the frame and loading a good one recovers") {
    const std::string bad = (std::filesystem::temp_directory_path() /
                             ("cellsim_bad_scene_" + std::to_string(::getpid()) + ".toml")).string();
    std::ofstream(bad) << "name = \"bad\"\neffects = [\"no_such_effect\"]\n";
    EngineThread engine(bad);
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.serial > 0; }));
    CHECK_FALSE(engine.frame().has_scene);
    CHECK_FALSE(engine.frame().error.empty());
    CHECK_FALSE(engine.frame().running);
    MESSAGE("reported: " << engine.frame().error);

    engine.push(cmd::SetParameter{"osmotic_transport", "external_potential_Pa", -1e5});  // no runner: ignored
    engine.push(cmd::LoadScene{kSceneDir + "/fresh_cell.toml"});
    engine.push(cmd::SetRunning{true});
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.has_scene && f.snapshot.step > 0; }));
    CHECK(engine.frame().error.empty());
    CHECK(engine.frame().scene_name == "fresh_cell");
    CHECK(engine.frame().run_id >= 2);
    std::filesystem::remove(bad);
}

TEST_CASE("engine_thread: pause then single steps then a clamped parameter then reset") {
    EngineThread engine(kSceneDir + "/drying_cell.toml", Speed{}, /*start_running=*/false);
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.has_scene; }));
    const std::uint64_t start = engine.frame().snapshot.step;
    CHECK_FALSE(engine.frame().running);

    engine.push(cmd::Step{1});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.snapshot.step == start + 1; }));
    engine.push(cmd::Step{250});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.snapshot.step == start + 251; }));
    std::this_thread::sleep_for(50ms);
    engine.refresh();
    CHECK(engine.frame().snapshot.step == start + 251);  // stays paused after the steps

    // Psi_e above its range [-1e8, 0] Pa: clamped to 0 with a note; the value is held against the protocol.
    engine.push(cmd::SetParameter{"osmotic_transport", "external_potential_Pa", 5e5});
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return !f.notes.empty(); }));
    CHECK(engine.frame().notes.back().find("clamped") != std::string::npos);
    bool found = false;
    for (const auto& p : engine.frame().live_parameters)
        if (p.key == "external_potential_Pa") {
            CHECK(p.value == 0.0);
            found = true;
        }
    CHECK(found);
    REQUIRE(engine.frame().held.size() == 1);
    CHECK(engine.frame().held[0] == "osmotic_transport.external_potential_Pa");

    // An effect the scene lacks is a note, not an error.
    engine.push(cmd::SetParameter{"no_such_effect", "x", 1});
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) {
        return !f.notes.empty() && f.notes.back().find("no_such_effect") != std::string::npos;
    }));
    CHECK(engine.frame().error.empty());

    const std::uint64_t run = engine.frame().run_id;
    engine.push(cmd::Reset{});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.run_id == run + 1; }));
    CHECK(engine.frame().snapshot.step == 0);
    CHECK(engine.frame().held.empty());
    CHECK(engine.frame().notes.empty());
}

TEST_CASE("engine_thread: an accuracy preset restarts the scene at its resolution and stays for later scenes") {
    EngineThread engine(kSceneDir + "/fresh_cell.toml", Speed{}, /*start_running=*/false);
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.has_scene; }));
    CHECK(engine.frame().accuracy_preset.empty());
    CHECK(engine.frame().snapshot.fluid_x_m.size() == 500);  // fresh_cell's own N_f (seed Table 1)

    const std::uint64_t run = engine.frame().run_id;
    engine.push(cmd::SetAccuracyPreset{"classroom"});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.run_id == run + 1 && f.has_scene; }));
    CHECK(engine.frame().accuracy_preset == "classroom");
    CHECK(engine.frame().accuracy_choice == "classroom");
    // The classroom preset's N_f = 250 seeds 256 particles on the square lattice (docs/accuracy.md table).
    CHECK(engine.frame().snapshot.fluid_x_m.size() == 256);

    engine.push(cmd::LoadScene{kSceneDir + "/drying_cell.toml"});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.run_id == run + 2 && f.has_scene; }));
    CHECK(engine.frame().accuracy_preset == "classroom");
    CHECK(engine.frame().snapshot.fluid_x_m.size() == 256);

    // A scene with no fluid cannot take a resolution preset: it runs with its own settings and says why.
    engine.push(cmd::LoadScene{kSceneDir + "/wall_only.toml"});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.run_id == run + 3 && f.has_scene; }));
    CHECK(engine.frame().accuracy_preset.empty());
    CHECK(engine.frame().accuracy_choice == "classroom");
    REQUIRE_FALSE(engine.frame().notes.empty());
    CHECK(engine.frame().notes.back().find("does not apply") != std::string::npos);

    engine.push(cmd::SetAccuracyPreset{""});
    engine.push(cmd::LoadScene{kSceneDir + "/fresh_cell.toml"});
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.run_id == run + 5 && f.has_scene; }));
    CHECK(engine.frame().accuracy_preset.empty());
    CHECK(engine.frame().snapshot.fluid_x_m.size() == 500);
}

TEST_CASE("engine_thread: steps per frame follows the UI's frames") {
    Speed speed;
    speed.mode = Speed::Mode::StepsPerFrame;
    speed.steps_per_frame = 7;
    EngineThread engine(kSceneDir + "/drying_cell.toml", speed);
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.has_scene; }));
    std::this_thread::sleep_for(50ms);
    engine.refresh();
    CHECK(engine.frame().snapshot.step == 0);  // no frame shown yet: no steps
    for (int i = 0; i < 3; ++i) {
        engine.frameShown();
        const std::uint64_t want = 7u * static_cast<std::uint64_t>(i + 1);
        REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.snapshot.step == want; }));
    }
}

TEST_CASE("engine_thread: real time runs simulated time at the factor asked for") {
    Speed speed;
    speed.mode = Speed::Mode::RealTime;
    speed.realtime_factor = 2e-6;  // 2 µs of simulated time per second: ~400 steps/s, slow enough for TSan
    const auto load_start = std::chrono::steady_clock::now();
    EngineThread engine(kSceneDir + "/drying_cell.toml", speed);
    REQUIRE(waitForFrame(engine, [](const EngineFrame& f) { return f.has_scene && f.snapshot.step > 0; }));
    // What the pacing guarantees whatever the machine's speed: simulated time never runs ahead of the factor
    // times the wall time since the scene was loaded (plus the one step that crosses the allowance), and it
    // advances. Flat out it would be ~100 times ahead within a second; a slow machine only falls behind, which
    // the bound allows, so nothing here depends on how fast this machine is.
    const double t0 = engine.frame().snapshot.time_s;
    const double dt = engine.frame().snapshot.dt_s;
    std::this_thread::sleep_for(1500ms);
    engine.refresh();
    const double ran_s = engine.frame().snapshot.time_s - t0;
    // Wall time read after the frame: an upper bound of the time the engine had [s].
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - load_start).count();
    MESSAGE("simulated " << ran_s * 1e6 << " µs in " << wall_s << " s of wall time (factor 2e-6 allows "
                         << 2e-6 * wall_s * 1e6 << " µs)");
    CHECK(ran_s <= 2e-6 * wall_s + 2 * dt);
    REQUIRE(waitForFrame(engine, [&](const EngineFrame& f) { return f.snapshot.time_s > t0 + 0.5e-6; }, 60000ms));
}

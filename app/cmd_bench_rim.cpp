// cellsim bench rim: the fresh cell run to steady state with the scene's own settings and each accuracy
// preset; for each, the pressure of the particles within one smoothing length of the wall against the interior
// (mean, spread, extremes) and the turgor. A measurement for docs/wall_layer.md, no change to the physics.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/commands.hpp"
#include "app/scene_paths.hpp"
#include "engine/core/input_error.hpp"
#include "engine/core/atomic_file.hpp"
#include "engine/scene/presets.hpp"
#include "engine/core/rim_pressure.hpp"
#include "engine/run/runner.hpp"

namespace cellsim::app {

std::function<int()> addBenchRimCommand(CLI::App& bench, CLI::App*& command) {
    auto out = std::make_shared<std::string>();
    auto scene = std::make_shared<std::string>("fresh_cell");
    command = bench.add_subcommand("rim", "pressure next to the wall (within h) against the interior turgor, "
                                          "fresh cell at each accuracy preset");
    command->add_option("--scene", *scene, "scene run to steady state")->capture_default_str();
    command->add_option("--out", *out, "output directory (rim.csv)")->required();
    return [out, scene]() -> int {
        try {
            std::filesystem::create_directories(*out);
            std::ostringstream csv;
            csv.precision(6);
            csv << "preset,N_f,h_m,turgor_Pa,rim_count,rim_mean_Pa,rim_sd_Pa,rim_min_Pa,rim_max_Pa,interior_count,"
                   "interior_mean_Pa,interior_sd_Pa,wall_s\n";
            std::printf("%-12s %6s %10s | %5s %10s %9s %9s %9s | %5s %10s %9s\n", "preset", "N_f", "turgor kPa",
                        "rim", "mean kPa", "sd kPa", "min kPa", "max kPa", "inner", "mean kPa", "sd kPa");
            std::vector<std::string> names = {""};
            for (const Preset& p : presets()) names.push_back(p.name);
            for (const std::string& name : names) {
                Scene s = loadScene(resolveScene(*scene));
                if (!name.empty()) applyPreset(s, name);
                const auto t0 = std::chrono::steady_clock::now();
                Runner runner(std::move(s));
                while (runner.advance(RunTarget{-1, true})) {
                }
                if (!runner.healthy()) throw std::runtime_error(runner.failure().message);
                const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                const RimPressure r = measureRimPressure(runner.sim().world());
                const std::string label = name.empty() ? "scene" : name;
                const std::size_t nf = runner.sim().world().fluid.size();
                std::printf("%-12s %6zu %10.1f | %5d %10.1f %9.1f %9.1f %9.1f | %5d %10.1f %9.1f\n", label.c_str(), nf,
                            r.turgor_Pa * 1e-3, r.rim.count, r.rim.mean_Pa * 1e-3, r.rim.sd_Pa * 1e-3,
                            r.rim.min_Pa * 1e-3, r.rim.max_Pa * 1e-3, r.interior.count, r.interior.mean_Pa * 1e-3,
                            r.interior.sd_Pa * 1e-3);
                std::fflush(stdout);
                csv << label << ',' << nf << ',' << r.smoothing_length_m << ',' << r.turgor_Pa << ',' << r.rim.count
                    << ',' << r.rim.mean_Pa << ',' << r.rim.sd_Pa << ',' << r.rim.min_Pa << ',' << r.rim.max_Pa << ','
                    << r.interior.count << ',' << r.interior.mean_Pa << ',' << r.interior.sd_Pa << ',' << wall << '\n';
            }
            const std::string path = (std::filesystem::path(*out) / "rim.csv").string();
            writeFileAtomic(path, csv.str());
            std::printf("wrote %s\n", path.c_str());
            return 0;
        } catch (const InputError& e) {
            std::cerr << "cellsim bench rim: error: " << e.what() << "\n";
            return 2;
        } catch (const std::exception& e) {
            std::cerr << "cellsim bench rim: failed: " << e.what() << "\n";
            return 3;
        }
    };
}

}  // namespace cellsim::app

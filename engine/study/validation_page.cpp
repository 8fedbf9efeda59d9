#include "engine/study/validation_page.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <regex>
#include <sstream>

#include "engine/core/kernel.hpp"
#include "engine/core/text_format.hpp"
#include "engine/step/simulation.hpp"

namespace cellsim {

namespace {

// Radius of the circle of the wall polygon's area, R = sqrt(A/pi) (MODEL §3.4).
double meanRadius(const Measurements& m) { return std::sqrt(m.area_m2 / std::numbers::pi); }

// Neo-Hookean plane-strain hoop strain of a thin ring under pressure P (MODEL §2.1, §7.1):
// G t (lambda - lambda^-3) = P R0 lambda gives lambda = (1 - P R0/(G t))^(-1/4).
double neoHookeanHoopStrain(double p_Pa, double r0_m, double g_Pa, double t_m) {
    return std::pow(1 - p_Pa * r0_m / (g_Pa * t_m), -0.25) - 1;
}

// First lattice moment M_xx = sum_b V_b (x_b - x_a) dW_ab/dx_a on a square lattice of spacing 1 at h = ratio;
// it tends to 1 as h grows (the SPH gradient consistency condition).
double latticeFirstMoment(KernelType k, double ratio) {
    double mxx = 0;
    for (int i = -8; i <= 8; ++i)
        for (int j = -8; j <= 8; ++j) {
            if (i == 0 && j == 0) continue;
            const double xb = i, yb = j;
            mxx += xb * evaluateKernel(k, std::hypot(xb, yb), ratio).grad_factor * (-xb);
        }
    return mxx;
}

}  // namespace

ValidationRun runValidationScene(Scene scene) {
    ValidationRun r;
    r.scene = scene;
    Simulation sim(std::move(scene));
    r.initial = measure(sim.world());
    Protocol protocol(sim);
    while (protocol.advance()) {
        const Measurements& m = protocol.last();
        r.max_fluid_outside = std::max(r.max_fluid_outside, m.fluid_outside);
        r.max_water_balance = std::max(r.max_water_balance, m.water_balance_rel);
        r.finite = r.finite && m.finite;
    }
    r.stages = protocol.records();
    r.steps = sim.world().step;
    r.simulated_s = sim.world().time_s;
    r.rim = measureRimPressure(sim.world());
    return r;
}

std::string validationPage(const ValidationRun& fresh, const ValidationRun& hoop) {
    const Scene& scene = fresh.scene;
    const double r0 = scene.table("geometry").real("cell_radius_m");
    const double t_w = scene.table("geometry").real("wall_thickness_m");
    const double height = scene.table("geometry").real("height_m");
    const double g = scene.table("wall_spring").real("shear_modulus_Pa");
    const StageRecord& fs = fresh.stages.back();
    const Measurements& m = fs.end;
    const double p_ref = -m.osmotic_Pa;  // -Pi: the steady turgor of the flux law (MODEL §3)
    const double neo = neoHookeanHoopStrain(p_ref, r0, g, t_w);
    const double linear = p_ref * r0 / (4 * g * t_w);
    const double prh = m.turgor_Pa * meanRadius(m) * height;

    std::ostringstream o;
    o << "# Validation of the engine against physics\n\n"
         "Every number on this page is written by `cellsim validate --out DIR` (as `DIR/validation.md`;\n"
         "`cellsim validate --out docs` regenerates this page), which runs the two validation scenes below through\n"
         "their protocols to the MODEL §6.3 steady state and evaluates the kernels. The ctest `validation_page` runs\n"
         "it again and requires every number here to agree within 0.1 % or one unit of its last printed digit, so\n"
         "a change that moves a result fails until the page is regenerated. The assertions against the physics are\n"
         "in `tests/test_physics.cpp` and `tests/test_kernels.cpp`.\n\n";

    o << "## Fresh cell (MODEL §4.1): `cellsim run --scene fresh_cell --steady --out out/fresh`\n\n"
         "| quantity | measured | reference | test tolerance |\n"
         "|---|---|---|---|\n";
    o << formatted("| interior turgor P_T | %.3f kPa | −Π = %.0f kPa | ±1 %% |\n", m.turgor_Pa / 1e3, p_ref / 1e3);
    o << formatted("| Young–Laplace ⟨T⟩/(R̄H) | %.1f kPa (P_YL/P_T = %.3f) | P_T | ±3 %% (MODEL §0.4 P2 scatter) |\n",
             m.young_laplace_Pa / 1e3, m.young_laplace_Pa / m.turgor_Pa);
    o << formatted("| hoop strain (wall length / rest length − 1) | %.3f %% | %.4f %% (neo-Hookean, below); MODEL 1.17 %% "
             "| 1.17 ± 0.1 %%, and ±3 %% of %.4f %% |\n",
             100 * m.hoop_strain, 100 * neo, 100 * neo);
    o << formatted("| mean element tension ⟨T⟩ | %.3f mN | P_T R̄ H = %.3f mN | — |\n", m.mean_tension_N * 1e3, prh * 1e3);
    o << formatted("| all-particle mean pressure | %.1f kPa (%+.0f %%) | — | reported only, MODEL §0.4 P1 |\n",
             m.turgor_all_Pa / 1e3, 100 * (m.turgor_all_Pa / m.turgor_Pa - 1));
    o << formatted("| fresh mass X0 / initial mass | %.3f | 1.145 (MODEL §0.4 P6) | — |\n", m.mass_kg / fresh.initial.mass_kg);
    o << "| water balance \\|ΔM − ∫flux dt\\|/M, largest over the run | "
      << (fresh.max_water_balance < 1e-12 ? std::string("< 1e-12") : formatted("%.1e", fresh.max_water_balance))
      << " | 0 | ≤ 1e-9 |\n";
    o << formatted("| fluid particles outside the wall, largest over the run | %d | 0 | 0 |\n", fresh.max_fluid_outside);
    o << formatted("| steps / simulated time to steady (§6.3) | %llu / %.1f µs%s | — | — |\n",
             static_cast<unsigned long long>(fresh.steps), fresh.simulated_s * 1e6,
             fs.steady ? "" : " (stage time limit, not steady)");
    // The wall layer (docs/wall_layer.md): what the picture's colour scale has to live with.
    o << formatted("| pressure of the fluid within h of the wall (%d particles): mean, sd | %.1f kPa, %.1f kPa | interior "
                   "(%d particles): %.1f kPa, %.1f kPa | reported only ([wall_layer.md](wall_layer.md)) |\n\n",
                   fresh.rim.rim.count, fresh.rim.rim.mean_Pa / 1e3, fresh.rim.rim.sd_Pa / 1e3, fresh.rim.interior.count,
                   fresh.rim.interior.mean_Pa / 1e3, fresh.rim.interior.sd_Pa / 1e3);
    o << "Turgor is the volume-weighted mean pressure of the *interior* particles (no wall or virtual bead within\n"
         "2h), as MODEL §0.4 P1 found necessary; the flux law uses the same quantity. The all-particle mean also\n"
         "counts the edge layer, which keeps its compression history and biases the reading high.\n\n";

    o << "## Hoop force series (MODEL §7.1): `cellsim run --scene hoop_validation --steady --out out/hoop`\n\n"
         "| Π [kPa] | P_T [kPa] | ⟨T⟩ / (P_T R̄ H) | hoop strain | simulated time of the level |\n"
         "|---|---|---|---|---|\n";
    const double hoop_height = hoop.scene.table("geometry").real("height_m");
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    bool all_steady = true;
    for (const StageRecord& s : hoop.stages) {
        const Measurements& e = s.end;
        const double x = e.turgor_Pa * meanRadius(e) * hoop_height;  // P_T R H [N]
        const double y = e.mean_tension_N;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        all_steady = all_steady && s.steady;
        o << formatted("| −%.0f | %.3f | %.4f | %.4f %% | %.1f µs%s |\n", -e.osmotic_Pa / 1e3, e.turgor_Pa / 1e3, y / x,
                 100 * e.hoop_strain, (s.end_s - s.start_s) * 1e6, s.steady ? "" : " (time limit)");
    }
    const double n = static_cast<double>(hoop.stages.size());
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    o << formatted("\nLeast-squares slope of ⟨T⟩ against P_T R̄ H: **%.4f** (through the origin %.4f); test bound 1 ± 3 %%.\n",
             slope, sxy / sxx);
    o << (all_steady ? "Every level met the §6.3 steady test (settling damping on).\n\n"
                     : "Not every level met the §6.3 steady test (marked).\n\n");

    const double hoop_last = hoop.stages.back().end.hoop_strain;
    o << formatted("## Why the hoop strain is %.2f %%, not 1.17 %%\n\n", 100 * neo);
    o << formatted("MODEL §7.1 quotes 1.17 %%, which is the *linear* small-strain value: P R0/(4 G t_w) = %.0f kPa × %.0f µm /\n"
             "(4 × %.0f MPa × %.0f µm) = %.3f %%. The wall law the MODEL recommends and the engine uses is the "
             "neo-Hookean\n",
             p_ref / 1e3, r0 * 1e6, g / 1e6, t_w * 1e6, 100 * linear);
    o << "plane-strain tension T = G t_w H (λ − λ⁻³) (MODEL §2.1), and the hoop tension of the inflated ring is\n"
         "T = P R H with the *current* radius R = λ R0. Solving G t_w (λ − λ⁻³) = P R0 λ gives\n";
    o << formatted("λ = (1 − P R0/(G t_w))^(−1/4), a strain of **%.4f %%** at %.0f kPa: the neo-Hookean tangent softens "
             "slightly\n",
             100 * neo, p_ref / 1e3);
    o << formatted("with stretch (dT/dλ ∝ 1 + 3λ⁻⁴ < 4) and the load grows with R. The measured %.3f %% (hoop series at "
             "%.0f kPa)\n",
             100 * hoop_last, -hoop.stages.back().end.osmotic_Pa / 1e3);
    o << formatted("and %.3f %% (fresh cell) agree with it to %.1f %% and %.1f %%, within the ±2 %% edge-settling scatter "
             "of\n",
             100 * m.hoop_strain, 100 * std::abs(hoop_last / neo - 1), 100 * std::abs(m.hoop_strain / neo - 1));
    o << "MODEL §0.4 P2. The tests assert both 1.17 ± 0.1 % and the neo-Hookean value; the prototype's 1.169 %\n"
         "(MODEL §0.4 P1) is consistent with a linear spring.\n\n";

    o << "## Kernels, effects, conservation\n\n";
    o << formatted("- Lattice first moment Σ V_b x_b ∂W/∂x_a (MODEL §2.8; 1 for an exact gradient) at h = 1.2Δ: quartic "
             "%.3f,\n  cubic spline %.3f, Wendland C2 %.3f; at h = 3Δ: %.4f, %.4f, %.4f (tested: within 0.3 %% of 1 "
             "at 3Δ).\n",
             latticeFirstMoment(KernelType::Quartic, 1.2), latticeFirstMoment(KernelType::CubicSpline, 1.2),
             latticeFirstMoment(KernelType::WendlandC2, 1.2), latticeFirstMoment(KernelType::Quartic, 3.0),
             latticeFirstMoment(KernelType::CubicSpline, 3.0), latticeFirstMoment(KernelType::WendlandC2, 3.0));
    o << "- Tested in `tests/test_kernels.cpp`: normalisation ∫W dA = 1 to 1e-8 for the three kernels; the gradient\n"
         "  factor equals a central difference of W to 1e-6; compact support at 2h.\n"
         "- Every force effect is checked on a hand-made configuration against hand-computed values\n"
         "  (`tests/test_effects.cpp`); wall bending against a finite-difference gradient of its energy; pressure and\n"
         "  viscosity conserve linear momentum to 1e-14 of the force scale (pressure also angular momentum); the\n"
         "  leapfrog is exact for constant acceleration; the fused fluid pair pass equals an all-pairs sum written\n"
         "  from MODEL §2.6, §2.7, §2.9 to 1e-12 (`tests/test_fluid_pair_pass.cpp`).\n";
    return o.str();
}

namespace {

struct Token {
    bool number = false;
    std::string text;
    int line = 1;
};

std::vector<Token> tokenize(const std::string& page) {
    static const std::regex number(R"(\d+(\.\d+)?([eE][-+]?\d+)?)");
    std::vector<Token> tokens;
    int line = 1;
    auto addText = [&](const std::string& t) {
        if (t.empty()) return;
        tokens.push_back({false, t, line});
        line += static_cast<int>(std::count(t.begin(), t.end(), '\n'));
    };
    auto it = std::sregex_iterator(page.begin(), page.end(), number);
    std::size_t pos = 0;
    for (; it != std::sregex_iterator(); ++it) {
        addText(page.substr(pos, static_cast<std::size_t>(it->position()) - pos));
        tokens.push_back({true, it->str(), line});
        pos = static_cast<std::size_t>(it->position() + it->length());
    }
    addText(page.substr(pos));
    return tokens;
}

// One unit of the last digit a number was printed with: 0.001 for "1.221", 1 for "13100", 1e-16 for "1.6e-15".
double lastDigitUnit(const std::string& s) {
    const auto e = s.find_first_of("eE");
    const std::string mantissa = s.substr(0, e);
    const auto dot = mantissa.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
    const int exponent = e == std::string::npos ? 0 : std::stoi(s.substr(e + 1));
    return std::pow(10.0, exponent - decimals);
}

std::string excerpt(const std::string& t) {
    std::string s = t.substr(0, 60);
    std::replace(s.begin(), s.end(), '\n', ' ');
    return s;
}

}  // namespace

std::vector<std::string> comparePages(const std::string& expected, const std::string& expected_name,
                                      const std::string& fresh, double relative_tolerance) {
    const std::vector<Token> a = tokenize(expected), b = tokenize(fresh);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
        if (i >= a.size() || i >= b.size() || a[i].number != b[i].number || (!a[i].number && a[i].text != b[i].text)) {
            const int line = i < a.size() ? a[i].line : (a.empty() ? 1 : a.back().line);
            out.push_back(expected_name + ":" + std::to_string(line) + ": the text differs from the generated page: \"" +
                          (i < a.size() ? excerpt(a[i].text) : std::string("(end of file)")) + "\" where it has \"" +
                          (i < b.size() ? excerpt(b[i].text) : std::string("(end of page)")) + "\"");
            break;  // after a change of text the tokens no longer pair up
        }
        if (!a[i].number) continue;
        const double va = std::stod(a[i].text), vb = std::stod(b[i].text);
        const double tol = std::max(relative_tolerance * std::abs(vb), lastDigitUnit(a[i].text) * (1 + 1e-9));
        if (std::abs(va - vb) > tol)
            out.push_back(expected_name + ":" + std::to_string(a[i].line) + ": " + a[i].text + ", but this run gives " +
                          b[i].text);
    }
    return out;
}

}  // namespace cellsim

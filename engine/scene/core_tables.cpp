// Parameters that belong to no effect: the geometry of the cell, the numerics of the step, the steady-state
// criterion and the output cadence. Values and sources: MODEL §1, §5, §6.3 and Appendix A.
#include "engine/scene/scene.hpp"

namespace cellsim {

namespace {

const std::vector<ParamSpec>& geometrySpecs() {
    static const std::vector<ParamSpec> s = {
        realParam("cell_radius_m", "m", 75e-6, 1e-6, 1e-2, "wall ring radius R_w (seed Table 1: D0 = 150 um)"),
        realParam("height_m", "m", 100e-6, 1e-7, 1e-2, "cell height H, out-of-plane thickness (seed Table 1)"),
        realParam("wall_thickness_m", "m", 6e-6, 1e-8, 1e-3, "wall thickness t_w (seed Table 1)"),
        intParam("wall_beads", 100, 3, 100000, "number of wall beads N_w (seed: 100); as many virtual beads"),
        realParam("wall_mass_kg", "kg", 1.77e-10, 1e-20, 1.0, "total wall mass, equal per bead (seed Table 1)"),
        intParam("fluid_particles", 500, 0, 1000000,
                 "fluid particles N_f on a square lattice (seed: 500); the spacing is found to give this count. "
                 "0 only with no fluid effects (the wall alone): a fluid effect then has no step limit and is refused"),
        realParam("fluid_spacing_m", "m", 0.0, 0.0, 1e-3,
                  "lattice spacing Delta; 0 = the largest spacing that seeds at least fluid_particles (MODEL §1.4); "
                  "a spacing that seeds more than 1e6 particles is refused"),
        realParam("fluid_clearance_ratio", "1", 0.5, 0.0, 5.0,
                  "lattice points keep r <= R_w - ratio*Delta (MODEL §1.4 option B: 0.5)"),
        realParam("rest_density_kg_m3", "kg m^-3", 1000.0, 1.0, 1e5, "fluid reference density rho0 (MODEL §1.1)"),
        realParam("smoothing_ratio", "1", 1.2, 0.5, 4.0, "h / Delta (seed Table 1: 1.2)"),
        boolParam("wall_fixed", false, "hold the wall beads in place (a rigid ring, e.g. the fluid_only scene)"),
        realParam("fluid_mass_fraction", "1", 1.0, 0.01, 1.0,
                  "phi: start with phi of the fresh fluid, the lattice scaled by sqrt(phi) (MODEL §4.2 P1 step 1)"),
        intParam("wall_wave_mode", 0, 0, 64,
                 "with phi < 1: start the wall as r = R sqrt(phi) + a sin(n theta), a chosen so its length is the "
                 "fresh rest perimeter, unstressed and already warped (MODEL §4.2 P1 step 2); 0 = a circle"),
        intParam("wall_mode", 0, 0, 64, "initial wall shape perturbation r = R (1 + a cos(n theta)): n (0 = none)"),
        realParam("wall_mode_amplitude", "1", 0.0, 0.0, 0.5, "relative amplitude a of that perturbation"),
    };
    return s;
}

const std::vector<ParamSpec>& tissueSpecs() {
    static const std::vector<ParamSpec> s = {
        intParam("rings", 0, 0, 3,
                 "rings of cells around the centre cell on a hexagonal lattice: 0 = one cell, 1 = 7, 2 = 19, "
                 "3 = 37 cells (TISSUE §T1); more than one cell needs outline = rounded_hexagon"),
        choiceParam("outline", {"circle", "rounded_hexagon"}, 0,
                    "each cell's wall at rest: the single cell's circle, or a regular hexagon with rounded corners "
                    "of the same wall length (TISSUE §T1; geometry.wall_beads a multiple of 6)"),
        realParam("corner_radius_m", "m", 15e-6, 1e-6, 1e-3,
                  "corner radius r_c of the rounded hexagon, below the cell radius (TISSUE §T1: 10-25 um)"),
        realParam("lamella_thickness_m", "m", 1e-6, 0.0, 1e-4,
                  "middle lamella t_ml between neighbouring walls: their bead lines are t_w + t_ml apart (TISSUE §T1)"),
    };
    return s;
}

const std::vector<ParamSpec>& numericsSpecs() {
    static const std::vector<ParamSpec> s = {
        realParam("dt_s", "s", 5e-9, 1e-11, 1e-5,
                  "time step (seed: 5e-9 s; MODEL §5.3 budget); with dt_mode = follow_limit, the largest step. At "
                  "least 1e-11 s (a microsecond in at most 1e5 steps; the smallest stability limit a scene in "
                  "range reaches is ~1e-10 s); a stability limit below it is refused"),
        choiceParam("dt_mode", {"fixed", "follow_limit"}, 0,
                    "fixed dt, or dt = min(dt_s, dt_safety * stability limit) re-evaluated every sample interval "
                    "(the limit falls with h as a cell dries, MODEL §4.4.1 step 7)"),
        realParam("dt_safety", "1", 0.75, 0.05, 1.0, "fraction of the stability limit used when dt follows it"),
        choiceParam("kernel", {"quartic", "cubic_spline", "wendland_c2"}, 0,
                    "SPH kernel, support 2h (seed: Liu quartic, MODEL §2.8)"),
        realParam("neighbour_skin_ratio", "1", 0.15, 0.0, 2.0,
                  "Verlet skin / h: lists are rebuilt when a particle moved half the skin"),
        intParam("sample_interval_steps", 100, 1, 1000000, "steps between measurements (steady test, health checks)"),
        intParam("threads", 0, 0, 64,
                 "threads inside one step (the fluid pair pass); 0 = automatic: 2 from N_f = 2000 on a machine with "
                 "two or more cores, else 1 (docs/performance.md); results are the same for any value"),
    };
    return s;
}

const std::vector<ParamSpec>& steadySpecs() {
    static const std::vector<ParamSpec> s = {
        realParam("window_s", "s", 10e-6, 1e-9, 1.0, "sliding window of the steady test (MODEL §6.3: 2000 steps = 10 us)"),
        realParam("mass_tolerance", "1", 1e-5, 0.0, 1.0, "|dM|/M over the window (MODEL §6.3)"),
        realParam("area_tolerance", "1", 1e-4, 0.0, 1.0, "|dA|/A over the window (MODEL §6.3)"),
        realParam("potential_tolerance_Pa", "Pa", 1e3, 0.0, 1e8, "|Psi_c - Psi_e| when exchange is on (MODEL §6.3)"),
        realParam("kinetic_ratio", "1", 1e-6, 0.0, 1.0, "kinetic energy / wall elastic energy (MODEL §6.3)"),
        realParam("kinetic_floor_J", "J", 1e-15, 0.0, 1.0, "absolute kinetic energy bound for flaccid states (§6.3)"),
        boolParam("branch_holds", false,
                  "cellsim sweep of a continuous scene: the drying path goes on to the next stage once a state's "
                  "|Psi_c - Psi_e| < potential_tolerance_Pa after its ramp, and a branch of the run holds the state "
                  "to this steady test (engine/run/branched_sweep.hpp); cellsim run keeps one path"),
    };
    return s;
}

const std::vector<ParamSpec>& outputSpecs() {
    static const std::vector<ParamSpec> s = {
        realParam("timeseries_interval_s", "s", 1e-6, 0.0, 1.0, "simulated time between timeseries.csv rows"),
    };
    return s;
}

// Health monitor limits (MODEL §5.3; read by HealthLimits::fromTable in engine/run/health.cpp).
const std::vector<ParamSpec>& healthSpecs() {
    static const std::vector<ParamSpec> s = {
        realParam("max_mach", "1", 1.0, 0.01, 10.0,
                  "fail when the fastest particle exceeds this fraction of the sound speed c0 = sqrt(K/rho0)"),
        realParam("density_ratio_min", "1", 0.7, 0.0, 1.0,
                  "fail when any rho/rho0 falls below this (0.7: P = -6 MPa, far beyond any physical tension here)"),
        realParam("density_ratio_max", "1", 1.5, 1.0, 10.0,
                  "fail when any rho/rho0 rises above this (1.5: P = 10 MPa, 7x the highest turgor of the hard cases)"),
        realParam("max_bond_stretch", "1", 1.5, 1.0, 100.0, "fail when any wall element exceeds l/l0 = this"),
        realParam("max_water_balance", "1", 1e-9, 0.0, 1.0,
                  "fail when |M - M(0) - integral of the flux| / M exceeds this"),
        intParam("min_lobe_particles", 0, 0, 1000000,
                 "fail when a wall lobe (the ring behind a neck of two beads < 2 r0 apart) holds fluid but fewer "
                 "particles than this (MODEL §4.4 says 10 at N_f = 500); 0 = off, the default: sound coarse and "
                 "contracting runs fold lobes of 2-3 particles"),
        realParam("max_void_fraction", "1", 0.05, 0.0, 1.0,
                  "fail when the empty area inside the wall, away from its contact layer, exceeds this fraction: "
                  "the fluid has torn or clumped inside a collapsed wall (MODEL §4.4: 5 %); 0 = off"),
        intParam("shape_check_interval", 10, 1, 1000000,
                 "run the two shape monitors (wall_petals, fluid_voids) at every this many-th check: they cost "
                 "about a step each"),
    };
    return s;
}

}  // namespace

const std::vector<std::pair<std::string, const std::vector<ParamSpec>*>>& coreTables() {
    static const std::vector<std::pair<std::string, const std::vector<ParamSpec>*>> t = {
        {"geometry", &geometrySpecs()},
        {"tissue", &tissueSpecs()},
        {"numerics", &numericsSpecs()},
        {"steady_state", &steadySpecs()},
        {"output", &outputSpecs()},
        {"health", &healthSpecs()},
    };
    return t;
}

}  // namespace cellsim

# The physics engine: plain C++ with Eigen. Never includes GL, GLFW or ImGui.
# One static library per layer; each links only the layers below it, so a call that points upwards fails to
# link, and the layering test (tests/layering) fails on an #include that points upwards:
#   core -> effects -> scene -> step -> run -> output, study (docs/architecture.md).

# Header-only view of the engine that the renderer needs: the Snapshot struct.
add_library(cellsim_snapshot INTERFACE)
target_include_directories(cellsim_snapshot INTERFACE ${PROJECT_SOURCE_DIR})

# World state, kernels, geometry and measurements, water potential, parameters, the worker pool, atomic files,
# the CSV reader.
add_library(cellsim_core STATIC
  core/atomic_file.cpp core/cell_view.cpp core/csv_table.cpp core/diagnostics.cpp core/geometry.cpp core/kernel.cpp
  core/param.cpp core/rim_pressure.cpp core/ring_crossing.cpp core/shape_metrics.cpp core/text_format.cpp
  core/tissue_outline.cpp core/tissue_readout.cpp core/turgor.cpp core/water_potential.cpp
  core/worker_pool.cpp core/world.cpp
  core/world_state.cpp)
target_include_directories(cellsim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellsim_core PUBLIC Eigen3::Eigen Threads::Threads)

# The Effect interface, the registry and every physical effect (one file each).
add_library(cellsim_effects STATIC
  effects/effect_registry.cpp
  effects/continuity_density.cpp effects/dry_solids.cpp effects/leapfrog.cpp effects/morris_viscosity.cpp
  effects/osmotic_transport.cpp effects/pressure.cpp effects/probe.cpp effects/rigid_plates.cpp
  effects/settling_damping.cpp effects/shepard_density.cpp
  effects/smoothing_rescale.cpp effects/turgor_law.cpp effects/wall_bending.cpp effects/wall_contraction.cpp
  effects/wall_dashpot.cpp effects/wall_fluid_contact.cpp effects/wall_mass_scaling.cpp effects/wall_spring.cpp
  effects/wall_stiffening.cpp effects/wall_wall_repulsion.cpp effects/xsph.cpp effects/lamella_bonds.cpp
  effects/lamella_failure.cpp effects/cell_to_cell_transport.cpp)
target_link_libraries(cellsim_effects PUBLIC cellsim_core)

# Scene files: parsing, the core parameter tables, accuracy presets, the initial state.
add_library(cellsim_scene STATIC scene/core_tables.cpp scene/dried_recipe.cpp scene/presets.cpp scene/scene.cpp scene/setup.cpp
    scene/tissue_layout.cpp)
target_link_libraries(cellsim_scene PUBLIC cellsim_effects tomlplusplus::tomlplusplus)

# One time step: the stepper, the neighbour search, the pair blocks and the fused fluid pair pass.
add_library(cellsim_step STATIC
  step/fluid_pair_pass.cpp step/neighbour_search.cpp step/pair_blocks.cpp step/simulation.cpp)
target_link_libraries(cellsim_step PUBLIC cellsim_scene cellsim_snapshot)

# A run: protocol stages, steady state, health monitors, state files, branched sweep holds.
add_library(cellsim_run STATIC
  run/branched_sweep.cpp run/health.cpp run/protocol.cpp run/runner.cpp run/scene_record.cpp run/state_file.cpp
  run/steady_state.cpp)
target_link_libraries(cellsim_run PUBLIC cellsim_step)

# What a run writes: time series, stage tables, summaries, VTK.
add_library(cellsim_output STATIC output/run_outputs.cpp output/vtk_writer.cpp)
target_link_libraries(cellsim_output PUBLIC cellsim_run)

# Studies over many runs and their references: the drying sweep's state runs (on their own threads), its
# figure-4 tables and fits; the accuracy-versus-cost study and its chart; the validation page; the
# compression study and its membrane model.
add_library(cellsim_study STATIC study/accuracy_study.cpp study/compression_reference.cpp study/compression_study.cpp
  study/pareto_chart.cpp study/sweep.cpp study/sweep_runner.cpp study/tissue_sweep.cpp study/validation_page.cpp)
target_link_libraries(cellsim_study PUBLIC cellsim_output)

# Everything, for the app and the tests.
add_library(cellsim_engine INTERFACE)
target_link_libraries(cellsim_engine INTERFACE cellsim_output cellsim_study)

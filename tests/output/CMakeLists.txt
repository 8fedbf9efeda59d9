# VTK / ParaView output of Snapshots (engine/output/vtk_writer.*): written, parsed back, compared.
find_package(doctest CONFIG REQUIRED)
include(doctest)
add_executable(output_tests test_vtk.cpp)
target_link_libraries(output_tests PRIVATE cellsim_engine cellsim_test_main)
doctest_discover_tests(output_tests)

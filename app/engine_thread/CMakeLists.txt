# cellsim_engine_thread: the app's engine thread (Runner on a std::thread, command queue, triple-buffered
# frames). Plain C++: no GL, GLFW or ImGui, so it builds with CELLSIM_WITH_GL=OFF and under ThreadSanitizer.
add_library(cellsim_engine_thread STATIC command_queue.cpp engine_thread.cpp)
# Headers are included as "app/engine_thread/xxx.hpp".
target_include_directories(cellsim_engine_thread PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(cellsim_engine_thread PUBLIC cellsim_engine Threads::Threads)

#pragma once
// The one GL-related type the public headers need; kept apart so that including them pulls in
// no GL header (GL/glcorearb.h clashes with ImGui's GL loader, which uses the same include guard).

namespace cellsim::render {

// Returns the address of the named GL function in the current context, or null.
// Windowed: [](const char* n) -> void* { return reinterpret_cast<void*>(glfwGetProcAddress(n)); }
using GetProcAddress = void* (*)(const char* name);

}  // namespace cellsim::render

#pragma once
// The GL entry points the renderer uses, loaded through a get-proc-address callback.
// Why a table instead of linking libGL: one library then serves an OSMesa context
// (OSMesaGetProcAddress) and a GLFW window (glfwGetProcAddress) alike, even in one process,
// and never picks up the wrong implementation silently (see shared/docs/TOOLCHAIN.md).
#include <GL/glcorearb.h>  // types, enums and PFNGL...PROC typedefs only (no GL_GLEXT_PROTOTYPES)

#include "render/get_proc_address.hpp"

namespace cellsim::render {

// X-macro list: (typedef, name without the "gl" prefix).
#define CELLSIM_GL_FUNCTIONS(X)                                        \
    X(PFNGLGETSTRINGPROC, GetString)                                   \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                               \
    X(PFNGLGETERRORPROC, GetError)                                     \
    X(PFNGLVIEWPORTPROC, Viewport)                                     \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                 \
    X(PFNGLCLEARPROC, Clear)                                           \
    X(PFNGLENABLEPROC, Enable)                                         \
    X(PFNGLDISABLEPROC, Disable)                                       \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                   \
    X(PFNGLCREATESHADERPROC, CreateShader)                             \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                             \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                           \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                               \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                     \
    X(PFNGLDELETESHADERPROC, DeleteShader)                             \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                           \
    X(PFNGLATTACHSHADERPROC, AttachShader)                             \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                               \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                             \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                   \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                           \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                 \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                 \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                   \
    X(PFNGLUNIFORM2FPROC, Uniform2f)                                   \
    X(PFNGLUNIFORM4FPROC, Uniform4f)                                   \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                       \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                       \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                 \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                 \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                 \
    X(PFNGLBUFFERDATAPROC, BufferData)                                 \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                           \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)       \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)               \
    X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)               \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                 \
    X(PFNGLDRAWARRAYSINSTANCEDPROC, DrawArraysInstanced)               \
    X(PFNGLGENTEXTURESPROC, GenTextures)                               \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                               \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                           \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                 \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                           \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                               \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                         \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                       \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                       \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)       \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)         \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                 \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                     \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                     \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)               \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)               \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                       \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                 \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                 \
    X(PFNGLFINISHPROC, Finish)

// Call as gl.Clear(GL_COLOR_BUFFER_BIT).
struct GlFunctions {
#define CELLSIM_GL_MEMBER(type, name) type name = nullptr;
    CELLSIM_GL_FUNCTIONS(CELLSIM_GL_MEMBER)
#undef CELLSIM_GL_MEMBER
};

// Fills every entry from get_proc (a GL context must be current).
// Throws std::runtime_error naming every function the callback could not find.
GlFunctions loadGlFunctions(GetProcAddress get_proc);

// Throws std::runtime_error("<where>: GL error 0x...") if glGetError reports one.
void throwOnGlError(const GlFunctions& gl, const char* where);

}  // namespace cellsim::render

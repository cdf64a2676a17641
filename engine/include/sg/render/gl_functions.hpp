// sg/render/gl_functions.hpp: the OpenGL entry points the renderer uses, loaded at run time.
//
// The renderer links no GL library: libGL (windows) and libOSMesa (headless) both export gl*
// symbols, and an executable that linked both would call whichever the dynamic linker found
// first. So every call goes through this table, filled from the current context's
// get-proc-address function (glfwGetProcAddress, OSMesaGetProcAddress). <GL/glcorearb.h> is
// included without GL_GLEXT_PROTOTYPES, so a direct gl* call does not even compile.
//
// A table belongs to the context it was loaded from; using it with another context current is
// undefined in GL terms even when the pointers happen to be equal. The renderer's public header
// does not include this one; only code that calls GL itself needs it.
#pragma once

#include <GL/glcorearb.h>

#include "sg/render/proc_address.hpp"

namespace sg::gl {

// The OpenGL 1.0/1.1 function types. <GL/gl.h> (included by osmesa.h, and by glfw3.h unless
// told not to) declares those functions as prototypes only, and when it comes first it also
// hides glcorearb.h's PFN...PROC types for them. Spelled out here, under the same names so that
// the table reads uniformly, this header works in either include order.
using PFNGLGETERRORPROC = GLenum(APIENTRY*)();
using PFNGLGETSTRINGPROC = const GLubyte*(APIENTRY*)(GLenum name);
using PFNGLGETINTEGERVPROC = void(APIENTRY*)(GLenum pname, GLint* data);
using PFNGLENABLEPROC = void(APIENTRY*)(GLenum cap);
using PFNGLDISABLEPROC = void(APIENTRY*)(GLenum cap);
using PFNGLVIEWPORTPROC = void(APIENTRY*)(GLint x, GLint y, GLsizei width, GLsizei height);
using PFNGLCULLFACEPROC = void(APIENTRY*)(GLenum mode);
using PFNGLFRONTFACEPROC = void(APIENTRY*)(GLenum mode);
using PFNGLDEPTHFUNCPROC = void(APIENTRY*)(GLenum func);
using PFNGLDEPTHMASKPROC = void(APIENTRY*)(GLboolean flag);
using PFNGLCLEARCOLORPROC = void(APIENTRY*)(GLfloat red, GLfloat green, GLfloat blue,
                                            GLfloat alpha);
using PFNGLCLEARDEPTHPROC = void(APIENTRY*)(GLdouble depth);
using PFNGLCLEARPROC = void(APIENTRY*)(GLbitfield mask);
using PFNGLFINISHPROC = void(APIENTRY*)();
using PFNGLFLUSHPROC = void(APIENTRY*)();
using PFNGLPIXELSTOREIPROC = void(APIENTRY*)(GLenum pname, GLint param);
using PFNGLREADBUFFERPROC = void(APIENTRY*)(GLenum src);
using PFNGLREADPIXELSPROC = void(APIENTRY*)(GLint x, GLint y, GLsizei width, GLsizei height,
                                            GLenum format, GLenum type, void* pixels);
using PFNGLDRAWELEMENTSPROC = void(APIENTRY*)(GLenum mode, GLsizei count, GLenum type,
                                              const void* indices);
using PFNGLPOLYGONMODEPROC = void(APIENTRY*)(GLenum face, GLenum mode);
// For textures and the glTF path (points, lines, non-indexed primitives).
using PFNGLGENTEXTURESPROC = void(APIENTRY*)(GLsizei n, GLuint* textures);
using PFNGLDELETETEXTURESPROC = void(APIENTRY*)(GLsizei n, const GLuint* textures);
using PFNGLBINDTEXTUREPROC = void(APIENTRY*)(GLenum target, GLuint texture);
using PFNGLTEXIMAGE2DPROC = void(APIENTRY*)(GLenum target, GLint level, GLint internalformat,
                                            GLsizei width, GLsizei height, GLint border,
                                            GLenum format, GLenum type, const void* pixels);
using PFNGLTEXPARAMETERIPROC = void(APIENTRY*)(GLenum target, GLenum pname, GLint param);
using PFNGLDRAWARRAYSPROC = void(APIENTRY*)(GLenum mode, GLint first, GLsizei count);

// X(type, name): one row per entry point, named without the "gl" prefix. Add a row here to use
// another function; the loader and the member list follow from it.
#define SG_GL_FUNCTIONS(X)                                                     \
    X(PFNGLGETERRORPROC, GetError)                                             \
    X(PFNGLGETSTRINGPROC, GetString)                                           \
    X(PFNGLGETINTEGERVPROC, GetIntegerv)                                       \
    X(PFNGLENABLEPROC, Enable)                                                 \
    X(PFNGLDISABLEPROC, Disable)                                               \
    X(PFNGLVIEWPORTPROC, Viewport)                                             \
    X(PFNGLCULLFACEPROC, CullFace)                                             \
    X(PFNGLFRONTFACEPROC, FrontFace)                                           \
    X(PFNGLDEPTHFUNCPROC, DepthFunc)                                           \
    X(PFNGLDEPTHMASKPROC, DepthMask)                                           \
    X(PFNGLCLEARCOLORPROC, ClearColor)                                         \
    X(PFNGLCLEARDEPTHPROC, ClearDepth)                                         \
    X(PFNGLCLEARPROC, Clear)                                                   \
    X(PFNGLFINISHPROC, Finish)                                                 \
    X(PFNGLFLUSHPROC, Flush)                                                   \
    X(PFNGLFENCESYNCPROC, FenceSync)                                           \
    X(PFNGLCLIENTWAITSYNCPROC, ClientWaitSync)                                 \
    X(PFNGLDELETESYNCPROC, DeleteSync)                                         \
    X(PFNGLPIXELSTOREIPROC, PixelStorei)                                       \
    X(PFNGLREADBUFFERPROC, ReadBuffer)                                         \
    X(PFNGLREADPIXELSPROC, ReadPixels)                                         \
    X(PFNGLCREATESHADERPROC, CreateShader)                                     \
    X(PFNGLSHADERSOURCEPROC, ShaderSource)                                     \
    X(PFNGLCOMPILESHADERPROC, CompileShader)                                   \
    X(PFNGLGETSHADERIVPROC, GetShaderiv)                                       \
    X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                             \
    X(PFNGLDELETESHADERPROC, DeleteShader)                                     \
    X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                   \
    X(PFNGLATTACHSHADERPROC, AttachShader)                                     \
    X(PFNGLDETACHSHADERPROC, DetachShader)                                     \
    X(PFNGLLINKPROGRAMPROC, LinkProgram)                                       \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                     \
    X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                           \
    X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                   \
    X(PFNGLUSEPROGRAMPROC, UseProgram)                                         \
    X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                         \
    X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                         \
    X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                             \
    X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                             \
    X(PFNGLGENBUFFERSPROC, GenBuffers)                                         \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                   \
    X(PFNGLBINDBUFFERPROC, BindBuffer)                                         \
    X(PFNGLBUFFERDATAPROC, BufferData)                                         \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                               \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                         \
    X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                               \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)               \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                       \
    X(PFNGLDRAWELEMENTSPROC, DrawElements)                                     \
    X(PFNGLPOLYGONMODEPROC, PolygonMode)                                       \
    X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)                   \
    X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)                       \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                               \
    X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                         \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                               \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)               \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                 \
    X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                               \
    X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                             \
    X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                       \
    X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                             \
    X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                       \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
    X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, GetRenderbufferParameteriv)         \
    X(PFNGLGENTEXTURESPROC, GenTextures)                                       \
    X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                 \
    X(PFNGLBINDTEXTUREPROC, BindTexture)                                       \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                         \
    X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                   \
    X(PFNGLDRAWARRAYSPROC, DrawArrays)                                         \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                   \
    X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                 \
    X(PFNGLTEXBUFFERPROC, TexBuffer)                                           \
    X(PFNGLGENSAMPLERSPROC, GenSamplers)                                       \
    X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)                                 \
    X(PFNGLBINDSAMPLERPROC, BindSampler)                                       \
    X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)                           \
    X(PFNGLUNIFORM1IPROC, Uniform1i)                                           \
    X(PFNGLUNIFORM1IVPROC, Uniform1iv)                                         \
    X(PFNGLUNIFORM1FPROC, Uniform1f)                                           \
    X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                         \
    X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                         \
    X(PFNGLUNIFORM2FVPROC, Uniform2fv)                                         \
    X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)                     \
    X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                           \
    X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                   \
    X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)                     \
    X(PFNGLGETACTIVEUNIFORMBLOCKIVPROC, GetActiveUniformBlockiv)               \
    X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)                       \
    X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)

struct Functions {
    // Loads every row of SG_GL_FUNCTIONS through `getProcAddress`. Throws InvalidArgument for a
    // null callback and Unsupported naming the first function the context does not provide.
    explicit Functions(ProcAddressFn getProcAddress);

#define SG_GL_MEMBER(type, name) type name = nullptr;
    SG_GL_FUNCTIONS(SG_GL_MEMBER)
#undef SG_GL_MEMBER
};

// "GL_INVALID_OPERATION", ...: the name of a glGetError() code, for messages.
const char* errorName(GLenum error);

}  // namespace sg::gl

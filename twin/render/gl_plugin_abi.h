#pragma once

/// @file
/// The C interface between GlContext and its GL backend plugins (libddplan_gl_egl.so,
/// libddplan_gl_osmesa.so). Each plugin links exactly one of libEGL and libOSMesa, so one
/// binary can offer both without ever linking both: MuJoCo's GL loader takes the first GL
/// platform it finds in the process and fails when EGL and OSMesa are both there.

#ifdef __cplusplus
extern "C" {
#endif

/// Bumped whenever DdplanGlPlugin changes.
#define DDPLAN_GL_PLUGIN_ABI 1

/// What a plugin offers. Every function is called on the thread that renders.
typedef struct DdplanGlPlugin {
  int abi;          /* DDPLAN_GL_PLUGIN_ABI */
  const char* name; /* "egl" or "osmesa" */
  /* Creates a GL 1.5+ compatibility context and makes it current; on failure returns NULL
     and writes one line saying why into error (error_size bytes, NUL-terminated). */
  void* (*create)(char* error, int error_size);
  /* Makes the context current on this thread again; 0 on failure. */
  int (*make_current)(void* context);
  /* Which display, device and GL renderer the context runs on (one line). */
  const char* (*describe)(void* context);
  /* Releases the context (current or not). */
  void (*destroy)(void* context);
} DdplanGlPlugin;

/// The one symbol a plugin exports.
typedef const DdplanGlPlugin* (*DdplanGlPluginEntry)(void);
#define DDPLAN_GL_PLUGIN_ENTRY "ddplan_gl_plugin"

#ifdef __cplusplus
}
#endif

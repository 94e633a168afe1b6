#pragma once
// Internal to sim/render: libOSMesa's entry points, resolved with dlopen/dlsym at run time.
// Nothing here is linked against libOSMesa; GL/osmesa.h only supplies the types.

#include <GL/osmesa.h>

#include <string>

namespace octamp::sim::detail {

/// The OSMesa and GL entry points the renderer needs, taken from one loaded libOSMesa.
/// Valid for the life of the process: the library is never unloaded (see osmesa_loader.cpp).
struct OsmesaApi {
  std::string library;  ///< the file name dlopen was given
  OSMesaContext (*create_context_attribs)(const int* attributes, OSMesaContext share) = nullptr;
  void (*destroy_context)(OSMesaContext context) = nullptr;
  GLboolean (*make_current)(OSMesaContext context, void* buffer, GLenum type, GLsizei width,
                            GLsizei height) = nullptr;
  OSMesaContext (*get_current_context)() = nullptr;
  OSMESAproc (*get_proc_address)(const char* name) = nullptr;
  void (*get_integerv)(GLenum name, GLint* value) = nullptr;
  const GLubyte* (*get_string)(GLenum name) = nullptr;
};

/// Loads `library` (e.g. "libOSMesa.so.8") once per process and returns its entry points.
/// Thread-safe. A failed load is not cached, so a later call may succeed.
/// @throws RenderError when the library cannot be loaded or lacks an OSMesa entry point.
[[nodiscard]] const OsmesaApi& load_osmesa(const std::string& library);

/// True when a shared object whose file name starts with `prefix` is mapped into this process.
[[nodiscard]] bool shared_object_loaded(const std::string& prefix);

}  // namespace octamp::sim::detail

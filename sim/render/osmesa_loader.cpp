#include "sim/render/osmesa_loader.hpp"

#include <dlfcn.h>
#include <link.h>

#include <map>
#include <memory>
#include <mutex>

#include "sim/render/render_error.hpp"

namespace octamp::sim::detail {
namespace {

template <typename Function>
void resolve(void* handle, const std::string& library, const char* name, Function& out) {
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr) {
    throw RenderError(library + " was loaded but does not export " + name +
                      "; it is not a usable libOSMesa (install libosmesa6 on Debian)");
  }
  out = reinterpret_cast<Function>(symbol);
}

template <typename Function>
void resolve_gl(const OsmesaApi& api, const char* name, Function& out) {
  OSMESAproc proc = api.get_proc_address(name);
  if (proc == nullptr) throw RenderError(api.library + " has no GL entry point " + name);
  out = reinterpret_cast<Function>(proc);
}

}  // namespace

// RTLD_GLOBAL: MuJoCo 2.2's GL loader (glad, run once per process inside mjr_makeContext) first
// looks up eglGetProcAddress, OSMesaGetProcAddress, glXGetProcAddressARB in the global symbol
// scope and only then scans loaded libraries by file name in the order libGLX, libGL, libEGL,
// libOSMesa. Global scope makes OSMesa win over GLX even if some other part of the process
// loaded libGL. (RTLD_LOCAL also works here, through the file-name scan, but loses that race.)
// RTLD_NODELETE: glad keeps the GL function pointers it resolved for the whole process, so the
// library must stay mapped even if a caller dlcloses it; this module never dlcloses either.
const OsmesaApi& load_osmesa(const std::string& library) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const OsmesaApi>> loaded;
  const std::lock_guard lock(mutex);
  if (auto it = loaded.find(library); it != loaded.end()) return *it->second;

  dlerror();
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw RenderError("cannot load " + library + " for headless rendering: " +
                      (why != nullptr ? why : "unknown dlopen error") +
                      " (install libosmesa6 on Debian: apt-get install libosmesa6)");
  }
  auto api = std::make_unique<OsmesaApi>();
  api->library = library;
  resolve(handle, library, "OSMesaCreateContextAttribs", api->create_context_attribs);
  resolve(handle, library, "OSMesaDestroyContext", api->destroy_context);
  resolve(handle, library, "OSMesaMakeCurrent", api->make_current);
  resolve(handle, library, "OSMesaGetCurrentContext", api->get_current_context);
  resolve(handle, library, "OSMesaGetProcAddress", api->get_proc_address);
  resolve_gl(*api, "glGetIntegerv", api->get_integerv);
  resolve_gl(*api, "glGetString", api->get_string);
  const OsmesaApi& result = *api;
  loaded.emplace(library, std::move(api));
  return result;
}

bool shared_object_loaded(const std::string& prefix) {
  struct Query {
    const std::string* prefix;
    bool found;
  } query{&prefix, false};
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* data) -> int {
        auto* q = static_cast<Query*>(data);
        const std::string path = info->dlpi_name != nullptr ? info->dlpi_name : "";
        const std::string name = path.substr(path.find_last_of('/') + 1);
        q->found = name.rfind(*q->prefix, 0) == 0;
        return q->found ? 1 : 0;
      },
      &query);
  return query.found;
}

}  // namespace octamp::sim::detail

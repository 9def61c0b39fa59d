#include "asekit/linalg/blas_threads.hpp"

#include <dlfcn.h>

#include <mutex>

namespace ase {
namespace {

using SetThreads = void (*)(int);
using GetThreads = int (*)();

struct OpenBlasControl {
  SetThreads set = nullptr;
  GetThreads get = nullptr;
};

// Looked up once: the symbols are in the process only when OpenBLAS is the BLAS in use.
const OpenBlasControl& control() {
  static const OpenBlasControl c = [] {
    OpenBlasControl r;
    r.set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
    r.get = reinterpret_cast<GetThreads>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
    if (!r.set || !r.get) r = {};
    return r;
  }();
  return c;
}

std::mutex guard_mutex;
int guard_count = 0;
int saved_threads = 0;

}  // namespace

SingleThreadedBlas::SingleThreadedBlas() {
  const auto& c = control();
  if (!c.set) return;
  std::lock_guard lock(guard_mutex);
  if (guard_count++ == 0) {
    saved_threads = c.get();
    if (saved_threads > 1) c.set(1);
  }
}

SingleThreadedBlas::~SingleThreadedBlas() {
  const auto& c = control();
  if (!c.set) return;
  std::lock_guard lock(guard_mutex);
  if (--guard_count == 0 && saved_threads > 1) c.set(saved_threads);
}

int blas_thread_count() {
  const auto& c = control();
  return c.get ? c.get() : 0;
}

}  // namespace ase

#include "asekit/io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>

#include "asekit/core/error.hpp"

namespace ase {

namespace fs = std::filesystem;

namespace {

/// Temporary files being written, for the signal handler: fixed slots of plain characters so
/// that the handler only reads memory and calls unlink (async-signal-safe).
/// A transaction keeps every file of a command pending until it commits (a periodic model's CSV
/// export is 1 + 6 x samples files); untouched slots cost address space, not memory.
constexpr size_t slots = 4096, path_max = 4096;
struct Slot {
  std::atomic<bool> used{false};
  char path[path_max];
};
std::array<Slot, slots> pending;

int register_tmp(const fs::path& tmp) {
  const std::string s = tmp.string();
  if (s.size() >= path_max) return -1;
  for (size_t i = 0; i < slots; ++i) {
    bool expected = false;
    if (pending[i].used.load()) continue;
    std::memcpy(pending[i].path, s.c_str(), s.size() + 1);
    if (pending[i].used.compare_exchange_strong(expected, true)) return static_cast<int>(i);
  }
  return -1;
}
void unregister_tmp(int slot) {
  if (slot >= 0) pending[static_cast<size_t>(slot)].used.store(false);
}

std::string reason(int err) { return std::strerror(err); }

/// The open transaction's staged files (tmp -> target, in staging order) and its depth.
struct Staged {
  fs::path tmp, target;
  int slot;
};
std::mutex staging_mutex;
int transaction_depth = 0;
std::vector<Staged> staged;
std::atomic<unsigned> tmp_counter{0};

void remove_staged(std::vector<Staged>& files) {
  for (auto& f : files) {
    std::error_code ec;
    fs::remove(f.tmp, ec);
    unregister_tmp(f.slot);
  }
  files.clear();
}

}  // namespace

OutputTransaction::OutputTransaction() {
  const std::lock_guard<std::mutex> lock(staging_mutex);
  outermost_ = transaction_depth++ == 0;
}

OutputTransaction::~OutputTransaction() {
  const std::lock_guard<std::mutex> lock(staging_mutex);
  --transaction_depth;
  if (outermost_ && !committed_) remove_staged(staged);
}

void OutputTransaction::commit() {
  if (!outermost_) return;
  std::vector<Staged> files;
  {
    const std::lock_guard<std::mutex> lock(staging_mutex);
    files.swap(staged);
    committed_ = true;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    std::error_code ec;
    fs::rename(files[k].tmp, files[k].target, ec);
    if (ec) {
      std::vector<Staged> rest(files.begin() + static_cast<std::ptrdiff_t>(k), files.end());
      remove_staged(rest);
      throw InputError(files[k].target.string() + ": cannot write (" + ec.message() + ")");
    }
    unregister_tmp(files[k].slot);
  }
}

void remove_pending_outputs() noexcept {
  for (auto& s : pending)
    if (s.used.load()) ::unlink(s.path);
}

void write_atomically(const fs::path& target, const std::function<void(const fs::path&)>& write) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir))
    throw InputError(target.string() + ": folder '" + dir.string() + "' does not exist");
  if (fs::is_directory(target))
    throw InputError(target.string() + ": cannot write (it is a folder)");
  if (::access(dir.c_str(), W_OK) != 0)
    throw InputError(target.string() + ": cannot write (" + reason(errno) + ")");
  // Unique per write: a transaction may stage several versions of one target.
  const fs::path tmp = dir / ("." + target.filename().string() + ".tmp" +
                              std::to_string(::getpid()) + "." + std::to_string(tmp_counter++));
  const int slot = register_tmp(tmp);
  try {
    write(tmp);
    // The data must be on disk before the rename makes it the target (a full disk shows here
    // at the latest).
    const int fd = ::open(tmp.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
      const int err = errno;
      if (fd >= 0) ::close(fd);
      throw InputError(target.string() + ": cannot write (" + reason(err) + ")");
    }
    ::close(fd);
    {
      const std::lock_guard<std::mutex> lock(staging_mutex);
      if (transaction_depth > 0) {
        // Staged: renamed by the transaction's commit(); a later version of the same target
        // replaces this one.
        for (auto it = staged.begin(); it != staged.end(); ++it)
          if (it->target == target) {
            std::vector<Staged> old{*it};
            staged.erase(it);
            remove_staged(old);
            break;
          }
        staged.push_back({tmp, target, slot});
        return;
      }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw InputError(target.string() + ": cannot write (" + ec.message() + ")");
    unregister_tmp(slot);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    unregister_tmp(slot);
    throw;
  }
}

void write_text_atomically(const fs::path& target,
                           const std::function<void(std::ostream&)>& write) {
  write_atomically(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw InputError(target.string() + ": cannot write (" + reason(errno) + ")");
    write(out);
    out.flush();
    if (!out) throw InputError(target.string() + ": cannot write (" + reason(errno) + ")");
    out.close();
    if (!out) throw InputError(target.string() + ": cannot write (" + reason(errno) + ")");
  });
}

}  // namespace ase

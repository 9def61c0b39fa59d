#pragma once
/// @file
/// The model kinds a file can be re-linearized as (analysis/relinearizable.hpp), so that sweeps
/// and tuning can vary an operating-point parameter of a model file, not only a loop gain.
///
/// The built-in kinds are part of this domain by construction: `aeroelastic` (files with
/// `kind: aeroelastic`, aeroelastic/relinearizable_aeroelastic.hpp), `rotor` (`kind: rotor`,
/// rotor/relinearizable_rotor.hpp) and `free_flight` (`kind: free_flight`,
/// flight/relinearizable_free_flight.hpp) are listed in model_kinds.cpp, which depends on these
/// domains, so a program that links asekit gets them without any call. (Self-registering
/// objects would not do: the domains are static libraries, and the linker drops an object file
/// that nothing references together with its static initializer.) A program may add kinds of
/// its own with register_relinearizer(); a new built-in kind is one more entry in
/// model_kinds.cpp.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "asekit/analysis/relinearizable.hpp"

namespace ase {

/// One model kind: `accepts` looks at a file (typically its YAML `kind`), `open` builds the
/// model.
struct RelinearizerEntry {
  std::string name;         ///< "aeroelastic", "rotor", ...
  std::string description;  ///< for error messages and --help
  std::function<bool(const std::filesystem::path&)> accepts;
  std::function<std::unique_ptr<RelinearizableModel>(const std::filesystem::path&)> open;
};

/// Adds a kind of the program's own, tried after the built-in ones; a later entry with the
/// same name replaces the earlier one (a built-in kind cannot be replaced: InputError).
/// Thread-safe.
void register_relinearizer(RelinearizerEntry entry);

/// Names of the kinds: the built-in ones (aeroelastic, rotor, free_flight), then the registered
/// ones in registration order.
std::vector<std::string> relinearizer_names();

/// relinearizer_names() joined for messages: "aeroelastic, rotor, ...".
std::string model_kind_list();

/// Opens `path` with the first kind that accepts it (built-in kinds first); nullptr when no
/// kind accepts it (a plain state-space model file, a matrix file).
/// @throws InputError from the kind's reader (file, line, key) when the file is of a kind but
/// cannot be read.
std::unique_ptr<RelinearizableModel> open_model_kind(const std::filesystem::path& path);

/// Opens `path` with the first kind that accepts it (built-in kinds first).
/// @throws InputError naming the file, the parameter asked for, the known kinds and what
/// can be swept instead (a loop gain) when no kind accepts the file; InputError from the
/// kind's reader (file, line, key) when the file is of a kind but cannot be read.
std::unique_ptr<RelinearizableModel> open_relinearizable(const std::filesystem::path& path,
                                                         const std::string& parameter);

}  // namespace ase

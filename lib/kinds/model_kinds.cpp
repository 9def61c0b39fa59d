#include "asekit/kinds/model_kinds.hpp"

#include <algorithm>
#include <mutex>

#include "asekit/aeroelastic/aeroelastic_file.hpp"
#include "asekit/aeroelastic/flight_parameters.hpp"
#include "asekit/aeroelastic/relinearizable_aeroelastic.hpp"
#include "asekit/core/error.hpp"
#include "asekit/flight/free_flight_file.hpp"
#include "asekit/flight/relinearizable_free_flight.hpp"
#include "asekit/rotor/relinearizable_rotor.hpp"
#include "asekit/rotor/rotor_file.hpp"

namespace ase {
namespace {

// The built-in kinds, known explicitly: nothing depends on static initializers.
const std::vector<RelinearizerEntry>& builtin_kinds() {
  static const std::vector<RelinearizerEntry> kinds{
      {"aeroelastic", "aeroelastic model file (kind: aeroelastic): " + flight_parameter_list(),
       [](const std::filesystem::path& p) { return is_aeroelastic_file(p); },
       open_aeroelastic_relinearizable},
      {"rotor",
       "rotor model file (kind: rotor): rotor_speed, advance_ratio, theta0, ... (trimmed, MBC, "
       "azimuth-averaged)",
       [](const std::filesystem::path& p) { return is_rotor_file(p); }, open_rotor_relinearizable},
      {"free_flight",
       "free-flight model file (kind: free_flight): speed, flight_path_angle, sideslip (trimmed, "
       "6-DOF flight-dynamics model)",
       [](const std::filesystem::path& p) { return is_free_flight_file(p); },
       open_free_flight_relinearizable},
  };
  return kinds;
}

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::vector<RelinearizerEntry>& registered() {
  static std::vector<RelinearizerEntry> entries;
  return entries;
}

std::vector<RelinearizerEntry> all_kinds() {
  std::vector<RelinearizerEntry> all = builtin_kinds();
  std::lock_guard<std::mutex> lock(registry_mutex());
  all.insert(all.end(), registered().begin(), registered().end());
  return all;
}

}  // namespace

void register_relinearizer(RelinearizerEntry entry) {
  for (const auto& b : builtin_kinds())
    if (b.name == entry.name)
      throw InputError("register_relinearizer: '" + entry.name +
                       "' is a built-in model kind; give the new kind another name");
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto& r = registered();
  const auto it =
      std::find_if(r.begin(), r.end(), [&](const auto& e) { return e.name == entry.name; });
  if (it != r.end()) {
    *it = std::move(entry);
  } else {
    r.push_back(std::move(entry));
  }
}

std::vector<std::string> relinearizer_names() {
  std::vector<std::string> names;
  for (const auto& e : all_kinds()) names.push_back(e.name);
  return names;
}

std::string model_kind_list() {
  std::string s;
  for (const auto& n : relinearizer_names()) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

std::unique_ptr<RelinearizableModel> open_model_kind(const std::filesystem::path& path) {
  const std::vector<RelinearizerEntry> kinds = all_kinds();
  for (const auto& e : kinds) {
    if (e.accepts && e.accepts(path)) return e.open(path);
  }
  return nullptr;
}

std::unique_ptr<RelinearizableModel> open_relinearizable(const std::filesystem::path& path,
                                                         const std::string& parameter) {
  if (auto model = open_model_kind(path)) return model;
  throw InputError(path.string() + ": cannot sweep '" + parameter +
                   "': the file is a linear model at one operating point and cannot be "
                   "re-linearized (re-linearizable model kinds: " +
                   model_kind_list() +
                   "). Sweep a loop gain instead (--sweep gain=START:STEP:STOP with --feedback), "
                   "or give a model file of a kind listed above.");
}

}  // namespace ase

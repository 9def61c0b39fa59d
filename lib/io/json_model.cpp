#include "asekit/io/json_model.hpp"

#include <fstream>
#include <string>

#include "asekit/core/error.hpp"
#include "asekit/io/atomic_file.hpp"
#include "asekit/io/document.hpp"
#include "asekit/io/model_tree.hpp"

namespace ase {

namespace fs = std::filesystem;

AnyModel read_json_model(const fs::path& path) {
  return read_model_document(Document::load(path).root());
}

void write_json_model(const AnyModel& model, const fs::path& path) {
  const auto tree = model_to_tree(model);
  // nlohmann's number output is the shortest text that round-trips (Grisu2 with exactness check).
  // The text is formatted before the file is opened; text that is not UTF-8 (only possible
  // from the API: the readers convert, io/detail/utf8.hpp) is bad input, not an internal error.
  std::string text;
  try {
    text = tree.dump(1);
  } catch (const nlohmann::json::type_error& e) {
    throw InputError(path.string() + ": cannot write a name or description as JSON (" + e.what() +
                     "); expected UTF-8 text");
  }
  write_text_atomically(path, [&](std::ostream& out) { out << text << "\n"; });
}

}  // namespace ase

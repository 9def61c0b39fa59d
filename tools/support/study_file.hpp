#pragma once
/// @file
/// The study-file key readers for tools: io/study_keys.hpp (one copy, shared with the library).

#include "asekit/io/study_keys.hpp"

namespace ase::tool {
using ase::study_number_list;
using ase::study_text_list;
}  // namespace ase::tool

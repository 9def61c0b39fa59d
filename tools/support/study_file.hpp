#pragma once
/// @file
/// The study-file key readers of the tools: io/study_keys.hpp, under their tool names.

#include "asekit/io/study_keys.hpp"

namespace ase::tool {
using ase::study_number_list;
using ase::study_text_list;
}  // namespace ase::tool

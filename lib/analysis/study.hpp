#pragma once
/// @file
/// The study engine shared by the scripted studies of the tools (ase-gust --study,
/// ase-rlocus --study): independent cases run on the machine's cores, one outcome per case, a
/// failing case recorded without stopping the others. The study files and their tidy tables
/// are the tools' (docs/gust.md, docs/analysis-rlocus.md); gust_study.hpp is the gust case.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace ase {

/// Runs run_case(i) for i = 0 .. count-1 on `threads` workers through parallel_for
/// (linalg/parallel_for.hpp: 0 = every core, never more than `count`, BLAS single-threaded
/// meanwhile); cases are handed out in order, one at a time. An exception derived
/// from std::exception thrown by case i is caught and its what() returned in errors[i] (empty
/// for cases that succeeded); Cancelled (core/cancellation.hpp) is rethrown instead.
/// `progress(done, total)` is called under a lock after each case (may be empty). run_case must
/// only write to the result slot of its own case.
std::vector<std::string> run_study_cases(std::size_t count,
                                         const std::function<void(std::size_t)>& run_case,
                                         int threads = 0,
                                         const std::function<void(int, int)>& progress = {});

}  // namespace ase

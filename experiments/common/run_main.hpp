// experiments/common/run_main.hpp -- the exit-code mapping of every experiment's main():
// bad input (fog::ParamError, unparsable numbers: std::invalid_argument) -> "<prog>: error: ..."
// and exit code 2, any other failure -> "<prog>: failed: ..." and 1. Header-only.
#pragma once

#include <cstdio>
#include <exception>
#include <functional>
#include <stdexcept>

namespace fog::experiments {

/// Runs body and maps its exceptions to the exit code (0 on success).
inline int run_experiment(const char* prog, const std::function<void()>& body) {
  try {
    body();
  } catch (const std::invalid_argument& e) {  // ParamError and unparsable numbers
    std::fprintf(stderr, "%s: error: %s\n", prog, e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: failed: %s\n", prog, e.what());
    return 1;
  }
  return 0;
}

}  // namespace fog::experiments

// `ndrl plot`: the figures and claims of run directories or of one sweep directory, drawn by the
// matplotlib scripts in share/ndrl/tools/plot (the command line's and the Python module's).
#pragma once

#include <string>
#include <vector>

namespace ndrl::apps {

// Into <dir>/figures, or `out`. Returns 0, or 2 when the script refused its input (its message
// already on stderr). BadInput for a directory that is not a run or sweep directory, or runs
// of different experiments.
int plot(const std::vector<std::string>& run_dirs, const std::string& out);

}  // namespace ndrl::apps

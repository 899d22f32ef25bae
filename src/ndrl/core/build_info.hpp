// What build this is, for every run's provenance.csv.
#pragma once

namespace ndrl {

// `git describe --always --dirty` of the source tree when this binary was built ("-dirty": with
// uncommitted changes; "unknown" outside a git checkout). Defined in a file the build writes
// (cmake/git_commit.cmake), so it follows every commit, not only a fresh configure.
const char* build_commit();

}  // namespace ndrl

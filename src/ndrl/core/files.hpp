// File helpers: every file the program writes goes through write_file_atomic, so a crash
// leaves either the old content or the new one, never a torn file.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace ndrl {

// Writes to "<path>.tmp-<pid>", flushes it to disk, then renames it over `path`.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// The whole file; BadInput naming the path if it cannot be read.
std::string read_file(const std::filesystem::path& path);

// The first line where two texts differ, as "'<existing line>' there, '<proposed line>' here"
// (for refusing a directory that holds another config); "" when they are equal.
std::string first_line_difference(const std::string& existing, const std::string& proposed);

// Directory of the running executable (from /proc/self/exe).
std::filesystem::path executable_dir();

// A data directory shipped with ndrl (e.g. "assets/mjcf"), found at run time: $NDRL_DATA_DIR,
// then <exe>/../share/ndrl, <exe>/../../share/ndrl (build tree layouts). Throws if absent.
std::filesystem::path data_path(const std::string& relative);

}  // namespace ndrl

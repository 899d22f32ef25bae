// File helpers: every file the program writes goes through write_file_atomic, so a crash
// leaves either the old content or the new one, never a torn file.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace ndrl {

// Writes to "<path>.tmp-<pid>", flushes it to disk, then renames it over `path`.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);
// The same, with the content streamed by `write` into the temporary as it is made, so that a
// large file (a checkpoint of MBPO's model pool) is never held in memory whole. If `write`
// throws, or the stream fails, the temporary is removed and `path` keeps its old content.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// Output paths checked before any work, so a long run never fails at its first write. Each throws
// BadInput "field '<flag>' = <path>: <what is allowed> (<reason>)".
// Nothing is made: the nearest existing part of the path must take a new directory.
// A file to be written: a non-empty path, not a directory, whose folder exists or can be made
// and takes new entries.
void require_writable_file(const std::string& flag, const std::filesystem::path& path);
// A directory to hold a run or figures: it exists or can be made, takes new entries, and its path
// leaves room (kMaxRelativeName bytes) for the longest name a run writes below it.
void require_writable_dir(const std::string& flag, const std::filesystem::path& dir);
inline constexpr std::size_t kMaxRelativeName = 256;

// Removes the temporaries of write_file_atomic ("<name>.tmp-<pid>") under `dir`, at any depth,
// that no write will finish: a process killed inside a write leaves its temporary for good. Those
// of live processes stay (another run may be writing there), except this process's own: call it
// when no write of this process is in progress. Returns how many it removed (0 when `dir` does
// not exist).
std::size_t remove_stale_temporaries(const std::filesystem::path& dir);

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

// Error types and exit codes shared by the whole program.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ndrl {

enum class ExitCode : int {
  ok = 0,
  failure = 1,    // the work failed (numerical trouble, environment problem, bad BLAS)
  bad_input = 2,  // the user's input was wrong: config, flag, file
};

// Every error the program raises on purpose. The message is one line meant for the user.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Bad input from the user: exit status 2.
class BadInput : public Error {
 public:
  explicit BadInput(const std::string& message) : Error(ExitCode::bad_input, message) {}
};

// "field 'env.force_mag' = -3: must be > 0"
[[noreturn]] void throw_bad_value(std::string_view field, std::string_view value,
                                  std::string_view allowed);

// Levenshtein distance between two names (for "did you mean" hints).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, or "" when none is close enough to be a plausible typo.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// "unknown env 'hoper' (did you mean 'hopper'?); known: a, b, c"
[[noreturn]] void throw_unknown_name(std::string_view what, std::string_view name,
                                     const std::vector<std::string>& candidates);

}  // namespace ndrl

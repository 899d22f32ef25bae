#include "ndrl/core/error.hpp"

#include <algorithm>
#include <sstream>

namespace ndrl {

void throw_bad_value(std::string_view field, std::string_view value, std::string_view allowed) {
  std::ostringstream msg;
  msg << "field '" << field << "' = " << value << ": " << allowed;
  throw BadInput(msg.str());
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(name, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // A plausible typo changes at most a third of the name (and at least one character is allowed).
  const std::size_t limit = std::max<std::size_t>(1, std::max(name.size(), best.size()) / 3);
  return best_distance <= limit ? best : std::string();
}

void throw_unknown_name(std::string_view what, std::string_view name,
                        const std::vector<std::string>& candidates) {
  std::ostringstream msg;
  msg << "unknown " << what << " '" << name << "'";
  const std::string near = nearest_name(name, candidates);
  if (!near.empty()) msg << " (did you mean '" << near << "'?)";
  msg << "; known: ";
  for (std::size_t i = 0; i < candidates.size(); ++i) msg << (i ? ", " : "") << candidates[i];
  throw BadInput(msg.str());
}

}  // namespace ndrl

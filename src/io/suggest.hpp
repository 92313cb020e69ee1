// "Did you mean" hints for misspelt keys, choices and references.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace tcsim::io {

// Optimal-string-alignment distance (a swap of neighbours costs 1), case-insensitive.
std::size_t edit_distance(const std::string& a, const std::string& b);

// The closest candidate if it is close enough to be a plausible typo, else nullopt.
std::optional<std::string> closest(const std::string& word, const std::vector<std::string>& candidates);

// " (did you mean 'x'?)" or "" — ready to append to a message.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace tcsim::io

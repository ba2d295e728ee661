// Whole-file writes that never leave a half-written file behind: write a temporary file in the
// same folder, then rename it over the target.
#pragma once

#include <string>

namespace sf::io {

bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error);

}  // namespace sf::io

// Whole-file writes that never leave a half-written file behind (write a temporary file in the
// same folder, then rename it over the target), and the one way every writer reports a file it
// could not write: a Code::Io error naming the file and the reason.
#pragma once

#include "diagnostics/diagnostic.h"

#include <string>

namespace sf::io {

// False, with a Code::Io error in `diag`, when `path` could not be written; nothing is left at
// `path` or beside it then (an earlier file at `path` is kept as it was).
bool writeFileAtomically(const std::string& path, const std::string& content, Diagnostics& diag);

// Moves the finished temporary file `tmp` over `path`. False, `tmp` removed and a Code::Io error
// in `diag`, when the rename fails (writers that cannot write through a stream, VTK's, use it).
bool replaceWithTemporary(const std::string& tmp, const std::string& path, Diagnostics& diag);

// Adds the Code::Io error "Cannot write '<path>': <reason>." and returns false.
bool cannotWrite(Diagnostics& diag, const std::string& path, const std::string& reason);

}  // namespace sf::io

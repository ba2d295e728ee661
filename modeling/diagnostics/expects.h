// Preconditions the public headers state ("one per vertex", "the same connectivity", "one tag
// per segment"), checked where that costs next to nothing. Breaking one is a programming error,
// not bad input: input is refused with a Diagnostic before it reaches a stage. Builds without
// NDEBUG (Debug, the sanitizer build of docs/testing.md) stop at it, naming the condition and its
// file and line; Release builds do not check, except in tessellate/sheet_mesher.cpp, which is
// always compiled without NDEBUG for CGAL's own assertions (its checks hold by construction:
// its one caller builds the tags with the segments).
#pragma once

#include <cassert>

#define SF_EXPECTS(condition) assert((condition) && "precondition")

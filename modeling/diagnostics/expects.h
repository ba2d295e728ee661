// Preconditions the public headers state ("one per vertex", "the same connectivity", "one tag
// per segment"), checked where that costs next to nothing. Breaking one is a programming error,
// not bad input: input is refused with a Diagnostic before it reaches a stage. Builds without
// NDEBUG (Debug, the sanitizer build of docs/testing.md) stop at it, naming the condition and its
// file and line; Release builds do not check.
#pragma once

#include <cassert>

#define SF_EXPECTS(condition) assert((condition) && "precondition")

// OpenMesh's own output streams (omout, omlog, omerr), which write to the terminal: what they say
// (an `add_face: complex edge` while a hull piece fails to mesh) the pipeline reports itself, as a
// diagnostic naming the stroke, so the front ends turn them off before a run.
#pragma once

namespace sf {

// Turns OpenMesh's output streams off for the rest of the process.
void silenceOpenMesh();

}  // namespace sf

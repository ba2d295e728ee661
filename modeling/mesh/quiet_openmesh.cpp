#include "mesh/quiet_openmesh.h"

#include <OpenMesh/Core/System/omstream.hh>

namespace sf {

void silenceOpenMesh() {
  omout().disable();
  omlog().disable();
  omerr().disable();
}

}  // namespace sf

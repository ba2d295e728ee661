// libFuzzer target: the project reader on arbitrary bytes. It must never crash, hang or throw;
// whatever it accepts must survive a save and a second read (tests/fuzz/README.md).
#include "io/project_file.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (auto check : {sf::io::SketchCheck::Reject, sf::io::SketchCheck::Warn}) {
    const sf::io::LoadResult r = sf::io::parseProject(text, check);
    if (r.project.has_value() == !r.diag.errors.empty()) std::abort();  // a project exactly when there is no error
    if (!r.project) continue;
    const sf::io::LoadResult again = sf::io::parseProject(sf::io::serializeProject(*r.project), check);
    if (!again.project) std::abort();  // what was read must be written back readable
  }
  return 0;
}

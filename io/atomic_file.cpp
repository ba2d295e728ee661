#include "io/atomic_file.h"

#include <filesystem>
#include <fstream>

namespace sf::io {

bool writeFileAtomically(const std::string& path, const std::string& content, std::string& error) {
  namespace fs = std::filesystem;
  fs::path tmp(path);
  tmp += ".saving";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      error = "Cannot write '" + tmp.string() + "'.";
      return false;
    }
    out << content;
    out.flush();
    if (!out) {
      error = "Writing '" + tmp.string() + "' failed (disk full?).";
      out.close();
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    error = "Cannot replace '" + path + "': " + ec.message();
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace sf::io
